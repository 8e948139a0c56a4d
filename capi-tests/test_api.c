/* The C API end to end, once per value type: every exported function, its results
 * checked against values computed from the same deterministic inputs, and its error
 * paths (NULL, wrong handle type, freed handles, stale iterators, bad enums, bad
 * boxes and levels), then handle reclamation: `test_api [N [KIB]]` makes and frees N
 * accessors (20000 by default; grids and value iterators among them) and, given KIB,
 * checks that resident memory grew by at most KIB KiB. Built as C99 with -Wall -Wextra
 * -Werror -pedantic and run under ASan+UBSan and valgrind. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdint.h>
#include <unistd.h>

#include "check.h"
#include "values.h"

static oxvdb_bbox box(oxvdb_coord lo, oxvdb_coord hi) {
  oxvdb_bbox b;
  b.min = lo;
  b.max = hi;
  return b;
}

static oxvdb_vec3d vec3d(double x, double y, double z) {
  oxvdb_vec3d v;
  v.x = x;
  v.y = y;
  v.z = z;
  return v;
}

static int coord_eq(oxvdb_coord a, oxvdb_coord b) {
  return a.x == b.x && a.y == b.y && a.z == b.z;
}

/* Bit i of a leaf's 8-word mask. */
static int bit(const uint64_t *words, int i) { return (int)(words[i >> 6] >> (i & 63) & 1u); }

#define NPTS 5
static const int32_t PTS[NPTS][3] = {
    {0, 0, 0}, {1, 2, 3}, {-1, -1, -1}, {1000000, -2000000, 3}, {2147483647, -2147483647 - 1, 5}};
#define PT(i) xyz(PTS[i][0], PTS[i][1], PTS[i][2])
#define NBATCH 100
static const oxvdb_coord stencil_offsets[5] = {{0, 0, 0}, {1, 0, 1}, {-1, 0, -1}, {2, 0, 2}, {0, 0, 1}};

