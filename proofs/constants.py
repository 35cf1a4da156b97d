# SPDX-License-Identifier: MIT
"""The proved constants as the code ships them: a parser of src/ffe_constants.h
(and of the entries of include/ffe_exact.h in the same format), the single
source of every error bound, filter, threshold, iteration cap and precision of
src/. proofs/check.py reads its values from here and fills the ${NAME} fields
of the Gappa templates proofs/*.g with them; tests/python/test_proofs.py
checks the format and that src/ uses the names.

Format, one line per constant:

    #define FFE_NAME VALUE /* proofs/FILE LEMMA: one-line statement of what was proved */

VALUE: a hex float literal (0x1.4p-51) or a decimal integer (80).
"""
import os
import re
from dataclasses import dataclass
from fractions import Fraction

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# the headers that hold constants, relative to the checkout (the first is the home of the
# internal ones; the public header holds the few that the API documents)
HEADERS = ("src/ffe_constants.h", "include/ffe_exact.h")
LABEL = r"(?:S|W|EFT|B|X|CR|C|SA)-\d+[a-z]?"
ENTRY = re.compile(r"^#define (FFE_\w+) (\S+) /\* (proofs/[\w.]+) (%s): (.*?) \*/$" % LABEL, re.M)


@dataclass(frozen=True)
class Constant:
    name: str
    text: str        # the literal as written (substituted into the Gappa templates)
    value: object    # Fraction (exact value of the binary64 literal) or int
    proof: str       # proofs/FILE
    lemma: str
    statement: str
    header: str      # the file it was read from (relative to the checkout)


def parse_value(text):
    if re.fullmatch(r"\d+", text):
        return int(text)
    if re.fullmatch(r"[+-]?0x[0-9a-fA-F]+(\.[0-9a-fA-F]*)?p[+-]?\d+", text):
        return Fraction(*float.fromhex(text).as_integer_ratio())
    raise ValueError("not a hex float or decimal integer literal: %r" % text)


def parse(text, header):
    out = {}
    for m in ENTRY.finditer(text):
        name, literal, proof, lemma, statement = m.groups()
        if name in out:
            raise ValueError("%s defined twice in %s" % (name, header))
        out[name] = Constant(name, literal, parse_value(literal), proof, lemma,
                             " ".join(statement.split()), header)
    return out


def load(overrides=None, root=ROOT):
    """{name: Constant} from HEADERS under root; overrides maps a header's
    relative path to another file to read instead (the self-test's mutated
    copy of the shipped header)."""
    overrides = overrides or {}
    out = {}
    for rel in HEADERS:
        path = overrides.get(rel, os.path.join(root, rel))
        with open(path) as f:
            found = parse(f.read(), rel)
        clash = set(found) & set(out)
        if clash:
            raise ValueError("defined in two headers: %s" % sorted(clash))
        out.update(found)
    return out


def substitute(template, constants):
    """Fill the ${FFE_NAME} fields of a Gappa template with the shipped literals."""
    def one(m):
        if m.group(1) not in constants:
            raise KeyError("%s: no such constant in %s" % (m.group(1), " or ".join(HEADERS)))
        return constants[m.group(1)].text
    return re.sub(r"\$\{(FFE_\w+)\}", one, template)


if __name__ == "__main__":
    for c in load().values():
        print("%-32s %-22s %-22s %-7s %s" % (c.name, c.text, c.proof, c.lemma, c.statement))
