# SPDX-License-Identifier: MIT
"""The command line on hostile files (issue 16 item 5, issue 18 item 6): no
traceback for any input, exit statuses 0 / 1 (--strict) / 2 as documented,
one bad ellipse never stops the others, errors name the path in the file;
stdin, --method certified, --version, | head; a Hypothesis fuzz of the JSON
layer; the memory of a large scene."""
import json
import math
import os
import re
import resource
import subprocess
import sys

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import ffe
from ffe.__main__ import main, solve_scene
from test_cli import ROOT, SCENE, run

GOOD = {"name": "ok", "center": [0, 0, 2], "axis_x": [1, 0, 0], "axis_y": [0, 1, 0], "len_x": 1,
        "len_y": 0.5}


def solve(tmp_path, content, *args, capsys):
    p = tmp_path / "scene.json"
    if isinstance(content, bytes):
        p.write_bytes(content)
    elif isinstance(content, str):
        p.write_text(content)
    else:
        p.write_text(json.dumps(content))
    rc = main(["solve", str(p), *args])
    out, err = capsys.readouterr()
    return rc, out, err


@pytest.mark.parametrize("content, message", [
    ([GOOD], r"not a scene: the top level must be an object .*got a list of 1 item"),
    ('"scene"', r"not a scene: .*got the string 'scene'"),
    ("3", r"not a scene: .*got the integer 3"),
    ({"ellipses": {"a": GOOD}}, r"ellipses: expected a list of ellipse objects, got an object"),
    ({"ellipses": "x"}, r"ellipses: expected a list"),
    ({"observer": [0, 0], "ellipses": [GOOD]}, r"observer: expected a list of 3 numbers, got a list of 2"),
    ({"observer": ["0x1p+99999", 0, 0], "ellipses": [GOOD]}, r"observer\[0\]: .*outside the float64 range"),
    ("[" * 100000 + "]" * 100000, r"cannot read scene .*: JSON nested too deeply"),
    ('{"ellipses": [' + "[" * 100000 + "]", r"not JSON: Unterminated nesting"),
    ('{"observer": ' + "[" * 100000 + "]" * 100000 + ', "ellipses": []}', r"observer: .*nested too deeply"),
    (b'{"ellipses": [\xff\xfe]}', r"not UTF-8 text \(byte 0xff at offset 14\)"),
    ("{not json", r"cannot read scene .*: not JSON: Expecting property name"),
    ('{"ellipses": []} x', r"not JSON: Extra data"),
    ('{"ellipses": [1,]}', r"not JSON: Expecting value"),
    ("", r"not JSON: Expecting value"),
])
def test_scene_level_errors_exit_2_with_a_message(tmp_path, capsys, content, message):
    rc, out, err = solve(tmp_path, content, capsys=capsys)
    assert rc == 2 and out == ""
    assert re.search(message, err), err
    assert "Traceback" not in err and str(tmp_path / "scene.json") in err


def test_missing_file_and_directory_exit_2(tmp_path, capsys):
    for path, why in ((tmp_path / "missing.json", "No such file"), (tmp_path, "Is a directory")):
        assert main(["solve", str(path)]) == 2
        out, err = capsys.readouterr()
        assert err.startswith("error: cannot read scene %s: %s" % (path, why)), err


BAD_ELLIPSES = [
    (3, r"ellipses\[1\]: expected an object with center, axis_x, axis_y, len_x, len_y \(or center, a, b\), got the integer 3"),
    ([1, 2], r"ellipses\[1\]: expected an object .*got a list of 2 items"),
    (dict(GOOD, center=["0x1p+99999", 0, 2]), r"ellipses\[1\]\.center\[0\]: the string '0x1p\+99999' is outside the float64 range"),
    (dict(GOOD, len_x=int("9" * 400)), r"ellipses\[1\]\.len_x: the number 9999.*\(400 characters\) is outside the float64 range"),
    (dict(GOOD, len_y="0.5"), r"ellipses\[1\]\.len_y: expected a JSON number or a hex-float string .* got the string '0.5'"),
    (dict(GOOD, len_y=True), r"ellipses\[1\]\.len_y: expected a JSON number .* got true"),
    (dict(GOOD, len_y=None), r"ellipses\[1\]\.len_y: expected a JSON number .* got null"),
    (dict(GOOD, axis_y={"x": 1}), r"ellipses\[1\]\.axis_y: expected a list of 3 numbers, got an object"),
    (dict(GOOD, center=[0, 0, [2]]), r"ellipses\[1\]\.center\[2\]: expected a JSON number"),
    ({k: v for k, v in GOOD.items() if k != "len_x"}, r"ellipses\[1\]\.len_x: missing"),
    ({"center": [0, 0, 2], "a": [1, 0, 0]}, r"ellipses\[1\]\.b: missing"),
    (dict(GOOD, axis_x=[2, 0, 0]), r"axis_x: an axis direction is not of unit length"),
]


