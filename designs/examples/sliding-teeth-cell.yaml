# A periodic cell of an axially magnetised ring array (the stator, r 10-20 mm) and two steel
# teeth (r 21-25 mm) across a 1 mm air gap. `zgear sweep ... --move teeth` slides the teeth
# through a band in the gap: the cogging force of teeth against magnets, without re-meshing.
model: regions
materials:
  n48h: {type: magnet, grade: N48H}
  steel: {type: bh_table, table: aisi1010}
regions:
  - {name: pm0, body: stator, material: n48h, magnetization: +z, r: [10, 20], z: [1, 9]}
  - {name: pm1, body: stator, material: n48h, magnetization: -z, r: [10, 20], z: [11, 19]}
  - {name: t0, body: teeth, material: steel, r: [21, 25], z: [3.5, 8.5]}
  - {name: t1, body: teeth, material: steel, r: [21, 25], z: [13.5, 18.5]}
boundary: {type: periodic, z: [0, 20], r_max: 40}
mesh: {size: 0.5, min_size: 0.06}
