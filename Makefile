# SPDX-License-Identifier: MIT
# ffe: build, test, install. `make help` lists the targets.
PREFIX ?= /usr/local
DESTDIR ?=
LIBDIR ?= $(PREFIX)/lib
INCLUDEDIR ?= $(PREFIX)/include
CC ?= cc
PYTHON ?= .venv/bin/python
# the version's one source is include/ffe.h (FFE_VERSION_MAJOR/MINOR/PATCH)
VERSION := $(shell sed -n 's/^\#define FFE_VERSION_\(MAJOR\|MINOR\|PATCH\) \([0-9][0-9]*\).*/\2/p' include/ffe.h | paste -sd. -)
SOVERSION := 0

# The exact path (libffe_exact, ffe.exact: CGAL, GMP, MPFR) is optional:
# EXACT=auto (default) builds it when its headers are there and otherwise says
# what is missing and skips it; EXACT=1 requires it (installing the packages
# as root); EXACT=0 skips it. The targets that use it imply EXACT=1.
EXACT ?= auto
ifneq ($(filter test check test-c test-python test-thorough sanitize sanitize-python stress bench bench-quick \
                fuzz-exact test-cmake,$(MAKECMDGOALS)),)
EXACT := 1
endif
ifeq ($(EXACT),auto)
EXACT := $(shell bash scripts/setup-exact.sh --check >&2 && echo 1 || echo 0)
endif
EXACT_LIB := $(if $(filter 1,$(EXACT)),build/libffe_exact.so build/libffe_exact.a build/ffe_exact.pc)
EXACT_PY := $(if $(filter 1,$(EXACT)),python/ffe/.built-exact)
# only the ffe_* symbols are exported from the shared libraries
FFE_SO_LDFLAGS := -Wl,--version-script=ffe.map

# -ffp-contract=off: only the explicit fma() calls may fuse (the error-free
# transformations and the error bounds in proofs/ assume it). No -ffast-math.
CFLAGS ?= -O2 -g
FFE_CFLAGS := -std=c99 -Wall -Wextra -Wpedantic -ffp-contract=off -fvisibility=hidden -Iinclude
SRC := src/ffe.c src/secular.c src/solid_angle.c src/seed.c src/bounds.c src/batch.c src/batch_simd.c src/certify.c src/tolerance.c src/sample.c src/cr_stage.c src/cr_stage_fma.c
OBJ := $(SRC:src/%.c=build/obj/%.o)
PIC_OBJ := $(SRC:src/%.c=build/pic/%.o)

.PHONY: .deps-exact all lib python setup demo proofs test test-c test-python test-example test-thorough bench-room \
        accuracy bench bench-batch bench-cr bench-cr-count bench-cr-stages bench-quick instr-tol bench-sampling report stress coverage sanitize sanitize-python tsan fuzz fuzz-exact fuzz-regressions install uninstall clean help

all: lib python

# Debian packages (only if missing) and .venv from the pinned requirements.
setup: .venv/.requirements-installed
.venv/.requirements-installed: requirements.txt scripts/setup.sh
	bash scripts/setup.sh

# The main job on the bundled default scene.
demo: setup python
	PYTHONPATH=python $(PYTHON) -m ffe solve examples/scene.json

help:
	@echo "make            build build/libffe.a, build/libffe.so and the Python extension"
	@echo "make demo       set up (packages, .venv) and solve examples/scene.json"
	@echo "make test       set up, then the C tests, the installed-library example, the proof checks and the pytest suite"
	@echo "make test-thorough  the pytest suite with the Hypothesis 'thorough' profile"
	@echo "make accuracy   measure the worst error per input family (writes build/accuracy.md)"
	@echo "make proofs     run the machine checks of proofs/"
	@echo "make stress     the stress driver (STRESS_N inputs), its worst cases against the oracle, and test-thorough"
	@echo "make report     the degenerate-case report (sweeps) in build/report"
	@echo "make bench      the benchmark: build/bench/results.md, results.json, pareto.png (about 4 min)"
	@echo "make bench-cr   the correctly rounded path: fraction of inputs per stage and time against the robust call (about a minute)"
	@echo "make bench-cr-count  callgrind instruction counts of the robust call and of stages (a) and (b) (a few minutes)"
	@echo "make bench-cr-stages the inputs that reach the exact stage, of 10^6 per scene (about two minutes)"
	@echo "make install    install headers, libraries and ffe.pc (PREFIX, DESTDIR)"
	@echo "make clean      remove build/ and the Python extension"

lib: build/libffe.a build/libffe.so build/ffe.pc $(EXACT_LIB)