@pytest.mark.parametrize("bad, message", BAD_ELLIPSES)
def test_one_bad_ellipse_never_stops_the_others(tmp_path, capsys, bad, message):
    scene = json.dumps({"ellipses": [GOOD, bad, dict(GOOD, name="last")]})
    rc, out, err = solve(tmp_path, scene, capsys=capsys)
    assert rc == 0 and err == ""
    assert out.startswith("3 ellipses, 2 solved, 1 rejected"), out
    assert re.search("rejected: " + message, out), out
    rc, out, err = solve(tmp_path, scene, "--json", capsys=capsys)
    rows = json.loads(out)
    assert [("error" in r) for r in rows] == [False, True, False]
    assert rows[2]["name"] == "last" and rows[0]["solid_angle"] == ffe.solid_angle(
        (0, 0, 2), (1, 0, 0), (0, 1, 0), 1, 0.5)
    rc, out, err = solve(tmp_path, scene, "--strict", capsys=capsys)
    assert rc == 1 and "2 solved, 1 rejected" in out


def test_a_deeply_nested_ellipse_is_rejected_alone(tmp_path, capsys):
    deep = "[" * 100000 + r'"]}\"[{"' + "]" * 100000  # brackets (and an escaped quote) inside a string do not count
    scene = '{"comment": %s, "ellipses": [%s, %s, %s]}' % (
        deep, json.dumps(GOOD), deep, json.dumps(dict(GOOD, name="last")))
    rc, out, err = solve(tmp_path, scene, capsys=capsys)
    assert rc == 0 and err == "", err
    assert out.startswith("3 ellipses, 2 solved, 1 rejected")
    assert "rejected: ellipses[1]: expected an object with center, axis_x, axis_y, len_x, len_y " \
           "(or center, a, b), got a value nested too deeply to read" in out


def test_numbers_json_hex_and_overflow(tmp_path, capsys):
    """JSON numbers and hex-float strings; 1e400 (a JSON float beyond float64)
    is rejected, not read as inf; 1e-400 underflows to 0 as any decimal."""
    e = dict(GOOD, center=["0x0p+0", " -0x0.0p0 ", "0X1P+1"], len_x="0x1.0p-1", len_y=0.25)
    rc, out, _ = solve(tmp_path, {"ellipses": [e]}, "--json", capsys=capsys)
    row = json.loads(out)[0]
    assert rc == 0 and row["tan_major"] == 0.25 and row["tan_minor"] == 0.125
    rc, out, _ = solve(tmp_path, '{"ellipses": [%s]}' % json.dumps(GOOD).replace('"len_x": 1', '"len_x": 1e400'),
                       capsys=capsys)
    assert "rejected: ellipses[0].len_x: the number 1e400 is outside the float64 range" in out
    for s in ("inf", "nan", "1.5", "0x", "0x1q", "1e5", "0x1p", "0x1.8p+1junk"):
        rc, out, _ = solve(tmp_path, {"ellipses": [dict(GOOD, len_x=s)]}, capsys=capsys)
        assert rc == 0 and "rejected: ellipses[0].len_x: expected a JSON number or a hex-float string" in out, s


