# SPDX-License-Identifier: MIT
"""Command line: `python -m ffe solve SCENE.json [--json] [--method M] [--strict]`,
and `python -m ffe savings [ROOM.json]` (what output flags, culling and threads
save on a room of many lights; see ffe/savings.py), and
`python -m ffe report [CASES.json] --out DIR` (the degenerate-case report; see
ffe/report.py).

SCENE.json ("-": standard input) holds {"observer": [x, y, z], "ellipses":
[...]} (observer optional, default the origin). Each ellipse is an object with
a "name" and either "center", "axis_x", "axis_y", "len_x", "len_y"
(orthonormal axes) or "center", "a", "b" (conjugate semi-diameters). Numbers
are JSON numbers or hex-float strings such as "0x1.8p+1" (no other strings).
Prints, per ellipse, the kind, the front-facing ellipse (axis, principal
directions, half-angle tangents) and the solid angle. A rejected ellipse is
reported with the reason (naming where it is in the file) and does not stop
the others.

Exit status: 0 the scene was solved (rejected ellipses are in the output);
1 with --strict, when at least one ellipse was rejected; 2 the file cannot be
read, is not JSON (UTF-8) or is not a scene (the top level is not an object,
"ellipses" is not a list, the observer is bad), or bad arguments.
"""
import argparse
import json
import math
import os
import re
import shutil
import sys
import tempfile
import textwrap
from array import array

from . import SeedBreakdown, __version__, front_facing, front_facing_conjugate
from ._numbers import DECODER, describe, loads, number as _number, vector as _vector


class SceneError(ValueError):
    """The file is not a scene (exit status 2)."""


# ---------------------------------------------------------------- reading

_WS = re.compile(r"[ \t\n\r]*")
_AXES, _CONJUGATE, _REJECTED = 0, 1, 2
_N_VALUES = 11  # center, axis_x, axis_y, len_x, len_y (conjugate: center, a, b and 2 unused)


def _name(e, i):
    v = e.get("name") if isinstance(e, dict) else None
    if isinstance(v, str):
        return v if len(v) <= 200 else v[:200] + "..."
    if isinstance(v, (int, float)) and not isinstance(v, bool):
        return repr(v)
    return "ellipse %d" % i


def parse_ellipse(e, i):
    """(kind, values, message): an ellipse object of a scene read into 11
    floats, or rejected with a message naming its path."""
    where = "ellipses[%d]" % i
    if not isinstance(e, dict):
        return _REJECTED, None, "%s: expected an object with center, axis_x, axis_y, len_x, len_y " \
                                "(or center, a, b), got %s" % (where, describe(e))
    try:
        if "center" not in e:
            raise ValueError("%s.center: missing" % where)
        vals = _vector(e["center"], where + ".center")
        if "a" in e or "b" in e:
            for f in ("a", "b"):
                if f not in e:
                    raise ValueError("%s.%s: missing (conjugate semi-diameters need a and b)" % (where, f))
                vals += _vector(e[f], "%s.%s" % (where, f))
            return _CONJUGATE, vals + [0.0, 0.0], None
        for f in ("axis_x", "axis_y", "len_x", "len_y"):
            if f not in e:
                raise ValueError("%s.%s: missing" % (where, f))
        vals += _vector(e["axis_x"], where + ".axis_x") + _vector(e["axis_y"], where + ".axis_y")
        vals += [_number(e["len_x"], where + ".len_x"), _number(e["len_y"], where + ".len_y")]
        return _AXES, vals, None
    except ValueError as exc:
        return _REJECTED, None, str(exc)


class ParsedScene:
    """The ellipses of a scene in compact form (11 doubles each, a kind byte,
    a name, rejections by index), so that a large scene does not stay in
    memory as a JSON tree."""

    def __init__(self):
        self.observer = [0.0, 0.0, 0.0]
        self.reset()

    def reset(self):
        self.values, self.kinds, self.names, self.rejected = array("d"), bytearray(), [], {}

    def add(self, e):
        i = len(self.names)
        kind, vals, msg = parse_ellipse(e, i)
        self.names.append(_name(e, i))
        self.kinds.append(kind)
        self.values.extend(vals if vals is not None else [0.0] * _N_VALUES)
        if msg is not None:
            self.rejected[i] = msg

    def __len__(self):
        return len(self.names)

    def ellipse(self, i):
        v = self.values[_N_VALUES * i:_N_VALUES * (i + 1)]
        return self.kinds[i], [list(v[0:3]), list(v[3:6]), list(v[6:9]), v[9], v[10]]