# The exact path (C++17 on CGAL, GMP, MPFR; only this library links C++).
CXX ?= g++
build/exact/exact.o: src/exact/exact.cpp src/ffe_constants.h src/internal.h include/ffe_exact.h include/ffe.h | .deps-exact
	@mkdir -p build/exact
	$(CXX) -std=c++17 -O2 -fPIC -fvisibility=hidden -Wall -Iinclude -Isrc -c $< -o $@

# CGAL, GMP and MPFR from Debian (only if missing), like scripts/setup.sh
.deps-exact:
	bash scripts/setup-exact.sh

# stage (b) of the correctly rounded path (src/cr_stage.c, hidden ffei_* in
# libffe) is linked into libffe_exact as well: the exact library sees only
# libffe's public ffe_* symbols
EXACT_CORE_OBJ := build/pic/cr_stage.o build/pic/cr_stage_fma.o
# src/cr_stage_fma.c is src/cr_stage.c built for the FMA instruction
build/obj/cr_stage_fma.o build/pic/cr_stage_fma.o: src/cr_stage.c
build/libffe_exact.so.$(VERSION): build/exact/exact.o $(EXACT_CORE_OBJ) build/libffe.so | ffe.map
	$(CXX) -shared -Wl,-soname,libffe_exact.so.$(SOVERSION) -o $@ build/exact/exact.o $(EXACT_CORE_OBJ) \
	    -Lbuild -lffe -lmpfr -lgmp -lm -Wl,-rpath,'$$ORIGIN' $(FFE_SO_LDFLAGS)

build/libffe_exact.so: build/libffe_exact.so.$(VERSION)
	ln -sf libffe_exact.so.$(VERSION) build/libffe_exact.so.$(SOVERSION)
	ln -sf libffe_exact.so.$(VERSION) build/libffe_exact.so

PC_SED = sed -e 's|@PREFIX@|$(PREFIX)|g' -e 's|@LIBDIR@|$(LIBDIR)|g' \
	     -e 's|@INCLUDEDIR@|$(INCLUDEDIR)|g' -e 's|@VERSION@|$(VERSION)|g'

build/obj/%.o: src/%.c src/internal.h src/ffe_constants.h src/eft.h src/dd.h src/vec3.h src/batch_lanes.h src/sample_lanes.h include/ffe.h
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) $(FFE_CFLAGS) -c $< -o $@

build/pic/%.o: src/%.c src/internal.h src/ffe_constants.h src/eft.h src/dd.h src/vec3.h src/batch_lanes.h src/sample_lanes.h include/ffe.h
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) $(FFE_CFLAGS) -fPIC -c $< -o $@

build/libffe.a: $(OBJ)
	ar rcs $@ $^

build/libffe.so.$(VERSION): $(PIC_OBJ) | ffe.map
	$(CC) -shared -Wl,-soname,libffe.so.$(SOVERSION) -o $@ $^ -lm -pthread $(FFE_SO_LDFLAGS)

build/libffe.so: build/libffe.so.$(VERSION)
	ln -sf libffe.so.$(VERSION) build/libffe.so.$(SOVERSION)
	ln -sf libffe.so.$(VERSION) build/libffe.so

# build/ffe.pc is for the default PREFIX; `make install` writes one for its own.
build/ffe.pc: ffe.pc.in Makefile
	$(PC_SED) $< > $@

# The cffi extension (API mode) is compiled from the same sources.
python: setup python/ffe/.built $(EXACT_PY)
python/ffe/.built: .venv/.requirements-installed $(SRC) src/internal.h src/ffe_constants.h src/eft.h src/dd.h src/vec3.h src/batch_lanes.h src/sample_lanes.h include/ffe.h python/ffe/_build_cffi.py
	$(PYTHON) python/ffe/_build_cffi.py
	@touch $@
python/ffe/.built-exact: .venv/.requirements-installed build/libffe_exact.so include/ffe_exact.h include/ffe.h python/ffe/_build_exact_cffi.py
	$(PYTHON) python/ffe/_build_exact_cffi.py
	@touch $@

build/test_ffe: tests/test_ffe.c tests/random_frame.h tests/same_cone.h build/libffe.a
	$(CC) $(CFLAGS) $(FFE_CFLAGS) -Isrc -Itests $< build/libffe.a -lm -pthread -o $@

# Outputs placed over the inputs (include/ffe.h: out may overlap any input).
build/test_aliasing: tests/test_aliasing.c tests/same_cone.h build/libffe.a
	$(CC) $(CFLAGS) $(FFE_CFLAGS) -Itests $< build/libffe.a -lm -pthread -o $@

# The correctly rounded entry's C contract (libffe_exact: statuses, want, aliasing, the exact path's values).
build/test_cr: tests/test_cr.c tests/random_frame.h build/libffe.so build/libffe_exact.so include/ffe_exact.h
	$(CC) $(CFLAGS) $(FFE_CFLAGS) $< -Lbuild -lffe_exact -lffe -Wl,-rpath,$(CURDIR)/build -lm -o $@

