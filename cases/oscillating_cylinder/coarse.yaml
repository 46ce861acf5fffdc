# The coarse oscillating cylinder (grid 1 of scripts/validate.sh oscillating_cylinder: 65 points
# around the cylinder, dt 0.02) for two periods: the default case of scripts/run.sh, which runs
# it through the connectivity daemon in a minute or two and writes the force history
# (forces.csv, forces.png), the probes and the VTK series (fields.pvd) into output_coarse/.
# The setup is case.yaml's (Re = 100, KC = 5, x(t) = -A sin(2 pi f t), units of D and U_max).
case:
  name: oscillating_cylinder_coarse
  description: in-line oscillating cylinder in fluid at rest, Re = 100, KC = 5, coarse grids, two periods

overset:
  assembly: assembly_coarse.yaml
  connectivity: daemon
  carrier: shm       # the DCI in shared memory: 0.3 ms a request instead of 4.4 ms as an HDF5 file

flow:
  reynolds: 100

output:
  directory: output_coarse  # scripts/run.sh passes it on the command line as well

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
  step: 0.02
  end: 10

solver:
  progress_every: 50
  vtk_every: 25
  # as case.yaml: the PISO correctors go on until a correction changes the pressure by at most
  # 1e-2 of max |v|^2, so that their count does not change with the phase (docs/flow-solver.md,
  # known defect 11; the default of time-accurate runs, written out because this case needs it)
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
