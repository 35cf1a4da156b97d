# SPDX-License-Identifier: MIT
"""ffe: the front-facing ellipse that subtends the same solid angle as an
arbitrarily oriented ellipse (Heitz 2017), with high relative accuracy.

The observer is at the origin. See README.md for the accuracy contract, the
kinds of degenerate input and the error table.

>>> import ffe
>>> c = ffe.front_facing((0, 0, 2), (1, 0, 0), (0, 1, 0), 1.0, 0.5)
>>> c.kind, round(c.tan_major, 12), round(c.tan_minor, 12)
('generic', 0.5, 0.25)
"""
import math
import numbers
import reprlib
from collections.abc import Mapping, Sequence, Set
from dataclasses import dataclass
from typing import Optional, Tuple

import numpy as np

from ._ffe_cffi import ffi, lib

# the library's version (ffe_version(): FFE_VERSION_* of include/ffe.h, the one source)
__version__: str = ffi.string(lib.ffe_version()).decode()

__all__ = [
    "Cone",
    "BoundedCone",
    "SeedBreakdown",
    "front_facing_bounded",
    "front_facing",
    "front_facing_conjugate",
    "solid_angle",
    "cone_solid_angle",
    "solid_angle_bounds",
    "front_facing_many",
    "solid_angle_many",
    "status_message",
    "sample",
    "sample_inverse",
    "CULLED",
    "ConeArrays",
    "KINDS",
    "WANT",
    "TOL_MIN",
    "TOL_MAX",
]

Vec3 = Tuple[float, float, float]

KINDS = tuple(
    ffi.string(lib.ffe_kind_name(k)).decode()
    for k in range(7)
)


# Output selection: names accepted by the `want` keyword, and their C flags.
WANT = {
    "tangents": lib.FFE_WANT_TANGENTS,
    "solid_angle": lib.FFE_WANT_SOLID_ANGLE,
    "dir": lib.FFE_WANT_DIR,
    "axes": lib.FFE_WANT_AXES,
}


def _want_flags(want):
    """'all', one name of WANT, or an iterable of names -> C bitmask."""
    if isinstance(want, str):
        if want == "all":
            return lib.FFE_WANT_ALL
        want = (want,)
    if isinstance(want, (bytes, bytearray, Mapping)):
        names = None
    else:
        try:
            names = list(want)
        except TypeError:
            names = None
    if names is None:
        raise ValueError("want: must be 'all', a name or a list of names of %s, got %s"
                         % (sorted(WANT), _brief(want)))
    flags = 0
    for name in names:
        if not isinstance(name, str) or name not in WANT:
            raise ValueError("want: unknown output %s (expected 'all' or names of %s)"
                             % (_brief(name), sorted(WANT)))
        flags |= WANT[name]
    return flags


class SeedBreakdown(ArithmeticError):
    """The published (seed) method produced non-finite values or the wrong
    eigenvalue signs; it is the baseline, not the robust path."""


@dataclass(frozen=True)
class Cone:
    """The cone through an ellipse, as a front-facing ellipse.

    kind: one of KINDS. dir: unit axis toward the ellipse. major, minor: unit
    principal directions, (major, minor, dir) right-handed. tan_major >=
    tan_minor >= 0: half-angle tangents (+inf for the kinds without a finite
    ellipse). solid_angle: steradians in [0, 2 pi]. Fields not selected by
    `want` are None.
    """

    kind: str
    dir: Optional[Vec3]
    major: Optional[Vec3]
    minor: Optional[Vec3]
    tan_major: Optional[float]
    tan_minor: Optional[float]
    solid_angle: Optional[float]

    def ellipse(self, distance: float = 1.0):
        """The front-facing ellipse at `distance` along dir: (center,
        semi_major, semi_minor) as 3-tuples (semi-axis vectors)."""
        d = _scalar("distance", distance)
        if not 0.0 < d < math.inf:
            raise ValueError("distance: must be finite and > 0, got %r" % (d,))
        if self.tan_major is None or self.dir is None or self.major is None:
            raise ValueError("ellipse() needs tangents, dir and axes (computed with want='all')")
        if math.isinf(self.tan_major):
            raise ValueError(
                "kind %s: no finite front-facing ellipse (tan_major is inf)" % self.kind)
        center = tuple(d * v for v in self.dir)
        a = tuple(d * self.tan_major * v for v in self.major)
        b = tuple(d * self.tan_minor * v for v in self.minor)
        if not all(map(math.isfinite, center + a + b)):
            raise ValueError("distance: %r makes the ellipse overflow float64 (tan_major %r)"
                             % (d, self.tan_major))
        return center, a, b


