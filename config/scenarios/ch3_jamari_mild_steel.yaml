# Thesis section 3.5.5, Fig. 3.39: a rigid SiC ball (D = 6.35 mm; E = 430 GPa, nu = 0.17,
# treated as rigid) rolls five passes on a rough mild-steel flat, elastic-perfectly plastic.
# Assumptions: the load of section 5.4 (2.5 N); a synthetic Gaussian surface of Ra 0.5 um,
# correlation length 20 um, seed 2, since the measured surface is not available; a 0.3 mm
# track. The 3D rolling model of ch3_ball_rough3d (runin.models.rolling.solve); not in the default run.
model: rolling_contact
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
  passes: 5
motion:
  rolling_distance: 0.3 mm
