# Sizing spec for the Z-TVA prototype's own targets (Valiente-Blanco et al., J. Sound Vib. 2018,
# Table 2; BRIEF.md §2): `zgear optimize designs/ztva-prototype-spec.yaml --out out/proto-opt`.
# Base: the reconstruction designs/ztva-prototype.yaml (n = 7: 7 teeth, 12 stator poles, 2 fast
# poles per common length). Lengths in mm as in the gear file's keys.
model: gear_spec
description: "prototype targets at 15 C: n = 7, 18 Hz, 4670 N, m_a = 3.3 kg, 82 x 493 mm"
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
  # Fast magnets' bore (9.4 mm in the base) with the shaft inside it: thinner magnets, a lighter
  # fast stage (m_a is a target), a weaker gearing.
  fast.r_inner_mm: {bounds: [8, 14], also: [fast.shaft.r_outer_mm]}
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
  # 4670 N at 15 C (Table 2), the temperature honoured here. The top of the paper's use range
  # is ztva-prototype-spec-95C.yaml: 4670 - 2.9 x 80 = 4438 N at 95 C, with the magnets' margin
  # at 95 C; with N48H the model finds that infeasible (the stator magnets' edges pass the knee
  # at 95 C, and the model's stall slope is -10.6 N/C, not -2.9), and that file reports so.
  stall_force_N: {min: 4670, temperature_C: 15}
  fast_mass_kg: {value: 3.3, tolerance: 0.2}
  envelope: {outer_diameter_mm: 82, length_mm: 493}
  stroke_mm: {min: 5}
  min_clearance_mm: 1
  # At 15 C here, to the knee at 0.9 Hcj (N48H's default fraction), on the worst 0.5 % of a
  # magnet, whose corners every mesh resolves for it: the base design's full analysis reads
  # -1.8 / -1.2 / -1.0 kA/m on coarse / draft / normal, and the search's calibration offset at
  # the base is +0.6 kA/m. The 200-analysis run is feasible and confirmed: 9.276 kg at
  # 4675 N (device), 18.88 Hz and +0.89 kA/m, the margin one of seven active constraints (README
  # "Sizing"). The same criterion in terms of lost volume:
  # demagnetisation_past_knee_percent: {max: 0.5}.
  demagnetisation_margin_kA_per_m: {min: 0}
objective: min_total_mass
# The shaft, the tube and the housing follow the stacks (each keeps the base's length beyond
# what it holds: the housing the fast stage's travel), so a shorter gear is a lighter one; the
# structural allowance stays the base's fixed 0.917 kg.
lengths: derived
# Manufacturing tolerances for `zgear optimize ... --spread N` (half-widths, uniform): both air
# gaps +-0.05 mm (the teeth's bore, the stator's bore), the concentrators +-0.1 mm (the magnets
# between them change by as much the other way), the magnets' remanence +-2 %.
tolerances:
  input.tooth.r_inner_mm: 0.05
  stator.r_inner_mm: 0.05
  stator.concentrator.length_mm: 0.1
  fast.concentrator.length_mm: 0.1
  stator.magnet.Br_percent: 2
  fast.magnet.Br_percent: 2
search:
  algorithm: cobyla
  starts: 4                    # the base design's point and 3 Latin-hypercube points
  seed: 7
  max_evaluations: 200          # ~2.9 s each on this 2-core machine (coarse mesh, measured)
  max_time_s: 900
  xtol_rel: 0.002
  # The search on the coarse mesh (forces within 6e-4 of a refined mesh, k_a local ~1 %),
  # confirmed on draft. The stall force comes from direct solves around the input curve's peak
  # and k_a effective from its own quadrature, so both curves can be coarse: 8 input steps and
  # 8 fast samples (12.25 mm; the stable point is then the gearing harmonic's) give the same
  # stall force and f_n as 16 steps and 3 mm to 1e-5 (measured at two corners of the box).
  mesh: coarse
  input_steps: 8
  fast_step_mm: 12.25
  confirm: true
  confirm_mesh: draft
  confirm_scope: device         # the stall force of the full device (end effects included)
