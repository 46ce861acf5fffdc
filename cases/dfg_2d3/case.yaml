# DFG 2D-3 (Schaefer & Turek 1996): the 2D-1 channel and cylinder with an inflow that rises and
# falls, U(t) = 1.5 sin(pi t_s / 8) at the peak of the parabola, t_s in [0, 8] seconds. In units
# of D = 0.1 m and the largest mean inflow 1 m/s: Re = 100 at the peak, t = 10 t_s in [0, 80].
# Compared with the reference values in ../shared/validation/schaefer_turek_dfg_cylinder_benchmark.csv
# (c_D max 2.9509 at t_s = 3.936, quoted from John & Rang).
# Run: scripts/validate.sh dfg_2d3 (two grids), or build/solver/towtank run cases/dfg_2d3/case.yaml.
case:
  name: dfg_2d3
  description: DFG 2D-3, cylinder in a channel, inflow 1.5 sin(pi t / 8), five point-matched blocks

grids:
  - name: dfg
    generate: {kind: dfg_channel, quarter: 32, radial: 25, wall_spacing: 0.01, wake: 97}

flow:
  reynolds: 100

boundaries:
  - {side: dfg_left.imin, type: inlet, profile: function, u: "4 * 1.5 * y * (4.1 - y) / 4.1^2 * sin(_pi * t / 80)"}
  - {side: dfg_right.imax, type: outlet}

time:
  step: 0.01
  end: 80

solver:
  progress_every: 500

forces: {walls: dfg_ogrid.imin, reference_length: 1, moment_centre: [2, 2, 0]}

probes:
  - {name: front, point: [1.5, 2, 0]}
  - {name: rear, point: [2.5, 2, 0]}
