# SPDX-License-Identifier: MIT
"""Replays tests/stress/worst.wc: the worst cases the stress driver found
(`make stress`), one per line in hex floats, each against the oracle. The
robust entry must meet the contract (8 ulp x max(1, kappa)); the conjugate
entry its own measured bound (README, "Accuracy": 16 ulp x max(1, kappa), the
principal frame of a, b being rounded)."""
import os

import pytest

import ffe
from measure import measure, scaled, ulp_error
from test_accuracy import BOUND_ULP, CONJUGATE_BOUND_ULP, world_reference

HERE = os.path.dirname(os.path.abspath(__file__))
WC = os.path.join(os.path.dirname(HERE), "stress", "worst.wc")


def _cases():
    out = []
    for line in open(WC):
        if line.startswith("#") or not line.strip():
            continue
        data, _, comment = line.partition("#")
        v = [float.fromhex(t) for t in data.split()]
        out.append(((tuple(v[0:3]), tuple(v[3:6]), tuple(v[6:9]), v[9], v[10]), comment.split()[0]))
    return out


CASES = _cases()


def test_the_file_has_both_entries():
    entries = {e for _, e in CASES}
    assert entries == {"robust", "conjugate"} and len(CASES) >= 10


@pytest.mark.parametrize("case,entry", CASES)
def test_worst_case(case, entry):
    m = measure(case)
    assert m is not None
    if entry == "robust":
        s = scaled(m)
        assert max(s.values()) <= BOUND_ULP, (case, s)
    else:
        c, vx, vy, lx, ly = case
        a, b = [lx * t for t in vx], [ly * t for t in vy]
        cone = ffe.front_facing_conjugate(c, a, b)
        ref = world_reference(c, a, b)
        assert ulp_error(cone.tan_major, ref[0]) <= CONJUGATE_BOUND_ULP * max(1.0, m["kappa_major"])
        assert ulp_error(cone.tan_minor, ref[1]) <= CONJUGATE_BOUND_ULP * max(1.0, m["kappa_minor"])