@dataclass(frozen=True)
class BoundedCone(Cone):
    """Cone with proved relative error bounds (ffe_front_facing_bounded,
    proofs/certify.md): when certified, kind is the exact kind and
    |value - exact| <= bound * exact for tan_major, tan_minor and solid_angle
    (the bounds are inf when not certified). fallback: True when the certified
    path (method="certified") answered with the exact path (then the directions
    are the exact path's, correctly rounded, where it has them). The bounds do
    not cover the directions of a certified float result."""

    certified: bool = False
    tan_major_bound: float = math.inf
    tan_minor_bound: float = math.inf
    solid_angle_bound: float = math.inf
    fallback: bool = False


def _bounded_cone(c, b, fallback=False):
    base = _cone(c)
    return BoundedCone(**base.__dict__, certified=bool(b.certified),
                       tan_major_bound=b.tan_major, tan_minor_bound=b.tan_minor,
                       solid_angle_bound=b.solid_angle, fallback=bool(fallback))


_FIELDS_ELLIPSE = ("center", "axis_x", "axis_y", "len_x", "len_y")
_FIELDS_CONJUGATE = ("center", "a", "b")


_REPR = reprlib.Repr()
_REPR.maxstring = _REPR.maxother = 60
_REPR.maxlevel = 3


def _brief(v):
    """A short repr for error messages (bounded length and depth, never raises)."""
    try:
        return _REPR.repr(v)
    except Exception:  # a hostile __repr__
        return "<%s>" % type(v).__name__


def _what(v):
    if isinstance(v, np.ndarray):
        return "an array of shape %s and dtype %s" % (v.shape, v.dtype)
    return "%s (%s)" % (_brief(v), type(v).__name__)


def _scalar(name, v, index=None):
    """A real number as a float: int, float, a numpy real scalar or 0-d array,
    or another numbers.Real (Fraction, mpmath.mpf). Strings, bytes, bool,
    complex and arrays of another shape are ValueErrors naming the field
    (name[index] for a component), and so is a finite value too large for
    float64."""
    t = type(v)
    if t is float:
        return v
    if t is int:
        try:
            return float(v)
        except OverflowError:
            pass
    elif isinstance(v, float):  # numpy.float64 and other float subclasses
        return float(v)
    else:
        if t is np.ndarray:
            if v.ndim != 0:
                raise ValueError("%s: must be a real number, got %s" % (_field(name, index), _what(v)))
            v = v[()]
        if isinstance(v, (bool, np.bool_)) or not isinstance(v, numbers.Real):
            raise ValueError("%s: must be a real number (int, float or numpy real), got %s"
                             % (_field(name, index), _what(v)))
        try:
            f = float(v)
        except OverflowError:
            f = None
        except (TypeError, ValueError):
            raise ValueError("%s: must be a real number, got %s" % (_field(name, index), _what(v))) from None
        if f is not None and not (math.isinf(f) and not v == f):
            return f
    raise ValueError("%s: %s is too large for float64" % (_field(name, index), _brief(v)))


def _field(name, index):
    return name if index is None else "%s[%d]" % (name, index)


def _vec3(name, v):
    """Three real numbers: a (3,) array or a sequence of 3 (list, tuple);
    strings, bytes, mappings, sets and arrays of another shape are rejected."""
    t = type(v)
    if t is tuple or t is list:
        if len(v) != 3:
            raise ValueError("%s: must have 3 components, got %d" % (name, len(v)))
    elif isinstance(v, np.ndarray):
        if v.shape != (3,):
            raise ValueError("%s: must be 3 real numbers, got %s" % (name, _what(v)))
        if v.dtype.kind in "iuf":
            try:
                return v.astype(np.float64).tolist() if v.dtype.kind == "f" \
                    else [_scalar(name, x, i) for i, x in enumerate(v.tolist())]
            except OverflowError:
                pass
    elif isinstance(v, (str, bytes, bytearray, Mapping, Set)) or not isinstance(v, Sequence):
        raise ValueError("%s: must be a sequence of 3 numbers, got %s" % (name, _what(v)))
    elif len(v) != 3:
        raise ValueError("%s: must have 3 components, got %d" % (name, len(v)))
    return [_scalar(name, x, i) for i, x in enumerate(v)]


def _message(status):
    return ffi.string(lib.ffe_strerror(status)).decode()


def _raise(status, fields, checker, args):
    bad = ffi.new("int *")
    checker(*args, bad)
    field = fields[bad[0]] if 0 <= bad[0] < len(fields) else "input"
    raise ValueError("%s: %s" % (field, _message(status)))


def _call_ellipse(entry, args, *out_types):
    """Call the C entry on the ellipse arguments with fresh outputs of the
    given cffi types and return them; a bad status raises ValueError naming
    the offending field."""
    outs = [ffi.new(t) for t in out_types]
    st = entry(*args, *outs)
    if st != lib.FFE_OK:
        _raise(st, _FIELDS_ELLIPSE, lib.ffe_check_ellipse, args)
    return outs