/* One suite per value type S with C value type V. */
#define DEFINE_SUITE(S, V)                                                              \
  static void suite_##S(void) {                                                        \
    oxvdb_grid_##S *g = NULL, *g2 = NULL;                                               \
    oxvdb_accessor_##S *acc = NULL;                                                     \
    oxvdb_value_iter_##S *it = NULL;                                                    \
    oxvdb_leaf_cursor_##S *cur = NULL;                                                  \
    oxvdb_value_item_##S item;                                                          \
    oxvdb_leaf_##S leaf;                                                                \
    oxvdb_coord coords[NBATCH], off[NBATCH / 2], chunk_coords[7];                       \
    V values[NBATCH], got[NBATCH], chunk_values[7];                                     \
    uint32_t dims[7], levels[7];                                                        \
    bool actives[7];                                                                    \
    oxvdb_value_iter_##S *ref = NULL;                                                   \
    const V bg = make_##S(0);                                                           \
    V v;                                                                                \
    bool on, found;                                                                     \
    uint64_t n, active, leaves;                                                         \
    size_t count, total, k, tiles;                                                      \
    oxvdb_bbox bb;                                                                      \
    oxvdb_vec3d w;                                                                      \
    oxvdb_mat34 m, m2;                                                                  \
    char name[16];                                                                      \
    size_t len;                                                                         \
    int64_t i64v;                                                                       \
    double dv;                                                                          \
    bool bv;                                                                            \
    uint32_t type;                                                                      \
    int i;                                                                              \
    uint64_t junk[4] = {0, 0, 0, 0};                                                    \
                                                                                        \
    /* ---- an empty grid ---- */                                                      \
    OK(oxvdb_grid_##S##_new(bg, &g));                                                   \
    CHECK(g != NULL);                                                                   \
    OK(oxvdb_grid_##S##_background(g, &v));                                             \
    CHECK(eq_##S(v, expect_##S(false, bg)));                                            \
    OK(oxvdb_grid_##S##_active_voxel_count(g, &n));                                     \
    CHECK(n == 0);                                                                      \
    OK(oxvdb_grid_##S##_leaf_count(g, &n));                                             \
    CHECK(n == 0);                                                                      \
    for (i = 0; i < 3; i++) {                                                           \
      OK(oxvdb_grid_##S##_node_count(g, (uint32_t)i, &n));                              \
      CHECK(n == 0);                                                                    \
    }                                                                                   \
    OK(oxvdb_grid_##S##_node_count(g, 3, &n));                                          \
    CHECK(n == 1);                                                                      \
    n = 77;                                                                             \
    EXPECT_STATUS(OXVDB_STATUS_BAD_LEVEL, oxvdb_grid_##S##_node_count(g, 4, &n));       \
    CHECK(n == 77); /* outputs only on success */                                       \
    bb = box(xyz(9, 9, 9), xyz(9, 9, 9));                                               \
    OK(oxvdb_grid_##S##_active_bbox(g, &bb, &found));                                   \
    CHECK(!found && bb.min.x == 9);                                                     \
    OK(oxvdb_grid_##S##_mem_usage(g, &n));                                              \
    CHECK(n > 0);                                                                       \
                                                                                        \
    /* ---- voxel access ---- */                                                       \
    for (i = 0; i < NPTS; i++) OK(oxvdb_grid_##S##_set(g, PT(i), make_##S(i + 1)));     \
    for (i = 0; i < NPTS; i++) {                                                        \
      OK(oxvdb_grid_##S##_get(g, PT(i), &v));                                           \
      CHECK(eq_##S(v, make_##S(i + 1)));                                                \
      OK(oxvdb_grid_##S##_is_on(g, PT(i), &on));                                        \
      CHECK(on);                                                                        \
      on = false;                                                                       \
      OK(oxvdb_grid_##S##_probe(g, PT(i), &v, &on));                                    \
      CHECK(on && eq_##S(v, make_##S(i + 1)));                                          \
    }                                                                                   \
    OK(oxvdb_grid_##S##_probe(g, xyz(5, 5, 5), &v, &on));                               \
    CHECK(!on && eq_##S(v, expect_##S(false, bg)));                                     \
    OK(oxvdb_grid_##S##_active_voxel_count(g, &n));                                     \
    CHECK(n == NPTS);                                                                   \
    OK(oxvdb_grid_##S##_leaf_count(g, &n));                                             \
    CHECK(n == NPTS - 1); /* (0,0,0) and (1,2,3) share a leaf */                        \
    OK(oxvdb_grid_##S##_node_count(g, 0, &n));                                          \
    CHECK(n == NPTS - 1);                                                               \
    OK(oxvdb_grid_##S##_active_bbox(g, &bb, &found));                                   \
    CHECK(found);                                                                       \
    CHECK(coord_eq(bb.min, xyz(-1, -2147483647 - 1, -1)));                              \
    CHECK(coord_eq(bb.max, xyz(2147483647, 2, 5)));                                     \
    OK(oxvdb_grid_##S##_set_off(g, PT(1)));                                             \
    OK(oxvdb_grid_##S##_probe(g, PT(1), &v, &on));                                      \
    CHECK(!on && eq_##S(v, expect_##S(false, make_##S(2))));                            \
    OK(oxvdb_grid_##S##_set_active(g, PT(1), true));                                    \
    OK(oxvdb_grid_##S##_is_on(g, PT(1), &on));                                          \
    CHECK(on);                                                                          \
    OK(oxvdb_grid_##S##_set_only(g, xyz(2, 2, 2), make_##S(7)));                        \
    OK(oxvdb_grid_##S##_probe(g, xyz(2, 2, 2), &v, &on));                               \
    CHECK(!on && eq_##S(v, expect_##S(false, make_##S(7))));                            \
    OK(oxvdb_grid_##S##_active_voxel_count(g, &n));                                     \
    CHECK(n == NPTS);                                                                   \
    OK(oxvdb_grid_##S##_set_background(g, make_##S(9)));                                \
    OK(oxvdb_grid_##S##_background(g, &v));                                             \
    CHECK(eq_##S(v, expect_##S(false, make_##S(9))));                                   \
    OK(oxvdb_grid_##S##_get(g, xyz(5, 5, 5), &v)); /* inside a leaf: rewritten */       \
    CHECK(eq_##S(v, expect_##S(false, make_##S(9))));                                   \
    OK(oxvdb_grid_##S##_set_background(g, bg));                                         \
                                                                                        \
    /* ---- clone ---- */                                                              \
    OK(oxvdb_grid_##S##_clone(g, &g2));                                                 \
    OK(oxvdb_grid_##S##_set(g2, xyz(50, 50, 50), make_##S(3)));                         \
    OK(oxvdb_grid_##S##_active_voxel_count(g2, &n));                                    \
    CHECK(n == NPTS + 1);                                                               \
    OK(oxvdb_grid_##S##_active_voxel_count(g, &n));                                     \
    CHECK(n == NPTS);                                                                   \
    OK(oxvdb_grid_##S##_free(g2));                                                      \
                                                                                        \
    /* ---- batches ---- */                                                            \
    for (i = 0; i < NBATCH; i++) {                                                      \
      coords[i] = xyz(i, i * 7 % 13, -i);                                               \
      values[i] = make_##S(i);                                                          \
    }                                                                                   \
    OK(oxvdb_grid_##S##_set_batch(g, coords, values, NBATCH));                          \
    OK(oxvdb_grid_##S##_get_batch(g, coords, NBATCH, got));                             \
    for (i = 0; i < NBATCH; i++) CHECK(eq_##S(got[i], make_##S(i)));                    \
    OK(oxvdb_grid_##S##_get_batch(g, NULL, 0, NULL));                                   \
    OK(oxvdb_grid_##S##_set_batch(g, NULL, NULL, 0));                                   \
    EXPECT_STATUS(OXVDB_STATUS_NULL_POINTER, oxvdb_grid_##S##_set_batch(g, NULL, values, 3)); \
    CHECK_ERROR_MENTIONS("coords");                                                     \
    EXPECT_STATUS(OXVDB_STATUS_NULL_POINTER, oxvdb_grid_##S##_get_batch(g, coords, 3, NULL)); \
    OK(oxvdb_grid_##S##_active_voxel_count(g, &active));                                \
    CHECK(active == NPTS + NBATCH - 1); /* (0,0,0) is in both */                        \
                                                                                        \
    /* ---- transform ---- */                                                          \
    OK(oxvdb_grid_##S##_voxel_size(g, &w));                                             \
    CHECK(w.x == 1.0 && w.y == 1.0 && w.z == 1.0);                                      \
    OK(oxvdb_grid_##S##_translation(g, &w));                                            \
    CHECK(w.x == 0.0 && w.y == 0.0 && w.z == 0.0);                                      \
    OK(oxvdb_grid_##S##_set_scale_translation(g, vec3d(0.5, 0.5, 0.5), vec3d(1, 2, 3))); \
    OK(oxvdb_grid_##S##_index_to_world(g, vec3d(2, -4, 6), &w));                        \
    CHECK(w.x == 2.0 && w.y == 0.0 && w.z == 6.0);                                      \
    OK(oxvdb_grid_##S##_world_to_index(g, vec3d(2, 0, 6), &w));                         \
    CHECK(w.x == 2.0 && w.y == -4.0 && w.z == 6.0);                                     \
    OK(oxvdb_grid_##S##_voxel_size(g, &w));                                             \
    CHECK(w.x == 0.5 && w.y == 0.5 && w.z == 0.5);                                      \
    OK(oxvdb_grid_##S##_translation(g, &w));                                            \
    CHECK(w.x == 1.0 && w.y == 2.0 && w.z == 3.0);                                      \
    OK(oxvdb_grid_##S##_affine(g, &m));                                                 \
    CHECK(m.m[0][0] == 0.5 && m.m[1][1] == 0.5 && m.m[2][3] == 3.0 && m.m[0][1] == 0.0); \
    memset(&m2, 0, sizeof m2);                                                          \
    EXPECT_STATUS(OXVDB_STATUS_SINGULAR_TRANSFORM, oxvdb_grid_##S##_set_affine(g, &m2)); \
    EXPECT_STATUS(OXVDB_STATUS_SINGULAR_TRANSFORM,                                      \
                  oxvdb_grid_##S##_set_scale_translation(g, vec3d(0, 1, 1), vec3d(0, 0, 0))); \
    EXPECT_STATUS(OXVDB_STATUS_NULL_POINTER, oxvdb_grid_##S##_set_affine(g, NULL));      \
    m2.m[0][0] = 2.0; m2.m[0][1] = 1.0; m2.m[1][1] = 3.0; m2.m[2][2] = 4.0;              \
    m2.m[0][3] = -1.0;                                                                  \
    OK(oxvdb_grid_##S##_set_affine(g, &m2));                                            \
    OK(oxvdb_grid_##S##_affine(g, &m));                                                 \
    CHECK(memcmp(&m, &m2, sizeof m) == 0);                                              \
    OK(oxvdb_grid_##S##_index_to_world(g, vec3d(1, 1, 1), &w));                         \
    CHECK(w.x == 2.0 && w.y == 3.0 && w.z == 4.0);                                      \
                                                                                        \
    /* ---- name and metadata ---- */                                                  \
    OK(oxvdb_grid_##S##_name(g, name, sizeof name, &len));                              \
    CHECK(len == 0 && name[0] == '\0');                                                 \
    OK(oxvdb_grid_##S##_set_name(g, "density"));                                        \
    OK(oxvdb_grid_##S##_name(g, NULL, 0, &len));                                        \
    CHECK(len == 7);                                                                    \
    EXPECT_STATUS(OXVDB_STATUS_BUFFER_TOO_SMALL, oxvdb_grid_##S##_name(g, name, 7, &len)); \
    OK(oxvdb_grid_##S##_name(g, name, 8, &len));                                        \
    CHECK(len == 7 && strcmp(name, "density") == 0);                                    \
    EXPECT_STATUS(OXVDB_STATUS_NULL_POINTER, oxvdb_grid_##S##_name(g, NULL, 8, &len));  \
    EXPECT_STATUS(OXVDB_STATUS_NULL_POINTER, oxvdb_grid_##S##_name(g, name, 8, NULL));  \
    EXPECT_STATUS(OXVDB_STATUS_INVALID_ARGUMENT, oxvdb_grid_##S##_set_name(g, "\xff"));  \
    EXPECT_STATUS(OXVDB_STATUS_NULL_POINTER, oxvdb_grid_##S##_set_name(g, NULL));        \
    OK(oxvdb_grid_##S##_meta_set_string(g, "creator", "oxvdb"));                        \
    OK(oxvdb_grid_##S##_meta_set_int64(g, "count", -5));                                \
    OK(oxvdb_grid_##S##_meta_set_double(g, "scale", 2.5));                              \
    OK(oxvdb_grid_##S##_meta_set_bool(g, "flag", true));                                \
    OK(oxvdb_grid_##S##_meta_set_vec3d(g, "dir", vec3d(1, 2, 3)));                      \
    OK(oxvdb_grid_##S##_meta_count(g, &count));                                         \
    CHECK(count == 5);                                                                  \
    OK(oxvdb_grid_##S##_meta_get_string(g, "creator", name, sizeof name, &len));        \
    CHECK(len == 5 && strcmp(name, "oxvdb") == 0);                                      \
    EXPECT_STATUS(OXVDB_STATUS_TYPE_MISMATCH,                                           \
                  oxvdb_grid_##S##_meta_get_string(g, "count", name, sizeof name, &len)); \
    OK(oxvdb_grid_##S##_meta_get_int64(g, "count", &i64v));                             \
    CHECK(i64v == -5);                                                                  \
    OK(oxvdb_grid_##S##_meta_get_double(g, "scale", &dv));                              \
    CHECK(dv == 2.5);                                                                   \
    OK(oxvdb_grid_##S##_meta_get_bool(g, "flag", &bv));                                 \
    CHECK(bv);                                                                          \
    OK(oxvdb_grid_##S##_meta_get_vec3d(g, "dir", &w));                                  \
    CHECK(w.x == 1.0 && w.y == 2.0 && w.z == 3.0);                                      \
    OK(oxvdb_grid_##S##_meta_type(g, "dir", &type));                                    \
    CHECK(type == OXVDB_META_TYPE_VEC3D);                                               \
    OK(oxvdb_grid_##S##_meta_type(g, "creator", &type));                                \
    CHECK(type == OXVDB_META_TYPE_STRING);                                              \
    EXPECT_STATUS(OXVDB_STATUS_TYPE_MISMATCH, oxvdb_grid_##S##_meta_get_int64(g, "scale", &i64v)); \
    EXPECT_STATUS(OXVDB_STATUS_NOT_FOUND, oxvdb_grid_##S##_meta_get_double(g, "nope", &dv)); \
    EXPECT_STATUS(OXVDB_STATUS_NOT_FOUND, oxvdb_grid_##S##_meta_type(g, "nope", &type)); \
    EXPECT_STATUS(OXVDB_STATUS_INVALID_ARGUMENT,                                        \
                  oxvdb_grid_##S##_meta_set_string(g, "k", "\xc3\x28"));                \
    OK(oxvdb_grid_##S##_meta_key_at(g, 0, name, sizeof name, &len));                    \
    CHECK(len == 5 && strcmp(name, "count") == 0);                                      \
    OK(oxvdb_grid_##S##_meta_key_at(g, 4, name, sizeof name, &len));                    \
    CHECK(strcmp(name, "scale") == 0);                                                  \
    EXPECT_STATUS(OXVDB_STATUS_BUFFER_TOO_SMALL, oxvdb_grid_##S##_meta_key_at(g, 4, name, 3, &len)); \
    EXPECT_STATUS(OXVDB_STATUS_OUT_OF_RANGE,                                            \
                  oxvdb_grid_##S##_meta_key_at(g, 5, name, sizeof name, &len));         \
    OK(oxvdb_grid_##S##_meta_set_int64(g, "count", 6)); /* replaces */                  \
    OK(oxvdb_grid_##S##_meta_get_int64(g, "count", &i64v));                             \
    CHECK(i64v == 6);                                                                   \
    OK(oxvdb_grid_##S##_meta_remove(g, "flag"));                                        \
    EXPECT_STATUS(OXVDB_STATUS_NOT_FOUND, oxvdb_grid_##S##_meta_remove(g, "flag"));     \
    OK(oxvdb_grid_##S##_meta_count(g, &count));                                         \
    CHECK(count == 4);                                                                  \
                                                                                        \
    /* ---- value iterators: on, off, all; one by one and in chunks ---- */            \
    OK(oxvdb_value_iter_##S##_new(g, OXVDB_VALUE_FILTER_ON, &it));                      \
    for (total = 0;; total++) {                                                         \
      OK(oxvdb_value_iter_##S##_next(it, &item, &found));                               \
      if (!found) break;                                                                \
      OK(oxvdb_grid_##S##_probe(g, item.coord, &v, &on));                               \
      CHECK(item.active && on && item.dim == 1 && item.level == 0);                     \
      CHECK(eq_##S(item.value, v));                                                     \
    }                                                                                   \
    CHECK(total == active);                                                             \
    OK(oxvdb_value_iter_##S##_next(it, &item, &found)); /* stays at the end */           \
    CHECK(!found);                                                                      \
    OK(oxvdb_value_iter_##S##_free(it));                                                \
    OK(oxvdb_grid_##S##_leaf_count(g, &leaves));                                        \
    /* off: the inactive voxels of leaves, and the inactive (background) tiles of the \
     * internal nodes; all: both, plus the active voxels */                            \
    OK(oxvdb_value_iter_##S##_new(g, OXVDB_VALUE_FILTER_OFF, &it));                     \
    for (total = 0, tiles = 0;;) {                                                      \
      OK(oxvdb_value_iter_##S##_next(it, &item, &found));                               \
      if (!found) break;                                                                \
      CHECK(!item.active && (item.dim == 1) == (item.level == 0));                      \
      if (item.dim == 1) total++;                                                       \
      else {                                                                            \
        tiles++;                                                                        \
        CHECK(eq_##S(item.value, expect_##S(false, bg)));                               \
      }                                                                                 \
    }                                                                                   \
    CHECK(total == leaves * 512 - active && tiles > 0);                                 \
    OK(oxvdb_value_iter_##S##_free(it));                                                \
    OK(oxvdb_value_iter_##S##_new(g, OXVDB_VALUE_FILTER_ALL, &it));                     \
    for (total = 0, k = 0;;) {                                                          \
      OK(oxvdb_value_iter_##S##_next_chunk(it, 7, chunk_coords, chunk_values, dims, &count)); \
      for (i = 0; i < (int)count; i++) {                                                \
        if (dims[i] == 1) total++;                                                      \
        else k++;                                                                       \
      }                                                                                 \
      if (count < 7) break;                                                             \
    }                                                                                   \
    CHECK(total == leaves * 512 && k == tiles);                                         \
    OK(oxvdb_value_iter_##S##_free(it));                                                \
    /* next_chunk_full gives every field of next's items, and mixing next and chunks  \
     * on one iterator goes on where the last call stopped */                         \
    OK(oxvdb_value_iter_##S##_new(g, OXVDB_VALUE_FILTER_ALL, &it));                     \
    OK(oxvdb_value_iter_##S##_new(g, OXVDB_VALUE_FILTER_ALL, &ref));                    \
    for (total = 0, k = 0;; k++) {                                                      \
      if (k % 3 == 0) {                                                                 \
        OK(oxvdb_value_iter_##S##_next(it, &item, &found));                             \
        count = found ? 1 : 0;                                                          \
        if (found) {                                                                    \
          chunk_coords[0] = item.coord;                                                 \
          chunk_values[0] = item.value;                                                 \
          dims[0] = item.dim;                                                           \
          levels[0] = item.level;                                                       \
          actives[0] = item.active;                                                     \
        }                                                                               \
      } else {                                                                          \
        OK(oxvdb_value_iter_##S##_next_chunk_full(it, 7, chunk_coords, chunk_values, dims, \
                                                  levels, actives, &count));            \
      }                                                                                 \
      for (i = 0; i < (int)count; i++) {                                                \
        OK(oxvdb_value_iter_##S##_next(ref, &item, &found));                            \
        CHECK(found && coord_eq(item.coord, chunk_coords[i]));                          \
        CHECK(eq_##S(item.value, chunk_values[i]) && item.dim == dims[i]);              \
        CHECK(item.level == levels[i] && item.active == actives[i]);                    \
      }                                                                                 \
      total += count;                                                                   \
      if (count == 0) break;                                                            \
    }                                                                                   \
    CHECK(total == leaves * 512 + tiles);                                               \
    OK(oxvdb_value_iter_##S##_next(ref, &item, &found));                                \
    CHECK(!found);                                                                      \
    OK(oxvdb_value_iter_##S##_next_chunk_full(it, 7, chunk_coords, chunk_values, NULL,  \
                                              NULL, NULL, &count));                     \
    CHECK(count == 0);                                                                  \
    OK(oxvdb_value_iter_##S##_free(ref));                                               \
    OK(oxvdb_value_iter_##S##_free(it));                                                \
    OK(oxvdb_value_iter_##S##_new(g, OXVDB_VALUE_FILTER_ON, &it));                      \
    for (total = 0;;) {                                                                 \
      OK(oxvdb_value_iter_##S##_next_chunk(it, 7, chunk_coords, chunk_values, dims, &count)); \
      for (k = 0; k < count; k++) {                                                     \
        OK(oxvdb_grid_##S##_get(g, chunk_coords[k], &v));                               \
        CHECK(dims[k] == 1 && eq_##S(v, chunk_values[k]));                              \
      }                                                                                 \
      total += count;                                                                   \
      if (count < 7) break;                                                             \
    }                                                                                   \
    CHECK(total == active);                                                             \
    OK(oxvdb_value_iter_##S##_next_chunk(it, 0, NULL, NULL, NULL, &count));             \
    CHECK(count == 0);                                                                  \
    OK(oxvdb_value_iter_##S##_free(it));                                                \
    it = NULL;                                                                          \
    EXPECT_STATUS(OXVDB_STATUS_INVALID_ENUM, oxvdb_value_iter_##S##_new(g, 3, &it));    \
    CHECK(it == NULL);                                                                  \
                                                                                        \
    /* ---- leaf cursor: zero-copy values and masks ---- */                            \
    OK(oxvdb_leaf_cursor_##S##_new(g, &cur));                                           \
    OK(oxvdb_leaf_cursor_##S##_count(cur, &count));                                     \
    CHECK(count == leaves);                                                             \
    for (total = 0, k = 0;; k++) {                                                      \
      OK(oxvdb_leaf_cursor_##S##_next(cur, &leaf, &found));                             \
      if (!found) break;                                                                \
      CHECK((leaf.origin.x & 7) == 0 && (leaf.origin.y & 7) == 0 && (leaf.origin.z & 7) == 0); \
      for (i = 0; i < 512; i++) {                                                       \
        oxvdb_coord c = xyz(leaf.origin.x + (i >> 6), leaf.origin.y + (i >> 3 & 7),     \
                            leaf.origin.z + (i & 7));                                   \
        OK(oxvdb_grid_##S##_probe(g, c, &v, &on));                                      \
        CHECK(bit(leaf.value_mask, i) == (int)on);                                      \
        CHECK(leaf_value_eq_##S(&leaf, i, v));                                          \
        total += (size_t)on;                                                            \
      }                                                                                 \
    }                                                                                   \
    CHECK(k == count && total == active);                                               \
    OK(oxvdb_leaf_cursor_##S##_at(cur, count - 1, &leaf));                              \
    EXPECT_STATUS(OXVDB_STATUS_OUT_OF_RANGE, oxvdb_leaf_cursor_##S##_at(cur, count, &leaf)); \
                                                                                        \
    /* ---- accessors ---- */                                                          \
    OK(oxvdb_accessor_##S##_new(g, &acc));                                              \
    for (i = 0; i < NPTS; i++) {                                                        \
      OK(oxvdb_accessor_##S##_get(acc, PT(i), &v));                                     \
      CHECK(eq_##S(v, i == 0 ? make_##S(0) : make_##S(i + 1)));                         \
      OK(oxvdb_accessor_##S##_is_on(acc, PT(i), &on));                                  \
      CHECK(on);                                                                        \
    }                                                                                   \
    OK(oxvdb_accessor_##S##_set(acc, xyz(3, 3, 3), make_##S(11)));                      \
    OK(oxvdb_accessor_##S##_probe(acc, xyz(3, 3, 3), &v, &on));                         \
    CHECK(on && eq_##S(v, make_##S(11)));                                               \
    OK(oxvdb_grid_##S##_get(g, xyz(3, 3, 3), &v));                                      \
    CHECK(eq_##S(v, make_##S(11)));                                                     \
    OK(oxvdb_accessor_##S##_set_off(acc, xyz(3, 3, 3)));                                \
    OK(oxvdb_grid_##S##_probe(g, xyz(3, 3, 3), &v, &on));                               \
    CHECK(!on && eq_##S(v, expect_##S(false, make_##S(11))));                           \
    OK(oxvdb_accessor_##S##_set_only(acc, xyz(3, 3, 3), make_##S(12)));                 \
    OK(oxvdb_grid_##S##_probe(g, xyz(3, 3, 3), &v, &on));                               \
    CHECK(!on && eq_##S(v, expect_##S(false, is_mask_##S ? make_##S(11) : make_##S(12)))); \
    OK(oxvdb_accessor_##S##_set_active(acc, xyz(3, 3, 3), true));                       \
    OK(oxvdb_accessor_##S##_probe(acc, xyz(3, 3, 3), &v, &on));                         \
    CHECK(on && eq_##S(v, expect_##S(true, make_##S(12))));                             \
    OK(oxvdb_accessor_##S##_set_only(acc, xyz(3, 3, 3), make_##S(11)));                 \
    OK(oxvdb_grid_##S##_probe(g, xyz(3, 3, 3), &v, &on));                               \
    CHECK(on && eq_##S(v, expect_##S(true, make_##S(11))));                             \
    OK(oxvdb_accessor_##S##_set_active(acc, xyz(3, 3, 3), false));                      \
    OK(oxvdb_grid_##S##_probe(g, xyz(3, 3, 3), &v, &on));                               \
    CHECK(!on && eq_##S(v, expect_##S(false, make_##S(11))));                           \
    EXPECT_STATUS(OXVDB_STATUS_NULL_POINTER, oxvdb_accessor_##S##_set_only(NULL, xyz(0, 0, 0), bg)); \
    EXPECT_STATUS(OXVDB_STATUS_NULL_POINTER, oxvdb_accessor_##S##_set_active(NULL, xyz(0, 0, 0), true)); \
    OK(oxvdb_accessor_##S##_probe_leaf(acc, xyz(4, 5, 6), &leaf, &found));              \
    CHECK(found && coord_eq(leaf.origin, xyz(0, 0, 0)) && bit(leaf.value_mask, 0));     \
    OK(oxvdb_accessor_##S##_probe_leaf(acc, xyz(500, 500, 500), &leaf, &found));        \
    CHECK(!found);                                                                      \
    for (i = 0; i < NBATCH; i++) coords[i] = xyz(1000 + i, 0, i % 9);                   \
    OK(oxvdb_accessor_##S##_set_batch(acc, coords, values, NBATCH));                    \
    OK(oxvdb_accessor_##S##_get_batch(acc, coords, NBATCH, got));                       \
    for (i = 0; i < NBATCH; i++) CHECK(eq_##S(got[i], make_##S(i)));                    \
    OK(oxvdb_accessor_##S##_get_batch(acc, NULL, 0, NULL));                             \
    EXPECT_STATUS(OXVDB_STATUS_NULL_POINTER, oxvdb_accessor_##S##_set_batch(acc, coords, NULL, 2)); \
    /* set_off_batch: every other point off, values kept; the rest stay on */           \
    for (i = 0; i < NBATCH / 2; i++) off[i] = coords[2 * i];                            \
    OK(oxvdb_accessor_##S##_set_off_batch(acc, off, NBATCH / 2));                       \
    for (i = 0; i < NBATCH; i++) {                                                      \
        OK(oxvdb_grid_##S##_probe(g, coords[i], &v, &on));                              \
        CHECK(on == (i % 2 == 1) && eq_##S(v, expect_##S(on, make_##S(i))));            \
    }                                                                                   \
    OK(oxvdb_accessor_##S##_set_off_batch(acc, NULL, 0));                               \
    EXPECT_STATUS(OXVDB_STATUS_NULL_POINTER, oxvdb_accessor_##S##_set_off_batch(acc, NULL, 2)); \
    OK(oxvdb_accessor_##S##_set_batch(acc, coords, values, NBATCH));                    \
    /* stencil gather around coords[4]: three set diagonal neighbours and one unset */  \
    OK(oxvdb_accessor_##S##_get_stencil(acc, coords[4], stencil_offsets, 5, got));      \
    CHECK(eq_##S(got[0], make_##S(4)) && eq_##S(got[1], make_##S(5)));                  \
    CHECK(eq_##S(got[2], make_##S(3)) && eq_##S(got[3], make_##S(6)));                  \
    CHECK(eq_##S(got[4], expect_##S(false, bg)));                                       \
    OK(oxvdb_accessor_##S##_get_stencil(acc, xyz(2147483647, 0, 0), stencil_offsets + 1, 1, got)); \
    CHECK(eq_##S(got[0], expect_##S(false, bg))); /* wraps to x = INT32_MIN */         \
    OK(oxvdb_accessor_##S##_get_stencil(acc, coords[4], NULL, 0, NULL));                \
    EXPECT_STATUS(OXVDB_STATUS_NULL_POINTER,                                            \
                  oxvdb_accessor_##S##_get_stencil(acc, coords[4], NULL, 2, got));      \
    CHECK_ERROR_MENTIONS("offsets");                                                    \
    OK(oxvdb_accessor_##S##_clear(acc));                                                \
    OK(oxvdb_accessor_##S##_get(acc, coords[5], &v));                                   \
    CHECK(eq_##S(v, make_##S(5)));                                                      \
                                                                                        \
    /* ---- iterators and cursors go stale on any change of the tree ---- */           \
    OK(oxvdb_value_iter_##S##_new(g, OXVDB_VALUE_FILTER_ON, &it));                      \
    OK(oxvdb_grid_##S##_meta_set_int64(g, "count", 7)); /* not a tree change */          \
    OK(oxvdb_value_iter_##S##_next(it, &item, &found));                                 \
    CHECK(found);                                                                       \
    EXPECT_STATUS(OXVDB_STATUS_STALE, oxvdb_leaf_cursor_##S##_next(cur, &leaf, &found)); \
    CHECK_ERROR_MENTIONS("changed");                                                    \
    EXPECT_STATUS(OXVDB_STATUS_STALE, oxvdb_leaf_cursor_##S##_count(cur, &count));      \
    OK(oxvdb_grid_##S##_set(g, xyz(0, 0, 0), bg));                                      \
    EXPECT_STATUS(OXVDB_STATUS_STALE, oxvdb_value_iter_##S##_next(it, &item, &found));  \
    EXPECT_STATUS(OXVDB_STATUS_STALE,                                                   \
                  oxvdb_value_iter_##S##_next_chunk(it, 7, chunk_coords, chunk_values, NULL, &count)); \
    OK(oxvdb_leaf_cursor_##S##_free(cur));                                              \
    OK(oxvdb_value_iter_##S##_free(it));                                                \
                                                                                        \
    /* ---- operations that free nodes: the accessor must not keep freed nodes ---- */ \
    OK(oxvdb_grid_##S##_clear(g));                                                      \
    OK(oxvdb_grid_##S##_leaf_count(g, &n));                                             \
    CHECK(n == 0);                                                                      \
    for (i = 0; i < 512; i++)                                                           \
      OK(oxvdb_accessor_##S##_set(acc, xyz(8 + (i >> 6), 8 + (i >> 3 & 7), 8 + (i & 7)), make_##S(5))); \
    OK(oxvdb_accessor_##S##_get(acc, xyz(9, 9, 9), &v)); /* the leaf is cached */        \
    CHECK(eq_##S(v, make_##S(5)));                                                      \
    OK(oxvdb_grid_##S##_prune(g, make_##S(0)));                                         \
    OK(oxvdb_grid_##S##_leaf_count(g, &n));                                             \
    CHECK(n == 0); /* the cached leaf was freed */                                      \
    OK(oxvdb_accessor_##S##_probe(acc, xyz(9, 9, 9), &v, &on));                         \
    CHECK(on && eq_##S(v, make_##S(5)));                                                \
    OK(oxvdb_accessor_##S##_set(acc, xyz(9, 9, 9), make_##S(6)));                       \
    OK(oxvdb_accessor_##S##_get(acc, xyz(9, 9, 9), &v));                                \
    CHECK(eq_##S(v, make_##S(6)));                                                      \
    OK(oxvdb_grid_##S##_fill(g, box(xyz(0, 0, 0), xyz(15, 15, 15)), make_##S(2), false)); \
    OK(oxvdb_accessor_##S##_probe(acc, xyz(9, 9, 9), &v, &on));                         \
    CHECK(!on && eq_##S(v, expect_##S(false, make_##S(2))));                            \
    OK(oxvdb_accessor_##S##_set(acc, xyz(9, 9, 9), make_##S(6)));                       \
    OK(oxvdb_grid_##S##_add_tile(g, 2, xyz(0, 0, 0), make_##S(4), true));               \
    OK(oxvdb_accessor_##S##_probe(acc, xyz(9, 9, 9), &v, &on));                         \
    CHECK(on && eq_##S(v, make_##S(4)));                                                \
    OK(oxvdb_accessor_##S##_set(acc, xyz(9, 9, 9), make_##S(6)));                       \
    OK(oxvdb_grid_##S##_clear(g));                                                      \
    OK(oxvdb_accessor_##S##_probe(acc, xyz(9, 9, 9), &v, &on));                         \
    CHECK(!on && eq_##S(v, expect_##S(false, bg)));                                     \
                                                                                        \
    /* ---- fill, tiles, voxelize, prune ---- */                                      \
    OK(oxvdb_grid_##S##_fill(g, box(xyz(0, 0, 0), xyz(15, 15, 15)), make_##S(3), true)); \
    OK(oxvdb_grid_##S##_active_voxel_count(g, &n));                                     \
    CHECK(n == 4096);                                                                   \
    OK(oxvdb_grid_##S##_leaf_count(g, &n));                                             \
    CHECK(n == 0); /* eight leaf-sized tiles */                                         \
    OK(oxvdb_grid_##S##_node_count(g, 1, &n));                                          \
    CHECK(n == 1);                                                                      \
    OK(oxvdb_grid_##S##_node_count(g, 2, &n));                                          \
    CHECK(n == 1);                                                                      \
    OK(oxvdb_value_iter_##S##_new(g, OXVDB_VALUE_FILTER_ON, &it));                      \
    OK(oxvdb_value_iter_##S##_next_chunk(it, 7, chunk_coords, chunk_values, dims, &count)); \
    CHECK(count == 7);                                                                  \
    for (k = 0; k < count; k++) CHECK(dims[k] == 8 && eq_##S(chunk_values[k], make_##S(3))); \
    OK(oxvdb_value_iter_##S##_next(it, &item, &found));                                 \
    CHECK(found && item.dim == 8 && item.level == 1 && coord_eq(item.coord, xyz(8, 8, 8))); \
    OK(oxvdb_value_iter_##S##_free(it));                                                \
    OK(oxvdb_grid_##S##_voxelize_active_tiles(g));                                      \
    OK(oxvdb_grid_##S##_leaf_count(g, &n));                                             \
    CHECK(n == 8);                                                                      \
    OK(oxvdb_grid_##S##_active_voxel_count(g, &n));                                     \
    CHECK(n == 4096);                                                                   \
    OK(oxvdb_grid_##S##_prune(g, make_##S(0)));                                         \
    OK(oxvdb_grid_##S##_leaf_count(g, &n));                                             \
    CHECK(n == 0);                                                                      \
    OK(oxvdb_grid_##S##_add_tile(g, 1, xyz(100, 100, 100), make_##S(4), true));         \
    OK(oxvdb_grid_##S##_add_tile(g, 0, xyz(-5, -5, -5), make_##S(4), true));            \
    OK(oxvdb_grid_##S##_add_tile(g, 3, xyz(1 << 20, 0, 0), make_##S(4), true));         \
    OK(oxvdb_grid_##S##_active_voxel_count(g, &n));                                     \
    CHECK(n == 4096 + 512 + 1 + ((uint64_t)1 << 36));                                   \
    OK(oxvdb_grid_##S##_active_bbox(g, &bb, &found));                                   \
    CHECK(found && coord_eq(bb.min, xyz(-5, -5, -5)));                                  \
    CHECK(coord_eq(bb.max, xyz((1 << 20) + 4095, 4095, 4095)));                         \
    OK(oxvdb_grid_##S##_get(g, xyz(101, 102, 103), &v));                                \
    CHECK(eq_##S(v, make_##S(4)));                                                      \
    EXPECT_STATUS(OXVDB_STATUS_BAD_LEVEL,                                               \
                  oxvdb_grid_##S##_add_tile(g, 4, xyz(0, 0, 0), make_##S(4), true));    \
    EXPECT_STATUS(OXVDB_STATUS_BAD_BBOX,                                                \
                  oxvdb_grid_##S##_fill(g, box(xyz(1, 0, 0), xyz(0, 5, 5)), make_##S(1), true)); \
    EXPECT_STATUS(OXVDB_STATUS_BBOX_TOO_LARGE,                                          \
                  oxvdb_grid_##S##_fill(g, box(xyz(-2147483647 - 1, -2147483647 - 1, 0), \
                                            xyz(2147483647, 2147483647, 1)), make_##S(1), true)); \
    OK(oxvdb_grid_##S##_active_voxel_count(g, &n)); /* refused fills change nothing */  \
    CHECK(n == 4096 + 512 + 1 + ((uint64_t)1 << 36));                                   \
                                                                                        \
    /* ---- error paths ---- */                                                        \
    EXPECT_STATUS(OXVDB_STATUS_NULL_POINTER, oxvdb_grid_##S##_get(NULL, xyz(0, 0, 0), &v)); \
    CHECK_ERROR_MENTIONS("grid");                                                       \
    EXPECT_STATUS(OXVDB_STATUS_NULL_POINTER, oxvdb_grid_##S##_get(g, xyz(0, 0, 0), NULL)); \
    CHECK_ERROR_MENTIONS("value_out");                                                  \
    EXPECT_STATUS(OXVDB_STATUS_NULL_POINTER, oxvdb_grid_##S##_new(bg, NULL));            \
    EXPECT_STATUS(OXVDB_STATUS_NULL_POINTER, oxvdb_grid_##S##_meta_get_bool(g, NULL, &bv)); \
    EXPECT_STATUS(OXVDB_STATUS_WRONG_HANDLE_TYPE,                                       \
                  oxvdb_grid_##S##_get((const oxvdb_grid_##S *)(void *)acc, xyz(0, 0, 0), &v)); \
    CHECK_ERROR_MENTIONS("oxvdb_accessor_");                                            \
    EXPECT_STATUS(OXVDB_STATUS_WRONG_HANDLE_TYPE,                                       \
                  oxvdb_accessor_##S##_get((oxvdb_accessor_##S *)(void *)g, xyz(0, 0, 0), &v)); \
    EXPECT_STATUS(OXVDB_STATUS_WRONG_HANDLE_TYPE,                                       \
                  oxvdb_grid_##S##_free((oxvdb_grid_##S *)(void *)acc));                \
    EXPECT_STATUS(OXVDB_STATUS_INVALID_HANDLE,                                          \
                  oxvdb_grid_##S##_leaf_count((const oxvdb_grid_##S *)(void *)junk, &n)); \
    EXPECT_STATUS(OXVDB_STATUS_INVALID_HANDLE, /* misaligned: refused before any read */ \
                  oxvdb_grid_##S##_leaf_count((const oxvdb_grid_##S *)(void *)((char *)junk + 1), &n)); \
    OK(oxvdb_value_iter_##S##_new(g, OXVDB_VALUE_FILTER_ON, &it));                      \
    OK(oxvdb_leaf_cursor_##S##_new(g, &cur));                                           \
                                                                                        \
    /* ---- use after free ---- */                                                     \
    OK(oxvdb_grid_##S##_free(g));                                                       \
    EXPECT_STATUS(OXVDB_STATUS_FREED_HANDLE, oxvdb_grid_##S##_get(g, xyz(0, 0, 0), &v)); \
    CHECK_ERROR_MENTIONS("freed");                                                      \
    EXPECT_STATUS(OXVDB_STATUS_FREED_HANDLE, oxvdb_grid_##S##_set(g, xyz(0, 0, 0), bg)); \
    EXPECT_STATUS(OXVDB_STATUS_FREED_HANDLE, oxvdb_grid_##S##_free(g));                 \
    EXPECT_STATUS(OXVDB_STATUS_FREED_HANDLE, oxvdb_accessor_##S##_get(acc, xyz(0, 0, 0), &v)); \
    EXPECT_STATUS(OXVDB_STATUS_FREED_HANDLE, oxvdb_accessor_##S##_set(acc, xyz(0, 0, 0), bg)); \
    EXPECT_STATUS(OXVDB_STATUS_FREED_HANDLE, oxvdb_value_iter_##S##_next(it, &item, &found)); \
    EXPECT_STATUS(OXVDB_STATUS_FREED_HANDLE, oxvdb_leaf_cursor_##S##_at(cur, 0, &leaf)); \
    EXPECT_STATUS(OXVDB_STATUS_FREED_HANDLE, oxvdb_accessor_##S##_new(g, &acc));        \
    OK(oxvdb_accessor_##S##_free(acc));                                                 \
    EXPECT_STATUS(OXVDB_STATUS_FREED_HANDLE, oxvdb_accessor_##S##_clear(acc));          \
    EXPECT_STATUS(OXVDB_STATUS_FREED_HANDLE, oxvdb_accessor_##S##_free(acc));           \
    OK(oxvdb_value_iter_##S##_free(it));                                                \
    OK(oxvdb_leaf_cursor_##S##_free(cur));                                              \
    EXPECT_STATUS(OXVDB_STATUS_FREED_HANDLE, oxvdb_leaf_cursor_##S##_free(cur));        \
    OK(oxvdb_grid_##S##_free(NULL));                                                    \
    OK(oxvdb_accessor_##S##_free(NULL));                                                \
    OK(oxvdb_value_iter_##S##_free(NULL));                                              \
    OK(oxvdb_leaf_cursor_##S##_free(NULL));                                             \
  }

/* leaf_value_eq_S(leaf, i, v): the leaf view's value i equals v. */
#define PLAIN_LEAF(S, V) \
  static int leaf_value_eq_##S(const oxvdb_leaf_##S *l, int i, V v) { return eq_##S(l->values[i], v); }
PLAIN_LEAF(f32, float)
PLAIN_LEAF(f64, double)
PLAIN_LEAF(i32, int32_t)
PLAIN_LEAF(i64, int64_t)
PLAIN_LEAF(vec3f, oxvdb_vec3f)
static int leaf_value_eq_bool(const oxvdb_leaf_bool *l, int i, bool v) {
  return bit(l->values, i) == (int)v;
}
static int leaf_value_eq_mask(const oxvdb_leaf_mask *l, int i, bool v) {
  return l->values == l->value_mask && bit(l->values, i) == (int)v;
}

DEFINE_SUITE(f32, float)
DEFINE_SUITE(f64, double)
DEFINE_SUITE(i32, int32_t)
DEFINE_SUITE(i64, int64_t)
DEFINE_SUITE(bool, bool)
DEFINE_SUITE(vec3f, oxvdb_vec3f)
DEFINE_SUITE(mask, bool)

/* Calls that are not per value type, and handles of one type passed as another. */
static void suite_common(void) {
  oxvdb_grid_f32 *f = NULL;
  oxvdb_grid_f64 *d = NULL;
  uint64_t n;
  char version[32];
  float fv;

  snprintf(version, sizeof version, "%d.%d.%d", OXVDB_VERSION_MAJOR, OXVDB_VERSION_MINOR,
           OXVDB_VERSION_PATCH);
  CHECK(strcmp(oxvdb_version(), version) == 0);
  CHECK(strcmp(oxvdb_status_name(OXVDB_STATUS_OK), "OXVDB_STATUS_OK") == 0);
  CHECK(strcmp(oxvdb_status_name(OXVDB_STATUS_STALE), "OXVDB_STATUS_STALE") == 0);
  CHECK(strcmp(oxvdb_status_name(12345), "OXVDB_STATUS_UNKNOWN") == 0);
  CHECK(OXVDB_STATUS_OK == 0 && OXVDB_STATUS_NULL_POINTER == 1 && OXVDB_STATUS_OUT_OF_RANGE == 16);
  CHECK(OXVDB_LEAF_VOXELS == 512 && OXVDB_LEAF_MASK_WORDS == 8);

  OK(oxvdb_grid_f32_new(1.0f, &f));
  OK(oxvdb_grid_f64_new(1.0, &d));
  EXPECT_STATUS(OXVDB_STATUS_WRONG_HANDLE_TYPE,
                oxvdb_grid_f32_leaf_count((const oxvdb_grid_f32 *)(void *)d, &n));
  CHECK_ERROR_MENTIONS("expected a oxvdb_grid_f32, got a oxvdb_grid_f64");
  EXPECT_STATUS(OXVDB_STATUS_WRONG_HANDLE_TYPE,
                oxvdb_grid_f64_free((oxvdb_grid_f64 *)(void *)f));
  OK(oxvdb_grid_f64_free(d));
  /* Freed is freed, whatever type is expected (once the slot is reused its old type is
   * unknown). */
  EXPECT_STATUS(OXVDB_STATUS_FREED_HANDLE,
                oxvdb_grid_f32_get((const oxvdb_grid_f32 *)(void *)d, xyz(0, 0, 0), &fv));
  CHECK_ERROR_MENTIONS("freed oxvdb_grid_f64");
  /* The last error is per thread and survives successful calls. */
  OK(oxvdb_grid_f32_get(f, xyz(0, 0, 0), &fv));
  CHECK_ERROR_MENTIONS("freed oxvdb_grid_f64");
  OK(oxvdb_grid_f32_free(f));
}

/* Resident memory in KiB (Linux's /proc/self/statm); -1 where it cannot be read. */
static long resident_kib(void) {
  long size = 0, resident = -1;
  FILE *f = fopen("/proc/self/statm", "r");
  if (f == NULL) return -1;
  if (fscanf(f, "%ld %ld", &size, &resident) != 2) resident = -1;
  fclose(f);
  return resident < 0 ? -1 : resident * (sysconf(_SC_PAGESIZE) / 1024);
}

/* Makes and frees n accessors, one read each (a grid and a value iterator with every
 * 64th); with max_growth_kib >= 0, resident memory after the first 1% may grow by at
 * most that much: freed handles' slots are reused. */
static void suite_handles(long n, long max_growth_kib) {
  oxvdb_grid_f32 *g = NULL, *g2 = NULL;
  oxvdb_accessor_f32 *a = NULL;
  oxvdb_value_iter_f32 *it = NULL;
  long i, before = -1, after;
  float v = 0.0f;
  OK(oxvdb_grid_f32_new(0.0f, &g));
  OK(oxvdb_grid_f32_set(g, xyz(1, 2, 3), 4.0f));
  for (i = 0; i < n; i++) {
    if (i == n / 100) before = resident_kib();
    OK(oxvdb_accessor_f32_new(g, &a));
    OK(oxvdb_accessor_f32_get(a, xyz(1, 2, 3), &v));
    OK(oxvdb_accessor_f32_free(a));
    if (i % 64 == 0) {
      OK(oxvdb_value_iter_f32_new(g, OXVDB_VALUE_FILTER_ON, &it));
      OK(oxvdb_grid_f32_new(1.0f, &g2));
      OK(oxvdb_value_iter_f32_free(it));
      OK(oxvdb_grid_f32_free(g2));
    }
  }
  after = resident_kib();
  CHECK(v == 4.0f);
  EXPECT_STATUS(OXVDB_STATUS_FREED_HANDLE, oxvdb_accessor_f32_get(a, xyz(1, 2, 3), &v));
  printf("test_api: %ld accessors made and freed; resident memory %ld KiB -> %ld KiB\n", n,
         before, after);
  if (max_growth_kib >= 0) {
    CHECK(before > 0 && after > 0);
    CHECK(after - before <= max_growth_kib);
  }
  OK(oxvdb_grid_f32_free(g));
}

int main(int argc, char **argv) {
  long handles = argc > 1 ? atol(argv[1]) : 20000;
  long max_growth_kib = argc > 2 ? atol(argv[2]) : -1;
  suite_common();
  suite_f32();
  suite_f64();
  suite_i32();
  suite_i64();
  suite_bool();
  suite_vec3f();
  suite_mask();
  suite_handles(handles, max_growth_kib);
  printf("test_api: %ld checks passed\n", checks_passed);
  return 0;
}
