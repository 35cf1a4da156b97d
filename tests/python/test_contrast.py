# SPDX-License-Identifier: MIT
"""Where the published (seed) method fails, as expected results: far away and
near edge-on it loses all digits or breaks down (MATH.md), while the robust
path stays within its bound on the same inputs. These tests document the
baseline; they fail if the seed path is silently 'fixed' or if the robust
path loses accuracy there."""
import pytest

import ffe
from measure import measure, ulp_error

X, Y = (1.0, 0.0, 0.0), (0.0, 1.0, 0.0)


def seed_relative_error(case, which="tan_major"):
    m = measure(case)
    ref = getattr(m["ref"], which)
    try:
        s = ffe.front_facing(*case, method="seed")
    except ffe.SeedBreakdown:
        return None, m
    return float(abs((getattr(s, which) - ref) / ref)), m


@pytest.mark.parametrize("distance,seed_at_least", [(1e4, 1e-10), (1e6, 1e-6)])
def test_far_seed_loses_digits(distance, seed_at_least):
    case = ((0.3 * distance, 0.2 * distance, 0.9 * distance), X, Y, 1.0, 0.6)
    err, m = seed_relative_error(case)
    assert err is not None and err >= seed_at_least
    assert m["tan_major"] <= 8 * max(1, m["kappa_major"])


@pytest.mark.parametrize("distance", [1e8, 1e12, 1e15])
def test_far_seed_breaks_down(distance):
    case = ((0.3 * distance, 0.2 * distance, 0.9 * distance), X, Y, 1.0, 0.6)
    err, m = seed_relative_error(case)
    assert err is None or err > 0.1
    assert m["tan_major"] <= 8 * max(1, m["kappa_major"])
    assert m["tan_minor"] <= 8 * max(1, m["kappa_minor"])


@pytest.mark.parametrize("height", [1e-6, 1e-8, 1e-12, 1e-18])
def test_edge_on_seed_fails(height):
    case = ((3.0, 1.0, 3.16 * height), X, Y, 1.0, 0.6)
    err, m = seed_relative_error(case, "tan_minor")
    assert err is None or err > 1e-2
    assert m["tan_minor"] <= 8 * max(1, m["kappa_minor"])


def test_seed_in_plane_is_a_breakdown_not_a_nan():
    with pytest.raises(ffe.SeedBreakdown):
        ffe.front_facing((3, 0, 0), X, Y, 1.0, 0.5, method="seed")


def test_seed_agrees_on_benign_input():
    case = ((0.3, 0.2, 2.0), X, Y, 1.0, 0.5)
    s = ffe.front_facing(*case, method="seed")
    r = ffe.front_facing(*case)
    assert ulp_error(s.tan_major, r.tan_major) < 1e4
