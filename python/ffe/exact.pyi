# SPDX-License-Identifier: MIT
# Type stubs of ffe.exact (runtime: exact.py; checked against it by mypy.stubtest).
from dataclasses import dataclass
from typing import Any, Dict, Optional, Tuple

from . import BoundedCone, Cone, _Scalar, _Vector, _Want

__all__ = ["classify", "front_facing", "certified", "correctly_rounded", "ExactCone", "RoundedCone",
           "ExactLimit", "STAGES", "CR_STAGES", "DEFAULT_TOLERANCE"]
ffi: Any
lib: Any
DEFAULT_TOLERANCE: float
STAGES: Dict[int, str]
CR_STAGES: Dict[int, str]

class ExactLimit(ArithmeticError): ...

@dataclass(frozen=True)
class ExactCone(Cone):
    tan_major_enclosure: Tuple[float, float] = ...
    tan_minor_enclosure: Tuple[float, float] = ...
    solid_angle_enclosure: Tuple[float, float] = ...
    bits: int = 0
    stage: Optional[str] = None
    dir_enclosure: Optional[Tuple[Tuple[float, float], ...]] = None
    major_enclosure: Optional[Tuple[Tuple[float, float], ...]] = None
    minor_enclosure: Optional[Tuple[Tuple[float, float], ...]] = None

def classify(center: _Vector, axis_x: _Vector, axis_y: _Vector, len_x: _Scalar, len_y: _Scalar) -> Dict[str, Any]: ...
def front_facing(center: _Vector, axis_x: _Vector, axis_y: _Vector, len_x: _Scalar, len_y: _Scalar,
                 max_bits: Optional[int] = None) -> ExactCone: ...
def certified(center: _Vector, axis_x: _Vector, axis_y: _Vector, len_x: _Scalar, len_y: _Scalar,
              tolerance: Optional[_Scalar] = None) -> BoundedCone: ...

@dataclass(frozen=True)
class RoundedCone(Cone):
    kind_stage: Optional[str] = None
    tan_major_stage: Optional[str] = None
    tan_minor_stage: Optional[str] = None
    solid_angle_stage: Optional[str] = None
    dir_stage: Optional[str] = None
    directions: int = 0

def correctly_rounded(center: _Vector, axis_x: _Vector, axis_y: _Vector, len_x: _Scalar, len_y: _Scalar,
                      want: _Want = "all") -> RoundedCone: ...
