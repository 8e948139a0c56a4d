# Coverage-guided fuzzing of the .vdb reader on stable Rust (issue 19):
# `make fuzz FUZZ_SECONDS=N` runs libFuzzer on fuzz/fuzz_targets/reader.rs for N seconds.
# libfuzzer-sys builds its bundled libFuzzer with the system's C++ compiler; rustc's
# sanitizer-coverage pass (stable `-C passes` and `-C llvm-args`, the flags cargo-fuzz
# passes) gives the coverage feedback, so neither nightly nor cargo-fuzz is needed. The
# flags apply to the target crates only (`--target`), not to build scripts. The committed
# seeds in fuzz/corpus/reader are read, never written: what the run learns goes to
# build/fuzz/reader/corpus and any crash input to build/fuzz/reader/artifacts, and the
# run fails on a crash, a timeout or an out-of-memory. `make fuzz-smoke` is CI's short
# campaign. Included from the top Makefile.
FUZZ_SECONDS ?= 60
FUZZ_SMOKE_SECONDS ?= 45
FUZZ_TARGET ?= reader
# Extra libFuzzer options, e.g. FUZZ_ARGS="-fork=1 -ignore_crashes=1" to keep going
# past crashes in a long campaign.
FUZZ_ARGS ?=
FUZZ_HOST := $(shell rustc -vV 2>/dev/null | sed -n 's/^host: //p')
FUZZ_CARGO_DIR := $(abspath $(TARGET_DIR))/fuzz
FUZZ_BIN := $(FUZZ_CARGO_DIR)/$(FUZZ_HOST)/release/$(FUZZ_TARGET)
FUZZ_WORK := build/fuzz/$(FUZZ_TARGET)
FUZZ_RUSTFLAGS := -Cpasses=sancov-module \
	-Cllvm-args=-sanitizer-coverage-level=4 \
	-Cllvm-args=-sanitizer-coverage-inline-8bit-counters \
	-Cllvm-args=-sanitizer-coverage-pc-table \
	-Cllvm-args=-sanitizer-coverage-trace-compares \
	-Cllvm-args=-sanitizer-coverage-stack-depth \
	--cfg fuzzing -Cforce-frame-pointers
# A reader must answer in well under a second and within bounded memory (one
# allocation is capped by the target itself: without a sanitizer libFuzzer cannot).
FUZZ_LIMITS := -timeout=10 -rss_limit_mb=2048

.PHONY: fuzz fuzz-build fuzz-smoke

fuzz-build:
	cd fuzz && RUSTFLAGS="$(FUZZ_RUSTFLAGS)" CARGO_TARGET_DIR=$(FUZZ_CARGO_DIR) \
		$(CARGO) build --release --locked --target $(FUZZ_HOST) --bin $(FUZZ_TARGET)

# libFuzzer reads a non-number as 0, which would run without end: refuse it first.
fuzz: fuzz-build
	@echo '$(FUZZ_SECONDS)' | grep -Eq '^[1-9][0-9]*$$' || \
		{ echo "FUZZ_SECONDS must be a positive whole number of seconds, not '$(FUZZ_SECONDS)'"; exit 2; }
	@mkdir -p $(FUZZ_WORK)/corpus $(FUZZ_WORK)/artifacts
	$(FUZZ_BIN) $(FUZZ_WORK)/corpus fuzz/corpus/$(FUZZ_TARGET) \
		-max_total_time=$(FUZZ_SECONDS) -print_final_stats=1 \
		-artifact_prefix=$(FUZZ_WORK)/artifacts/ $(FUZZ_LIMITS) $(FUZZ_ARGS)

# A fixed seed, so that CI's campaign mutates the same way on every run.
fuzz-smoke:
	$(MAKE) fuzz FUZZ_SECONDS=$(FUZZ_SMOKE_SECONDS) FUZZ_ARGS="-seed=20261222 $(FUZZ_ARGS)"
