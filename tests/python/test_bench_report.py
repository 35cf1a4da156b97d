# SPDX-License-Identifier: MIT
"""bench/report.py on a tiny synthetic build directory (no timing run, no
oracle: the references are given in the cache): results.json must carry the
`targets` list of issue 15 and of the earlier benchmark issue, well formed,
with the per-round ratios the synthetic rounds imply."""
import importlib.util
import json
import math
import os
import subprocess
import sys

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
REPORT = os.path.join(ROOT, "bench", "report.py")

REQUIRED = {
    # issue 15
    "robust_over_tight_published_tangents_dir_generic": ("<=", 1.5),
    "robust_over_tight_published_full_generic": ("<=", 1.5),
    "robust_over_ltc_blinn_generic": ("<=", 0.8),
    "near_edge_on_over_generic": ("<=", 1.2),
    "batch1_over_single_generic": ("<=", 0.35),
    "batch1_over_single_thin": ("<=", 0.35),
    "batch1_over_single_near_edge_on": ("<=", 0.5),
    "batch1_over_single_disks": ("<=", 0.5),
    "batch2_over_batch1_generic": ("<=", 0.55),
    "threads_control_speedup": (">=", 1.9),
    # issue 19
    "tol_10_over_robust_generic": ("<=", 0.4),
    "tol_20_over_robust_generic": ("<=", 0.6),
    # the earlier benchmark issue
    "robust_over_seed_generic": ("<=", 1.0),
    "certified_over_robust_generic": ("<=", 1.5),
    "disks_over_generic": ("<=", 0.5),
    "accuracy_gain_far": (">=", 1e6),
    "accuracy_gain_near_edge_on": (">=", 1e6),
}
KEYS = {"name", "value", "min", "max", "goal", "op", "met"}


def load_report():
    spec = importlib.util.spec_from_file_location("bench_report", REPORT)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def check_targets(targets):
    """Raise AssertionError unless targets is a well-formed list with every
    required name, its goal and a `met` consistent with value, op and goal."""
    assert isinstance(targets, list) and targets, "targets must be a non-empty list"
    names = [t.get("name") for t in targets]
    assert len(names) == len(set(names)), "duplicate target names"
    missing = set(REQUIRED) - set(names)
    assert not missing, "missing targets: %s" % sorted(missing)
    for t in targets:
        assert KEYS <= set(t), "%s lacks %s" % (t.get("name"), sorted(KEYS - set(t)))
        assert isinstance(t["name"], str) and t["name"]
        for k in ("value", "min", "max", "goal"):
            assert isinstance(t[k], (int, float)) and math.isfinite(t[k]), "%s.%s = %r" % (t["name"], k, t[k])
        assert t["min"] <= t["value"] <= t["max"], "%s: value outside [min, max]" % t["name"]
        assert t["op"] in ("<=", ">="), t["name"]
        if t["name"] in REQUIRED:
            assert (t["op"], t["goal"]) == REQUIRED[t["name"]], "%s: goal %s %s" % (t["name"], t["op"], t["goal"])
        holds = t["value"] <= t["goal"] if t["op"] == "<=" else t["value"] >= t["goal"]
        cond = t.get("condition")
        if cond is not None:
            assert cond["applicable"] is (t["met"] is not None), "%s: met must be null exactly when the condition fails" % t["name"]
        if t["met"] is None:
            assert cond is not None, "%s: met is null without a condition" % t["name"]
        else:
            assert t["met"] is holds, "%s: met = %r but value %s goal is %r" % (t["name"], t["met"], t["op"], holds)


def write_build_dir(d, mod):
    """timing, rounds, pairs, fallback and samples for every method the report
    reads: every method 100 ns in each of 3 rounds, except the overrides."""
    rounds = {m: [100.0, 100.0, 100.0] for m in mod.LABELS}
    rounds["robust"] = [300.0, 330.0, 360.0]                       # 3.0, 3.3, 3.6 over published full
    rounds["robust_tangents_dir"] = [200.0, 300.0, 240.0]
    rounds["tight_published_tangents_dir"] = [100.0, 100.0, 120.0]  # ratios 2, 3, 2
    rounds["tight_ltc_full"] = [200.0, 200.0, 200.0]                # slower than published full
    rounds["batch_1_thread"] = [90.0, 99.0, 108.0]                  # 0.3, 0.3, 0.3 of robust
    rounds["batch_2_threads"] = [50.0, 60.0, 54.0]
    rounds["control_1_thread"] = [100.0, 100.0, 100.0]
    rounds["control_2_threads"] = [50.0, 52.0, 80.0]                # speed-up 2.0, 1.92, 1.25
    with open(os.path.join(d, "timing.tsv"), "w") as f, open(os.path.join(d, "rounds.tsv"), "w") as g:
        f.write("# method\tscene\tmedian_ns\tmin_ns\tmax_ns\treps\tn\n")
        g.write("# method\tscene\tround\tns\n")
        for s in mod.SCENES:
            for m, r in rounds.items():
                q = sorted(r)
                f.write("%s\t%s\t%.2f\t%.2f\t%.2f\t3\t1000\n" % (m, s, q[1], q[0], q[2]))
                for i, ns in enumerate(r):
                    g.write("%s\t%s\t%d\t%.2f\n" % (m, s, i, ns))
    with open(os.path.join(d, "pairs.tsv"), "w") as f:
        f.write("# round\tgeneric_ns\tdisks_ns\tnear_edge_on_ns\tn\n")
        for i, (gen, disk, edge) in enumerate([(200, 90, 260), (210, 94.5, 273), (220, 99, 286)]):
            f.write("%d\t%.2f\t%.2f\t%.2f\t1000\n" % (i, gen, disk, edge))
    with open(os.path.join(d, "fallback.tsv"), "w") as f:
        f.write("# scene\tn\tfallbacks\tnot_generic\tnot_proved\tabove_tolerance\n")
        for s in mod.SCENES:
            f.write("%s\t1000\t0\t0\t0\t0\n" % s)
    cache = {}
    for k, s in enumerate(mod.SCENES):
        x = [0.5 + k, 0.25, 2.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.5]
        key = " ".join(v.hex() for v in x)
        cache[key] = ["0.5", "0.25", "0.375", 1.0, 1.0, 1.0]
        fields = [key]
        for m in mod.SAMPLED:
            major = 0.5
            if m == "seed_analytic":            # the guarded seed: 2^20 ulp far and near edge-on, else no result
                major = 0.5 + 2.0 ** -33 if s in ("far", "near_edge_on") else float("nan")
            vals = [major, 0.25, 0.375, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0]
            if m.startswith("tight_ltc") and s == "disks":  # no major axis: no result for the full variant only
                vals[6:9] = [float("nan")] * 3
            fields.append("%s 0 0 %s" % (m, " ".join(v.hex() for v in vals)))
        with open(os.path.join(d, "sample-%s.tsv" % s), "w") as f:
            f.write("# synthetic\n" + "\t".join(fields) + "\n")
    json.dump(cache, open(os.path.join(d, "reference-cache.json"), "w"))


