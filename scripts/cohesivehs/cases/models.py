"""The collision-model blocks of a case's kinematicCloudProperties: the
cohesive hard sphere, OpenFOAM's soft sphere (pairSpringSliderDashpot at a
softened modulus), pairCollision with pairModel hertzDMT, and the
contactCounter that counts pairCollision's contacts.
"""
import json
import os
import re

from ..foamfile import exact, foam_dict, replace_entries, replace_one
from ..materials import DC, D, FRICTION, NU, PAPER_COEFFS, RESTITUTION
from ..theory import soft_sphere
from ..theory.contact import rescaled_hamaker

E_SOFT = 1e6            # the soft sphere's softened Young's modulus [Pa]


def use_collision_model(directory, cloud_properties, block):
    """Replace the line 'collisionModel none;' of the kinematicCloudProperties
    text by ``block`` (a collisionModel line and its coefficients) and load
    the library in system/controlDict; returns the new text."""
    text, count = re.subn(r"(?m)^\s*collisionModel\s+none;\n", "    " + block,
                          cloud_properties)
    if count != 1:
        raise RuntimeError("no 'collisionModel none;' line to replace")
    control = os.path.join(directory, "system", "controlDict")
    with open(control) as fh:
        ctext = fh.read()
    ctext, count = re.subn(r'(?m)^//\s*libs\s+\("libcohesiveHardSphere.so"\);',
                           'libs            ("libcohesiveHardSphere.so");', ctext)
    if count != 1:
        raise RuntimeError("no commented libs line in %s" % control)
    with open(control, "w") as fh:
        fh.write(ctext)
    return text


def use_cohesive_hard_sphere(directory, cloud_properties, coeffs):
    """Switch a case to collisionModel cohesiveHardSphere with the given
    coefficients: returns the new kinematicCloudProperties text and loads
    the library in system/controlDict."""
    block = "collisionModel cohesiveHardSphere;\n" + foam_dict(
        {"cohesiveHardSphereCoeffs": coeffs}, "    ") + "\n"
    return use_collision_model(directory, cloud_properties, block)


def hard_coeffs(**changes):
    """The channel's cohesiveHardSphereCoeffs (the paper's), with changes."""
    coeffs = json.loads(json.dumps(PAPER_COEFFS))
    for k, v in changes.items():
        coeffs[k] = v
    return coeffs


def soft_block(cal, resolution, alpha=None, gamma=None, mu=FRICTION):
    """The pairCollision block of a case: calibrated unless told otherwise."""
    return soft_sphere.pair_collision_dict(
        D, cal["alpha"] if alpha is None else alpha,
        cal["gamma"] if gamma is None else gamma, mu, resolution, E_SOFT, NU)


def with_contact_counter(text):
    """kinematicCloudProperties text with the contactCounter cloud function
    added to its cloudFunctions (the channel's has agglomerateSizes)."""
    return replace_one(r"(?m)^cloudFunctions\s*\{",
                "cloudFunctions\n{\n    contacts\n    {\n        type    contactCounter;\n"
                "    }\n", text, "cloudFunctions")


def with_young(text, E):
    """kinematicCloudProperties text with constantProperties' youngsModulus E."""
    return replace_entries(text, {"youngsModulus": exact(E)}, indented=True)


def hertz_dmt_block(E, resolution, mu=FRICTION):
    """pairCollision with pairModel hertzDMT (e, mu, the Hamaker constant
    rescaled to E) and a wall model that never sets the sub-cycles (the gas
    has no walls)."""
    return """collisionModel pairCollision;

    pairCollisionCoeffs
    {
        maxInteractionDistance  %(d)r;
        writeReferredParticleCloud no;
        pairModel       hertzDMT;
        hertzDMTCoeffs
        {
            e                   %(e)r;
            mu                  %(mu)r;
            A                   %(A)r;
            Dc                  %(Dc)r;
            collisionResolutionSteps %(res)r;
            useEquivalentSize   no;
        }
        wallModel       wallSpringSliderDashpot;
        wallSpringSliderDashpotCoeffs
        {
            useEquivalentSize   no;
            collisionResolutionSteps 1;
            youngsModulus       1e3;
            poissonsRatio       %(nu)r;
            alpha               0;
            b                   1.5;
            mu                  0;
            cohesionEnergyDensity 0;
        }
    }
""" % {"d": D, "e": RESTITUTION, "mu": float(mu), "A": rescaled_hamaker(E), "Dc": DC,
       "res": float(resolution), "nu": NU}
