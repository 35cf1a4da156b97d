# SPDX-License-Identifier: MIT
"""numpy broadcasting in front_facing_many and solid_angle_many (issue 18):
one vector (3,) or one length () against arrays of n elements gives the
same results, bit for bit, as the tiled arrays; other shapes are errors
naming the field."""
import numpy as np
import pytest

import ffe


def _scene(n=64, seed=3):
    rng = np.random.default_rng(seed)
    c = rng.uniform(-3, 3, (n, 3)) + [0.0, 0.0, 4.0]
    return c, rng.uniform(0.2, 1.5, n)


@pytest.mark.parametrize("want", ["all", "solid_angle", ["tangents", "dir"]])
def test_one_ellipse_seen_from_many_points_equals_the_tiled_call(want):
    c, ly = _scene()
    n = len(c)
    vx, vy = (0.6, 0.8, 0.0), (-0.8, 0.6, 0.0)
    got = ffe.front_facing_many(c, vx, vy, 1.25, ly, want=want)
    tiled = ffe.front_facing_many(c, np.tile(vx, (n, 1)), np.tile(vy, (n, 1)), np.full(n, 1.25), ly,
                                  want=want)
    for f in ("status", "kind", "dir", "major", "minor", "tan_major", "tan_minor", "solid_angle"):
        a, b = getattr(got, f), getattr(tiled, f)
        assert (a is None) == (b is None), f
        if a is not None:
            assert a.shape == b.shape and a.tobytes() == b.tobytes(), f


def test_one_observer_many_ellipses_and_solid_angle_many():
    c, ly = _scene()
    n = len(c)
    center = (0.5, -0.25, 3.0)
    vx, vy = np.tile((1.0, 0.0, 0.0), (n, 1)), np.tile((0.0, 1.0, 0.0), (n, 1))
    om = ffe.solid_angle_many(center, vx, vy, 1.0, ly)
    ref = np.array([ffe.solid_angle(center, (1, 0, 0), (0, 1, 0), 1.0, float(v)) for v in ly])
    assert om.shape == (n,) and om.tobytes() == ref.tobytes()


@pytest.mark.parametrize("args, field", [
    (((1, 0, 0), (0, 1, 0), 1.0, np.ones(7)), "len_y"),       # n = 64 against 7
    ((np.ones((64, 1)), (0, 1, 0), 1.0, 1.0), "axes_x"),      # (n, 1) is not stretched
    (((1, 0, 0), (0, 1, 0), np.ones((64, 1)), 1.0), "len_x"),
])
def test_shapes_that_do_not_broadcast_are_errors_naming_the_field(args, field):
    c, _ = _scene()
    with pytest.raises(ValueError, match="^%s:" % field):
        ffe.front_facing_many(c, *args)


def test_a_single_ellipse_is_not_a_batch():
    with pytest.raises(ValueError, match="^centers:"):
        ffe.front_facing_many((0, 0, 2), (1, 0, 0), (0, 1, 0), 1.0, 1.0)
