/* Every exported function with each documented misuse its signature admits (issue 19).
 * The cases come from gen_misuse.py, which reads oxvdb.h (build/misuse_cases.h), so a
 * new function is swept without anyone writing its test. For each function, with valid
 * arguments everywhere else (handles made fresh for each call):
 *   - each pointer argument NULL (handles, handle outputs, inputs, outputs, strings):
 *     OXVDB_STATUS_NULL_POINTER (header Rule 1); `_free(NULL)` and the inputs and
 *     outputs that a function documents as optional (gen_misuse.py's OPTIONAL_IN and
 *     OPTIONAL): OXVDB_STATUS_OK;
 *   - each handle argument a freed handle of its type: OXVDB_STATUS_FREED_HANDLE;
 *   - each handle argument a live handle of two other types (the same family of another
 *     value type, another family): OXVDB_STATUS_WRONG_HANDLE_TYPE;
 *   - each handle argument a readable pointer that is no handle (zeros, a pattern):
 *     OXVDB_STATUS_INVALID_HANDLE (Rule 2);
 *   - an accessor, value iterator or leaf cursor whose grid was freed: FREED_HANDLE (its
 *     `_free`: OK); a file writer's `_write` with an added grid freed: FREED_HANDLE.
 * Grids are made as the valid call needs them (gen_misuse.py's PREP: the level-set class
 * for the ray intersectors). Each failure must leave a last-error message and write none
 * of the outputs. Cases the
 * generator lists as known failures must fail; once one passes, this test fails until
 * its entry is removed from gen_misuse.py.
 *
 *   test_misuse DIR      (writes DIR/misuse.vdb, the file the file functions read)
 */
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <oxvdb.h>

#define MAX_ARGS 10
#define BUF_WORDS 512 /* 4 KiB per output or input argument */
#define OUT_BYTE 0xA5

#define XYZ(x, y, z) ((oxvdb_coord){(x), (y), (z)})
#define V3F(v) ((oxvdb_vec3f){(v), (v), (v)})
#define V3D(v) ((oxvdb_vec3d){(v), (v), (v)})
#define BOX(a, b) ((oxvdb_bbox){XYZ(a, a, a), XYZ(b, b, b)})

/* The value types: suffix, id suffix, the C value type, a background, a voxel value. */
#define VALUE_TYPES(X)                                                               \
  X(f32, F32, float, 1.0f, 0.5f)                                                     \
  X(f64, F64, double, 1.0, 0.5)                                                      \
  X(i32, I32, int32_t, 1, 2)                                                         \
  X(i64, I64, int64_t, 1, 2)                                                         \
  X(bool, BOOL, bool, false, true)                                                   \
  X(vec3f, VEC3F, oxvdb_vec3f, V3F(1.0f), V3F(0.5f))                                 \
  X(mask, MASK, bool, false, true)

/* Handle ids: four families per value type (in VALUE_TYPES order), then files, file
 * writers and meshes. */
enum { F_GRID, F_ACC, F_ITER, F_CURSOR, FAMILIES };
enum handle_id {
#define HANDLE_IDS(t, T, V, BG, VAL) H_GRID_##T, H_ACC_##T, H_ITER_##T, H_CURSOR_##T,
  VALUE_TYPES(HANDLE_IDS)
#undef HANDLE_IDS
  H_FILE,
  H_WRITER,
  H_MESH,
  H_COUNT
};
#define N_TYPES (H_FILE / FAMILIES)

enum arg_kind { A_VALUE, A_HANDLE, A_HANDLE_OUT, A_STR, A_IN, A_IN_OPTIONAL, A_OUT,
                A_OUT_OPTIONAL };
/* What the valid call needs of its grids: nothing, the class "level set", or voxels that
 * fast sweeping can solve (P_SWEEP). */
