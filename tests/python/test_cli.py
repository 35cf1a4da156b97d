# SPDX-License-Identifier: MIT
"""The command-line entry on the bundled scene, and its handling of bad files."""
import json
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCENE = os.path.join(ROOT, "examples", "scene.json")


def run(*args):
    # the package under test (conftest: FFE_PYTHONPATH selects another build)
    env = dict(os.environ, PYTHONPATH=os.environ.get("FFE_PYTHONPATH") or os.path.join(ROOT, "python"))
    return subprocess.run([sys.executable, "-m", "ffe", *args], capture_output=True, text=True,
                          env=env, cwd=ROOT)


def test_solve_bundled_scene():
    r = run("solve", SCENE)
    assert r.returncode == 0, r.stderr
    out = r.stdout
    assert out.startswith("7 ellipses, 6 solved, 1 rejected")
    for kind in ("circular_cone", "generic", "observer_inside"):
        assert kind in out
    assert "rejected: axis_x: an axis direction is not of unit length" in out


def test_solve_json_matches_library():
    import ffe
    r = run("solve", SCENE, "--json")
    rows = json.loads(r.stdout)
    first = rows[0]
    c = ffe.front_facing((0, 0, 1.5), (1, 0, 0), (0, 1, 0), 0.5, 0.5)
    assert first["kind"] == c.kind and first["solid_angle"] == c.solid_angle
    assert rows[5]["tan_major"] == "inf"
    assert "error" in rows[6]


def test_hex_floats_and_bad_files(tmp_path):
    scene = {"ellipses": [{"name": "hex", "center": ["0x1p+1", 0, "0x1p+2"], "axis_x": [1, 0, 0],
                           "axis_y": [0, 1, 0], "len_x": "0x1p-1", "len_y": 0.25}]}
    p = tmp_path / "s.json"
    p.write_text(json.dumps(scene))
    r = run("solve", str(p))
    assert r.returncode == 0 and "generic" in r.stdout
    p.write_text("{not json")
    r = run("solve", str(p))
    assert r.returncode == 2 and "cannot read scene" in r.stderr
    r = run("solve", str(tmp_path / "missing.json"))
    assert r.returncode == 2


def test_savings_on_the_room():
    r = run("savings", "--repeat", "1")
    assert r.returncode == 0, r.stderr
    assert "160 observers x 300 lights = 48000 ellipses" in r.stdout
    assert "| solid angle only, culling below 0.001 sr |" in r.stdout
    # the culled pairs are checked against the oracle in test_batch; here the
    # command's own accounting: something is culled, and not everything
    culled = [ln for ln in r.stdout.splitlines() if ln.startswith("| full result, culling")][0]
    pct = float(culled.rsplit("(", 1)[1].split("%")[0])
    assert 0 < pct < 100
    r = run("savings", os.path.join(ROOT, "examples", "scene.json"), "--repeat", "1")
    assert r.returncode == 2 and "observers" in r.stderr


def test_room_file_is_the_generator_output(tmp_path):
    # examples/room.json is reproducible from examples/make_room.py
    import shutil
    shutil.copy(os.path.join(ROOT, "examples", "make_room.py"), tmp_path / "make_room.py")
    subprocess.run([sys.executable, str(tmp_path / "make_room.py")], check=True, capture_output=True)
    assert (tmp_path / "room.json").read_text() == open(os.path.join(ROOT, "examples", "room.json")).read()
