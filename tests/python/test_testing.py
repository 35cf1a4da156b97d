# SPDX-License-Identifier: MIT
"""ffe.testing used the way a downstream user would: import the package,
take its strategies, and property-test one's own code with them (here a
user's "light sampler" that needs the cone of each ellipse)."""
import math
import sys
from collections import Counter

import pytest
from hypothesis import given

import ffe
import ffe.testing
from ffe.testing import FAMILY_NAMES, bad_ellipses, ellipses, sample


def light_pdf(ellipse):
    """A user's function: the uniform-cone sampling density 1 / solid angle
    (0 for an ellipse that subtends no solid angle; +inf where 1 / solid
    angle overflows: far ellipses reach subnormal solid angles, 5e-320 sr
    in the thorough profile)."""
    omega = ffe.front_facing(*ellipse, want="solid_angle").solid_angle
    if omega == 0.0:
        return 0.0
    return math.inf if omega < 1.0 / sys.float_info.max else 1.0 / omega


@pytest.mark.parametrize("family", FAMILY_NAMES)
def test_user_property_on_every_family(family):
    @given(ellipses(family))
    def check(ellipse):
        cone = ffe.front_facing(*ellipse)
        assert cone.kind in ffe.KINDS
        assert 0.0 <= cone.solid_angle <= 2 * math.pi
        assert cone.tan_major >= cone.tan_minor >= 0.0
        pdf = light_pdf(ellipse)
        if cone.solid_angle >= 1.0 / sys.float_info.max:
            assert math.isclose(pdf * cone.solid_angle, 1.0, rel_tol=1e-15)
        else:
            assert pdf == (0.0 if cone.solid_angle == 0.0 else math.inf)
    check()


@given(ellipses("exactly in-plane"))
def test_in_plane_family_is_in_plane(ellipse):
    assert ffe.front_facing(*ellipse).kind in ("observer_inside", "observer_on_rim", "edge_on")


@given(ellipses())
def test_mixed_families(ellipse):
    assert ffe.solid_angle(*ellipse) >= 0.0


@given(bad_ellipses())
def test_bad_input_names_its_field(case):
    ellipse, field = case
    with pytest.raises(ValueError, match="^" + field + ":"):
        ffe.front_facing(*ellipse)


def test_samples_are_reproducible_and_reach_their_kinds():
    assert sample("thin", 5, seed=1) == sample("thin", 5, seed=1)
    assert sample("thin", 5, seed=1) != sample("thin", 5, seed=2)
    kinds = Counter(ffe.front_facing(*e).kind for e in sample("exactly in-plane", 60))
    assert set(kinds) == {"observer_inside", "observer_on_rim", "edge_on"}, kinds
    with pytest.raises(ValueError, match="family"):
        ellipses("no such family")
