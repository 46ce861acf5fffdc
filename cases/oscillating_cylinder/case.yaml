# A cylinder oscillating in line in fluid at rest, Re = 100, KC = 5 (Duetsch, Durst, Becker &
# Lienhart 1998): x(t) = -A sin(2 pi f t), Re = U_max D / nu, KC = U_max / (f D). In units of D
# and U_max: nu = 0.01, f = 1 / KC = 0.2 (period 5), A = KC / (2 pi) = 0.795775, omega = 2 pi f.
# The grids move through the daemon (or in process); forces.csv has the in-line force
# coefficient cx = F_x / (rho U_max^2 D / 2); probes.csv the velocity along the vertical lines
# x = -0.6, 0, 0.6, 1.2 (y from -1.2 to 1.2), which scripts/oscillating_cylinder.py turns into
# the profiles at phase angles 180, 210 and 330 degrees (docs/validation.md).
# Run: scripts/run.sh cases/oscillating_cylinder (the daemon beside the solver), or
#   build/solver/towtank run cases/oscillating_cylinder/case.yaml --connectivity inprocess
case:
  name: oscillating_cylinder
  description: in-line oscillating cylinder in fluid at rest, Re = 100, KC = 5 (Duetsch et al. 1998)

overset:
  assembly: assembly.yaml
  connectivity: daemon
  carrier: shm       # the DCI in shared memory: 0.3 ms a request instead of 4.4 ms as an HDF5 file

flow:
  reynolds: 100

bodies:
  - name: cylinder
    mass: 1              # not used: every degree of freedom is fixed or prescribed
    inertia: [1, 1, 1]
    surge: {mode: prescribed, motion: sinusoid, amplitude: -0.795775, frequency: 1.2566371}

boundaries:
  # fluid at rest: open sides at p = 0 (the cylinder's wall, cylinder.imin, moves with its grid)
  - {side: far.imin, type: outlet}
  - {side: far.imax, type: outlet}
  - {side: far.jmin, type: outlet}
  - {side: far.jmax, type: outlet}

time:
  step: 0.01
  end: 25

solver:
  progress_every: 100
  # the PISO correctors go on until a correction changes the pressure by at most 1e-2 of
  # max |v|^2 (as well as the velocity by 1e-3): their count then no longer changes with the
  # phase, and the force has no one-step outliers where it would (docs/flow-solver.md, known
  # defect 11; the default of time-accurate runs, written out because this case needs it)
  corrector_pressure_tolerance: 1.0e-2

forces: {walls: cylinder.imin, reference_length: 1, moment_centre: [0, 0, 0]}

