# A cylinder of diameter 1 whose O-grid (r 0.5 to 1.5) moves at U = 1 to -x over a fixed near box
# (spacing 0.08, as oscillating_cylinder's g2) inside a far box: the near box's points change
# roles every step (scripts/validate.sh translating_cylinder).
assembly:
  name: translating_cylinder
  description: cylinder O-grid moving to -x over a Cartesian near box and a far box
objects:
  - name: cylinder
grids:
  - name: cylinder
    object: cylinder
    generate: {kind: cylinder_ogrid, radius: 0.5, outer_radius: 1.5, ni: 41, nj: 129, nk: 1, wall_spacing: 0.01, centre: [0, 0, 0]}
    boundaries: {i_min: wall, i_max: overset, j_min: seam, j_max: seam}
  - name: near
    generate: {kind: box, x_min: -10, x_max: 4, y_min: -3, y_max: 3, ni: 176, nj: 76, nk: 1}
    boundaries: {i_min: overset, i_max: overset, j_min: overset, j_max: overset}
  - name: far
    generate: {kind: box, x_min: -30, x_max: 20, y_min: -15, y_max: 15, ni: 101, nj: 61, nk: 1}
    boundaries: {i_min: far_field, i_max: far_field, j_min: far_field, j_max: far_field}
