# SPDX-License-Identifier: MIT
# Type stubs of ffe (PEP 561: the package has py.typed). The runtime module
# is python/ffe/__init__.py; tests/python/test_packaging.py runs mypy.stubtest
# so that the two cannot drift apart (a new parameter must appear here).
from dataclasses import dataclass
from typing import Any, Dict, Iterable, Optional, Sequence, SupportsFloat, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str
__all__ = ["Cone", "BoundedCone", "SeedBreakdown", "front_facing_bounded", "front_facing",
           "front_facing_conjugate", "solid_angle", "cone_solid_angle", "solid_angle_bounds",
           "front_facing_many", "solid_angle_many", "status_message", "sample", "sample_inverse", "CULLED",
           "ConeArrays", "KINDS", "WANT", "TOL_MIN", "TOL_MAX"]

ffi: Any
lib: Any

Vec3 = Tuple[float, float, float]
# a number: a float, an int, a numpy scalar, a Fraction, ... (no strings: ValueError)
_Scalar = SupportsFloat
# a 3-vector: 3 numbers, or an array of shape (3,)
_Vector = Union[Sequence[_Scalar], npt.NDArray[Any]]
# the `want` keyword: "all", one name of WANT, or names of WANT
_Want = Union[str, Iterable[str]]

KINDS: Tuple[str, ...]
WANT: Dict[str, int]
CULLED: int

class SeedBreakdown(ArithmeticError): ...

@dataclass(frozen=True)
class Cone:
    kind: str
    dir: Optional[Vec3]
    major: Optional[Vec3]
    minor: Optional[Vec3]
    tan_major: Optional[float]
    tan_minor: Optional[float]
    solid_angle: Optional[float]
    def ellipse(self, distance: float = 1.0) -> Tuple[Vec3, Vec3, Vec3]: ...

@dataclass(frozen=True)
class BoundedCone(Cone):
    certified: bool = False
    tan_major_bound: float = ...
    tan_minor_bound: float = ...
    solid_angle_bound: float = ...
    fallback: bool = False

TOL_MIN: float
TOL_MAX: float

def front_facing(center: _Vector, axis_x: _Vector, axis_y: _Vector, len_x: _Scalar, len_y: _Scalar,
                 method: str = "robust", want: _Want = "all", tolerance: Optional[_Scalar] = None,
                 tol: Optional[_Scalar] = None) -> Cone: ...
def front_facing_bounded(center: _Vector, axis_x: _Vector, axis_y: _Vector, len_x: _Scalar,
                         len_y: _Scalar) -> BoundedCone: ...
def front_facing_conjugate(center: _Vector, a: _Vector, b: _Vector) -> Cone: ...
def solid_angle(center: _Vector, axis_x: _Vector, axis_y: _Vector, len_x: _Scalar, len_y: _Scalar) -> float: ...
def cone_solid_angle(tan_major: _Scalar, tan_minor: _Scalar) -> float: ...
def solid_angle_bounds(center: _Vector, axis_x: _Vector, axis_y: _Vector, len_x: _Scalar,
                       len_y: _Scalar) -> Tuple[float, float]: ...

@dataclass(frozen=True)
class ConeArrays:
    status: npt.NDArray[Any]
    kind: npt.NDArray[Any]
    dir: Optional[npt.NDArray[np.float64]]
    major: Optional[npt.NDArray[np.float64]]
    minor: Optional[npt.NDArray[np.float64]]
    tan_major: Optional[npt.NDArray[np.float64]]
    tan_minor: Optional[npt.NDArray[np.float64]]
    solid_angle: Optional[npt.NDArray[np.float64]]
    certified: Optional[npt.NDArray[np.bool_]] = ...
    tan_major_bound: Optional[npt.NDArray[np.float64]] = ...
    tan_minor_bound: Optional[npt.NDArray[np.float64]] = ...
    solid_angle_bound: Optional[npt.NDArray[np.float64]] = ...
    @property
    def ok(self) -> npt.NDArray[np.bool_]: ...
    @property
    def culled(self) -> npt.NDArray[np.bool_]: ...
    def kind_names(self) -> npt.NDArray[np.str_]: ...
    @classmethod
    def empty(cls, n: int, want: _Want = "all") -> "ConeArrays": ...

def status_message(status: int) -> str: ...
def front_facing_many(centers: npt.ArrayLike, axes_x: npt.ArrayLike, axes_y: npt.ArrayLike,
                      len_x: npt.ArrayLike, len_y: npt.ArrayLike, want: _Want = "all",
                      min_solid_angle: _Scalar = 0.0, threads: int = 1, errors: str = "raise",
                      out: Optional[ConeArrays] = None, tol: Optional[_Scalar] = None) -> ConeArrays: ...
def solid_angle_many(centers: npt.ArrayLike, axes_x: npt.ArrayLike, axes_y: npt.ArrayLike,
                     len_x: npt.ArrayLike, len_y: npt.ArrayLike, min_solid_angle: _Scalar = 0.0,
                     threads: int = 1, errors: str = "raise") -> npt.NDArray[np.float64]: ...
def sample(cone: Cone, u: npt.ArrayLike) -> npt.NDArray[np.float64]: ...
def sample_inverse(cone: Cone, dirs: npt.ArrayLike) -> npt.NDArray[np.float64]: ...
