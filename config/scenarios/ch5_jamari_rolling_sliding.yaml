# Thesis section 5.4.1, Fig. 5.22: a SiC ball (D = 6.35 mm, rigid here: the plastic worn
# body rules out the contact-modulus reduction) on rough mild steel, 2.5 N, sum velocity
# 7 mm/s, slip 2.98 %, dry; plastic deformation and mild wear together, 40 cycles.
# Assumptions (not given): k_D = 1e-6 mm^3/(N m), no friction traction, a synthetic
# Gaussian surface of Ra 0.5 um (correlation length 20 um, seed 2) for the missing
# measurement (Appendix C); sigma_Y = 1.183 GPa as section 3.5.5 assumes. Each of the 40
# cycles is one rolling pass over a 0.15 mm track (not given), whose every step wears the
# strip by k_D p slip dx (runin.models.rolling.solve: the 3D rolling model of ch3_jamari_mild_steel with
# wear); the assumed k_D wears far less than the plastic flattening. Not in the default run.
model: rolling_sliding_wear
dimension: 3d
geometry:
  kind: sphere_on_flat
  radius: 3.175 mm
material:
  E: 210 GPa
  nu: 0.3
  yield_stress: 1.183 GPa
  hardness: 3.55 GPa
  hardening: none
counterface: rigid
roughness:
  kind: synthetic
  Ra: 0.5 um
  correlation_length: 20 um
  seed: 2
load:
  normal_force: 2.5 N
motion:
  rolling_distance: 0.15 mm
  velocity_1: 3.55294 mm/s  # v1 + v2 = 7 mm/s with slip = (v1 - v2) / v1
  slip: 0.0298
  revolutions: 40
wear:
  specific_wear_rate: 1e-6 mm^3/(N*m)
