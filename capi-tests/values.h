/* Test values shared by the per-type C tests: make_S(i) is the i-th test value of value
 * type S, eq_S compares two, expect_S(on, v) is what a read returns for a voxel with
 * state `on` holding v (mask grids read their state), is_mask_S tells mask grids; and
 * xyz() makes a coordinate. C99; everything static inline, so that a program may use
 * part of it. */
#ifndef OXVDB_TEST_VALUES_H
#define OXVDB_TEST_VALUES_H

#include <stdbool.h>
#include <stdint.h>

#include <oxvdb.h>

#define PLAIN_TYPE(S, V, MAKE)                                        \
  static inline V make_##S(int i) { return (V)(MAKE); }              \
  static inline int eq_##S(V a, V b) { return a == b; }              \
  static inline V expect_##S(bool on, V v) { (void)on; return v; }   \
  enum { is_mask_##S = 0 };

PLAIN_TYPE(f32, float, (float)i * 0.5f)
PLAIN_TYPE(f64, double, (double)i * 0.25)
PLAIN_TYPE(i32, int32_t, i * 3)
PLAIN_TYPE(i64, int64_t, (int64_t)i * 1000000007LL)
PLAIN_TYPE(bool, bool, i % 2 != 0)

static inline oxvdb_vec3f make_vec3f(int i) {
  oxvdb_vec3f v;
  v.x = (float)i;
  v.y = (float)-i;
  v.z = (float)i * 0.25f;
  return v;
}
static inline int eq_vec3f(oxvdb_vec3f a, oxvdb_vec3f b) {
  return a.x == b.x && a.y == b.y && a.z == b.z;
}
static inline oxvdb_vec3f expect_vec3f(bool on, oxvdb_vec3f v) { (void)on; return v; }
enum { is_mask_vec3f = 0 };

static inline bool make_mask(int i) { (void)i; return true; }
static inline int eq_mask(bool a, bool b) { return a == b; }
static inline bool expect_mask(bool on, bool v) { (void)v; return on; }
enum { is_mask_mask = 1 };

static inline oxvdb_coord xyz(int32_t x, int32_t y, int32_t z) {
  oxvdb_coord c;
  c.x = x;
  c.y = y;
  c.z = z;
  return c;
}

#endif
