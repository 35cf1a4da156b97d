# SPDX-License-Identifier: MIT
"""One reading of the ellipse (src/internal.h, ffei_principal_frame_of): the
robust path and the exact path share it; the oracle (python/ffe/reference.py)
and the rational cross-check (tests/python/rational_kind.py) keep their own on
purpose (they must not call the code under test). Here the readings are
checked to agree where they can differ: the swap of the axes when len_y >
len_x (the principal order, longer axis first, E3 = -(Vx x Vy)) and the sign
of z = det[C, Vx, Vy], for both signs, through what each reading produces
(the world-frame cone, the kinds)."""
import math

import mpmath as mp
import pytest

import ffe
from ffe import exact
from ffe import reference as oracle
from rational_kind import classify as rational_classify

# a rotated frame, so that no coordinate is trivially zero
S, C = math.sin(0.7), math.cos(0.7)
VX, VY = (C, S, 0.0), (-S, C, 0.0)


def _world(local):
    """center given by its coordinates along (VX, VY, VX x VY)"""
    n = (0.0, 0.0, 1.0)
    return tuple(local[0] * a + local[1] * b + local[2] * c for a, b, c in zip(VX, VY, n))


SWAP_SIGN_CASES = [  # (local center, len_x, len_y): swapped or not, z > 0 or z < 0
    ((0.3, -0.2, 1.5), 0.4, 0.9),
    ((0.3, -0.2, -1.5), 0.4, 0.9),
    ((-0.7, 0.5, 0.8), 1.1, 0.3),
    ((-0.7, 0.5, -0.8), 1.1, 0.3),
]


@pytest.mark.parametrize("local,lx,ly", SWAP_SIGN_CASES)
def test_oracle_reading_agrees_with_the_library_on_swap_and_sign(local, lx, ly):
    case = (_world(local), VX, VY, lx, ly)
    got = ffe.front_facing(*case)
    with mp.workdps(40):
        ref = oracle.reference(*case)
        rel = lambda a, b: abs(a / b - 1)  # noqa: E731
        assert rel(got.tan_major, ref.tan_major) < 1e-14 and rel(got.tan_minor, ref.tan_minor) < 1e-14
        # dir: the same vector (toward the ellipse), major up to its sign
        assert max(abs(a - b) for a, b in zip(got.dir, ref.dir_world)) < 1e-14, (got.dir, ref.dir_world)
        dot = sum(a * b for a, b in zip(got.major, ref.major_world))
        assert abs(abs(dot) - 1) < 1e-14, (got.major, ref.major_world)
    # the exact path (the library's reading in rationals) agrees on both
    e = exact.front_facing(*case)
    assert e.kind == got.kind == "generic"
    assert max(abs(a - b) for a, b in zip(e.dir, got.dir)) < 1e-15
    assert abs(abs(sum(a * b for a, b in zip(e.major, got.major))) - 1) < 1e-15


@pytest.mark.parametrize("swap", [False, True])
def test_rational_cross_check_reads_the_swapped_ellipse_as_the_library(swap):
    """The in-plane and circular decisions depend on which axis is the longer:
    the same ellipse given with its axes in either order is classified alike
    by the exact path and the rational cross-check."""
    def case(center, lx, ly):
        c = _world(center)
        return (c, VY, VX, ly, lx) if swap else (c, VX, VY, lx, ly)
    up = math.nextafter
    cases = {
        "observer_inside": case((0.5, 0.25, 0.0), 2.0, 1.0),
        "observer_on_rim": case((0.0, 1.0, 0.0), 2.0, 1.0),
        "edge_on": case((0.0, up(1.0, 2), 0.0), 2.0, 1.0),
        "circular_cone": case((3.75, 0.0, 3.0), 5.0, 4.0),
        "generic": case((3.75, 0.0, -3.0), 5.0, 4.5),
    }
    for kind, c in cases.items():
        got = exact.classify(*c)["kind"]
        assert got == rational_classify(*c), (kind, c)
        if kind != "observer_on_rim" and kind != "circular_cone":  # the rotation rounds the center
            assert got == kind, (kind, got, c)
