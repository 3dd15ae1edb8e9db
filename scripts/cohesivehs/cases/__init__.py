"""Case builders: gas (the periodic hard-disk gas), channel (the paper's
channel, the tutorial's parameters), pair (two spheres head-on), models
(the collision-model blocks of kinematicCloudProperties), compat (OpenFOAM's
colliding-cloud tutorials with the model)."""
