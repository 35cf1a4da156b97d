# SPDX-License-Identifier: MIT
"""The proof checks run, a wrong statement fails them, and every proof file and
lemma that the sources cite exists (STYLE: every path cited in a comment exists)."""
import os
import re
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
# a lemma label as the sources cite it (S-7, S-7a, EFT-5, ...)
LABEL = re.compile(r"\b((?:S|W|EFT|B|X|CR|C|SA)-\d+[a-z]?)\b")


sys.path.insert(0, os.path.join(ROOT, "proofs"))
import constants  # noqa: E402  (proofs/constants.py: the parser of src/ffe_constants.h)

# The shipped constants that no machine check reads, each with the reason; every other
# constant of src/ffe_constants.h must be read by proofs/check.py or a Gappa template.
NOT_MACHINE_CHECKED = {
    "FFE_MAJOR_RESIDUAL_SQ": "a convention (the canonical-major rule's 'nothing left'), not a bound",
    "FFE_NORM2_SAFE_MIN": "a rescaling range (vec3_normalize), not a bound",
    "FFE_SECULAR_EXPANSION_MAX": "tuning: which model proposes the step (S-5a); the bracket and "
                                 "the stopping rule (S-5, S-6) make any value sound",
    "FFE_SAMPLE_SERIES_STEP": "tuning: the sampler's start (SA-10) enters no bound; any value is sound",
    "FFE_SAMPLE_SERIES_MAX_STEPS": "tuning: a bound on the start's work (SA-10), not on any error",
    "FFE_NORM2_SAFE_MAX": "a rescaling range (vec3_normalize), not a bound",
    "FFE_EXACT_TANGENT_GUARD_BITS": "tuning: MPFR rounded outward, any value is sound (X-2)",
    "FFE_EXACT_OMEGA_GUARD_BITS": "tuning: X-3's radius is written for any q",
    "FFE_EXACT_DIRECTION_GUARD_BITS": "tuning: intervals rounded outward, any value is sound (X-5)",
    "FFE_EXACT_CARLSON_MAX_STEPS": "a safety cap, not reached (X-3)",
    # X-3's rounding count is justified in writing (proofs/exact.md), not machine-checked
    # (its truncation term is: exact_truncation_checks)
    "FFE_EXACT_RJ_ROUNDINGS_PER_STEP": "X-3, written",
    "FFE_EXACT_RJ_ROUNDINGS_BASE": "X-3, written",
    "FFE_SAMPLE_SERIES_MIN_NATS": "tuning: where the start's series is truncated to 32 terms; the start enters no bound (SA-10)",
    "FFE_TOL_CHECK_RATIO": "tuning: when the tolerance mode tests an enclosure; a failed test only costs time (C-7)",
    "FFE_SAMPLE_LOCAL_STEP": "SA-5, a tuning bound (where the local model is used); its effect is measured by test_sampling.py",
}


# check.py --self-test: the normal run of every check, then each wrong statement
# and each changed shipped constant (about 6 minutes here, no library code). It runs
# in the background from the end of collection (conftest.py calls
# start_self_test when the test below is selected), beside the rest of the suite.
_self_test = {}


def start_self_test():
    if "process" in _self_test:
        return
    script = os.path.join(ROOT, "proofs", "check.py")
    out = tempfile.TemporaryFile(mode="w+")
    _self_test["output"] = out
    _self_test["process"] = subprocess.Popen([sys.executable, script, "--self-test"], stdout=out,
                                             stderr=subprocess.STDOUT, text=True)


def stop_self_test():
    """At the session's end: a run that nobody waited for is stopped."""
    process = _self_test.get("process")
    if process is not None and process.poll() is None:
        process.kill()
        process.wait()


def test_proof_checks_pass_and_can_fail():
    start_self_test()  # (already running where conftest started it)
    returncode = _self_test["process"].wait()
    out = _self_test["output"]
    out.seek(0)
    stdout = out.read()
    # the normal run: every check passes
    m = re.search(r"^(\d+) passed, (\d+) failed$", stdout, flags=re.M)
    assert m and int(m.group(1)) >= 100 and m.group(2) == "0", stdout
    # every shipped constant is read by a check, but for the listed ones
    m = re.search(r"shipped constants read by the checks: \d+ of \d+ \(not read: (.*)\)", stdout)
    assert m, stdout
    unread = set() if m.group(1) == "none" else set(m.group(1).split(", "))
    assert unread == set(NOT_MACHINE_CHECKED), (unread ^ set(NOT_MACHINE_CHECKED))
    assert returncode == 0 and "checks fail on the wrong statements" in stdout, stdout
    # once per tool: each of sympy, mpmath, gappa and coq rejects a wrong statement
    for tool in ("sympy", "mpmath", "gappa", "coq"):
        m = re.search(r"%s (\d+) of (\d+)" % tool, stdout)
        assert m and int(m.group(1)) >= 1, (tool, stdout)
    # a changed shipped value (in a copy of src/ffe_constants.h) fails a check, each time
    mutations = re.findall(r"^  (FFE_\w+) \S+ -> \S+: (\d+) of \d+ checks fail", stdout, flags=re.M)
    assert len(mutations) >= 5 and all(int(n) >= 1 for _, n in mutations), stdout


