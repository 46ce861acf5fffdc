# Buoyancy of a sphere whose surface is covered by overlapping patches (issue 6): fluid at rest
# under gravity, f = (0, 0, -1) per unit mass (p = -z + c, rho g = 1), in a closed spherical tank;
# the pressure force on the sphere must be Archimedes' F_z = rho g V = (4/3) pi R^3 = 0.5236
# within 0.5 %, each piece of the sphere counted once although up to three patches cover it.
# Run: build/solver/towtank run cases/sphere_buoyancy/case.yaml (4 minutes). Measured 2026-12-17:
# F_z = 0.52201 at t = 10, -0.30 % (docs/validation.md). cx, cy, cz are the forces themselves.
case:
  name: sphere_buoyancy
  description: hydrostatic pressure on a sphere under six overlapping surface patches

overset:
  assembly: assembly.yaml
  connectivity: inprocess
  donors: linear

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
