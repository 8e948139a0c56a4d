/* The .vdb file API end to end: grids of every value type written with every codec,
 * then opened, listed, found, read by index and by name, with file and grid metadata;
 * and every failure: missing, foreign, truncated and damaged files, bad indices,
 * unknown names, wrong types, bad enums, freed and wrong handles. Built as C99 with
 * -Wall -Wextra -Werror -pedantic and run under ASan+UBSan and valgrind.
 *
 *   test_file DIR        (writes its files into DIR)
 */
#include <stdint.h>

#include "check.h"

static char dir[512];

static const char *path_in(const char *name) {
  static char buf[4][600];
  static int next = 0;
  char *p = buf[next++ % 4];
  snprintf(p, 600, "%s/%s", dir, name);
  return p;
}

static oxvdb_coord xyz(int32_t x, int32_t y, int32_t z) {
  oxvdb_coord c;
  c.x = x;
  c.y = y;
  c.z = z;
  return c;
}

static oxvdb_vec3d vec3d(double x, double y, double z) {
  oxvdb_vec3d v;
  v.x = x;
  v.y = y;
  v.z = z;
  return v;
}

/* ---- per-type values, as in test_api.c ---- */
#define PLAIN_TYPE(S, V, MAKE)                                 \
  static V make_##S(int i) { return (V)(MAKE); }               \
  static int eq_##S(V a, V b) { return a == b; }

PLAIN_TYPE(f32, float, (float)i * 0.5f - 3.0f)
PLAIN_TYPE(f64, double, (double)i * 0.125 + 1.0 / 3.0)
PLAIN_TYPE(i32, int32_t, i * 7 - 100)
PLAIN_TYPE(i64, int64_t, (int64_t)i * 1000000007LL - 5)
PLAIN_TYPE(bool, bool, i % 2 != 0)
PLAIN_TYPE(mask, bool, i >= 0)
static oxvdb_vec3f make_vec3f(int i) {
  oxvdb_vec3f v;
  v.x = (float)i;
  v.y = (float)-i;
  v.z = (float)i * 0.25f + 1.0f;
  return v;
}
static int eq_vec3f(oxvdb_vec3f a, oxvdb_vec3f b) { return a.x == b.x && a.y == b.y && a.z == b.z; }

#define NPTS 40
/* Point i of the test grids: spread over several leaves and root regions. */
static oxvdb_coord pt(int i) { return xyz(i * 37 - 700, (i % 5) * 1000, i * i - 300); }

/* One suite per value type S (C value type V, OpenVDB type name TN, enum value T): a
 * grid with active and inactive voxels, a tile, a name, metadata and a transform goes
 * through a writer with each codec and comes back equal. The grid is also added under
 * a second name to test find and by-name reads, and as an instance: a grid with its
 * own name, transform and metadata and no voxels that reads back with the tree of the
 * first. */
