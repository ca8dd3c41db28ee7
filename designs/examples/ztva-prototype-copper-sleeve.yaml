# The prototype (designs/ztva-prototype.yaml: its comments say where each value comes from)
# with a damping element (issue 12): a 0.5 mm copper sleeve lining the stator bore. Copper is
# magnetically air, so the field and the forces stay the prototype's; the sleeve's eddy
# currents add to c_a (zgear analyze reports its share under damping.by_region as
# stator_sleeve) and its mass to the stator. The running clearance between the input's tube
# and the stator drops from 1.15 to 0.65 mm. A sleeve on the fast magnets instead
# (fast: sleeve: ...) rides with the fast stage and adds to m_a, lowering f_n.
model: tubular_gear
description: "Z-TVA prototype reconstruction with a 0.5 mm copper sleeve lining the stator bore (a damping element)"
temperature_C: 15
temperature_range_C: [15, 95]
scope: cell
mesh_quality: draft
common_length_mm: 98
periods: 3
structural_mass_kg: 0.9168
materials:
  AISI1010_laminated: {type: bh_table, table: aisi1010, density_kg_per_m3: 7870, conductivity_S_per_m: 6.5e6, laminated: true}
stator:
  poles: 12
  magnet: N48H
  concentrator: {material: AISI1010, length_mm: 1}
  r_inner_mm: 28.5
  sleeve: {material: copper, thickness_mm: 0.5}   # 1.15 mm clearance to the tube -> 0.65 mm
  r_outer_mm: 34
  housing:
    material: Ti6Al4V
    r_outer_mm: 36
    length_mm: 493
    fins: {r_outer_mm: 41, fill_fraction: 0.15}
input:
  teeth: 7
  tooth:
    material: AISI1010_laminated
    length_mm: 9
    r_inner_mm: 23
    r_outer_mm: 26.85
  spacer: Ti6Al4V
  tube: {material: Ti6Al4V, thickness_mm: 0.5, side: outer, length_mm: 420}
  stroke_mm: 6
fast:
  poles: 2
  magnet: N48H
  concentrator: {material: AISI1010, length_mm: 6.27}
  r_inner_mm: 9.4
  r_outer_mm: 22
  shaft:
    material: Ti6Al4V
    r_outer_mm: 9.4
    length_mm: 390.85