_STRING = re.compile(r'"(?:[^"\\\x00-\x1f]|\\.)*"', re.S)


class TooDeep:
    """A JSON value nested too deeply for the parser (Python's recursion
    limit), skipped by a bracket count so that the rest of the file is read."""

    def __repr__(self):
        return "a value nested too deeply to read"


def _decode(text, i):
    """DECODER.raw_decode, but a value nested too deeply is skipped (its
    brackets counted without recursion) and returned as TooDeep()."""
    try:
        return DECODER.raw_decode(text, i)
    except RecursionError:
        pass
    depth, n = 0, len(text)
    while i < n:
        ch = text[i]
        if ch == '"':
            m = _STRING.match(text, i)
            if m is None:
                raise json.JSONDecodeError("Unterminated string", text, i)
            i = m.end()
            continue
        if ch in "[{":
            depth += 1
        elif ch in "]}":
            depth -= 1
            if depth < 0:
                raise json.JSONDecodeError("Unbalanced brackets", text, i)
        i += 1
        if depth == 0:
            return TooDeep(), i
    raise json.JSONDecodeError("Unterminated nesting", text, n)


def _expect(text, i, ch, what):
    if not text.startswith(ch, i):
        raise json.JSONDecodeError("Expecting %s" % what, text, i)
    return _WS.match(text, i + 1).end()


def scan_scene(text):
    """Read a scene from JSON text: the top-level object is scanned member by
    member and the "ellipses" list item by item (each item's JSON tree is
    dropped once it is read). Raises json.JSONDecodeError, RecursionError
    (deep nesting) or SceneError."""
    i = _WS.match(text).end()
    if not text.startswith("{", i):
        value = loads(text)  # JSONDecodeError if it is not JSON at all
        raise SceneError("not a scene: the top level must be an object {\"observer\": [x, y, z], "
                         "\"ellipses\": [...]}, got %s" % describe(value))
    scene = ParsedScene()
    members = {}
    i = _WS.match(text, i + 1).end()
    if text.startswith("}", i):
        i += 1
    else:
        while True:
            if not text.startswith('"', i):
                raise json.JSONDecodeError("Expecting property name enclosed in double quotes", text, i)
            key, i = DECODER.raw_decode(text, i)
            i = _expect(text, _WS.match(text, i).end(), ":", "':' delimiter")
            if key == "ellipses" and text.startswith("[", i):
                scene.reset()  # a repeated key replaces the earlier value, as in json.loads
                members[key] = scene
                i = _WS.match(text, i + 1).end()
                if text.startswith("]", i):
                    i += 1
                else:
                    while True:
                        e, i = _decode(text, i)
                        scene.add(e)
                        i = _WS.match(text, i).end()
                        if text.startswith("]", i):
                            i += 1
                            break
                        i = _expect(text, i, ",", "',' delimiter")
            else:
                members[key], i = _decode(text, i)
            i = _WS.match(text, i).end()
            if text.startswith("}", i):
                i += 1
                break
            i = _expect(text, i, ",", "',' delimiter")
    i = _WS.match(text, i).end()
    if i != len(text):
        raise json.JSONDecodeError("Extra data", text, i)
    ell = members.get("ellipses", scene)
    if ell is not scene:
        raise SceneError("ellipses: expected a list of ellipse objects, got %s" % describe(ell))
    if "observer" in members:
        try:
            scene.observer = _vector(members["observer"], "observer")
        except ValueError as exc:
            raise SceneError(str(exc)) from None
        if not all(map(math.isfinite, scene.observer)):
            raise SceneError("observer: NaN or infinite coordinate")
    return scene


def read_scene(path):
    """A ParsedScene from a file ("-": standard input); SceneError (exit
    status 2) naming the path for anything but a scene."""
    label = "standard input" if path == "-" else path
    try:
        if path == "-":
            text = sys.stdin.buffer.read().decode("utf-8-sig")
        else:
            with open(path, encoding="utf-8-sig") as f:
                text = f.read()
    except UnicodeDecodeError as exc:
        raise SceneError("cannot read scene %s: not UTF-8 text (byte 0x%02x at offset %d)"
                         % (label, exc.object[exc.start], exc.start)) from None
    except OSError as exc:
        raise SceneError("cannot read scene %s: %s" % (label, exc.strerror or exc)) from None
    try:
        return scan_scene(text)
    except json.JSONDecodeError as exc:
        raise SceneError("cannot read scene %s: not JSON: %s" % (label, exc)) from None
    except RecursionError:
        raise SceneError("cannot read scene %s: JSON nested too deeply" % label) from None
    except SceneError as exc:
        raise SceneError("%s: %s" % (label, exc)) from None


