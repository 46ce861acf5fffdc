# A cylinder started impulsively (ramp over 0.1) to U = 1 through fluid at rest, Re = 40, on
# moving overset grids: the force's step-to-step noise where the moving O-grid makes the near
# box's points change roles (docs/validation.md, "translating_cylinder"). Run:
#   scripts/validate.sh translating_cylinder   (two time steps, two near-box spacings)
case:
  name: translating_cylinder
  description: cylinder moving at U = 1 through fluid at rest, Re 40, moving overset grids

overset:
  assembly: assembly.yaml
  connectivity: inprocess

flow:
  reynolds: 40

bodies:
  - name: cylinder
    mass: 1              # not used: every degree of freedom is prescribed
    inertia: [1, 1, 1]
    surge: {mode: prescribed, motion: ramp, rate_max: -1, ramp_time: 0.1}

boundaries:
  - {side: far.imin, type: outlet}
  - {side: far.imax, type: outlet}
  - {side: far.jmin, type: outlet}
  - {side: far.jmax, type: outlet}

time:
  step: 0.01
  end: 2.5

solver:
  progress_every: 50

forces: {walls: cylinder.imin, reference_length: 1, moment_centre: [0, 0, 0]}
