# The unbounded circular cylinder at Re = 40 (steady, a closed recirculation behind it), on one
# O-grid whose seam j = 0 == nj-1 lies on the wake centreline, in units of D and U: far field
# (free stream in, p = 0 out) on the circle of radius 20, as far as the sides of Wu & Shu's 40 D
# square domain. Compared with Wu & Shu (2009): C_D = 1.565, L_w / D = 2.31
# (../shared/validation/cylinder_unbounded_wu_shu_2009.csv). At radius 50, C_D is 2 % lower.
# Run: scripts/validate.sh cylinder (three grids), or build/solver/towtank run cases/cylinder_re40/case.yaml.
case:
  name: cylinder_re40
  description: unbounded cylinder, Re = 40, O-grid, far field at 20 D

grids:
  - name: cylinder
    generate: {kind: cylinder_ogrid, radius: 0.5, outer_radius: 20, ni: 85, nj: 129, nk: 1, wall_spacing: 0.01}

flow:
  reynolds: 40

boundaries:
  - {side: imax, type: far_field, velocity: [1, 0, 0]}   # the wall imin is the default

time:
  step: 0.1
  end: 400

solver:
  steady_tolerance: 1.0e-6
  progress_every: 200

forces: {walls: imin, reference_length: 1}

samples:
  - {name: wake_centreline, from: [0.5, 0, 0], to: [6, 0, 0], points: 5501}
