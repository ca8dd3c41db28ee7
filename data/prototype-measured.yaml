# Measured figures of the Z-TVA prototype: Valiente-Blanco, Perez-Diaz, Cristache, J. Sound
# Vib. 2018 (doi 10.1016/j.jsv.2018.10.043), Table 2 and section 4. `zgear validate` compares a
# design's computed figures with these. Each figure says:
#   test:      how the paper measured it (BRIEF §2);
#   tolerance_source: published (the paper's own +-) or assumed (ours: none published);
#   role:      for the shipped reconstruction designs/ztva-prototype.yaml —
#              calibrated (a design value was tuned to it: `calibrated_by`),
#              derived (follows from calibrated figures by `relation`), or
#              predicted (nothing was set from it): only these test the model.
stall_force_N:
  {value: 4670, tolerance: 234, tolerance_source: assumed, note: "at 15 C; 5 % assumed",
   test: "static test: input pushed until the gear slips, 15 C, full device",
   role: calibrated, calibrated_by: "the teeth's outer radius (26.85 mm)"}
k_input_N_per_mm:
  {value: 2080, tolerance: 10, tolerance_source: published, note: "input maximum stiffness",
   test: "static test (Fig. 10): max dF_in/dx, fast stage locked, input over about +-4.5 mm",
   role: calibrated, calibrated_by: "the common length (98 mm: lambda_s = 2 pi F_stall / k_in = 14 mm)"}
k_a_N_per_mm:
  {value: 45, tolerance: 2, tolerance_source: published,
   note: "the maximum fast-stage stiffness from the static test's data",
   test: "static test (Fig. 10): max |dF_fast/dx_in| / n over the same range",
   role: calibrated, calibrated_by: "the fast concentrators' length (6.27 mm), chosen so that 45 N/mm and 18 Hz come out"}
gear_ratio_stiffness:
  {value: 6.8, tolerance: 0.8, tolerance_source: published, note: "sqrt(k_in / k_a), eq. 24; 7 by design",
   test: "eq. 24 with the static test's stiffnesses",
   role: derived, relation: "sqrt(k_in / k_a) of two calibrated figures"}
natural_frequency_Hz:
  {value: 18, tolerance: 1, tolerance_source: published, note: "fast stage",
   test: "resonance sweep at 0.7 mm input amplitude (damped 17.5 Hz, zeta 0.18)",
   role: derived, relation: "sqrt(k_a / m_a) with k_a and m_a calibrated"}
damping_ratio:
  {value: 0.18, tolerance: 0.02, tolerance_source: published, note: "fast stage, from the resonance's width",
   test: "resonance sweep at 0.7 mm input amplitude (damped 17.5 Hz): every loss together (eddy currents and the input bushings' friction)",
   role: predicted}
fast_mass_kg:
  {value: 3.3, tolerance: 0.033, tolerance_source: assumed, note: "1 % assumed", test: "weighed",
   role: calibrated, calibrated_by: "the bore and the shaft"}
total_mass_kg:
  {value: 9.3, tolerance: 0.093, tolerance_source: assumed, note: "1 % assumed", test: "weighed",
   role: calibrated, calibrated_by: "the structural mass and the fins' fill"}
stall_force_slope_N_per_C:
  {value: -2.9, tolerance: 1.0, tolerance_source: assumed, note: "temperature sensitivity; tolerance assumed",
   test: "stall force from room temperature to 90 C",
   role: predicted}
