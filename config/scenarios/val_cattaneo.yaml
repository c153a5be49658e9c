# Validation (not a thesis case): Cattaneo's partial slip (Johnson, Contact Mechanics, 1985,
# section 7.1). A rigid cylinder pressed onto a plane-strain block, then pulled sideways by a
# tangential force Q < mu P at the approach reached: the stick zone is centred with half width
# c = b sqrt(1 - Q/(mu P)). The block is nearly incompressible (nu 0.4995, Dundurs' beta
# 0.001), so that the normal and tangential problems decouple as for two identical bodies,
# which Cattaneo's solution assumes. Coulomb friction with stick and slip (docs/method.md).
model: static_contact
dimension: plane_strain
geometry:
  kind: cylinder_on_flat
  radius: 5 mm
material:
  E: 200 GPa
  nu: 0.4995
friction: 0.3
load:
  normal_force: 100 N/mm
  traction_ratio: 0.09
sweep:
  load.traction_ratio: [0.09, 0.21]
# c is resolved to a node spacing (half an element): 40 elements per half width, over a
# fine zone no deeper than the surface needs.
mesh:
  elements_per_contact: 40
  zone_half_width: 0.055 mm
  zone_depth: 0.015 mm
quick:
  mesh.elements_per_contact: 20