def test_constants_header_is_the_single_source():
    """Every #define of src/ffe_constants.h is a parsed entry (value, proof file,
    lemma, statement) whose proof file exists and contains the lemma; the C++
    exact path and the internal header include it; and no name is defined
    again elsewhere in src/."""
    table = constants.load()
    text = open(os.path.join(ROOT, "src", "ffe_constants.h")).read()
    defines = set(re.findall(r"^#define (FFE_\w+) ", text, flags=re.M)) - {"FFE_CONSTANTS_H"}
    assert defines <= set(table), defines - set(table)
    assert len(defines) >= 50
    for c in table.values():
        path = os.path.join(ROOT, c.proof)
        assert os.path.exists(path), (c.name, c.proof)
        assert re.search(r"\b%s\b" % re.escape(c.lemma), open(path).read()), (c.name, c.lemma, c.proof)
        assert c.statement, c.name
    sources = [os.path.join(dp, f) for dp, _, files in os.walk(os.path.join(ROOT, "src")) for f in files]
    for name in sources:
        body = open(name).read()
        for c in table:
            if not name.endswith("ffe_constants.h"):
                assert not re.search(r"#define\s+%s\b" % c, body), (name, c)
    assert '#include "ffe_constants.h"' in open(os.path.join(ROOT, "src", "internal.h")).read()
    assert '#include "ffe_constants.h"' in open(os.path.join(ROOT, "src", "exact", "exact.cpp")).read()


NUMBER = re.compile(r"(?<![\w.])(0[xX][0-9a-fA-F]*\.?[0-9a-fA-F]*[pP][+-]?\d+|0[xX][0-9a-fA-F]+"
                    r"|\d+\.\d*(?:[eE][+-]?\d+)?|\.\d+(?:[eE][+-]?\d+)?|\d+[eE][+-]?\d+|\d+)[uUlLfF]*(?![\w.])")

# Literals of src/ that are neither proved numbers nor cited next to a proof: the
# coefficients of the formulas themselves, binary64's format, and a few limits.
LITERAL_EXEMPT = {
    "*": {"0.5": "halving", "0.25": "the duplication's quarter (exact)", "4.0": "the discriminant's 4",
          "3.0": "formula coefficients (thirds, 3 P^2)", "6.0": "formula coefficients"},
    "src/solid_angle.c": {"5.0": "a0 = (x + y + z + 2p)/5", "14.0": "Carlson's series", "22.0": "Carlson's series",
                          "26.0": "Carlson's series", "52.0": "Carlson's series", "88.0": "Carlson's series",
                          "9.0": "Carlson's series", "7": "R_C's series 1/7", "9": "R_C's series 1/9",
                          "5": "R_C's series 1/5", "0.375": "the small-cone series 3/8 (W-6)"},
    "src/exact/exact.cpp": {"18": "the cubic's discriminant", "27": "the cubic's discriminant",
                            "4": "the discriminant, the duplication's quarter", "5": "a0 = (y + z + 2p)/5",
                            "6": "Carlson's series", "9": "Carlson's series", "14": "Carlson's series",
                            "22": "Carlson's series", "26": "Carlson's series", "52": "Carlson's series",
                            "88": "Carlson's series", "128": "QI's default precision, always passed"},
    "src/vec3.h": {"0x7ff": "binary64's exponent field", "52": "binary64's fraction width",
                   "1023": "binary64's exponent bias", "1022": "binary64's exponent bias - 1",
                   "1000": "vec3_pow2's exact range of exponents"},
    "src/ffe.c": {"4": "EFT term arrays", "5": "EFT term arrays", "6": "EFT term arrays", "12": "EFT term arrays", "18": "EFT term arrays",
                  "24": "EFT term arrays"},
    "src/eft.h": {"4": "the four terms of EFT-3"},
    "src/seed.c": {"0x1p-26": "the published method as described (the baseline, no bound claimed)"},
    "src/batch.c": {"200112": "_POSIX_C_SOURCE", "64": "a thread limit, not a proved number",
                    "512": "the chunk claimed at a time (tuning, measured; no result depends on it)",
                    "1024": "fewest elements per started thread (tuning, measured)"},
    "src/batch_lanes.h": {"8": "bytes of a double in a vector", "0x7fffffffffffffff": "the sign-bit mask",
                          "6": "EFT term arrays", "24": "EFT term arrays", "4": "EFT term arrays",
                          "0x7ff": "binary64's exponent field", "52": "binary64's fraction width",
                          "1022": "binary64's exponent bias - 1", "1023": "binary64's exponent bias",
                          "0x1p-1000": "vec3_pow2's exact range of exponents, as a range of m",
                          "0x1p+999": "vec3_pow2's exact range of exponents, as a range of m",
                          "0.375": "the small-cone series 3/8 (W-6)"},
    "src/batch_simd.c": {"4": "lanes per vector", "8": "lanes per vector",
                         "0x1p-31": "the kernel's path guess (speed only: every lane is solved as the single call)"},
    "src/internal.h": {"4": "the number of batch ISAs"},
}