build/test_batch_simd: tests/test_batch_simd.c tests/random_frame.h build/libffe.a
	$(CC) $(CFLAGS) $(FFE_CFLAGS) -Isrc -Itests $< build/libffe.a -lm -pthread -o $@

# Stage (b)'s two builds (libm's fma, the FMA instruction) against each other, bit for bit.
build/test_cr_variants: tests/test_cr_variants.c tests/random_frame.h build/libffe.a
	$(CC) $(CFLAGS) $(FFE_CFLAGS) -Isrc -Itests $< build/libffe.a -lm -pthread -o $@

test-c: build/test_ffe build/test_aliasing build/test_batch_simd build/test_cr build/test_cr_variants build/stress/stress
	./build/test_ffe
	./build/test_aliasing
	./build/test_cr
	./build/test_cr_variants
	@# the batch (every ISA here, want, thread count) against the single call, bit for bit
	./build/test_batch_simd
	@# a short stress run: consistency, the bounded entry, and the certified path against the exact path
	./build/stress/stress 200000 3 build/stress/candidates-test.txt

# The C example, built against an installed copy through pkg-config.
test-example: lib
	rm -rf build/stage
	$(MAKE) --no-print-directory install DESTDIR=$(CURDIR)/build/stage PREFIX=/usr
	PKG_CONFIG_PATH=$(CURDIR)/build/stage/usr/lib/pkgconfig \
	PKG_CONFIG_SYSROOT_DIR=$(CURDIR)/build/stage \
	  sh -c '$(CC) -std=c99 examples/example.c $$(pkg-config --cflags --libs ffe) -o build/example'
	LD_LIBRARY_PATH=$(CURDIR)/build/stage/usr/lib ./build/example

test-python: python
	$(PYTHON) -m pytest -q tests/python

# -v: each test is named as it ends, and the ten slowest are listed (a progress display)
test-thorough: python
	HYPOTHESIS_PROFILE=thorough $(PYTHON) -m pytest -v --durations=10 tests/python

proofs: setup
	$(PYTHON) proofs/check.py

accuracy: python
	PYTHONPATH=python $(PYTHON) tests/python/accuracy_report.py --out build/accuracy.md

test: test-c sanitize tsan fuzz-regressions test-example proofs test-python

install: lib
	install -d $(DESTDIR)$(INCLUDEDIR) $(DESTDIR)$(LIBDIR) $(DESTDIR)$(LIBDIR)/pkgconfig
	install -m 644 include/ffe.h $(DESTDIR)$(INCLUDEDIR)/ffe.h
	install -m 644 build/libffe.a $(DESTDIR)$(LIBDIR)/libffe.a
	install -m 755 build/libffe.so.$(VERSION) $(DESTDIR)$(LIBDIR)/libffe.so.$(VERSION)
	ln -sf libffe.so.$(VERSION) $(DESTDIR)$(LIBDIR)/libffe.so.$(SOVERSION)
	ln -sf libffe.so.$(VERSION) $(DESTDIR)$(LIBDIR)/libffe.so
	$(PC_SED) ffe.pc.in > $(DESTDIR)$(LIBDIR)/pkgconfig/ffe.pc
	$(INSTALL_CMAKE)

uninstall:
	rm -f $(DESTDIR)$(INCLUDEDIR)/ffe.h $(DESTDIR)$(INCLUDEDIR)/ffe_exact.h $(DESTDIR)$(LIBDIR)/libffe_exact.so* \
	      $(DESTDIR)$(LIBDIR)/libffe.a \
	      $(DESTDIR)$(LIBDIR)/libffe.so* $(DESTDIR)$(LIBDIR)/pkgconfig/ffe.pc \
	      $(DESTDIR)$(LIBDIR)/libffe_exact.a $(DESTDIR)$(LIBDIR)/pkgconfig/ffe_exact.pc
	rm -rf $(DESTDIR)$(LIBDIR)/cmake/ffe

clean:
	rm -rf build python/ffe/_ffe_cffi*.so python/ffe/_ffe_cffi.c python/ffe/_ffe_cffi.o python/ffe/.built \
	      python/ffe/_ffe_exact_cffi*.so python/ffe/.built-exact

# The benchmark (issue 4): every method on the same inputs in the same run,
# same compiler and flags as the library; errors against the mpmath oracle;
# writes build/bench/results.{json,md} and build/bench/pareto.png.
BENCH_N ?= 100000
BENCH_REPS ?= 7
build/bench/bench_ffe: bench/bench.c bench/scenes.h bench/baselines.c bench/baselines.h tests/random_frame.h $(SRC) src/internal.h src/ffe_constants.h src/eft.h src/dd.h src/vec3.h src/batch_lanes.h src/sample_lanes.h include/ffe.h build/libffe_exact.so
	@mkdir -p build/bench
	bash scripts/setup-bench.sh
	$(CC) $(CFLAGS) $(FFE_CFLAGS) -Isrc -Itests -Ibench bench/bench.c bench/baselines.c $(SRC) \
	    -Lbuild -lffe_exact -Wl,-rpath,$(CURDIR)/build -llapacke -lm -pthread -o $@

