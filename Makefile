# oxvdb build, install and test entry points. `make test` is the README's test command.
PREFIX ?= /usr/local
CARGO ?= cargo

.PHONY: all test rust-test lint

all:
	$(CARGO) build --release

# Every test: lint, Rust unit/property tests, then the C API tests (added by capi work).
test: lint rust-test

lint:
	$(CARGO) fmt --check
	$(CARGO) clippy --all-targets -- -D warnings

rust-test:
	$(CARGO) test
	$(CARGO) bench --no-run