def _cone(c, flags=None):
    if flags is None:
        flags = lib.FFE_WANT_ALL
    tangents = bool(flags & lib.FFE_WANT_TANGENTS)
    axes = bool(flags & lib.FFE_WANT_AXES)
    return Cone(
        kind=ffi.string(lib.ffe_kind_name(c.kind)).decode(),
        dir=tuple(c.dir) if flags & lib.FFE_WANT_DIR else None,
        major=tuple(c.major) if axes else None,
        minor=tuple(c.minor) if axes else None,
        tan_major=c.tan_major if tangents else None,
        tan_minor=c.tan_minor if tangents else None,
        solid_angle=c.solid_angle if flags & lib.FFE_WANT_SOLID_ANGLE else None,
    )


def _ellipse_args(center, axis_x, axis_y, len_x, len_y):
    return (
        _vec3("center", center),
        _vec3("axis_x", axis_x),
        _vec3("axis_y", axis_y),
        _scalar("len_x", len_x),
        _scalar("len_y", len_y),
    )


TOL_MIN = 2.0 ** -52  # FFE_TOL_MIN, the range of tol= (ffe_front_facing_tol)
TOL_MAX = 2.0 ** -3   # FFE_TOL_MAX


def _tol(tol):
    """tol= as a float in [TOL_MIN, TOL_MAX], else ValueError naming tol."""
    v = _scalar("tol", tol)
    if not TOL_MIN <= v <= TOL_MAX:
        raise ValueError("tol: must be in [2^-52, 2^-3] (a relative tolerance), got %r" % (v,))
    return v


def front_facing(center, axis_x, axis_y, len_x, len_y, method="robust", want="all",
                 tolerance=None, tol=None) -> Cone:
    """Front-facing ellipse of the ellipse with center `center`, orthonormal
    axis directions axis_x, axis_y and half-lengths len_x, len_y >= 0.

    method="robust" (default): the accurate path. method="certified": a
    BoundedCone whose kind is the exact kind and whose tangents and solid angle
    are proved within `tolerance` (relative; default 2^-40) of the exact values:
    the robust result when its certificate proves it, else the exact path
    (needs libffe_exact; see ffe.exact). method="correctly_rounded": a
    RoundedCone (ffe.exact.correctly_rounded): tangents and solid angle
    correctly rounded, the exact kind, directions correctly rounded where the
    exact path defines them; want is honoured (needs libffe_exact).
    method="seed": the published method, a
    baseline that is not robust (raises SeedBreakdown where it fails).
    want: "all" (default) or names of WANT ("tangents", "solid_angle", "dir",
    "axes"): only those are computed (robust and correctly_rounded methods);
    the others are None.
    tol (robust method only): a relative tolerance in [2^-52, 2^-3]
    (ffe_front_facing_tol): the cheapest evaluation proved within tol, as a
    BoundedCone whose bounds are the ones proved for these values (certified:
    every selected bound is <= tol; solid_angle_bound is inf when the solid
    angle is not wanted; dir and the axes are not bounded).
    Bad input raises ValueError naming the field.
    """
    if not isinstance(method, str):
        raise ValueError("method: must be 'robust', 'certified', 'correctly_rounded' or 'seed', got %s"
                         % _brief(method))
    if method == "correctly_rounded":
        if tolerance is not None:
            raise ValueError("tolerance: only for method='certified'")
        if tol is not None:
            raise ValueError("tol: only for method='robust' (method='correctly_rounded' is exact to the ulp)")
        from .exact import correctly_rounded
        return correctly_rounded(center, axis_x, axis_y, len_x, len_y, want=want)
    if method == "certified":
        if want != "all":
            raise ValueError("want: method 'certified' computes everything; use want='all'")
        from .exact import certified
        return certified(center, axis_x, axis_y, len_x, len_y, tolerance=tolerance)
    if tolerance is not None:
        raise ValueError("tolerance: only for method='certified'")
    args = _ellipse_args(center, axis_x, axis_y, len_x, len_y)
    flags = _want_flags(want)
    if tol is not None:
        if method != "robust":
            raise ValueError("tol: only for method='robust' (method='certified' takes tolerance=)")
        tv = _tol(tol)
        out = ffi.new("ffe_cone *")
        bound = ffi.new("ffe_error_bound *")
        st = lib.ffe_front_facing_tol(*args, flags, tv, out, bound)
        if st != lib.FFE_OK:
            _raise(st, _FIELDS_ELLIPSE, lib.ffe_check_ellipse, args)
        base = _cone(out, flags)
        return BoundedCone(**base.__dict__, certified=bool(bound.certified),
                           tan_major_bound=bound.tan_major, tan_minor_bound=bound.tan_minor,
                           solid_angle_bound=bound.solid_angle)
    out = ffi.new("ffe_cone *")
    if method == "robust":
        st = lib.ffe_front_facing_want(*args, flags, out)
    elif method == "seed":
        if flags != lib.FFE_WANT_ALL:
            raise ValueError("want: method 'seed' computes everything; use want='all'")
        st = lib.ffe_front_facing_seed(*args, out)
    else:
        raise ValueError("method: must be 'robust', 'certified', 'correctly_rounded' or 'seed', got %r"
                         % (method,))
    if st == lib.FFE_ERR_SEED_BREAKDOWN:
        raise SeedBreakdown(_message(st))
    if st != lib.FFE_OK:
        _raise(st, _FIELDS_ELLIPSE, lib.ffe_check_ellipse, args)
    return _cone(out, flags)