bench: setup build/bench/bench_ffe build/bench/bench_sampling
	./build/bench/bench_ffe build/bench $(BENCH_N) $(BENCH_REPS)
	$(PYTHON) bench/report.py build/bench --command "make bench BENCH_N=$(BENCH_N) BENCH_REPS=$(BENCH_REPS)"
	./build/bench/bench_sampling build/bench/sampling.tsv $(BENCH_SAMPLING_REPS)
	$(PYTHON) bench/sampling.py build/bench --command "make bench (or make bench-sampling)"

# The batch entry against the single call per scene, ISA and thread count (issue 15).
BENCH_BATCH_N ?= 20000
BENCH_BATCH_ROUNDS ?= 11
build/bench/bench_batch: bench/bench_batch.c bench/scenes.h tests/random_frame.h build/libffe.a
	@mkdir -p build/bench
	$(CC) $(CFLAGS) $(FFE_CFLAGS) -Isrc -Itests -Ibench $< build/libffe.a -lm -pthread -o $@

bench-batch: build/bench/bench_batch
	./build/bench/bench_batch $(BENCH_BATCH_N) $(BENCH_BATCH_ROUNDS)

# The room scene at tol = 1e-3 against the LTC baselines (issue 19; examples/room.json).
build/bench/bench_room: bench/bench_room.c bench/baselines.c bench/baselines.h $(SRC) src/internal.h src/ffe_constants.h include/ffe.h
	@mkdir -p build/bench
	bash scripts/setup-bench.sh
	$(CC) $(CFLAGS) $(FFE_CFLAGS) -Isrc -Ibench bench/bench_room.c bench/baselines.c $(SRC) \
	    -llapacke -lm -pthread -o $@

bench-room: build/bench/bench_room
	$(PYTHON) bench/room_pairs.py examples/room.json build/bench/room-pairs.bin
	./build/bench/bench_room build/bench/room-pairs.bin 7

# The sampling benchmark (issue 21): ns per sample against area and cap
# sampling, and the irradiance MSE sweep; build/bench/sampling.{md,png}.
BENCH_SAMPLING_REPS ?= 200
build/bench/bench_sampling: bench/bench_sampling.c build/libffe.a
	@mkdir -p build/bench
	$(CC) $(CFLAGS) -std=c99 -Wall -Wextra -D_POSIX_C_SOURCE=199309L -ffp-contract=off -Iinclude \
	  bench/bench_sampling.c build/libffe.a -lm -pthread -o $@

bench-sampling: setup build/bench/bench_sampling
	./build/bench/bench_sampling build/bench/sampling.tsv $(BENCH_SAMPLING_REPS)
	$(PYTHON) bench/sampling.py build/bench --command "make bench-sampling BENCH_SAMPLING_REPS=$(BENCH_SAMPLING_REPS)"


# The correctly rounded path (issue 20): the fraction of inputs decided at
# each stage on every scene, and its time against the robust single call in
# the same run (build/bench/cr_stages.tsv, cr_timing.tsv; about a minute)
BENCH_CR_N ?= 20000
BENCH_CR_ROUNDS ?= 7
build/bench/bench_cr: bench/bench_cr.c bench/scenes.h tests/random_frame.h build/libffe.so build/libffe_exact.so
	@mkdir -p build/bench
	$(CC) $(CFLAGS) $(FFE_CFLAGS) -Itests -Ibench $< -Lbuild -lffe_exact -lffe -Wl,-rpath,$(CURDIR)/build -lm -o $@
bench-cr: setup build/bench/bench_cr
	./build/bench/bench_cr build/bench $(BENCH_CR_N) $(BENCH_CR_ROUNDS)

# Instruction counts (callgrind) of the robust call and of stages (a) and (b),
# per call, on the same scenes (bench/cr_count.c, bench/cr_count.sh; a few minutes)
BENCH_CR_COUNT_N ?= 2000
build/bench/cr_count: bench/cr_count.c bench/scenes.h tests/random_frame.h build/libffe.a
	@mkdir -p build/bench
	$(CC) $(CFLAGS) $(FFE_CFLAGS) -Isrc -Itests -Ibench $< build/libffe.a -lm -pthread -o $@
bench-cr-count: build/bench/cr_count
	sh bench/cr_count.sh build/bench/cr_count $(BENCH_CR_COUNT_N)

