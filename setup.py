# SPDX-License-Identifier: MIT
"""setuptools entry for the Python package (pyproject.toml has the metadata).

The extensions are built by cffi (API mode, cffi_modules) from the same
sources as the Makefile's libraries (python/ffe/_build_cffi.py reads the
Makefile's SRC): ffe._ffe_cffi (the C core, always) and ffe._ffe_exact_cffi
(the exact path: C++17 on CGAL, GMP, MPFR, with the C core compiled in) when
its headers are found. FFE_EXACT=0 skips the exact extension, FFE_EXACT=1
makes its absence an error; the default (auto) builds it when it can and
otherwise says what is missing (and `import ffe.exact` says it again).
"""
import atexit
import os
import shutil
import sys
import tempfile

from setuptools import setup
from setuptools.command.build_ext import build_ext
from setuptools.command.build_py import build_py

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "python", "ffe"))
import _build_cffi  # noqa: E402
import _build_exact_cffi  # noqa: E402

MODULES = ["python/ffe/_build_cffi.py:setuptools_ffibuilder"]
PREBUILT = {"ffe._ffe_cffi": _build_cffi.prebuilt_objects()}

mode = os.environ.get("FFE_EXACT", "auto")
if mode not in ("auto", "0", "1"):
    sys.exit("FFE_EXACT must be auto, 0 or 1, not %r" % mode)
missing = [] if mode == "0" else _build_exact_cffi.missing_dependencies()
if mode == "0":
    EXACT_MISSING = ["the build was asked to skip it (FFE_EXACT=0)"]
elif missing:
    EXACT_MISSING = missing
    message = ("ffe: not building ffe.exact (the exact path); missing: %s. "
               "Install them (Debian: apt-get install libcgal-dev libgmp-dev libmpfr-dev g++) "
               "and reinstall to get it." % ", ".join(missing))
    if mode == "1":
        sys.exit(message + " (FFE_EXACT=1: required)")
    print(message, file=sys.stderr)
else:
    EXACT_MISSING = []
    MODULES.append("python/ffe/_build_exact_cffi.py:setuptools_ffibuilder")
    PREBUILT["ffe._ffe_exact_cffi"] = _build_exact_cffi.prebuilt_objects()


BUILD_BASE = tempfile.mkdtemp(prefix="ffe-build-")
atexit.register(shutil.rmtree, BUILD_BASE, True)


class BuildExt(build_ext):
    """Compiles the sources that have flags of their own (exact.cpp, any
    FFE_SRC_FLAGS_<stem> of the Makefile) to objects, then links them in."""

    def build_extension(self, ext):
        specs = PREBUILT.get(ext.name, [])
        if specs:
            objs = _build_cffi.compile_objects(
                specs, os.path.join(self.build_temp, "ffe-objects"), compiler=self.compiler,
                include_dirs=["include", "src"], base_args=_build_cffi.COMPILE_ARGS)
            ext.extra_objects = list(ext.extra_objects or []) + objs
        super().build_extension(ext)


class BuildPy(build_py):
    """Records in ffe/_build_info.py what the exact extension lacked."""

    def run(self):
        super().run()
        path = os.path.join(self.build_lib, "ffe", "_build_info.py")
        with open(path, "w") as f:
            f.write("# written by setup.py at build time\nfrom typing import List\n\n"
                    "EXACT_MISSING: List[str] = %r\n" % (EXACT_MISSING,))


setup(
    version=_build_cffi.version(HERE),
    cffi_modules=MODULES,
    cmdclass={"build_ext": BuildExt, "build_py": BuildPy},
    # a fresh build tree per run, outside the checkout: pip builds in the
    # source tree, and a build/ left by an earlier run (with or without the
    # exact extension) would end up in the wheel
    options={"build": {"build_base": BUILD_BASE}},
)
