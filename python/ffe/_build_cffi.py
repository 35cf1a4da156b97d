"""Build the cffi extension ffe._ffe_cffi (API mode) from the C sources.

Run by `make python`; the compiled module is placed next to this file. The
declarations are taken from include/ffe.h itself, so they cannot drift.
"""
import os
import re
import sys

from cffi import FFI

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
SOURCES = ["src/ffe.c", "src/secular.c", "src/solid_angle.c", "src/seed.c", "src/bounds.c",
           "src/batch.c"]


def cdef_from_header(path):
    text = open(path).read()
    # drop the C++ guards and every preprocessor line, keep the declarations
    text = re.sub(r"#ifdef __cplusplus.*?#endif", "", text, flags=re.S)
    text = re.sub(r"#if defined\(__GNUC__\).*?#endif", "", text, flags=re.S)
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    lines = [ln for ln in text.splitlines() if not ln.lstrip().startswith("#")]
    # integer constants (#define FFE_WANT_... 1u): declared for cffi to read
    consts = re.findall(r"^#define (FFE_WANT_\w+)\s", text, flags=re.M)
    lines += ["#define %s ..." % name for name in consts]
    return "\n".join(lines).replace("FFE_API ", "")


def main():
    ffi = FFI()
    ffi.cdef(cdef_from_header(os.path.join(ROOT, "include", "ffe.h")))
    ffi.set_source(
        "ffe._ffe_cffi",
        '#include "ffe.h"',
        sources=[os.path.join(ROOT, s) for s in SOURCES],
        include_dirs=[os.path.join(ROOT, "include"), os.path.join(ROOT, "src")],
        extra_compile_args=["-std=c99", "-O2", "-ffp-contract=off", "-fvisibility=hidden"],
        libraries=["m"],
    )
    build_dir = os.path.join(ROOT, "build", "cffi")
    os.makedirs(build_dir, exist_ok=True)
    so = ffi.compile(tmpdir=build_dir, verbose=False)
    target = os.path.join(HERE, os.path.basename(so))
    os.replace(so, target)
    print("built", os.path.relpath(target, ROOT))


if __name__ == "__main__":
    sys.exit(main())
