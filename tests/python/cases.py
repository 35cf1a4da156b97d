# SPDX-License-Identifier: MIT
"""Input families for the property tests, the accuracy report and the
benchmark's error sample: now ffe.testing (python/ffe/testing.py), public so
that users can property-test their own code with them; this module keeps the
names the tests import.
"""
from ffe.testing import (FAMILIES, GENERATORS, circles, far, frontal, generic, huge_close,  # noqa: F401
                         near_edge_on, near_edge_on_exact_frame, sample, strategy, thin)
