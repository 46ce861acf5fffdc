# The sphere of case.yaml at rest in a uniform stream U = 1 along +x, on the same near-body grids
# (assembly_fixed.yaml): the run the translating sphere's drag is compared with. The stream starts
# impulsively (initial_velocity), as the translating sphere does (a ramp over 0.1).
case:
  name: fixed_sphere
  description: sphere at rest in a uniform stream, Re 100, the grids of translating_sphere

overset:
  assembly: assembly_fixed.yaml

flow:
  reynolds: 100
  initial_velocity: [1, 0, 0]

output:
  directory: output_fixed

boundaries:
  - {side: background.imin, type: inlet, velocity: [1, 0, 0]}
  - {side: background.imax, type: outlet}
  - {side: background.jmin, type: far_field, velocity: [1, 0, 0]}
  - {side: background.jmax, type: far_field, velocity: [1, 0, 0]}
  - {side: background.kmin, type: far_field, velocity: [1, 0, 0]}
  - {side: background.kmax, type: far_field, velocity: [1, 0, 0]}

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
