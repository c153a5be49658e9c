# Validation (not a thesis case): val_sphere_on_flat solved by the 3D solver
# (freefem/contact3d.edp, a quarter block with the symmetry planes x = 0 and y = 0), against
# the Hertz point contact: p0 and a from a least-squares Hertz fit of the nodal pressures,
# and the contact edge on the x axis, within 3 %.
model: static_contact
dimension: 3d
geometry:
  kind: sphere_on_flat
  radius: 5 mm
material:
  E: 70 GPa
  nu: 0.32
load:
  normal_force: 10 N
