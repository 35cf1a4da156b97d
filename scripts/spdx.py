#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Insert an SPDX-License-Identifier line at the top of every tracked source
file (idempotent: a file that has the right line is left alone, a wrong
identifier is corrected).

    python3 scripts/spdx.py           apply
    python3 scripts/spdx.py --check   list the files without the right line; exit 1 if any

Licences (LICENSE): the exact path -- src/exact/ and include/ffe_exact.h,
which link CGAL's GPL-3.0-or-later algebraic kernel -- is GPL-3.0-or-later;
everything else is MIT. The line goes first, or after a #! line (and a
Python coding line), in the file's comment syntax.
"""
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TAG = "SPDX-License-Identifier:"
GPL = "GPL-3.0-or-later"
MIT = "MIT"

# comment syntax by suffix or file name: (open, close)
STYLES = {
    ".c": ("/* ", " */"), ".h": ("/* ", " */"), ".map": ("/* ", " */"),
    ".cpp": ("// ", ""),
    ".v": ("(* ", " *)"),
    ".py": ("# ", ""), ".pyi": ("# ", ""), ".sh": ("# ", ""), ".g": ("# ", ""),
    ".cmake.in": ("# ", ""), ".pc.in": ("# ", ""), ".toml": ("# ", ""),
    "Makefile": ("# ", ""), "CMakeLists.txt": ("# ", ""), "MANIFEST.in": ("# ", ""),
    "requirements.txt": ("# ", ""),
}


def style(path):
    name = os.path.basename(path)
    if name in STYLES:
        return STYLES[name]
    for suffix in sorted((s for s in STYLES if s.startswith(".")), key=len, reverse=True):
        if name.endswith(suffix):
            return STYLES[suffix]
    with open(os.path.join(ROOT, path), "rb") as f:
        first = f.readline()
    if re.match(rb"#!.*\b(bash|sh|python3?)\b", first):  # scripts without a suffix (.ci/run)
        return ("# ", "")
    return None


def licence(path):
    return GPL if path.startswith("src/exact/") or path == "include/ffe_exact.h" else MIT


def tracked():
    out = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, capture_output=True, check=True).stdout
    return [p for p in out.decode().split("\0") if p and os.path.isfile(os.path.join(ROOT, p))]


def sources():
    return [(p, s) for p in tracked() for s in [style(p)] if s is not None]


def fix(path, st):
    """The file's text with the right SPDX line, and whether it changed."""
    full = os.path.join(ROOT, path)
    text = open(full, encoding="utf-8").read()
    want = "%s%s %s%s" % (st[0], TAG, licence(path), st[1])
    lines = text.split("\n")
    for i, line in enumerate(lines[:5]):
        if TAG in line:
            if line == want:
                return text, False
            lines[i] = want
            return "\n".join(lines), True
    at = 0
    if lines and lines[0].startswith("#!"):
        at = 1
    if len(lines) > at and re.match(r"^#.*coding[:=]", lines[at]):
        at += 1
    lines.insert(at, want)
    return "\n".join(lines), True


def main(argv):
    check = "--check" in argv
    bad = []
    for path, st in sources():
        text, changed = fix(path, st)
        if changed:
            bad.append(path)
            if not check:
                with open(os.path.join(ROOT, path), "w", encoding="utf-8") as f:
                    f.write(text)
    for p in bad:
        print(("missing or wrong SPDX line: " if check else "spdx: ") + p)
    return 1 if check and bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
