# SPDX-License-Identifier: MIT
"""Under `make sanitize-python` (FFE_SANITIZED=1): the sanitizers are really
active in the extension under test, so the suite run there can fail. A
deliberately wrong call (n larger than the arrays) must be reported by
AddressSanitizer in a child process. Skipped in the plain run."""
import os
import subprocess
import sys

import pytest

CHILD = r"""
import numpy as np
import ffe
from ffe import ffi, lib
c = np.zeros((4, 3)); c[:, 2] = 2.0
ax = np.tile([1.0, 0, 0], (4, 1)); ay = np.tile([0, 1.0, 0], (4, 1)); l = np.ones(4)
out = np.zeros(4, dtype=ffe._CONE_DTYPE); st = np.zeros(4, dtype=np.intc)
p = lambda a: ffi.cast("const double *", ffi.from_buffer(a))
lib.ffe_front_facing_batch(5, p(c), p(ax), p(ay), p(l), p(l), ffi.NULL,
                           ffi.cast("ffe_cone *", ffi.from_buffer(out)),
                           ffi.cast("ffe_status *", ffi.from_buffer(st)))
"""


@pytest.mark.skipif(os.environ.get("FFE_SANITIZED") != "1", reason="only under make sanitize-python")
def test_address_sanitizer_catches_an_overflow():
    import ffe
    assert "asan-python" in ffe.__file__
    env = dict(os.environ, PYTHONPATH=os.environ["FFE_PYTHONPATH"])
    r = subprocess.run([sys.executable, "-c", CHILD], capture_output=True, text=True, env=env)
    assert r.returncode != 0
    assert "AddressSanitizer: heap-buffer-overflow" in r.stderr, r.stderr[-2000:]
