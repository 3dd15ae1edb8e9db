"""What the tests of every tier share (validation/unit, cloud, parallel):
the independent reference implementations (reference_law,
reference_hertz_dmt, reference_scheduler) and the helpers that build, run
and read the cases of more than one tier's tests (cloud, walls, channel,
hertz_dmt). validation/conftest.py puts validation/ on sys.path, so the
tests import them as ``from support import ...``; test modules import no
test module of another folder.
"""
