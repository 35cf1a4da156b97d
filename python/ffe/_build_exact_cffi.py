"""Build the cffi extension ffe._ffe_exact_cffi (API mode) against
build/libffe_exact.so (the exact path, C++ on CGAL) and build/libffe.so.

Run by `make python` after `make lib`; the module finds the libraries through
an rpath to this checkout's build/ directory. Declarations come from
include/ffe_exact.h and include/ffe.h.
"""
import os
import re
import sys

from cffi import FFI

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)
from _build_cffi import cdef_from_header  # noqa: E402


def main():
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
    build = os.path.join(ROOT, "build")
    ffi.set_source(
        "ffe._ffe_exact_cffi",
        '#include "ffe_exact.h"',
        include_dirs=[os.path.join(ROOT, "include")],
        library_dirs=[build],
        runtime_library_dirs=[build],
        libraries=["ffe_exact", "ffe"],
        extra_compile_args=["-std=c99", "-O2"],
    )
    build_dir = os.path.join(ROOT, "build", "cffi-exact")
    os.makedirs(build_dir, exist_ok=True)
    so = ffi.compile(tmpdir=build_dir, verbose=False)
    target = os.path.join(HERE, os.path.basename(so))
    os.replace(so, target)
    print("built", os.path.relpath(target, ROOT))


if __name__ == "__main__":
    sys.exit(main())