def test_stdin_strict_version_and_certified():
    with open(SCENE) as f:
        text = f.read()
    env = dict(os.environ, PYTHONPATH=os.environ.get("FFE_PYTHONPATH") or os.path.join(ROOT, "python"))
    r = subprocess.run([sys.executable, "-m", "ffe", "solve", "-"], input=text, capture_output=True,
                       text=True, env=env)
    assert r.returncode == 0 and r.stdout == run("solve", SCENE).stdout
    r = run("solve", SCENE, "--strict")
    assert r.returncode == 1 and "6 solved, 1 rejected" in r.stdout
    r = run("--version")
    assert r.returncode == 0 and r.stdout.strip() == "ffe %s" % ffe.__version__
    r = run("solve", SCENE, "--method", "certified", "--json")
    assert r.returncode == 0, r.stderr
    rows = json.loads(r.stdout)
    assert sum("error" in x for x in rows) == 2  # the bad axis, and the conjugate ellipse (robust only)
    cert = [x for x in rows if "error" not in x]
    assert all(x["certified"] in (True, False) and "fallback" in x for x in cert)
    assert rows[2]["error"].startswith("a, b: conjugate semi-diameters are solved by the robust method only")


def test_head_closes_the_pipe_without_a_traceback(tmp_path):
    scene = {"ellipses": [dict(GOOD, name="e%d" % i, center=[i * 1e-3, 0, 2]) for i in range(3000)]}
    p = tmp_path / "big.json"
    p.write_text(json.dumps(scene))
    env = dict(os.environ, PYTHONPATH=os.environ.get("FFE_PYTHONPATH") or os.path.join(ROOT, "python"))
    for extra in ([], ["--json"]):
        proc = subprocess.Popen([sys.executable, "-m", "ffe", "solve", str(p), *extra],
                                stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env)
        proc.stdout.readline()
        proc.stdout.close()  # as `| head -1` does
        err = proc.stderr.read().decode()
        rc = proc.wait()
        assert "Traceback" not in err and "BrokenPipe" not in err, err
        assert rc == 0


def test_solve_scene_on_a_dict_still_works():
    with open(SCENE) as f:
        results = list(solve_scene(json.load(f)))
    assert len(results) == 7 and isinstance(results[6][1], str)
    with pytest.raises(ValueError, match="^not a scene"):
        list(solve_scene([GOOD]))


@pytest.mark.skipif(os.environ.get("FFE_SANITIZED") == "1",
                    reason="memory figures are not meaningful under AddressSanitizer (shadow memory, quarantine)")
def test_a_large_scene_needs_a_few_times_its_size(tmp_path):
    """Peak RSS of `ffe solve` on a generated 20 MB scene: below 3 x its size
    + 60 MB (the interpreter and numpy). Measured on 50 MB: 130 MB (2.6 x;
    it was 369 MB, 7.4 x, with the whole JSON tree and every result kept)."""
    p = tmp_path / "scene.json"
    with open(p, "w") as f:
        f.write('{"observer": [0.0, 0.0, 1.5], "ellipses": [\n')
        i, size = 0, 0
        while size < 20_000_000:
            t = (i % 1000) * 1e-3 * math.pi
            e = {"name": "light %d" % i, "center": [math.sin(i) * 5, math.cos(i) * 5, 2 + (i % 7) / 3],
                 "axis_x": [math.cos(t), math.sin(t), 0.0], "axis_y": [-math.sin(t), math.cos(t), 0.0],
                 "len_x": 0.5 + (i % 13) / 26, "len_y": 0.1 + (i % 11) / 30}
            s = (",\n" if i else "") + json.dumps(e)
            f.write(s)
            size += len(s)
            i += 1
        f.write("\n]}\n")
    size = os.path.getsize(p)
    code = ("import resource, subprocess, sys; "
            "r = subprocess.run([sys.executable, '-m', 'ffe', 'solve', sys.argv[1]], stdout=subprocess.DEVNULL); "
            "print(r.returncode, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss * 1024)")
    env = dict(os.environ, PYTHONPATH=os.environ.get("FFE_PYTHONPATH") or os.path.join(ROOT, "python"))
    r = subprocess.run([sys.executable, "-c", code, str(p)], capture_output=True, text=True, env=env)
    rc, peak = map(int, r.stdout.split())
    assert rc == 0
    assert peak < 3 * size + 60_000_000, (peak / 1e6, size / 1e6)


# ---------------------------------------------------------------- fuzz

HEX = re.compile(r"[ \t]*[+-]?0[xX](?:[0-9a-fA-F]+(?:\.[0-9a-fA-F]*)?|\.[0-9a-fA-F]+)(?:[pP][+-]?[0-9]+)?[ \t]*")
KEYS = ("name", "center", "axis_x", "axis_y", "len_x", "len_y", "a", "b", "observer", "ellipses")

