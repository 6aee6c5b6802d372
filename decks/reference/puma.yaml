# bladecli rotorcraft gallery: SA 330 Research Puma main-rotor blade, rectangular-tip blade
#   (Bousman et al. 1996).
# Rotor: SA 330 (AS330) Research Puma, 4 blades, articulated, rectangular-tip blade, R = 7.49 m
#   (l_blade_radius_u).
# Source: W. G. Bousman, C. Young, F. Toulmay, N. E. Gilbert, R. C. Strawn, J. V. Miller, T. H.
#   Maier, M. Costes, P. Beaumier, "A Comparison of Lifting-Line and CFD Methods with Flight Test
#   Data from a Research Puma Helicopter", NASA TM 110421 (1996), tables as transcribed by G.
#   Quaranta and P. Masarati in MBDyn's puma example (mmorandi/MBDyn-web commit
#   c171de81df082a664e03c61d09522eb4897bf3fe, userfiles/documents/examples/puma.tar.gz:
#   puma/blade/puma_blade.m, blade.set, puma/var/puma.set), copied unchanged in tests/data/puma/
#   (PROVENANCE.md).
# Licence: GNU GPL (version 2 in the files' headers; the repository's LICENSE is version 3:
#   tests/data/puma/LICENSE).
# Hub (inboard to outboard): lag hinge at r = 0.269 m, flap hinge at r = 0.289 m; pitch bearing at
#   r = 0.432 m. rotor.hub has both hinges at their radii (blade.set). The tables start at r =
#   0.28 m, between the hinges: the elastic blade starts at the flap hinge (rotor.root_radius =
#   0.289 m, the tables interpolated there); the hub between the lag and the flap hinge is a rigid
#   link, and the tables' mass on it, 0.28 to 0.289 m (0.5256 kg), is a point mass at the blade
#   root (masses[0]; its arm about the lag hinge is then 0.02 m instead of 0.011-0.02 m: 1e-5 of
#   the static moment about the lag hinge, 5e-6 on the rigid lag frequency; about the flap hinge
#   it has no arm, as on the link). Lag damper: linear, 7000 N m s/rad on the lag hinge
#   (puma_blade.m, `linear viscous, 7000`, MBDyn's linear lag damper). No file gives hinge
#   springs: none. Pitch fixed at the blade root (rigid pitch link, as MBDyn's model; its
#   pitch-link length is marked FIXME). MBDyn models the blade from the lag hinge to the pitch
#   bearing at 0.432 m as rigid; the deck keeps the tables' stiffness from 0.289 m and no pitch
#   bearing (with a rigid link its radius changes nothing in the linear model). Following MBDyn
#   instead (root_radius 0.432 m, the bearing on the hub) would put the tables' 0.28-0.432 m mass
#   on the hub's link, which rotor.hub holds rigid and massless: lumped at the new root it moves
#   the rigid lag frequency by +1.1e-3 to +1.3e-3 (flap +6e-5 to +7.5e-5; swept and rectangular
#   tip), while the rigid blade to the bearing itself changes 1T by +0.17 to +0.21% and the other
#   modes and the lag damping at 265 rev/min by 0.13% or less (docs/reference-rotorcraft.md,
#   docs/studies/puma_checks.py).
# Speed: 267.4 rev/min, puma.set's Omega = (267.4/60)*2*pi (issue 26 names 265 rev/min; the
#   damping at both is in docs/reference-rotorcraft.md).
# Tables: blade_*_u of puma_blade.m (the rectangular-tip blade's own tables, also its centre of
#   mass: the generator reuses the rectangular tip's cg for the swept blade, this deck does not),
#   one row per station, two where a property steps.
# Axes and signs: the reference line is the feathering axis, taken as the elastic axis and the
#   quarter chord (puma_blade.m's stated assumptions). Centre of mass: the table is x/c "wrt.
#   quarter chord, positive forward"; y is forward (toward the leading edge, the direction of
#   rotation), so cg y = (x/c) x 0.537 m (l_blade_chord), z = 0. (MBDyn flips its sign because its
#   rotor turns the other way.)
# Inertia: Jx = I_Theta about the feathering axis (body.m takes the mass's m ycg^2 out of it for
#   the inertia about the centre of mass); Jz = Jx, Jy = 0 (thin section). I_Theta is 0 from 0.280
#   to 0.604 m in the table: its first non-zero value is used there (ASSUMED). Where I_Theta is
#   below the offset mass's own m cg^2 (the inertia about the centre of mass would be negative:
#   the rows at r = 7.402 m), Jx = m cg^2. Shear: GAy = GAz = EA, as MBDyn's beam.m (no table
#   gives them).
# Twist: blade_twist_u (deg, nose up positive, as the deck).
# Built by: python decks/reference/build.py (decks/reference/rotorcraft.py), which rebuilds this
#   file.
#
# Units: SI (m, kg, N, s), angles in degrees, rotor speed in rev/min.
#
schema_version: 1
name: "SA 330 Research Puma main-rotor blade, rectangular-tip blade (Bousman et al. 1996)"
description: "SA 330 Research Puma rectangular-tip blade, 4 blades, articulated, lag damper; tables of NASA TM 110421 as in MBDyn's puma example."
rotor:
  radius: 7.49                # m, l_blade_radius_u
  root_radius: 0.289          # m, the flap hinge: the elastic blade starts here
  rpm: 267.4                  # rev/min, puma.set Omega
  root: "articulated"
  hub: {hinges: [{axis: "lag", radius: 0.269, damper: 7000.0}, {axis: "flap", radius: 0.289}]}
  pitch: 0.0
  blades: 4
  kind: "rotorcraft"
  precone_origin: "root"
