# Host structure of the paper's theoretical case study (Valiente-Blanco et al., J. Sound Vib. 2018,
# section 2.4): a CROR engine of the Clean Sky SFWA concept on its mounts.
# Note: with these m and k the natural frequency is sqrt(k/m)/2pi = 15.59 Hz, not the 18 Hz the
# paper's text names as the frequency of interest.
name: CROR engine (paper section 2.4)
m_kg: 5000          # "a vibrating mass of 5 tons"
k_N_per_m: 4.8e7    # "equivalent stiffness of the engine mount of 4.8e7 N/m"
zeta: 0.01          # "structural damping ratio of 1 %"
