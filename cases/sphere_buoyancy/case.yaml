# Buoyancy of a sphere whose surface is covered by overlapping patches (issue 6): fluid at rest
# under gravity, f = (0, 0, -1) per unit mass (p = -z + c, rho g = 1), in a closed spherical tank;
# the pressure force on the sphere must be Archimedes' F_z = rho g V = (4/3) pi R^3 = 0.5236
# within 0.5 %, each piece of the sphere counted once although up to three patches cover it.
# Run: build/solver/towtank run cases/sphere_buoyancy/case.yaml.
# NOT WORKING YET (docs/flow-solver.md, known defect 8): the flow diverges in its first step (the
# pressure solve does not converge: 4500 iterations), while the same shell as one point-matched
# cube-sphere runs at rest. The force weights themselves are verified with the exact hydrostatic
# pressure (tests/test_wall_weights.cpp: -0.29 % on these patches); the connectivity of this
# assembly (no orphans, donors on the concave outer wall) in tests/test_connectivity_assembly.cpp.
case:
  name: sphere_buoyancy
  description: hydrostatic pressure on a sphere under six overlapping surface patches

overset:
  assembly: assembly.yaml
  connectivity: inprocess
  donors: linear   # with quadratic donors the first step's pressure right-hand side reaches 1e14

flow:
  reynolds: 100
  body_force: [0, 0, -1]

time:
  step: 0.1
  end: 10

solver:
  progress_every: 1
  vtk_every: 10

forces:
  walls: xp.kmin, xm.kmin, yp.kmin, ym.kmin, zp.kmin, zm.kmin
  reference_length: 1
  reference_area: 2          # so that the coefficients are the forces themselves (C = F / (A / 2))
  moment_centre: [0, 0, 0]
