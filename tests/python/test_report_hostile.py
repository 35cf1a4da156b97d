# SPDX-License-Identifier: MIT
"""`python -m ffe report` on hostile cases and unwritable outputs (issue 16
item 5, issue 18 item 6): one bad case never stops the others, nothing is
created before the cases are read, outputs are replaced atomically, errors
name their path; the plots' axis limits cover their data (the distance sweep
showed 1..10 for data up to 1e300), and the case-file mode draws its plots."""
import io
import json
import math
import os
import stat

import pytest
from hypothesis import given
from hypothesis import strategies as st

from ffe import report
ReportError = getattr(report, "ReportError", Exception)  # (the tests also run against the earlier code)
from test_cli import run
from test_cli_hostile import FUZZ, ellipse, json_like

GOOD = {"name": "frontal", "center": [0, 0, 2], "axis_x": [1, 0, 0], "axis_y": [0, 1, 0],
        "len_x": 1, "len_y": 0.5}


def _cases(tmp_path, cases):
    p = tmp_path / "cases.json"
    p.write_text(cases if isinstance(cases, str) else json.dumps(cases))
    return p


def test_bad_cases_never_stop_the_others(tmp_path):
    cases = [GOOD, dict(GOOD, name="overflow", center=["0x1p+99999", 0, 2]),
             dict(GOOD, name="huge", len_x=int("9" * 400)), 7, [1, 2, 3],
             dict(GOOD, name="decimal string", len_y="0.5"), dict(GOOD, name="last", center=[0.1, 0, 2])]
    p = _cases(tmp_path, cases)
    out = tmp_path / "rep"
    r = run("report", str(p), "--out", str(out))
    assert r.returncode == 0, r.stderr
    md = (out / "report.md").read_text()
    assert "7 cases, 5 invalid" in md
    assert "| overflow | invalid: center[0]: the string '0x1p+99999' is outside the float64 range" in md
    assert "| huge | invalid: len_x: the number 9999" in md
    assert "| case 3 | invalid: expected an object with center, axis_x, axis_y, len_x, len_y, got the integer 7" in md
    assert "| decimal string | invalid: len_y: expected a JSON number or a hex-float string" in md
    data = json.loads((out / "report.json").read_text())
    assert data[0]["robust"]["kind"] == "generic" and data[6]["robust"]["kind"] == "generic"
    # the case-file mode draws the plots its text announces
    for png in ("cases-error-kappa.png", "cases-kinds.png"):
        assert os.path.getsize(out / png) > 10000, png
    assert stat.S_IMODE(os.stat(out / "report.md").st_mode) == 0o666 & ~_umask()


def _umask():
    m = os.umask(0o22)
    os.umask(m)
    return m


def test_a_failing_analysis_is_reported_and_the_others_go_on(tmp_path, monkeypatch):
    real = report.analyze

    def analyze(case):
        if case[0][0] == 0.25:
            raise RuntimeError("boom")
        return real(case)
    monkeypatch.setattr(report, "analyze", analyze)
    p = _cases(tmp_path, [GOOD, dict(GOOD, name="fails", center=[0.25, 0, 2]), GOOD])
    lines = report.main(str(p), str(tmp_path / "rep"))
    md = "\n".join(lines)
    assert "3 cases, 1 invalid" in md and "| fails | invalid: analysis failed: RuntimeError: boom" in md


@pytest.mark.parametrize("content, message", [
    (None, "cannot read cases {p}: No such file or directory"),
    ("{not json", "cannot read cases {p}: not JSON"),
    ("[" * 100000, "cannot read cases {p}: JSON nested too deeply"),
    (b"[\xff]", "cannot read cases {p}: not UTF-8 text"),
    ('{"cases": []}', "{p}: the cases file must hold a JSON list of objects, got an object"),
])
def test_an_unreadable_cases_file_creates_nothing(tmp_path, content, message):
    p = tmp_path / "cases.json"
    if isinstance(content, bytes):
        p.write_bytes(content)
    elif content is not None:
        p.write_text(content)
    out = tmp_path / "not" / "created"
    with pytest.raises(ReportError) as exc:
        report.main(str(p), str(out))
    assert str(exc.value).startswith(message.format(p=p)), str(exc.value)
    assert not (tmp_path / "not").exists()
    r = run("report", str(p), "--out", str(out))
    assert r.returncode == 2 and r.stderr.startswith("error: " + message.format(p=p)), r.stderr
    assert "Traceback" not in r.stderr and not (tmp_path / "not").exists()


