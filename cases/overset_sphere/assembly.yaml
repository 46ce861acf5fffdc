# A sphere grid in a refinement block in a background box: three levels of overset grids.
# suggar_like assemble cases/overset_sphere/assembly.yaml --dci out/sphere.h5 --vtk out/vtk
assembly:
  name: overset_sphere
  description: cube-sphere (r 0.5 to 1) in a refinement box that follows its translations, in a background box
objects:
  - name: sphere
grids:
  - name: sphere
    object: sphere
    generate: {kind: cube_sphere, radius: 0.5, outer_radius: 1.0, n_face: 21, nk: 21, wall_spacing: 0.005}
    boundaries: {k_min: wall, k_max: overset}
  - name: refinement
    object: sphere
    motion: hybrid
    follows: surge,sway,heave
    generate: {kind: box, x_min: -1.3, x_max: 1.3, y_min: -1.3, y_max: 1.3, z_min: -1.3, z_max: 1.3, ni: 37, nj: 37, nk: 37}
    boundaries: {i_min: overset, i_max: overset, j_min: overset, j_max: overset, k_min: overset, k_max: overset}
  - name: background
    generate: {kind: box, x_min: -5, x_max: 5, y_min: -5, y_max: 5, z_min: -5, z_max: 5, ni: 41, nj: 41, nk: 41}
    boundaries: {i_min: far_field, i_max: far_field, j_min: far_field, j_max: far_field, k_min: far_field, k_max: far_field}
