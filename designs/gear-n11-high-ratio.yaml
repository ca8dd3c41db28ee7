# A high-ratio n = 11 tubular magnetic gear (a design study, not a built device): 76 mm OD.
# 11 teeth against 10 stator pole pairs per common length leave |11 - 10| = 1 fast pole pair:
# n = 11 / (11 - 10) = 11. The common length is given through the tooth pitch here
# (11 x 12 mm = 132 mm); the teeth count is odd, so the cell is periodic over the full 132 mm.
# High ratios need many short stator poles (6.6 mm): their field reaches less far across the
# gaps, so the gaps are kept at 1 mm.
model: tubular_gear
description: "high-ratio n = 11 gear, 76 mm OD, 2 x 132 mm active"
temperature_C: 20
temperature_range_C: [20, 100]
# draft: `zgear analyze --check` moves every figure issue 9 lists (stall, k_in, k_a local,
# effective and test-like, f_n) by less than 0.2 % (the largest: k_a local +0.10 %), in 0.6 of
# normal's time; the demagnetisation margin moves +0.33 % (-567.6 against -563.6 kA/m at 100 C:
# lost either way). normal keeps the margin within 0.2 % too (-0.14 %): --mesh normal.
mesh_quality: draft
periods: 2                     # 264 mm of active length
structural_mass_kg: 0.8        # end caps, bushings, rod end (estimate)
stator:
  poles: 20                    # 6.6 mm pole pitch: 5.6 mm magnets, 1 mm concentrators
  magnet: N48H
  concentrator: {material: AISI1010, length_mm: 1}
  r_inner_mm: 30.5
  r_outer_mm: 35
  housing: {material: Ti6Al4V, r_outer_mm: 38, length_mm: 400}
input:
  teeth: 11
  tooth_pitch_mm: 12           # sets the common length: 132 mm
  tooth: {material: AISI1010, length_mm: 7.5, r_inner_mm: 25, r_outer_mm: 29}
  spacer: Ti6Al4V
  tube: {material: Ti6Al4V, thickness_mm: 0.5, side: outer, length_mm: 330}
  stroke_mm: 4                 # fast stage +-44 mm: 290 + 88 <= 400 mm of housing
fast:
  poles: 2                     # two 66 mm magnets per common length
  magnet: N48H
  r_inner_mm: 6
  r_outer_mm: 24               # 1 mm inner air gap to the teeth
  shaft: {material: Ti6Al4V, r_outer_mm: 6, length_mm: 290}
