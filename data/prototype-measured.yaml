# Measured figures of the Z-TVA prototype: Valiente-Blanco, Perez-Diaz, Cristache, J. Sound
# Vib. 2018 (doi 10.1016/j.jsv.2018.10.043), Table 2 and section 4. `zgear validate` compares a
# design's computed figures with these. Where the paper gives no uncertainty the tolerance is
# ours and says so.
stall_force_N:            {value: 4670, tolerance: 234, note: "at 15 C; tolerance 5 % assumed (none published)"}
k_a_N_per_mm:             {value: 45, tolerance: 2, note: "fast-stage stiffness, measured at large amplitude: compared with the effective k_a"}
k_input_N_per_mm:         {value: 2080, tolerance: 10, note: "input maximum stiffness"}
gear_ratio_stiffness:     {value: 6.8, tolerance: 0.8, note: "sqrt(k_in / k_a), eq. 24; 7 by design"}
natural_frequency_Hz:     {value: 18, tolerance: 1, note: "fast stage; compared with the effective-stiffness frequency"}
fast_mass_kg:             {value: 3.3, tolerance: 0.033, note: "tolerance 1 % assumed"}
total_mass_kg:            {value: 9.3, tolerance: 0.093, note: "tolerance 1 % assumed"}
stall_force_slope_N_per_C: {value: -2.9, tolerance: 1.0, note: "temperature sensitivity; tolerance assumed"}
