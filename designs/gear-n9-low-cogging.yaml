model: tubular_gear
description: "low-cogging n = 9 gear: the prototype's cross-section and 14 mm tooth pitch, 2 x 126 mm active"
# A sibling of designs/ztva-prototype.yaml with 9 teeth, 16 stator poles (8 pole pairs) and
# 2 fast poles per 126 mm common length: n = N_s / (N_s - p0) = 9 / (9 - 8) = 9. The teeth are
# an odd count with one fast pole pair, so the fast stage's cogging on the teeth has period
# lambda_s / 2 = 7 mm as in the prototype, and the same 6.27 mm fast concentrators (measured
# there to cancel that harmonic for this cross-section) cancel it here.
temperature_C: 20
temperature_range_C: [20, 80]
scope: cell
# draft: `zgear analyze --check` at draft (twenty-seventh session) moves every figure by less
# than 0.2 % (stall -0.018 %, k_in -0.013 %, k_a local -0.051 %, k_a,test -0.139 %, the
# demagnetisation margin -0.018 %) and agrees with normal within 0.1 %, in 19.5 s against 44 s.
mesh_quality: draft
# The fast stage's direct solves on coarse (thirty-second session): `--check` then moves every
# figure by less than 0.2 % (k_a local -0.139 %, fast stall -0.153 %, k_a effective -0.042 %,
# k_a,test -0.139 %, the margin -0.018 %), in 0.72 of the all-draft analysis's time; its local
# k_a 30.45 N/mm stands 0.2 % above the all-draft 30.39 (their refined runs 30.40 and ~30.37),
# within the stencil's own +-0.29. `--mesh draft` puts both stages on draft.
fast_mesh_quality: coarse
common_length_mm: 126
periods: 2
structural_mass_kg: 0.8
stator:
  poles: 16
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
  teeth: 9
  tooth:
    material: AISI1010
    length_mm: 9
    r_inner_mm: 23
    r_outer_mm: 26.85
  spacer: Ti6Al4V
  tube: {material: Ti6Al4V, thickness_mm: 0.5, side: outer, length_mm: 340}
  stroke_mm: 4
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
