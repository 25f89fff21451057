# crackkit top-level Makefile: set-up, build, and the whole pipeline as file
# rules, so `make` rebuilds only what changed and any intermediate can be
# inspected, edited or swapped. Safe under make -j.
.DELETE_ON_ERROR:
SHELL := /bin/bash

BUILD    ?= build
PREFIX   ?= /usr/local
SANITIZE ?=
JOBS     ?= $(shell nproc 2>/dev/null || echo 2)
BIN      := $(BUILD)/bin
OUT      ?= out

ifneq ($(SANITIZE),)
  BUILD := build-san
  BIN   := $(BUILD)/bin
  # -g1: line tables are enough for the sanitizers' stack traces, and build
  # faster than full debug information (CI builds this on 2 cores).
  CMAKE_EXTRA := -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -g1 -DNDEBUG" -DCRACKKIT_SANITIZE=$(SANITIZE)
endif

.PHONY: all deps configure build test demo lib bench install clean fuzz help
all: build

help:
	@echo "make deps | build | test | demo | lib | bench | fuzz | install PREFIX=... | clean"

deps:
	@bash scripts/deps.sh

$(BUILD)/build.ninja: | deps
	cmake -S . -B $(BUILD) -G Ninja $(CMAKE_EXTRA) >/dev/null

configure: $(BUILD)/build.ninja

build: deps $(BUILD)/build.ninja
	cmake --build $(BUILD) -j $(JOBS)

ifneq ($(SANITIZE),)
  # The uninstrumented GL/X stack's process-lifetime allocations (FINDINGS F19).
  # (ASan cannot run under ulimit -v: CRACKKIT_SANITIZED lets such cases drop the cap.)
  TEST_ENV := CRACKKIT_SANITIZED=1 LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp:print_suppressions=0 UBSAN_OPTIONS=print_stacktrace=1
endif
test: build
	$(TEST_ENV) ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS) --timeout 1500

# Benchmarks (docs/bench.md): bench/run.sh first brings the shipped library up
# to date in $(OUT)/bench/lib (the `make lib` rules), then runs bench/bench_*
# and bench/*.bench.sh; figures and issue targets go to $(OUT)/bench/. Never
# part of `make test`; a missed target is reported, not an error.
bench: build
	@mkdir -p $(OUT)/bench
	BENCH_JOBS=$(JOBS) bash bench/run.sh $(BIN) $(OUT)/bench

# The tools, libcrackkit (headers, CMake package, pkg-config file), the
# modules, a man page per tool, and the bundled pattern library in
# PREFIX/share/crackkit/library (docs/api.md).
install: lib
	cmake --install $(BUILD) --prefix $(PREFIX)
	python3 scripts/install_library.py $(OUT)/lib/library.json $(PREFIX)/share/crackkit/library

clean:
	rm -rf build build-san build-fuzz $(OUT)

# ---------------------------------------------------------------------------
# The pattern library and the demo: run after `build` by a second make, so the
# tools exist before any rule that uses them is considered.
# Parallel by default (JOBS); an outer make -j's jobserver is used when there is one.
SUBJOBS := $(if $(findstring jobserver,$(MAKEFLAGS)),,-j$(JOBS))
lib: build
	$(MAKE) --no-print-directory $(SUBJOBS) -f mk/pipeline.mk BIN=$(BIN) OUT=$(OUT) library

demo: build
	$(MAKE) --no-print-directory $(SUBJOBS) -f mk/pipeline.mk BIN=$(BIN) OUT=$(OUT) demo

# libFuzzer targets for every reader, each run for a bounded time (clang is
# installed on first use); crashes become cases in tests/bad/.
fuzz: deps
	bash scripts/fuzz.sh
