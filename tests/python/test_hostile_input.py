# SPDX-License-Identifier: MIT
"""Hostile and unusual arguments to the Python API (issue 16 item 4, issue 18
item 5): real numbers only (int, float, numpy reals; no str, bytes, bool,
complex, mapping or set), exact shapes, overflow as ValueError naming the
field; the batch in chunks (Ctrl-C), out=, and its memory per element."""
import fractions
import math
import os
import re
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import ffe

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
EX, EY = (1.0, 0.0, 0.0), (0.0, 1.0, 0.0)
CASE = ((0.3, 0.2, 2.0), EX, EY, 1.0, 0.5)


def _with(i, value):
    args = list(CASE)
    args[i] = value
    return args


FIELDS = ("center", "axis_x", "axis_y", "len_x", "len_y")


@pytest.mark.parametrize("i", range(3))
@pytest.mark.parametrize("bad", ["123", b"123", "0x1p+1", {0: 0.3, 1: 0.2, 2: 2.0}, {0.3, 0.2, 2.0},
                                 np.zeros((3, 1)), np.zeros((1, 3)), np.zeros(4), [[0.3], [0.2], [2.0]],
                                 ["0.3", 0.2, 2.0], [0.3, 0.2, True], [0.3, 0.2, 1j],
                                 [0.3, 0.2, 10 ** 400], np.array(["1", "2", "3"]),
                                 (t for t in (0.3, 0.2, 2.0)), None])
def test_vectors_are_three_real_numbers(i, bad):
    with pytest.raises(ValueError, match="^%s" % FIELDS[i]):
        ffe.front_facing(*_with(i, bad))


@pytest.mark.parametrize("i", (3, 4))
@pytest.mark.parametrize("bad", ["1", b"1", "0x1p-1", True, np.bool_(True), 1j, np.complex128(1),
                                 np.array([1.0]), np.array([[1.0]]), [1.0], {1.0}, {1: 1},
                                 10 ** 400, -10 ** 400, fractions.Fraction(10 ** 400), None])
def test_lengths_are_real_numbers(i, bad):
    with pytest.raises(ValueError, match="^%s: " % FIELDS[i]):
        ffe.front_facing(*_with(i, bad))


def test_overflow_is_a_value_error_naming_the_field():
    with pytest.raises(ValueError, match="^len_x: .*too large for float64"):
        ffe.front_facing(*_with(3, 10 ** 400))
    with pytest.raises(ValueError, match=r"^center\[2\]: .*too large"):
        ffe.solid_angle(*_with(0, (0, 0, 10 ** 400)))
    with pytest.raises(ValueError, match="^tan_major: "):
        ffe.cone_solid_angle(10 ** 400, 1)
    for f in (ffe.solid_angle, ffe.solid_angle_bounds, ffe.front_facing_bounded):
        with pytest.raises(ValueError, match="^len_y: "):
            f(*_with(4, "0.5"))
    with pytest.raises(ValueError, match="^b: "):
        ffe.front_facing_conjugate((0, 0, 2), (1, 0, 0), "010")


def test_real_numbers_of_every_kind_give_the_same_result():
    ref = ffe.front_facing(*CASE)
    for center in ([0.3, 0.2, 2], np.array([0.3, 0.2, 2.0]), np.array([0.3, 0.2, 2], np.float64),
                   (np.float64(0.3), 0.2, np.int64(2)), (fractions.Fraction(3, 10), 0.2, 2)):
        for lx in (1, 1.0, np.int32(1), np.float32(1), np.array(1.0), fractions.Fraction(1)):
            assert ffe.front_facing(center, EX, EY, lx, np.float64(0.5)) == ref


def test_want_and_method_are_checked():
    with pytest.raises(ValueError, match="^want: "):
        ffe.front_facing(*CASE, want=[["dir"]])  # unhashable: TypeError before
    with pytest.raises(ValueError, match="^want: "):
        ffe.front_facing(*CASE, want=b"dir")
    with pytest.raises(ValueError, match="^method: "):
        ffe.front_facing(*CASE, method=np.array(["robust"]))


@pytest.mark.parametrize("d", [math.inf, -math.inf, math.nan, -1.0, 0.0, "2", None, 1j, 10 ** 400,
                               np.array([2.0])])
