# A sphere of radius 0.5 covered by six overlapping surface patches (issue 6): the six faces of a
# cube-sphere, each reaching 4 cells past its cube edges, as six grids of the object `sphere` (so
# that each can be the others' donor), from the sphere (k_min, a wall) to a spherical container
# of radius 1.5 (k_max, a wall too). The patches' sides are overset: their outer layers take their
# values from the neighbouring patches. Where the patches' walls overlap, the forces count each
# piece of surface once (wall weights: docs/flow-solver.md, Overlapping walls).
assembly:
  name: sphere_buoyancy
  description: a sphere under six overlapping cube-sphere patches in a closed spherical tank
# The patches are alike: none is finer than another where they overlap, so no overlap
# minimisation (finer_ratio 0.01: a cell would have to be 100 times smaller to take points over);
# only the two-layer fringes are receptors.
connectivity: {finer_ratio: 0.01}
objects:
  - name: sphere
grids:
  - name: xp
    object: sphere
    generate: {kind: cube_sphere, faces: xp, overlap: 4, radius: 0.5, outer_radius: 1.5, n_face: 25, nk: 17, wall_spacing: 0}
    boundaries: {i_min: overset, i_max: overset, j_min: overset, j_max: overset, k_min: wall, k_max: wall}
  - name: xm
    object: sphere
    generate: {kind: cube_sphere, faces: xm, overlap: 4, radius: 0.5, outer_radius: 1.5, n_face: 25, nk: 17, wall_spacing: 0}
    boundaries: {i_min: overset, i_max: overset, j_min: overset, j_max: overset, k_min: wall, k_max: wall}
  - name: yp
    object: sphere
    generate: {kind: cube_sphere, faces: yp, overlap: 4, radius: 0.5, outer_radius: 1.5, n_face: 25, nk: 17, wall_spacing: 0}
    boundaries: {i_min: overset, i_max: overset, j_min: overset, j_max: overset, k_min: wall, k_max: wall}
  - name: ym
    object: sphere
    generate: {kind: cube_sphere, faces: ym, overlap: 4, radius: 0.5, outer_radius: 1.5, n_face: 25, nk: 17, wall_spacing: 0}
    boundaries: {i_min: overset, i_max: overset, j_min: overset, j_max: overset, k_min: wall, k_max: wall}
  - name: zp
    object: sphere
    generate: {kind: cube_sphere, faces: zp, overlap: 4, radius: 0.5, outer_radius: 1.5, n_face: 25, nk: 17, wall_spacing: 0}
    boundaries: {i_min: overset, i_max: overset, j_min: overset, j_max: overset, k_min: wall, k_max: wall}
  - name: zm
    object: sphere
    generate: {kind: cube_sphere, faces: zm, overlap: 4, radius: 0.5, outer_radius: 1.5, n_face: 25, nk: 17, wall_spacing: 0}
    boundaries: {i_min: overset, i_max: overset, j_min: overset, j_max: overset, k_min: wall, k_max: wall}
