# Z-TVA parameters of the paper's prototype (Valiente-Blanco, Perez-Diaz, Cristache, J. Sound
&a # Vib. 2018): the measured figures of Table 2 and section 4, in the format `zgear export` writes.
name: Z-TVA prototype (measured)
source: "J. Sound Vib. 2018, doi 10.1016/j.jsv.2018.10.043, Table 2 and section 4"
n: 7                     # design gear ratio 7:1 (Table 2); 6.8 +- 0.8 measured via eq. 24
k_a_N_per_mm: 45         # fast-stage stiffness 45 +- 2 N/mm (Table 2, from Fig. 10)
m_a_kg: 3.3              # fast-stage (inertial) mass, "Z-TVA weight (ma)" (Table 2)
zeta: 0.18               # damping ratio 0.18 +- 0.02 observed in the sweeps (section 4, Fig. 15)
k_in_N_per_mm: 2080      # input maximum stiffness 2080 +- 10 N/mm (Table 2); n^2 k_a = 2205 for n = 7
f_n_Hz: 18               # natural frequency 18 +- 1 Hz (Table 2; eq. 25 from the damped 17.5 Hz)
stall_force_N: 4670      # maximum transmittable force at 15 C (Table 2)
stall_force_reference_temperature_C: 15
stall_force_slope_N_<<: *a
per_C: -2.9   # temperature sensitivity (Table 2)
temperature_C: 15        # figures taken at the stall-force reference temperature
structural_mass_kg: 6    # "death weight" (Table 1): stator, input stage, housing, bearings
total_mass_kg: 9.3       # total weight (Tables 1 and 2)
envelope:
  outer_diameter_mm: 82  # Table inf
  length_mm: 493         # Table 2
input_stroke_mm: 5       # "maximum input displacement > +-5 mm" (Table 2): a lower bound
# fast_stroke_mm is not published; zgear assumes n x input stroke (35 mm) when it is absent.
friction_N: 0            # Coulomb force of the input's Teflon bushings: visible in Figs. 10 and 17
                         # but its value is not published; set it with `zgear tva --friction-N`.
