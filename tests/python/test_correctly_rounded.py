# SPDX-License-Identifier: MIT
"""The correctly rounded path (issue 20): ffe_front_facing_correctly_rounded
against the exact path's correctly rounded values (ffe_exact_front_facing, the
independent oracle: CGAL root isolation and MPFR, src/exact/exact.cpp), bit
for bit, on every family of ffe.testing, whatever stage decided."""
import os
import struct

import pytest
from hypothesis import given

import ffe
import ffe.exact as exact
from cases import sample
from ffe.testing import FAMILY_NAMES, ellipses

EX, EY = (1.0, 0.0, 0.0), (0.0, 1.0, 0.0)
STAGE_NAMES = {None, "float", "double_double", "exact"}
FAMILIES = [f for f in FAMILY_NAMES if f != "bad input"]
PER_FAMILY = 25


def bits(v):
    """The bit pattern of a double (so that -0.0 != 0.0 and NaN == NaN)."""
    return struct.pack("<d", v)


def same_vec(a, b):
    return a is not None and b is not None and all(bits(x) == bits(y) for x, y in zip(a, b))


def check_against_exact(case):
    got = exact.correctly_rounded(*case)
    ref = exact.front_facing(*case)
    assert got.kind == ref.kind, (case, got, ref)
    for field in ("tan_major", "tan_minor", "solid_angle"):
        assert bits(getattr(got, field)) == bits(getattr(ref, field)), (field, case, got, ref)
    assert got.directions == (0 if ref.dir is None else 1 if ref.major is None else 2)
    if ref.dir is not None:
        assert same_vec(got.dir, ref.dir), (case, got.dir, ref.dir)
        assert got.dir_stage is not None
    else:
        assert got.dir_stage is None
    if ref.major is not None:
        assert same_vec(got.major, ref.major) and same_vec(got.minor, ref.minor), (case, got, ref)
    for stage in (got.kind_stage, got.tan_major_stage, got.tan_minor_stage, got.solid_angle_stage,
                  got.dir_stage):
        assert stage in STAGE_NAMES
    assert None not in (got.kind_stage, got.tan_major_stage, got.tan_minor_stage, got.solid_angle_stage)
    return got


@pytest.mark.parametrize("family", FAMILIES)
def test_bit_equal_to_the_exact_path(family):
    """Every output equals the exact path's, bit for bit, on every family."""
    for case in sample(family, PER_FAMILY, seed=20):
        check_against_exact(case)


@given(ellipses())
def test_bit_equal_to_the_exact_path_property(case):
    """The same on Hypothesis' mix of every family (the suite's profile)."""
    check_against_exact(case)


def test_method_argument_and_want():
    """method="correctly_rounded" is ffe.exact.correctly_rounded; want selects
    fields (the others None) without changing the values."""
    case = ((0.3, 0.2, 2.0), EX, EY, 1.0, 0.5)
    full = ffe.front_facing(*case, method="correctly_rounded")
    assert full == exact.correctly_rounded(*case)
    part = ffe.front_facing(*case, method="correctly_rounded", want=("tangents", "solid_angle"))
    assert part.dir is None and part.major is None and part.dir_stage is None
    assert (part.tan_major, part.tan_minor, part.solid_angle) == (full.tan_major, full.tan_minor,
                                                                  full.solid_angle)
    only_dir = exact.correctly_rounded(*case, want="dir")
    assert only_dir.tan_major is None and only_dir.dir == full.dir and only_dir.major is None


def test_bad_input_names_the_field():
    with pytest.raises(ValueError, match="^len_x"):
        exact.correctly_rounded((0.3, 0.2, 2.0), EX, EY, -1.0, 0.5)
    with pytest.raises(ValueError, match="^axis_y"):
        ffe.front_facing((0.3, 0.2, 2.0), EX, (0.0, 2.0, 0.0), 1.0, 0.5, method="correctly_rounded")
    with pytest.raises(ValueError, match="^want"):
        exact.correctly_rounded((0.3, 0.2, 2.0), EX, EY, 1.0, 0.5, want="everything")
    with pytest.raises(ValueError, match="^tolerance"):
        ffe.front_facing((0.3, 0.2, 2.0), EX, EY, 1.0, 0.5, method="correctly_rounded", tolerance=1e-3)


