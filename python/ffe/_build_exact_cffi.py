"""Build the cffi extension ffe._ffe_exact_cffi (API mode) against
build/libffe_exact.so (the exact path, C++ on CGAL) and build/libffe.so.

Run by `make python` after `make lib`; the module finds the libraries through
an rpath to this checkout's build/ directory. Declarations come from
include/ffe_exact.h and include/ffe.h.
"""
import os
import sys

from cffi import FFI

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)
from _build_cffi import cdef_from_header  # noqa: E402


def main():
    ffi = FFI()
    ffi.cdef(cdef_from_header(os.path.join(ROOT, "include", "ffe.h")))
    text = cdef_from_header(os.path.join(ROOT, "include", "ffe_exact.h"))
    text = "\n".join(ln for ln in text.splitlines() if "FFE_EXACT_DEFAULT_MAX_BITS" not in ln)
    ffi.cdef(text + "\n#define FFE_EXACT_DEFAULT_MAX_BITS ...\n")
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
