# Uniform articulated blade with hinge offset e = root_radius / radius = 0.25 / 5.0 = 0.05.
# For a stiff blade the rigid modes are flap nu^2 = 1 + 3e/(2(1-e)) and lag nu^2 = 3e/(2(1-e)).
# Units: SI throughout (m, kg, N, s), angles in degrees.
schema_version: 1
name: Uniform articulated blade (e = 0.05)
rotor:
  radius: 5.0           # m, rotation axis to blade tip
  root_radius: 0.25     # m, rotation axis to the flap and lag hinges (e = 0.05)
  rpm: 300.0            # rev/min, Omega = 31.416 rad/s
  root: articulated     # flap (ry) and lag (rz) rotations free, the rest fixed
  pitch: 0.0            # deg, no collective pitch
mesh: auto              # element boundaries on every table row and kink, estimates from its
                        # nested half and quarter (docs/cli.md, error bounds)
sections:
  - span: 0.0           # fraction of blade length from the root (no unit); one row = uniform
    m: 10.0             # kg/m, mass per length
    Jx: 0.05            # kg m, polar mass moment of inertia per length
    Jy: 0.0             # kg m, mass moment about y (flap axis)
    Jz: 0.05            # kg m, mass moment about z (lag axis), = Jx - Jy
    EA: 1.0e11          # N, axial stiffness (very stiff)
    GAy: 1.0e11         # N, in-plane shear stiffness (very stiff)
    GAz: 1.0e11         # N, out-of-plane shear stiffness (very stiff)
    GJ: 1.0e5           # N m^2, torsional stiffness
    EIy: 1.0e5          # N m^2, flapwise bending stiffness
    EIz: 1.0e6          # N m^2, chordwise (lag) bending stiffness
    twist: 0.0          # deg, no pretwist
    cg: [0.0, 0.0]      # m, centre of mass on the reference line
