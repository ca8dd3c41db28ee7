# Sizing spec for the Z-TVA prototype's own targets over its whole use range (to 95 C) (Valiente-Blanco et al., J. Sound Vib. 2018,
# Table 2; BRIEF.md §2): `zgear optimize designs/ztva-prototype-spec-95C.yaml --out out/proto-opt-95C`
# With N48H the model finds no feasible design (demagnetisation at 95 C; see the 15 C spec)..
# Base: the reconstruction designs/ztva-prototype.yaml (n = 7: 7 teeth, 12 stator poles, 2 fast
# poles per common length). Lengths in mm as in the gear file's keys.
model: gear_spec
description: "prototype targets: n = 7, 18 Hz, 4670 N at 15 C (4438 N at 95 C), m_a = 3.3 kg, 82 x 493 mm"
base: ztva-prototype.yaml
parameters:
  # Tooth length as a fraction of the tooth pitch (the base: 9 mm of 14 mm = 0.643): sets the
  # modulation depth and the tooth-pitch cogging of the fast stage.
  input.tooth.pitch_fraction: [0.45, 0.8]
  # Common length (98 mm in the base): the fast pole-pair pitch. The gearing stiffness is
  # k_a ~ (F_stall / n) 2 pi / L while F_stall ~ periods x L x (force per length): at a given
  # stall force a shorter L with more periods (see counts.periods) raises k_a, hence f_n.
  common_length_mm: [64, 110]
  # Stator magnet thickness at a fixed 2 mm housing wall; the fins keep the 82 mm envelope.
  stator.r_outer_mm: {bounds: [31, 35.5], also: [stator.housing.r_outer_mm]}
  # Fast concentrators (6.27 mm in the base, tuned there to cancel the lambda_s / 2 = L / 14
  # cogging of the fast stage): the cancelling length moves with L.
  fast.concentrator.length_mm: [4.5, 8]
counts:
  # n = N_s / (N_s - p0) = 7 within 0.05 needs N_s a multiple of 7 and p0 = 6 N_s / 7: in these
  # ranges only 7/12 (14/24, a 7 mm tooth pitch at this L, is left out to keep the run short).
  teeth: [5, 13]
  stator_poles: [8, 24]
  # periods: [3, 4] would also try 4 shorter periods in the same stack length (the start then
  # keeps periods x L); left out to keep the run within this machine's budget.
targets:
  ratio: {value: 7, tolerance: 0.05}
  # Table 2: 18 +- 1 Hz, with the effective (first-harmonic) k_a at the working amplitude
  # (n x 1 mm of input amplitude), the figure comparable with the measured one (BRIEF §1).
  natural_frequency_Hz: {value: 18, tolerance: 1, stiffness: effective}
  # 4670 N at 15 C and -2.9 N/C (Table 2) give 4670 - 2.9 x 80 = 4438 N at 95 C, the top of the
  # paper's use range: the hottest temperature honoured.
  stall_force_N: {min: 4438, temperature_C: 95}
  fast_mass_kg: {value: 3.3, tolerance: 0.2}
  envelope: {outer_diameter_mm: 82, length_mm: 493}
  stroke_mm: {min: 5}
  min_clearance_mm: 1
  demagnetisation_margin_kA_per_m: {min: 0}
objective: min_total_mass
search:
  algorithm: cobyla
  starts: 1                    # the base design's point; more starts multiply the cost
  seed: 7
  max_evaluations: 10           # time per analysis not re-measured here (the 15 C spec: 3.4-4 s at 8 steps, 8 fast samples)
  max_time_s: 3000
  xtol_rel: 0.002
  # The search on the coarse mesh (forces within 6e-4 of a refined mesh, k_a local ~1 %),
  # confirmed on draft; k_a effective comes from its own quadrature, so the fast curve can be
  # coarse too (3 mm: its gearing harmonic and cogging).
  mesh: coarse
  input_steps: 16
  fast_step_mm: 3.0
  confirm: true
  confirm_mesh: draft
  confirm_scope: device         # the stall force of the full device (end effects included)
