# SPDX-License-Identifier: MIT
"""Numbers in scene and case files, and reading those files.

One rule (the CLI and the report): a number is a JSON number or a hex-float
string ("0x1.8p+1", "-0x1p-1074"); any other string, bool, null, list or
object is rejected, and so is a value float64 cannot hold (a 400-digit
integer, 1e400, "0x1p+99999"). Errors name where the value is in the file
("ellipses[3].center[1]: ..."). The Python API takes real numbers only and
no strings at all (ffe._scalar).
"""
import json
import math
import re

HEX_FLOAT = re.compile(r"[ \t]*[+-]?0[xX](?:[0-9a-fA-F]+(?:\.[0-9a-fA-F]*)?|\.[0-9a-fA-F]+)"
                       r"(?:[pP][+-]?[0-9]+)?[ \t]*\Z")


class Unrepresentable:
    """A JSON number float64 cannot hold (kept as its text until it is used,
    so that the error can say where it is)."""
    __slots__ = ("text",)

    def __init__(self, text):
        self.text = text

    def __repr__(self):
        return _short_text(self.text)


def _parse_float(s):
    f = float(s)
    return f if math.isfinite(f) else Unrepresentable(s)


def _parse_int(s):
    # 310 digits are above DBL_MAX; also below the 4300-digit limit of int()
    return Unrepresentable(s) if len(s.lstrip("-")) > 309 else int(s)


# JSON with the numbers that overflow float64 kept as Unrepresentable
DECODER = json.JSONDecoder(parse_float=_parse_float, parse_int=_parse_int)


def loads(text):
    """json.loads with DECODER; raises json.JSONDecodeError, or RecursionError
    for deep nesting."""
    return DECODER.decode(text)


def _short_text(s, n=40, quote=repr):
    return quote(s) if len(s) <= n else quote(s[:n]) + "... (%d characters)" % len(s)


def describe(v):
    """A short description of a JSON value for error messages (bounded
    length whatever its size or depth)."""
    if isinstance(v, str):
        return "the string " + _short_text(v)
    if isinstance(v, Unrepresentable):
        return "the number " + _short_text(v.text, quote=str)
    if isinstance(v, list):
        return "a list of %d item%s" % (len(v), "" if len(v) == 1 else "s")
    if isinstance(v, dict):
        return "an object"
    if v is None:
        return "null"
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return repr(v)
    if isinstance(v, int):
        return "the integer %s" % _short_text(str(v), quote=str)
    return repr(v) if type(v).__name__ == "TooDeep" else type(v).__name__


def number(v, where):
    if isinstance(v, float):
        return v
    if isinstance(v, int) and not isinstance(v, bool):
        try:
            return float(v)
        except OverflowError:
            raise ValueError("%s: %s is too large for float64" % (where, describe(v))) from None
    if isinstance(v, Unrepresentable):
        raise ValueError("%s: %s is outside the float64 range" % (where, describe(v)))
    if isinstance(v, str) and HEX_FLOAT.match(v):
        try:
            return float.fromhex(v)
        except OverflowError:
            raise ValueError("%s: %s is outside the float64 range" % (where, describe(v))) from None
    raise ValueError("%s: expected a JSON number or a hex-float string such as \"0x1.8p+1\", got %s"
                     % (where, describe(v)))


def vector(v, where):
    if not isinstance(v, list) or len(v) != 3:
        raise ValueError("%s: expected a list of 3 numbers, got %s" % (where, describe(v)))
    return [number(t, "%s[%d]" % (where, i)) for i, t in enumerate(v)]
