# The grids of assembly.yaml around a sphere that stays at the origin, in a uniform stream U = 1
# along +x (the fixed-sphere run the translating one is compared with): the same cube-sphere and
# refinement box, in a background box from 12 D upstream to 20 D downstream (the translating
# case's background as the sphere sees it at the end of its run). With the inlet 4 D upstream
# (until 2026-12-17) the fixed sphere's drag was 2.3 % higher: C_D 1.1783 instead of 1.1508.
# The near-body grids: the cube-sphere 17 x 17 points per face, 13 from the wall (first cell
# 0.01 D); the refinement box h = 0.1 D; the background h = 0.4 D. On the coarser grids of
# 2026-12-17 (9 per face, 9 from the wall, box h = 0.2 D) the drag at t = 20 was 6.2 % above
# Johnson & Patel's (C_D 1.1544; the fixed sphere 1.1508).
assembly:
  name: fixed_sphere
  description: sphere at rest in a uniform stream U = 1 along +x, Re 100, the grids of translating_sphere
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
    generate: {kind: box, x_min: -12, x_max: 20, y_min: -5, y_max: 5, z_min: -5, z_max: 5, ni: 81, nj: 27, nk: 27}
    boundaries: {i_min: far_field, i_max: far_field, j_min: far_field, j_max: far_field, k_min: far_field, k_max: far_field}