enum prep { P_NONE, P_LEVEL_SET, P_SWEEP };
enum in_fill { IN_ZERO, IN_IDENTITY, IN_PARTICLES_OPTIONS };
enum misuse { M_NONE, M_NULL, M_FREED, M_WRONG, M_NOT_HANDLE, M_PARENT_FREED };
static const char *const MISUSE_NAME[] = {"none", "NULL", "freed handle", "wrong handle type",
                                          "not a handle", "parent freed"};

struct arg_spec {
  int kind;
  int id; /* handle id (A_HANDLE, A_HANDLE_OUT) or in_fill (A_IN) */
  const char *str; /* A_STR: the string; "@in" / "@out": the test file / an output path */
};
struct fn_case {
  const char *name;
  oxvdb_status (*call)(void *const *p);
  int nargs;
  struct arg_spec args[MAX_ARGS];
  int known;         /* a misuse that fails today (M_NONE: none) */
  const char *known_why;
  int prep;          /* enum prep */
};

/* The velocity callback of the advection calls: no motion. */
static void misuse_velocity(void *user, oxvdb_vec3d world, double time, oxvdb_vec3d *out)
{
  (void)user;
  (void)world;
  (void)time;
  *out = V3D(0.0);
}

/* The fields the fast-sweeping extension calls get in their valid calls. */
static double misuse_ext(void *user, oxvdb_vec3d world)
{
  (void)user;
  return world.x;
}
static oxvdb_vec3d misuse_ext_vec3(void *user, oxvdb_vec3d world)
{
  (void)user;
  return world;
}

#include "misuse_cases.h"

static char in_path[4096], out_path[4096];

