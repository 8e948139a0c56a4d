# oxvdb build, install and test entry points. `make test` is the README's test command.
PREFIX ?= /usr/local
CARGO ?= cargo
# Where cargo builds (honours CARGO_TARGET_DIR, as cargo does).
TARGET_DIR ?= $(if $(CARGO_TARGET_DIR),$(CARGO_TARGET_DIR),target)

.PHONY: all test rust-test lint bench-check release install header header-check capi-test

VERSION := $(shell sed -n 's/^version = "\(.*\)"/\1/p' Cargo.toml | head -n 1)
MAJOR := $(firstword $(subst ., ,$(VERSION)))
LIBDIR = $(DESTDIR)$(PREFIX)/lib
# What liboxvdb.a needs besides itself (`rustc --print native-static-libs`).
STATIC_LIBS := -lgcc_s -lutil -lrt -lpthread -lm -ldl -lc
CBINDGEN ?= $(shell command -v cbindgen 2>/dev/null || echo $(HOME)/.cargo/bin/cbindgen)
# cbindgen reads the macro-expanded crate (`rustc -Zunpretty=expanded`, allowed on
# stable by RUSTC_BOOTSTRAP) in its own target directory; `--cfg cbindgen` hides every
# module but src/capi from it (see src/lib.rs).
CBINDGEN_RUN = RUSTC_BOOTSTRAP=1 RUSTFLAGS="--cfg cbindgen" \
	CARGO_EXPAND_TARGET_DIR=$(CURDIR)/target/cbindgen \
	$(CBINDGEN) --config cbindgen.toml --crate oxvdb --quiet

all:
	$(CARGO) build --release

release:
	$(CARGO) build --release --lib

# Every test: lint, the bench harness's compile check, Rust unit/property tests, a short fuzz campaign of the .vdb reader,
# the header check, the C API tests, then the operation-by-operation comparison with
# Debian's OpenVDB, the .vdb round trips, the tools and oxvdb render against vdb_render.
test: lint bench-check rust-test fuzz-smoke header-check capi-test openvdb-test io-test \
	tools-test render-test

# Regenerates include/oxvdb.h from src/capi.
header:
	$(CBINDGEN_RUN) --output include/oxvdb.h

# Fails if the committed include/oxvdb.h differs from a fresh one.
header-check:
	@mkdir -p build
	$(CBINDGEN_RUN) --output build/oxvdb.h.fresh
	@diff -u include/oxvdb.h build/oxvdb.h.fresh || \
		{ echo "include/oxvdb.h is stale: run 'make header' and commit it"; exit 1; }

# Installs the header, liboxvdb.so(.MAJOR), liboxvdb.a, oxvdb.pc and the CMake package
# config under PREFIX (default /usr/local): `make install PREFIX=/opt/oxvdb`.
install: release
	install -d $(DESTDIR)$(PREFIX)/include $(LIBDIR)/pkgconfig $(LIBDIR)/cmake/oxvdb
	install -m 644 include/oxvdb.h $(DESTDIR)$(PREFIX)/include/oxvdb.h
	install -m 755 $(TARGET_DIR)/release/liboxvdb.so $(LIBDIR)/liboxvdb.so.$(MAJOR)
	ln -sf liboxvdb.so.$(MAJOR) $(LIBDIR)/liboxvdb.so
	install -m 644 $(TARGET_DIR)/release/liboxvdb.a $(LIBDIR)/liboxvdb.a
	sed -e 's|@PREFIX@|$(PREFIX)|' -e 's|@VERSION@|$(VERSION)|' \
		-e 's|@STATIC_LIBS@|$(STATIC_LIBS)|' packaging/oxvdb.pc.in > $(LIBDIR)/pkgconfig/oxvdb.pc
	sed -e 's|@VERSION@|$(VERSION)|' -e 's|@MAJOR@|$(MAJOR)|' \
		-e 's|@STATIC_LIBS_CMAKE@|$(subst $() ,;,$(STATIC_LIBS))|' \
		packaging/oxvdbConfig.cmake.in > $(LIBDIR)/cmake/oxvdb/oxvdbConfig.cmake
	sed -e 's|@VERSION@|$(VERSION)|' -e 's|@MAJOR@|$(MAJOR)|' \
		packaging/oxvdbConfigVersion.cmake.in > $(LIBDIR)/cmake/oxvdb/oxvdbConfigVersion.cmake

# Installs into build/prefix, then builds the C and C++ tests against that install
# (pkg-config and CMake, never target/) and runs them under ASan+UBSan and valgrind.
capi-test:
	$(MAKE) install PREFIX=$(CURDIR)/build/prefix
	$(MAKE) -C capi-tests PREFIX=$(CURDIR)/build/prefix

lint:
	$(CARGO) fmt --check
	$(CARGO) clippy --all-targets -- -D warnings

# bench-compare parses and its native crate passes clippy (bench-compare/Makefile).
bench-check:
	$(MAKE) -C bench-compare check

# The benches are not built here: lint's clippy --all-targets already checks them.
rust-test:
	$(CARGO) test

include mk/openvdb.mk
include mk/io.mk
include mk/tools.mk
include mk/render.mk
include mk/sanitize.mk
include mk/fuzz.mk
