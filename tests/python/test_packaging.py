# SPDX-License-Identifier: MIT
"""Packaging and interface conventions (issue 18): the exported symbols of
the shared libraries, the version's one source, the type stubs against the
runtime, mypy --strict on a user's snippet, the message of a missing exact
extension, and the set-up layers' messages."""
import importlib.util
import os
import re
import shutil
import subprocess
import sys
import textwrap

import pytest

import ffe

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
INSTALLED = os.environ.get("FFE_TEST_INSTALLED") == "1"


@pytest.mark.parametrize("lib", ["libffe.so", "libffe_exact.so"])
def test_shared_libraries_export_only_ffe_symbols(lib):
    path = os.path.join(ROOT, "build", lib)
    if not os.path.exists(path) or shutil.which("nm") is None:
        pytest.skip("%s not built (make lib) or nm missing" % lib)
    out = subprocess.run(["nm", "-D", "--defined-only", path], capture_output=True, text=True, check=True).stdout
    names = [ln.split()[-1] for ln in out.splitlines() if ln.strip()]
    assert names and all(n.startswith("ffe_") for n in names), [n for n in names if not n.startswith("ffe_")]
    assert ("ffe_version" if lib == "libffe.so" else "ffe_exact_classify") in names


def test_version_has_one_source():
    header = open(os.path.join(ROOT, "include", "ffe.h")).read()
    parts = [re.search(r"^#define FFE_VERSION_%s (\d+)" % p, header, re.M).group(1) for p in ("MAJOR", "MINOR", "PATCH")]
    version = ".".join(parts)
    assert ffe.__version__ == version == ffe.ffi.string(ffe.lib.ffe_version()).decode()
    major, minor, patch = map(int, parts)
    assert ffe.lib.ffe_version_number() == major * 10000 + minor * 100 + patch
    if shutil.which("make"):
        made = subprocess.run(["make", "-s", "--no-print-directory", "-C", ROOT, "print-version", "EXACT=0"],
                              capture_output=True, text=True)
        assert made.stdout.strip() == version, made.stderr
    if INSTALLED:
        from importlib.metadata import version as dist_version
        assert dist_version("ffe") == version


def _mypy():
    if importlib.util.find_spec("mypy") is None:
        pytest.skip("mypy is not installed (requirements.txt)")


def test_stubs_match_the_runtime(tmp_path):
    """mypy.stubtest: every public name, parameter and default of ffe and
    ffe.exact in the .pyi stubs is the runtime's (a new parameter in
    __init__.py without its stub fails here)."""
    _mypy()
    (tmp_path / "mypy.ini").write_text("[mypy]\nignore_missing_imports = True\nfollow_imports = silent\n")
    # the modules without stubs (their annotations are inline) are not compared
    (tmp_path / "allow.txt").write_text(
        "ffe\\.(testing|reference|report|savings|exact_kind|_numbers|__main__|_build_cffi|_build_exact_cffi"
        "|_build_info)(\\..*)?\n")
    env = dict(os.environ, PYTHONPATH=os.path.dirname(os.path.dirname(os.path.abspath(ffe.__file__))))
    r = subprocess.run([sys.executable, "-m", "mypy.stubtest", "ffe", "--mypy-config-file", "mypy.ini",
                        "--allowlist", "allow.txt"], capture_output=True, text=True, cwd=tmp_path, env=env)
    assert r.returncode == 0, r.stdout + r.stderr


