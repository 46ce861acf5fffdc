# DFG benchmark 2D-1 (Schaefer & Turek 1996) on overset grids: steady flow around a cylinder in a
# channel, Re = 20, the O-grid of assembly.yaml overset on a Cartesian channel grid. The same
# units, conditions and outputs as the multi-block case (cases/dfg_2d1): c_D = cx, c_L = cy,
# Delta p = p(1.5, 2) - p(2.5, 2). cases/cylinder_overset/case_2d2.yaml is DFG 2D-2 (Re 100).
# Run: scripts/validate.sh cylinder_overset (three grids, both benchmarks), or
#   build/solver/towtank run cases/cylinder_overset/case.yaml [--connectivity daemon|inprocess]
case:
  name: cylinder_overset
  description: DFG 2D-1, cylinder in a channel, Re = 20, an O-grid overset on a Cartesian channel grid

overset:
  assembly: assembly.yaml

flow:
  reynolds: 20

boundaries:
  - {side: channel.imin, type: inlet, velocity: [1.5, 0, 0], profile: parabolic}
  - {side: channel.imax, type: outlet}
  # all other sides are no-slip walls: the channel's and the cylinder (cylinder.imin); the
  # O-grid's outer side (cylinder.imax) is overset

time:
  step: 0.05
  end: 300

solver:
  steady_tolerance: 1.0e-6
  progress_every: 200

forces: {walls: cylinder.imin, reference_length: 1, moment_centre: [2, 2, 0]}

probes:
  - {name: front, point: [1.5, 2, 0]}
  - {name: rear, point: [2.5, 2, 0]}

samples:
  - {name: wake_centreline, from: [2.5, 2, 0], to: [6, 2, 0], points: 3501}
