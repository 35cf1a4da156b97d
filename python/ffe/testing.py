# SPDX-License-Identifier: MIT
"""Hypothesis strategies (and seeded samples) of ellipses, by input family:
the ones ffe's own property suite runs on, for testing code built on ffe.

    from hypothesis import given
    import ffe, ffe.testing

    @given(ffe.testing.ellipses("near edge-on"))
    def test_my_shader(ellipse):
        center, axis_x, axis_y, len_x, len_y = ellipse
        cone = ffe.front_facing(center, axis_x, axis_y, len_x, len_y)
        ...

Families (FAMILY_NAMES), each reaching the regime it names; an ellipse is a
tuple (center, axis_x, axis_y, len_x, len_y) with the observer at the origin,
built from a rotation (the ellipse frame) and the observer's position in it:

  generic                      observer within a few sizes, any side
  far                          distance / size 1e3 .. 1e15
  near edge-on                 height / distance 1e-18 .. 1e-3 (random frame)
  near edge-on (exact frame)   the same in the axis-aligned frame (exact height)
  circles, near-circles        len_x == len_y, or 1 - len_y/len_x in 1e-15 .. 1e-1
  thin                         len_y / len_x 1e-12 .. 1e-2
  huge and close               close above the interior (solid angle near 2 pi)
  frontal                      on or within 1e-15 .. 1e-3 of the axis through the center
  exactly in-plane             the observer exactly in the ellipse's plane (inside,
                               on the rim, or outside; exact signed-permutation frames)

ellipses(family=None)   a strategy of one family, or of all of them (mixed)
bad_ellipses()          a strategy of (ellipse, field): one argument made invalid
                        (NaN, inf, negative length, zero / non-unit / non-orthogonal
                        axis); ffe raises ValueError whose message starts with field
sample(name, n, seed)   n reproducible cases of a family, without Hypothesis

Needs hypothesis (pip install 'ffe[test]').
"""
import math
import random
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple, TypeVar

try:
    from hypothesis import strategies as st
except ImportError as _e:  # pragma: no cover
    raise ImportError("ffe.testing needs hypothesis: pip install 'ffe[test]' (or pip install hypothesis)") from _e

__all__ = ["Ellipse", "FAMILY_NAMES", "FAMILIES", "GENERATORS", "ellipses", "bad_ellipses",
           "sample", "strategy", "in_plane", "bad_input"]

Vec3 = Tuple[float, float, float]
Ellipse = Tuple[Vec3, Vec3, Vec3, float, float]
_T = TypeVar("_T")


class _HypothesisDraw:
    def __init__(self, draw: Callable[[Any], Any]) -> None:
        self._draw = draw

    def uniform(self, a: float, b: float) -> float:
        return float(self._draw(st.floats(a, b)))

    def choice(self, items: Sequence[_T]) -> _T:
        return self._draw(st.sampled_from(items))  # type: ignore[no-any-return]


class _RandomDraw:
    def __init__(self, rng: random.Random) -> None:
        self._rng = rng

    def uniform(self, a: float, b: float) -> float:
        return self._rng.uniform(a, b)

    def choice(self, items: Sequence[_T]) -> _T:
        return self._rng.choice(items)


def _rotation(d):
    while True:
        q = [d.uniform(-1, 1) for _ in range(4)]
        n = math.sqrt(sum(t * t for t in q))
        if n > 0.1:
            break
    w, x, y, z = (t / n for t in q)
    vx = (1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y))
    vy = (2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x))
    return vx, vy


def _assemble(d, lx, ly, local, frame=None):
    """Ellipse at the origin of its frame, the observer at `local` (frame
    coordinates); the library puts the observer at the origin, so the center
    is minus the observer's world position."""
    vx, vy = frame or _rotation(d)
    vz = (vx[1] * vy[2] - vx[2] * vy[1], vx[2] * vy[0] - vx[0] * vy[2], vx[0] * vy[1] - vx[1] * vy[0])
    px, py, pz = local
    center = tuple(-(px * vx[i] + py * vy[i] + pz * vz[i]) for i in range(3))
    return center, vx, vy, lx, ly


def _sizes(d, min_ratio=0.05, max_ratio=0.95):
    lx = d.uniform(0.1, 3.0)
    return lx, lx * d.uniform(min_ratio, max_ratio)


def generic(d):
    lx, ly = _sizes(d)
    local = (d.uniform(-5, 5), d.uniform(-5, 5), d.choice([-1.0, 1.0]) * d.uniform(0.05, 5))
    return _assemble(d, lx, ly, local)


