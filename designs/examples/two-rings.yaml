# Two coaxial axially magnetised NdFeB rings facing like poles (they repel), plus the
# shipped steel table and a linear iron declared for illustration. The example of the
# regions-model contract: every other model is expanded into this form.
model: regions
materials:
  n48h:  {type: magnet, Br_T: 1.39, mu_rec: 1.05}
  iron:  {type: linear, mu_r: 1000}
  steel: {type: bh_table, table: aisi1010}   # a shipped table by name, or file: (relative to this file)
regions:             # everything not covered is air
  - {name: ringA, body: A, material: n48h, magnetization: +z, r: [10, 20], z: [0, 10]}
  - {name: ringB, body: B, material: n48h, magnetization: -z, r: [10, 20], z: [12, 22]}
boundary: {type: open, radius: 150}      # or {type: periodic, z: [0, 84], r_max: 60} / antiperiodic
mesh: {size: 2.0, min_size: 0.2}          # global target and refinement floor, mm
