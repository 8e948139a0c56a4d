# bench-compare: OpenVDB vs oxvdb (C API) side-by-side benchmark.
#   make            # install liboxvdb into PREFIX, build, run default (R=100)
#   make full       # full-size run (R=300, 10^7 inserts): results/full.{json,md,png}
#   make build      # just build the binary
# The program compiles and links against the *installed* library via pkg-config.
PREFIX  ?= $(abspath ../build/prefix)
CXX     ?= g++
CXXFLAGS ?= -std=c++17 -O3 -march=native -DNDEBUG
PKG     = PKG_CONFIG_PATH=$(PREFIX)/lib/pkgconfig pkg-config
OX_CFLAGS = $(shell $(PKG) --cflags oxvdb)
OX_LIBS   = $(shell $(PKG) --libs oxvdb)
BIN     = build/bench_compare
# oxvdb is compiled for the same CPU as the C++ side (-march=native): liboxvdb in its own
# target dir (so the flags do not force rebuilds elsewhere), native/ and plot/ alike.
BENCH_RUSTFLAGS ?= -C target-cpu=native
CARGO_BENCH = RUSTFLAGS="$(BENCH_RUSTFLAGS)" cargo
ARGS    ?=
# NATIVE=1 (default): also build bench-compare/native (Rust staticlib, the engine itself)
# and add "native" rows. NATIVE=0 leaves them out.
NATIVE  ?= 1
NATIVE_LIB = native/target/release/liboxbn.a
ifeq ($(NATIVE),1)
NATIVE_DEFS = -DOXBN_NATIVE
NATIVE_OBJ  = build/oxbn.o
NATIVE_LINK = $(NATIVE_OBJ) -ldl -lm
NATIVE_DEP  = $(NATIVE_OBJ)
endif

# OpenVDB's level-set tools (openvdb_local.cpp) and its level-set ray tracer
# (openvdb_local_ray.cpp) compiled here with CXXFLAGS, for the "compiled here" column of
# the tool rows and of render_diffuse: Debian's libopenvdb.so holds them pre-instantiated
# for generic x86-64. Several minutes of compile (the tools), so each translation unit is
# built once and kept under build/ (it depends only on its source, the header and the
# flags). The version script keeps only ovl_* global, so its template copies and the
# library's never replace each other.
OVL_LIB = build/libovlocal.so
OVL_OBJS = build/ovl_tools.o build/ovl_ray.o

# The PNG bar chart of the ratios (plot/, a small Rust binary; shares native's target dir).
PLOT    = native/target/release/bench-plot

.PHONY: all run full build check install-lib native-lib plot-bin clean FORCE
all: run

# What the test command checks of the harness without building it (a bench that does not
# compile is otherwise found only by whoever runs it next): the C++ sources parse and
# type-check against the source header and OpenVDB's, and the native crate passes clippy.
check:
	$(CXX) $(CXXFLAGS) $(NATIVE_DEFS) -I../include -fsyntax-only bench_compare.cpp
	$(CXX) $(CXXFLAGS) -fsyntax-only openvdb_local.cpp
	$(CXX) $(CXXFLAGS) -fsyntax-only openvdb_local_ray.cpp
	cargo clippy --manifest-path native/Cargo.toml --target-dir native/target -- -D warnings

install-lib:
	RUSTFLAGS="$(BENCH_RUSTFLAGS)" CARGO_TARGET_DIR=$(abspath build/cargo) \
	  $(MAKE) -C .. install PREFIX=$(PREFIX)

native-lib:
	$(CARGO_BENCH) build --release --manifest-path native/Cargo.toml --target-dir native/target

# The staticlib embeds the whole engine, C API included. So that every oxvdb_* call of
# the benchmark binds to the installed liboxvdb.so, the staticlib is first partially
# linked (only what the oxbn_* entry points need) and every symbol but oxbn_* is made
# local; the check after linking fails the build if the executable still exports a
# global oxvdb_* definition of its own.
plot-bin:
	$(CARGO_BENCH) build --release --manifest-path plot/Cargo.toml --target-dir native/target

$(NATIVE_OBJ): native-lib
	@mkdir -p build
	ld -r $$(readelf -sW $(NATIVE_LIB) | awk '$$5=="GLOBAL" && $$7!="UND" && $$8 ~ /^oxbn_/ {print "-u " $$8}' | sort -u) \
	  $(NATIVE_LIB) -o build/oxbn_part.o
	objcopy -w --keep-global-symbol='oxbn_*' build/oxbn_part.o $@
	rm -f build/oxbn_part.o

build/ovl_flags: FORCE
	@mkdir -p build
	@echo '$(CXX) $(CXXFLAGS)' | cmp -s - $@ || echo '$(CXX) $(CXXFLAGS)' > $@

build/ovl_tools.o: openvdb_local.cpp openvdb_local.h build/ovl_flags
	$(CXX) $(CXXFLAGS) -fPIC -c openvdb_local.cpp -o $@

build/ovl_ray.o: openvdb_local_ray.cpp openvdb_local.h build/ovl_flags
	$(CXX) $(CXXFLAGS) -fPIC -c openvdb_local_ray.cpp -o $@

$(OVL_LIB): $(OVL_OBJS) openvdb_local.map
	$(CXX) $(CXXFLAGS) -fPIC -shared $(OVL_OBJS) -o $@ \
	  -Wl,-soname,libovlocal.so -Wl,--version-script=openvdb_local.map -Wl,-Bsymbolic \
	  -lopenvdb -ltbb

$(BIN): bench_compare.cpp openvdb_local.h install-lib $(NATIVE_DEP) $(OVL_LIB)
	@mkdir -p build
	$(CXX) $(CXXFLAGS) $(NATIVE_DEFS) -DBENCH_CXXFLAGS='"$(CXX) $(CXXFLAGS)"' \
	  -DBENCH_RUSTFLAGS='"RUSTFLAGS=$(BENCH_RUSTFLAGS)"' $(OX_CFLAGS) \
	  bench_compare.cpp -o $@ $(OX_LIBS) -Wl,-rpath,$(PREFIX)/lib $(OVL_LIB) \
	  -Wl,-rpath,$(abspath build) -lopenvdb -ltbb $(NATIVE_LINK) -lpthread
	@if readelf -sW $@ | awk '$$5!="LOCAL" && $$7!="UND" && $$8 ~ /^oxvdb_/' | grep -q .; then \
	  echo "error: $@ defines oxvdb_* itself instead of using liboxvdb.so"; exit 1; fi

build: $(BIN)

run: $(BIN) plot-bin
	@mkdir -p results
	./$(BIN) --out results $(ARGS)
	./$(PLOT) results/latest.json results/latest.png

full: $(BIN) plot-bin
	@mkdir -p results
	./$(BIN) --full --name full --out results $(ARGS)
	./$(PLOT) results/full.json results/full.png

clean:
	rm -rf build native/target
