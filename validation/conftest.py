import os
import sys

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))

# The project's package, scripts/cohesivehs, also when pytest runs outside
# the shell of scripts/env.sh (which puts scripts/ on PYTHONPATH) and without
# `pip install -e .`; and validation/ itself, whose package support/ holds
# what the tiers share (the reference implementations reference_*.py and the
# helpers of the tests of more than one tier)
sys.path.insert(0, os.path.join(HERE, "..", "scripts"))
sys.path.insert(0, HERE)

# The tiers, by folder, and the marker each folder's tests get:
# - unit/ (fast; `bash scripts/test.sh -m fast`, about a minute): the law
#   through the calculator, its inputs, the theory, the scheduler on its own,
#   the set-up; no OpenFOAM case run;
# - cloud/ (cloud): tests that run OpenFOAM cases, serially;
# - parallel/ (mpi): tests that run decomposed cases (decomposePar, mpirun;
#   `-m "not mpi"` leaves them out);
# - compat/ (compat): OpenFOAM's colliding-cloud tutorials with the model,
#   serial and decomposed, a few minutes (`-m "not compat"` leaves them out).
# A test module belongs in one of them: a test elsewhere under validation/
# stops the collection.
TIERS = {"unit": "fast", "cloud": "cloud", "parallel": "mpi", "compat": "compat"}


def pytest_configure(config):
    config.addinivalue_line("markers", "fast: validation/unit: the calculator, law, theory, "
                            "scheduler and set-up tests, no OpenFOAM case run "
                            "(bash scripts/test.sh -m fast)")
    config.addinivalue_line("markers", "cloud: validation/cloud: tests that run OpenFOAM cases "
                            "serially")
    config.addinivalue_line("markers", "mpi: validation/parallel: tests that run decomposed "
                            "cases with mpirun (-m 'not mpi' leaves them out)")
    config.addinivalue_line("markers", "compat: validation/compat: OpenFOAM's colliding-cloud "
                            "tutorials with the model (-m 'not compat' leaves them out)")


def pytest_collection_modifyitems(config, items):
    for item in items:
        where = os.path.relpath(str(item.path), HERE)
        if where == os.pardir or where.startswith(os.pardir + os.sep):
            continue                                    # not a test of validation/
        tier = where.split(os.sep)[0]
        if tier not in TIERS:
            raise pytest.UsageError(
                "validation/%s: a test outside the tiers' folders (%s): move it into the "
                "folder of its tier" % (where, ", ".join("validation/%s/" % t for t in TIERS)))
        item.add_marker(TIERS[tier])
