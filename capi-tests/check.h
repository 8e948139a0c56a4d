/* Test helpers shared by the C and C++ programs: every check counts, the first
 * failure prints where and why and exits non-zero. */
#ifndef OXVDB_CHECK_H
#define OXVDB_CHECK_H

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <oxvdb.h>

static long checks_passed = 0;

#define CHECK(cond)                                                          \
  do {                                                                       \
    if (!(cond)) {                                                           \
      fprintf(stderr, "%s:%d: CHECK failed: %s\n", __FILE__, __LINE__, #cond); \
      exit(1);                                                               \
    }                                                                        \
    checks_passed++;                                                         \
  } while (0)

/* The call returns `want`; a failure must leave a message behind. */
#define EXPECT_STATUS(want, call)                                            \
  do {                                                                       \
    oxvdb_status got_ = (call);                                              \
    if (got_ != (oxvdb_status)(want)) {                                      \
      fprintf(stderr, "%s:%d: %s returned %s (want %s): %s\n", __FILE__,     \
              __LINE__, #call, oxvdb_status_name(got_),                      \
              oxvdb_status_name(want), oxvdb_last_error_message());          \
      exit(1);                                                               \
    }                                                                        \
    if (got_ != OXVDB_STATUS_OK && oxvdb_last_error_message()[0] == '\0') {  \
      fprintf(stderr, "%s:%d: %s failed without a message\n", __FILE__,      \
              __LINE__, #call);                                              \
      exit(1);                                                               \
    }                                                                        \
    checks_passed++;                                                         \
  } while (0)

#define OK(call) EXPECT_STATUS(OXVDB_STATUS_OK, call)

#define CHECK_ERROR_MENTIONS(text)                                           \
  CHECK(strstr(oxvdb_last_error_message(), (text)) != NULL)

#endif