# the fraction of inputs that reach the exact stage, on 10^6 inputs per scene
# (stage (b) alone, natively: cr_count's to_exact for the tangents, with the
# solid angle, and the full result; about two minutes)
BENCH_CR_STAGES_N ?= 1000000
bench-cr-stages: build/bench/cr_count
	@for mode in dd dd_omega dd_all; do for s in 0 1 2 3 4 5 6; do \
	    ./build/bench/cr_count $$mode $$s $(BENCH_CR_STAGES_N) || exit 1; done; done

# A small run of the same pipeline (a smoke test, not for figures).
# Instructions per call of the tolerance entry (issue 19) against the default call,
# by callgrind (deterministic, unlike timing): every scene, default, bounded, tol = 2^-3 .. 2^-52.
build/bench/instr_tol: bench/instr_tol.c bench/scenes.h tests/random_frame.h build/libffe.a
	@mkdir -p build/bench
	$(CC) $(CFLAGS) $(FFE_CFLAGS) -Itests -Ibench $< build/libffe.a -lm -pthread -o $@
instr-tol: build/bench/instr_tol
	@for s in 0 1 2 3 4 5; do for m in 0 -1 3 10 20 30 40 52; do \
	  ir=$$(valgrind --tool=callgrind --toggle-collect=run_all --callgrind-out-file=/dev/null \
	        build/bench/instr_tol $$m $$s 2000 2>&1 | sed -n 's/.*Collected : //p'); \
	  echo "scene $$s mode $$m: $$((ir / 2000)) instructions per call"; done; done

bench-quick: setup build/bench/bench_ffe
	@mkdir -p build/bench-quick
	./build/bench/bench_ffe build/bench-quick 2000 3
	$(PYTHON) bench/report.py build/bench-quick --command "make bench-quick"

# The C tests against an AddressSanitizer + UndefinedBehaviorSanitizer build
# of the library sources (part of `make test`).
build/test_ffe_sanitized: tests/test_ffe.c tests/same_cone.h $(SRC) src/internal.h src/ffe_constants.h src/eft.h src/dd.h src/vec3.h src/batch_lanes.h src/sample_lanes.h include/ffe.h
	@mkdir -p build
	$(CC) -O1 -g -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer \
	    $(FFE_CFLAGS) -Isrc -Itests tests/test_ffe.c $(SRC) -lm -pthread -o $@

build/test_batch_simd_sanitized: tests/test_batch_simd.c tests/random_frame.h $(SRC) src/internal.h src/eft.h src/dd.h src/vec3.h src/batch_lanes.h src/sample_lanes.h include/ffe.h
	@mkdir -p build
	$(CC) -O1 -g -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer \
	    $(FFE_CFLAGS) -Isrc -Itests tests/test_batch_simd.c $(SRC) -lm -pthread -o $@

sanitize: build/test_ffe_sanitized build/test_batch_simd_sanitized sanitize-python
	ASAN_OPTIONS=detect_leaks=1 ./build/test_ffe_sanitized
	ASAN_OPTIONS=detect_leaks=1 ./build/test_batch_simd_sanitized 3000

