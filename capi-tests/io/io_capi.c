/* Reads and writes .vdb files through the installed C API only, for the OpenVDB round
 * trips of run.sh (built with ASan+UBSan by mk/io.mk).
 *
 *   io_capi list FILE             the file as `io_check list FILE` prints it from
 *                                 OpenVDB: metadata, grids (by name, then in file
 *                                 order), types, active boxes (from the topology),
 *                                 transforms, counts, backgrounds
 *   io_capi copy IN OUT CODEC [half]
 *                                 reads every grid of IN (by index; and by name, which
 *                                 must give the same grid), writes them and IN's file
 *                                 metadata to OUT with CODEC (none, zip or blosc) and
 *                                 no added statistics; `half` marks float and vec3s
 *                                 grids to be stored as 16-bit floats
 *   io_capi instance OUT          writes OUT (blosc) with a float grid "density", an
 *                                 int32 grid "labels" and an instance of each
 *                                 ("density_instance", "labels_instance": own
 *                                 transforms and metadata, no voxels of their own)
 */
#include <inttypes.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <oxvdb.h>

static void die(const char *what, oxvdb_status s) {
  fprintf(stderr, "io_capi: %s: %s: %s\n", what, oxvdb_status_name(s), oxvdb_last_error_message());
  exit(1);
}