#define DEFINE_SUITE(S, V, TN, T)                                                         \
  static void suite_##S(void) {                                                          \
    oxvdb_grid_##S *g = NULL, *twin = NULL, *back = NULL, *inst = NULL, *iback = NULL;    \
    oxvdb_file_writer *w = NULL;                                                          \
    oxvdb_file *f = NULL;                                                                 \
    V v, v2;                                                                              \
    bool on, on2, found, found2;                                                          \
    uint64_t n, n2;                                                                       \
    size_t count, idx, len;                                                               \
    uint32_t type, codec;                                                                 \
    char buf[64];                                                                         \
    oxvdb_bbox bb, bb2;                                                                   \
    oxvdb_mat34 m, m2;                                                                    \
    int i;                                                                                \
    int64_t i64v;                                                                         \
                                                                                          \
    OK(oxvdb_grid_##S##_new(make_##S(0), &g));                                            \
    for (i = 1; i < NPTS; i++) OK(oxvdb_grid_##S##_set(g, pt(i), make_##S(i)));           \
    OK(oxvdb_grid_##S##_set_off(g, pt(3)));                                               \
    OK(oxvdb_grid_##S##_set_only(g, xyz(pt(4).x + 1, pt(4).y, pt(4).z), make_##S(77)));   \
    OK(oxvdb_grid_##S##_add_tile(g, 1, xyz(4096, 0, 0), make_##S(5), true));              \
    OK(oxvdb_grid_##S##_add_tile(g, 2, xyz(-8192, 0, 0), make_##S(6), false));            \
    OK(oxvdb_grid_##S##_set_name(g, #S));                                                 \
    OK(oxvdb_grid_##S##_meta_set_string(g, "note", "grid " #S));                          \
    OK(oxvdb_grid_##S##_meta_set_int64(g, "k", -42));                                     \
    OK(oxvdb_grid_##S##_set_scale_translation(g, vec3d(0.5, 0.25, 2.0), vec3d(1, -2, 3))); \
    OK(oxvdb_grid_##S##_clone(g, &twin));                                                 \
    OK(oxvdb_grid_##S##_set_name(twin, "twin"));                                          \
    OK(oxvdb_grid_##S##_new(make_##S(0), &inst));                                         \
    OK(oxvdb_grid_##S##_set_name(inst, "inst"));                                          \
    OK(oxvdb_grid_##S##_meta_set_string(inst, "note", "instance of " #S));                \
    OK(oxvdb_grid_##S##_set_scale_translation(inst, vec3d(2, 2, 2), vec3d(0, 0, 0)));     \
                                                                                          \
    for (codec = OXVDB_COMPRESSION_NONE; codec <= OXVDB_COMPRESSION_BLOSC; codec++) {     \
      const char *path = path_in(#S ".vdb");                                              \
      OK(oxvdb_file_writer_new(&w));                                                      \
      OK(oxvdb_file_writer_add_grid_##S(w, g));                                           \
      OK(oxvdb_file_writer_add_grid_##S(w, twin));                                        \
      EXPECT_STATUS(OXVDB_STATUS_OUT_OF_RANGE, oxvdb_file_writer_add_instance_##S(w, inst, 2)); \
      CHECK_ERROR_MENTIONS("parent 2: the writer holds 2 grids");                         \
      OK(oxvdb_file_writer_add_instance_##S(w, inst, 0));                                 \
      EXPECT_STATUS(OXVDB_STATUS_INVALID_ARGUMENT,                                        \
                    oxvdb_file_writer_add_instance_##S(w, inst, 2));                      \
      CHECK_ERROR_MENTIONS("parent 2 is itself an instance");                             \
      EXPECT_STATUS(OXVDB_STATUS_NULL_POINTER, oxvdb_file_writer_add_instance_##S(w, NULL, 0)); \
      OK(oxvdb_file_writer_meta_set_string(w, "type", TN));                               \
      OK(oxvdb_file_writer_write(w, path, codec, false));                                 \
      OK(oxvdb_file_writer_free(w));                                                      \
                                                                                          \
      OK(oxvdb_file_open(path, &f));                                                      \
      OK(oxvdb_file_grid_count(f, &count));                                               \
      CHECK(count == 3);                                                                  \
      OK(oxvdb_file_grid_name(f, 1, buf, sizeof buf, &len));                              \
      CHECK(strcmp(buf, "twin") == 0 && len == 4);                                        \
      OK(oxvdb_file_grid_type(f, 0, &type));                                              \
      CHECK(type == (uint32_t)(T));                                                       \
      OK(oxvdb_file_grid_type_name(f, 0, buf, sizeof buf, &len));                         \
      CHECK(strcmp(buf, TN) == 0);                                                        \
      OK(oxvdb_file_meta_get_string(f, "type", buf, sizeof buf, &len));                   \
      CHECK(strcmp(buf, TN) == 0);                                                        \
      OK(oxvdb_file_find(f, "twin", &idx, &found));                                       \
      CHECK(found && idx == 1);                                                           \
      OK(oxvdb_file_grid_meta_get_string(f, 0, "note", buf, sizeof buf, &len));           \
      CHECK(strcmp(buf, "grid " #S) == 0);                                                \
      OK(oxvdb_file_grid_meta_get_int64(f, 1, "file_voxel_count", &i64v));                \
      OK(oxvdb_grid_##S##_active_voxel_count(g, &n));                                     \
      CHECK((uint64_t)i64v == n);                                                         \
      OK(oxvdb_file_grid_active_bbox(f, 0, &bb, &found));                                 \
      OK(oxvdb_grid_##S##_active_bbox(g, &bb2, &found2));                                 \
      CHECK(found && found2 && memcmp(&bb, &bb2, sizeof bb) == 0);                        \
                                                                                          \
      /* by index (codec 0, 2) or by name (codec 1) */                                    \
      if (codec == OXVDB_COMPRESSION_ZIP)                                                 \
        OK(oxvdb_file_read_grid_##S##_by_name(f, #S, &back));                             \
      else                                                                                \
        OK(oxvdb_file_read_grid_##S(f, 0, &back));                                        \
      OK(oxvdb_file_read_grid_##S(f, 2, &iback));                                         \
      OK(oxvdb_file_free(f));                                                             \
      OK(oxvdb_grid_##S##_name(iback, buf, sizeof buf, &len));                            \
      CHECK(strcmp(buf, "inst") == 0);                                                    \
      OK(oxvdb_grid_##S##_meta_get_string(iback, "note", buf, sizeof buf, &len));         \
      CHECK(strcmp(buf, "instance of " #S) == 0);                                         \
      OK(oxvdb_grid_##S##_affine(inst, &m));                                              \
      OK(oxvdb_grid_##S##_affine(iback, &m2));                                            \
      CHECK(memcmp(&m, &m2, sizeof m) == 0);                                              \
      OK(oxvdb_grid_##S##_name(back, buf, sizeof buf, &len));                             \
      CHECK(strcmp(buf, #S) == 0);                                                        \
      OK(oxvdb_grid_##S##_active_voxel_count(back, &n2));                                 \
      CHECK(n == n2);                                                                     \
      OK(oxvdb_grid_##S##_leaf_count(g, &n));                                             \
      OK(oxvdb_grid_##S##_leaf_count(back, &n2));                                         \
      CHECK(n == n2);                                                                     \
      OK(oxvdb_grid_##S##_background(g, &v));                                             \
      OK(oxvdb_grid_##S##_background(back, &v2));                                         \
      CHECK(eq_##S(v, v2));                                                               \
      for (i = 0; i < NPTS + 2; i++) {                                                    \
        oxvdb_coord c = i < NPTS ? pt(i) : i == NPTS ? xyz(4097, 5, 6) : xyz(-8000, 1, 1); \
        OK(oxvdb_grid_##S##_probe(g, c, &v, &on));                                        \
        OK(oxvdb_grid_##S##_probe(back, c, &v2, &on2));                                   \
        CHECK(eq_##S(v, v2) && on == on2);                                                \
        OK(oxvdb_grid_##S##_probe(iback, c, &v2, &on2));                                  \
        CHECK(eq_##S(v, v2) && on == on2);                                                \
        c.x += 1;                                                                         \
        OK(oxvdb_grid_##S##_probe(g, c, &v, &on));                                        \
        OK(oxvdb_grid_##S##_probe(back, c, &v2, &on2));                                   \
        CHECK(eq_##S(v, v2) && on == on2);                                                \
      }                                                                                   \
      OK(oxvdb_grid_##S##_affine(g, &m));                                                 \
      OK(oxvdb_grid_##S##_affine(back, &m2));                                             \
      CHECK(memcmp(&m, &m2, sizeof m) == 0);                                              \
      OK(oxvdb_grid_##S##_meta_get_int64(back, "k", &i64v));                              \
      CHECK(i64v == -42);                                                                 \
      OK(oxvdb_grid_##S##_active_voxel_count(iback, &n2));                                \
      OK(oxvdb_grid_##S##_active_voxel_count(g, &n));                                     \
      CHECK(n == n2);                                                                     \
      OK(oxvdb_grid_##S##_free(back));                                                    \
      OK(oxvdb_grid_##S##_free(iback));                                                   \
      back = iback = NULL;                                                                \
    }                                                                                     \
                                                                                          \
    /* The writer reads its grids at _write: a grid freed before fails it. */             \
    OK(oxvdb_file_writer_new(&w));                                                        \
    OK(oxvdb_file_writer_add_grid_##S(w, twin));                                          \
    OK(oxvdb_grid_##S##_free(twin));                                                      \
    EXPECT_STATUS(OXVDB_STATUS_FREED_HANDLE,                                              \
                  oxvdb_file_writer_write(w, path_in("freed.vdb"), 0, false));           \
    CHECK_ERROR_MENTIONS("grid 0 added to the writer");                                   \
    EXPECT_STATUS(OXVDB_STATUS_FREED_HANDLE, oxvdb_file_writer_add_grid_##S(w, twin));    \
    OK(oxvdb_file_writer_free(w));                                                        \
    CHECK(fopen(path_in("freed.vdb"), "rb") == NULL);                                     \
    OK(oxvdb_grid_##S##_free(g));                                                         \
    OK(oxvdb_grid_##S##_free(inst));                                                      \
    /* NULL arguments */                                                                  \
    OK(oxvdb_file_open(path_in(#S ".vdb"), &f));                                          \
    EXPECT_STATUS(OXVDB_STATUS_NULL_POINTER, oxvdb_file_read_grid_##S(f, 0, NULL));       \
    EXPECT_STATUS(OXVDB_STATUS_NULL_POINTER, oxvdb_file_read_grid_##S##_by_name(f, NULL, &back)); \
    CHECK(back == NULL);                                                                  \
    OK(oxvdb_file_free(f));                                                               \
  }

DEFINE_SUITE(f32, float, "float", OXVDB_VALUE_TYPE_F32)
DEFINE_SUITE(f64, double, "double", OXVDB_VALUE_TYPE_F64)
DEFINE_SUITE(i32, int32_t, "int32", OXVDB_VALUE_TYPE_I32)
DEFINE_SUITE(i64, int64_t, "int64", OXVDB_VALUE_TYPE_I64)
DEFINE_SUITE(bool, bool, "bool", OXVDB_VALUE_TYPE_BOOL)
DEFINE_SUITE(vec3f, oxvdb_vec3f, "vec3s", OXVDB_VALUE_TYPE_VEC3F)
DEFINE_SUITE(mask, bool, "mask", OXVDB_VALUE_TYPE_MASK)

/* Writes a two-grid file (float "a", int32 "b") with file metadata; returns its path. */
static const char *write_pair(const char *name, uint32_t codec) {
  oxvdb_grid_f32 *a = NULL;
  oxvdb_grid_i32 *b = NULL;
  oxvdb_file_writer *w = NULL;
  const char *path = path_in(name);
  int i;
  OK(oxvdb_grid_f32_new(1.5f, &a));
  OK(oxvdb_grid_i32_new(-1, &b));
  OK(oxvdb_grid_f32_set_name(a, "a"));
  OK(oxvdb_grid_i32_set_name(b, "b"));
  for (i = 0; i < 2000; i++) {
    OK(oxvdb_grid_f32_set(a, xyz(i % 50, i / 50, i % 7), (float)i * 0.001f));
    OK(oxvdb_grid_i32_set(b, xyz(-i, i % 3, 11), i));
  }
  OK(oxvdb_file_writer_new(&w));
  OK(oxvdb_file_writer_add_grid_f32(w, a));
  OK(oxvdb_file_writer_add_grid_i32(w, b));
  OK(oxvdb_file_writer_meta_set_string(w, "creator", "test_file"));
  OK(oxvdb_file_writer_meta_set_int64(w, "frame", 12));
  OK(oxvdb_file_writer_meta_set_double(w, "scale", 2.5));
  OK(oxvdb_file_writer_meta_set_bool(w, "final", true));
  OK(oxvdb_file_writer_meta_set_vec3d(w, "origin", vec3d(1, 2, -3)));
  OK(oxvdb_file_writer_meta_set_int64(w, "gone", 1));
  OK(oxvdb_file_writer_meta_remove(w, "gone"));
  EXPECT_STATUS(OXVDB_STATUS_NOT_FOUND, oxvdb_file_writer_meta_remove(w, "gone"));
  OK(oxvdb_file_writer_write(w, path, codec, false));
  OK(oxvdb_file_writer_free(w));
  OK(oxvdb_grid_f32_free(a));
  OK(oxvdb_grid_i32_free(b));
  return path;
}

/* File and grid metadata, statistics, copying metadata, half floats. */
static void suite_metadata(void) {
  const char *path = write_pair("pair.vdb", OXVDB_COMPRESSION_BLOSC);
  const char *copy = path_in("pair_copy.vdb");
  oxvdb_file *f = NULL, *f2 = NULL;
  oxvdb_file_writer *w = NULL;
  oxvdb_grid_f32 *a = NULL;
  size_t count, len;
  char buf[64];
  int64_t i64v;
  double dv;
  bool bv;
  oxvdb_vec3d vv;
  uint32_t type;
  float fv;

  OK(oxvdb_file_open(path, &f));
  OK(oxvdb_file_meta_count(f, &count));
  CHECK(count == 5);
  OK(oxvdb_file_meta_key_at(f, 0, buf, sizeof buf, &len));
  CHECK(strcmp(buf, "creator") == 0);
  OK(oxvdb_file_meta_key_at(f, 0, NULL, 0, &len));
  CHECK(len == 7);
  EXPECT_STATUS(OXVDB_STATUS_OUT_OF_RANGE, oxvdb_file_meta_key_at(f, 5, buf, sizeof buf, &len));
  OK(oxvdb_file_meta_get_int64(f, "frame", &i64v));
  CHECK(i64v == 12);
  OK(oxvdb_file_meta_get_double(f, "scale", &dv));
  CHECK(dv == 2.5);
  OK(oxvdb_file_meta_get_bool(f, "final", &bv));
  CHECK(bv);
  OK(oxvdb_file_meta_get_vec3d(f, "origin", &vv));
  CHECK(vv.x == 1 && vv.y == 2 && vv.z == -3);
  OK(oxvdb_file_meta_type(f, "scale", &type));
  CHECK(type == OXVDB_META_TYPE_DOUBLE);
  EXPECT_STATUS(OXVDB_STATUS_TYPE_MISMATCH, oxvdb_file_meta_get_int64(f, "scale", &i64v));
  EXPECT_STATUS(OXVDB_STATUS_NOT_FOUND, oxvdb_file_meta_get_int64(f, "none", &i64v));
  EXPECT_STATUS(OXVDB_STATUS_BUFFER_TOO_SMALL,
                oxvdb_file_meta_get_string(f, "creator", buf, 4, &len));

  /* Grid metadata without reading the trees: the writer's statistics and the name. */
  OK(oxvdb_file_grid_meta_count(f, 1, &count));
  CHECK(count == 6); /* file_bbox_min/max, file_compression, mem_bytes, voxel_count, name */
  OK(oxvdb_file_grid_meta_key_at(f, 1, 5, buf, sizeof buf, &len));
  CHECK(strcmp(buf, "name") == 0);
  OK(oxvdb_file_grid_meta_get_string(f, 1, "name", buf, sizeof buf, &len));
  CHECK(strcmp(buf, "b") == 0);
  OK(oxvdb_file_grid_meta_type(f, 1, "file_bbox_min", &type));
  CHECK(type == OXVDB_META_TYPE_VEC3I);
  OK(oxvdb_file_grid_meta_get_vec3d(f, 1, "file_bbox_min", &vv));
  CHECK(vv.x == -1999 && vv.y == 0 && vv.z == 11);
  OK(oxvdb_file_grid_meta_get_int64(f, 1, "file_voxel_count", &i64v));
  CHECK(i64v == 2000);
  EXPECT_STATUS(OXVDB_STATUS_TYPE_MISMATCH,
                oxvdb_file_grid_meta_get_double(f, 1, "name", &dv));
  EXPECT_STATUS(OXVDB_STATUS_TYPE_MISMATCH,
                oxvdb_file_grid_meta_get_bool(f, 1, "name", &bv));
  EXPECT_STATUS(OXVDB_STATUS_OUT_OF_RANGE, oxvdb_file_grid_meta_count(f, 2, &count));
  CHECK_ERROR_MENTIONS("grid index 2 is past the last grid");

  /* Rewritten without statistics, with the file's metadata copied. */
  OK(oxvdb_file_read_grid_f32(f, 0, &a));
  OK(oxvdb_file_writer_new(&w));
  OK(oxvdb_file_writer_set_grid_stats(w, false));
  OK(oxvdb_file_writer_add_grid_f32(w, a));
  OK(oxvdb_file_writer_meta_copy_from_file(w, f));
  OK(oxvdb_grid_f32_meta_remove(a, "file_voxel_count"));
  OK(oxvdb_file_writer_write(w, copy, OXVDB_COMPRESSION_ZIP, true));
  OK(oxvdb_file_writer_free(w));
  OK(oxvdb_grid_f32_free(a));
  OK(oxvdb_file_open(copy, &f2));
  OK(oxvdb_file_meta_get_string(f2, "creator", buf, sizeof buf, &len));
  CHECK(strcmp(buf, "test_file") == 0);
  EXPECT_STATUS(OXVDB_STATUS_NOT_FOUND,
                oxvdb_file_grid_meta_get_int64(f2, 0, "file_voxel_count", &i64v));
  OK(oxvdb_file_grid_meta_get_bool(f2, 0, "is_saved_as_half_float", &bv));
  CHECK(bv);
  /* 16-bit floats: 1.999 comes back as the nearest half, 2.0 - 2^-10 * 1. */
  OK(oxvdb_file_read_grid_f32(f2, 0, &a));
  OK(oxvdb_grid_f32_get(a, xyz(1999 % 50, 1999 / 50, 1999 % 7), &fv));
  CHECK(fv == 1.99902344f);
  OK(oxvdb_grid_f32_free(a));
  OK(oxvdb_file_free(f2));
  OK(oxvdb_file_free(f));
}

/* Reads every grid of `f` with the function of its type; the first failure, or OK. */
static oxvdb_status read_all(const oxvdb_file *f) {
  size_t count, i;
  uint32_t type;
  oxvdb_status s = OXVDB_STATUS_OK;
  OK(oxvdb_file_grid_count(f, &count));
  for (i = 0; i < count && s == OXVDB_STATUS_OK; i++) {
    OK(oxvdb_file_grid_type(f, i, &type));
    if (type == OXVDB_VALUE_TYPE_F32) {
      oxvdb_grid_f32 *g = NULL;
      s = oxvdb_file_read_grid_f32(f, i, &g);
      OK(oxvdb_grid_f32_free(g));
    } else if (type == OXVDB_VALUE_TYPE_I32) {
      oxvdb_grid_i32 *g = NULL;
      s = oxvdb_file_read_grid_i32(f, i, &g);
      OK(oxvdb_grid_i32_free(g));
    } else {
      s = OXVDB_STATUS_UNSUPPORTED;
    }
  }
  return s;
}

static long file_bytes(const char *path, unsigned char *buf, long cap) {
  FILE *fp = fopen(path, "rb");
  long n;
  CHECK(fp != NULL);
  n = (long)fread(buf, 1, (size_t)cap, fp);
  fclose(fp);
  CHECK(n > 0 && n < cap);
  return n;
}

static void put_bytes(const char *path, const unsigned char *buf, long n) {
  FILE *fp = fopen(path, "wb");
  CHECK(fp != NULL);
  CHECK((long)fwrite(buf, 1, (size_t)n, fp) == n);
  fclose(fp);
}

static unsigned char bytes[1 << 20], damaged[1 << 20];

/* Missing, foreign, truncated and damaged files; bad indices, names, types, enums,
 * handles. Every one is a status and a message, never a crash, outputs untouched. */
static void suite_errors(void) {
  const char *path = write_pair("zip.vdb", OXVDB_COMPRESSION_ZIP);
  const char *bad = path_in("bad.vdb");
  oxvdb_file *f = NULL, *junk_f = NULL;
  oxvdb_file_writer *w = NULL;
  oxvdb_grid_f32 *g = NULL;
  oxvdb_grid_f64 *d = NULL;
  oxvdb_grid_i32 *gi = NULL;
  oxvdb_bbox bb;
  size_t count = 77, idx = 77, len;
  uint32_t type = 77;
  bool found = true;
  long n, cut, at;
  int caught = 0;
  char buf[8];
  uint64_t junk[4] = {0, 0, 0, 0};

  EXPECT_STATUS(OXVDB_STATUS_IO, oxvdb_file_open(path_in("missing.vdb"), &junk_f));
  CHECK_ERROR_MENTIONS("missing.vdb");
  CHECK_ERROR_MENTIONS("No such file");
  CHECK(junk_f == NULL);
  EXPECT_STATUS(OXVDB_STATUS_NULL_POINTER, oxvdb_file_open(NULL, &f));
  EXPECT_STATUS(OXVDB_STATUS_NULL_POINTER, oxvdb_file_open(path, NULL));
  put_bytes(bad, (const unsigned char *)"#!/bin/sh\necho this is no VDB file, not at all\n", 48);
  EXPECT_STATUS(OXVDB_STATUS_CORRUPT_FILE, oxvdb_file_open(bad, &f));
  CHECK_ERROR_MENTIONS("not a VDB file");

  n = file_bytes(path, bytes, (long)sizeof bytes);
  for (cut = 0; cut < n; cut += n / 15 + 1) {
    put_bytes(bad, bytes, cut);
    EXPECT_STATUS(OXVDB_STATUS_CORRUPT_FILE, oxvdb_file_open(bad, &f));
  }
  for (at = n / 4; at + 8 < n; at += n / 20 + 1) {
    memcpy(damaged, bytes, (size_t)n);
    memset(damaged + at, 0xA5, 8);
    put_bytes(bad, damaged, n);
    if (oxvdb_file_open(bad, &f) == OXVDB_STATUS_OK) {
      oxvdb_status s = read_all(f);
      CHECK(s == OXVDB_STATUS_OK || s == OXVDB_STATUS_CORRUPT_FILE || s == OXVDB_STATUS_UNSUPPORTED);
      caught += s != OXVDB_STATUS_OK;
      OK(oxvdb_file_free(f));
    } else {
      caught++;
    }
  }
  CHECK(caught > 5);

  OK(oxvdb_file_open(path, &f));
  CHECK(read_all(f) == OXVDB_STATUS_OK);
  EXPECT_STATUS(OXVDB_STATUS_OUT_OF_RANGE, oxvdb_file_read_grid_f32(f, 2, &g));
  CHECK_ERROR_MENTIONS("grid index 2 is past the last grid");
  EXPECT_STATUS(OXVDB_STATUS_OUT_OF_RANGE, oxvdb_file_grid_type(f, 2, &type));
  EXPECT_STATUS(OXVDB_STATUS_OUT_OF_RANGE, oxvdb_file_grid_name(f, 9, buf, sizeof buf, &len));
  EXPECT_STATUS(OXVDB_STATUS_OUT_OF_RANGE, oxvdb_file_grid_active_bbox(f, 2, &bb, &found));
  EXPECT_STATUS(OXVDB_STATUS_OUT_OF_RANGE,
                oxvdb_file_grid_type_name(f, 2, buf, sizeof buf, &len));
  CHECK(type == 77 && found);
  EXPECT_STATUS(OXVDB_STATUS_TYPE_MISMATCH, oxvdb_file_read_grid_f64(f, 0, &d));
  CHECK_ERROR_MENTIONS("holds float values, not double: read it with oxvdb_file_read_grid_f32");
  EXPECT_STATUS(OXVDB_STATUS_TYPE_MISMATCH, oxvdb_file_read_grid_f32_by_name(f, "b", &g));
  CHECK_ERROR_MENTIONS("oxvdb_file_read_grid_i32");
  EXPECT_STATUS(OXVDB_STATUS_NOT_FOUND, oxvdb_file_read_grid_i32_by_name(f, "c", &gi));
  CHECK_ERROR_MENTIONS("no grid \"c\"");
  CHECK(g == NULL && d == NULL && gi == NULL);
  OK(oxvdb_file_find(f, "c", &idx, &found));
  CHECK(!found && idx == 77);
  EXPECT_STATUS(OXVDB_STATUS_BUFFER_TOO_SMALL,
                oxvdb_file_grid_type_name(f, 0, buf, 3, &len));
  OK(oxvdb_file_grid_type_name(f, 0, NULL, 0, &len));
  CHECK(len == 5);

  /* Handles of the wrong type, junk, freed handles. */
  OK(oxvdb_grid_f32_new(0.0f, &g));
  EXPECT_STATUS(OXVDB_STATUS_WRONG_HANDLE_TYPE,
                oxvdb_file_grid_count((const oxvdb_file *)(void *)g, &count));
  CHECK_ERROR_MENTIONS("expected a oxvdb_file, got a oxvdb_grid_f32");
  EXPECT_STATUS(OXVDB_STATUS_INVALID_HANDLE,
                oxvdb_file_grid_count((const oxvdb_file *)(void *)junk, &count));
  OK(oxvdb_file_writer_new(&w));
  EXPECT_STATUS(OXVDB_STATUS_WRONG_HANDLE_TYPE,
                oxvdb_file_writer_meta_copy_from_file(w, (const oxvdb_file *)(void *)w));
  CHECK_ERROR_MENTIONS("expected a oxvdb_file, got a oxvdb_file_writer");
  EXPECT_STATUS(OXVDB_STATUS_WRONG_HANDLE_TYPE,
                oxvdb_file_writer_add_grid_f32(w, (const oxvdb_grid_f32 *)(void *)f));
  OK(oxvdb_file_writer_add_grid_f32(w, g));
  OK(oxvdb_grid_i32_new(0, &gi));
  EXPECT_STATUS(OXVDB_STATUS_TYPE_MISMATCH, oxvdb_file_writer_add_instance_i32(w, gi, 0));
  CHECK_ERROR_MENTIONS("parent 0 holds float values, the instance int32");
  EXPECT_STATUS(OXVDB_STATUS_WRONG_HANDLE_TYPE,
                oxvdb_file_writer_add_instance_f32(w, (const oxvdb_grid_f32 *)(void *)gi, 0));
  OK(oxvdb_grid_i32_free(gi));
  EXPECT_STATUS(OXVDB_STATUS_INVALID_ENUM, oxvdb_file_writer_write(w, bad, 3, false));
  CHECK_ERROR_MENTIONS("not an oxvdb_compression");
  EXPECT_STATUS(OXVDB_STATUS_IO,
                oxvdb_file_writer_write(w, path_in("no/such/dir.vdb"), 0, false));
  EXPECT_STATUS(OXVDB_STATUS_NULL_POINTER, oxvdb_file_writer_write(w, NULL, 0, false));
  OK(oxvdb_file_writer_free(w));
  EXPECT_STATUS(OXVDB_STATUS_FREED_HANDLE, oxvdb_file_writer_set_grid_stats(w, true));
  CHECK_ERROR_MENTIONS("this oxvdb_file_writer was freed");
  OK(oxvdb_file_writer_free(NULL));
  OK(oxvdb_file_free(NULL));
  OK(oxvdb_file_free(f));
  EXPECT_STATUS(OXVDB_STATUS_FREED_HANDLE, oxvdb_file_grid_count(f, &count));
  EXPECT_STATUS(OXVDB_STATUS_FREED_HANDLE, oxvdb_file_free(f));
  OK(oxvdb_grid_f32_free(g));
  CHECK(strcmp(oxvdb_status_name(OXVDB_STATUS_CORRUPT_FILE), "OXVDB_STATUS_CORRUPT_FILE") == 0);
  CHECK(OXVDB_STATUS_BUFFER_TOO_SMALL == 17 && OXVDB_STATUS_IO == 18 &&
        OXVDB_STATUS_UNSUPPORTED == 20);
  remove(bad);
}

int main(int argc, char **argv) {
  if (argc != 2 || strlen(argv[1]) >= sizeof dir) {
    fprintf(stderr, "usage: test_file DIR\n");
    return 2;
  }
  strcpy(dir, argv[1]);
  suite_f32();
  suite_f64();
  suite_i32();
  suite_i64();
  suite_bool();
  suite_vec3f();
  suite_mask();
  suite_metadata();
  suite_errors();
  printf("test_file: %ld checks passed\n", checks_passed);
  return 0;
}