# The pytest suite against the extension built with ASan + UBSan (the Python
# interpreter itself is not instrumented: the ASan runtime is preloaded, leak
# detection is off because CPython keeps its objects alive at exit).
build/asan-python/ffe/.built: .venv/.requirements-installed python/ffe/.built-exact $(SRC) src/internal.h src/ffe_constants.h src/eft.h src/dd.h src/vec3.h src/batch_lanes.h src/sample_lanes.h include/ffe.h python/ffe/_build_cffi.py python/ffe/*.py
	$(PYTHON) python/ffe/_build_cffi.py --sanitize --outdir build/asan-python
	@touch $@

# (the proof checks call no library code and already run in `make proofs` and
# test-python: not again under the sanitizers)
sanitize-python: build/asan-python/ffe/.built
	FFE_SANITIZED=1 FFE_PYTHONPATH=$(CURDIR)/build/asan-python \
	LD_PRELOAD="$$($(CC) -print-file-name=libasan.so) $$($(CC) -print-file-name=libubsan.so)" \
	ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
	  $(PYTHON) -m pytest -q -p no:cacheprovider --ignore=tests/python/test_proofs.py tests/python

# libFuzzer harness (clang from Debian) over every public entry; a bounded
# run, FUZZ_SECONDS (default 60). Findings become regression tests.
FUZZ_SECONDS ?= 60
build/fuzz_ffe: tests/fuzz/fuzz_ffe.c tests/same_cone.h $(SRC) src/internal.h src/ffe_constants.h src/eft.h src/dd.h src/vec3.h src/batch_lanes.h src/sample_lanes.h include/ffe.h
	@mkdir -p build
	bash scripts/setup-fuzz.sh
	clang -g -O1 -std=c99 -ffp-contract=off -fsanitize=fuzzer,address,undefined \
	    -fno-sanitize-recover=all -Iinclude -Isrc tests/fuzz/fuzz_ffe.c $(SRC) -lm -pthread -o $@

# The exact path has its own target: under the sanitizers it runs about 20
# inputs per second (CGAL and GMP arithmetic), far too slow to share the main one.
build/fuzz_exact: tests/fuzz/fuzz_ffe.c $(SRC) src/internal.h src/ffe_constants.h src/eft.h src/dd.h src/vec3.h src/batch_lanes.h src/sample_lanes.h include/ffe.h src/exact/exact.cpp include/ffe_exact.h
	@mkdir -p build/fuzzobj
	bash scripts/setup-fuzz.sh
	bash scripts/setup-exact.sh
	clang++ -g -O1 -std=c++17 -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all \
	    -Iinclude -Isrc -c src/exact/exact.cpp -o build/fuzzobj/exact.o
	clang -g -O1 -std=c99 -ffp-contract=off -fsanitize=fuzzer-no-link,address,undefined -DFFE_FUZZ_EXACT \
	    -fno-sanitize-recover=all -Iinclude -Isrc -c tests/fuzz/fuzz_ffe.c -o build/fuzzobj/fuzz_exact_main.o
	for f in $(SRC); do clang -g -O1 -std=c99 -ffp-contract=off -fsanitize=fuzzer-no-link,address,undefined \
	    -fno-sanitize-recover=all -Iinclude -Isrc -c $$f -o build/fuzzobj/$$(basename $$f .c).o || exit 1; done
	clang++ -g -O1 -fsanitize=fuzzer,address,undefined build/fuzzobj/fuzz_exact_main.o build/fuzzobj/exact.o \
	    $(SRC:src/%.c=build/fuzzobj/%.o) -lmpfr -lgmp -lm -pthread -o $@

FUZZ_EXACT_SECONDS ?= 60
fuzz-exact: build/fuzz_exact
	@mkdir -p build/fuzz-exact-corpus
	@echo "fuzzing the exact path for $(FUZZ_EXACT_SECONDS) s (log: build/fuzz-exact.log)"
	@./build/fuzz_exact -max_total_time=$(FUZZ_EXACT_SECONDS) -print_final_stats=1 -artifact_prefix=build/exact- \
	    -rss_limit_mb=4096 build/fuzz-exact-corpus tests/fuzz/corpus > build/fuzz-exact.log 2>&1 \
	  || { tail -n 40 build/fuzz-exact.log; echo "fuzz-exact: FAILED, the input is in build/exact-crash-*"; exit 1; }
	@grep -E '^(stat::number_of_executed_units|Done)' build/fuzz-exact.log; grep -E ' DONE ' build/fuzz-exact.log | tail -n 1

build/fuzz_replay: tests/fuzz/replay.c tests/fuzz/fuzz_ffe.c tests/same_cone.h $(SRC) src/internal.h src/ffe_constants.h src/eft.h src/dd.h src/vec3.h src/batch_lanes.h src/sample_lanes.h include/ffe.h
	@mkdir -p build
	$(CC) -O1 -g -fsanitize=address,undefined -fno-sanitize-recover=all $(FFE_CFLAGS) -Isrc \
	    tests/fuzz/replay.c tests/fuzz/fuzz_ffe.c $(SRC) -lm -pthread -o $@

fuzz-regressions: build/fuzz_replay
	./build/fuzz_replay tests/fuzz/regressions/* tests/fuzz/corpus/*

report: python
	$(PYTHON) -m ffe report --out build/report

# Stress (issue 6): STRESS_N random inputs across exponents, orientations and
# near-degenerate constructions (every result checked for consistency), the
# worst candidates measured against the oracle into build/stress/worst.wc
# (copy it to tests/stress/worst.wc to keep them), then the Hypothesis
# thorough profile. Bounded: the driver runs about 1.3 s per million inputs.
STRESS_N ?= 20000000
STRESS_SEED ?= 1
build/stress/stress: tests/stress/stress.c tests/random_frame.h tests/same_cone.h build/libffe.a build/libffe_exact.so
	@mkdir -p build/stress
	$(CC) $(CFLAGS) $(FFE_CFLAGS) -Itests $< build/libffe.a -Lbuild -lffe_exact -Wl,-rpath,$(CURDIR)/build \
	    -lm -pthread -o $@

stress: python build/stress/stress
	./build/stress/stress $(STRESS_N) $(STRESS_SEED) build/stress/candidates.txt
	cd tests/python && ../../$(PYTHON) ../stress/select_worst.py ../../build/stress/candidates.txt \
	    ../../build/stress/worst.wc --how "make stress STRESS_N=$(STRESS_N) STRESS_SEED=$(STRESS_SEED)"
	$(MAKE) --no-print-directory test-thorough

# Line coverage of src/ (gcov) by the C tests and the fuzz corpus replay
# (tests/fuzz/corpus, regressions, and build/fuzz-corpus if a fuzz run left one).
coverage:
	rm -rf build/cov && mkdir -p build/cov
	cd build/cov && for f in $(SRC); do \
	    $(CC) -O0 --coverage $(FFE_CFLAGS:-Iinclude=-I../../include) -I../../src -c ../../$$f || exit 1; done \
	  && $(CC) -O0 $(FFE_CFLAGS:-Iinclude=-I../../include) -I../../src -I../../tests -c ../../tests/test_ffe.c \
	  && $(CC) -O0 $(FFE_CFLAGS:-Iinclude=-I../../include) -I../../src -c ../../tests/fuzz/replay.c ../../tests/fuzz/fuzz_ffe.c \
	  && $(CC) --coverage test_ffe.o $(notdir $(SRC:.c=.o)) -lm -pthread -o test_ffe \
	  && $(CC) --coverage replay.o fuzz_ffe.o $(notdir $(SRC:.c=.o)) -lm -pthread -o replay \
	  && ./test_ffe > /dev/null \
	  && ./replay ../../tests/fuzz/regressions/* ../../tests/fuzz/corpus/* $$(ls -d ../fuzz-corpus/* 2>/dev/null | head -5000) > /dev/null \
	  && gcov -n $(notdir $(SRC:.c=.o)) | grep -A1 "^File '../../src" | grep -v "^--"

# Concurrent calls under ThreadSanitizer, compared bit for bit (part of `make test`).
build/test_threads: tests/test_threads.c tests/random_frame.h $(SRC) src/internal.h src/ffe_constants.h src/eft.h src/dd.h src/vec3.h src/batch_lanes.h src/sample_lanes.h include/ffe.h
	@mkdir -p build
	$(CC) -O1 -g -fsanitize=thread $(FFE_CFLAGS) -Isrc -Itests tests/test_threads.c $(SRC) -lm -lpthread -o $@

build/test_batch_simd_tsan: tests/test_batch_simd.c tests/random_frame.h $(SRC) src/internal.h src/eft.h src/dd.h src/vec3.h src/batch_lanes.h src/sample_lanes.h include/ffe.h
	@mkdir -p build
	$(CC) -O1 -g -fsanitize=thread $(FFE_CFLAGS) -Isrc -Itests tests/test_batch_simd.c $(SRC) -lm -lpthread -o $@

# (test_batch_simd also runs the batch's chunk counter on 2, 3 and 7 threads)
tsan: build/test_threads build/test_batch_simd_tsan
	./build/test_threads
	./build/test_batch_simd_tsan 3000

fuzz: build/fuzz_ffe
	@mkdir -p build/fuzz-corpus
	@echo "fuzzing for $(FUZZ_SECONDS) s (log: build/fuzz.log)"
	@./build/fuzz_ffe -max_total_time=$(FUZZ_SECONDS) -print_final_stats=1 -artifact_prefix=build/ \
	    build/fuzz-corpus tests/fuzz/corpus > build/fuzz.log 2>&1 \
	  || { tail -n 40 build/fuzz.log; echo "fuzz: FAILED, the input is in build/crash-*"; exit 1; }
	@grep -E '^(stat::number_of_executed_units|Done)' build/fuzz.log; grep -E ' DONE ' build/fuzz.log | tail -n 1

# --- packaging and conventions (issue 18) -----------------------------------
.PHONY: check test-wheel
# `make check`: the usual name for the full test run.
check: test

# The Python package as users install it: sdist + wheel (python -m build),
# the wheel installed into a fresh venv in a temporary directory, the property
# suite run from there against the installed package (scripts/test-wheel.sh;
# WHEEL_PYTHONS: the interpreters, e.g. "python3.9 python3.13").
WHEEL_PYTHONS ?= python3
test-wheel: setup
	PYTHON=$(PYTHON) bash scripts/test-wheel.sh $(WHEEL_PYTHONS)
test: test-wheel

# The set-up layers (scripts/setup.sh): `make setup` is the runtime layer;
# these targets set up the layer they need, `make test` all of them.
.PHONY: setup-exact setup-proofs setup-fuzz setup-cmake setup-all print-version
setup-exact setup-proofs setup-fuzz setup-cmake:
	bash scripts/setup.sh $(@:setup-%=%)
setup-all: setup setup-exact setup-proofs setup-fuzz setup-cmake
proofs: setup-proofs
test-python: setup-proofs
test: setup-all test-cmake

print-version:
	@echo $(VERSION)

# The exact path as a static library, and its pkg-config file.
build/libffe_exact.a: build/exact/exact.o $(EXACT_CORE_OBJ:build/pic/%=build/obj/%)
	ar rcs $@ $^
build/ffe_exact.pc: ffe_exact.pc.in Makefile
	$(PC_SED) $< > $@

# `make install` of the exact path (when built) and of the CMake package
# files (LIBDIR/cmake/ffe: ffeConfig.cmake, ffeConfigVersion.cmake; they find
# the libraries and headers relative to their own location).
install: $(if $(filter 1,$(EXACT)),install-exact)
install-exact: lib
	install -d $(DESTDIR)$(INCLUDEDIR) $(DESTDIR)$(LIBDIR)/pkgconfig
	install -m 644 include/ffe_exact.h $(DESTDIR)$(INCLUDEDIR)/ffe_exact.h
	install -m 755 build/libffe_exact.so.$(VERSION) $(DESTDIR)$(LIBDIR)/libffe_exact.so.$(VERSION)
	ln -sf libffe_exact.so.$(VERSION) $(DESTDIR)$(LIBDIR)/libffe_exact.so.$(SOVERSION)
	ln -sf libffe_exact.so.$(VERSION) $(DESTDIR)$(LIBDIR)/libffe_exact.so
	install -m 644 build/libffe_exact.a $(DESTDIR)$(LIBDIR)/libffe_exact.a
	$(PC_SED) ffe_exact.pc.in > $(DESTDIR)$(LIBDIR)/pkgconfig/ffe_exact.pc
CMAKE_SED = $(PC_SED) -e "s|@SOVERSION@|$(SOVERSION)|g" -e "s|@INCLUDEDIR_FROM_LIBDIR@|$$(realpath -m --relative-to=$(LIBDIR) $(INCLUDEDIR))|g"
INSTALL_CMAKE = install -d $(DESTDIR)$(LIBDIR)/cmake/ffe \
	&& $(CMAKE_SED) cmake/ffeConfig.cmake.in > $(DESTDIR)$(LIBDIR)/cmake/ffe/ffeConfig.cmake \
	&& $(CMAKE_SED) cmake/ffeConfigVersion.cmake.in > $(DESTDIR)$(LIBDIR)/cmake/ffe/ffeConfigVersion.cmake

# examples/example.c (and an exact-path program) built with CMake against a
# staged `make install` through find_package(ffe): shared and static targets,
# ffe::ffe and ffe::exact; plus the exact path through pkg-config (ffe_exact.pc).
.PHONY: test-cmake install-exact
test-cmake: lib setup-cmake
	rm -rf build/stage-cmake build/cmake-example
	$(MAKE) --no-print-directory install DESTDIR=$(CURDIR)/build/stage-cmake PREFIX=/usr
	cmake -S tests/cmake -B build/cmake-example -DCMAKE_PREFIX_PATH=$(CURDIR)/build/stage-cmake/usr \
	    -DFFE_TEST_EXACT=$(EXACT) > build/cmake-example.log 2>&1 || { cat build/cmake-example.log; exit 1; }
	cmake --build build/cmake-example >> build/cmake-example.log 2>&1 || { cat build/cmake-example.log; exit 1; }
	./build/cmake-example/example > /dev/null && ./build/cmake-example/example_static > /dev/null
	@if [ "$(EXACT)" = 1 ]; then ./build/cmake-example/exact_example && ./build/cmake-example/exact_example_static \
	  && PKG_CONFIG_PATH=$(CURDIR)/build/stage-cmake/usr/lib/pkgconfig PKG_CONFIG_SYSROOT_DIR=$(CURDIR)/build/stage-cmake \
	     sh -c '$(CC) -std=c99 tests/cmake/exact_example.c $$(pkg-config --cflags --libs ffe_exact) -o build/exact_example_pc' \
	  && LD_LIBRARY_PATH=$(CURDIR)/build/stage-cmake/usr/lib ./build/exact_example_pc; fi
	@echo "test-cmake: find_package(ffe) targets ffe::ffe, ffe::ffe_static$(if $(filter 1,$(EXACT)),$(comma) ffe::exact$(comma) ffe::exact_static and pkg-config ffe_exact) OK"
comma := ,

# Per-source compiler flags (e.g. an ISA-specific kernel): FFE_SRC_FLAGS_<stem>
# is added to that source's object rules here and to its compilation in the
# Python extension (python/ffe/_build_cffi.py reads SRC and these variables).
$(foreach s,$(SRC),$(if $(FFE_SRC_FLAGS_$(basename $(notdir $(s)))),$(eval \
  $(s:src/%.c=build/obj/%.o) $(s:src/%.c=build/pic/%.o): FFE_CFLAGS += $(FFE_SRC_FLAGS_$(basename $(notdir $(s)))))))