def front_facing_bounded(center, axis_x, axis_y, len_x, len_y) -> BoundedCone:
    """The robust result with its proved a-posteriori error bounds (no exact
    fallback, libffe only): certified is False where nothing is proved (the
    kinds other than generic, or an input too ill-conditioned to certify)."""
    args = _ellipse_args(center, axis_x, axis_y, len_x, len_y)
    out, bound = _call_ellipse(lib.ffe_front_facing_bounded, args, "ffe_cone *", "ffe_error_bound *")
    return _bounded_cone(out, bound)


def front_facing_conjugate(center, a, b) -> Cone:
    """Front-facing ellipse of {center + u a + v b : u^2 + v^2 <= 1} for any
    two conjugate semi-diameters a, b (not parallel)."""
    args = (_vec3("center", center), _vec3("a", a), _vec3("b", b))
    out = ffi.new("ffe_cone *")
    st = lib.ffe_front_facing_conjugate(*args, out)
    if st != lib.FFE_OK:
        _raise(st, _FIELDS_CONJUGATE, lib.ffe_check_conjugate, args)
    return _cone(out)


def solid_angle(center, axis_x, axis_y, len_x, len_y) -> float:
    """Solid angle (steradians) of the ellipse seen from the origin."""
    args = _ellipse_args(center, axis_x, axis_y, len_x, len_y)
    (out,) = _call_ellipse(lib.ffe_solid_angle, args, "double *")
    return out[0]


def cone_solid_angle(tan_major, tan_minor) -> float:
    """Solid angle of the elliptic cone with half-angle tangents
    tan_major >= tan_minor >= 0 (tan_major may be inf: a wedge)."""
    a = _scalar("tan_major", tan_major)
    b = _scalar("tan_minor", tan_minor)
    out = ffi.new("double *")
    st = lib.ffe_cone_solid_angle(a, b, out)
    if st != lib.FFE_OK:
        field = "tan_major" if (a != a or a < 0) else "tan_minor"
        raise ValueError("%s: %s" % (field, _message(st)))
    return out[0]


def solid_angle_bounds(center, axis_x, axis_y, len_x, len_y):
    """(lower, upper): conservative bounds on the solid angle, cheap (no
    solve), for culling; they hold for the exact solid angle."""
    args = _ellipse_args(center, axis_x, axis_y, len_x, len_y)
    lo, hi = _call_ellipse(lib.ffe_solid_angle_bounds, args, "double *", "double *")
    return lo[0], hi[0]


# numpy view of ffe_cone, laid out from the C struct itself
_CONE_DTYPE = np.dtype({
    "names": ["kind", "dir", "major", "minor", "tan_major", "tan_minor", "solid_angle"],
    "formats": [np.intc, (np.float64, 3), (np.float64, 3), (np.float64, 3),
                np.float64, np.float64, np.float64],
    "offsets": [ffi.offsetof("ffe_cone", f) for f in
                ("kind", "dir", "major", "minor", "tan_major", "tan_minor", "solid_angle")],
    "itemsize": ffi.sizeof("ffe_cone"),
})
_BOUND_DTYPE = np.dtype({
    "names": ["certified", "tan_major", "tan_minor", "solid_angle"],
    "formats": [np.intc, np.float64, np.float64, np.float64],
    "offsets": [ffi.offsetof("ffe_error_bound", f) for f in
                ("certified", "tan_major", "tan_minor", "solid_angle")],
    "itemsize": ffi.sizeof("ffe_error_bound"),
})
_STATUS_DTYPE = np.dtype(np.intc) if ffi.sizeof("ffe_status") == np.dtype(np.intc).itemsize \
    else np.dtype("i%d" % ffi.sizeof("ffe_status"))
_FLOAT_FIELDS = ("dir", "major", "minor", "tan_major", "tan_minor", "solid_angle")
# Where ffe_cone is kind (with its padding) in the first 8 bytes and then only doubles, an
# array of cones is also an (n, itemsize/8) array of doubles whose columns 1.. are the
# float fields: elements without a result are then set to NaN in one indexed write
# (about 10 ns per element, against 40 for six structured-field writes).
_NAN_COLUMNS = slice(1, None) if (
    _CONE_DTYPE.itemsize % 8 == 0 and _CONE_DTYPE.fields["kind"][1] == 0
    and min(_CONE_DTYPE.fields[f][1] for f in _FLOAT_FIELDS) == 8
    and sum(_CONE_DTYPE.fields[f][0].itemsize for f in _FLOAT_FIELDS) == _CONE_DTYPE.itemsize - 8) else None


