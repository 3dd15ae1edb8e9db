"""Scenes of the scene report's tests that tests of several tiers use: the
report's file read back, a case's solver log, and a packed bed that
collapses (validation/cloud/test_scene.py, validation/parallel)."""
import os

from cohesivehs import materials, readers
from cohesivehs.cases import gas as hdg

from support.cloud import set_entry

SOLVER = "icoUncoupledKinematicParcelFoam"


def read_scene(directory):
    """The report's two blocks as dicts of floats (coupled as a word)."""
    return readers.read_scene(directory)


def log_of(directory):
    with open(os.path.join(directory, "log." + SOLVER)) as fh:
        return fh.read()


def packed_bed(directory, action=None, steps=14):
    """300 spheres at an area fraction of 0.4 between a floor and a lid,
    thrown onto the floor by a gravity of 1000 m/s^2 (ten steps of 20 us
    give each 0.2 m/s, 0.4 diameters a step), restitution 0.1 with the
    floor and each other: the bed packs and collapses within the steps
    (at the eleventh: the collisions double every step from the first)."""
    coeffs = dict(materials.PAPER_COEFFS, e=0.1, f=0.3, cohesion="none", agglomeration="off")
    coeffs["walls"] = {"e": 0.1, "f": 0.3, "cohesion": "none", "deposition": "off",
                       "roughness": 0.0}
    if action:
        coeffs["onInvalidScene"] = action
    g = hdg.make_case(str(directory), n=300, phi=0.4, u_scale=0.01, seed=3, coeffs=coeffs,
                      walls=True, delta_t=2e-5, end_time=steps * 2e-5, write_interval=steps)
    props = os.path.join(g["directory"], "constant", "kinematicCloudProperties")
    with open(props) as fh:
        text = fh.read()
    text = text.replace("particleForces\n    {\n    }",
                        "particleForces\n    {\n        gravity;\n    }")
    with open(props, "w") as fh:
        fh.write(text.replace("patchInteractionModel standardWallInteraction;",
                              "patchInteractionModel cohesiveHardSphere;"))
    set_entry(os.path.join(g["directory"], "constant", "g"), "value", "(0 -1000 0)")
    return g
