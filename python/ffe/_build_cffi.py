# SPDX-License-Identifier: MIT
"""Build the cffi extension ffe._ffe_cffi (API mode) from the C sources.

Two users, one description of the build:
  - `make python` runs this file (main()): the module is placed next to it;
  - `pip install .` / `python -m build` (setup.py, cffi_modules) call
    ffibuilder() and compile the same sources into the wheel's extension.

The list of C sources is the Makefile's SRC (read from the Makefile, so there
is one list); a source that needs its own compiler flags (an ISA-specific
kernel, say) gets them from a Makefile variable FFE_SRC_FLAGS_<stem>, e.g.

    SRC += src/batch_avx2.c
    FFE_SRC_FLAGS_batch_avx2 := -mavx2 -mfma

and is compiled to an object of its own with those flags (objects(); the
Makefile applies the same variable to its object rules). The declarations are
taken from include/ffe.h itself, so they cannot drift.
"""
import os
import re
import sys

from cffi import FFI

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))

# the flags of the library (the Makefile's FFE_CFLAGS, less -I and warnings)
COMPILE_ARGS = ["-std=c99", "-O2", "-ffp-contract=off", "-fvisibility=hidden"]
SANITIZE_ARGS = ["-std=c99", "-O1", "-g", "-ffp-contract=off", "-fvisibility=hidden",
                 "-fsanitize=address,undefined", "-fno-sanitize-recover=all", "-fno-omit-frame-pointer"]
CXX_ARGS = ["-std=c++17", "-O2", "-fvisibility=hidden"]


def makefile_variables(path=None):
    """The simple assignments (:=, =, +=) of the Makefile, unexpanded except
    for references to variables assigned earlier; continuation lines joined."""
    text = open(path or os.path.join(ROOT, "Makefile")).read().replace("\\\n", " ")
    env = {}
    for line in text.splitlines():
        m = re.match(r"^([A-Za-z_][A-Za-z0-9_]*)\s*(:=|\?=|\+=|=)\s*(.*)$", line)
        if not m:
            continue
        name, op, value = m.groups()
        value = re.sub(r"\$\(([A-Za-z_][A-Za-z0-9_]*)\)", lambda r: env.get(r.group(1), ""), value.strip())
        if op == "+=":
            env[name] = (env.get(name, "") + " " + value).strip()
        elif op == "?=":
            env.setdefault(name, value)
        else:
            env[name] = value
    return env


def core_sources(root=ROOT):
    """[(path relative to root, extra flags)] for every C source of libffe
    (the Makefile's SRC), in order."""
    env = makefile_variables(os.path.join(root, "Makefile"))
    out = []
    for src in env["SRC"].split():
        stem = os.path.splitext(os.path.basename(src))[0]
        out.append((src, env.get("FFE_SRC_FLAGS_" + stem, "").split()))
    return out


def split_sources(root=ROOT):
    """(plain sources: compiled by the extension build with COMPILE_ARGS,
    [(source, extra flags)]: to compile to objects of their own)."""
    plain, special = [], []
    for src, flags in core_sources(root):
        (special.append((src, flags)) if flags else plain.append(src))
    return plain, special


def compile_objects(specs, build_dir, compiler=None, include_dirs=(), base_args=()):
    """Compile [(source, extra flags)] to objects in build_dir with a distutils
    compiler (the one of build_ext, or a new one configured like it)."""
    if not specs:
        return []
    if compiler is None:
        try:
            from setuptools._distutils.ccompiler import new_compiler
            from setuptools._distutils.sysconfig import customize_compiler
        except ImportError:  # pragma: no cover (setuptools without the vendored distutils)
            from distutils.ccompiler import new_compiler
            from distutils.sysconfig import customize_compiler
        compiler = new_compiler()
        customize_compiler(compiler)
    objs = []
    for src, flags in specs:
        args = list(flags) if src.endswith((".cpp", ".cc", ".cxx")) else list(base_args) + list(flags)
        objs += compiler.compile([src], output_dir=build_dir, include_dirs=list(include_dirs),
                                 extra_postargs=args)
    return objs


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


def version(root=ROOT):
    """The version, from FFE_VERSION_MAJOR/MINOR/PATCH in include/ffe.h (the
    one source: the Makefile and setup.py read it from there too)."""
    text = open(os.path.join(root, "include", "ffe.h")).read()
    parts = [re.search(r"^#define FFE_VERSION_%s (\d+)" % p, text, flags=re.M).group(1)
             for p in ("MAJOR", "MINOR", "PATCH")]
    return ".".join(parts)


def ffibuilder(sanitize=False, root=None, extra_objects=(), link=()):
    """The FFI of ffe._ffe_cffi; paths relative to root (setup.py passes its
    own directory relative to itself, so that the sdist and wheel builds use
    relative paths); the objects of sources with their own flags are given
    by the caller (setup.py compiles them in build_ext, main() below)."""
    rel = root is not None
    root = ROOT if root is None else root
    plain, _special = split_sources(ROOT)
    ffi = FFI()
    ffi.cdef(cdef_from_header(os.path.join(ROOT, "include", "ffe.h")))
    ffi.set_source(
        "ffe._ffe_cffi",
        '#include "ffe.h"',
        sources=[os.path.join(root, s) if not rel else s for s in plain],
        include_dirs=[os.path.join(root, "include"), os.path.join(root, "src")] if not rel else ["include", "src"],
        extra_compile_args=SANITIZE_ARGS if sanitize else COMPILE_ARGS,
        extra_link_args=list(link),
        extra_objects=list(extra_objects),
        libraries=["m"],
    )
    return ffi


def setuptools_ffibuilder():
    """For setup.py's cffi_modules (relative paths)."""
    return ffibuilder(root="")


def prebuilt_objects():
    """[(source, flags)] to compile to objects before linking the module."""
    return split_sources(ROOT)[1]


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
    build_dir = os.path.join(ROOT, "build", "cffi-sanitized" if args.sanitize else "cffi")
    os.makedirs(build_dir, exist_ok=True)
    _plain, special = split_sources(ROOT)
    objs = compile_objects([(os.path.join(ROOT, s), f) for s, f in special], build_dir,
                           include_dirs=[os.path.join(ROOT, "include"), os.path.join(ROOT, "src")],
                           base_args=SANITIZE_ARGS if args.sanitize else COMPILE_ARGS)
    ffi = ffibuilder(sanitize=args.sanitize, extra_objects=objs,
                     link=["-fsanitize=address,undefined"] if args.sanitize else [])
    so = ffi.compile(tmpdir=build_dir, verbose=False)
    dest = HERE
    if args.outdir:
        dest = os.path.join(os.path.abspath(args.outdir), "ffe")
        os.makedirs(dest, exist_ok=True)
        for name in os.listdir(HERE):
            # the .py files, and the exact path's extension (not sanitized: C++ on CGAL)
            if name.endswith((".py", ".pyi", "py.typed")) or name.startswith("_ffe_exact_cffi"):
                shutil.copy(os.path.join(HERE, name), os.path.join(dest, name))
    target = os.path.join(dest, os.path.basename(so))
    os.replace(so, target)
    print("built", os.path.relpath(target, ROOT))


if __name__ == "__main__":
    sys.exit(main())