WORST = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "cr_worst.wc")


def worst_cases():
    """tests/cr_worst.wc: 11 hex floats per line and a comment."""
    cases = []
    for line in open(WORST):
        data = line.split("#", 1)[0].split()
        if not data:
            continue
        v = [float.fromhex(t) for t in data]
        assert len(v) == 11, line
        cases.append(((v[0], v[1], v[2]), (v[3], v[4], v[5]), (v[6], v[7], v[8]), v[9], v[10]))
    return cases


def test_worst_cases_replay():
    """The exact tangents and solid angles closest to a rounding midpoint found
    by tests/python/cr_search.py (mpmath oracle), on every family including
    the wide cones near the rim and just above the ellipse: still bit-equal to
    the exact path, whatever stage decides them."""
    cases = worst_cases()
    assert len(cases) >= 20
    text = open(WORST).read()
    for label in ("near_the_rim", "just_above", "near_edge-on", "thin", "circles,_near-circles"):
        for output in ("tan_major", "tan_minor", "solid_angle"):
            assert "# %s %s " % (label, output) in text, (label, output)
    for case in cases:
        check_against_exact(case)


def test_small_cones_at_the_series_threshold():
    """Cones just below A = 2^-26, where stage (b) uses the series
    pi A B (1 - 3 (A^2 + B^2)/8) (CR-6): there the correction term is about an
    ulp, so leaving it out (or getting it wrong) changes the rounding of many
    of these; every value must still equal the exact path's."""
    import random
    rng = random.Random(26)
    decided = 0
    for _ in range(60):
        lx = 2.0 ** -26 * rng.uniform(0.6, 0.99)
        ly = lx * rng.uniform(0.3, 1.0)
        center = (rng.uniform(-0.01, 0.01), rng.uniform(-0.01, 0.01), 1.0)
        got = check_against_exact((center, EX, EY, lx, ly))
        decided += got.solid_angle_stage == "double_double"
    assert decided >= 30


def test_moderate_cones_by_the_agm():
    """Cones across the AGM region (1 + A^2)(1 + B^2) <= 9, where stage (b)
    evaluates W-7's AGM in double-double (CR-7): every solid angle must equal
    the exact path's, and most must be decided by stage (b). Pi taken as a
    double instead of a double-double there (2^-54 off, under the dd radius)
    changes the rounding of about a fifth of these."""
    import random
    rng = random.Random(7)
    decided = total = 0
    for _ in range(150):
        lx = rng.choice((rng.uniform(0.01, 0.3), rng.uniform(0.3, 2.7)))
        ly = lx * rng.uniform(0.05, 1.0)
        center = (rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.choice((1.0, -1.0)) * rng.uniform(0.8, 1.5))
        ref = exact.front_facing(center, EX, EY, lx, ly)
        if (1 + ref.tan_major ** 2) * (1 + ref.tan_minor ** 2) > 8.9:
            continue
        got = check_against_exact((center, EX, EY, lx, ly))
        total += 1
        decided += got.solid_angle_stage == "double_double"
    assert total >= 80 and decided >= 0.9 * total, (decided, total)


def test_large_cones_by_the_agm():
    """Cones beyond W-7's region, (1 + A^2)(1 + B^2) up to 9 * 4^20, where the
    sum of the AGM cancels by up to 2^k (CR-7, stage (b)'s bound times 2^k):
    observers close above the ellipse (and some beyond 9 * 4^20, left to the
    exact stage). Every solid angle must equal the exact path's, and most of
    those inside must be decided by stage (b)."""
    import random
    rng = random.Random(9)
    decided = total = 0
    for _ in range(100):
        lx = rng.uniform(0.3, 1.5)
        ly = lx * rng.uniform(0.05, 1.0)
        height = 10.0 ** rng.uniform(-4, 0)
        center = (rng.uniform(-0.5, 0.5) * lx, rng.uniform(-0.5, 0.5) * ly, rng.choice((1.0, -1.0)) * height)
        ref = exact.front_facing(center, EX, EY, lx, ly)
        region = (1 + ref.tan_major ** 2) * (1 + ref.tan_minor ** 2)
        got = check_against_exact((center, EX, EY, lx, ly))
        if 9 < region < 9 * 4.0 ** 20 * 0.99:  # beyond: the exact stage
            total += 1
            decided += got.solid_angle_stage == "double_double"
    assert total >= 60 and decided >= 0.9 * total, (decided, total)


