# SPDX-License-Identifier: MIT
"""pytest configuration: import paths and the Hypothesis profiles.

Profiles (select with HYPOTHESIS_PROFILE=name, default "ci"):
  ci        bounded and derandomized: the same examples on every run.
  thorough  many more examples, random: `make test-thorough`.
"""
import os
import sys

import pytest
from hypothesis import HealthCheck, settings

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
# FFE_PYTHONPATH: test another build of the package (make sanitize);
# FFE_TEST_INSTALLED=1: test the installed package (make test-wheel): python/
# is not put on the path, and importing ffe from the checkout is an error.
if os.environ.get("FFE_TEST_INSTALLED") == "1":
    import ffe as _ffe
    if os.path.abspath(_ffe.__file__).startswith(os.path.join(ROOT, "python") + os.sep):
        raise RuntimeError("FFE_TEST_INSTALLED=1 but ffe was imported from the checkout: %s" % _ffe.__file__)
    # the tests that start `python -m ffe` put FFE_PYTHONPATH on the child's path
    os.environ["FFE_PYTHONPATH"] = os.path.dirname(os.path.dirname(os.path.abspath(_ffe.__file__)))
else:
    sys.path.insert(0, os.environ.get("FFE_PYTHONPATH") or os.path.join(ROOT, "python"))
sys.path.insert(0, HERE)

settings.register_profile(
    "ci", max_examples=40, derandomize=True, deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.large_base_example, HealthCheck.data_too_large], print_blob=True)
settings.register_profile(
    "thorough", max_examples=1500, deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.large_base_example, HealthCheck.data_too_large], print_blob=True)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))


SELF_TEST = "test_proof_checks_pass_and_can_fail"


@pytest.hookimpl(trylast=True)
def pytest_collection_modifyitems(session, config, items):
    """The proofs' self-test runs last: the rest of the suite runs while it does."""
    items.sort(key=lambda item: item.name == SELF_TEST)


def pytest_collection_finish(session):
    """The proofs' self-test (tests/python/test_proofs.py, about 6 minutes in a
    subprocess that calls no library code) starts as soon as it is selected, so
    that it runs on the second core beside the rest of the suite."""
    for item in session.items:
        if item.name == SELF_TEST:
            item.module.start_self_test()
            session.config._ffe_proofs_module = item.module
            break


def pytest_sessionfinish(session):
    module = getattr(session.config, "_ffe_proofs_module", None)
    if module is not None:
        module.stop_self_test()