def far(d):
    """distance / size from 1e3 to 1e15, any direction."""
    lx, ly = _sizes(d)
    dist = 10.0 ** d.uniform(3, 15)
    u = [d.uniform(-1, 1) for _ in range(3)]
    n = math.sqrt(sum(t * t for t in u))
    if n < 1e-3:
        u, n = [0.3, 0.4, 0.866], 1.0
    return _assemble(d, lx, ly, tuple(dist * t / n for t in u))


def _edge_position(d, lx, ly):
    r = d.choice([d.uniform(0.0, 0.9), d.uniform(1.1, 20.0)])
    phi = d.uniform(0, 2 * math.pi)
    px, py = r * lx * math.cos(phi), r * ly * math.sin(phi)
    h = 10.0 ** d.uniform(-18, -3) * max(math.hypot(px, py), lx)
    return px, py, d.choice([-1.0, 1.0]) * h


def near_edge_on(d):
    """Height / distance 1e-18..1e-3, projection inside or outside (not on the rim).
    In a rotated frame the exact height of the rounded input is what it is."""
    lx, ly = _sizes(d)
    return _assemble(d, lx, ly, _edge_position(d, lx, ly))


def near_edge_on_exact_frame(d):
    """The same with the axis-aligned frame, so the drawn height is exact."""
    lx, ly = _sizes(d)
    return _assemble(d, lx, ly, _edge_position(d, lx, ly), frame=((1.0, 0.0, 0.0), (0.0, 1.0, 0.0)))


def circles(d):
    """Exact circles and near-circles, lx/ly - 1 from 1e-15 to 1e-1."""
    lx = d.uniform(0.1, 3.0)
    ly = lx if d.choice(["exact", "near"]) == "exact" else min(lx, lx * (1 - 10.0 ** d.uniform(-15, -1)))
    local = (d.uniform(-5, 5), d.uniform(-5, 5), d.choice([-1.0, 1.0]) * d.uniform(0.05, 5))
    return _assemble(d, lx, ly, local)


def thin(d):
    """ly / lx from 1e-12 to 1e-2."""
    lx = d.uniform(0.1, 3.0)
    ly = lx * 10.0 ** d.uniform(-12, -2)
    local = (d.uniform(-5, 5), d.uniform(-5, 5), d.choice([-1.0, 1.0]) * d.uniform(0.01, 5))
    return _assemble(d, lx, ly, local)


def huge_close(d):
    """The observer close above the interior: solid angle near 2 pi."""
    lx = d.uniform(0.5, 3.0)
    ly = lx * d.uniform(0.3, 1.0)
    local = (d.uniform(-0.5, 0.5) * lx, d.uniform(-0.5, 0.5) * ly,
             d.choice([-1.0, 1.0]) * lx * 10.0 ** d.uniform(-12, -1))
    return _assemble(d, lx, ly, local)


def frontal(d):
    """On or within 1e-15..1e-3 of the axis through the center."""
    lx, ly = _sizes(d, 0.05, 1.0)
    off = 10.0 ** d.uniform(-15, -3)
    local = (off * d.uniform(-1, 1), off * d.uniform(-1, 1), d.choice([-1.0, 1.0]) * d.uniform(0.05, 10))
    return _assemble(d, lx, ly, local)


# signed permutations of the unit axes: frames whose entries are exact, so
# that the observer's height over the plane is exactly zero
_EXACT_FRAMES = [((1.0, 0.0, 0.0), (0.0, 1.0, 0.0)), ((0.0, 1.0, 0.0), (0.0, 0.0, 1.0)),
                 ((0.0, 0.0, 1.0), (1.0, 0.0, 0.0)), ((-1.0, 0.0, 0.0), (0.0, 0.0, 1.0)),
                 ((0.0, -1.0, 0.0), (-1.0, 0.0, 0.0)), ((0.0, 0.0, -1.0), (0.0, 1.0, 0.0))]


def in_plane(d):
    """The observer exactly in the ellipse's plane: strictly inside (kind
    observer_inside), exactly on the rim (observer_on_rim) or outside (edge_on)."""
    lx, ly = _sizes(d, 0.05, 1.0)
    where = d.choice(["inside", "rim", "outside"])
    if where == "rim":
        local = d.choice([(lx, 0.0, 0.0), (-lx, 0.0, 0.0), (0.0, ly, 0.0), (0.0, -ly, 0.0)])
    else:
        r = d.uniform(0.0, 0.9) if where == "inside" else d.uniform(1.1, 20.0)
        phi = d.uniform(0, 2 * math.pi)
        local = (r * lx * math.cos(phi), r * ly * math.sin(phi), 0.0)
    return _assemble(d, lx, ly, local, frame=d.choice(_EXACT_FRAMES))


