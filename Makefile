# Every target bootstraps what it needs: a fresh clone needs only python3 (>= 3.11).
PYTHON ?= python3
VENV   ?= .venv
PY      = $(VENV)/bin/python
STAMP   = $(VENV)/.installed
# the compiled kernels are rebuilt (pip install -e .) when their sources change
NATIVE_SRC = setup.py $(wildcard src/coopsim/_native/*.c src/coopsim/_native/*.h)

BENCH_VENV ?= .venv-bench
BPY         = $(BENCH_VENV)/bin/python
BSTAMP      = $(BENCH_VENV)/.installed

.PHONY: demo test fuzz bench viewer clean

$(STAMP): pyproject.toml $(NATIVE_SRC)
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e '.[test]'
	touch $(STAMP)

demo: $(STAMP)
	$(VENV)/bin/coopsim demo

test: $(STAMP)
	$(PY) -m pytest -q

# Mutation fuzzing of task, model and plan.json files (docs/fuzzing.md). Reproducers of
# any crash, hang or memory error go to fuzz/findings/. FUZZ_ARGS e.g. --seed 3 --workers 1
FUZZ_CASES ?= 20000
FUZZ_ARGS ?=
fuzz: $(STAMP)
	$(PY) fuzz/fuzz.py --cases $(FUZZ_CASES) $(FUZZ_ARGS)

$(BSTAMP): pyproject.toml benchmarks/requirements.txt $(NATIVE_SRC)
	$(PYTHON) -m venv $(BENCH_VENV)
	$(BPY) -m pip install --quiet --upgrade pip
	$(BPY) -m pip install --quiet -e '.[test]' -r benchmarks/requirements.txt
	touch $(BSTAMP)

# OPENBLAS_CORETYPE / OPENBLAS_L2_SIZE (set on some machines for old OpenBLAS builds)
# slow a current numpy: unset them for the benchmark command only (run_all.py reports
# the BLAS kernel in use). The MALLOC_ settings keep freed memory in the process instead
# of returning it to the system: on a virtual machine, memory returned and touched again
# costs up to ~3 ms per MiB, which would be timed as computation (BENCHMARKS.md shows
# first runs, which pay it, beside repeat runs). They and NUMPY_MADVISE_HUGEPAGE=0 are
# what the coopsim command sets for itself (cli.main._keep_freed_memory, _no_huge_pages):
# the timed API calls run as the command does. BENCH_ARGS e.g. --quick or --write-md
# BENCHMARKS.md
BENCH_ARGS ?=
BENCH_MALLOC = MALLOC_MMAP_THRESHOLD_=1073741824 MALLOC_TRIM_THRESHOLD_=17179869184 NUMPY_MADVISE_HUGEPAGE=0
bench: $(BSTAMP)
	env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE $(BENCH_MALLOC) $(BPY) benchmarks/run_all.py $(BENCH_ARGS)

viewer:
	cd viewer && npm ci && npm run build

clean:
	rm -rf $(VENV) $(BENCH_VENV) coopsim-demo build src/coopsim/_native/*.so
