/* The header-inline accessor calls (oxvdb_accessor_*_get_inline, _set_inline,
 * _set_off_inline), once per value type: hits served from the accessor's public
 * prefix (a voxel of the cached leaf, a tile of the cached lower node, or of the tile or
 * background region the last _get found above it), misses, writes through another accessor and through the grid, a freed grid,
 * a freed accessor whose slot was reused, wrong handle types and NULLs, each checked
 * against the exported calls; then a random mix of inline and exported calls against
 * the grid's own reads. Built as C99 with -Wall -Wextra -Werror -pedantic and run under
 * ASan+UBSan and valgrind. */
#include <stdint.h>
#include <string.h>

#include "check.h"
#include "values.h"

/* A small deterministic generator (xorshift32). */
static uint32_t rng = 12345u;
static uint32_t next_random(void) {
  rng ^= rng << 13;
  rng ^= rng >> 17;
  rng ^= rng << 5;
  return rng;
}

static const oxvdb_handle_slot *slot_of(const void *handle) {
  return (const oxvdb_handle_slot *)((uintptr_t)handle &
                                     (((uintptr_t)1 << OXVDB_HANDLE_ADDRESS_BITS) - 1));
}

/* Every check of one value type S (C type V, oxvdb_value_type T). */
#define SUITE(S, V, T)                                                                        \
  static void suite_##S(int random_ops) {                                                     \
    oxvdb_grid_##S *g = NULL, *g2 = NULL;                                                     \
    oxvdb_accessor_##S *a = NULL, *b = NULL, *stale = NULL, *reused = NULL;                   \
    oxvdb_accessor_prefix *p;                                                                 \
    V bg = make_##S(0), v = bg, fake[OXVDB_LEAF_VOXELS];                                      \
    uint64_t bits[OXVDB_LEAF_MASK_WORDS];                                                     \
    void *real;                                                                               \
    bool on = false;                                                                          \
    uint64_t epoch;                                                                           \
    int i;                                                                                    \
                                                                                              \
    OK(oxvdb_grid_##S##_new(bg, &g));                                                         \
    OK(oxvdb_accessor_##S##_new(g, &a));                                                      \
    OK(oxvdb_accessor_##S##_new(g, &b));                                                      \
    p = oxvdb_accessor_prefix_of(a, T);                                                       \
    CHECK(p != NULL);                                                                         \
    CHECK(slot_of(a)->state >> 48 == OXVDB_ACCESSOR_PREFIX_VERSION);                          \
    CHECK(oxvdb_accessor_prefix_of(a, (T + 1) % 7) == NULL);                                  \
    CHECK(oxvdb_accessor_prefix_of(g, T) == NULL);                                            \
    CHECK(p->writable == 0 && p->leaf_origin.x == 1); /* nothing cached yet */                \
                                                                                              \
    /* Misses go to the library. */                                                           \
    OK(oxvdb_accessor_##S##_get_inline(a, xyz(1, 2, 3), &v));                                 \
    CHECK(eq_##S(v, expect_##S(false, bg)));                                                  \
    OK(oxvdb_accessor_##S##_set_inline(a, xyz(1, 2, 3), make_##S(5)));                        \
    CHECK(p->writable == 1);                                                                  \
    CHECK(p->leaf_origin.x == 0 && p->leaf_origin.y == 0 && p->leaf_origin.z == 0);           \
                                                                                              \
    /* Writes in the cached leaf: in place, one epoch bump each, as the exported call. */     \
    epoch = p->epoch;                                                                         \
    CHECK(*p->grid_epoch == epoch);                                                           \
    OK(oxvdb_accessor_##S##_set_inline(a, xyz(4, 5, 6), make_##S(7)));                        \
    CHECK(p->epoch == epoch + 1 && *p->grid_epoch == epoch + 1);                              \
    OK(oxvdb_grid_##S##_probe(g, xyz(4, 5, 6), &v, &on));                                     \
    CHECK(on && eq_##S(v, expect_##S(true, make_##S(7))));                                    \
    OK(oxvdb_accessor_##S##_set_off_inline(a, xyz(4, 5, 6)));                                 \
    CHECK(p->epoch == epoch + 2);                                                             \
    OK(oxvdb_grid_##S##_probe(g, xyz(4, 5, 6), &v, &on));                                     \
    CHECK(!on && eq_##S(v, expect_##S(false, make_##S(7))));                                  \
    OK(oxvdb_accessor_##S##_set_inline(a, xyz(4, 5, 6), make_##S(7)));                        \
                                                                                              \
    CHECK(oxvdb_accessor_prefix_voxel(p, xyz(4, 5, 6)) == (4 << 6 | 5 << 3 | 6));              \
    CHECK(oxvdb_accessor_prefix_voxel(p, xyz(8, 5, 6)) == OXVDB_PREFIX_NODE + (1 << 8));       \
    CHECK(oxvdb_accessor_prefix_voxel(p, xyz(128, 5, 6)) == -1);                              \
                                                                                              \
    /* Hits are read from the prefix: point it at another buffer for one call. */             \
    OK(oxvdb_accessor_##S##_get_inline(a, xyz(4, 5, 6), &v));                                 \
    CHECK(eq_##S(v, expect_##S(true, make_##S(7))));                                          \
    OK(oxvdb_accessor_##S##_get_inline(a, xyz(7, 7, 7), &v));                                 \
    CHECK(eq_##S(v, expect_##S(false, bg)));                                                  \
    for (i = 0; i < OXVDB_LEAF_VOXELS; i++) fake[i] = make_##S(9);                           \
    memset(bits, 0xFF, sizeof bits); /* bool and mask leaves hold bits */                     \
    real = p->values;                                                                         \
    p->values = T == OXVDB_VALUE_TYPE_BOOL || T == OXVDB_VALUE_TYPE_MASK ? (void *)bits       \
                                                                         : (void *)fake;      \
    OK(oxvdb_accessor_##S##_get_inline(a, xyz(0, 0, 0), &v));                                 \
    p->values = real;                                                                         \
    CHECK(eq_##S(v, make_##S(9)));                                                            \
    OK(oxvdb_accessor_##S##_get(a, xyz(0, 0, 0), &v));                                        \
    CHECK(eq_##S(v, expect_##S(false, bg)));                                                  \
                                                                                              \
    /* A read leaves the cache read-only: the next inline write goes to the library,         \
     * which makes it writable again. */                                                      \
    OK(oxvdb_accessor_##S##_get(a, xyz(4, 5, 6), &v));                                        \
    CHECK(p->writable == 0);                                                                  \
    OK(oxvdb_accessor_##S##_set_inline(a, xyz(3, 3, 3), make_##S(3)));                        \
    CHECK(p->writable == 1);                                                                  \
                                                                                              \
    /* A write through another accessor or the grid: the epoch moved, a's next read           \
     * goes to the library and sees it. */                                                    \
    OK(oxvdb_accessor_##S##_set(b, xyz(2, 2, 2), make_##S(11)));                              \
    CHECK(*p->grid_epoch != p->epoch);                                                        \
    CHECK(!oxvdb_accessor_prefix_fresh(p));                                                   \
    OK(oxvdb_accessor_##S##_get_inline(a, xyz(2, 2, 2), &v));                                 \
    CHECK(eq_##S(v, expect_##S(true, make_##S(11))));                                         \
    CHECK(*p->grid_epoch == p->epoch);                                                        \
    CHECK(oxvdb_accessor_prefix_fresh(p));                                                    \
    OK(oxvdb_grid_##S##_set(g, xyz(2, 2, 2), make_##S(13)));                                  \
    OK(oxvdb_accessor_##S##_get_inline(a, xyz(2, 2, 2), &v));                                 \
    CHECK(eq_##S(v, expect_##S(true, make_##S(13))));                                         \
    OK(oxvdb_grid_##S##_clear(g));                                                            \
    OK(oxvdb_accessor_##S##_get_inline(a, xyz(2, 2, 2), &v));                                 \
    CHECK(eq_##S(v, expect_##S(false, bg)));                                                  \
    OK(oxvdb_accessor_##S##_set_inline(a, xyz(-1, -1, -1), make_##S(15)));                    \
    CHECK(p->leaf_origin.x == -8 && p->leaf_origin.y == -8 && p->leaf_origin.z == -8);        \
    OK(oxvdb_accessor_##S##_set_inline(a, xyz(-8, -3, -5), make_##S(17)));                    \
    OK(oxvdb_grid_##S##_get(g, xyz(-8, -3, -5), &v));                                         \
    CHECK(eq_##S(v, expect_##S(true, make_##S(17))));                                         \
    OK(oxvdb_accessor_##S##_get_inline(b, xyz(-8, -3, -5), &v));                              \
    CHECK(eq_##S(v, expect_##S(true, make_##S(17))));                                         \
                                                                                              \
    /* Tiles and background: a _get that no leaf answers shows the region of one value    \
     * it found (a leaf-sized tile, a 128^3 tile, a root-level region), and _get_inline   \
     * then answers the region from the prefix; writes there go to the library. */        \
    OK(oxvdb_grid_##S##_add_tile(g, 1, xyz(64, 0, 0), make_##S(21), true));               \
    OK(oxvdb_grid_##S##_add_tile(g, 2, xyz(256, 0, 0), make_##S(22), false));             \
    OK(oxvdb_accessor_##S##_get(a, xyz(65, 1, 2), &v));                                   \
    CHECK(eq_##S(v, expect_##S(true, make_##S(21))));                                     \
    /* the cached lower node answers its tiles (slot 8 << 8 here) */                      \
    CHECK(oxvdb_accessor_prefix_voxel(p, xyz(71, 7, 7)) == OXVDB_PREFIX_NODE + (8 << 8)); \
    CHECK(oxvdb_accessor_prefix_voxel(p, xyz(72, 7, 7)) == OXVDB_PREFIX_NODE + (9 << 8)); \
    CHECK(oxvdb_accessor_prefix_voxel(p, xyz(128, 0, 0)) == -1);                          \
    OK(oxvdb_accessor_##S##_get_inline(a, xyz(72, 7, 7), &v));                            \
    CHECK(eq_##S(v, expect_##S(false, bg)));                                              \
    OK(oxvdb_accessor_##S##_get(a, xyz(300, 10, 10), &v));                                \
    CHECK(p->tile_mask == ~127 && p->tile_origin.x == 256 && p->tile_origin.y == 0);      \
    { /* served from the prefix: change its region's value for one call */                \
      V w = expect_##S(false, make_##S(23));                                              \
      oxvdb_tile_value saved = p->tile_value;                                             \
      memcpy(&p->tile_value, &w, sizeof w);                                               \
      OK(oxvdb_accessor_##S##_get_inline(a, xyz(301, 3, 3), &v));                         \
      p->tile_value = saved;                                                              \
      CHECK(eq_##S(v, w));                                                                \
    }                                                                                     \
    OK(oxvdb_accessor_##S##_get_inline(a, xyz(70, 3, 3), &v));                            \
    CHECK(eq_##S(v, expect_##S(true, make_##S(21))));                                     \
    OK(oxvdb_accessor_##S##_get_inline(a, xyz(300, 10, 10), &v));                         \
    CHECK(eq_##S(v, expect_##S(false, make_##S(22))));                                    \
    CHECK(p->tile_mask == ~127 && p->tile_origin.x == 256 && p->tile_origin.y == 0);      \
    OK(oxvdb_accessor_##S##_get_inline(a, xyz(383, 127, 0), &v));                         \
    CHECK(eq_##S(v, expect_##S(false, make_##S(22))));                                    \
    OK(oxvdb_accessor_##S##_get_inline(a, xyz(5000, -5000, 5000), &v));                   \
    CHECK(eq_##S(v, expect_##S(false, bg)));                                              \
    CHECK(p->tile_mask == ~4095 && p->tile_origin.x == 4096 && p->tile_origin.y == -8192 &&\
          p->tile_origin.z == 4096);                                                      \
    OK(oxvdb_accessor_##S##_get_inline(a, xyz(4096, -4097, 8191), &v));                   \
    CHECK(eq_##S(v, expect_##S(false, bg)));                                              \
    OK(oxvdb_accessor_##S##_set_inline(a, xyz(5000, -5000, 5000), make_##S(24)));         \
    CHECK(p->tile_origin.x == 1); /* a write shows no region */                           \
    OK(oxvdb_accessor_##S##_get_inline(a, xyz(5000, -5000, 5000), &v));                   \
    CHECK(eq_##S(v, expect_##S(true, make_##S(24))));                                     \
    OK(oxvdb_accessor_##S##_get(a, xyz(301, 10, 10), &v));                                \
    OK(oxvdb_grid_##S##_set(g, xyz(300, 10, 10), make_##S(25))); /* the grid changes */   \
    OK(oxvdb_accessor_##S##_get_inline(a, xyz(300, 10, 10), &v));                         \
    CHECK(eq_##S(v, expect_##S(true, make_##S(25))));                                     \
    OK(oxvdb_accessor_##S##_get_inline(a, xyz(301, 10, 10), &v));                         \
    CHECK(eq_##S(v, expect_##S(false, make_##S(22))));                                    \
                                                                                          \
    /* NULLs and handles of another type: the library's statuses. */                          \
    EXPECT_STATUS(OXVDB_STATUS_NULL_POINTER,                                                  \
                  oxvdb_accessor_##S##_get_inline(a, xyz(-1, -1, -1), NULL));                 \
    EXPECT_STATUS(OXVDB_STATUS_NULL_POINTER,                                                  \
                  oxvdb_accessor_##S##_get_inline(NULL, xyz(0, 0, 0), &v));                   \
    EXPECT_STATUS(OXVDB_STATUS_NULL_POINTER,                                                  \
                  oxvdb_accessor_##S##_set_inline(NULL, xyz(0, 0, 0), bg));                   \
    EXPECT_STATUS(OXVDB_STATUS_WRONG_HANDLE_TYPE,                                             \
                  oxvdb_accessor_##S##_get_inline((oxvdb_accessor_##S *)(void *)g,            \
                                                  xyz(0, 0, 0), &v));                         \
    EXPECT_STATUS(OXVDB_STATUS_WRONG_HANDLE_TYPE,                                             \
                  oxvdb_accessor_##S##_set_off_inline((oxvdb_accessor_##S *)(void *)g,        \
                                                      xyz(0, 0, 0)));                         \
                                                                                              \
    /* A random mix against the grid's own reads. */                                          \
    for (i = 0; i < random_ops; i++) {                                                        \
      uint32_t r = next_random();                                                             \
      oxvdb_coord c = xyz((int32_t)(r % 24) - 12, (int32_t)(r / 24 % 24) - 12,                \
                          (int32_t)(r / 576 % 24) - 12);                                      \
      V got, want;                                                                            \
      switch (r / 13824 % 6) {                                                                \
      case 0:                                                                                 \
      case 1:                                                                                 \
        OK(oxvdb_accessor_##S##_set_inline(a, c, make_##S(i)));                               \
        break;                                                                                \
      case 2:                                                                                 \
        OK(oxvdb_accessor_##S##_set_off_inline(a, c));                                        \
        break;                                                                                \
      case 3:                                                                                 \
        OK(oxvdb_accessor_##S##_set(b, c, make_##S(-i)));                                     \
        break;                                                                                \
      case 4:                                                                                 \
        OK(oxvdb_accessor_##S##_get(a, c, &got));                                             \
        break;                                                                                \
      default:                                                                                \
        if (r % 7 == 0) OK(oxvdb_grid_##S##_set_off(g, c));                                   \
        break;                                                                                \
      }                                                                                       \
      OK(oxvdb_accessor_##S##_get_inline(a, c, &got));                                        \
      OK(oxvdb_grid_##S##_get(g, c, &want));                                                  \
      CHECK(eq_##S(got, want));                                                               \
    }                                                                                         \
                                                                                              \
    /* A freed grid: every inline call gets the library's FREED_HANDLE. */                    \
    OK(oxvdb_grid_##S##_free(g));                                                             \
    EXPECT_STATUS(OXVDB_STATUS_FREED_HANDLE,                                                  \
                  oxvdb_accessor_##S##_get_inline(a, xyz(-1, -1, -1), &v));                   \
    EXPECT_STATUS(OXVDB_STATUS_FREED_HANDLE,                                                  \
                  oxvdb_accessor_##S##_set_inline(a, xyz(-1, -1, -1), bg));                   \
    EXPECT_STATUS(OXVDB_STATUS_FREED_HANDLE,                                                  \
                  oxvdb_accessor_##S##_set_off_inline(a, xyz(-1, -1, -1)));                   \
    /* ... also once a new grid has its slot. */                                              \
    OK(oxvdb_grid_##S##_new(bg, &g2));                                                        \
    CHECK(slot_of(g2) == slot_of(g) && (void *)g2 != (void *)g);                              \
    EXPECT_STATUS(OXVDB_STATUS_FREED_HANDLE,                                                  \
                  oxvdb_accessor_##S##_get_inline(a, xyz(-1, -1, -1), &v));                   \
    EXPECT_STATUS(OXVDB_STATUS_FREED_HANDLE, oxvdb_accessor_##S##_clear(a));                  \
                                                                                              \
    /* A freed accessor, and one whose slot a new accessor has. */                            \
    stale = a;                                                                                \
    OK(oxvdb_accessor_##S##_free(a));                                                         \
    EXPECT_STATUS(OXVDB_STATUS_FREED_HANDLE,                                                  \
                  oxvdb_accessor_##S##_get_inline(stale, xyz(0, 0, 0), &v));                  \
    OK(oxvdb_accessor_##S##_new(g2, &reused));                                                \
    CHECK(slot_of(reused) == slot_of(stale) && (void *)reused != (void *)stale);              \
    OK(oxvdb_accessor_##S##_set_inline(reused, xyz(0, 0, 0), make_##S(19)));                  \
    EXPECT_STATUS(OXVDB_STATUS_FREED_HANDLE,                                                  \
                  oxvdb_accessor_##S##_get_inline(stale, xyz(0, 0, 0), &v));                  \
    EXPECT_STATUS(OXVDB_STATUS_FREED_HANDLE,                                                  \
                  oxvdb_accessor_##S##_set_inline(stale, xyz(0, 0, 0), bg));                  \
    EXPECT_STATUS(OXVDB_STATUS_FREED_HANDLE, oxvdb_accessor_##S##_free(stale));               \
    OK(oxvdb_accessor_##S##_get_inline(reused, xyz(0, 0, 0), &v));                            \
    CHECK(eq_##S(v, expect_##S(true, make_##S(19))));                                         \
    OK(oxvdb_accessor_##S##_free(reused));                                                    \
    OK(oxvdb_accessor_##S##_free(b));                                                         \
    OK(oxvdb_grid_##S##_free(g2));                                                            \
  }

SUITE(f32, float, OXVDB_VALUE_TYPE_F32)
SUITE(f64, double, OXVDB_VALUE_TYPE_F64)
SUITE(i32, int32_t, OXVDB_VALUE_TYPE_I32)
SUITE(i64, int64_t, OXVDB_VALUE_TYPE_I64)
SUITE(bool, bool, OXVDB_VALUE_TYPE_BOOL)
SUITE(vec3f, oxvdb_vec3f, OXVDB_VALUE_TYPE_VEC3F)
SUITE(mask, bool, OXVDB_VALUE_TYPE_MASK)

int main(void) {
  suite_f32(20000);
  suite_f64(2000);
  suite_i32(2000);
  suite_i64(2000);
  suite_bool(2000);
  suite_vec3f(2000);
  suite_mask(2000);
  printf("test_inline: %ld checks passed\n", checks_passed);
  return 0;
}
