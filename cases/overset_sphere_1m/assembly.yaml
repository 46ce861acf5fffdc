# The overset_sphere assembly at about a million points, for the protocol and connectivity
# benchmarks (scripts/benchmark_protocol.sh): a quarter on the sphere, a quarter on the
# refinement block, a half on the background.
assembly:
  name: overset_sphere_1m
  description: cube-sphere 6 x 35^3 in a 63^3 refinement box in a 79^3 background (1.0 M points)
objects:
  - name: sphere
grids:
  - name: sphere
    object: sphere
    generate: {kind: cube_sphere, radius: 0.5, outer_radius: 1.0, n_face: 35, nk: 35, wall_spacing: 0.003}
    boundaries: {k_min: wall, k_max: overset}
  - name: refinement
    object: sphere
    motion: hybrid
    follows: surge,sway,heave
    generate: {kind: box, x_min: -1.3, x_max: 1.3, y_min: -1.3, y_max: 1.3, z_min: -1.3, z_max: 1.3, ni: 63, nj: 63, nk: 63}
    boundaries: {i_min: overset, i_max: overset, j_min: overset, j_max: overset, k_min: overset, k_max: overset}
  - name: background
    generate: {kind: box, x_min: -6, x_max: 6, y_min: -6, y_max: 6, z_min: -6, z_max: 6, ni: 79, nj: 79, nk: 79}
    boundaries: {i_min: far_field, i_max: far_field, j_min: far_field, j_max: far_field, k_min: far_field, k_max: far_field}
