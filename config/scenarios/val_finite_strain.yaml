# Validation (not a thesis case): the full hemisphere of val_jackson_green (E/Y = 400,
# elastic-perfectly plastic, flattened by a rigid flat) under small and under finite strain
# (kinematics: the updated Lagrangian of docs/method.md), at omega* = 5, where the two must
# agree, and at omega* = 150, in the fully plastic regime, against the fit of Jackson & Green
# (J. Tribol. 127, 2005, 343-354), whose own finite-element model deforms finitely.
model: static_contact
dimension: axisymmetric
geometry:
  kind: pin_on_flat
  radius: 1 mm
  width: 1 mm
  depth: 1 mm
material:
  E: 200 GPa
  nu: 0.3
  yield_stress: 500 MPa
  hardening: none
load:
  interference_ratio: 5
sweep:
  kinematics: [small_strain, finite_strain]
  load.interference_ratio: [5, 150]
