# SPDX-License-Identifier: MIT
"""A test-only cross-check of the exact path's classification (ffe.exact.classify,
src/exact/exact.cpp), in Python fractions: the kinds decided with no rounding,
the float64 inputs taken as exact rationals.

It keeps its own reading of the ellipse on purpose (x = C.Vx, y = C.Vy,
z = det[C, Vx, Vy], the longer axis first), like the oracle
python/ffe/reference.py: a cross-check that called the library's reading
(src/internal.h, ffei_principal_frame_of) could not catch an error in it.
tests/python/test_reading.py checks that the two readings agree. Slow
(fractions of thousands of bits); not part of the package (it was
python/ffe/exact_kind.py; `python -m ffe report` uses ffe.exact.classify).
"""
from fractions import Fraction


def _f(v):
    return Fraction(float(v))


def local_coordinates(center, axis_x, axis_y):
    c = [_f(t) for t in center]
    u = [_f(t) for t in axis_x]
    v = [_f(t) for t in axis_y]
    n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
    x = sum(a * b for a, b in zip(c, u))
    y = sum(a * b for a, b in zip(c, v))
    z = sum(a * b for a, b in zip(c, n))
    return x, y, z


def _cubic_discriminant(a, b, c, d):
    return 18 * a * b * c * d - 4 * b ** 3 * d + b ** 2 * c ** 2 - 4 * a * c ** 3 - 27 * a ** 2 * d ** 2


def classify(center, axis_x, axis_y, len_x, len_y):
    """The exact kind: one of the library's kind names. The principal order
    (l1 >= l2) is the library's: the longer axis first."""
    lx, ly = _f(len_x), _f(len_y)
    x, y, z = local_coordinates(center, axis_x, axis_y)
    if lx < ly:
        lx, ly, x, y = ly, lx, y, x
    if lx == 0:
        return "point"
    if ly == 0:
        return "segment"
    if z == 0:
        rim = (lx * ly) ** 2 - (x * ly) ** 2 - (y * lx) ** 2
        return "observer_inside" if rim > 0 else ("observer_on_rim" if rim == 0 else "edge_on")
    # circular cone: a repeated positive eigenvalue of P = diag(a1, a2, 0) - c c^T
    a1, a2 = lx * lx, ly * ly
    P = [[a1 - x * x, -x * y, -x * z], [-x * y, a2 - y * y, -y * z], [-x * z, -y * z, -z * z]]
    tr = P[0][0] + P[1][1] + P[2][2]
    m2 = (P[0][0] * P[1][1] - P[0][1] ** 2) + (P[0][0] * P[2][2] - P[0][2] ** 2) \
        + (P[1][1] * P[2][2] - P[1][2] ** 2)
    det = -a1 * a2 * z * z
    # det(mu I - P) = mu^3 - tr mu^2 + m2 mu - det
    if _cubic_discriminant(Fraction(1), -tr, m2, -det) == 0:
        return "circular_cone"  # the repeated root is positive: mu3 < 0 is simple (S-2)
    return "generic"
