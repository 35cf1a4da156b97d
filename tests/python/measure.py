# SPDX-License-Identifier: MIT
"""Errors of the library against the oracle, in ulps, with condition numbers.

ulp(v) = 2^max(floor(log2 |v|) - 52, -1074): the spacing of binary64 numbers at v.
Angles are in units of 2^-52 radians.
"""
import math

import mpmath as mp

import ffe
import oracle


def ulp_error(got, ref):
    return oracle.ulp_error(got, ref)


def angle_ulps(ref_vec, got_vec, up_to_sign=False):
    if not all(math.isfinite(t) for t in got_vec):
        return math.inf
    with mp.workdps(50):
        g = [mp.mpf(t) for t in got_vec]
        r = [mp.mpf(t) for t in ref_vec]
        cr = [r[1] * g[2] - r[2] * g[1], r[2] * g[0] - r[0] * g[2], r[0] * g[1] - r[1] * g[0]]
        d = sum(a * b for a, b in zip(r, g))
        if up_to_sign:
            d = abs(d)
        return float(mp.atan2(mp.sqrt(sum(t * t for t in cr)), d) / mp.mpf(2) ** -52)


def measure(case, method="robust"):
    """Errors of one case: a dict, or None when the case is in the plane."""
    try:
        ref = oracle.reference(*case)
    except ValueError:
        return None
    try:
        cone = ffe.front_facing(*case, method=method)
    except ffe.SeedBreakdown:
        return {"breakdown": True, "ref": ref}
    om_ref = oracle.cone_solid_angle(ref.tan_major, ref.tan_minor)
    k_om = oracle.solid_angle_kappa(ref)
    out = {
        "breakdown": False,
        "ref": ref,
        "cone": cone,
        "tan_major": ulp_error(cone.tan_major, ref.tan_major),
        "tan_minor": ulp_error(cone.tan_minor, ref.tan_minor),
        "solid_angle": ulp_error(cone.solid_angle, om_ref),
        "kappa_major": ref.kappa_major,
        "kappa_minor": ref.kappa_minor,
        "kappa_solid_angle": k_om,
        "dir": angle_ulps(ref.dir_world, cone.dir),
        "kappa_dir": ref.kappa_dir,
        "finite": all(math.isfinite(v) for v in
                      (cone.tan_major, cone.tan_minor, cone.solid_angle) + cone.dir),
    }
    t1, t2 = float(ref.tan_major), float(ref.tan_minor)
    gap = 1.0 - (t2 / t1) ** 2
    out["major_gap"] = gap
    out["major"] = angle_ulps(ref.major_world, cone.major, up_to_sign=True)
    return out


def scaled(m):
    """Each error divided by max(1, kappa) of its output."""
    return {
        "tan_major": m["tan_major"] / max(1.0, m["kappa_major"]),
        "tan_minor": m["tan_minor"] / max(1.0, m["kappa_minor"]),
        "solid_angle": m["solid_angle"] / max(1.0, m["kappa_solid_angle"]),
    }
