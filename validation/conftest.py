import os
import sys

# The project's package, scripts/cohesivehs, also when pytest runs outside
# the shell of scripts/env.sh (which puts scripts/ on PYTHONPATH); pytest
# itself finds the tests' helpers beside this file (reference_*.py)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts"))

# The fast tier (`bash scripts/test.sh -m fast`, about a minute): the law
# through the calculator, its inputs, the theory and the scheduler on its own;
# tests that run an OpenFOAM case (test_cloud, test_parallel, ...) are in the
# full suite only
FAST_MODULES = {"test_law", "test_inputs", "test_hertz_dmt", "test_regime_map",
                "test_setup", "test_single_contact", "test_scheduler", "test_walls"}


def pytest_configure(config):
    config.addinivalue_line("markers", "fast: the calculator, law, theory and scheduler tests, "
                            "no OpenFOAM case run (bash scripts/test.sh -m fast)")


def pytest_collection_modifyitems(config, items):
    for item in items:
        if item.module.__name__ in FAST_MODULES and "cloud" not in item.name:
            item.add_marker("fast")