@dataclass(frozen=True)
class ConeArrays:
    """Results of front_facing_many for n ellipses, as numpy arrays.

    status: int array (0 ok; CULLED for items skipped by min_solid_angle; else
    the element's error status, see status_message). kind: int array, an index
    into KINDS, -1 where status is not ok. dir, major, minor: (n, 3);
    tan_major, tan_minor, solid_angle: (n,), float64, C-contiguous (separate
    arrays). A field not selected by `want` is None. Items whose status is not
    ok hold NaN in every float field (never a value that looks valid).
    ConeArrays.empty(n, want) makes arrays to pass as front_facing_many(...,
    out=...).
    """

    status: np.ndarray
    kind: np.ndarray
    dir: Optional[np.ndarray]
    major: Optional[np.ndarray]
    minor: Optional[np.ndarray]
    tan_major: Optional[np.ndarray]
    tan_minor: Optional[np.ndarray]
    solid_angle: Optional[np.ndarray]
    # front_facing_many(..., tol=...) only (else None): the proved bounds, as
    # BoundedCone's, bool (n,) and float64 (n,); NaN / False where status is not ok
    certified: Optional[np.ndarray] = None
    tan_major_bound: Optional[np.ndarray] = None
    tan_minor_bound: Optional[np.ndarray] = None
    solid_angle_bound: Optional[np.ndarray] = None

    @classmethod
    def empty(cls, n, want="all"):
        """Uninitialised arrays for n results of `want`, for out= of
        front_facing_many: status, kind int64 (n,); dir, major, minor float64
        (n, 3); tan_major, tan_minor, solid_angle float64 (n,); None where not
        wanted."""
        if isinstance(n, (bool, np.bool_)) or not isinstance(n, (int, np.integer)) or n < 0:
            raise ValueError("n: must be an integer >= 0, got %s" % _brief(n))
        wanted = _wanted(_want_flags(want))
        return cls(status=np.empty(n, np.int64), kind=np.empty(n, np.int64),
                   **{f: (np.empty((n, 3) if f in _VEC_FIELDS else n) if w else None)
                      for f, w in wanted.items()})

    @property
    def ok(self):
        return self.status == lib.FFE_OK

    @property
    def culled(self):
        return self.status == lib.FFE_CULLED

    def kind_names(self):
        """The kinds as strings ('' where status is not ok)."""
        return np.array([KINDS[k] if k >= 0 else "" for k in self.kind])


CULLED = lib.FFE_CULLED


def status_message(status):
    """The C library's message for a status code."""
    return _message(int(status))


_VEC_FIELDS = ("dir", "major", "minor")
# Elements per thread in one C call: about 20 ms at 0.6 us per element, so that
# Python sees a KeyboardInterrupt (and other signals) between calls within
# about 0.05 s; the calls' results are the same as one call's (each element is
# computed alone).
_CHUNK = 1 << 15
_BATCH_MAX_THREADS = 64  # src/batch.c: the C entry starts at most this many
_INT_MAX = 2 ** 31 - 1


def _wanted(flags):
    axes = bool(flags & lib.FFE_WANT_AXES)
    tangents = bool(flags & lib.FFE_WANT_TANGENTS)
    return {"dir": bool(flags & lib.FFE_WANT_DIR), "major": axes, "minor": axes,
            "tan_major": tangents, "tan_minor": tangents,
            "solid_angle": bool(flags & lib.FFE_WANT_SOLID_ANGLE)}


def _holds_bool(v):
    """Whether a nested list or tuple holds a bool (numpy's conversion would
    silently make it 0 or 1 next to numbers)."""
    return any(isinstance(t, (bool, np.bool_)) or (isinstance(t, (list, tuple)) and _holds_bool(t))
               for t in v)


