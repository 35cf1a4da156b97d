# SPDX-License-Identifier: MIT
"""The exact path (libffe_exact: C++17 on CGAL, GMP, MPFR), from Python.

classify(...)      the certified kind, deciding stage by stage (interval
                   arithmetic, then exact rationals), as a dict.
certified(...)     the certified path: the float result when its a-posteriori
                   bound proves the tolerance, else the exact path (a
                   BoundedCone; fallback says which).
correctly_rounded(...)  the correctly rounded front-facing ellipse in
                   stages (float, double-double, exact: ffe_front_facing_correctly_rounded),
                   as a RoundedCone saying which stage decided each output;
                   also ffe.front_facing(..., method="correctly_rounded").
front_facing(...)  correctly rounded tangents, solid angle (with their
                   enclosures) and directions, as an ExactCone (the fields of
                   Cone; dir, major, minor are None where the exact path gives
                   none: the kinds without a unique cone axis, and major,
                   minor of a circular cone).

The inputs are read as by ffe.front_facing (the float64 values as exact
rationals, the axes used as given); bad input raises ValueError naming the
field, and a precision or size limit raises ffe.exact.ExactLimit.
"""
import math
from dataclasses import dataclass
from typing import Optional, Tuple

from . import (Cone, _bounded_cone, _cone, _ellipse_args, _FIELDS_ELLIPSE, _message, _raise, _scalar,
               _want_flags)
from . import lib as _core
try:
    from ._ffe_exact_cffi import ffi, lib
except ImportError as _e:  # the extension is optional (setup.py builds it when it can)
    try:
        from ._build_info import EXACT_MISSING as _missing
    except ImportError:  # a checkout: `make python` builds it with EXACT=1 (the default when CGAL is found)
        _missing = ["the extension was not built (make EXACT=1 python, or install CGAL: see README)"]
    raise ImportError(
        "ffe.exact is not available: this ffe was built without its exact-path extension "
        "(ffe._ffe_exact_cffi). It needs, at build time, the CGAL, GMP and MPFR headers and a C++17 "
        "compiler (Debian: apt-get install libcgal-dev libgmp-dev libmpfr-dev g++), then a rebuild "
        "(pip install --force-reinstall --no-cache-dir --no-binary ffe 'ffe[exact]'). Missing at build time: %s"
        % "; ".join(_missing), name="ffe.exact") from _e

__all__ = ["classify", "front_facing", "certified", "correctly_rounded", "ExactCone", "RoundedCone",
           "ExactLimit", "STAGES", "CR_STAGES", "DEFAULT_TOLERANCE"]

# from include/ffe_exact.h (the one home of these numbers), through the extension
DEFAULT_TOLERANCE = lib.FFE_CERTIFIED_DEFAULT_TOLERANCE
_MIN_BITS, _MAX_BITS = lib.FFE_EXACT_MIN_BITS, lib.FFE_EXACT_MAX_BITS_LIMIT
_MIN_TOLERANCE, _MAX_TOLERANCE = lib.FFE_CERTIFIED_MIN_TOLERANCE, lib.FFE_CERTIFIED_MAX_TOLERANCE

STAGES = {1: "interval", 2: "exact"}
# the stages of ffe_front_facing_correctly_rounded (ffe_cr_stage); 0: not computed / not correctly rounded
CR_STAGES = {lib.FFE_CR_STAGE_FLOAT: "float", lib.FFE_CR_STAGE_DD: "double_double",
             lib.FFE_CR_STAGE_EXACT: "exact"}


class ExactLimit(ArithmeticError):
    """The exact path reached its precision or size limit (FFE_ERR_EXACT_LIMIT)."""


@dataclass(frozen=True)
class ExactCone(Cone):
    """Cone with the enclosures of the exact values: tan_major in
    [tan_major_lo, tan_major_hi], etc.; the values are those enclosed exact
    values rounded to nearest. bits: the precision that decided the roundings.
    dir_enclosure, major_enclosure, minor_enclosure: per component (lo, hi)
    around the exact directions (X-5), None where the direction is None."""

    tan_major_enclosure: Tuple[float, float] = (math.nan, math.nan)
    tan_minor_enclosure: Tuple[float, float] = (math.nan, math.nan)
    solid_angle_enclosure: Tuple[float, float] = (math.nan, math.nan)
    bits: int = 0
    stage: Optional[str] = None
    dir_enclosure: Optional[Tuple[Tuple[float, float], ...]] = None
    major_enclosure: Optional[Tuple[Tuple[float, float], ...]] = None
    minor_enclosure: Optional[Tuple[Tuple[float, float], ...]] = None


def _kind(k):
    return ffi.string(lib.ffe_kind_name(k)).decode()


def _check(st, args):
    if st == lib.FFE_OK:
        return
    if st == lib.FFE_ERR_EXACT_LIMIT:
        raise ExactLimit(_message(st))
    _raise(st, _FIELDS_ELLIPSE, _core.ffe_check_ellipse, args)


def classify(center, axis_x, axis_y, len_x, len_y):
    """{'kind', 'exact_circle', 'stage', 'stage_height', 'stage_rim',
    'stage_circular'}: the exact kind and which stage decided each part
    ('interval' or 'exact'; None where a decision was not needed)."""
    args = _ellipse_args(center, axis_x, axis_y, len_x, len_y)
    out = ffi.new("ffe_exact_classification *")
    _check(lib.ffe_exact_classify(*args, out), args)
    return {"kind": _kind(out.kind), "exact_circle": bool(out.exact_circle),
            "stage": STAGES[out.stage], "stage_height": STAGES[out.stage_height],
            "stage_rim": STAGES.get(out.stage_rim), "stage_circular": STAGES.get(out.stage_circular)}