USER_SNIPPET = '''
from typing import Optional, Tuple

import numpy as np
import numpy.typing as npt
from hypothesis import given

import ffe
import ffe.exact
import ffe.testing

Vec = Tuple[float, float, float]


def solid_angle_of(center: Vec) -> float:
    cone = ffe.front_facing(center, (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), 1.0, 0.5, want=["solid_angle"])
    assert cone.solid_angle is not None
    return cone.solid_angle


def batch(n: int) -> Optional[npt.NDArray[np.float64]]:
    centers = np.tile([0.0, 0.0, 2.0], (n, 1))
    r = ffe.front_facing_many(centers, np.tile([1.0, 0.0, 0.0], (n, 1)), np.tile([0.0, 1.0, 0.0], (n, 1)),
                              np.ones(n), np.full(n, 0.5), threads=2)
    ok: npt.NDArray[np.bool_] = r.ok
    assert bool(ok.all())
    return r.solid_angle


def bounds() -> Tuple[float, float]:
    lo, hi = ffe.solid_angle_bounds((0, 0, 2), (1, 0, 0), (0, 1, 0), float.fromhex("0x1p-1"), 0.25)  # the API takes numbers only (strings: ValueError)
    exact = ffe.exact.front_facing((0, 0, 2), (1, 0, 0), (0, 1, 0), 1.0, 0.5)
    return lo + exact.tan_major_enclosure[0], hi


@given(ffe.testing.ellipses("thin"))
def test_thin(ellipse: ffe.testing.Ellipse) -> None:
    assert ffe.solid_angle(*ellipse) >= 0.0


version: str = ffe.__version__
'''


def test_user_snippet_is_mypy_strict_clean(tmp_path):
    _mypy()
    good = tmp_path / "user.py"
    good.write_text(USER_SNIPPET)
    bad = tmp_path / "bad.py"
    bad.write_text("import ffe\nn: int = ffe.solid_angle((0, 0, 2), (1, 0, 0), (0, 1, 0), 1.0, 0.5)\n"
                   "ffe.front_facing((0, 0, 2), (1, 0, 0), (0, 1, 0), 1.0)\n")
    env = dict(os.environ, PYTHONPATH=os.path.dirname(os.path.dirname(os.path.abspath(ffe.__file__))))
    cmd = [sys.executable, "-m", "mypy", "--strict", "--follow-imports=silent", "--no-incremental",
           "--cache-dir", str(tmp_path / "cache")]
    r = subprocess.run(cmd + [str(good)], capture_output=True, text=True, cwd=tmp_path, env=env)
    assert r.returncode == 0, r.stdout + r.stderr
    # and it would see a user's type errors (the test can fail)
    r = subprocess.run(cmd + [str(bad)], capture_output=True, text=True, cwd=tmp_path, env=env)
    assert r.returncode == 1 and "bad.py:2" in r.stdout and "bad.py:3" in r.stdout, r.stdout


def test_package_is_typed():
    d = os.path.dirname(os.path.abspath(ffe.__file__))
    for name in ("py.typed", "__init__.pyi", "exact.pyi"):
        assert os.path.isfile(os.path.join(d, name)), name


def test_missing_exact_extension_says_what_to_install():
    child = ("import sys; sys.modules['ffe._ffe_exact_cffi'] = None\n"
             "try:\n import ffe.exact\nexcept ImportError as e:\n print(e)\nelse:\n print('imported')\n")
    env = dict(os.environ, PYTHONPATH=os.path.dirname(os.path.dirname(os.path.abspath(ffe.__file__))))
    out = subprocess.run([sys.executable, "-c", child], capture_output=True, text=True, env=env).stdout
    assert "ffe.exact is not available" in out and "libcgal-dev" in out and "libmpfr-dev" in out, out


def test_setup_layer_names_the_package_and_the_target():
    """As a non-root user a missing tool is a message naming the Debian
    package and the targets that need it (scripts/setup-lib.sh)."""
    if shutil.which("bash") is None or not os.path.isfile(os.path.join(ROOT, "scripts", "setup-lib.sh")):
        pytest.skip("no bash or no checkout")
    r = subprocess.run(["bash", "-c", '. scripts/setup-lib.sh; install_or_explain proofs "make proofs" gappa coq'],
                       capture_output=True, text=True, cwd=ROOT, env=dict(os.environ, FFE_SETUP_NO_INSTALL="1"))
    assert r.returncode == 1
    assert "gappa coq" in r.stderr and "make proofs" in r.stderr and "apt-get install gappa coq" in r.stderr