# ---------------------------------------------------------------- solving

def _solve(kind, args, observer, method):
    center = [c - o for c, o in zip(args[0], observer)]  # one rounding per component
    if kind == _CONJUGATE:
        if method != "robust":
            raise ValueError("a, b: conjugate semi-diameters are solved by the robust method only")
        return front_facing_conjugate(center, args[1], args[2])
    return front_facing(center, *args[1:], method=method)


def solve_parsed(scene, method="robust"):
    """Yield (name, Cone or error message) for each ellipse of a ParsedScene."""
    errors = (ValueError, ArithmeticError)  # SeedBreakdown, ffe.exact.ExactLimit
    for i, name in enumerate(scene.names):
        if i in scene.rejected:
            yield name, scene.rejected[i]
            continue
        try:
            yield name, _solve(*scene.ellipse(i), scene.observer, method)
        except errors as exc:
            yield name, str(exc)


def solve_scene(scene, method="robust"):
    """Yield (name, Cone or error message) for each ellipse of a scene dict
    (as json.load gives it); ValueError if it is not a scene."""
    if not isinstance(scene, dict):
        raise ValueError("not a scene: the top level must be an object, got %s" % describe(scene))
    parsed = ParsedScene()
    ellipses = scene.get("ellipses", [])
    if not isinstance(ellipses, list):
        raise ValueError("ellipses: expected a list of ellipse objects, got %s" % describe(ellipses))
    parsed.observer = _vector(scene.get("observer", [0, 0, 0]), "observer")
    for e in ellipses:
        parsed.add(e)
    return solve_parsed(parsed, method)


# ---------------------------------------------------------------- output

def _fmt_vec(v):
    return "(" + ", ".join("%+.6f" % t for t in v) + ")"


def _table_row(name, r):
    if isinstance(r, str):
        return "%s\n  rejected: %s\n" % (name, r)
    out = ["%s\n  kind         %s\n" % (name, r.kind),
           "  solid angle  %.17g sr\n" % r.solid_angle,
           "  tan_major    %.17g  (half-angle %.9g deg)\n" % (r.tan_major, math.degrees(math.atan(r.tan_major))),
           "  tan_minor    %.17g  (half-angle %.9g deg)\n" % (r.tan_minor, math.degrees(math.atan(r.tan_minor))),
           "  dir          %s\n  major        %s\n  minor        %s\n"
           % (_fmt_vec(r.dir), _fmt_vec(r.major), _fmt_vec(r.minor))]
    if hasattr(r, "certified"):
        out.append("  certified    %s, bound %.3g (%s)\n" % (
            r.certified, max(r.tan_major_bound, r.tan_minor_bound, r.solid_angle_bound),
            "exact path" if r.fallback else "float result"))
    return "".join(out)


def _json_safe(v):
    if isinstance(v, float) and not math.isfinite(v):
        return "inf" if v > 0 else ("-inf" if v < 0 else "nan")
    if isinstance(v, (list, tuple)):
        return [_json_safe(x) for x in v]
    return v


def _json_row(name, r):
    if isinstance(r, str):
        row = {"name": name, "error": r}
    else:
        row = {"name": name, **{k: _json_safe(v) for k, v in r.__dict__.items()}}
    return textwrap.indent(json.dumps(row, indent=2), "  ")


def _write_results(scene, method, as_json, out):
    """Solve and write; returns the number of rejected ellipses. The table's
    first line has the counts: the rows go to a temporary file first (a
    large scene's output is not kept in memory)."""
    rejected = 0
    if as_json:
        out.write("[")
        for k, (name, r) in enumerate(solve_parsed(scene, method)):
            rejected += isinstance(r, str)
            out.write((",\n" if k else "\n") + _json_row(name, r))
        out.write("\n]\n" if len(scene) else "]\n")
        return rejected
    with tempfile.SpooledTemporaryFile(max_size=1 << 23, mode="w+", encoding="utf-8") as rows:
        for name, r in solve_parsed(scene, method):
            rejected += isinstance(r, str)
            rows.write(_table_row(name, r))
        n = len(scene)
        out.write("%d ellipses, %d solved, %d rejected\n\n" % (n, n - rejected, rejected))
        rows.seek(0)
        shutil.copyfileobj(rows, out)
    return rejected


