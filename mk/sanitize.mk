# ThreadSanitizer over the threaded tests (issue 19): `make tsan`. Included from the
# top-level Makefile; not part of `make test`, which runs on stable Rust (it runs the
# threaded C test under helgrind instead, capi-tests/run.sh).
#
# Needs a nightly toolchain with its sources: `rustup toolchain install nightly` and
# `rustup component add rust-src --toolchain nightly`. -Zsanitizer=thread must instrument
# std too (-Zbuild-std): rayon's pool and crossbeam's epochs synchronise through std's
# atomics, locks and thread spawning, which TSan sees only when std is built with it.
# Runs, in the release profile: in the dev profile (opt-level 0) TSan missed planted
# races between two threads in 4 runs of 6 (README, "Thread safety checks"); built
# optimised, it caught them in 6 of 6.
#   tsan-rust  tests/concurrency.rs, and the unit tests whose name contains
#              $(TSAN_LIB_TESTS) (the C API's threaded tests);
#   tsan-c     capi-tests/test_threads.c, compiled by gcc -fsanitize=thread and linked
#              with the TSan-built liboxvdb.a and the nightly toolchain's TSan runtime
#              (gcc's own libtsan is older than the runtime rustc instruments for, so
#              both sides use rustc's; linking both would start two runtimes).
# Any report fails the run (TSan exits 66). TSAN_OPTIONS passes options through.
TSAN_TOOLCHAIN ?= nightly
TSAN_LIB_TESTS ?= thread
TSAN_DIR := $(TARGET_DIR)/tsan
TSAN_B := build/tsan
# Evaluated only when a tsan target runs (machines without nightly never call it).
TSAN_HOST = $(shell rustc +$(TSAN_TOOLCHAIN) -vV | sed -n 's/^host: //p')
TSAN_RT = $(wildcard $(shell rustc +$(TSAN_TOOLCHAIN) --print sysroot)/lib/rustlib/$(TSAN_HOST)/lib/librustc-*_rt.tsan.a)
TSAN_CARGO = RUSTFLAGS="-Zsanitizer=thread" TSAN_OPTIONS="$(TSAN_OPTIONS)" \
	$(CARGO) +$(TSAN_TOOLCHAIN) $(1) --release -Zbuild-std --target $(TSAN_HOST) --target-dir $(TSAN_DIR)

.PHONY: tsan tsan-rust tsan-c

tsan: tsan-rust tsan-c

tsan-rust:
	$(call TSAN_CARGO,test) --test concurrency
	$(call TSAN_CARGO,test) --lib -- $(TSAN_LIB_TESTS)

tsan-c:
	$(call TSAN_CARGO,build) --lib
	@test -n "$(TSAN_RT)" || { echo "no TSan runtime in the $(TSAN_TOOLCHAIN) toolchain"; exit 1; }
	@mkdir -p $(TSAN_B)
	$(CC) -std=c99 -Wall -Wextra -Werror -pedantic -O1 -g -fsanitize=thread -Iinclude \
		-c capi-tests/test_threads.c -o $(TSAN_B)/test_threads.o
	$(CC) $(TSAN_B)/test_threads.o -o $(TSAN_B)/test_threads \
		-Wl,--whole-archive $(TSAN_RT) -Wl,--no-whole-archive \
		$(TSAN_DIR)/$(TSAN_HOST)/release/liboxvdb.a $(STATIC_LIBS)
	TSAN_OPTIONS="$(TSAN_OPTIONS)" $(TSAN_B)/test_threads
