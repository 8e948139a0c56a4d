# The C and C++ tests, built against an installed oxvdb (`make capi-test` at the top
# installs into build/prefix first): pkg-config and CMake find it under PREFIX, never
# in target/. `make` builds and runs everything (run.sh); `make bench` runs the bench.
PREFIX ?= $(abspath ../build/prefix)
B := build
PKG := PKG_CONFIG_PATH=$(PREFIX)/lib/pkgconfig pkg-config 2>/dev/null
OXVDB_CFLAGS := $(shell $(PKG) --cflags oxvdb)
OXVDB_LIBS := $(shell $(PKG) --libs oxvdb)
OXVDB_LIBDIR := $(shell $(PKG) --variable=libdir oxvdb)
ifeq ($(OXVDB_LIBDIR),)
$(error no oxvdb.pc under $(PREFIX)/lib/pkgconfig: run `make capi-test` at the top, or `make install PREFIX=...` and pass PREFIX)
endif
# The static library by file name, plus what it needs (Libs.private).
OXVDB_STATIC := $(OXVDB_LIBDIR)/liboxvdb.a \
	$(filter-out -loxvdb -L%,$(shell $(PKG) --static --libs oxvdb))
RPATH := -Wl,-rpath,$(OXVDB_LIBDIR)
WARN := -Wall -Wextra -Werror -pedantic
C99 := -std=c99 $(WARN)
CXX17 := -std=c++17 $(WARN)
SAN := -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
DEPS := $(PREFIX)/include/oxvdb.h $(OXVDB_LIBDIR)/liboxvdb.so.0 check.h values.h Makefile

PROGRAMS := test_api_asan test_api test_threads_asan test_threads test_file_asan test_file \
	test_tools_asan test_tools test_rays_asan test_rays test_misuse_asan test_inline_asan \
	test_inline test_cpp_asan test_cpp smoke_static header_c99.o header_cpp17.o

.PHONY: all run bench cmake
all: $(addprefix $(B)/,$(PROGRAMS)) cmake
	PREFIX=$(PREFIX) B=$(B) CC=$(CC) CXX=$(CXX) OXVDB_CFLAGS="$(OXVDB_CFLAGS)" ./run.sh

$(B):
	mkdir -p $@

$(B)/%_asan: %.c $(DEPS) | $(B)
	$(CC) $(C99) -O1 -g $(SAN) $(OXVDB_CFLAGS) $< -o $@ $(OXVDB_LIBS) $(RPATH) -lm -pthread
$(B)/%: %.c $(DEPS) | $(B)
	$(CC) $(C99) -O1 -g $(OXVDB_CFLAGS) $< -o $@ $(OXVDB_LIBS) $(RPATH) -lm -pthread
# The misuse sweep: its cases are generated from the installed header at build time, so
# they always match the library under test (gen_misuse.py fails on a function it cannot
# classify).
$(B)/misuse_cases.h: gen_misuse.py $(PREFIX)/include/oxvdb.h | $(B)
	python3 gen_misuse.py $(PREFIX)/include/oxvdb.h $@
$(B)/test_misuse_asan: test_misuse.c $(B)/misuse_cases.h $(DEPS) | $(B)
	$(CC) $(C99) -O1 -g $(SAN) -I$(B) $(OXVDB_CFLAGS) $< -o $@ $(OXVDB_LIBS) $(RPATH)
$(B)/test_cpp_asan: test_cpp.cpp $(DEPS) | $(B)
	$(CXX) $(CXX17) -O1 -g $(SAN) $(OXVDB_CFLAGS) $< -o $@ $(OXVDB_LIBS) $(RPATH) -pthread
$(B)/test_cpp: test_cpp.cpp $(DEPS) | $(B)
	$(CXX) $(CXX17) -O1 -g $(OXVDB_CFLAGS) $< -o $@ $(OXVDB_LIBS) $(RPATH) -pthread
$(B)/smoke_static: smoke.c $(DEPS) | $(B)
	$(CC) $(C99) -O1 $(OXVDB_CFLAGS) $< -o $@ $(OXVDB_STATIC)
$(B)/header_c99.o: header_alone.c $(DEPS) | $(B)
	$(CC) $(C99) $(OXVDB_CFLAGS) -c $< -o $@
$(B)/header_cpp17.o: header_alone.cpp $(DEPS) | $(B)
	$(CXX) $(CXX17) $(OXVDB_CFLAGS) -c $< -o $@

# find_package(oxvdb) with the shared and the static imported target.
cmake: | $(B)
	cmake -S cmake -B $(B)/cmake -DCMAKE_PREFIX_PATH=$(PREFIX) -DCMAKE_BUILD_TYPE=Release \
		-DCMAKE_C_FLAGS="$(C99)" > $(B)/cmake.log
	cmake --build $(B)/cmake >> $(B)/cmake.log

bench: $(B)/bench
	$(B)/bench
$(B)/bench: bench.c $(DEPS) | $(B)
	$(CC) $(C99) -O2 -march=native $(OXVDB_CFLAGS) $< -o $@ $(OXVDB_LIBS) $(RPATH) -lm