static void die(const char *what, oxvdb_status s)
{
  fprintf(stderr, "test_misuse: setup: %s returned %s: %s\n", what, oxvdb_status_name(s),
          oxvdb_last_error_message());
  exit(2);
}
#define SETUP(call)                                                                  \
  do {                                                                               \
    oxvdb_status s_ = (call);                                                        \
    if (s_ != OXVDB_STATUS_OK) die(#call, s_);                                       \
  } while (0)

/* ---- Valid handles, per value type. ---- */

struct type_ops {
  void *(*grid)(void);
  void *(*child[FAMILIES])(void *grid); /* [F_ACC], [F_ITER], [F_CURSOR] */
  oxvdb_status (*release[FAMILIES])(void *h);
  void (*add)(oxvdb_file_writer *w, void *grid);
};

/* A grid with one active voxel (one leaf), metadata of each type under "i", "d", "b",
 * "v", "s", named "g_<type>". */
#define TYPE_FNS(t, T, V, BG, VAL)                                                   \
  static void *grid_##t(void)                                                        \
  {                                                                                  \
    oxvdb_grid_##t *g = NULL;                                                        \
    SETUP(oxvdb_grid_##t##_new(BG, &g));                                             \
    SETUP(oxvdb_grid_##t##_set(g, XYZ(0, 0, 0), VAL));                               \
    SETUP(oxvdb_grid_##t##_set_name(g, "g_" #t));                                    \
    SETUP(oxvdb_grid_##t##_meta_set_int64(g, "i", 7));                               \
    SETUP(oxvdb_grid_##t##_meta_set_double(g, "d", 0.25));                           \
    SETUP(oxvdb_grid_##t##_meta_set_bool(g, "b", true));                             \
    SETUP(oxvdb_grid_##t##_meta_set_vec3d(g, "v", V3D(1.0)));                        \
    SETUP(oxvdb_grid_##t##_meta_set_string(g, "s", "text"));                         \
    return g;                                                                        \
  }                                                                                  \
  static void *acc_##t(void *g)                                                      \
  {                                                                                  \
    oxvdb_accessor_##t *a = NULL;                                                    \
    SETUP(oxvdb_accessor_##t##_new((oxvdb_grid_##t *)g, &a));                        \
    return a;                                                                        \
  }                                                                                  \
  static void *iter_##t(void *g)                                                     \
  {                                                                                  \
    oxvdb_value_iter_##t *it = NULL;                                                 \
    SETUP(oxvdb_value_iter_##t##_new((oxvdb_grid_##t *)g, OXVDB_VALUE_FILTER_ALL, &it)); \
    return it;                                                                       \
  }                                                                                  \
  static void *cursor_##t(void *g)                                                   \
  {                                                                                  \
    oxvdb_leaf_cursor_##t *c = NULL;                                                 \
    SETUP(oxvdb_leaf_cursor_##t##_new((oxvdb_grid_##t *)g, &c));                     \
    return c;                                                                        \
  }                                                                                  \
  static oxvdb_status free_grid_##t(void *h) { return oxvdb_grid_##t##_free(h); }    \
  static oxvdb_status free_acc_##t(void *h) { return oxvdb_accessor_##t##_free(h); } \
  static oxvdb_status free_iter_##t(void *h) { return oxvdb_value_iter_##t##_free(h); } \
  static oxvdb_status free_cursor_##t(void *h) { return oxvdb_leaf_cursor_##t##_free(h); } \
  static void add_##t(oxvdb_file_writer *w, void *g)                                 \
  {                                                                                  \
    SETUP(oxvdb_file_writer_add_grid_##t(w, (oxvdb_grid_##t *)g));                   \
  }
VALUE_TYPES(TYPE_FNS)
#undef TYPE_FNS

static const struct type_ops OPS[N_TYPES] = {
#define TYPE_OPS(t, T, V, BG, VAL)                                                   \
  {grid_##t,                                                                         \
   {NULL, acc_##t, iter_##t, cursor_##t},                                            \
   {free_grid_##t, free_acc_##t, free_iter_##t, free_cursor_##t},                    \
   add_##t},
    VALUE_TYPES(TYPE_OPS)
#undef TYPE_OPS
};

/* Gives the grid handle `h` of id `id` what `prep` asks for. */
static void prepare(int prep, int id, void *h)
{
  if (prep == P_LEVEL_SET && id == H_GRID_F32)
    SETUP(oxvdb_grid_f32_meta_set_string((oxvdb_grid_f32 *)h, "class", "level set"));
  if (prep == P_LEVEL_SET && id == H_GRID_F64)
    SETUP(oxvdb_grid_f64_meta_set_string((oxvdb_grid_f64 *)h, "class", "level set"));
  if (prep == P_SWEEP && id == H_GRID_F32) {
    SETUP(oxvdb_grid_f32_set((oxvdb_grid_f32 *)h, XYZ(-1, 0, 0), -0.5f));
    SETUP(oxvdb_grid_f32_set((oxvdb_grid_f32 *)h, XYZ(1, 0, 0), 1.5f));
  }
  if (prep == P_SWEEP && id == H_GRID_F64) {
    SETUP(oxvdb_grid_f64_set((oxvdb_grid_f64 *)h, XYZ(-1, 0, 0), -0.5));
    SETUP(oxvdb_grid_f64_set((oxvdb_grid_f64 *)h, XYZ(1, 0, 0), 1.5));
  }
  if (prep == P_SWEEP && id == H_GRID_MASK)
    SETUP(oxvdb_grid_mask_set((oxvdb_grid_mask *)h, XYZ(5, 0, 0), true));
}

/* The handles one call uses, freed after it (children first). */
struct pool {
  int n;
  int id[64];
  void *h[64];
};

static void *pool_add(struct pool *p, int id, void *h)
{
  if (p->n == 64) {
    fprintf(stderr, "test_misuse: pool full\n");
    exit(2);
  }
  p->id[p->n] = id;
  p->h[p->n++] = h;
  return h;
}

static oxvdb_status release(int id, void *h)
{
  if (id == H_FILE) return oxvdb_file_free(h);
  if (id == H_WRITER) return oxvdb_file_writer_free(h);
  if (id == H_MESH) return oxvdb_mesh_free(h);
  return OPS[id / FAMILIES].release[id % FAMILIES](h);
}

/* Frees what the pool holds; statuses are ignored (a call under test may have freed or
 * consumed one already, which its own check reports). */
static void pool_free(struct pool *p)
{
  while (p->n > 0) {
    p->n--;
    (void)release(p->id[p->n], p->h[p->n]);
  }
}

static oxvdb_file_writer *writer_with_grids(struct pool *p, void **first_grid)
{
  oxvdb_file_writer *w = NULL;
  SETUP(oxvdb_file_writer_new(&w));
  for (int t = 0; t < N_TYPES; t++) {
    void *g = pool_add(p, t * FAMILIES + F_GRID, OPS[t].grid());
    if (t == 0 && first_grid) *first_grid = g;
    OPS[t].add(w, g);
  }
  return w;
}

/* A live, valid handle of type `id`, owned by the pool. */
static void *make(struct pool *p, int id)
{
  if (id == H_FILE) {
    oxvdb_file *f = NULL;
    SETUP(oxvdb_file_open(in_path, &f));
    return pool_add(p, id, f);
  }
  if (id == H_WRITER) {
    oxvdb_file_writer *w = writer_with_grids(p, NULL);
    return pool_add(p, id, w);
  }
  if (id == H_MESH) { /* the test grid has no surface: an empty mesh */
    oxvdb_mesh *m = NULL;
    SETUP(oxvdb_grid_f32_volume_to_mesh(pool_add(p, H_GRID_F32, OPS[0].grid()), NULL, &m));
    return pool_add(p, id, m);
  }
  const struct type_ops *ops = &OPS[id / FAMILIES];
  void *g = pool_add(p, id - id % FAMILIES, ops->grid());
  if (id % FAMILIES == F_GRID) return g;
  return pool_add(p, id, ops->child[id % FAMILIES](g));
}

/* A handle of type `id` whose parent is freed: an accessor, iterator or cursor whose grid
 * was freed, or a writer one of whose grids was. */
static void *orphan(struct pool *p, int id)
{
  if (id == H_WRITER) {
    void *g = NULL;
    oxvdb_file_writer *w = writer_with_grids(p, &g);
    SETUP(release(H_GRID_F32, g));
    for (int i = 0; i < p->n; i++)
      if (p->h[i] == g) p->id[i] = H_GRID_F32, p->h[i] = NULL; /* freed: free(NULL) */
    return pool_add(p, id, w);
  }
  const struct type_ops *ops = &OPS[id / FAMILIES];
  void *g = ops->grid();
  void *c = ops->child[id % FAMILIES](g);
  SETUP(ops->release[F_GRID](g));
  return pool_add(p, id, c);
}

/* A freed handle of type `id` (made once, kept: a freed handle is never reused). */
static void *freed(int id)
{
  static void *cache[H_COUNT];
  if (!cache[id]) {
    struct pool p = {0};
    cache[id] = make(&p, id);
    pool_free(&p);
  }
  return cache[id];
}

/* Another handle type than `id`: variant 0 the same family of another value type (file
 * and writer: each other), variant 1 another family (or a grid). */
static int wrong(int id, int variant)
{
  if (id == H_FILE) return variant == 0 ? H_WRITER : H_GRID_F32;
  if (id == H_WRITER) return variant == 0 ? H_FILE : H_GRID_F32;
  if (id == H_MESH) return variant == 0 ? H_FILE : H_GRID_F32;
  const int t = id / FAMILIES, f = id % FAMILIES;
  if (variant == 0) return (t == 0 ? 1 : 0) * FAMILIES + f;
  return t * FAMILIES + (f == F_GRID ? F_ACC : F_GRID);
}

/* Readable memory that holds no handle. */
static uint64_t not_handle[2][16];

static bool is_free_fn(const struct fn_case *c)
{
  const size_t n = strlen(c->name);
  return c->nargs == 1 && c->args[0].kind == A_HANDLE && n > 5 &&
         strcmp(c->name + n - 5, "_free") == 0;
}

static bool takes_parent(const struct fn_case *c)
{
  if (c->args[0].kind != A_HANDLE) return false;
  const int id = c->args[0].id;
  if (id == H_WRITER) return strcmp(c->name, "oxvdb_file_writer_write") == 0;
  return id < H_FILE && id % FAMILIES != F_GRID;
}

static long calls, failures, known_seen;

/* One call of `c` with misuse `m` on argument `arg` (variant `v`); reports a mismatch. */
static void run(const struct fn_case *c, int m, int arg, int v)
{
  static uint64_t bufs[MAX_ARGS][BUF_WORDS];
  static const oxvdb_mat34 identity = {{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}}};
  char sentinel = 0;
  void *slots[MAX_ARGS];
  void *p[MAX_ARGS];
  struct pool pool = {0};
  oxvdb_status want = OXVDB_STATUS_OK;
  for (int i = 0; i < c->nargs; i++) {
    const struct arg_spec *a = &c->args[i];
    p[i] = NULL;
    slots[i] = &sentinel;
    switch (a->kind) {
    case A_HANDLE:
      if (i == arg && m == M_PARENT_FREED) p[i] = orphan(&pool, a->id);
      else if (i != arg) p[i] = make(&pool, a->id);
      if (i != arg) prepare(c->prep, a->id, p[i]);
      break;
    case A_HANDLE_OUT: p[i] = &slots[i]; break;
    case A_STR:
      p[i] = strcmp(a->str, "@in") == 0    ? in_path
             : strcmp(a->str, "@out") == 0 ? out_path
                                           : (void *)a->str;
      break;
    case A_IN:
    case A_IN_OPTIONAL:
      memset(bufs[i], 0, sizeof bufs[i]);
      if (a->id == IN_IDENTITY) memcpy(bufs[i], &identity, sizeof identity);
      if (a->id == IN_PARTICLES_OPTIONS)
        oxvdb_particles_options_default((oxvdb_particles_options *)bufs[i]);
      p[i] = bufs[i];
      break;
    case A_OUT:
    case A_OUT_OPTIONAL:
      memset(bufs[i], OUT_BYTE, sizeof bufs[i]);
      p[i] = bufs[i];
      break;
    default: break;
    }
  }
  switch (m) {
  case M_NULL:
    p[arg] = NULL;
    want = is_free_fn(c) || c->args[arg].kind == A_OUT_OPTIONAL ||
                   c->args[arg].kind == A_IN_OPTIONAL
               ? OXVDB_STATUS_OK
               : OXVDB_STATUS_NULL_POINTER;
    break;
  case M_FREED: p[arg] = freed(c->args[arg].id); want = OXVDB_STATUS_FREED_HANDLE; break;
  case M_WRONG:
    p[arg] = make(&pool, wrong(c->args[arg].id, v));
    want = OXVDB_STATUS_WRONG_HANDLE_TYPE;
    break;
  case M_NOT_HANDLE: p[arg] = not_handle[v]; want = OXVDB_STATUS_INVALID_HANDLE; break;
  case M_PARENT_FREED: want = is_free_fn(c) ? OXVDB_STATUS_OK : OXVDB_STATUS_FREED_HANDLE; break;
  default: break;
  }
  if (m == M_PARENT_FREED && is_free_fn(c)) pool.n--; /* freed by the call itself */

  calls++;
  const oxvdb_status got = c->call(p);
  const char *msg = oxvdb_last_error_message();
  char why[256] = "";
  if (got != want)
    snprintf(why, sizeof why, "returned %s", oxvdb_status_name(got));
  else if (got != OXVDB_STATUS_OK && msg[0] == '\0')
    snprintf(why, sizeof why, "failed without a message");
  for (int i = 0; i < c->nargs && !why[0] && got != OXVDB_STATUS_OK; i++) {
    const unsigned char *b = (const unsigned char *)bufs[i];
    if (c->args[i].kind == A_HANDLE_OUT && slots[i] != &sentinel)
      snprintf(why, sizeof why, "wrote output %d on failure", i);
    if ((c->args[i].kind == A_OUT || c->args[i].kind == A_OUT_OPTIONAL) && i != arg)
      for (size_t k = 0; k < sizeof bufs[i]; k++)
        if (b[k] != OUT_BYTE) {
          snprintf(why, sizeof why, "wrote output %d on failure", i);
          break;
        }
  }
  for (int i = 0; i < c->nargs; i++) /* a handle made by a call that should have failed */
    if (c->args[i].kind == A_HANDLE_OUT && slots[i] != &sentinel && slots[i])
      pool_add(&pool, c->args[i].id, slots[i]);
  pool_free(&pool);

  const bool is_known = c->known == m;
  if (is_known && why[0]) {
    known_seen++;
    return;
  }
  if (is_known) {
    snprintf(why, sizeof why, "now works: remove its KNOWN entry from gen_misuse.py (%s)",
             c->known_why);
  }
  if (why[0]) {
    failures++;
    fprintf(stderr, "FAIL %s, argument %d %s (variant %d): want %s, %s (%s)\n", c->name, arg,
            MISUSE_NAME[m], v, oxvdb_status_name(want), why,
            got == OXVDB_STATUS_OK ? "no error" : msg);
  }
}

/* Writes the file the file functions read: one grid of each type, in VALUE_TYPES order,
 * and file metadata of each type. */
static void write_test_file(void)
{
  struct pool p = {0};
  oxvdb_file_writer *w = writer_with_grids(&p, NULL);
  SETUP(oxvdb_file_writer_meta_set_int64(w, "i", 7));
  SETUP(oxvdb_file_writer_meta_set_double(w, "d", 0.25));
  SETUP(oxvdb_file_writer_meta_set_bool(w, "b", true));
  SETUP(oxvdb_file_writer_meta_set_vec3d(w, "v", V3D(1.0)));
  SETUP(oxvdb_file_writer_meta_set_string(w, "s", "text"));
  SETUP(oxvdb_file_writer_write(w, in_path, OXVDB_COMPRESSION_ZIP, false));
  SETUP(oxvdb_file_writer_free(w));
  pool_free(&p);
}

int main(int argc, char **argv)
{
  if (argc != 2) {
    fprintf(stderr, "usage: test_misuse DIR\n");
    return 2;
  }
  snprintf(in_path, sizeof in_path, "%s/misuse.vdb", argv[1]);
  snprintf(out_path, sizeof out_path, "%s/misuse_out.vdb", argv[1]);
  memset(not_handle[1], 0x5A, sizeof not_handle[1]);
  write_test_file();

  const size_t n = sizeof CASES / sizeof CASES[0];
  for (size_t k = 0; k < n; k++) {
    const struct fn_case *c = &CASES[k];
    for (int i = 0; i < c->nargs; i++) {
      const int kind = c->args[i].kind;
      if (kind == A_VALUE) continue;
      run(c, M_NULL, i, 0);
      if (kind != A_HANDLE) continue;
      run(c, M_FREED, i, 0);
      run(c, M_WRONG, i, 0);
      run(c, M_WRONG, i, 1);
      run(c, M_NOT_HANDLE, i, 0);
      run(c, M_NOT_HANDLE, i, 1);
    }
    if (takes_parent(c)) run(c, M_PARENT_FREED, 0, 0);
  }
  size_t untested = 0;
  while (UNTESTED[untested][0]) untested++;
  printf("test_misuse: %zu functions swept (%zu without a pointer argument left out), "
         "%ld calls, %ld known failures, %ld failed\n",
         n, untested, calls, known_seen, failures);
  remove(out_path);
  return failures == 0 ? 0 : 1;
}
