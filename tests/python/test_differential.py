# SPDX-License-Identifier: MIT
"""The robust path against the exact path on inputs drawn across the whole
binary64 range (issue 16; tests/python/differential.py). The contract is
asserted where the README claims it: local coordinates and half-lengths that
are either 0 or within 2^CLAIMED_SPREAD of the largest of them, anywhere in
the exponent range; beyond that the README gives the measured failure rates."""
from hypothesis import given, settings
from hypothesis import strategies as st

from differential import draw_case, violation

CLAIMED_SPREAD = 250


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
