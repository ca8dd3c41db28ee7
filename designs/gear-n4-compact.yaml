# A compact n = 4 tubular magnetic gear (a design study, not a built device): 54 mm OD.
# 4 teeth against 3 stator pole pairs per 48 mm leave |4 - 3| = 1 fast pole pair: n = 4 / (4 - 3).
# With an even teeth count and odd stator pole pairs the field reverses every L/2, so the
# periodic cell is an anti-periodic half cell of 24 mm. Exercises fast-stage concentrators.
model: tubular_gear
description: "compact n = 4 gear, 54 mm OD, 4 x 48 mm active"
temperature_C: 20
temperature_range_C: [20, 80]
scope: cell
# draft: measured against normal refined once on this cell (bench_mesh_accuracy): forces
# within 3.1e-4, k_in 9.5e-4, the fast stage's slope at 0 9.2e-4 (normal: 1.7e-4, 2.3e-4,
# 4.5e-4 at 1.7x the unknowns); the whole analysis at draft against normal: k_a 501.4 vs
# 501.0 N/mm (+0.08 %, stated +-2.2), k_in -0.13 %, stall -0.004 %, k_a effective 0.0 %.
mesh_quality: draft
common_length_mm: 48           # 4 teeth x 12 mm = 6 stator poles x 8 mm = 2 fast poles x 24 mm
periods: 4                     # 192 mm of active length
structural_mass_kg: 0.4        # end caps, bushings, rod end (estimate)
stator:
  poles: 6
  magnet: N48H
  concentrator: {material: AISI1010, length_mm: 1}   # 7 mm magnets between 1 mm rings
  r_inner_mm: 20.6             # 0.8 mm clearance outside the input's 0.5 mm tube
  r_outer_mm: 25
  housing: {material: Ti6Al4V, r_outer_mm: 27, length_mm: 260}
input:
  teeth: 4
  tooth: {material: AISI1010, length_mm: 7, r_inner_mm: 15.8, r_outer_mm: 19.3}   # 7 mm teeth, 5 mm spacers
  spacer: Ti6Al4V
  tube: {material: Ti6Al4V, thickness_mm: 0.5, side: outer}    # as long as the teeth stack
  stroke_mm: 5                 # fast stage +-20 mm: 200 + 40 <= 260 mm of housing
fast:
  poles: 2
  magnet: N48H
  concentrator: {material: AISI1010, length_mm: 1}   # 23 mm magnets between 1 mm rings
  r_inner_mm: 5
  r_outer_mm: 15               # 0.8 mm inner air gap to the teeth
  shaft: {material: Ti6Al4V, r_outer_mm: 5, length_mm: 200}