def test_near_the_rim_by_the_rim_form():
    """Observers within 1e-15 .. 1e-9 (relative) of the rim and of the plane,
    in a rotated frame: f's constant and its sum cancel at the smallest root,
    and stage (b) encloses that root in the rim form of CR-8. Every value must
    equal the exact path's, and the tangents of at least 90% must be decided by
    stage (b) (39% were, before the rim form)."""
    import math
    import random
    rng = random.Random(15)
    decided = total = 0
    for _ in range(40):
        t = rng.uniform(0, 2 * math.pi)
        ct, st = math.cos(t), math.sin(t)
        ax, ay, nz = (ct, 0.6 * st, 0.8 * st), (-st, 0.6 * ct, 0.8 * ct), (0.0, -0.8, 0.6)
        lx = rng.uniform(0.5, 1.5)
        ly = lx * rng.uniform(0.1, 1.0)
        phi = rng.uniform(0, 2 * math.pi)
        gx, gy = ly * math.cos(phi), lx * math.sin(phi)
        gn = math.hypot(gx, gy)
        out = rng.choice((-1, 1)) * lx * 10.0 ** rng.uniform(-15, -9)
        h = rng.choice((-1, 1)) * lx * 10.0 ** rng.uniform(-15, -9)
        local = (lx * math.cos(phi) + out * gx / gn, ly * math.sin(phi) + out * gy / gn, h)
        center = tuple(local[0] * ax[k] + local[1] * ay[k] + local[2] * nz[k] for k in range(3))
        got = check_against_exact((center, ax, ay, lx, ly))
        if got.kind == "generic":
            total += 1
            decided += got.tan_major_stage == got.tan_minor_stage == "double_double"
    assert total >= 35 and decided >= 0.9 * total, (decided, total)



def test_directions_by_stage_b():
    """The directions of stage (b) (proofs/cr.md CR-9) equal the exact path's
    bit for bit, and stage (b) decides them for at least 90% of the generic
    cones: random frames and lengths, disks (the circle's major), and exactly
    zero coordinates in signed-permutation frames (a deflated pole's axis, and
    components that are exactly 0, whose sign must be the exact path's)."""
    import itertools
    import random
    from ffe.testing import _assemble, _RandomDraw
    rng = random.Random(22)
    draw = _RandomDraw(rng)
    perms = list(itertools.permutations(range(3)))
    decided = total = 0
    for k in range(120):
        lx = rng.uniform(0.3, 1.5)
        ly = lx if k % 4 == 1 else lx * rng.uniform(0.05, 0.95)
        if k % 2:
            lx, ly = ly, lx
        loc = [rng.uniform(-2, 2), rng.uniform(-2, 2), rng.choice((-1, 1)) * rng.uniform(0.2, 2)]
        frame = None  # a random rotation
        if k % 4 >= 2:
            p = rng.choice(perms)
            ax, ay = [0.0] * 3, [0.0] * 3
            ax[p[0]], ay[p[1]] = rng.choice((-1.0, 1.0)), rng.choice((-1.0, 1.0))
            frame = (tuple(ax), tuple(ay))
            if k % 3 != 1:
                loc[0] = 0.0
            if k % 3 != 0:
                loc[1] = 0.0
        got = check_against_exact(_assemble(draw, lx, ly, tuple(loc), frame))
        if got.kind == "generic":
            total += 1
            decided += got.dir_stage == "double_double"
    assert total >= 100 and decided >= 0.9 * total, (decided, total)
