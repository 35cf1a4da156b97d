# SPDX-License-Identifier: MIT
"""front_facing_many from Dask (examples/dask_batch.py): on a local
dask.distributed cluster (two workers, in process), the results equal the
in-process batch bit for bit, valid and bad elements alike."""
import importlib.util
import math
import os

import numpy as np
import pytest

import ffe
from ffe.testing import GENERATORS, sample

pytest.importorskip("dask.array")
distributed = pytest.importorskip("dask.distributed")

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def _example():
    spec = importlib.util.spec_from_file_location("dask_batch", os.path.join(ROOT, "examples", "dask_batch.py"))
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _inputs():
    cases = [c for name in GENERATORS for c in sample(name, 150, seed=18)]
    # a few bad elements (errors="mark": their status, NaN fields)
    cases[7] = ((math.nan, 0.0, 1.0),) + cases[7][1:]
    cases[500] = cases[500][:3] + (-1.0, cases[500][4])
    cols = list(zip(*cases))
    return [np.array(c, dtype=np.float64) for c in cols]


def _bits(a):
    return np.ascontiguousarray(a, dtype=np.float64).view(np.uint64)


@pytest.mark.parametrize("kwargs", [dict(errors="mark"), dict(errors="mark", want=["solid_angle"], threads=2)])
def test_distributed_equals_in_process_bit_for_bit(kwargs):
    ex = _example()
    centers, axes_x, axes_y, len_x, len_y = _inputs()
    n = len(len_x)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=False,
                                  dashboard_address=None) as cluster, distributed.Client(cluster) as client:
        lazy = ex.front_facing_dask(centers, axes_x, axes_y, len_x, len_y, chunk=97, **kwargs)
        assert lazy.numblocks[0] == -(-n // 97)
        got = ex.unpack(client.compute(lazy).result())
    want = ffe.front_facing_many(centers, axes_x, axes_y, len_x, len_y, **kwargs)
    assert np.array_equal(got["status"], want.status) and np.array_equal(got["kind"], want.kind)
    assert (want.status != 0).sum() == 2
    for name in ("tan_major", "tan_minor", "solid_angle", "dir", "major", "minor"):
        w = getattr(want, name)
        if w is None:
            assert np.isnan(got[name]).all()
        else:
            assert np.array_equal(_bits(got[name]), _bits(w)), name