probes:
  - {name: xm0.6_y00, point: [-0.6, -1.2000, 0]}
  - {name: xm0.6_y01, point: [-0.6, -1.1000, 0]}
  - {name: xm0.6_y02, point: [-0.6, -1.0000, 0]}
  - {name: xm0.6_y03, point: [-0.6, -0.9000, 0]}
  - {name: xm0.6_y04, point: [-0.6, -0.8000, 0]}
  - {name: xm0.6_y05, point: [-0.6, -0.7000, 0]}
  - {name: xm0.6_y06, point: [-0.6, -0.6000, 0]}
  - {name: xm0.6_y07, point: [-0.6, -0.5000, 0]}
  - {name: xm0.6_y08, point: [-0.6, -0.4000, 0]}
  - {name: xm0.6_y09, point: [-0.6, -0.3000, 0]}
  - {name: xm0.6_y10, point: [-0.6, -0.2000, 0]}
  - {name: xm0.6_y11, point: [-0.6, -0.1000, 0]}
  - {name: xm0.6_y12, point: [-0.6, 0.0000, 0]}
  - {name: xm0.6_y13, point: [-0.6, 0.1000, 0]}
  - {name: xm0.6_y14, point: [-0.6, 0.2000, 0]}
  - {name: xm0.6_y15, point: [-0.6, 0.3000, 0]}
  - {name: xm0.6_y16, point: [-0.6, 0.4000, 0]}
  - {name: xm0.6_y17, point: [-0.6, 0.5000, 0]}
  - {name: xm0.6_y18, point: [-0.6, 0.6000, 0]}
  - {name: xm0.6_y19, point: [-0.6, 0.7000, 0]}
  - {name: xm0.6_y20, point: [-0.6, 0.8000, 0]}
  - {name: xm0.6_y21, point: [-0.6, 0.9000, 0]}
  - {name: xm0.6_y22, point: [-0.6, 1.0000, 0]}
  - {name: xm0.6_y23, point: [-0.6, 1.1000, 0]}
  - {name: xm0.6_y24, point: [-0.6, 1.2000, 0]}
  - {name: x0_y00, point: [0, -1.2000, 0]}
  - {name: x0_y01, point: [0, -1.1000, 0]}
  - {name: x0_y02, point: [0, -1.0000, 0]}
  - {name: x0_y03, point: [0, -0.9000, 0]}
  - {name: x0_y04, point: [0, -0.8000, 0]}
  - {name: x0_y05, point: [0, -0.7000, 0]}
  - {name: x0_y06, point: [0, -0.6000, 0]}
  - {name: x0_y07, point: [0, -0.5000, 0]}
  - {name: x0_y08, point: [0, -0.4000, 0]}
  - {name: x0_y09, point: [0, -0.3000, 0]}
  - {name: x0_y10, point: [0, -0.2000, 0]}
  - {name: x0_y11, point: [0, -0.1000, 0]}
  - {name: x0_y12, point: [0, 0.0000, 0]}
  - {name: x0_y13, point: [0, 0.1000, 0]}
  - {name: x0_y14, point: [0, 0.2000, 0]}
  - {name: x0_y15, point: [0, 0.3000, 0]}
  - {name: x0_y16, point: [0, 0.4000, 0]}
  - {name: x0_y17, point: [0, 0.5000, 0]}
  - {name: x0_y18, point: [0, 0.6000, 0]}
  - {name: x0_y19, point: [0, 0.7000, 0]}
  - {name: x0_y20, point: [0, 0.8000, 0]}
  - {name: x0_y21, point: [0, 0.9000, 0]}
  - {name: x0_y22, point: [0, 1.0000, 0]}
  - {name: x0_y23, point: [0, 1.1000, 0]}
  - {name: x0_y24, point: [0, 1.2000, 0]}
  - {name: x0.6_y00, point: [0.6, -1.2000, 0]}
  - {name: x0.6_y01, point: [0.6, -1.1000, 0]}
  - {name: x0.6_y02, point: [0.6, -1.0000, 0]}
  - {name: x0.6_y03, point: [0.6, -0.9000, 0]}
  - {name: x0.6_y04, point: [0.6, -0.8000, 0]}
  - {name: x0.6_y05, point: [0.6, -0.7000, 0]}
  - {name: x0.6_y06, point: [0.6, -0.6000, 0]}
  - {name: x0.6_y07, point: [0.6, -0.5000, 0]}
  - {name: x0.6_y08, point: [0.6, -0.4000, 0]}
  - {name: x0.6_y09, point: [0.6, -0.3000, 0]}
  - {name: x0.6_y10, point: [0.6, -0.2000, 0]}
  - {name: x0.6_y11, point: [0.6, -0.1000, 0]}
  - {name: x0.6_y12, point: [0.6, 0.0000, 0]}
  - {name: x0.6_y13, point: [0.6, 0.1000, 0]}
  - {name: x0.6_y14, point: [0.6, 0.2000, 0]}
  - {name: x0.6_y15, point: [0.6, 0.3000, 0]}
  - {name: x0.6_y16, point: [0.6, 0.4000, 0]}
  - {name: x0.6_y17, point: [0.6, 0.5000, 0]}
  - {name: x0.6_y18, point: [0.6, 0.6000, 0]}
  - {name: x0.6_y19, point: [0.6, 0.7000, 0]}
  - {name: x0.6_y20, point: [0.6, 0.8000, 0]}
  - {name: x0.6_y21, point: [0.6, 0.9000, 0]}
  - {name: x0.6_y22, point: [0.6, 1.0000, 0]}
  - {name: x0.6_y23, point: [0.6, 1.1000, 0]}
  - {name: x0.6_y24, point: [0.6, 1.2000, 0]}
  - {name: x1.2_y00, point: [1.2, -1.2000, 0]}
  - {name: x1.2_y01, point: [1.2, -1.1000, 0]}
  - {name: x1.2_y02, point: [1.2, -1.0000, 0]}
  - {name: x1.2_y03, point: [1.2, -0.9000, 0]}
  - {name: x1.2_y04, point: [1.2, -0.8000, 0]}
  - {name: x1.2_y05, point: [1.2, -0.7000, 0]}
  - {name: x1.2_y06, point: [1.2, -0.6000, 0]}
  - {name: x1.2_y07, point: [1.2, -0.5000, 0]}
  - {name: x1.2_y08, point: [1.2, -0.4000, 0]}
  - {name: x1.2_y09, point: [1.2, -0.3000, 0]}
  - {name: x1.2_y10, point: [1.2, -0.2000, 0]}
  - {name: x1.2_y11, point: [1.2, -0.1000, 0]}
  - {name: x1.2_y12, point: [1.2, 0.0000, 0]}
  - {name: x1.2_y13, point: [1.2, 0.1000, 0]}
  - {name: x1.2_y14, point: [1.2, 0.2000, 0]}
  - {name: x1.2_y15, point: [1.2, 0.3000, 0]}
  - {name: x1.2_y16, point: [1.2, 0.4000, 0]}
  - {name: x1.2_y17, point: [1.2, 0.5000, 0]}
  - {name: x1.2_y18, point: [1.2, 0.6000, 0]}
  - {name: x1.2_y19, point: [1.2, 0.7000, 0]}
  - {name: x1.2_y20, point: [1.2, 0.8000, 0]}
  - {name: x1.2_y21, point: [1.2, 0.9000, 0]}
  - {name: x1.2_y22, point: [1.2, 1.0000, 0]}
  - {name: x1.2_y23, point: [1.2, 1.1000, 0]}
  - {name: x1.2_y24, point: [1.2, 1.2000, 0]}
