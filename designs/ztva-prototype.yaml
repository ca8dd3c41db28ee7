# The Z-TVA prototype of Valiente-Blanco, Perez-Diaz, Cristache (J. Sound Vib. 2018), as a
# reconstruction. Published (Table 2, section 4): 82 mm OD x 493 mm, n = 7 by design, N48H
# magnets, 1 mm AISI 1010 flux concentrators between the stator magnets, AISI 1010 teeth,
# 5 mm titanium spacers, finned titanium housing, titanium shaft, fast-stage mass 3.3 kg,
# total 9.3 kg, input stroke more than +-5 mm. Everything else is NOT published; each such
# value below says why it was chosen. Dimensions tuned to hit a published figure say "tuned".
# Set from measured figures (calibrated; data/prototype-measured.yaml gives each figure's
# role): the teeth's outer radius (tuned to the 4670 N stall force of the full device); the
# common length 98 mm (from the measured k_in and stall force, below); the fast concentrators'
# length (to cancel the fast stage's 7 mm cogging, chosen so that 45 N/mm and 18 Hz come out);
# the bore and shaft (to the 3.3 kg fast stage); the structural mass and the fins' fill (to
# 9.3 kg). With the stall force and the tooth pitch fixed, k_in ~ 2 pi F_stall / lambda_s and
# k_a ~ k_in / n^2 follow by construction: they are calibrated or derived, not predictions.
# What nothing was set from: the temperature slope, the demagnetisation margins, the cogging.
# `zgear validate` prints each figure's role.
model: tubular_gear
description: "Z-TVA prototype reconstruction (JSV 2018): n = 7, 82 mm x 493 mm, 3 x 98 mm active"
temperature_C: 15              # Table 2 gives the stall force at 15 C
temperature_range_C: [15, 95]  # the paper's use range, RT .. 95 C
scope: cell
# draft: measured against normal on this cell (bench_mesh_accuracy) forces within 2e-4,
# k_in 3.5e-4, the fast stage's local slope 2.5e-3 of a mesh refined twice, at half the
# unknowns; `--mesh coarse` is 5x faster still (forces 6e-4, local k_a ~1 %).
mesh_quality: draft
# Common length L = 98 mm (derived, BRIEF §2): the measured k_in = 2080 N/mm and stall force
# 4670 N give an input period lambda_s = 2 pi F / k ~ 14 mm = the published 5 mm spacer plus a
# 9 mm tooth; 7 teeth per L (n = 7) make L = 7 x 14 = 98 mm, the fast pole-pair pitch.
common_length_mm: 98
# 3 common lengths = 294 mm of active length: inside the 180-325 mm that reaches 4670 N in the
# 82 mm envelope (BRIEF §1), and it leaves room in 493 mm for the fast stage's travel (see
# input.stroke_mm) and for the end caps.
periods: 3
# Bearings, Teflon bushings, two end caps, rod end and fasteners: not modelled as geometry.
# Set to the rest of the published 9.3 kg total: the computed parts come to 8.383 kg (fast
# 3.300, input 1.322, stator 2.404, housing 1.357), leaving 0.917 kg, plausible for two
# titanium end caps (~0.3 kg) plus bushings, rod end and bolts.
structural_mass_kg: 0.9168
# The published teeth are laminated: the same steel, magnetically as solid (no stacking factor),
# but no azimuthal eddy currents (zgear analyze's damping skips laminated parts).
materials:
  AISI1010_laminated: {type: bh_table, table: aisi1010, density_kg_per_m3: 7870, conductivity_S_per_m: 6.5e6, laminated: true}