def test_ellipse_distance_is_validated(d):
    c = ffe.front_facing(*CASE)
    with pytest.raises(ValueError, match="^distance: "):
        c.ellipse(distance=d)
    center, a, b = c.ellipse(distance=np.float32(2))
    assert all(map(math.isfinite, center + a + b))


# ---------------------------------------------------------------- batch

def _arrays(n, seed=0):
    rng = np.random.default_rng(seed)
    c = rng.normal(size=(n, 3))
    c[:, 2] += 3.0
    vx = np.tile(EX, (n, 1))
    vy = np.tile(EY, (n, 1))
    return c, vx, vy, rng.uniform(0.5, 1.0, n), rng.uniform(0.1, 0.5, n)


BATCH = ("centers", "axes_x", "axes_y", "len_x", "len_y")


@pytest.mark.parametrize("i", range(5))
def test_many_rejects_complex_strings_bool_and_overflow(i):
    arrays = list(_arrays(4))
    for bad in (arrays[i].astype(complex), arrays[i].astype(str), arrays[i] > 0,
                arrays[i].tolist() and "1.5", {0: 1}, set(), b"\x00" * 8):
        args = list(arrays)
        args[i] = bad
        with pytest.raises(ValueError, match="^%s: " % BATCH[i]):
            ffe.front_facing_many(*args)
    huge = arrays[i].tolist()
    if i < 3:
        huge[2][1] = 10 ** 400
    else:
        huge[2] = 10 ** 400
    args = list(arrays)
    args[i] = huge
    with pytest.raises(ValueError, match="^%s.*too large for float64" % BATCH[i]):
        ffe.front_facing_many(*args)


def test_many_rejects_wrong_shapes_and_threads():
    c, vx, vy, lx, ly = _arrays(4)
    with pytest.raises(ValueError, match=r"^len_x: must have shape \(n,\) or \(\)"):
        ffe.front_facing_many(c, vx, vy, lx[:, None], ly)
    with pytest.raises(ValueError, match=r"^axes_x: must have shape \(n, 3\) or \(3,\)"):
        ffe.front_facing_many(c, vx[:, :, None], vy, lx, ly)
    for t in (2 ** 40, 2 ** 31, -1, 0, 1.0, True, "2"):
        with pytest.raises(ValueError, match="^threads: "):
            ffe.front_facing_many(c, vx, vy, lx, ly, threads=t)
    with pytest.raises(ValueError, match="^min_solid_angle: "):
        ffe.front_facing_many(c, vx, vy, lx, ly, min_solid_angle="0")


def _same(a, b):
    if a is None or b is None:
        return a is b
    return np.array_equal(np.asarray(a).view(np.uint64), np.asarray(b).view(np.uint64))


FIELDS_OUT = ("status", "kind", "dir", "major", "minor", "tan_major", "tan_minor", "solid_angle")


@pytest.mark.parametrize("threads", [1, 3])
def test_many_in_chunks_equals_one_call(monkeypatch, threads):
    """Small chunks (7 elements per thread) against the single calls, with bad
    and culled elements in several chunks; the first bad element is named with
    its global index and the count is over all chunks."""
    n = 100
    c, vx, vy, lx, ly = _arrays(n, seed=3)
    ly[[5, 40, 77]] = -1.0
    vx[60] *= 1.1
    ref = ffe.front_facing_many(c, vx, vy, lx, ly, errors="mark")
    monkeypatch.setattr(ffe, "_CHUNK", 7)
    for want in ("all", "solid_angle", ["dir", "tangents"]):
        whole = ffe.front_facing_many(c, vx, vy, lx, ly, errors="mark", want=want)
        got = ffe.front_facing_many(c, vx, vy, lx, ly, errors="mark", want=want, threads=threads)
        for f in FIELDS_OUT:
            assert _same(getattr(got, f), getattr(whole, f)), f
        for i in range(n):
            if i in (5, 40, 60, 77):
                assert not got.ok[i] and got.kind[i] == -1
                continue
            one = ffe.front_facing(c[i], vx[i], vy[i], lx[i], ly[i], want=want)
            assert ffe.KINDS[got.kind[i]] == one.kind
            assert _same(got.solid_angle[i] if one.solid_angle is not None else None, one.solid_angle)
    with pytest.raises(ValueError, match=r"^len_y\[5\]: a half-length is negative \(4 bad elements"):
        ffe.front_facing_many(c, vx, vy, lx, ly, threads=threads)
    culled = ffe.front_facing_many(c, vx, vy, lx, ly, errors="mark",
                                   min_solid_angle=float(np.nanmedian(ref.solid_angle)))
    assert 20 < culled.culled.sum() < 80 and (culled.kind[~culled.ok] == -1).all()
    assert np.isnan(culled.solid_angle[~culled.ok]).all()


