# Thesis section 3.5, Fig. 3.28-3.32: a rigid ball R = 5 mm rolls three passes over a 3D
# rough aluminium surface, elastic-perfectly plastic, at 0.05, 0.5 and 5 N.
# Assumptions: a synthetic Gaussian surface of Ra 1 um (Jamari's specimens span 0.7-2 um,
# section 2.3.4), correlation length 20 um, seed 1; a 0.3 mm track. The roughness is a strip
# along the track, max(2 a, 60 um) to each side of the path, in the gap of a flat block
# (runin.models.rolling.solve); elements of 5 um (quick: 10 um). Not in the default run: its full
# resolution costs several times the quick profile (docs/performance.md).
model: rolling_contact
dimension: 3d
geometry:
  kind: sphere_on_flat
  radius: 5 mm
material:
  E: 75.2 GPa
  nu: 0.34
  yield_stress: 85.72 MPa
  hardening: none
roughness:
  kind: synthetic
  Ra: 1 um
  correlation_length: 20 um
  seed: 1
load:
  normal_force: 0.5 N
  passes: 3
motion:
  rolling_distance: 0.3 mm
sweep:
  load.normal_force: [0.05 N, 0.5 N, 5 N]