def test_exact0_builds_no_exact_path():
    if shutil.which("make") is None:
        pytest.skip("no make")
    r = subprocess.run(["make", "-n", "-B", "-C", ROOT, "lib", "python", "EXACT=0"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "exact.cpp" not in r.stdout and "setup-exact" not in r.stdout and "libffe_exact" not in r.stdout


# --- licences (independent of scripts/spdx.py, which inserts the lines) ---
SOURCE_SUFFIXES = (".c", ".h", ".cpp", ".py", ".pyi", ".sh", ".g", ".v")
SOURCE_NAMES = ("Makefile", "CMakeLists.txt")


def _tracked_sources():
    if shutil.which("git") is None or not os.path.isdir(os.path.join(ROOT, ".git")):
        pytest.skip("not a git checkout")
    out = subprocess.run(["git", "ls-files"], cwd=ROOT, capture_output=True, text=True, check=True).stdout.split()
    files = [p for p in out if p.endswith(SOURCE_SUFFIXES) or os.path.basename(p) in SOURCE_NAMES]
    # scripts without a suffix (.ci/run)
    files += [p for p in out if "." not in os.path.basename(p) and os.path.basename(p) not in SOURCE_NAMES
              and os.path.isfile(os.path.join(ROOT, p)) and open(os.path.join(ROOT, p), "rb").read(2) == b"#!"]
    return files


def _spdx(path):
    with open(os.path.join(ROOT, path), encoding="utf-8") as f:
        head = [next(f, "") for _ in range(3)]
    for line in head:
        m = re.search(r"SPDX-License-Identifier: ([A-Za-z0-9.+-]+)", line)
        if m:
            return m.group(1)
    return None


def test_every_source_file_has_an_spdx_line_and_the_exact_path_is_gpl():
    files = _tracked_sources()
    assert len(files) > 50 and "src/exact/exact.cpp" in files
    missing = [p for p in files if _spdx(p) is None]
    assert not missing, "no SPDX-License-Identifier in the first 3 lines (python3 scripts/spdx.py): %s" % missing
    gpl = {p for p in files if _spdx(p) == "GPL-3.0-or-later"}
    assert gpl == {p for p in files if p.startswith("src/exact/") or p == "include/ffe_exact.h"}, gpl
    assert {_spdx(p) for p in files} == {"MIT", "GPL-3.0-or-later"}
    for name in ("LICENSE", "COPYING"):
        assert os.path.isfile(os.path.join(ROOT, name)), name
    assert "GNU GENERAL PUBLIC LICENSE" in open(os.path.join(ROOT, "COPYING")).read(200)


def test_sources_and_their_flags_come_from_the_makefile(tmp_path):
    """The extension's C sources are the Makefile's SRC (with += lines), and a
    source's FFE_SRC_FLAGS_<stem> reaches both builds."""
    build = os.path.join(ROOT, "python", "ffe", "_build_cffi.py")
    if not os.path.isfile(build) or shutil.which("make") is None:
        pytest.skip("no checkout or no make")
    spec = importlib.util.spec_from_file_location("_build_cffi_under_test", build)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    made = subprocess.run(["make", "-s", "--no-print-directory", "-C", ROOT, "-p", "-n", "EXACT=0", "print-version"],
                          capture_output=True, text=True).stdout
    src = re.search(r"^SRC :?= (.*)$", made, re.M).group(1).split()
    assert [s for s, _ in mod.core_sources(ROOT)] == src
    mk = tmp_path / "Makefile"
    mk.write_text("SRC := src/a.c \\\n  src/b.c\nSRC += src/b_avx2.c\nFFE_SRC_FLAGS_b_avx2 := -mavx2 -mfma\n")
    assert mod.core_sources(str(tmp_path)) == [("src/a.c", []), ("src/b.c", []), ("src/b_avx2.c", ["-mavx2", "-mfma"])]
    r = subprocess.run(["make", "-n", "-B", "-C", ROOT, "build/obj/secular.o", "build/pic/secular.o", "build/obj/ffe.o",
                        "EXACT=0", "FFE_SRC_FLAGS_secular=-DFFE_FLAG_PROBE"], capture_output=True, text=True).stdout
    lines = [ln for ln in r.splitlines() if " -c " in ln]
    assert [("FFE_FLAG_PROBE" in ln) for ln in lines] == [True, True, False], lines