#define TRY(call)                                       \
  do {                                                  \
    oxvdb_status s_ = (call);                           \
    if (s_ != OXVDB_STATUS_OK) die(#call, s_);          \
  } while (0)

static double clean(double v) { return v == 0.0 ? 0.0 : v; }

/* One metadata entry: "meta KEY TYPE VALUE". GET_* read it from the receiver. */
#define PRINT_META(PREFIX, GET, ...)                                                  \
  do {                                                                                \
    size_t count_, i_, len_;                                                          \
    char key_[256], str_[1024];                                                       \
    uint32_t type_;                                                                   \
    int64_t i_v;                                                                      \
    double d_v;                                                                       \
    bool b_v;                                                                         \
    oxvdb_vec3d v_v;                                                                  \
    TRY(GET##_meta_count(__VA_ARGS__, &count_));                                      \
    for (i_ = 0; i_ < count_; i_++) {                                                 \
      TRY(GET##_meta_key_at(__VA_ARGS__, i_, key_, sizeof key_, &len_));              \
      TRY(GET##_meta_type(__VA_ARGS__, key_, &type_));                                \
      printf("%s %s %s", PREFIX, key_, meta_type_name(type_));                        \
      switch (type_) {                                                                \
      case OXVDB_META_TYPE_STRING:                                                    \
        TRY(GET##_meta_get_string(__VA_ARGS__, key_, str_, sizeof str_, &len_));      \
        printf(" %s\n", str_);                                                        \
        break;                                                                        \
      case OXVDB_META_TYPE_INT32:                                                     \
      case OXVDB_META_TYPE_INT64:                                                     \
        TRY(GET##_meta_get_int64(__VA_ARGS__, key_, &i_v));                           \
        printf(" %" PRId64 "\n", i_v);                                                \
        break;                                                                        \
      case OXVDB_META_TYPE_FLOAT:                                                     \
      case OXVDB_META_TYPE_DOUBLE:                                                    \
        TRY(GET##_meta_get_double(__VA_ARGS__, key_, &d_v));                          \
        printf(" %.17g\n", clean(d_v));                                               \
        break;                                                                        \
      case OXVDB_META_TYPE_BOOL:                                                      \
        TRY(GET##_meta_get_bool(__VA_ARGS__, key_, &b_v));                            \
        printf(" %d\n", (int)b_v);                                                    \
        break;                                                                        \
      case OXVDB_META_TYPE_VEC3I:                                                     \
      case OXVDB_META_TYPE_VEC3S:                                                     \
      case OXVDB_META_TYPE_VEC3D:                                                     \
        TRY(GET##_meta_get_vec3d(__VA_ARGS__, key_, &v_v));                           \
        printf(" %.17g %.17g %.17g\n", clean(v_v.x), clean(v_v.y), clean(v_v.z));     \
        break;                                                                        \
      default:                                                                        \
        printf("\n");                                                                 \
      }                                                                               \
    }                                                                                 \
  } while (0)

static const char *meta_type_name(uint32_t t) {
  static const char *names[] = {"string", "int64", "double", "bool", "vec3d",
                                "int32",  "float", "vec3i",  "vec3s"};
  return t < sizeof names / sizeof names[0] ? names[t] : "other";
}

static void print_f32(float v) { printf("%.17g", clean((double)v)); }
static void print_f64(double v) { printf("%.17g", clean(v)); }
static void print_i32(int32_t v) { printf("%" PRId32, v); }
static void print_i64(int64_t v) { printf("%" PRId64, v); }
static void print_bool(bool v) { printf("%d", (int)v); }
static void print_mask(bool v) { printf("%d", (int)v); }
static void print_vec3f(oxvdb_vec3f v) {
  printf("%.17g %.17g %.17g", clean((double)v.x), clean((double)v.y), clean((double)v.z));
}

/* The transform as OpenVDB's 4x4 matrix (row vectors: translation in row 3), as bits. */
static void print_affine(const oxvdb_mat34 *a) {
  int r, c;
  printf("transform");
  for (r = 0; r < 4; r++)
    for (c = 0; c < 4; c++) {
      double v = r < 3 && c < 3 ? a->m[c][r] : r == 3 && c < 3 ? a->m[c][3] : r == c ? 1.0 : 0.0;
      uint64_t bits;
      v = clean(v);
      memcpy(&bits, &v, 8);
      printf(" %016" PRIx64, bits);
    }
  printf("\n");
}

/* list: reads grid `i` of type S by index; prints counts, background, transform. */
#define LIST_GRID(S, V)                                                            \
  static void list_##S(const oxvdb_file *f, size_t i) {                           \
    oxvdb_grid_##S *g = NULL;                                                      \
    uint64_t active, leaves;                                                       \
    oxvdb_mat34 m;                                                                 \
    V bg;                                                                          \
    TRY(oxvdb_file_read_grid_##S(f, i, &g));                                       \
    TRY(oxvdb_grid_##S##_active_voxel_count(g, &active));                          \
    TRY(oxvdb_grid_##S##_leaf_count(g, &leaves));                                  \
    TRY(oxvdb_grid_##S##_background(g, &bg));                                     \
    TRY(oxvdb_grid_##S##_affine(g, &m));                                           \
    printf("counts active=%" PRIu64 " leaves=%" PRIu64 " background=", active, leaves); \
    print_##S(bg);                                                                 \
    printf("\n");                                                                  \
    print_affine(&m);                                                              \
    TRY(oxvdb_grid_##S##_free(g));                                                 \
  }

/* copy: reads grid `i` of type S (by index, and by name, which must find the same
 * grid), optionally marks it half, adds it to the writer; the grid is freed after the
 * write (`keep`). */
#define COPY_GRID(S, HALF_OK)                                                         \
  static void copy_##S(const oxvdb_file *f, size_t i, oxvdb_file_writer *w, bool half, \
                       void **keep) {                                                 \
    oxvdb_grid_##S *g = NULL, *by_name = NULL;                                        \
    char name[256];                                                                   \
    size_t len, found_at;                                                             \
    bool found;                                                                       \
    uint64_t a, b;                                                                    \
    TRY(oxvdb_file_read_grid_##S(f, i, &g));                                          \
    TRY(oxvdb_file_grid_name(f, i, name, sizeof name, &len));                         \
    TRY(oxvdb_file_find(f, name, &found_at, &found));                                 \
    if (!found) die("find", OXVDB_STATUS_NOT_FOUND);                                  \
    if (found_at == i) {                                                              \
      TRY(oxvdb_file_read_grid_##S##_by_name(f, name, &by_name));                     \
      TRY(oxvdb_grid_##S##_active_voxel_count(g, &a));                                \
      TRY(oxvdb_grid_##S##_active_voxel_count(by_name, &b));                          \
      if (a != b) die("by name: another grid", OXVDB_STATUS_OK);                      \
      TRY(oxvdb_grid_##S##_free(by_name));                                            \
    }                                                                                 \
    if (half && HALF_OK) TRY(oxvdb_grid_##S##_meta_set_bool(g, "is_saved_as_half_float", true)); \
    TRY(oxvdb_file_writer_add_grid_##S(w, g));                                        \
    *keep = g;                                                                        \
  }                                                                                   \
  static void free_##S(void *g) { TRY(oxvdb_grid_##S##_free((oxvdb_grid_##S *)g)); }

LIST_GRID(f32, float)
LIST_GRID(f64, double)
LIST_GRID(i32, int32_t)
LIST_GRID(i64, int64_t)
LIST_GRID(bool, bool)
LIST_GRID(vec3f, oxvdb_vec3f)
LIST_GRID(mask, bool)
COPY_GRID(f32, true)
COPY_GRID(f64, false)
COPY_GRID(i32, false)
COPY_GRID(i64, false)
COPY_GRID(bool, false)
COPY_GRID(vec3f, true)
COPY_GRID(mask, false)

static void (*const LIST[])(const oxvdb_file *, size_t) = {
    list_f32, list_f64, list_i32, list_i64, list_bool, list_vec3f, list_mask};
static void (*const COPY[])(const oxvdb_file *, size_t, oxvdb_file_writer *, bool, void **) = {
    copy_f32, copy_f64, copy_i32, copy_i64, copy_bool, copy_vec3f, copy_mask};
static void (*const FREE[])(void *) = {free_f32, free_f64, free_i32, free_i64,
                                       free_bool, free_vec3f, free_mask};

/* A grid's name and index, ordered by name (bytewise), then index. */
struct named {
  char name[256];
  size_t index;
};
static int by_name(const void *a, const void *b) {
  const struct named *x = a, *y = b;
  int c = strcmp(x->name, y->name);
  return c ? c : (x->index > y->index) - (x->index < y->index);
}

static int list(const char *path) {
  oxvdb_file *f = NULL;
  size_t count, k, i, len;
  char type_name[256];
  uint32_t type;
  oxvdb_bbox bb;
  bool found;
  struct named *order;
  TRY(oxvdb_file_open(path, &f));
  TRY(oxvdb_file_grid_count(f, &count));
  printf("file grids=%zu\n", count);
  PRINT_META("meta", oxvdb_file, f);
  order = calloc(count + 1, sizeof *order);
  if (!order) return 1;
  for (i = 0; i < count; i++) {
    TRY(oxvdb_file_grid_name(f, i, order[i].name, sizeof order[i].name, &len));
    order[i].index = i;
  }
  qsort(order, count, sizeof *order, by_name);
  for (k = 0; k < count; k++) {
    i = order[k].index;
    TRY(oxvdb_file_grid_type_name(f, i, type_name, sizeof type_name, &len));
    TRY(oxvdb_file_grid_type(f, i, &type));
    printf("grid %s %s\n", order[k].name, type_name);
    PRINT_META("gmeta", oxvdb_file_grid, f, i);
    TRY(oxvdb_file_grid_active_bbox(f, i, &bb, &found));
    if (found)
      printf("bbox %d %d %d %d %d %d\n", bb.min.x, bb.min.y, bb.min.z, bb.max.x, bb.max.y,
             bb.max.z);
    else
      printf("bbox empty\n");
    if (type < OXVDB_VALUE_TYPE_UNSUPPORTED) LIST[type](f, i);
  }
  free(order);
  TRY(oxvdb_file_free(f));
  return 0;
}

static int copy(const char *in, const char *out, const char *codec_name, bool half) {
  static const char *codecs[] = {"none", "zip", "blosc"};
  oxvdb_file *f = NULL;
  oxvdb_file_writer *w = NULL;
  size_t count, i;
  uint32_t codec, type, *types;
  void **grids;
  for (codec = 0; codec < 3 && strcmp(codecs[codec], codec_name); codec++) {
  }
  TRY(oxvdb_file_open(in, &f));
  TRY(oxvdb_file_grid_count(f, &count));
  TRY(oxvdb_file_writer_new(&w));
  TRY(oxvdb_file_writer_set_grid_stats(w, false));
  TRY(oxvdb_file_writer_meta_copy_from_file(w, f));
  grids = calloc(count + 1, sizeof *grids);
  types = calloc(count + 1, sizeof *types);
  if (!grids || !types) return 1;
  for (i = 0; i < count; i++) {
    TRY(oxvdb_file_grid_type(f, i, &type));
    if (type >= OXVDB_VALUE_TYPE_UNSUPPORTED) die("unsupported grid type", OXVDB_STATUS_UNSUPPORTED);
    types[i] = type;
    COPY[type](f, i, w, half, &grids[i]);
  }
  TRY(oxvdb_file_free(f));
  TRY(oxvdb_file_writer_write(w, out, codec, false));
  TRY(oxvdb_file_writer_free(w));
  for (i = 0; i < count; i++) FREE[types[i]](grids[i]);
  free(grids);
  free(types);
  return 0;
}

static int instance(const char *out) {
  oxvdb_file_writer *w = NULL;
  oxvdb_grid_f32 *d = NULL, *di = NULL;
  oxvdb_grid_i32 *l = NULL, *li = NULL;
  oxvdb_coord c;
  int i;
  TRY(oxvdb_grid_f32_new(0.5f, &d));
  TRY(oxvdb_grid_i32_new(-1, &l));
  for (i = 0; i < 300; i++) {
    c.x = i * 7 - 900;
    c.y = (i % 13) * 11;
    c.z = i * i % 517 - 200;
    TRY(oxvdb_grid_f32_set(d, c, (float)i * 0.125f));
    TRY(oxvdb_grid_i32_set(l, c, i * 3 - 100));
  }
  c.x = c.y = c.z = 4096;
  TRY(oxvdb_grid_f32_add_tile(d, 1, c, 2.0f, true));
  TRY(oxvdb_grid_f32_set_name(d, "density"));
  TRY(oxvdb_grid_i32_set_name(l, "labels"));
  TRY(oxvdb_grid_f32_new(0.0f, &di));
  TRY(oxvdb_grid_f32_set_name(di, "density_instance"));
  TRY(oxvdb_grid_f32_meta_set_string(di, "note", "instance"));
  {
    oxvdb_vec3d s = {2.0, 2.0, 2.0}, t = {1.0, -2.0, 3.0};
    TRY(oxvdb_grid_f32_set_scale_translation(di, s, t));
  }
  TRY(oxvdb_grid_i32_new(0, &li));
  TRY(oxvdb_grid_i32_set_name(li, "labels_instance"));
  TRY(oxvdb_grid_i32_meta_set_int64(li, "which", 3));
  TRY(oxvdb_file_writer_new(&w));
  TRY(oxvdb_file_writer_add_grid_f32(w, d));
  TRY(oxvdb_file_writer_add_grid_i32(w, l));
  TRY(oxvdb_file_writer_add_instance_f32(w, di, 0));
  TRY(oxvdb_file_writer_add_instance_i32(w, li, 1));
  TRY(oxvdb_file_writer_write(w, out, OXVDB_COMPRESSION_BLOSC, false));
  TRY(oxvdb_file_writer_free(w));
  TRY(oxvdb_grid_f32_free(d));
  TRY(oxvdb_grid_f32_free(di));
  TRY(oxvdb_grid_i32_free(l));
  TRY(oxvdb_grid_i32_free(li));
  return 0;
}

int main(int argc, char **argv) {
  if (argc == 3 && !strcmp(argv[1], "list")) return list(argv[2]);
  if (argc == 3 && !strcmp(argv[1], "instance")) return instance(argv[2]);
  if ((argc == 5 || (argc == 6 && !strcmp(argv[5], "half"))) && !strcmp(argv[1], "copy"))
    return copy(argv[2], argv[3], argv[4], argc == 6);
  fprintf(stderr, "usage: io_capi list FILE | copy IN OUT none|zip|blosc [half] | instance OUT\n");
  return 2;
}