def _strip_comments(text):
    text = re.sub(r"/\*.*?\*/", lambda m: re.sub(r"[^\n]", " ", m.group()), text, flags=re.S)
    text = re.sub(r"//[^\n]*", "", text)
    text = re.sub(r'"(?:\\.|[^"\\\n])*"', '""', text)
    return re.sub(r"^[ \t]*#[ \t]*include[^\n]*", "", text, flags=re.M)


def _cites_proof(lines, i):
    """The line itself or the comment block above it (at most two code lines up)
    cites a proofs/ file and a lemma."""
    block = [lines[i]]
    k = i - 1
    skipped = 0
    while k >= 0 and skipped <= 2 and lines[k].strip() and not lines[k].strip().startswith(("/*", "*", "//")):
        block.append(lines[k])
        k -= 1
        skipped += 1
    while k >= 0 and lines[k].strip().startswith(("/*", "*", "//")):
        block.append(lines[k])
        k -= 1
    text = " ".join(block)
    return bool(re.search(r"proofs/[\w.]+\.(?:md|g|v|py)", text)) and bool(LABEL.search(text))


def test_every_numeric_literal_is_named_or_cited():
    """Every numeric literal of src/ (C and C++) other than 0, 1, 2 and 3 (the
    vectors' indices and sizes) is a named constant of src/ffe_constants.h, or
    cites its proof file and lemma on its line or in the comment just above,
    or is in LITERAL_EXEMPT with its reason."""
    bad = []
    for dp, _, files in os.walk(os.path.join(ROOT, "src")):
        for f in sorted(files):
            path = os.path.join(dp, f)
            rel = os.path.relpath(path, ROOT)
            if rel == "src/ffe_constants.h":
                continue
            raw = open(path).read().splitlines()
            code = _strip_comments("\n".join(raw)).splitlines()
            exempt = dict(LITERAL_EXEMPT["*"], **LITERAL_EXEMPT.get(rel, {}))
            for i, line in enumerate(code):
                for m in NUMBER.finditer(line):
                    lit = m.group(1)
                    if re.fullmatch(r"\d+", lit) and int(lit) <= 3:
                        continue
                    try:
                        value = float.fromhex(lit) if "p" in lit.lower() else float(int(lit, 0)) \
                            if re.fullmatch(r"0[xX][0-9a-fA-F]+|\d+", lit) else float(lit)
                    except ValueError:
                        value = None
                    if value in (0.0, 1.0, 2.0) or lit in exempt or _cites_proof(raw, i):
                        continue
                    bad.append("%s:%d: %s" % (rel, i + 1, lit))
    assert not bad, "name these in src/ffe_constants.h or cite their proof:\n" + "\n".join(bad)


def test_cited_proofs_exist():
    cited = 0
    sources = [os.path.join(dp, f) for d in ("src", "include")
               for dp, _, files in os.walk(os.path.join(ROOT, d)) for f in files]
    for name in sources:
        if True:
            text = open(name).read()
            for path in re.findall(r"proofs/[\w.]+\.(?:md|py|g|v)\b", text):
                assert os.path.exists(os.path.join(ROOT, path)), (name, path)
                cited += 1
            # lemma labels: every "X-n" cited next to a proofs/ file exists in one
            for label in set(LABEL.findall(text)):
                found = any(label in open(os.path.join(ROOT, "proofs", p)).read()
                            for p in os.listdir(os.path.join(ROOT, "proofs")) if p.endswith(".md"))
                assert found, (name, label)
    assert cited >= 5


def test_every_constant_cites_its_proof_file():
    """Every named constant of src/ (thresholds, filters, stopping rules, error
    bounds) has, in the comment just above it or on its line, a proofs/ file
    that exists and a lemma of it; a constant added without one fails here."""
    checked = 0
    for name in sorted(os.listdir(os.path.join(ROOT, "src"))):
        if not name.endswith(".c"):
            continue
        lines = open(os.path.join(ROOT, "src", name)).read().splitlines()
        for i, line in enumerate(lines):
            m = re.match(r"\s*static const double (\w+)", line)
            if not m:
                continue
            # the line itself and the comment block above it (up to the previous blank line
            # or code line), skipping the other constants of a group declared together
            block = [line]
            k = i - 1
            while k >= 0 and lines[k].lstrip().startswith("static const double"):
                k -= 1
            while k >= 0 and lines[k].strip().startswith(("/*", "*")):
                block.append(lines[k])
                if lines[k].strip().startswith("/*"):
                    break
                k -= 1
            text = " ".join(block)
            files = re.findall(r"proofs/([\w.]+\.(?:md|py|g|v))\b", text)
            assert files, (name, m.group(1), "cites no proofs/ file")
            for f in files:
                assert os.path.exists(os.path.join(ROOT, "proofs", f)), (name, m.group(1), f)
            labels = LABEL.findall(text)
            assert labels, (name, m.group(1), "cites no lemma")
            checked += 1
    assert checked >= 20, checked
