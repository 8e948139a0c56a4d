#!/usr/bin/env bash
# Runs the C API tests built by the Makefile and prints "capi-tests: N passed, M failed".
set -uo pipefail
cd "$(dirname "$0")"
: "${PREFIX:?}" "${B:=build}" "${CC:=cc}" "${CXX:=c++}"
LIB="$PREFIX/lib"
HEADER="$PREFIX/include/oxvdb.h"
passed=0
failed=0

step() { # step NAME COMMAND...: runs one test, output in $B/NAME.log
  local name=$1; shift
  if "$@" > "$B/$name.log" 2>&1; then
    passed=$((passed + 1)); echo "ok   $name"
  else
    failed=$((failed + 1)); echo "FAIL $name (log: capi-tests/$B/$name.log)"; tail -n 30 "$B/$name.log"
  fi
}

symbols() {
  local exported header used missing
  exported=$(nm -D --defined-only "$LIB/liboxvdb.so" | awk 'NF == 3 {print $3}' | sort -u)
  echo "$exported" | grep -v '^oxvdb_' && { echo "^ exported without the oxvdb_ prefix"; return 1; }
  readelf -d "$LIB/liboxvdb.so" | grep -q 'SONAME.*\[liboxvdb\.so\.0\]' || { echo "no soname liboxvdb.so.0"; return 1; }
  [ -L "$LIB/liboxvdb.so" ] && [ -f "$LIB/liboxvdb.so.0" ] && [ -f "$LIB/liboxvdb.a" ] || { echo "libraries missing"; return 1; }
  # Every function the header declares is exported, and nothing else is, except the
  # header's own static inline functions.
  inline=$(grep -oE '^static inline [^(]*\boxvdb_[a-z0-9_]+\(' "$HEADER" | grep -oE 'oxvdb_[a-z0-9_]+\($' \
    | tr -d '(' | sort -u)
  header=$(grep -oE '\boxvdb_[a-z0-9_]+\(' "$HEADER" | tr -d '(' | sort -u | comm -23 - <(echo "$inline"))
  diff <(echo "$header") <(echo "$exported") || { echo "header (<) and exports (>) differ"; return 1; }
  # Everything the header defines carries the prefix (callback typedefs included).
  grep -E '^(#define|typedef|\}|enum) ' "$HEADER" | grep -vE '^(#define|typedef [a-z0-9_ ]+|typedef struct [a-z0-9_]+|\}|enum) (oxvdb_|OXVDB_)|^typedef [a-z0-9_ ]+\(\*oxvdb_|^typedef (struct|union) \{$|^\}  //' \
    && { echo "^ header names without the prefix"; return 1; }
  # The tests call every export and inline function (preprocessed with the header hidden
  # by its guards): these
  # programs, or the OpenVDB comparisons of the tools (tools/, run by make tools-test).
  used=$({ $CC -E -DOXVDB_H -DOXVDB_INLINE_H $OXVDB_CFLAGS test_api.c test_threads.c test_file.c test_tools.c test_rays.c test_inline.c smoke.c
           $CXX -E -DOXVDB_H -DOXVDB_INLINE_H $OXVDB_CFLAGS test_cpp.cpp
           for t in tools/*.cpp; do $CXX -std=c++17 -E -DOXVDB_H -DOXVDB_INLINE_H $OXVDB_CFLAGS "$t"; done; } \
    | grep -oE '\boxvdb_[a-z0-9_]+' | sort -u)
  missing=$(comm -23 <(sort -u <(echo "$exported") <(echo "$inline")) <(echo "$used"))
  [ -z "$missing" ] || { echo "exports or inline functions no test calls:"; echo "$missing"; return 1; }
  echo "$(echo "$exported" | wc -l) exports and $(echo "$inline" | wc -l) inline functions," \
    "all prefixed, all declared, all called by the tests"
}

asan() { ASAN_OPTIONS=detect_leaks=1:halt_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 "$@"; }
memcheck() {
  valgrind -q --error-exitcode=99 --suppressions=valgrind.supp --leak-check=full \
    --show-leak-kinds=definite,indirect,possible \
    --errors-for-leak-kinds=definite,indirect,possible "$@"
}
# The threaded test's races under helgrind, at a small size (helgrind runs it about 100x
# slower; make tsan runs the full size under ThreadSanitizer). Helgrind sees pthread and
# glibc synchronisation but not Rust's atomics or std's futex locks: helgrind.supp lists
# what that hides and why; nothing else is suppressed.
helgrind() { valgrind -q --tool=helgrind --error-exitcode=98 --suppressions=helgrind.supp "$@"; }

step symbols symbols
step header_c99_cpp17 test -f "$B/header_c99.o" -a -f "$B/header_cpp17.o"
step test_api_asan asan "$B/test_api_asan" 1000000
step test_threads_asan asan "$B/test_threads_asan"
step test_file_asan asan "$B/test_file_asan" "$B"
step test_tools_asan asan "$B/test_tools_asan"
step test_rays_asan asan "$B/test_rays_asan"
step test_cpp_asan asan "$B/test_cpp_asan"
step test_misuse_asan asan "$B/test_misuse_asan" "$B"
step test_inline_asan asan "$B/test_inline_asan"
step test_api_valgrind memcheck "$B/test_api"
step test_threads_valgrind memcheck "$B/test_threads"
step test_threads_helgrind helgrind "$B/test_threads" 12
step test_file_valgrind memcheck "$B/test_file" "$B"
step test_tools_valgrind memcheck "$B/test_tools"
step test_rays_valgrind memcheck "$B/test_rays"
step test_cpp_valgrind memcheck "$B/test_cpp"
step test_inline_valgrind memcheck "$B/test_inline"
# 10^7 accessors made and freed (and grids and iterators among them) with resident
# memory flat within 4 MiB; unsanitized, since ASan's and valgrind's quarantines of
# freed blocks grow by design (their runs above make fewer and check every access).
step test_api_handles "$B/test_api" 10000000 4096
step smoke_static "$B/smoke_static"
step smoke_cmake_shared "$B/cmake/smoke_cmake_shared"
step smoke_cmake_static "$B/cmake/smoke_cmake_static"
echo "capi-tests: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