numbers_ = st.one_of(
    st.integers(-3, 3), st.integers(), st.integers(10 ** 300, 10 ** 500).map(lambda v: v * (-1) ** (v % 2)),
    st.floats(allow_nan=True, allow_infinity=True), st.floats(-4, 4),
    st.floats(allow_nan=False).map(float.hex),
    st.sampled_from(["0x1p+99999", "-0x1p-99999", "0x1p+1023", "0x1.fffffffffffffp+1023", "0x", "0x1.8p+1",
                     "1.5", "inf", "nan", "0X1P1", " 0x1p1 ", "0x1p1\n", "", "0x1.8p+1junk"]),
    st.text(max_size=6))
leaf = st.one_of(st.none(), st.booleans(), numbers_)
json_like = st.recursive(leaf, lambda ch: st.one_of(
    st.lists(ch, max_size=4), st.dictionaries(st.one_of(st.sampled_from(KEYS), st.text(max_size=3)), ch, max_size=6)),
    max_leaves=20)
unit = st.sampled_from([[1, 0, 0], [0, 1, 0], [0, 0, 1], [0.6, 0.8, 0], ["0x1p+0", 0, 0], [0, -1.0, 0]])
num_or_junk = st.one_of(st.floats(-10, 10), st.floats(0, 3), numbers_, json_like)
vec = st.one_of(st.lists(st.floats(-10, 10), min_size=3, max_size=3), st.lists(num_or_junk, min_size=2, max_size=4),
                unit, json_like)
good_num = st.one_of(st.floats(-10, 10), st.integers(-5, 5), st.floats(-10, 10).map(float.hex))
good_len = st.one_of(st.floats(0, 3), st.integers(0, 3), st.floats(0, 3).map(float.hex))
frames = st.sampled_from([([1, 0, 0], [0, 1, 0]), ([0, 1, 0], [0, 0, 1]), ([0.6, 0.8, 0], [-0.8, 0.6, 0]),
                          (["0x1p+0", 0, 0], [0, 0, "-0x1p+0"])])
valid_ellipse = st.builds(
    lambda c, f, lx, ly, name: {"name": name, "center": c, "axis_x": f[0], "axis_y": f[1], "len_x": lx, "len_y": ly},
    st.lists(good_num, min_size=3, max_size=3), frames, good_len, good_len, st.text(max_size=4))
ellipse = st.one_of(
    valid_ellipse, valid_ellipse,
    st.fixed_dictionaries({"center": vec, "axis_x": st.one_of(unit, vec), "axis_y": st.one_of(unit, vec),
                           "len_x": st.one_of(st.floats(0, 3), num_or_junk), "len_y": st.one_of(st.floats(0, 3), num_or_junk)},
                          optional={"name": st.one_of(st.text(max_size=5), json_like)}),
    st.fixed_dictionaries({"center": vec, "a": vec, "b": vec}, optional={"name": json_like}),
    json_like)
scene = st.one_of(
    st.fixed_dictionaries({"ellipses": st.lists(ellipse, max_size=6)},
                          optional={"observer": st.one_of(st.lists(st.floats(-2, 2), min_size=3, max_size=3), vec),
                                    "comment": json_like}),
    json_like)


def _num(v):
    """The documented rule, independently: a JSON number within float64, or a
    hex-float string; None otherwise."""
    if isinstance(v, bool) or v is None:
        return None
    if isinstance(v, int):
        return float(v) if abs(v) < 2 ** 1024 else None  # noqa: the float() is exact-rounding
    if isinstance(v, float):
        return v
    if isinstance(v, str) and HEX.fullmatch(v):
        try:
            return float.fromhex(v)
        except OverflowError:
            return None
    return None


def _vec(v):
    if not isinstance(v, list) or len(v) != 3:
        return None
    out = [_num(t) for t in v]
    return None if None in out else out


