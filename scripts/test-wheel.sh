#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The Python package as a user gets it (make test-wheel): build the sdist and
# the wheel from it (python -m build, isolated), install the wheel with its
# [test] extra into a fresh venv in a temporary directory, and run the
# property suite from outside the checkout against the installed package
# (FFE_TEST_INSTALLED=1: tests/python/conftest.py does not put python/ on the
# path and fails if ffe comes from the checkout).
#   scripts/test-wheel.sh [PYTHON...]   interpreters for the venvs (default python3)
#   FFE_WHEEL_IGNORE="..."               test files not run (default: the proof checks, which
#                                        need the checkout's proofs/ and Gappa/Coq, the
#                                        accuracy tables and the sanitizer self-test), and the
#                                        quadrature test (slow; the same code as test_properties)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
py=${PYTHON:-$root/.venv/bin/python}
pythons=("$@"); [ ${#pythons[@]} -gt 0 ] || pythons=(python3)
ignore=${FFE_WHEEL_IGNORE:-"test_proofs.py test_accuracy.py test_sanitizer_live.py"}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/ffe-wheel.XXXXXX")
trap 'rm -rf "$tmp"' EXIT

t0=$(date +%s)
"$py" -m build --outdir "$tmp/dist" "$root" > "$tmp/build.log" 2>&1 \
  || { tail -n 40 "$tmp/build.log"; echo "test-wheel: python -m build FAILED" >&2; exit 1; }
t1=$(date +%s)
whl=$(ls "$tmp"/dist/ffe-*.whl)
echo "test-wheel: built $(cd "$tmp/dist" && ls | tr "\n" " ")in $((t1 - t0)) s"
failed=()
for p in "${pythons[@]}"; do
  v=$("$p" -c 'import sys; print("%d.%d" % sys.version_info[:2])')
  # a wheel is built for one interpreter; another version needs its own
  w=$whl
  if [ "$v" != "$("$py" -c 'import sys; print("%d.%d" % sys.version_info[:2])')" ]; then
    "$p" -m pip wheel -q --no-deps -w "$tmp/dist-$v" "$(ls "$tmp"/dist/ffe-*.tar.gz)" > "$tmp/build-$v.log" 2>&1 \
      || { tail -n 40 "$tmp/build-$v.log"; echo "test-wheel: wheel for Python $v FAILED" >&2; exit 1; }
    w=$(ls "$tmp/dist-$v"/ffe-*.whl)
  fi
  "$p" -m venv "$tmp/venv-$v"
  "$tmp/venv-$v/bin/python" -m pip install -q --disable-pip-version-check -c "$root/requirements.txt" \
      "$w[test,report,dask]" mypy > "$tmp/install-$v.log" 2>&1 \
    || { tail -n 40 "$tmp/install-$v.log"; echo "test-wheel: installing the wheel into Python $v FAILED" >&2; exit 1; }
  t2=$(date +%s)
  echo "test-wheel: Python $v: installed $(basename "$w") ($(du -sh "$tmp/venv-$v/lib/"python*/site-packages/ffe | cut -f1) in site-packages/ffe)"
  args=(); for t in $ignore; do args+=("--ignore=$root/tests/python/$t"); done
  (cd "$tmp" && FFE_TEST_INSTALLED=1 "$tmp/venv-$v/bin/python" -m pytest -q -p no:cacheprovider \
      "${args[@]}" -k "not test_solid_angle_quadrature" "$root/tests/python") || failed+=("$v")
  echo "test-wheel: Python $v: tests in $(( $(date +%s) - t2 )) s"
done
[ ${#failed[@]} -eq 0 ] || { echo "test-wheel: FAILED on Python ${failed[*]}" >&2; exit 1; }