def test_an_unwritable_output_names_its_path_and_leaves_the_others(tmp_path):
    p = _cases(tmp_path, [GOOD])
    out = tmp_path / "rep"
    out.mkdir()
    (out / "report.md").write_text("previous report\n")
    (out / "report.json").mkdir()  # cannot be replaced by a file
    with pytest.raises(ReportError, match="^cannot write %s: it is a directory" % (out / "report.json")):
        report.main(str(p), str(out))
    assert (out / "report.md").read_text() == "previous report\n"  # not half-replaced
    assert sorted(os.listdir(out)) == ["report.json", "report.md"]  # no temporary file left
    r = run("report", str(p), "--out", str(out))
    assert r.returncode == 2 and str(out / "report.json") in r.stderr and str(p) not in r.stderr
    blocker = tmp_path / "file"
    blocker.write_text("")
    with pytest.raises(ReportError, match="^cannot create the output directory %s" % (blocker / "sub")):
        report.main(str(p), str(blocker / "sub"))


@pytest.fixture(scope="module")
def sweep_rows():
    return [(sw, {label: [(x, report.analyze(case)) for x, case in pts] for label, pts in sw[3]})
            for sw in report.sweeps()]


def test_every_sweep_plot_covers_its_data(sweep_rows):
    """The axis limits read back from each figure contain every plotted x and
    y (the distance sweep's data run to 1e300; it showed 1..10), and the
    figure renders (tick labels past 1e308 overflowed in matplotlib)."""
    for sweep, rows in sweep_rows:
        fig = report.draw_sweep(sweep, rows)
        ax = fig.axes[0]
        xs = [x for pts in rows.values() for x, r in pts if "invalid" not in r]
        ys = [max(0.5, r[m]["max_error_ulp"]) for pts in rows.values() for _, r in pts
              if "invalid" not in r for m in ("robust", "seed")]
        (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
        assert x0 <= min(xs) and max(xs) <= x1, (sweep[0], (x0, x1), (min(xs), max(xs)))
        assert y0 <= min(ys) and max(ys) <= y1, (sweep[0], (y0, y1))
        span = math.log10(max(xs)) - math.log10(min(xs))
        assert math.log10(x1) - math.log10(x0) <= 1.1 * span + 0.5  # and not absurdly wider
        fig.savefig(io.BytesIO(), format="png")
        line_x = [x for line in ax.get_lines() for x in line.get_xdata()
                  if line.get_label().startswith(("robust", "seed"))]
        assert line_x and all(x0 <= x <= x1 for x in line_x)
    distance = dict((sw[0], report.draw_sweep(sw, rows)) for sw, rows in sweep_rows)["distance"]
    assert distance.axes[0].get_xlim()[1] >= 1e300


def test_case_plots_cover_their_data(tmp_path):
    cases = [GOOD, dict(GOOD, name="thin", center=[0.7, 0.4, 1.5], len_y=1e-200),
             dict(GOOD, name="near edge", center=[2, 0, 1e-12]),
             dict(GOOD, name="in plane", center=[0.5, 0.25, 0], len_x=2, len_y=1)]
    lines, data, figures = report.run_cases(str(_cases(tmp_path, cases)))
    assert set(figures) == {"cases-error-kappa.png", "cases-kinds.png"}
    ax = figures["cases-error-kappa.png"].axes[0]
    kappas = [max(r["kappa"], 1.0) for r in data if r.get("kappa") is not None]
    assert len(kappas) == 3
    x0, x1 = ax.get_xlim()
    assert x0 <= min(kappas) and max(kappas) <= x1
    errs = [max(0.5, r[m]["max_error_ulp"]) for r in data if r.get("kappa") is not None
            for m in ("robust", "seed")]
    y0, y1 = ax.get_ylim()
    assert y0 <= min(errs) and max(errs) <= y1
    kinds = figures["cases-kinds.png"].axes[0]
    heights = [p.get_height() for p in kinds.patches]
    assert max(heights) == 3 and kinds.get_ylim()[1] >= 3  # 3 generic cases, all visible
    for fig in figures.values():
        fig.savefig(io.BytesIO(), format="png")


@FUZZ
@given(st.one_of(st.lists(ellipse, max_size=5), json_like))
def test_fuzz_cases_files_parse_or_name_their_error(tmp_path_factory, doc):
    """The report's reading layer on arbitrary JSON documents (the analysis
    itself is slow and is tested on chosen cases above): a list is parsed
    case by case, each case parses or raises ValueError; anything else is a
    ReportError naming the file."""
    p = tmp_path_factory.mktemp("cases") / "cases.json"
    p.write_text(json.dumps(doc))
    if not isinstance(doc, list):
        with pytest.raises(ReportError, match="^%s: the cases file must hold a JSON list" % p):
            report.read_cases(str(p))
        return
    raw = report.read_cases(str(p))
    assert len(raw) == len(doc)
    for i, obj in enumerate(raw):
        try:
            name, case = report.parse_case(obj, i)
        except ValueError as exc:
            assert str(exc)
            continue
        assert isinstance(name, str) and len(case) == 5
        assert all(isinstance(x, float) for v in case[:3] for x in v)