def _expected(e, observer):
    """The library's result for a valid ellipse, or None if it must be rejected."""
    if not isinstance(e, dict):
        return None
    c = _vec(e.get("center"))
    if c is None:
        return None
    c = [x - o for x, o in zip(c, observer)]
    try:
        if "a" in e or "b" in e:
            a, b = _vec(e.get("a")), _vec(e.get("b"))
            return None if a is None or b is None else ffe.front_facing_conjugate(c, a, b)
        vx, vy, lx, ly = _vec(e.get("axis_x")), _vec(e.get("axis_y")), _num(e.get("len_x")), _num(e.get("len_y"))
        if None in (vx, vy, lx, ly):
            return None
        return ffe.front_facing(c, vx, vy, lx, ly)
    except ValueError:
        return None


def _same(x, y):
    if isinstance(y, float):
        return (x == "inf" and y == math.inf) or x == y
    if isinstance(y, tuple):
        return list(y) == x
    return x == y


def _check_document(path, doc, capsys):
    for extra in ([], ["--json"], ["--strict", "--json"]):
        rc = main(["solve", str(path), *extra])
        out, err = capsys.readouterr()
        assert rc in (0, 1, 2), rc
        ok_scene = isinstance(doc, dict) and isinstance(doc.get("ellipses", []), list) and (
            "observer" not in doc or (_vec(doc["observer"]) is not None
                                      and all(map(math.isfinite, _vec(doc["observer"])))))
        if not ok_scene:
            assert rc == 2 and out == "" and err.startswith("error: "), (rc, err)
            continue
        assert rc in (0, 1) and err == "", err
        if "--json" not in extra:
            continue
        rows = json.loads(out)
        ellipses = doc.get("ellipses", [])
        assert len(rows) == len(ellipses)
        observer = _vec(doc["observer"]) if "observer" in doc else [0.0, 0.0, 0.0]
        rejected = 0
        for e, row in zip(ellipses, rows):
            exp = _expected(e, observer)
            if exp is None:
                assert "error" in row, (e, row)
                rejected += 1
                continue
            assert "error" not in row, (e, row)  # every valid ellipse is solved
            for k in ("kind", "tan_major", "tan_minor", "solid_angle", "dir", "major", "minor"):
                assert _same(row[k], getattr(exp, k)), (k, e, row)
        assert rc == (1 if "--strict" in extra and rejected else 0)


FUZZ = settings(suppress_health_check=list(settings.default.suppress_health_check)
                + [HealthCheck.function_scoped_fixture])


@settings(FUZZ, max_examples=max(100, settings.default.max_examples * 3))
@given(scene)
def test_fuzz_json_documents(tmp_path_factory, capsys, doc):
    path = tmp_path_factory.mktemp("fuzz") / "scene.json"
    path.write_text(json.dumps(doc))
    _check_document(path, doc, capsys)


@FUZZ
@given(st.one_of(st.binary(max_size=64),
                 scene.map(lambda d: json.dumps(d).encode()).flatmap(
                     lambda b: st.integers(0, len(b)).map(lambda k: b[:k]))))
def test_fuzz_raw_and_truncated_bytes(tmp_path_factory, capsys, data):
    path = tmp_path_factory.mktemp("fuzz") / "scene.json"
    path.write_bytes(data)
    for extra in ([], ["--json", "--strict"]):
        rc = main(["solve", str(path), *extra])
        out, err = capsys.readouterr()
        assert rc in (0, 1, 2)
        if rc == 2:
            assert out == "" and err.startswith("error: ")


@pytest.mark.parametrize("room, message", [
    ({"observers": [[0, 0, "1.5"]], "lights": []}, r"observers\[0\]\[2\]: expected a JSON number or a hex-float string"),
    ({"observers": [[0, 0, 1]], "lights": [dict(GOOD, len_x=int("9" * 400))]}, r"lights\[0\]\.len_x: the number 9999"),
    ({"observers": [[0, 0, 1]], "lights": [dict(GOOD, len_x="0x1p+99999")]}, r"lights\[0\]\.len_x: the string '0x1p\+99999' is outside"),
    ({"observers": [[0, 0, 1]], "lights": [7]}, r"lights\[0\]: expected an object, got the integer 7"),
    ("[" * 100000, r"nested too deeply|maximum recursion"),
])
def test_savings_room_files_follow_the_same_rule(tmp_path, capsys, room, message):
    p = tmp_path / "room.json"
    p.write_text(room if isinstance(room, str) else json.dumps(room))
    assert main(["savings", str(p), "--repeat", "1"]) == 2
    out, err = capsys.readouterr()
    assert re.search(message, err) and str(p) in err, err
