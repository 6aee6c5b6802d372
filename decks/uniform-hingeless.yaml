# Uniform hingeless (cantilevered) rotating blade: the classical benchmark of Wright et al. (1982),
# also used by Bir (2009). Its nondimensional rotational speed is
#   lambda = sqrt(m Omega^2 L^4 / EIy) = sqrt(100 * 36 * 31.623^4 / 1e8) = 6.
# Units: SI throughout (m, kg, N, s), angles in degrees.
schema_version: 1
name: Uniform hingeless blade (Wright et al. 1982)
description: >-
  Uniform cantilevered blade, L = 31.623 m, Omega = 6 rad/s; axial and shear stiffnesses
  made very stiff so that only Euler-Bernoulli bending and torsion remain.
rotor:
  radius: 31.623        # m, rotation axis to blade tip (L^4 = 1.0e6 m^4)
  root_radius: 0.0      # m, blade root on the rotation axis (no hub offset)
  rpm: 57.29578         # rev/min, Omega = 6 rad/s
  root: hingeless       # all six root DOFs fixed
  pitch: 0.0            # deg, no collective pitch
mesh: auto              # element boundaries on every table row and kink, estimates from its
                        # nested half and quarter (docs/cli.md, error bounds)
sections:
  - span: 0.0           # fraction of blade length from the root (no unit); one row = uniform
    m: 100.0            # kg/m, mass per length
    Jx: 0.01            # kg m, polar mass moment of inertia per length
    Jy: 0.0             # kg m, mass moment about y (flap axis)
    Jz: 0.01            # kg m, mass moment about z (lag axis), = Jx - Jy
    EA: 1.0e13          # N, axial stiffness (very stiff)
    GAy: 1.0e13         # N, in-plane shear stiffness (very stiff)
    GAz: 1.0e13         # N, out-of-plane shear stiffness (very stiff)
    GJ: 1.0e5           # N m^2, torsional stiffness
    EIy: 1.0e8          # N m^2, flapwise bending stiffness
    EIz: 1.0e9          # N m^2, chordwise (lag) bending stiffness
    twist: 0.0          # deg, no pretwist
    cg: [0.0, 0.0]      # m, centre of mass on the reference line
