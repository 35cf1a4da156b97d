# SPDX-License-Identifier: MIT
"""The internal interface (src/internal.h): each declaration says which file
defines it, nothing is exported that one file uses alone, and every
non-static function of src/ is either public (ffe_*, include/) or internal
(ffei_*, src/internal.h)."""
import os
import re

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def _read(rel):
    return open(os.path.join(ROOT, rel)).read()


def _users(name):
    out = set()
    for d in ("src", "tests", "bench"):
        for dp, _, files in os.walk(os.path.join(ROOT, d)):
            for f in files:
                if f.endswith((".c", ".h", ".cpp")) and not f.startswith("internal.h"):
                    path = os.path.join(dp, f)
                    if re.search(r"\b%s\b" % name, open(path, errors="replace").read()):
                        out.add(os.path.relpath(path, ROOT))
    return out


def test_internal_declarations_name_their_file_and_have_two_users():
    text = _read("src/internal.h")
    decls = re.findall(r"/\*((?:(?!\*/).)*?)\*/\s*(?:typedef[^;]*;\s*)?FFEI_HIDDEN [\w ]+?\*?\b(\w+)\(", text, re.S)
    assert len(decls) >= 6, decls
    for comment, name in decls:
        assert name.startswith("ffei_"), name
        m = re.search(r"Defined in[\s*]+(src/[\w/]+\.c)", comment)
        assert m, (name, "says not which file defines it")
        assert re.search(r"^[\w ]*\b%s\(" % name, _read(m.group(1)), re.M), (name, m.group(1))
        assert len(_users(name)) >= 2, (name, _users(name), "used by one file: make it static there")


def test_every_external_function_is_public_or_internal():
    public = _read("include/ffe.h") + _read("include/ffe_exact.h")
    internal = _read("src/internal.h")
    for f in sorted(os.listdir(os.path.join(ROOT, "src"))):
        if not f.endswith(".c"):
            continue
        for m in re.finditer(r"^(?!static)(?:const )?[\w]+ \**(\w+)\([^;]*?\)\s*\{", _read("src/" + f), re.M | re.S):
            name = m.group(1)
            if name.startswith("ffei_"):
                assert re.search(r"\b%s\(" % name, internal), (f, name)
            else:
                assert name.startswith("ffe_") and re.search(r"\b%s\(" % name, public), (f, name)
