model: tubular_gear
description: "low-cogging n = 5 gear: the prototype's cross-section and 14 mm tooth pitch, 4 x 70 mm active"
# A sibling of designs/ztva-prototype.yaml with 5 teeth, 8 stator poles (4 pole pairs) and
# 2 fast poles per 70 mm common length: n = N_s / (N_s - p0) = 5 / (5 - 4) = 5. The teeth are
# an odd count with one fast pole pair, so the fast stage's cogging on the teeth has period
# lambda_s / 2 = 7 mm as in the prototype, and the same 6.27 mm fast concentrators (measured
# there to cancel that harmonic for this cross-section) cancel it here.
temperature_C: 20
temperature_range_C: [20, 80]
scope: cell
# normal: `zgear analyze --check` (a mesh refined once, twice the samples) moves every figure by
# less than 0.2 % but the local k_a (+0.23 %: the steel corners of the teeth and the fast
# concentrators beside the inner gap, README "Speed of `analyze`"); k_a effective +0.08 %.
# At draft the local k_a moves +0.39 %.
mesh_quality: normal
common_length_mm: 70
periods: 4
structural_mass_kg: 0.8
stator:
  poles: 8
  magnet: N48H
  concentrator: {material: AISI1010, length_mm: 1}
  r_inner_mm: 28.5
  r_outer_mm: 34
  housing:
    material: Ti6Al4V
    r_outer_mm: 36
    length_mm: 420
    fins: {r_outer_mm: 41, fill_fraction: 0.15}
input:
  teeth: 5
  tooth:
    material: AISI1010
    length_mm: 9
    r_inner_mm: 23
    r_outer_mm: 26.85
  spacer: Ti6Al4V
  tube: {material: Ti6Al4V, thickness_mm: 0.5, side: outer, length_mm: 340}
  stroke_mm: 5
fast:
  poles: 2
  magnet: N48H
  concentrator: {material: AISI1010, length_mm: 6.27}
  r_inner_mm: 9.4
  r_outer_mm: 22
  shaft:
    material: Ti6Al4V
    r_outer_mm: 9.4
    length_mm: 330
