# DFG benchmark 2D-2 (Schaefer & Turek 1996) on overset grids: periodic vortex shedding behind a
# cylinder in a channel, Re = 100, on the grids of assembly.yaml (the O-grid overset on a
# Cartesian channel grid). As cases/dfg_2d2: from rest, dt 0.01 to t = 60; the lift's periods
# after t = 30 give St = f D / U_mean, and Delta p = p(1.5, 2) - p(2.5, 2) half a period after a
# lift maximum. Run: build/solver/towtank run cases/cylinder_overset/case_2d2.yaml, then
#   scripts/cylinder_figures.py shedding cases/cylinder_overset/output_2d2 --from 30
case:
  name: cylinder_overset_2d2
  description: DFG 2D-2, cylinder in a channel, Re = 100, an O-grid overset on a Cartesian channel grid

overset:
  assembly: assembly.yaml

flow:
  reynolds: 100

boundaries:
  - {side: channel.imin, type: inlet, velocity: [1.5, 0, 0], profile: parabolic}
  - {side: channel.imax, type: outlet}

time:
  step: 0.01
  end: 60

solver:
  progress_every: 500

output:
  directory: output_2d2

forces: {walls: cylinder.imin, reference_length: 1, moment_centre: [2, 2, 0]}

probes:
  - {name: front, point: [1.5, 2, 0]}
  - {name: rear, point: [2.5, 2, 0]}
