"""Numbers in scene and case files: JSON numbers or hex-float strings
("0x1.8p+1"), with errors naming where they are."""


def number(v, where):
    if isinstance(v, bool):
        raise ValueError("%s: expected a number, got %r" % (where, v))
    if isinstance(v, (int, float)):
        return float(v)
    if isinstance(v, str):
        try:
            return float.fromhex(v) if "0x" in v.lower() else float(v)
        except ValueError:
            pass
    raise ValueError("%s: expected a number or a hex-float string, got %r" % (where, v))


def vector(v, where):
    if not isinstance(v, list) or len(v) != 3:
        raise ValueError("%s: expected a list of 3 numbers, got %r" % (where, v))
    return [number(t, "%s[%d]" % (where, i)) for i, t in enumerate(v)]
