# DFG 2D-1 / 2D-2 (Schaefer & Turek 1996) on overset grids: an O-grid around the cylinder of
# diameter 1 at (2, 2), overset on a Cartesian grid of the channel [0, 22] x [0, 4.1] (units of D).
# The O-grid matches the multi-block grid's (cases/dfg_2d1: 128 intervals around, first cell
# 0.01); the background's spacing near the cylinder is about the multi-block channel's (2/32).
assembly:
  name: cylinder_overset
  description: DFG cylinder in a channel, O-grid (r 0.5 to 1.1) overset on a Cartesian channel grid
objects:
  - name: cylinder
grids:
  - name: cylinder
    object: cylinder
    generate: {kind: cylinder_ogrid, radius: 0.5, outer_radius: 1.1, ni: 29, nj: 129, nk: 1, wall_spacing: 0.01, centre: [2, 2, 0]}
    boundaries: {i_min: wall, i_max: overset, j_min: seam, j_max: seam}
  - name: channel
    generate: {kind: box, x_min: 0, x_max: 22, y_min: 0, y_max: 4.1, ni: 181, nj: 67, nk: 1, x_spacing_start: 0.055}
    boundaries: {i_min: far_field, i_max: far_field, j_min: far_field, j_max: far_field}