# how an argument is made invalid: (field, function of the valid ellipse)
def _nan_center(e, d):
    c = list(e[0]); c[int(d.uniform(0, 2.999))] = d.choice([math.nan, math.inf, -math.inf])
    return (tuple(c),) + e[1:]


def _bad_len(i):
    def f(e, d):
        v = d.choice([-d.uniform(1e-300, 10.0), math.nan, math.inf])
        out = list(e); out[3 + i] = v
        return tuple(out)
    return f


def _zero_axis(i):
    def f(e, d):
        out = list(e); out[1 + i] = (0.0, 0.0, 0.0)
        return tuple(out)
    return f


def _scaled_axis(i):
    def f(e, d):
        s = d.choice([d.uniform(0.5, 0.99), d.uniform(1.01, 3.0)])
        out = list(e); out[1 + i] = tuple(s * t for t in e[1 + i])
        return tuple(out)
    return f


def _skew_axes(e, d):
    # axis_y tilted toward axis_x by an angle well beyond FFE_AXIS_TOLERANCE
    a = d.uniform(0.01, 1.0)
    vx, vy = e[1], e[2]
    n = math.sqrt(1 + a * a)
    return (e[0], vx, tuple((vy[i] + a * vx[i]) / n for i in range(3))) + e[3:]


_CORRUPTIONS = [("center", _nan_center), ("len_x", _bad_len(0)), ("len_y", _bad_len(1)),
                ("axis_x", _zero_axis(0)), ("axis_y", _zero_axis(1)), ("axis_x", _scaled_axis(0)),
                ("axis_y", _scaled_axis(1)), ("axis_y", _skew_axes)]


def bad_input(d):
    """((center, axis_x, axis_y, len_x, len_y), field): a generic ellipse with
    one argument made invalid; `field` is the one ffe names in its error."""
    field, corrupt = d.choice(_CORRUPTIONS)
    return corrupt(generic(d), d), field


# the families of valid input used by ffe's own suite (tests/python/cases.py)
GENERATORS = {
    "generic": generic,
    "far": far,
    "near edge-on": near_edge_on,
    "near edge-on (exact frame)": near_edge_on_exact_frame,
    "circles, near-circles": circles,
    "thin": thin,
    "huge and close": huge_close,
    "frontal": frontal,
}
_ALL_GENERATORS = dict(GENERATORS, **{"exactly in-plane": in_plane})
FAMILY_NAMES: Tuple[str, ...] = tuple(_ALL_GENERATORS)


def strategy(fn: Callable[[Any], _T]) -> "st.SearchStrategy[_T]":
    """A Hypothesis strategy from a family function of a draw source."""
    return st.composite(lambda draw: fn(_HypothesisDraw(draw)))()


FAMILIES: Dict[str, "st.SearchStrategy[Ellipse]"] = {name: strategy(fn) for name, fn in GENERATORS.items()}
_ALL_FAMILIES: Dict[str, "st.SearchStrategy[Ellipse]"] = {
    name: FAMILIES[name] if name in FAMILIES else strategy(fn) for name, fn in _ALL_GENERATORS.items()}


def ellipses(family: Optional[str] = None) -> "st.SearchStrategy[Ellipse]":
    """Strategy of valid ellipses (center, axis_x, axis_y, len_x, len_y) of one
    family of FAMILY_NAMES, or of every family (family=None)."""
    if family is None:
        return st.one_of(*_ALL_FAMILIES.values())
    if family not in _ALL_FAMILIES:
        raise ValueError("family: unknown %r (expected one of %s)" % (family, ", ".join(FAMILY_NAMES)))
    return _ALL_FAMILIES[family]


def bad_ellipses() -> "st.SearchStrategy[Tuple[Ellipse, str]]":
    """Strategy of (ellipse, field): one argument invalid, `field` its name."""
    return strategy(bad_input)


def sample(name: str, n: int, seed: int = 2017) -> List[Ellipse]:
    """n reproducible ellipses of family `name` (random.Random, no Hypothesis)."""
    rng = random.Random("%s/%d" % (name, seed))
    if name == "bad input":
        raise ValueError("sample: 'bad input' has no sample; use bad_ellipses()")
    if name not in _ALL_GENERATORS:
        raise ValueError("name: unknown family %r (expected one of %s)" % (name, ", ".join(FAMILY_NAMES)))
    return [_ALL_GENERATORS[name](_RandomDraw(rng)) for _ in range(n)]