mesh: "auto"
sections:
  - span: 0.0
    m: 58.4
    Jx: 0.192
    Jy: 0.0
    Jz: 0.192
    EA: 569000000.0
    GAy: 569000000.0
    GAz: 569000000.0
    GJ: 840000.0
    EIy: 1780000.0
    EIz: 1780000.0
    twist: 0.0
    cg: [0.0, 0.0]
  - span: 0.043188446049
    m: 58.4
    Jx: 0.192
    Jy: 0.0
    Jz: 0.192
    EA: 569000000.0
    GAy: 569000000.0
    GAz: 569000000.0
    GJ: 840000.0
    EIy: 1780000.0
    EIz: 1780000.0
    twist: 0.0
    cg: [0.0, 0.0]
  - span: 0.043743924455
    m: 58.4
    Jx: 0.192
    Jy: 0.0
    Jz: 0.192
    EA: 569000000.0
    GAy: 569000000.0
    GAz: 569000000.0
    GJ: 840000.0
    EIy: 1616000.0
    EIz: 1616000.0
    twist: 0.0
    cg: [0.0, 0.0]
  - span: 0.044577142064
    m: 58.4
    Jx: 0.192
    Jy: 0.0
    Jz: 0.192
    EA: 569000000.0
    GAy: 569000000.0
    GAz: 569000000.0
    GJ: 840000.0
    EIy: 1370000.0
    EIz: 1370000.0
    twist: 0.0
    cg: [0.0, 0.0]
  - span: 0.044577142064
    m: 50.0
    Jx: 0.164
    Jy: 0.0
    Jz: 0.164
    EA: 569000000.0
    GAy: 569000000.0
    GAz: 569000000.0
    GJ: 840000.0
    EIy: 1370000.0
    EIz: 1370000.0
    twist: 0.0
    cg: [0.0, 0.0]
  - span: 0.06054714623
    m: 50.0
    Jx: 0.17741666666666667
    Jy: 0.0
    Jz: 0.17741666666666667
    EA: 569000000.0
    GAy: 569000000.0
    GAz: 569000000.0
    GJ: 840000.0
    EIy: 1370000.0
    EIz: 1370000.0
    twist: 0.0
    cg: [0.0, 0.0]
  - span: 0.06054714623
    m: 50.0
    Jx: 0.17741666666666667
    Jy: 0.0
    Jz: 0.17741666666666667
    EA: 569000000.0
    GAy: 569000000.0
    GAz: 569000000.0
    GJ: 2260000.0
    EIy: 1370000.0
    EIz: 1370000.0
    twist: 0.0
    cg: [0.0, 0.0]
  - span: 0.061241494237
    m: 50.0
    Jx: 0.178
    Jy: 0.0
    Jz: 0.178
    EA: 569000000.0
    GAy: 569000000.0
    GAz: 569000000.0
    GJ: 2260000.0
    EIy: 1370000.0
    EIz: 1370000.0
    twist: 0.0
    cg: [0.0, 0.0]
  - span: 0.061241494237
    m: 16.175
    Jx: 0.116
    Jy: 0.0
    Jz: 0.116
    EA: 569000000.0
    GAy: 569000000.0
    GAz: 569000000.0
    GJ: 2260000.0
    EIy: 1370000.0
    EIz: 1370000.0
    twist: 0.0
    cg: [0.0, 0.0]
  - span: 0.064574364672
    m: 16.175
    Jx: 0.13
    Jy: 0.0
    Jz: 0.13
    EA: 569000000.0
    GAy: 569000000.0
    GAz: 569000000.0
    GJ: 2260000.0
    EIy: 1370000.0
    EIz: 1370000.0
    twist: 0.0
    cg: [0.0, 0.0]
  - span: 0.064574364672
    m: 53.333
    Jx: 0.427
    Jy: 0.0
    Jz: 0.427
    EA: 569000000.0
    GAy: 569000000.0
    GAz: 569000000.0
    GJ: 2260000.0
    EIy: 1370000.0
    EIz: 1370000.0
    twist: 0.0
    cg: [0.0, 0.0]
  - span: 0.06540758228
    m: 53.333
    Jx: 0.438
    Jy: 0.0
    Jz: 0.438
    EA: 569000000.0
    GAy: 569000000.0
    GAz: 569000000.0
    GJ: 2260000.0
    EIy: 1370000.0
    EIz: 1370000.0
    twist: 0.0
    cg: [0.0, 0.0]
  - span: 0.06540758228
    m: 24.949
    Jx: 0.205
    Jy: 0.0
    Jz: 0.205
    EA: 563000000.0
    GAy: 563000000.0
    GAz: 563000000.0
    GJ: 2260000.0
    EIy: 1370000.0
    EIz: 1370000.0
    twist: 0.0
    cg: [0.0, 0.0]
  - span: 0.070962366338
    m: 24.949
    Jx: 0.24
    Jy: 0.0
    Jz: 0.24
    EA: 563000000.0
    GAy: 563000000.0
    GAz: 563000000.0
    GJ: 2260000.0
    EIy: 1370000.0
    EIz: 1370000.0
    twist: 0.0
    cg: [0.0, 0.0]
  - span: 0.070962366338
    m: 33.1
    Jx: 0.318
    Jy: 0.0
    Jz: 0.318
    EA: 563000000.0
    GAy: 563000000.0
    GAz: 563000000.0
    GJ: 2260000.0
    EIy: 1370000.0
    EIz: 1370000.0
    twist: 0.0
    cg: [0.0, 0.0]
  - span: 0.072351062352
    m: 33.1
    Jx: 0.3293888888888889
    Jy: 0.0
    Jz: 0.3293888888888889
    EA: 563000000.0
    GAy: 563000000.0
    GAz: 563000000.0
    GJ: 2260000.0
    EIy: 412000.0
    EIz: 1780000.0
    twist: 0.0
    cg: [0.0, 0.0]
  - span: 0.073739758367
    m: 33.1
    Jx: 0.34077777777777774
    Jy: 0.0
    Jz: 0.34077777777777774
    EA: 563000000.0
    GAy: 563000000.0
    GAz: 563000000.0
    GJ: 2260000.0
    EIy: 411953.488372093
    EIz: 1780000.0
    twist: 0.0
    cg: [0.0, 0.0]
  - span: 0.073739758367
    m: 33.1
    Jx: 0.34077777777777774
    Jy: 0.0
    Jz: 0.34077777777777774
    EA: 377000000.0
    GAy: 377000000.0
    GAz: 377000000.0
    GJ: 2260000.0
    EIy: 411953.488372093
    EIz: 1780000.0
    twist: 0.0
    cg: [0.0, 0.0]
  - span: 0.074850715178
    m: 33.1
    Jx: 0.34988888888888886
    Jy: 0.0
    Jz: 0.34988888888888886
    EA: 377000000.0
    GAy: 377000000.0
    GAz: 377000000.0
    GJ: 2260000.0
    EIy: 411916.27906976745
    EIz: 1780000.0
    twist: 0.0
    cg: [0.0, 0.0]
  - span: 0.074850715178
    m: 33.1
    Jx: 0.34988888888888886
    Jy: 0.0
    Jz: 0.34988888888888886
    EA: 377000000.0
    GAy: 377000000.0
    GAz: 377000000.0
    GJ: 505000.0
    EIy: 411916.27906976745
    EIz: 1780000.0
    twist: 0.0
    cg: [0.0, 0.0]
  - span: 0.07596167199
    m: 33.1
    Jx: 0.359
    Jy: 0.0
    Jz: 0.359
    EA: 377000000.0
    GAy: 377000000.0
    GAz: 377000000.0
    GJ: 505000.0
    EIy: 411879.06976744183
    EIz: 1780000.0
    twist: 0.0
    cg: [0.0, 0.0]
  - span: 0.076100541591
    m: 33.1
    Jx: 0.12
    Jy: 0.0
    Jz: 0.12
    EA: 377000000.0
    GAy: 377000000.0
    GAz: 377000000.0
    GJ: 505000.0
    EIy: 411874.4186046512
    EIz: 1780000.0
    twist: 0.0
    cg: [0.0, 0.0]
  - span: 0.076517150396
    m: 33.1
    Jx: 0.121
    Jy: 0.0
    Jz: 0.121
    EA: 377000000.0
    GAy: 377000000.0
    GAz: 377000000.0
    GJ: 505000.0
    EIy: 411860.4651162791
    EIz: 1780000.0
    twist: 0.0
    cg: [0.0, 0.0]
  - span: 0.076517150396
    m: 22.4
    Jx: 0.082
    Jy: 0.0
    Jz: 0.082
    EA: 377000000.0
    GAy: 377000000.0
    GAz: 377000000.0
    GJ: 505000.0
    EIy: 411860.4651162791
    EIz: 1780000.0
    twist: 0.0
    cg: [0.0, 0.0]
  - span: 0.081099847243
    m: 22.4
    Jx: 0.08927118644067798
    Jy: 0.0
    Jz: 0.08927118644067798
    EA: 377000000.0
    GAy: 377000000.0
    GAz: 377000000.0
    GJ: 505000.0
    EIy: 411706.9767441861
    EIz: 1780000.0
    twist: 0.0
    cg: [0.0, 0.0]
  - span: 0.081099847243
    m: 22.4
    Jx: 0.08927118644067798
    Jy: 0.0
    Jz: 0.08927118644067798
    EA: 569000000.0
    GAy: 569000000.0
    GAz: 569000000.0
    GJ: 505000.0
    EIy: 411706.9767441861
    EIz: 1780000.0
    twist: 0.0
    cg: [0.0, 0.0]
  - span: 0.093875850576
    m: 22.4
    Jx: 0.10954237288135595
    Jy: 0.0
    Jz: 0.10954237288135595
    EA: 569000000.0
    GAy: 569000000.0
    GAz: 569000000.0
    GJ: 505000.0
    EIy: 411279.06976744183
    EIz: 1780000.0
    twist: 0.0
    cg: [0.0, 0.0]
  - span: 0.093875850576
    m: 22.4
    Jx: 0.10954237288135595
    Jy: 0.0
    Jz: 0.10954237288135595
    EA: 550000000.0
    GAy: 550000000.0
    GAz: 550000000.0
    GJ: 505000.0
    EIy: 411279.06976744183
    EIz: 1780000.0
    twist: 0.0
    cg: [0.0, 0.0]
  - span: 0.101097069851
    m: 22.4
    Jx: 0.121
    Jy: 0.0
    Jz: 0.121
    EA: 550000000.0
    GAy: 550000000.0
    GAz: 550000000.0
    GJ: 505000.0
    EIy: 411037.20930232556
    EIz: 1780000.0
    twist: 0.0
    cg: [0.0, 0.0]
  - span: 0.101097069851
    m: 22.4
    Jx: 0.121
    Jy: 0.0
    Jz: 0.121
    EA: 550000000.0
    GAy: 550000000.0
    GAz: 550000000.0
    GJ: 85000.0
    EIy: 411037.20930232556
    EIz: 1780000.0
    twist: 0.0
    cg: [0.0, 0.0]
  - span: 0.104291070685
    m: 22.4
    Jx: 0.098
    Jy: 0.0
    Jz: 0.098
    EA: 550000000.0
    GAy: 550000000.0
    GAz: 550000000.0
    GJ: 85000.0
    EIy: 410930.23255813954
    EIz: 1780000.0
    twist: 0.0
    cg: [0.0, 0.0]
  - span: 0.104291070685
    m: 17.11
    Jx: 0.075
    Jy: 0.0
    Jz: 0.075
    EA: 474000000.0
    GAy: 474000000.0
    GAz: 474000000.0
    GJ: 85000.0
    EIy: 410930.23255813954
    EIz: 1780000.0
    twist: 0.0
    cg: [0.0, 0.0]
  - span: 0.11054020275
    m: 17.11
    Jx: 0.04
    Jy: 0.0
    Jz: 0.04
    EA: 474000000.0
    GAy: 474000000.0
    GAz: 474000000.0
    GJ: 85000.0
    EIy: 410720.93023255817
    EIz: 1780000.0
    twist: 0.0
    cg: [0.0, 0.0]
  - span: 0.114011942786
    m: 17.11
    Jx: 0.04
    Jy: 0.0
    Jz: 0.04
    EA: 474000000.0
    GAy: 474000000.0
    GAz: 474000000.0
    GJ: 85000.0
    EIy: 410604.6511627907
    EIz: 1780000.0
    twist: 0.0
    cg: [0.0, 0.0]
  - span: 0.114011942786
    m: 11.225
    Jx: 0.026
    Jy: 0.0
    Jz: 0.026
    EA: 474000000.0
    GAy: 474000000.0
    GAz: 474000000.0
    GJ: 85000.0
    EIy: 410604.6511627907
    EIz: 1780000.0
    twist: 0.0
    cg: [0.0, 0.0]
  - span: 0.114150812387
    m: 11.225
    Jx: 0.026
    Jy: 0.0
    Jz: 0.026
    EA: 474000000.0
    GAy: 474000000.0
    GAz: 474000000.0
    GJ: 85000.0
    EIy: 410600.0
    EIz: 1780000.0
    twist: 0.0
    cg: [0.0, 0.0]
  - span: 0.114150812387
    m: 11.225
    Jx: 0.026
    Jy: 0.0
    Jz: 0.026
    EA: 374000000.0
    GAy: 374000000.0
    GAz: 374000000.0
    GJ: 85000.0
    EIy: 410600.0
    EIz: 1780000.0
    twist: 0.0
    cg: [0.0, 0.0]
  - span: 0.132064990973
    m: 11.225
    Jx: 0.026
    Jy: 0.0
    Jz: 0.026
    EA: 374000000.0
    GAy: 374000000.0
    GAz: 374000000.0
    GJ: 85000.0
    EIy: 410000.0
    EIz: 1780000.0
    twist: 0.0
    cg: [0.0, 0.0]
  - span: 0.133453686988
    m: 11.225
    Jx: 0.026
    Jy: 0.0
    Jz: 0.026
    EA: 374000000.0
    GAy: 374000000.0
    GAz: 374000000.0
    GJ: 85000.0
    EIy: 81000.0
    EIz: 1530000.0
    twist: 0.0
    cg: [0.0, 0.0]
  - span: 0.134842383002
    m: 11.225
    Jx: 0.026
    Jy: 0.0
    Jz: 0.026
    EA: 374000000.0
    GAy: 374000000.0
    GAz: 374000000.0
    GJ: 85000.0
    EIy: 81000.0
    EIz: 1529851.2396694215
    twist: 0.0
    cg: [0.0, 0.0]
  - span: 0.134842383002
    m: 7.15
    Jx: 0.017
    Jy: 0.0
    Jz: 0.017
    EA: 170000000.0
    GAy: 170000000.0
    GAz: 170000000.0
    GJ: 85000.0
    EIy: 81000.0
    EIz: 1529851.2396694215
    twist: 0.0
    cg: [0.0, 0.0]
  - span: 0.195528398833
    m: 7.15
    Jx: 0.03413725490196078
    Jy: 0.0
    Jz: 0.03413725490196078
    EA: 169000000.0
    GAy: 169000000.0
    GAz: 169000000.0
    GJ: 85000.0
    EIy: 81000.0
    EIz: 1523350.4132231404
    twist: 0.0
    cg: [0.0, 0.0]
  - span: 0.20386057492
    m: 7.15
    Jx: 0.03649019607843136
    Jy: 0.0
    Jz: 0.03649019607843136
    EA: 165000000.0
    GAy: 165000000.0
    GAz: 165000000.0
    GJ: 85000.0
    EIy: 81000.0
    EIz: 1522457.8512396694
    twist: 0.0
    cg: [0.0, 0.0]
  - span: 0.205665879739
    m: 7.15
    Jx: 0.037
    Jy: 0.0
    Jz: 0.037
    EA: 165634146.34146342
    GAy: 165634146.34146342
    GAz: 165634146.34146342
    GJ: 85000.0
    EIy: 81000.0
    EIz: 1522264.4628099173
    twist: -0.005200000000000045
    cg: [0.0, 0.0]
  - span: 0.205665879739
    m: 7.15
    Jx: 0.087
    Jy: 0.0
    Jz: 0.087
    EA: 165634146.34146342
    GAy: 165634146.34146342
    GAz: 165634146.34146342
    GJ: 85000.0
    EIy: 81000.0
    EIz: 1522264.4628099173
    twist: -0.005200000000000045
    cg: [0.0, 0.0]
  - span: 0.220941535898
    m: 8.822564102564101
    Jx: 0.10768376068376066
    Jy: 0.0
    Jz: 0.10768376068376066
    EA: 171000000.0
    GAy: 171000000.0
    GAz: 171000000.0
    GJ: 85000.0
    EIy: 81000.0
    EIz: 1520628.0991735538
    twist: -0.04919999999999996
    cg: [0.0, 0.0]
  - span: 0.221913623108
    m: 8.929
    Jx: 0.109
    Jy: 0.0
    Jz: 0.109
    EA: 170971774.19354838
    GAy: 170971774.19354838
    GAz: 170971774.19354838
    GJ: 85000.0
    EIy: 81000.0
    EIz: 1520523.9669421487
    twist: -0.052000000000000005
    cg: [0.0, 0.0]
  - span: 0.221913623108
    m: 8.929
    Jx: 0.109
    Jy: 0.0
    Jz: 0.109
    EA: 170971774.19354838
    GAy: 170971774.19354838
    GAz: 170971774.19354838
    GJ: 85000.0
    EIy: 81000.0
    EIz: 1520523.9669421487
    twist: -0.052000000000000005
    cg: [-0.005370000000000001, 0.0]
  - span: 0.238577975281
    m: 8.929
    Jx: 0.109
    Jy: 0.0
    Jz: 0.109
    EA: 170487903.22580644
    GAy: 170487903.22580644
    GAz: 170487903.22580644
    GJ: 85000.0
    EIy: 81000.0
    EIz: 1518738.8429752067
    twist: -0.1
    cg: [-0.005370000000000001, 0.0]
  - span: 0.255381197056
    m: 8.929
    Jx: 0.109
    Jy: 0.0
    Jz: 0.109
    EA: 170000000.0
    GAy: 170000000.0
    GAz: 170000000.0
    GJ: 85000.0
    EIy: 81000.0
    EIz: 1516938.8429752067
    twist: -0.19679999999999997
    cg: [-0.005370000000000001, 0.0]
  - span: 0.273295375642
    m: 8.929
    Jx: 0.109
    Jy: 0.0
    Jz: 0.109
    EA: 153660000.0
    GAy: 153660000.0
    GAz: 153660000.0
    GJ: 85000.0
    EIy: 81000.0
    EIz: 1515019.8347107437
    twist: -0.3
    cg: [-0.005370000000000001, 0.0]
  - span: 0.276211637273
    m: 8.929
    Jx: 0.109
    Jy: 0.0
    Jz: 0.109
    EA: 151000000.0
    GAy: 151000000.0
    GAz: 151000000.0
    GJ: 85000.0
    EIy: 81000.0
    EIz: 1514707.438016529
    twist: -0.32662799999999986
    cg: [-0.005370000000000001, 0.0]
  - span: 0.308012776003
    m: 8.929
    Jx: 0.109
    Jy: 0.0
    Jz: 0.109
    EA: 150537685.06056526
    GAy: 150537685.06056526
    GAz: 150537685.06056526
    GJ: 85000.0
    EIy: 81000.0
    EIz: 1511300.826446281
    twist: -0.617
    cg: [-0.005370000000000001, 0.0]
  - span: 0.342730176364
    m: 8.929
    Jx: 0.109
    Jy: 0.0
    Jz: 0.109
    EA: 150032974.4279946
    GAy: 150032974.4279946
    GAz: 150032974.4279946
    GJ: 85000.0
    EIy: 81000.0
    EIz: 1507581.8181818181
    twist: -0.983
    cg: [-0.005370000000000001, 0.0]
  - span: 0.377447576725
    m: 8.929
    Jx: 0.109
    Jy: 0.0
    Jz: 0.109
    EA: 149528263.79542395
    GAy: 149528263.79542395
    GAz: 149528263.79542395
    GJ: 85000.0
    EIy: 81000.0
    EIz: 1503862.8099173554
    twist: -1.283
    cg: [-0.005370000000000001, 0.0]
  - span: 0.412164977087
    m: 8.929
    Jx: 0.109
    Jy: 0.0
    Jz: 0.109
    EA: 149023553.1628533
    GAy: 149023553.1628533
    GAz: 149023553.1628533
    GJ: 85000.0
    EIy: 81000.0
    EIz: 1500143.8016528925
    twist: -1.6
    cg: [-0.005370000000000001, 0.0]
  - span: 0.446882377448
    m: 8.929
    Jx: 0.109
    Jy: 0.0
    Jz: 0.109
    EA: 148518842.53028265
    GAy: 148518842.53028265
    GAz: 148518842.53028265
    GJ: 85000.0
    EIy: 81000.0
    EIz: 1496424.7933884298
    twist: -1.867
    cg: [-0.005370000000000001, 0.0]
  - span: 0.688932092765
    m: 8.929
    Jx: 0.109
    Jy: 0.0
    Jz: 0.109
    EA: 145000000.0
    GAy: 145000000.0
    GAz: 145000000.0
    GJ: 85000.0
    EIy: 81000.0
    EIz: 1470495.867768595
    twist: -3.7259887272727275
    cg: [-0.005370000000000001, 0.0]
  - span: 0.765310373559
    m: 8.929
    Jx: 0.109
    Jy: 0.0
    Jz: 0.109
    EA: 144000000.0
    GAy: 144000000.0
    GAz: 144000000.0
    GJ: 85000.0
    EIy: 81000.0
    EIz: 1462314.0495867769
    twist: -4.312588727272727
    cg: [-0.005370000000000001, 0.0]
  - span: 0.808359950007
    m: 8.929
    Jx: 0.109
    Jy: 0.0
    Jz: 0.109
    EA: 143000000.0
    GAy: 143000000.0
    GAz: 143000000.0
    GJ: 85000.0
    EIy: 81000.0
    EIz: 1457702.479338843
    twist: -4.643217818181819
    cg: [-0.005370000000000001, 0.0]
  - span: 0.828773781419
    m: 8.929
    Jx: 0.109
    Jy: 0.0
    Jz: 0.109
    EA: 143000000.0
    GAy: 143000000.0
    GAz: 143000000.0
    GJ: 85000.0
    EIy: 81000.0
    EIz: 1455515.7024793387
    twist: -4.8
    cg: [-0.005370000000000001, 0.0]
  - span: 0.941674767393
    m: 8.929
    Jx: 0.109
    Jy: 0.0
    Jz: 0.109
    EA: 143000000.0
    GAy: 143000000.0
    GAz: 143000000.0
    GJ: 85000.0
    EIy: 81000.0
    EIz: 1443421.4876033058
    twist: -5.668386861313869
    cg: [-0.005370000000000001, 0.0]
  - span: 0.941674767393
    m: 12.754
    Jx: 0.156
    Jy: 0.0
    Jz: 0.156
    EA: 143000000.0
    GAy: 143000000.0
    GAz: 143000000.0
    GJ: 85000.0
    EIy: 81000.0
    EIz: 1443421.4876033058
    twist: -5.668386861313869
    cg: [0.01611, 0.0]
  - span: 0.96542146924
    m: 12.754
    Jx: 0.156
    Jy: 0.0
    Jz: 0.156
    EA: 143000000.0
    GAy: 143000000.0
    GAz: 143000000.0
    GJ: 85000.0
    EIy: 81000.0
    EIz: 1440877.685950413
    twist: -5.851036496350364
    cg: [0.01611, 0.0]
  - span: 0.96542146924
    m: 12.754
    Jx: 0.156
    Jy: 0.0
    Jz: 0.156
    EA: 143000000.0
    GAy: 143000000.0
    GAz: 143000000.0
    GJ: 87000.0
    EIy: 81000.0
    EIz: 1440877.685950413
    twist: -5.851036496350364
    cg: [0.01611, 0.0]
  - span: 0.973614775726
    m: 12.754
    Jx: 0.156
    Jy: 0.0
    Jz: 0.156
    EA: 143000000.0
    GAy: 143000000.0
    GAz: 143000000.0
    GJ: 87000.0
    EIy: 81000.0
    EIz: 1440000.0
    twist: -5.914055961070559
    cg: [0.01611, 0.0]
  - span: 0.97500347174
    m: 12.754
    Jx: 0.156
    Jy: 0.0
    Jz: 0.156
    EA: 143000000.0
    GAy: 143000000.0
    GAz: 143000000.0
    GJ: 87000.0
    EIy: 82000.0
    EIz: 715000.0
    twist: -5.924737226277371
    cg: [0.01611, 0.0]
  - span: 0.980558255798
    m: 12.754
    Jx: 0.156
    Jy: 0.0
    Jz: 0.156
    EA: 143000000.0
    GAy: 143000000.0
    GAz: 143000000.0
    GJ: 87000.0
    EIy: 82000.0
    EIz: 715000.0
    twist: -5.967462287104622
    cg: [0.01611, 0.0]
  - span: 0.980558255798
    m: 12.754
    Jx: 0.156
    Jy: 0.0
    Jz: 0.156
    EA: 161000000.0
    GAy: 161000000.0
    GAz: 161000000.0
    GJ: 87000.0
    EIy: 82000.0
    EIz: 715000.0
    twist: -5.967462287104622
    cg: [0.01611, 0.0]
  - span: 0.985002083044
    m: 12.754
    Jx: 0.156
    Jy: 0.0
    Jz: 0.156
    EA: 161000000.0
    GAy: 161000000.0
    GAz: 161000000.0
    GJ: 87000.0
    EIy: 82000.0
    EIz: 715000.0
    twist: -6.001642335766423
    cg: [0.01611, 0.0]
  - span: 0.985002083044
    m: 12.754
    Jx: 0.156
    Jy: 0.0
    Jz: 0.156
    EA: 116000000.0
    GAy: 116000000.0
    GAz: 116000000.0
    GJ: 87000.0
    EIy: 82000.0
    EIz: 715000.0
    twist: -6.001642335766423
    cg: [0.01611, 0.0]
  - span: 0.986113039856
    m: 12.754
    Jx: 0.156
    Jy: 0.0
    Jz: 0.156
    EA: 116000000.0
    GAy: 116000000.0
    GAz: 116000000.0
    GJ: 87000.0
    EIy: 82000.0
    EIz: 715000.0
    twist: -6.010187347931873
    cg: [0.01611, 0.0]
  - span: 0.986113039856
    m: 34.6
    Jx: 0.337
    Jy: 0.0
    Jz: 0.337
    EA: 116000000.0
    GAy: 116000000.0
    GAz: 116000000.0
    GJ: 87000.0
    EIy: 82000.0
    EIz: 715000.0
    twist: -6.010187347931873
    cg: [0.078939, 0.0]
  - span: 0.987779475073
    m: 34.6
    Jx: 0.2156052539466
    Jy: 0.0
    Jz: 0.2156052539466
    EA: 116000000.0
    GAy: 116000000.0
    GAz: 116000000.0
    GJ: 87000.0
    EIy: 82000.0
    EIz: 715000.0
    twist: -6.023004866180049
    cg: [0.078939, 0.0]
  - span: 0.987779475073
    m: 6.93
    Jx: 0.067
    Jy: 0.0
    Jz: 0.067
    EA: 116000000.0
    GAy: 116000000.0
    GAz: 116000000.0
    GJ: 87000.0
    EIy: 82000.0
    EIz: 715000.0
    twist: -6.023004866180049
    cg: [0.0, 0.0]
  - span: 0.992223302319
    m: 6.93
    Jx: 0.067
    Jy: 0.0
    Jz: 0.067
    EA: 116000000.0
    GAy: 116000000.0
    GAz: 116000000.0
    GJ: 87000.0
    EIy: 82000.0
    EIz: 715000.0
    twist: -6.057184914841849
    cg: [0.0, 0.0]
  - span: 0.992223302319
    m: 6.93
    Jx: 0.118
    Jy: 0.0
    Jz: 0.118
    EA: 116000000.0
    GAy: 116000000.0
    GAz: 116000000.0
    GJ: 87000.0
    EIy: 82000.0
    EIz: 715000.0
    twist: -6.057184914841849
    cg: [0.0, 0.0]
  - span: 1.0
    m: 6.93
    Jx: 0.118
    Jy: 0.0
    Jz: 0.118
    EA: 116000000.0
    GAy: 116000000.0
    GAz: 116000000.0
    GJ: 87000.0
    EIy: 82000.0
    EIz: 715000.0
    twist: -6.117
    cg: [0.0, 0.0]
masses:
  - span: 0.0
    m: 0.5256
