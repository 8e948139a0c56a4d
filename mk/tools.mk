# oxvdb's tools against the same tools of Debian's OpenVDB (issue 5): `make tools-test`.
# Builds every capi-tests/tools/*.cpp (one translation unit per tool family; `make -j2`
# compiles them in parallel) against the installed oxvdb (build/prefix, as
# mk/openvdb.mk installs it) and OpenVDB, links them into build/tools/tools_compare
# and runs it. Included from the top-level Makefile, after mk/openvdb.mk.
#
#   build/tools/tools_compare csg      only the tests whose name contains "csg"
TOOLS_B := build/tools
TOOLS_SRC := capi-tests/tools
TOOLS_OBJS := $(patsubst $(TOOLS_SRC)/%.cpp,$(TOOLS_B)/%.o,$(wildcard $(TOOLS_SRC)/*.cpp))
TOOLS_DEPS := $(TOOLS_SRC)/bridge.h $(VDBT_SRC)/compare.h include/oxvdb.h mk/tools.mk

.PHONY: tools-test tools-build

tools-test: $(TOOLS_B)/tools_compare
	$(TOOLS_B)/tools_compare

tools-build: $(TOOLS_B)/tools_compare

$(TOOLS_B):
	mkdir -p $@

$(TOOLS_B)/%.o: $(TOOLS_SRC)/%.cpp $(TOOLS_DEPS) | openvdb-install $(TOOLS_B)
	$(VDBT_CXX) $(VDBT_CXXFLAGS) $(VDBT_OXVDB_CFLAGS) -c $< -o $@

$(TOOLS_B)/tools_compare: $(TOOLS_OBJS) openvdb-install
	$(VDBT_CXX) $(TOOLS_OBJS) -o $@ $(VDBT_OXVDB_LIBS) $(VDBT_OPENVDB_LIBS) -pthread
