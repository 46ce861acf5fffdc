# A child body (a flap) placed on a moving parent (a hull): the parent is displaced and turned,
# the flap turns 20 degrees about its hinge on top of that, world(flap) = world(hull) * local(flap).
assembly:
  name: overset_child_parent_2d
  description: hull cylinder (d 1.2) moved by (0.1, 0.05) and 10 degrees; a flap cylinder (d 0.3) hinged at (0.9, 0) turned 20 degrees
objects:
  - name: hull
    translation: [0.1, 0.05, 0]
    rotation_deg: [0, 0, 10]
  - name: flap
    parent: hull
    reference_point: [0.9, 0, 0]
    rotation_deg: [0, 0, 20]
grids:
  - name: hull
    object: hull
    generate: {kind: cylinder_ogrid, radius: 0.6, outer_radius: 2.2, ni: 61, nj: 193, nk: 1, wall_spacing: 0.004}
    boundaries: {i_min: wall, i_max: overset, j_min: seam, j_max: seam}
  - name: flap
    object: flap
    generate: {kind: cylinder_ogrid, radius: 0.15, outer_radius: 0.4, ni: 21, nj: 97, nk: 1, wall_spacing: 0.003, centre: [1.2, 0, 0]}
    boundaries: {i_min: wall, i_max: overset, j_min: seam, j_max: seam}
  - name: background
    generate: {kind: box, x_min: -5, x_max: 5, y_min: -4, y_max: 4, ni: 161, nj: 129, nk: 1}
    boundaries: {i_min: far_field, i_max: far_field, j_min: far_field, j_max: far_field}
