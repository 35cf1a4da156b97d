# SPDX-License-Identifier: MIT
"""ffe.front_facing_many over Dask chunks: the same batch, split into blocks
of rows that Dask schedules on threads, processes or a cluster
(`dask.array.map_blocks`); each block is one C call. The results equal the
in-process batch bit for bit (tests/python/test_dask.py checks it on a
dask.distributed LocalCluster).

    pip install 'ffe[dask]'
    python examples/dask_batch.py [N] [CHUNK]

front_facing_dask() returns an (n, 14) float64 Dask array, one row per
ellipse: status, kind (as floats: small exact integers), tan_major,
tan_minor, solid_angle, dir (3), major (3), minor (3); unpack() turns a
computed result into named numpy columns like ffe.ConeArrays.
"""
import sys

import numpy as np

import ffe

COLUMNS = {"status": 0, "kind": 1, "tan_major": 2, "tan_minor": 3, "solid_angle": 4,
           "dir": slice(5, 8), "major": slice(8, 11), "minor": slice(11, 14)}
NCOL = 14


def _block(centers, axes_x, axes_y, len_x, len_y, **kwargs):
    """One block: (c, 3), (c, 3), (c, 3), (c, 1), (c, 1) -> (c, 14)."""
    r = ffe.front_facing_many(centers, axes_x, axes_y, len_x[:, 0], len_y[:, 0], **kwargs)
    out = np.empty((centers.shape[0], NCOL))
    out[:, 0] = r.status
    out[:, 1] = r.kind
    for name in ("tan_major", "tan_minor", "solid_angle", "dir", "major", "minor"):
        col = getattr(r, name)
        out[:, COLUMNS[name]] = np.nan if col is None else col
    return out


def front_facing_dask(centers, axes_x, axes_y, len_x, len_y, chunk=100_000, **kwargs):
    """The robust path over Dask arrays (or numpy arrays, chunked here into
    blocks of `chunk` rows). kwargs: those of ffe.front_facing_many (want,
    min_solid_angle, threads per block, errors; errors="mark" keeps one bad
    element from failing its whole block)."""
    import dask.array as da

    def rows(a, width):
        a = da.asarray(a)
        a = a.reshape((a.shape[0], width)) if a.ndim == 1 else a
        return a.rechunk({0: chunk, 1: width})

    arrays = [rows(centers, 3), rows(axes_x, 3), rows(axes_y, 3), rows(len_x, 1), rows(len_y, 1)]
    # the same row blocks for all inputs (map_blocks pairs blocks by index)
    arrays = [a.rechunk({0: arrays[0].chunks[0]}) for a in arrays]
    return da.map_blocks(_block, *arrays, dtype=np.float64, chunks=(arrays[0].chunks[0], (NCOL,)), **kwargs)


def unpack(result):
    """A computed (n, 14) result -> dict of numpy arrays (status and kind as
    integers; the float fields as in ffe.ConeArrays)."""
    out = {name: result[:, col] for name, col in COLUMNS.items()}
    out["status"] = out["status"].astype(np.intc)
    out["kind"] = out["kind"].astype(np.intc)
    return out


def main(n=1_000_000, chunk=100_000):
    import dask

    rng = np.random.default_rng(2017)
    centers = rng.uniform(-5, 5, (n, 3))
    axes_x = np.tile([1.0, 0.0, 0.0], (n, 1))
    axes_y = np.tile([0.0, 1.0, 0.0], (n, 1))
    len_x = rng.uniform(0.1, 3.0, n)
    len_y = len_x * rng.uniform(0.05, 1.0, n)
    result = front_facing_dask(centers, axes_x, axes_y, len_x, len_y, chunk=chunk, errors="mark")
    with dask.config.set(scheduler="threads"):
        cols = unpack(result.compute())
    ok = cols["status"] == 0
    print("%d ellipses in %d blocks: %d ok, total solid angle %.6f sr"
          % (n, result.numblocks[0], ok.sum(), cols["solid_angle"][ok].sum()))


if __name__ == "__main__":
    main(*(int(a) for a in sys.argv[1:3]))