stator:
  # 12 poles per 98 mm: 6 pole pairs, so that teeth - p_0 = 7 - 6 = 1 fast pole pair and
  # n = 7 / (7 - 6) = 7 (the BRIEF's example for n = 7). Pole pitch 8.167 mm = a 7.167 mm
  # magnet plus the published 1 mm concentrator.
  poles: 12
  magnet: N48H
  concentrator: {material: AISI1010, length_mm: 1}   # published: 1 mm AISI 1010 rings
  # Radial: a running clearance outside the input's 0.5 mm tube (see input.tooth); 5.5 mm of
  # magnet, about two thirds of the pole pitch: the 8.2 mm poles' field
  # decays ~e-fold every 2.6 mm radially, so thicker rings add mass, not force.
  r_inner_mm: 28.5
  r_outer_mm: 34
  housing:
    material: Ti6Al4V          # published: titanium grade 5, finned
    r_outer_mm: 36             # a 2 mm wall carries the magnets
    length_mm: 493             # published overall length
    # Fins to the published 82 mm OD. Their volume fraction is not published: 0.15 (e.g.
    # 1.5 mm fins every 10 mm) keeps the total within 9.3 kg with a plausible structural mass.
    fins: {r_outer_mm: 41, fill_fraction: 0.15}
input:
  teeth: 7                     # n = 7 by design (see stator.poles)
  tooth:
    material: AISI1010_laminated  # published: laminated AISI 1010 teeth (magnetically as solid)
    length_mm: 9               # derived: 14 mm period - 5 mm published spacer
    # 4 mm radial: thick enough not to saturate at the stator's flux (~1 T over 8 mm poles into
    # 9 mm teeth), thin enough that the two gaps stay close (modulation falls with the spread).
    r_inner_mm: 23             # 1.0 mm inner air gap to the fast magnets
    # Tuned: 26.85 mm makes the full device's stall force 4714 N at 15 C (measured 4670 N;
    # `zgear analyze --scope device`; 27 mm gave 5571 N, 26 mm about 3700 N). The outer
    # magnetic gap is then 1.65 mm: the 0.5 mm tube plus 1.15 mm of running clearance.
    r_outer_mm: 26.85
  spacer: Ti6Al4V              # published: 5 mm titanium spacers (14 - 9)
  # The teeth sit in a titanium tube (published); 0.5 mm wall outside the teeth; 420 mm long
  # so that it runs through the end caps to the rod end (assumed).
  tube: {material: Ti6Al4V, thickness_mm: 0.5, side: outer, length_mm: 420}
  # Published: more than +-5 mm. 6 mm is checked to fit: the fast stage then travels
  # +-42 mm, and shaft (390.85 mm) + 2 x 42 mm = 474.9 mm <= 493 mm of housing.
  stroke_mm: 6
fast:
  poles: 2                     # 1 pole pair per 98 mm = 7 - 6: the gearing harmonic
  magnet: N48H                 # published grade for the gear's magnets
  # Fast concentrators (steel rings at the magnet junctions; not published). Without them the
  # fast stage's pull on the teeth has a 7 mm period (lambda_s / 2: 2 junctions x 7 teeth per
  # L) and ~250 N amplitude: the nominal position is then unstable, the stable points sit 3 mm
  # away with 275 N/mm local stiffness, and the effective k_a at 7 mm amplitude is 31 N/mm
  # (BRIEF §1 reports the same in two independent studies). A junction ring of length c
  # weights that harmonic roughly by sinc(c / 7 mm), which vanishes near c = 7 mm; measured
  # with draft-mesh sweeps of the fast stage (first-harmonic-14 amplitude, device N):
  # c = 5.8 mm -72, 6.4 mm +20, 7.0 mm +99: zero at 6.27 mm (tuned). The fast curve is then
  # the gearing sinusoid within ~20 N, and k_a local / effective / of the gearing harmonic
  # agree within 8 %.
  concentrator: {material: AISI1010, length_mm: 6.27}
  # Bore 9.4 mm on a titanium shaft of that radius: with the concentrators the stage would be
  # 0.09 kg over the published m_a = 3.3 kg on the first guess's 6 mm shaft; a larger bore
  # removes NdFeB where it adds least flux (near the axis) and keeps the shaft as long as the
  # stack needs.
  r_inner_mm: 9.4
  # 22 mm: 1.0 mm inner gap to the teeth (23 mm).
  r_outer_mm: 22
  shaft:
    material: Ti6Al4V          # published: titanium shaft
    r_outer_mm: 9.4
    length_mm: 390.85          # tuned: the shaft mass that brings the fast stage to 3.300 kg
