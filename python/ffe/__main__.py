"""Command line: `python -m ffe solve SCENE.json [--json]`, and
`python -m ffe savings [ROOM.json]` (what output flags, culling and threads
save on a room of many lights; see ffe/savings.py), and
`python -m ffe report [CASES.json] --out DIR` (the degenerate-case report; see
ffe/report.py).

SCENE.json holds {"observer": [x, y, z], "ellipses": [...]} (observer
optional, default the origin). Each ellipse is an object with a "name" and
either "center", "axis_x", "axis_y", "len_x", "len_y" (orthonormal axes) or
"center", "a", "b" (conjugate semi-diameters). Numbers may be JSON numbers or
hex-float strings such as "0x1.8p+1". Prints, per ellipse, the kind, the
front-facing ellipse (axis, principal directions, half-angle tangents) and the
solid angle.
"""
import argparse
import json
import math
import sys

from . import SeedBreakdown, front_facing, front_facing_conjugate
from ._numbers import number as _number, vector as _vector


def solve_scene(scene, method="robust"):
    """Yield (name, Cone or error message) for each ellipse of a scene dict."""
    observer = _vector(scene.get("observer", [0, 0, 0]), "observer")
    for i, e in enumerate(scene.get("ellipses", [])):
        name = str(e.get("name", "ellipse %d" % i))
        try:
            center = _vector(e["center"], name + ".center")
            # relative to the observer (one rounding per component)
            center = [c - o for c, o in zip(center, observer)]
            if "a" in e or "b" in e:
                cone = front_facing_conjugate(center, _vector(e["a"], name + ".a"),
                                              _vector(e["b"], name + ".b"))
            else:
                cone = front_facing(center, _vector(e["axis_x"], name + ".axis_x"),
                                    _vector(e["axis_y"], name + ".axis_y"),
                                    _number(e["len_x"], name + ".len_x"),
                                    _number(e["len_y"], name + ".len_y"), method=method)
            yield name, cone
        except KeyError as exc:
            yield name, "missing field %s" % exc
        except (ValueError, SeedBreakdown) as exc:
            yield name, str(exc)


def _fmt_vec(v):
    return "(" + ", ".join("%+.6f" % t for t in v) + ")"


def _print_table(results, out):
    n_ok = sum(1 for _, r in results if not isinstance(r, str))
    out.write("%d ellipses, %d solved, %d rejected\n\n" % (len(results), n_ok, len(results) - n_ok))
    for name, r in results:
        if isinstance(r, str):
            out.write("%s\n  rejected: %s\n" % (name, r))
            continue
        out.write("%s\n  kind         %s\n" % (name, r.kind))
        out.write("  solid angle  %.17g sr\n" % r.solid_angle)
        out.write("  tan_major    %.17g  (half-angle %.9g deg)\n"
                  % (r.tan_major, math.degrees(math.atan(r.tan_major))))
        out.write("  tan_minor    %.17g  (half-angle %.9g deg)\n"
                  % (r.tan_minor, math.degrees(math.atan(r.tan_minor))))
        out.write("  dir          %s\n  major        %s\n  minor        %s\n"
                  % (_fmt_vec(r.dir), _fmt_vec(r.major), _fmt_vec(r.minor)))


def _savings(args):
    import os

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
    except (OSError, json.JSONDecodeError, ValueError) as exc:
        sys.stderr.write("error: %s: %s\n" % (path, exc))
        return 2
    return 0


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m ffe", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="command", required=True)
    sp = sub.add_parser("solve", help="solve every ellipse of a scene file")
    sp.add_argument("scene", help="scene JSON file")
    sp.add_argument("--json", action="store_true", help="print JSON instead of a table")
    sp.add_argument("--method", choices=("robust", "seed"), default="robust")
    sv = sub.add_parser("savings", help="time what output flags, culling and threads save on a room "
                                        "of many lights (default examples/room.json)")
    sv.add_argument("scene", nargs="?", default=None, help="room JSON (observers, lights)")
    sv.add_argument("--threshold", type=float, default=1e-3, help="culling threshold in sr (default 1e-3)")
    sv.add_argument("--repeat", type=int, default=7, help="timed repetitions per row (default 7)")
    rp = sub.add_parser("report", help="the degenerate-case report: a cases file, or the built-in sweeps")
    rp.add_argument("cases", nargs="?", default=None,
                    help="JSON list of {center, axis_x, axis_y, len_x, len_y[, name]} (hex floats allowed)")
    rp.add_argument("--out", default="build/report", help="output directory (default build/report)")
    args = ap.parse_args(argv)
    if args.command == "savings":
        return _savings(args)
    if args.command == "report":
        from .report import main as report_main
        try:
            lines = report_main(args.cases, args.out)
        except (OSError, json.JSONDecodeError, ValueError) as exc:
            sys.stderr.write("error: %s: %s\n" % (args.cases, exc))
            return 2
        sys.stdout.write("\n".join(lines[:8 + lines.count("")]) + "\n")
        sys.stdout.write("(full report: %s/report.md, report.json and the plots)\n" % args.out)
        return 0
    try:
        with open(args.scene) as f:
            scene = json.load(f)
    except (OSError, json.JSONDecodeError) as exc:
        sys.stderr.write("error: cannot read scene %s: %s\n" % (args.scene, exc))
        return 2
    try:
        results = list(solve_scene(scene, args.method))
    except ValueError as exc:
        sys.stderr.write("error: %s\n" % exc)
        return 2
    if args.json:
        rows = []
        for name, r in results:
            if isinstance(r, str):
                rows.append({"name": name, "error": r})
            else:
                d = dict(r.__dict__)
                for k in ("tan_major", "tan_minor"):
                    if math.isinf(d[k]):
                        d[k] = "inf"
                rows.append({"name": name, **d})
        json.dump(rows, sys.stdout, indent=2)
        sys.stdout.write("\n")
    else:
        _print_table(results, sys.stdout)
    # Rejected ellipses are reported in the output; the exit status is 0 once
    # the scene itself could be read.
    return 0


if __name__ == "__main__":
    sys.exit(main())
