# A sphere of diameter 1 moving at constant speed through fluid at rest (issue 6), units of D:
# a cube-sphere grid (six blocks, r 0.5 to 1.2) that moves with the object `sphere`, in a
# refinement box that follows only its surge (a hybrid grid), in a background box along the path
# (the sphere goes from x = 0 to x = -20, ending 12 D from the background's -x side; its wake
# trails behind it, towards +x).
# assembly_fixed.yaml is the same near-body grids around a sphere that stays, in uniform flow.
# The near-body grids: the cube-sphere 17 x 17 points per face, 13 from the wall (first cell
# 0.01 D); the refinement box h = 0.1 D; the background h = 0.4 D. On the coarser grids of
# 2026-12-17 (9 per face, 9 from the wall, box h = 0.2 D) the drag at t = 20 was 6.2 % above
# Johnson & Patel's (C_D 1.1544; the fixed sphere 1.1508).
assembly:
  name: translating_sphere
  description: sphere moving at U = 1 along -x, Re 100; cube-sphere in a surge-following refinement box
objects:
  - name: sphere
grids:
  - name: sphere
    object: sphere
    generate: {kind: cube_sphere, radius: 0.5, outer_radius: 1.2, n_face: 17, nk: 13, wall_spacing: 0.01}
    boundaries: {k_min: wall, k_max: overset}
  - name: refinement
    object: sphere
    motion: hybrid
    follows: surge
    generate: {kind: box, x_min: -1.6, x_max: 3.2, y_min: -1.6, y_max: 1.6, z_min: -1.6, z_max: 1.6, ni: 49, nj: 33, nk: 33}
    boundaries: {i_min: overset, i_max: overset, j_min: overset, j_max: overset, k_min: overset, k_max: overset}
  - name: background
    generate: {kind: box, x_min: -32, x_max: 8, y_min: -5, y_max: 5, z_min: -5, z_max: 5, ni: 101, nj: 27, nk: 27}
    boundaries: {i_min: far_field, i_max: far_field, j_min: far_field, j_max: far_field, k_min: far_field, k_max: far_field}