def _array(name, v, shape=None):
    """An ndarray of real numbers (not copied when it already is one; the
    conversion to contiguous float64 is done per chunk). Strings, bytes,
    mappings, sets, bool, complex and non-numbers are ValueErrors naming the
    field; shape, where given, must match exactly (no squeezing)."""
    if isinstance(v, (str, bytes, bytearray, Mapping, Set)):
        raise ValueError("%s: must be an array of real numbers, got %s" % (name, _what(v)))
    if isinstance(v, np.ma.MaskedArray):
        if np.ma.getmaskarray(v).any():
            raise ValueError("%s: masked elements have no value (fill them first)" % name)
        v = v.data
    if not isinstance(v, np.ndarray):
        if isinstance(v, (list, tuple)) and _holds_bool(v):
            # numpy would read [(False, False, 0)] as integers (the thorough profile)
            raise ValueError("%s: must be an array of real numbers, got a bool element" % name)
        try:
            v = np.asarray(v)
        except (TypeError, ValueError, OverflowError) as exc:
            raise ValueError("%s: must be an array of real numbers (%s)" % (name, exc)) from None
    k = v.dtype.kind
    if k == "c":
        raise ValueError("%s: complex values are not accepted (dtype %s)" % (name, v.dtype))
    if k not in "iufO":
        raise ValueError("%s: must be an array of real numbers, got dtype %s" % (name, v.dtype))
    if shape is not None and v.shape != shape:
        raise ValueError("%s: must have shape %s, got %s" % (name, shape, v.shape))
    if k == "O":  # e.g. Python ints beyond int64, or mixed objects: each element checked
        flat = [_scalar("%s[%d]" % (name, i), t) for i, t in enumerate(v.flat)]
        v = np.array(flat, dtype=np.float64).reshape(v.shape)
    return v


def _broadcast_inputs(names, values):
    """The batch inputs as arrays of shapes (n, 3) x 3 and (n,) x 2, numpy
    broadcasting a single vector (3,) or a single length () against the
    others (views with zero strides: nothing is copied). n comes from the
    arrays that have a leading dimension; every one of them must have the same
    n (no other broadcasting: a (1, 3) is not stretched, so that a wrong shape
    is an error naming its field)."""
    arrays = [_array(name, v) for name, v in zip(names, values)]
    n = None
    for i, (name, a) in enumerate(zip(names, arrays)):
        vector = i < 3
        single = (3,) if vector else ()
        if a.shape == single:
            continue
        if (vector and (a.ndim != 2 or a.shape[1] != 3)) or (not vector and a.ndim != 1):
            raise ValueError("%s: must have shape %s or %s, got %s"
                             % (name, "(n, 3)" if vector else "(n,)", single, a.shape))
        if n is None:
            n = a.shape[0]
        elif a.shape[0] != n:
            raise ValueError("%s: has %d elements, the arrays before it %d" % (name, a.shape[0], n))
    if n is None:
        raise ValueError("centers: at least one argument must be an array of n elements "
                         "(shape (n, 3) or (n,)); for one ellipse use front_facing")
    return [np.broadcast_to(a, (n, 3) if i < 3 else (n,)) for i, a in enumerate(arrays)]


def _threads(threads):
    if isinstance(threads, (bool, np.bool_)) or not isinstance(threads, (int, np.integer)) \
            or not 1 <= threads <= _INT_MAX:
        raise ValueError("threads: must be an integer in [1, 2^31 - 1], got %s" % _brief(threads))
    return int(threads)


def _check_out(out, n, wanted, inputs):
    if not isinstance(out, ConeArrays):
        raise ValueError("out: must be a ConeArrays (ConeArrays.empty(n, want)), got %s"
                         % _what(out))
    fields = {"status": True, "kind": True, **wanted}
    for f, w in fields.items():
        if not w:
            continue
        a = getattr(out, f)
        want_dtype = np.int64 if f in ("status", "kind") else np.float64
        shape = (n, 3) if f in _VEC_FIELDS else (n,)
        if not isinstance(a, np.ndarray) or a.dtype != want_dtype or a.shape != shape \
                or not a.flags.writeable:
            raise ValueError("out: %s must be a writable %s array of shape %s, got %s"
                             % (f, np.dtype(want_dtype), shape, _what(a)))
        for name, x in inputs:
            if np.may_share_memory(a, x):
                raise ValueError("out: %s overlaps the input %s" % (f, name))
    return {f: getattr(out, f) for f in fields}


