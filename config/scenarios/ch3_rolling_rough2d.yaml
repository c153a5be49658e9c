# Thesis section 3.4, Fig. 3.14-3.27: a rigid cylinder rolls three passes over a 2D row of
# cylindrical asperities (height 0.2 mm, radius 0.24 mm, pitch 0.5 mm) on the hardening
# aluminium, omega* = 1, 3, 6, 9.
# Assumptions: the cylinder radius is 4.76 mm (section 3.2.1; section 3.4.1 says diameter);
# omega_c is the cylinder-on-flat value of Table 3.3 (Fig. 3.19 fits it), the approach is
# measured from the summit plane; the track is one pitch, valley to valley over the middle
# asperity (x = 0), whose profile, stress and plastic strain are the results; the element
# size resolves the contact of one asperity (R' = 0.2285 mm). Not in the default run.
model: rolling_contact
dimension: plane_strain
geometry:
  kind: cylinder_on_flat
  radius: 4.76 mm
  width: 20 mm
  depth: 10 mm
material:
  E: 70 GPa
  nu: 0.32
  yield_stress: 270 MPa
  hardening:
    table: [[0.0, 270 MPa], [0.01, 290 MPa], [0.05, 310 MPa], [0.2, 330 MPa]]
roughness:
  kind: artificial
  shape: cylindrical
  height: 0.2 mm
  radius: 0.24 mm
  pitch: 0.5 mm
load:
  interference_ratio: 1
  passes: 3
motion:
  rolling_distance: 0.5 mm
sweep:
  load.interference_ratio: [1, 3, 6, 9]
reference:
  thesis_running_in_end_passes: 2