def test_many_accepts_int_float32_and_strided_inputs():
    c, vx, vy, lx, ly = _arrays(50, seed=4)
    ref = ffe.front_facing_many(c.astype(np.float32).astype(float), vx, vy, lx, ly)
    big = np.zeros((50, 6))
    big[:, ::2] = c.astype(np.float32)
    got = ffe.front_facing_many(big[:, ::2], vx.astype(np.int8), vy.astype(np.int64), lx, ly.tolist())
    for f in FIELDS_OUT:
        assert _same(getattr(got, f), getattr(ref, f)), f


def test_out_reuses_the_arrays_and_gives_identical_results():
    c, vx, vy, lx, ly = _arrays(64, seed=5)
    ly[3] = -1
    for want in ("all", "solid_angle", ["axes"]):
        ref = ffe.front_facing_many(c, vx, vy, lx, ly, want=want, errors="mark")
        out = ffe.ConeArrays.empty(64, want)
        for f in FIELDS_OUT:
            a = getattr(out, f)
            if a is not None:
                a.fill(7)  # stale values must all be overwritten
        got = ffe.front_facing_many(c, vx, vy, lx, ly, want=want, errors="mark", out=out)
        for f in FIELDS_OUT:
            assert _same(getattr(got, f), getattr(ref, f)), (want, f)
            if getattr(got, f) is not None:
                assert getattr(got, f) is getattr(out, f)
        # and again into the same arrays, from other inputs
        again = ffe.front_facing_many(c[::-1], vx, vy, lx, ly, want=want, errors="mark", out=got)
        ref2 = ffe.front_facing_many(c[::-1], vx, vy, lx, ly, want=want, errors="mark")
        for f in FIELDS_OUT:
            assert _same(getattr(again, f), getattr(ref2, f)), (want, f)


def test_out_is_checked():
    c, vx, vy, lx, ly = _arrays(8)
    with pytest.raises(ValueError, match="^out: "):
        ffe.front_facing_many(c, vx, vy, lx, ly, out={"status": np.empty(8)})
    with pytest.raises(ValueError, match=r"^out: status must be a writable int64 array of shape \(8,\)"):
        ffe.front_facing_many(c, vx, vy, lx, ly, want="solid_angle", out=ffe.ConeArrays.empty(7, "solid_angle"))
    with pytest.raises(ValueError, match="^out: dir must be"):
        ffe.front_facing_many(c, vx, vy, lx, ly, out=ffe.ConeArrays.empty(8, "solid_angle"))
    o = ffe.ConeArrays.empty(8)
    o.tan_major.flags.writeable = False
    with pytest.raises(ValueError, match="^out: tan_major must be a writable"):
        ffe.front_facing_many(c, vx, vy, lx, ly, out=o)
    o = ffe.ConeArrays.empty(8)
    o2 = ffe.ConeArrays(**dict(o.__dict__, tan_major=lx))
    with pytest.raises(ValueError, match="^out: tan_major overlaps the input len_x"):
        ffe.front_facing_many(c, vx, vy, lx, ly, out=o2)
    with pytest.raises(ValueError, match="^n: "):
        ffe.ConeArrays.empty(-1)


def test_version_is_the_headers_version():
    """ffe.__version__ is the library's, whose one source is FFE_VERSION_* in
    include/ffe.h (the Makefile's VERSION is derived from it)."""
    h = open(os.path.join(ROOT, "include", "ffe.h")).read()
    parts = [re.search(r"^#define FFE_VERSION_%s (\d+)" % k, h, re.M).group(1)
             for k in ("MAJOR", "MINOR", "PATCH")]
    assert ffe.__version__ == ".".join(parts)


def _run(code):
    env = dict(os.environ, PYTHONPATH=os.environ.get("FFE_PYTHONPATH") or os.path.join(ROOT, "python"))
    r = subprocess.run([sys.executable, "-c", textwrap.dedent(code)], capture_output=True, text=True,
                       env=env, timeout=300)
    assert r.returncode == 0, r.stderr
    return r.stdout


