# SPDX-License-Identifier: MIT
"""Build the cffi extension ffe._ffe_exact_cffi (API mode): the exact path
(src/exact/exact.cpp, C++17 on CGAL, GMP, MPFR) and the C core compiled into
one module, linked against the system's GMP, MPFR and libstdc++ only (no
RUNPATH, no libffe.so / libffe_exact.so to find at run time).

`make python` runs this file (main(): the module next to this file, reusing
the Makefile's build/exact/exact.o); setup.py calls ffibuilder() through
cffi_modules when missing_dependencies() is empty. Declarations come from
include/ffe_exact.h and include/ffe.h.
"""
import os
import re
import shutil
import sys

from cffi import FFI

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)
from _build_cffi import (COMPILE_ARGS, CXX_ARGS, cdef_from_header, compile_objects,  # noqa: E402
                         split_sources)

EXACT_SOURCE = "src/exact/exact.cpp"
LIBRARIES = ["mpfr", "gmp", "stdc++", "m"]
# header -> the Debian package that has it
HEADERS = {"CGAL/Algebraic_kernel_d_1.h": "libcgal-dev", "gmp.h": "libgmp-dev", "mpfr.h": "libmpfr-dev",
           "boost/version.hpp": "libboost-dev"}


def _include_dirs():
    dirs = []
    for var in ("CPLUS_INCLUDE_PATH", "CPATH", "C_INCLUDE_PATH"):
        dirs += [d for d in os.environ.get(var, "").split(os.pathsep) if d]
    dirs += [os.path.join(sys.prefix, "include"), "/usr/local/include", "/usr/include"]
    if os.path.isdir("/usr/include"):
        dirs += [os.path.join("/usr/include", d) for d in os.listdir("/usr/include") if d.endswith("-linux-gnu")]
    return dirs


def missing_dependencies():
    """What the exact extension needs and this machine lacks: a list of
    'header (Debian package)' and 'a C++17 compiler (g++)' entries."""
    dirs = _include_dirs()
    missing = ["%s (%s)" % (h, pkg) for h, pkg in HEADERS.items()
               if not any(os.path.isfile(os.path.join(d, h)) for d in dirs)]
    cxx = (os.environ.get("CXX") or "c++").split()[0]
    if shutil.which(cxx) is None and shutil.which("g++") is None:
        missing.append("a C++17 compiler (g++)")
    return missing


def ffibuilder(root=None, extra_objects=()):
    """The FFI of ffe._ffe_exact_cffi: the C core's sources are compiled by
    the extension build; exact.cpp (and core sources with flags of their own)
    come as objects compiled by the caller (setup.py's build_ext, main())."""
    rel = root is not None
    root = ROOT if root is None else root
    plain, _special = split_sources(ROOT)
    ffi = FFI()
    ffi.cdef(cdef_from_header(os.path.join(ROOT, "include", "ffe.h")))
    header = os.path.join(ROOT, "include", "ffe_exact.h")
    text = cdef_from_header(header)
    # the header's constants, read by ffe.exact rather than typed again there: the
    # integer ones as cffi integer constants, the hex-float ones as doubles
    source = open(header).read()
    ints = re.findall(r"^#define (FFE_\w+) \d+\s*(?:/\*.*)?$", source, flags=re.M)
    doubles = re.findall(r"^#define (FFE_\w+) 0x[0-9a-fA-F.]+p[+-]?\d+\s*(?:/\*.*)?$", source, flags=re.M)
    text += "".join("\n#define %s ..." % n for n in ints)
    text += "".join("\nstatic const double %s;" % n for n in doubles)
    ffi.cdef(text + "\n")
    ffi.set_source(
        "ffe._ffe_exact_cffi",
        '#include "ffe_exact.h"',
        sources=plain if rel else [os.path.join(root, s) for s in plain],
        include_dirs=["include", "src"] if rel else [os.path.join(root, "include"), os.path.join(root, "src")],
        extra_objects=list(extra_objects),
        libraries=LIBRARIES,
        extra_compile_args=COMPILE_ARGS,
    )
    return ffi


def setuptools_ffibuilder():
    """For setup.py's cffi_modules (relative paths)."""
    return ffibuilder(root="")


def prebuilt_objects():
    """[(source, flags)] to compile to objects before linking the module."""
    _plain, special = split_sources(ROOT)
    return [(EXACT_SOURCE, CXX_ARGS)] + special


def main():
    build_dir = os.path.join(ROOT, "build", "cffi-exact")
    os.makedirs(build_dir, exist_ok=True)
    # build/exact/exact.o: the Makefile's object (-fPIC, the same flags)
    exact_o = os.path.join(ROOT, "build", "exact", "exact.o")
    objs = [exact_o] if os.path.isfile(exact_o) else compile_objects(
        [(os.path.join(ROOT, EXACT_SOURCE), CXX_ARGS)], build_dir,
        include_dirs=[os.path.join(ROOT, "include"), os.path.join(ROOT, "src")])
    _plain, special = split_sources(ROOT)
    objs += compile_objects([(os.path.join(ROOT, s), f) for s, f in special], build_dir,
                            include_dirs=[os.path.join(ROOT, "include"), os.path.join(ROOT, "src")],
                            base_args=COMPILE_ARGS)
    so = ffibuilder(extra_objects=objs).compile(tmpdir=build_dir, verbose=False)
    target = os.path.join(HERE, os.path.basename(so))
    os.replace(so, target)
    print("built", os.path.relpath(target, ROOT))


if __name__ == "__main__":
    sys.exit(main())
