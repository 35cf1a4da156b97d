# SPDX-License-Identifier: MIT
"""The robust path against the exact path on inputs drawn across the whole
binary64 range (issue 16; tests/python/differential.py). The contract is
asserted where the README claims it: local coordinates and half-lengths that
are either 0 or within 2^CLAIMED_SPREAD of the largest of them, anywhere in
the exponent range, and a second, shorter profile at WIDE_SPREAD (the spread
the S-13 fixes made hold in the measurements); beyond that the README gives
the measured failure rates. multiscale.wc replays every input the
differential tool found outside the contract before S-13."""
import os

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from differential import draw_case, violation

CLAIMED_SPREAD = 250
WIDE_SPREAD = 700
HERE = os.path.dirname(os.path.abspath(__file__))


@st.composite
def whole_range(draw, spread=CLAIMED_SPREAD):
    u = lambda: draw(st.floats(0.0, 1.0, exclude_max=True))
    r = lambda a, b: draw(st.integers(a, b))
    c = lambda items: draw(st.sampled_from(items))
    return draw_case(u, r, c, spread)


@settings(max_examples=300)
@given(whole_range())
def test_contract_across_the_exponent_range(case):
    why = violation(case)
    assert why is None, (why, case)


@settings(max_examples=150)
@given(whole_range(spread=WIDE_SPREAD))
def test_contract_at_the_wide_spread(case):
    why = violation(case)
    assert why is None, (why, case)


def read_wc(name):
    cases = []
    for line in open(os.path.join(HERE, name)):
        text = line.split("#", 1)[0].split()
        if not text:
            continue
        v = [float.fromhex(t) for t in text]
        cases.append((tuple(v[0:3]), tuple(v[3:6]), tuple(v[6:9]), v[9], v[10]))
    return cases


MULTISCALE = read_wc("multiscale.wc")


@pytest.mark.parametrize("case", MULTISCALE, ids=[str(i) for i in range(len(MULTISCALE))])
def test_the_inputs_found_before_s13(case):
    """Every input of multiscale.wc (each was outside the contract on the
    release before S-13) now meets it."""
    why = violation(case)
    assert why is None, (why, case)


def local_spread_log2(case):
    """log2 of (largest / smallest nonzero) among |x|, |y|, |z|, lx, ly, the
    README's exception predicate (exact rationals)."""
    import math
    from fractions import Fraction as F
    c, vx, vy, lx, ly = case
    C, X, Y = ([F(t) for t in v] for v in (c, vx, vy))
    cross = [X[1] * Y[2] - X[2] * Y[1], X[2] * Y[0] - X[0] * Y[2], X[0] * Y[1] - X[1] * Y[0]]
    vals = [abs(sum(a * b for a, b in zip(C, V))) for V in (X, Y, cross)] + [F(lx), F(ly)]
    vals = [v for v in vals if v != 0]
    ratio = max(vals) / min(vals)
    return ratio.numerator.bit_length() - ratio.denominator.bit_length()


OPEN = read_wc("multiscale-open.wc")


@pytest.mark.parametrize("case", OPEN, ids=[str(i) for i in range(len(OPEN))])
def test_the_known_failures_are_inside_the_exception(case):
    """The README's remaining exception, pinned down: each known failure has
    a nonzero local quantity below 2^-WIDE_SPREAD of the largest, and still
    fails (a fix must update the README and this file)."""
    assert local_spread_log2(case) > WIDE_SPREAD
    assert violation(case) is not None