@pytest.fixture(scope="module")
def results(tmp_path_factory):
    d = str(tmp_path_factory.mktemp("bench"))
    write_build_dir(d, load_report())
    # the package under test (make sanitize-python builds it elsewhere: FFE_PYTHONPATH)
    env = dict(os.environ, PYTHONPATH=os.environ.get("FFE_PYTHONPATH") or os.path.join(ROOT, "python"))
    subprocess.run([sys.executable, REPORT, d, "--jobs", "1", "--no-plot", "--command", "synthetic"],
                   check=True, capture_output=True, text=True, env=env)
    return json.load(open(os.path.join(d, "results.json")))


def test_targets_well_formed(results):
    check_targets(results["targets"])


def test_targets_values_are_the_round_ratios(results):
    t = {x["name"]: x for x in results["targets"]}
    a = t["robust_over_tight_published_tangents_dir_generic"]
    assert (a["value"], a["min"], a["max"]) == pytest.approx((2.0, 2.0, 3.0))
    assert a["met"] is False
    assert t["robust_over_tight_published_full_generic"]["value"] == pytest.approx(3.3)
    assert t["robust_over_ltc_blinn_generic"]["value"] == pytest.approx(1.65)
    assert t["batch1_over_single_generic"]["value"] == pytest.approx(0.3)
    assert t["batch1_over_single_generic"]["met"] is True
    assert t["near_edge_on_over_generic"]["value"] == pytest.approx(1.3)
    assert t["disks_over_generic"]["value"] == pytest.approx(0.45)
    c = t["threads_control_speedup"]
    assert (c["value"], c["min"], c["max"]) == pytest.approx((100 / 52, 1.25, 2.0))
    assert c["met"] is True
    b = t["batch2_over_batch1_generic"]
    assert b["condition"]["applicable"] is True and b["met"] is False
    assert t["accuracy_gain_far"]["value"] == pytest.approx(2.0 ** 20)
    # the fastest honest peer with the same outputs is named
    assert results["peers"]["generic"]["full"]["fastest"] == "tight_published_full"


def test_non_finite_outputs_are_no_result(results):
    e = {(r["method"], r["scene"]): r for r in results["errors"]}
    assert e[("tight_ltc_full", "disks")]["failed_fraction"] == 1.0
    assert e[("tight_ltc_full", "disks")]["max_ulp"] == 2.0 ** 52
    assert e[("tight_ltc_tangents_dir", "disks")]["failed_fraction"] == 0.0
    assert e[("tight_ltc_full", "generic")]["failed_fraction"] == 0.0
    assert e[("seed_analytic", "generic")]["failed_fraction"] == 1.0


def test_target_not_applicable_has_null_met():
    mod = load_report()
    t = mod.target("x", {"median": 9.0, "min": 8.0, "max": 10.0}, 0.55, "<=", "w", applicable=False,
                   condition={"applicable": False})
    assert t["met"] is None
    check_targets([t] + [mod.target(n, 1.0, g, op, "w") for n, (op, g) in REQUIRED.items()])
    assert mod.target("y", 0.5, 0.55, "<=", "w")["met"] is True
    assert mod.target("y", 2.0, 1.9, ">=", "w")["met"] is True


def test_check_targets_rejects_malformed(results):
    good = results["targets"]
    check_targets(good)
    dropped = [t for t in good if t["name"] != "batch1_over_single_thin"]
    wrong_met = [dict(t, met=not t["met"]) if t["name"] == "robust_over_seed_generic" else t for t in good]
    wrong_goal = [dict(t, goal=2.0) if t["name"] == "robust_over_ltc_blinn_generic" else t for t in good]
    bad_span = [dict(t, min=t["value"] + 1) if t["name"] == "near_edge_on_over_generic" else t for t in good]
    not_applicable_but_met = [dict(t, condition=dict(t["condition"], applicable=False)) if "condition" in t else t
                              for t in good]
    for bad in (dropped, wrong_met, wrong_goal, bad_span, not_applicable_but_met, {"a": 1}):
        with pytest.raises(AssertionError):
            check_targets(bad)
