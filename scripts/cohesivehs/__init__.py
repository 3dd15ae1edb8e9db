"""The Python side of cohesiveHardSphere: readers of a case's output, the
calculator's driver, the theory the tests and the benchmark compare with,
case builders, and the benchmark's parts. The commands in scripts/ are thin
front ends of it; the tests under validation/ import it.

- foamfile: the FoamFile banner, values and dictionaries in OpenFOAM syntax,
  number formats, the editor of a file's ``key value;`` entries;
- materials: the paper's particles and coefficients, m*, r*, E*;
- readers: the cloud's fields, a window of it (Fig. 6), the counters in
  postProcessing over restarts;
- calculator: cohesiveCollide (and Test-stepCollisions) from Python;
- run: OpenFOAM applications on a case, with their logs;
- poiseuille: the developed channel flow against Poiseuille's profile;
- theory: hard_sphere (the law's closed forms), kinetic (the hard-disk
  gas), soft_sphere (pairSpringSliderDashpot and its calibration), contact
  (the resolved Hertz-DMT contact);
- cases: gas (the periodic hard-disk gas, and with a collision model),
  channel (the tutorial's parameters, caseSetup.py; the benchmark's
  channel), pair (two spheres head-on), models (collisionModel blocks);
- benchmark: core (calibration, runs, logs, tables) and one module a part:
  calibrate, table, scaling, speed, accuracy, stability;
- paths: the package's templates (package data: templates/) and the
  checkout's tutorials (checkout(), tutorial(name)).
"""
