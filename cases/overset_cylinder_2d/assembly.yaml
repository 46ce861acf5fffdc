# A circular cylinder's O-grid in a Cartesian background (planar, nk = 1).
# suggar_like assemble cases/overset_cylinder_2d/assembly.yaml --dci out/cylinder.h5 --vtk out/vtk
assembly:
  name: overset_cylinder_2d
  description: O-grid (r 0.5 to 1.5) around a cylinder of diameter 1 in a 12 x 8 background
objects:
  - name: cylinder
grids:
  - name: cylinder
    object: cylinder
    generate: {kind: cylinder_ogrid, radius: 0.5, outer_radius: 1.5, ni: 33, nj: 129, nk: 1, wall_spacing: 0.005}
    boundaries: {i_min: wall, i_max: overset, j_min: seam, j_max: seam}
  - name: background
    generate: {kind: box, x_min: -4, x_max: 8, y_min: -4, y_max: 4, ni: 161, nj: 107, nk: 1}
    boundaries: {i_min: far_field, i_max: far_field, j_min: far_field, j_max: far_field}
