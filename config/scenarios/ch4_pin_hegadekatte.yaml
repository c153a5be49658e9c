# Thesis section 4.2, Fig. 4.3-4.4, 4.10: an elastic Si3N4 pin on a Si3N4 disc (R_D = 4 mm,
# track radius 3 mm, 1 mm thick), pin wear only; axisymmetric pin on flat, the disc folded
# into the contact modulus.
# Assumptions: R_P = 0.794 mm (Fig. 4.10 prints 0.746 mm); a sliding distance of 1000 m,
# which wears the pin several times its elastic approach deep (worn-pin asymptote, eq. 2.10).
# Runs in the sliding wear loop (rules/sliding_wear.smk), which is frictionless: an
# axisymmetric pin carries no traction in one sliding direction. The friction coefficient
# acts in the 3D solves of the fresh pin beside it (rule friction_effect, runin.models.sliding_wear.friction).
# k_D = 13.5e-9 mm^3/(N m) as printed (section 4.2.2; mm^3 per N and metre of sliding).
model: sliding_wear
dimension: axisymmetric
geometry:
  kind: pin_on_flat
  radius: 0.794 mm
material:
  E: 304 GPa
  nu: 0.24
counterface:
  E: 304 GPa
  nu: 0.24
load:
  normal_force: 200 mN
friction: 0.45
wear:
  specific_wear_rate: 13.5e-9 mm^3/(N*m)
motion:
  sliding_distance: 1000 m
