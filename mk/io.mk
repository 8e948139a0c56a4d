# The .vdb I/O round trips through Debian's OpenVDB (issue 6): `make io-test`.
# Builds capi-tests/io's C++17 programs against OpenVDB and its C99 program io_capi
# against the oxvdb install in build/prefix (pkg-config, with ASan+UBSan; the install
# rule is mk/openvdb.mk's), builds the oxvdb tool, then runs capi-tests/io/run.sh
# (OpenVDB writes, oxvdb reads and copies through the tool and the C API, OpenVDB reads
# the copies back, vdb_print checks them). Included after mk/openvdb.mk.
IO_BUILD := build/io
IO_CXX ?= g++
IO_CXXFLAGS ?= -std=c++17 -O2 -Wall -Wextra
IO_LIBS := -lopenvdb -ltbb -lImath -lpthread
IO_SRC := capi-tests/io
IO_OXVDB ?= $(TARGET_DIR)/debug/oxvdb

IO_CC ?= cc
IO_CFLAGS ?= -std=c99 -O1 -g -Wall -Wextra -Werror -pedantic \
	-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer

.PHONY: io-test io-programs

io-programs: $(IO_BUILD)/io_gen $(IO_BUILD)/io_check $(IO_BUILD)/io_capi

$(IO_BUILD)/%.o: $(IO_SRC)/%.cpp
	@mkdir -p $(IO_BUILD)
	$(IO_CXX) $(IO_CXXFLAGS) -c $< -o $@

$(IO_BUILD)/io_gen: $(IO_BUILD)/io_gen.o
	$(IO_CXX) $< -o $@ $(IO_LIBS)

$(IO_BUILD)/io_check: $(IO_BUILD)/io_check.o
	$(IO_CXX) $< -o $@ $(IO_LIBS)

# Relinked after every install, against the installed library (as vdb_compare).
$(IO_BUILD)/io_capi: $(IO_SRC)/io_capi.c include/oxvdb.h mk/io.mk openvdb-install
	@mkdir -p $(IO_BUILD)
	$(IO_CC) $(IO_CFLAGS) $(VDBT_OXVDB_CFLAGS) $< -o $@ $(VDBT_OXVDB_LIBS)

io-test: io-programs
	$(CARGO) build --bin oxvdb
	OXVDB=$(IO_OXVDB) IO_GEN=$(IO_BUILD)/io_gen IO_CHECK=$(IO_BUILD)/io_check \
		IO_CAPI=$(IO_BUILD)/io_capi CARGO="$(CARGO)" $(IO_SRC)/run.sh $(IO_BUILD)