def test_ctrl_c_interrupts_a_long_batch_quickly():
    """SIGINT 0.3 s into a batch of about 60 C calls: KeyboardInterrupt within
    four calls' time (at least 0.2 s) of the signal's sending, the call's time
    measured in the same process, so that a loaded machine slows the bound
    with the batch (measured 0.01 s unloaded; the one-call batch waited for
    the end, 0.9 s). The signal comes from another process, which reads the
    same monotonic clock, so no Python thread of this one has to be scheduled
    to send it; a run whose signal was sent only after the batch had finished
    (the sender descheduled) proves nothing either way and is repeated, up to
    three times, and three such runs fail the test. The script sets Python's
    default SIGINT handler itself: under a background job (SIGINT ignored, as
    a CI run started with & has it) Python installs none, and the batch ran to
    its end ("finished 5.119", "finished 4.1569" in two such runs)."""
    out = _run("""
        import os, signal, subprocess, sys, tempfile, time
        import numpy as np, ffe
        # Python installs KeyboardInterrupt only where SIGINT was not ignored at
        # its start, and a shell's background job starts with SIGINT ignored
        signal.signal(signal.SIGINT, signal.default_int_handler)
        clock = lambda: time.clock_gettime(time.CLOCK_MONOTONIC)
        n = 2_000_000
        rng = np.random.default_rng(1)
        c = rng.normal(size=(n, 3)); c[:, 2] += 5
        vx = np.zeros((n, 3)); vx[:, 0] = 1
        vy = np.zeros((n, 3)); vy[:, 1] = 1
        lx = np.ones(n); ly = np.full(n, 0.5)
        m = ffe._CHUNK  # one C call's elements (threads=1)
        calls = []
        for _ in range(3):
            t = clock()
            ffe.front_facing_many(c[:m], vx[:m], vy[:m], lx[:m], ly[:m])
            calls.append(clock() - t)
        call = sorted(calls)[1]
        stamp = os.path.join(tempfile.mkdtemp(), "sent")
        send = ("import os, signal, time; time.sleep(0.3); "
                "open(%r, 'w').write(repr(time.clock_gettime(time.CLOCK_MONOTONIC))); os.kill(%d, signal.SIGINT)"
                % (stamp, os.getpid()))
        result = "inconclusive 0"
        for attempt in range(3):
            sender = subprocess.Popen([sys.executable, "-c", send])
            interrupted = False
            try:
                ffe.front_facing_many(c, vx, vy, lx, ly)
                end = clock()
            except KeyboardInterrupt:
                end, interrupted = clock(), True
            while True:  # the sender's exit; a signal sent after the batch lands here
                try:
                    sender.wait()
                    time.sleep(0.05)
                    break
                except KeyboardInterrupt:
                    pass
            sent = float(open(stamp).read())
            if interrupted:
                result = "latency %.4f" % (end - sent)
                break
            if sent < end:  # sent during the batch, and the batch ran on to its end
                result = "finished %.4f" % (end - sent)
                break
        print("%s call %.4f" % (result, call))
        """)
    word, value, _, call = out.split()
    assert word == "latency", out  # finished: the interrupt was ignored; inconclusive: never tested
    assert float(value) < max(0.2, 4 * float(call)), out


MEMORY = """
    import resource, sys
    import numpy as np, ffe
    n = 1_000_000
    rng = np.random.default_rng(1)
    c = rng.normal(size=(n, 3)); c[:, 2] += 5
    vx = np.zeros((n, 3)); vx[:, 0] = 1
    vy = np.zeros((n, 3)); vy[:, 1] = 1
    lx = np.ones(n); ly = np.full(n, 0.5)
    ffe.front_facing_many(c[:10], vx[:10], vy[:10], lx[:10], ly[:10])
    before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    r = ffe.front_facing_many(c, vx, vy, lx, ly, want=%r)
    after = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    print((after - before) * 1024 / n)
    """


@pytest.mark.skipif(os.environ.get("FFE_SANITIZED") == "1",
                    reason="memory figures are not meaningful under AddressSanitizer (shadow memory, quarantine)")
