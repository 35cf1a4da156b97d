# SPDX-License-Identifier: MIT
"""The degenerate-case report (`python -m ffe report`) and the exact
classification it relies on (ffe.exact.classify, cross-checked by the
rational classifier tests/python/rational_kind.py)."""
import json
import math
import os

import ffe
from ffe import exact
from rational_kind import classify as rational_classify
from test_cli import run


def classify(*case):
    """The exact path's kind, which the report prints, and the rational cross-check's."""
    kind = exact.classify(*case)["kind"]
    assert kind == rational_classify(*case), case
    return kind

EX, EY = (1.0, 0.0, 0.0), (0.0, 1.0, 0.0)


def test_exact_kinds_and_one_ulp_moves():
    up = math.nextafter
    # in the plane: inside, on the rim (x = lx exactly), outside; one ulp moves flip them
    assert classify((0.5, 0.25, 0.0), EX, EY, 2.0, 1.0) == "observer_inside"
    assert classify((2.0, 0.0, 0.0), EX, EY, 2.0, 1.0) == "observer_on_rim"
    assert classify((up(2.0, 0), 0.0, 0.0), EX, EY, 2.0, 1.0) == "observer_inside"
    assert classify((up(2.0, 3), 0.0, 0.0), EX, EY, 2.0, 1.0) == "edge_on"
    # off the plane by one subnormal
    assert classify((0.5, 0.25, 5e-324), EX, EY, 2.0, 1.0) == "generic"
    # exactly circular cone: frontal circle, and an ellipse seen from its focal hyperbola
    assert classify((0.0, 0.0, 2.0), EX, EY, 1.0, 1.0) == "circular_cone"
    assert classify((3.75, 0.0, 3.0), EX, EY, 5.0, 4.0) == "circular_cone"
    assert classify((up(3.75, 4), 0.0, 3.0), EX, EY, 5.0, 4.0) == "generic"
    assert classify((0.0, 0.0, 2.0), EX, EY, 1.0, up(1.0, 0)) == "generic"
    assert classify((0.3, 0.2, 2.0), EX, EY, 1.0, 0.0) == "segment"
    assert classify((0.3, 0.2, 2.0), EX, EY, 0.0, 0.0) == "point"


def test_float_kinds_agree_with_the_exact_ones_on_exact_inputs():
    """The library's kinds against the exact classification; the documented
    difference: an exactly circular cone off the frontal axis may come out as
    generic (the float decision is tan_major == tan_minor, README Kinds)."""
    cases = [((0.5, 0.25, 0.0), EX, EY, 2.0, 1.0), ((2.0, 0.0, 0.0), EX, EY, 2.0, 1.0),
             ((3.0, 1.0, 0.0), EX, EY, 2.0, 1.0), ((0.0, 0.0, 2.0), EX, EY, 1.0, 1.0),
             ((0.3, 0.2, 2.0), EX, EY, 1.0, 0.0), ((0.3, 0.2, 2.0), EX, EY, 0.0, 0.0),
             ((0.3, 0.2, 1e-300), EX, EY, 1.0, 0.5), ((3.75, 0.0, 3.0), EX, EY, 5.0, 4.0)]
    for case in cases:
        exact, got = classify(*case), ffe.front_facing(*case).kind
        assert got == exact or (exact == "circular_cone" and got == "generic"), (case, exact, got)


def test_report_on_a_cases_file(tmp_path):
    cases = [
        {"name": "frontal", "center": [0, 0, 2], "axis_x": [1, 0, 0], "axis_y": [0, 1, 0], "len_x": 1, "len_y": 0.5},
        {"name": "hex in plane", "center": ["0x1p-1", "0x1p-2", 0], "axis_x": [1, 0, 0], "axis_y": [0, 1, 0],
         "len_x": "0x1p+1", "len_y": 1},
        {"name": "bad axis", "center": [0, 0, 2], "axis_x": [2, 0, 0], "axis_y": [0, 1, 0], "len_x": 1, "len_y": 1},
        {"name": "missing", "center": [0, 0, 2]},
    ]
    p = tmp_path / "cases.json"
    p.write_text(json.dumps(cases))
    out = tmp_path / "rep"
    r = run("report", str(p), "--out", str(out))
    assert r.returncode == 0, r.stderr
    md = (out / "report.md").read_text()
    assert "4 cases, 2 invalid" in md
    assert "| bad axis | invalid: axis_x: an axis direction is not of unit length" in md
    assert "| missing | invalid: axis_x: expected a list of 3 numbers" in md
    data = json.loads((out / "report.json").read_text())
    assert data[1]["exact_kind"] == "observer_inside" and data[1]["robust"]["kind"] == "observer_inside"
    assert data[0]["robust"]["max_error_ulp"] <= 2
    # the certified column: the float result for the generic case, the exact path in the plane
    assert data[0]["certified_fallback"].startswith("float, bound ")
    assert data[1]["certified_fallback"].startswith("exact, bound ")
    assert data[1]["certified"]["kind"] == "observer_inside" and data[1]["certified"]["kind_ok"]
    assert "Certified path: 1 of 2 answered by the certified float result, 1 by the exact path; " \
           "kind different from the exact one on 0 case(s)." in md


def test_report_sweeps(tmp_path):
    out = tmp_path / "sweeps"
    r = run("report", "--out", str(out))
    assert r.returncode == 0, r.stderr
    md = (out / "report.md").read_text()
    assert "the robust path's worst error is" in md and "it never fails" in md
    for name in ("height", "distance", "circle", "thin", "center", "rotation"):
        assert os.path.getsize(out / ("sweep-%s.png" % name)) > 10000
    data = json.loads((out / "report.json").read_text())
    assert len(data) > 100
    # the seed fails somewhere on the way (the report can show a failure)
    assert any(d["seed"].get("max_error_ulp", 0) >= 2.0 ** 52 for d in data)
