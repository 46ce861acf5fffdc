# A cylinder oscillating in line in fluid at rest (Duetsch, Durst, Becker & Lienhart 1998, J. Fluid
# Mech. 360), units of D: an O-grid around the cylinder of diameter 1 (moves with the object
# `cylinder`, whose motion the case file prescribes), overset on a fine Cartesian box around its
# path, overset on a coarse box to 20 D away. Grid 1 of scripts/validate.sh oscillating_cylinder
# (65 points around, first cell 0.02 D; inner box h = 0.16 D, outer box h = 0.8 D): the default case of scripts/run.sh.
assembly:
  name: oscillating_cylinder
  description: in-line oscillating cylinder, O-grid (r 0.5 to 1.5) over a near box and a far box
objects:
  - name: cylinder
grids:
  - name: cylinder
    object: cylinder
    generate: {kind: cylinder_ogrid, radius: 0.5, outer_radius: 1.5, ni: 21, nj: 65, nk: 1, wall_spacing: 0.02, centre: [0, 0, 0]}
    boundaries: {i_min: wall, i_max: overset, j_min: seam, j_max: seam}
  - name: near
    generate: {kind: box, x_min: -4, x_max: 4, y_min: -3, y_max: 3, ni: 51, nj: 38, nk: 1}
    boundaries: {i_min: overset, i_max: overset, j_min: overset, j_max: overset}
  - name: far
    generate: {kind: box, x_min: -20, x_max: 20, y_min: -15, y_max: 15, ni: 51, nj: 38, nk: 1}
    boundaries: {i_min: far_field, i_max: far_field, j_min: far_field, j_max: far_field}