@pytest.mark.parametrize("want, limit", [("all", 120), ("solid_angle", 40)])
def test_memory_per_element(want, limit):
    """Peak RSS growth per element of a 1e6 batch: the results only (112 bytes
    for want='all': 9 + 3 doubles and two int64; 24 for the solid angle alone),
    no copy of float64 inputs and no full-size array of C structs (the one-call
    batch grew by 125 bytes per element whatever was wanted)."""
    per_element = float(_run(MEMORY % want))
    assert per_element < limit, per_element


def test_masked_arrays_and_overflowing_ellipses():
    c, vx, vy, lx, ly = _arrays(4)
    m = np.ma.masked_array(lx, mask=[False, True, False, False])
    with pytest.raises(ValueError, match="^len_x: masked"):
        ffe.front_facing_many(c, vx, vy, m, ly)
    full = ffe.front_facing_many(c, vx, vy, np.ma.masked_array(lx, mask=False), ly)
    assert _same(full.solid_angle, ffe.front_facing_many(c, vx, vy, lx, ly).solid_angle)
    cone = ffe.front_facing((0, 0, 1e-300), EX, EY, 1.0, 0.5)
    with pytest.raises(ValueError, match="^distance: .*overflow"):
        cone.ellipse(distance=1e300)


from hypothesis import given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402
from hypothesis.extra import numpy as hnp  # noqa: E402

hostile = st.recursive(
    st.one_of(st.none(), st.booleans(), st.integers(), st.integers(10 ** 300, 10 ** 400), st.floats(),
              st.complex_numbers(), st.text(max_size=4), st.binary(max_size=4), st.fractions(),
              st.just(np.float32(1.5)), st.just(np.bool_(True)), st.just(np.int64(2)),
              hnp.arrays(st.sampled_from([np.float64, np.int32, np.complex128, np.bool_, "U2", object]),
                         hnp.array_shapes(min_dims=0, max_dims=2, max_side=4),
                         )),
    lambda ch: st.one_of(st.lists(ch, max_size=4), st.tuples(ch, ch, ch), st.sets(st.integers(), max_size=3),
                         st.dictionaries(st.integers(0, 3), ch, max_size=3)),
    max_leaves=6)


@settings(max_examples=max(200, settings.default.max_examples * 5))
@given(st.integers(0, 4), hostile, st.sampled_from(["front_facing", "solid_angle", "bounded", "many"]))
def test_fuzz_any_argument_gives_a_result_or_a_value_error(i, value, entry):
    """Whatever object is passed as one argument: a result, or a ValueError
    whose message starts with that argument's name (never TypeError,
    OverflowError or a numpy warning turned into garbage)."""
    import warnings
    if entry == "many":
        args = list(_arrays(3))
        args[i] = value
        names, call = BATCH, ffe.front_facing_many
    else:
        args = _with(i, value)
        names = FIELDS
        call = {"front_facing": ffe.front_facing, "solid_angle": ffe.solid_angle,
                "bounded": ffe.front_facing_bounded}[entry]
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # e.g. ComplexWarning: a silent loss of the imaginary part
        try:
            call(*args)
        except ValueError as exc:
            # orthogonality is a property of the pair: a valid unit vector
            # given as axis_x can collide with axis_y, and the check names
            # axis_y (the thorough profile: axis_x = (0, 1, 0) = axis_y)
            pair = i in (1, 2) and "not orthogonal" in str(exc)
            # so is a length mismatch between arrays (the thorough profile:
            # centers [(0, 0, 0)] against 3-element arrays names axes_x)
            lengths = entry == "many" and "the arrays before it" in str(exc)
            allowed = tuple(names) if lengths else (names[1], names[2]) if pair else (names[i],)
            assert str(exc).startswith(allowed), (names[i], str(exc))


def test_a_bool_inside_a_list_of_vectors_is_refused():
    """numpy reads [(False, False, 0)] as integers; the batch refuses it as a
    single call refuses a bool (the thorough profile)."""
    with pytest.raises(ValueError, match="^centers: .*bool"):
        ffe.front_facing_many([(False, False, 0)], [(1.0, 0, 0)], [(0, 1.0, 0)], [1.0], [0.5])
    with pytest.raises(ValueError, match="^len_y: .*bool"):
        ffe.front_facing_many([(0.1, 0.2, 2.0)], [(1.0, 0, 0)], [(0, 1.0, 0)], [1.0], [True])