def front_facing_many(centers, axes_x, axes_y, len_x, len_y, want="all",
                      min_solid_angle=0.0, threads=1, errors="raise", out=None,
                      tol=None) -> ConeArrays:
    """The robust path over arrays, in C calls of 2^15 x threads elements (no
    Python-level loop over elements; Ctrl-C interrupts between calls).

    centers, axes_x, axes_y: shape (n, 3), or (3,) for one vector shared by
    every element; len_x, len_y: shape (n,), or () for one length shared
    (numpy broadcasting, without copies); arrays of real numbers (int or float
    dtypes; converted to float64 chunk by chunk, so no copy is made of an
    input that is already float64). want: as in
    front_facing. min_solid_angle: skip (status CULLED) ellipses whose solid
    angle is provably below it (ffe_solid_angle_bounds). threads: C threads to
    use (results are identical bit for bit for any count). errors="raise": a
    bad element raises ValueError naming its index and field; errors="mark":
    bad elements get their status and NaN fields, and the others are computed
    as usual. out: a ConeArrays to write into (ConeArrays.empty(n, want), or
    an earlier result for the same n and want): status and kind int64 (n,),
    the wanted float fields float64 (n, 3) or (n,), writable, not overlapping
    the inputs; the results are identical to a call without out; it is
    returned (with None for the fields not wanted). tol: as in front_facing
    (ffe_front_facing_batch_tol): each element at that tolerance, with the
    proved bounds in the certified, tan_major_bound, tan_minor_bound and
    solid_angle_bound arrays (fresh arrays, also with out=).
    """
    names = ("centers", "axes_x", "axes_y", "len_x", "len_y")
    arrays = _broadcast_inputs(names, (centers, axes_x, axes_y, len_x, len_y))
    n = arrays[0].shape[0]
    flags = _want_flags(want)
    msa = _scalar("min_solid_angle", min_solid_angle)
    if not msa >= 0.0:
        raise ValueError("min_solid_angle: must be >= 0, got %r" % (min_solid_angle,))
    nthreads = _threads(threads)
    tv = None if tol is None else _tol(tol)
    if not isinstance(errors, str) or errors not in ("raise", "mark"):
        raise ValueError("errors: must be 'raise' or 'mark', got %s" % _brief(errors))
    wanted = _wanted(flags)
    if out is None:
        res = {"status": np.empty(n, np.int64), "kind": np.empty(n, np.int64)}
        for f, w in wanted.items():
            res[f] = np.empty((n, 3) if f in _VEC_FIELDS else n) if w else None
    else:
        res = _check_out(out, n, wanted, list(zip(names, arrays)))
    per_call = _CHUNK * min(nthreads, _BATCH_MAX_THREADS)
    m_max = min(n, per_call)
    cones = np.empty(m_max, dtype=_CONE_DTYPE)  # scratch: one chunk of C structs
    status = np.empty(m_max, dtype=_STATUS_DTYPE)
    cones_ptr = ffi.cast("ffe_cone *", ffi.from_buffer(cones))
    status_ptr = ffi.cast("ffe_status *", ffi.from_buffer(status))
    opt = ffi.new("ffe_batch_options *", {"want": flags, "min_solid_angle": msa,
                                          "threads": nthreads})
    fields = [f for f, w in wanted.items() if w]
    if tv is not None:
        bounds = np.empty(m_max, dtype=_BOUND_DTYPE)
        bounds_ptr = ffi.cast("ffe_error_bound *", ffi.from_buffer(bounds))
        res["certified"] = np.zeros(n, dtype=bool)
        for f in ("tan_major", "tan_minor", "solid_angle"):
            res[f + "_bound"] = np.empty(n)
    n_bad, first_bad = 0, None
    for start in range(0, n, per_call):
        stop = min(n, start + per_call)
        m = stop - start
        chunk = [np.ascontiguousarray(a[start:stop], dtype=np.float64) for a in arrays]
        ptrs = [ffi.cast("const double *", ffi.from_buffer(a)) for a in chunk]
        if tv is None:
            st = lib.ffe_front_facing_batch(m, *ptrs, opt, cones_ptr, status_ptr)
        else:
            st = lib.ffe_front_facing_batch_tol(m, *ptrs, opt, tv, cones_ptr, bounds_ptr,
                                                status_ptr)
        if st != lib.FFE_OK:  # the arguments were checked above
            raise ValueError("front_facing_many: %s" % _message(st))
        s = status[:m]
        not_ok = s != lib.FFE_OK
        no_result = np.flatnonzero(not_ok)
        c = cones[:m]
        if no_result.size:  # never a value that looks valid (nor the previous chunk's)
            if _NAN_COLUMNS is not None:
                c.view(np.float64).reshape(m, -1)[no_result, _NAN_COLUMNS] = np.nan
            else:
                for f in _FLOAT_FIELDS:
                    c[f][no_result] = np.nan
            c["kind"][no_result] = -1
            bad = np.flatnonzero(not_ok & (s != lib.FFE_CULLED))
            if bad.size:
                if first_bad is None:
                    first_bad = start + int(bad[0])
                n_bad += bad.size
        res["status"][start:stop] = s
        res["kind"][start:stop] = c["kind"]
        for f in fields:
            res[f][start:stop] = c[f]
        if tv is not None:
            bd = bounds[:m]
            res["certified"][start:stop] = (bd["certified"] != 0) & ~not_ok
            for f in ("tan_major", "tan_minor", "solid_angle"):
                col = bd[f].copy()
                col[not_ok] = np.nan
                res[f + "_bound"][start:stop] = col
    if errors == "raise" and first_bad is not None:
        i = first_bad
        args = [[float(t) for t in arrays[k][i]] for k in range(3)] + \
               [float(arrays[3][i]), float(arrays[4][i])]
        where = ffi.new("int *")
        lib.ffe_check_ellipse(*args, where)
        field = names[where[0]] if 0 <= where[0] < len(names) else "input"
        raise ValueError("%s[%d]: %s (%d bad elements in all)"
                         % (field, i, _message(int(res["status"][i])), n_bad))
    return ConeArrays(**res)


