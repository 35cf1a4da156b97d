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
# every C file of src/ is a library source (the Makefile's SRC); the C++ of
# src/exact/ is the separate libffe_exact
SOURCES = sorted("src/" + f for f in os.listdir(os.path.join(ROOT, "src")) if f.endswith(".c"))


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


def main(argv=None):
    """--sanitize builds with AddressSanitizer + UndefinedBehaviorSanitizer;
    --outdir DIR places the package (the .py files and the module) in DIR/ffe
    instead of next to this file (used by `make sanitize`)."""
    import argparse
    import shutil
    ap = argparse.ArgumentParser()
    ap.add_argument("--sanitize", action="store_true")
    ap.add_argument("--outdir")
    args = ap.parse_args(argv)
    flags = ["-std=c99", "-O2", "-ffp-contract=off", "-fvisibility=hidden"]
    link = []
    if args.sanitize:
        flags = ["-std=c99", "-O1", "-g", "-ffp-contract=off", "-fvisibility=hidden",
                 "-fsanitize=address,undefined", "-fno-sanitize-recover=all", "-fno-omit-frame-pointer"]
        link = ["-fsanitize=address,undefined"]
    ffi = FFI()
    ffi.cdef(cdef_from_header(os.path.join(ROOT, "include", "ffe.h")))
    ffi.set_source(
        "ffe._ffe_cffi",
        '#include "ffe.h"',
        sources=[os.path.join(ROOT, s) for s in SOURCES],
        include_dirs=[os.path.join(ROOT, "include"), os.path.join(ROOT, "src")],
        extra_compile_args=flags,
        extra_link_args=link,
        libraries=["m"],
    )
    build_dir = os.path.join(ROOT, "build", "cffi-sanitized" if args.sanitize else "cffi")
    os.makedirs(build_dir, exist_ok=True)
    so = ffi.compile(tmpdir=build_dir, verbose=False)
    dest = HERE
    if args.outdir:
        dest = os.path.join(os.path.abspath(args.outdir), "ffe")
        os.makedirs(dest, exist_ok=True)
        for name in os.listdir(HERE):
            # the .py files, and the exact path's extension (not sanitized: C++ on CGAL)
            if name.endswith(".py") or name.startswith("_ffe_exact_cffi"):
                shutil.copy(os.path.join(HERE, name), os.path.join(dest, name))
    target = os.path.join(dest, os.path.basename(so))
    os.replace(so, target)
    print("built", os.path.relpath(target, ROOT))


if __name__ == "__main__":
    sys.exit(main())