def _solve_command(args):
    if args.method == "certified":
        try:
            from . import exact  # noqa: F401
        except ImportError as exc:
            sys.stderr.write("error: --method certified needs the exact path (libffe_exact, "
                             "ffe.exact): %s\n" % exc)
            return 2
    try:
        scene = read_scene(args.scene)
    except SceneError as exc:
        sys.stderr.write("error: %s\n" % exc)
        return 2
    rejected = _write_results(scene, args.method, args.json, sys.stdout)
    sys.stdout.flush()
    # Rejected ellipses are reported in the output; the exit status is 0 once
    # the scene itself could be read, unless --strict.
    return 1 if (args.strict and rejected) else 0


def _savings(args):
    from .savings import run
    path = args.scene
    if path is None:
        # the bundled room: from the current directory, else from this checkout
        here = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
        candidates = [os.path.join("examples", "room.json"), os.path.join(here, "examples", "room.json")]
        path = next((c for c in candidates if os.path.exists(c)), candidates[-1])
    if not args.threshold >= 0 or args.repeat < 1:
        sys.stderr.write("error: --threshold must be >= 0 and --repeat >= 1\n")
        return 2
    try:
        run(path, args.threshold, args.repeat, out=sys.stdout)
    except (OSError, json.JSONDecodeError, ValueError, RecursionError) as exc:
        sys.stderr.write("error: %s: %s\n" % (path, exc))
        return 2
    return 0


def _report(args):
    from .report import ReportError, main as report_main
    try:
        lines = report_main(args.cases, args.out)
    except ReportError as exc:
        sys.stderr.write("error: %s\n" % exc)
        return 2
    sys.stdout.write("\n".join(lines[:8 + lines.count("")]) + "\n")
    sys.stdout.write("(full report: %s/report.md, report.json and the plots)\n" % args.out)
    return 0


def _parser():
    ap = argparse.ArgumentParser(prog="python -m ffe", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--version", action="version", version="ffe %s" % __version__)
    sub = ap.add_subparsers(dest="command", required=True)
    sp = sub.add_parser("solve", help="solve every ellipse of a scene file")
    sp.add_argument("scene", help="scene JSON file, or - for standard input")
    sp.add_argument("--json", action="store_true", help="print JSON instead of a table")
    sp.add_argument("--method", choices=("robust", "certified", "seed"), default="robust",
                    help="robust (default); certified (proved bounds, exact fallback; needs "
                         "libffe_exact); seed (the published method, a baseline)")
    sp.add_argument("--strict", action="store_true",
                    help="exit with status 1 when any ellipse was rejected")
    sv = sub.add_parser("savings", help="time what output flags, culling and threads save on a room "
                                        "of many lights (default examples/room.json)")
    sv.add_argument("scene", nargs="?", default=None, help="room JSON (observers, lights)")
    sv.add_argument("--threshold", type=float, default=1e-3, help="culling threshold in sr (default 1e-3)")
    sv.add_argument("--repeat", type=int, default=7, help="timed repetitions per row (default 7)")
    rp = sub.add_parser("report", help="the degenerate-case report: a cases file, or the built-in sweeps")
    rp.add_argument("cases", nargs="?", default=None,
                    help="JSON list of {center, axis_x, axis_y, len_x, len_y[, name]} (hex floats allowed)")
    rp.add_argument("--out", default="build/report", help="output directory (default build/report)")
    return ap


def main(argv=None):
    try:
        args = _parser().parse_args(argv)
    except SystemExit as exc:  # --help, --version (0) and usage errors (2)
        return exc.code if isinstance(exc.code, int) else 2
    try:
        if args.command == "savings":
            return _savings(args)
        if args.command == "report":
            return _report(args)
        return _solve_command(args)
    except BrokenPipeError:
        # the reader stopped (`| head`): no traceback; stdout is pointed at
        # /dev/null so that the interpreter's final flush does not fail again
        try:
            devnull = os.open(os.devnull, os.O_WRONLY)
            os.dup2(devnull, sys.stdout.fileno())
        except (OSError, ValueError, AttributeError):
            pass
        return 0


if __name__ == "__main__":
    sys.exit(main())
