# A sphere moving at constant speed U = 1 along -x through fluid at rest, Re = U D / nu = 100
# (issue 6): the drag must be the fixed sphere's in a uniform stream on the same grids (fixed.yaml;
# the two are the same flow seen from two frames, impulsive start included) within 1 %, and the
# published steady value (Johnson & Patel 1999: C_D = 1.087) within 3 %. The sphere reaches U
# over the first 0.1 (a ramp); C_D = F_x / (U^2 A / 2), A = pi D^2 / 4.
# Run: scripts/validate.sh translating_sphere (both), or scripts/run.sh cases/translating_sphere.
# Measured 2026-12-17 (docs/validation.md, translating_sphere), t = 20: C_D 1.1029, the fixed
# sphere 1.0961: +0.61 % (pass); +1.46 % of 1.087 (pass).
case:
  name: translating_sphere
  description: sphere moving at U = 1 through fluid at rest, Re 100, on moving overset grids

overset:
  assembly: assembly.yaml
  connectivity: daemon
  carrier: shm

flow:
  reynolds: 100

bodies:
  - name: sphere
    mass: 1              # not used: every degree of freedom is fixed or prescribed
    inertia: [1, 1, 1]
    surge: {mode: prescribed, motion: ramp, rate_max: -1, ramp_time: 0.1}

boundaries:
  # fluid at rest: the background's sides open at p = 0 (the sphere's walls move with their grid)
  - {side: background.imin, type: outlet}
  - {side: background.imax, type: outlet}
  - {side: background.jmin, type: outlet}
  - {side: background.jmax, type: outlet}
  - {side: background.kmin, type: outlet}
  - {side: background.kmax, type: outlet}

time:
  step: 0.05
  end: 20

solver:
  progress_every: 20

forces:
  walls: sphere_xp.kmin, sphere_xm.kmin, sphere_yp.kmin, sphere_ym.kmin, sphere_zp.kmin, sphere_zm.kmin
  reference_length: 1
  reference_area: 0.7853981634
  moment_centre: [0, 0, 0]
