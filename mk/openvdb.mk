# oxvdb against Debian's OpenVDB, operation by operation (issue 4, correctness):
# `make openvdb-test`. Installs oxvdb into build/prefix, builds capi-tests/openvdb's
# C++17 harness (two translation units: `make -j2` compiles them together) against that
# install (pkg-config, never target/) and OpenVDB, checks that the harness catches a
# planted mismatch, then runs the comparison sweep.
# Included from the top-level Makefile.
#
#   make openvdb-test OXVDB_SEEDS=20           more seeds per value type (default 2)
#   build/openvdb/vdb_compare --type f32 --seed 7 --seeds 1     one run, reproduced
#   build/openvdb/vdb_compare --strict         also fail on the known differences
#
# OXVDB_SEED, OXVDB_SEEDS, OXVDB_BATCHES and OXVDB_OPS set the sweep (see
# capi-tests/openvdb/compare.h); they pass through the environment.
VDBT_PREFIX := $(CURDIR)/build/prefix
VDBT_B := build/openvdb
VDBT_SRC := capi-tests/openvdb
VDBT_CXX ?= g++
VDBT_CXXFLAGS ?= -std=c++17 -O2 -Wall -Wextra -Werror
VDBT_PKG = PKG_CONFIG_PATH=$(VDBT_PREFIX)/lib/pkgconfig pkg-config
# Evaluated when the recipes run, i.e. after the install.
VDBT_OXVDB_CFLAGS = $(shell $(VDBT_PKG) --cflags oxvdb)
VDBT_OXVDB_LIBS = $(shell $(VDBT_PKG) --libs oxvdb) \
	-Wl,-rpath,$(shell $(VDBT_PKG) --variable=libdir oxvdb)
# OpenVDB 10's headers use Imath's half; -lopenvdb alone leaves it unresolved.
VDBT_OPENVDB_LIBS ?= -lopenvdb -ltbb $(shell pkg-config --libs Imath 2>/dev/null || echo -lImath-3_1)
VDBT_OBJS := $(VDBT_B)/vdb_compare.o $(VDBT_B)/types_b.o
VDBT_DEPS := $(VDBT_SRC)/compare.h include/oxvdb.h mk/openvdb.mk

.PHONY: openvdb-test openvdb-build openvdb-install

openvdb-test: $(VDBT_B)/vdb_compare
	@echo "vdb_compare self-test: one oxvdb value perturbed (--plant), the run must fail"
	@if $(VDBT_B)/vdb_compare --plant --type f32 --seeds 1 --batches 2 \
			> $(VDBT_B)/plant.log 2>&1; then \
		cat $(VDBT_B)/plant.log; echo "FAIL vdb_compare missed the planted mismatch"; exit 1; \
	elif grep -q '^FAIL .*MISMATCH' $(VDBT_B)/plant.log && \
			grep -q 'PLANT: oxvdb-only change' $(VDBT_B)/plant.log; then \
		echo "ok   planted mismatch caught and shrunk (log: $(VDBT_B)/plant.log)"; \
	else \
		cat $(VDBT_B)/plant.log; echo "FAIL vdb_compare failed without reporting the plant"; \
		exit 1; \
	fi
	$(VDBT_B)/vdb_compare

openvdb-build: $(VDBT_B)/vdb_compare

openvdb-install:
	$(MAKE) install PREFIX=$(VDBT_PREFIX)

$(VDBT_B):
	mkdir -p $@

# The objects need the install only to exist (order-only: the install rewrites the
# header each time; they depend on the source header, of which it is a copy). The
# program is relinked after every install, against the installed library.
$(VDBT_B)/vdb_compare.o: $(VDBT_SRC)/vdb_compare.cpp $(VDBT_DEPS) | openvdb-install $(VDBT_B)
	$(VDBT_CXX) $(VDBT_CXXFLAGS) $(VDBT_OXVDB_CFLAGS) -c $< -o $@
$(VDBT_B)/types_b.o: $(VDBT_SRC)/types_b.cpp $(VDBT_DEPS) | openvdb-install $(VDBT_B)
	$(VDBT_CXX) $(VDBT_CXXFLAGS) $(VDBT_OXVDB_CFLAGS) -c $< -o $@

$(VDBT_B)/vdb_compare: $(VDBT_OBJS) openvdb-install
	$(VDBT_CXX) $(VDBT_OBJS) -o $@ $(VDBT_OXVDB_LIBS) $(VDBT_OPENVDB_LIBS) -pthread
