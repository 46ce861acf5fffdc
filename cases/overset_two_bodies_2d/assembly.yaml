# Two cylinders whose near-body O-grids overlap each other, in a Cartesian background: each body
# cuts holes in the other's grid.
assembly:
  name: overset_two_bodies_2d
  description: cylinders of diameter 1 at x = -0.8 and 0.8 (gap 0.6), O-grids to r = 1.2, background 8 x 6
objects:
  - name: left
  - name: right
grids:
  - name: left
    object: left
    generate: {kind: cylinder_ogrid, radius: 0.5, outer_radius: 1.2, ni: 41, nj: 161, nk: 1, wall_spacing: 0.004, centre: [-0.8, 0, 0]}
    boundaries: {i_min: wall, i_max: overset, j_min: seam, j_max: seam}
  - name: right
    object: right
    generate: {kind: cylinder_ogrid, radius: 0.5, outer_radius: 1.2, ni: 41, nj: 161, nk: 1, wall_spacing: 0.004, centre: [0.8, 0, 0]}
    boundaries: {i_min: wall, i_max: overset, j_min: seam, j_max: seam}
  - name: background
    generate: {kind: box, x_min: -4, x_max: 4, y_min: -3, y_max: 3, ni: 201, nj: 151, nk: 1}
    boundaries: {i_min: far_field, i_max: far_field, j_min: far_field, j_max: far_field}