def front_facing(center, axis_x, axis_y, len_x, len_y, max_bits=None) -> ExactCone:
    args = _ellipse_args(center, axis_x, axis_y, len_x, len_y)
    bits = lib.FFE_EXACT_DEFAULT_MAX_BITS if max_bits is None else int(max_bits)
    if not _MIN_BITS <= bits <= _MAX_BITS:
        raise ValueError("max_bits: must be in [%d, 2^%d], got %r"
                         % (_MIN_BITS, _MAX_BITS.bit_length() - 1, max_bits))
    out = ffi.new("ffe_exact_cone *")
    _check(lib.ffe_exact_front_facing(*args, bits, out), args)
    vec = lambda v: tuple(v)  # noqa: E731
    return ExactCone(
        kind=_kind(out.kind), dir=vec(out.dir) if out.directions >= 1 else None,
        major=vec(out.major) if out.directions >= 2 else None,
        minor=vec(out.minor) if out.directions >= 2 else None,
        tan_major=out.tan_major, tan_minor=out.tan_minor, solid_angle=out.solid_angle,
        tan_major_enclosure=(out.tan_major_lo, out.tan_major_hi),
        tan_minor_enclosure=(out.tan_minor_lo, out.tan_minor_hi),
        solid_angle_enclosure=(out.solid_angle_lo, out.solid_angle_hi),
        bits=out.bits, stage=STAGES.get(out.stage),
        dir_enclosure=_pairs(out.dir_lo, out.dir_hi) if out.directions >= 1 else None,
        major_enclosure=_pairs(out.major_lo, out.major_hi) if out.directions >= 2 else None,
        minor_enclosure=_pairs(out.minor_lo, out.minor_hi) if out.directions >= 2 else None)


def _pairs(lo, hi):
    return tuple((lo[j], hi[j]) for j in range(3))


def certified(center, axis_x, axis_y, len_x, len_y, tolerance=None):
    """The certified path (ffe_front_facing_certified): a BoundedCone whose
    kind is the exact kind and whose tan_major, tan_minor and solid_angle are
    within `tolerance` (relative, in [2^-52, 2^-10]; default 2^-40) of the
    exact values, with the bounds achieved and fallback=True when the exact
    path answered. Directions: the robust path's when certified (not bounded),
    the exact path's on fallback where it has them."""
    args = _ellipse_args(center, axis_x, axis_y, len_x, len_y)
    tol = 0.0 if tolerance is None else _scalar("tolerance", tolerance)
    if tolerance is not None and not (_MIN_TOLERANCE <= tol <= _MAX_TOLERANCE):
        raise ValueError("tolerance: must be in [2^%d, 2^%d], got %r"
                         % (math.frexp(_MIN_TOLERANCE)[1] - 1, math.frexp(_MAX_TOLERANCE)[1] - 1, tolerance))
    out = ffi.new("ffe_cone *")
    info = ffi.new("ffe_certified_info *")
    _check(lib.ffe_front_facing_certified(*args, tol, out, info), args)
    return _bounded_cone(out, info.bound, fallback=info.fallback)


@dataclass(frozen=True)
class RoundedCone(Cone):
    """Cone whose tan_major, tan_minor and solid_angle are the exact values
    rounded to nearest and whose kind is the exact kind; dir, major, minor are
    correctly rounded per component where the exact path defines them
    (directions: 2 for all three, 1 for dir only, 0 for none: then they are
    the robust path's). The *_stage fields name the stage that decided each
    output: "float", "double_double" or "exact" (None: not computed, or for
    dir_stage not correctly rounded)."""

    kind_stage: Optional[str] = None
    tan_major_stage: Optional[str] = None
    tan_minor_stage: Optional[str] = None
    solid_angle_stage: Optional[str] = None
    dir_stage: Optional[str] = None
    directions: int = 0


def correctly_rounded(center, axis_x, axis_y, len_x, len_y, want="all") -> RoundedCone:
    """ffe_front_facing_correctly_rounded (want="all") or its _want variant:
    the correctly rounded front-facing ellipse, decided by the cheapest of
    Ziv's three stages that can (include/ffe_exact.h, README). Fields not
    selected by want are None; a caller that needs no directions should say
    so (want=("tangents", "solid_angle")): the directions cost stage (b) about
    as much again, and the exact stage (about a millisecond) where their
    double-double enclosures do not decide them (very near circles, a
    component near zero or near a rounding midpoint)."""
    args = _ellipse_args(center, axis_x, axis_y, len_x, len_y)
    flags = _want_flags(want)
    out = ffi.new("ffe_cone *")
    info = ffi.new("ffe_cr_info *")
    _check(lib.ffe_front_facing_correctly_rounded_want(*args, flags, out, info), args)
    base = _cone(out, flags)
    return RoundedCone(**base.__dict__, kind_stage=CR_STAGES.get(info.kind),
                       tan_major_stage=CR_STAGES.get(info.tan_major),
                       tan_minor_stage=CR_STAGES.get(info.tan_minor),
                       solid_angle_stage=CR_STAGES.get(info.solid_angle),
                       dir_stage=CR_STAGES.get(info.dir), directions=info.directions)
