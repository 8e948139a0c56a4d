# The .vdb I/O round trips through Debian's OpenVDB (issue 6): `make io-test`.
# Builds capi-tests/io's C++17 programs against OpenVDB, builds the oxvdb tool, then
# runs capi-tests/io/run.sh (OpenVDB writes, oxvdb reads and copies, OpenVDB reads the
# copies back, vdb_print checks them). Included from the top-level Makefile.
IO_BUILD := build/io
IO_CXX ?= g++
IO_CXXFLAGS ?= -std=c++17 -O2 -Wall -Wextra
IO_LIBS := -lopenvdb -ltbb -lImath -lpthread
IO_SRC := capi-tests/io
IO_OXVDB ?= $(TARGET_DIR)/debug/oxvdb

.PHONY: io-test io-programs

io-programs: $(IO_BUILD)/io_gen $(IO_BUILD)/io_check

$(IO_BUILD)/%.o: $(IO_SRC)/%.cpp
	@mkdir -p $(IO_BUILD)
	$(IO_CXX) $(IO_CXXFLAGS) -c $< -o $@

$(IO_BUILD)/io_gen: $(IO_BUILD)/io_gen.o
	$(IO_CXX) $< -o $@ $(IO_LIBS)

$(IO_BUILD)/io_check: $(IO_BUILD)/io_check.o
	$(IO_CXX) $< -o $@ $(IO_LIBS)

io-test: io-programs
	$(CARGO) build --bin oxvdb
	OXVDB=$(IO_OXVDB) IO_GEN=$(IO_BUILD)/io_gen IO_CHECK=$(IO_BUILD)/io_check \
		CARGO="$(CARGO)" $(IO_SRC)/run.sh $(IO_BUILD)
