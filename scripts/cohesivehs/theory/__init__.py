"""The theory the tests and the benchmark compare with: hard_sphere (the law's
closed forms), kinetic (the hard-disk gas), soft_sphere (OpenFOAM's
pairSpringSliderDashpot and its calibration), contact (the resolved
Hertz-DMT contact)."""