def solid_angle_many(centers, axes_x, axes_y, len_x, len_y, min_solid_angle=0.0, threads=1,
                     errors="raise"):
    """The solid angles of n ellipses (front_facing_many with want="solid_angle",
    broadcasting alike): a float64 array of shape (n,), NaN where an element
    is bad (errors="mark") or culled."""
    return front_facing_many(centers, axes_x, axes_y, len_x, len_y, want="solid_angle",
                             min_solid_angle=min_solid_angle, threads=threads,
                             errors=errors).solid_angle


# ---- sampling (src/sample.c, proofs/sampling.md) ----

def _sampler(cone):
    """An initialized ffe_sampler of a Cone; ValueError naming the field."""
    if not isinstance(cone, Cone):
        raise ValueError("cone: must be an ffe.Cone (from front_facing), got %s" % _what(cone))
    missing = [f for f in ("dir", "major", "minor", "tan_major", "tan_minor")
               if getattr(cone, f) is None]
    if missing:
        raise ValueError("cone.%s: not computed (use want='all')" % missing[0])
    if cone.kind not in KINDS:
        raise ValueError("cone.kind: unknown kind %r" % (cone.kind,))
    c = ffi.new("ffe_cone *")
    c.kind = KINDS.index(cone.kind)
    for f in ("dir", "major", "minor"):
        setattr(c, f, list(_vec3("cone." + f, getattr(cone, f))))
    c.tan_major = _scalar("cone.tan_major", cone.tan_major)
    c.tan_minor = _scalar("cone.tan_minor", cone.tan_minor)
    c.solid_angle = _scalar("cone.solid_angle", cone.solid_angle) if cone.solid_angle is not None else 0.0
    s = ffi.new("ffe_sampler *")
    st = lib.ffe_sampler_init(c, s)
    if st == lib.FFE_ERR_ZERO_SOLID_ANGLE:
        raise ValueError("cone.kind: %s: %s" % (cone.kind, _message(st)))
    if st != lib.FFE_OK:
        raise ValueError("cone: %s" % _message(st))
    return s


def _rows(name, v, width):
    v = _array(name, v)
    single = v.ndim == 1
    if single:
        v = v.reshape(1, -1)
    if v.ndim != 2 or v.shape[1] != width:
        raise ValueError("%s: must have shape (n, %d) or (%d,), got %s" % (name, width, width, v.shape))
    return np.ascontiguousarray(v, dtype=np.float64), single


def sample(cone, u):
    """Directions uniformly distributed in the cone's solid angle: u of shape
    (n, 2) in [0, 1) (or (2,)) -> unit directions (n, 3) (or (3,)), world
    frame; the density of a direction is 1/cone.solid_angle. The map is
    area-preserving and monotone in each coordinate (README, "Sampling"); one
    C call per array. Kinds edge_on, segment and point have no solid angle:
    ValueError naming cone.kind; u outside [0, 1): ValueError naming the
    element."""
    s = _sampler(cone)
    u, single = _rows("u", u, 2)
    bad = ~((u >= 0.0) & (u < 1.0))
    if bad.any():
        i, j = map(int, np.argwhere(bad)[0])
        raise ValueError("u[%d, %d]: must be in [0, 1), got %r" % (i, j, float(u[i, j])))
    n = u.shape[0]
    out = np.empty((n, 3), dtype=np.float64)
    st = lib.ffe_sample_batch(s, n, ffi.cast("const double *", ffi.from_buffer(u)),
                              ffi.cast("double *", ffi.from_buffer(out)))
    if st != lib.FFE_OK:  # pragma: no cover (checked above)
        raise ValueError("u: %s" % _message(st))
    return out[0] if single else out


def sample_inverse(cone, dirs):
    """The inverse of sample: directions (n, 3) (any nonzero length; or (3,))
    inside the cone -> their (u1, u2), shape (n, 2) (or (2,)), in [0, 1). A
    direction outside the cone (beyond rounding) is a ValueError naming it."""
    s = _sampler(cone)
    d, single = _rows("dirs", dirs, 3)
    n = d.shape[0]
    out = np.empty((n, 2), dtype=np.float64)
    status = np.empty(n, dtype=_STATUS_DTYPE)
    lib.ffe_sample_inverse_batch(s, n, ffi.cast("const double *", ffi.from_buffer(d)),
                                 ffi.cast("double *", ffi.from_buffer(out)),
                                 ffi.cast("ffe_status *", ffi.from_buffer(status)))
    bad = np.flatnonzero(status != lib.FFE_OK)
    if bad.size:
        i = int(bad[0])
        raise ValueError("dirs[%d]: %s (%d of %d directions)" % (i, _message(int(status[i])), bad.size, n))
    return out[0] if single else out
