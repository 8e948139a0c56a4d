/* Many threads read one grid at once, each with its own accessor (the header's thread
 * rule 3) through the exported and the header-inline calls, plus concurrent grid batch
 * reads and a leaf cursor shared through _at. Every value is checked against the
 * analytic input it was built from. Then pairs of threads race to free one handle:
 * exactly one of them frees it. */
#include <math.h>
#include <pthread.h>
#include <stdint.h>

#include "check.h"
#include "values.h"

#define THREADS 4
#define RADIUS 30.0
#define HALF_WIDTH 3.0
#define EXTENT 34 /* checked region: [-EXTENT, EXTENT]^3 */
#define BOX_LO 1000
#define BOX_HI 1127 /* a filled box of active tiles */
#define TILE_VALUE 7.0f

static oxvdb_grid_f32 *grid;
static oxvdb_leaf_cursor_f32 *cursor;
static size_t leaf_total;

/* The value and state the grid must hold at (x, y, z). */
static float expected(int x, int y, int z, bool *on) {
  double d;
  if (x >= BOX_LO && x <= BOX_HI && y >= BOX_LO && y <= BOX_HI && z >= BOX_LO && z <= BOX_HI) {
    *on = true;
    return TILE_VALUE;
  }
  d = sqrt((double)x * x + (double)y * y + (double)z * z) - RADIUS;
  *on = fabs(d) < HALF_WIDTH;
  return *on ? (float)d : 0.0f;
}

static void build(void) {
  enum { CAP = 4096 };
  static oxvdb_coord coords[CAP];
  static float values[CAP];
  size_t n = 0;
  int x, y, z;
  bool on;
  oxvdb_bbox box;

  OK(oxvdb_grid_f32_new(0.0f, &grid));
  for (x = -EXTENT; x <= EXTENT; x++)
    for (y = -EXTENT; y <= EXTENT; y++)
      for (z = -EXTENT; z <= EXTENT; z++) {
        float v = expected(x, y, z, &on);
        if (!on) continue;
        coords[n] = xyz(x, y, z);
        values[n++] = v;
        if (n == CAP) {
          OK(oxvdb_grid_f32_set_batch(grid, coords, values, n));
          n = 0;
        }
      }
  OK(oxvdb_grid_f32_set_batch(grid, coords, values, n));
  box.min = xyz(BOX_LO, BOX_LO, BOX_LO);
  box.max = xyz(BOX_HI, BOX_HI, BOX_HI);
  OK(oxvdb_grid_f32_fill(grid, box, TILE_VALUE, true));
}

struct work {
  int id;
  long failures;
  long checked;
  double leaf_sum;
  uint64_t leaf_active;
};

static void *reader(void *arg) {
  struct work *w = (struct work *)arg;
  oxvdb_accessor_f32 *acc = NULL;
  oxvdb_coord row[2 * EXTENT + 1];
  float got[2 * EXTENT + 1];
  oxvdb_leaf_f32 leaf;
  int a, b, c, i;
  size_t l;
  bool on, want_on;
  float v, want;

  if (oxvdb_accessor_f32_new(grid, &acc) != OXVDB_STATUS_OK) {
    w->failures++;
    return NULL;
  }
  /* Every voxel of the region through this thread's accessor, in a thread-specific
   * order (odd threads walk backwards along z-major rows). */
  for (a = -EXTENT; a <= EXTENT; a++)
    for (b = -EXTENT; b <= EXTENT; b++)
      for (c = -EXTENT; c <= EXTENT; c++) {
        int x = w->id % 2 ? -c : a, y = b, z = w->id % 2 ? -a : c;
        if (oxvdb_accessor_f32_probe(acc, xyz(x, y, z), &v, &on) != OXVDB_STATUS_OK) {
          w->failures++;
          continue;
        }
        want = expected(x, y, z, &want_on);
        w->failures += (v != want || on != want_on);
        w->checked++;
        /* The inline read of the neighbour along the row: mostly a hit in the leaf the
         * probe just cached. */
        if (oxvdb_accessor_f32_get_inline(acc, xyz(x, y, z + 1), &v) != OXVDB_STATUS_OK) {
          w->failures++;
          continue;
        }
        w->failures += v != expected(x, y, z + 1, &want_on);
        w->checked++;
      }
  /* Rows of the slabs x = id mod THREADS through batched grid reads, and the tile box
   * through the accessor's batch. */
  for (a = -EXTENT + w->id; a <= EXTENT; a += THREADS)
    for (b = -EXTENT; b <= EXTENT; b++) {
      for (i = 0; i <= 2 * EXTENT; i++) row[i] = xyz(a, b, i - EXTENT);
      if (oxvdb_grid_f32_get_batch(grid, row, 2 * EXTENT + 1, got) != OXVDB_STATUS_OK) {
        w->failures++;
        continue;
      }
      for (i = 0; i <= 2 * EXTENT; i++) {
        want = expected(a, b, i - EXTENT, &want_on);
        w->failures += got[i] != want;
        w->checked++;
      }
      for (i = 0; i <= 2 * EXTENT; i++) row[i] = xyz(BOX_LO + a + EXTENT, BOX_HI - b - EXTENT, BOX_LO + i);
      if (oxvdb_accessor_f32_get_batch(acc, row, 2 * EXTENT + 1, got) != OXVDB_STATUS_OK) {
        w->failures++;
        continue;
      }
      for (i = 0; i <= 2 * EXTENT; i++) {
        w->failures += got[i] != TILE_VALUE;
        w->checked++;
      }
    }
  /* Leaves id, id + THREADS, ... of the shared cursor: active values summed. */
  for (l = (size_t)w->id; l < leaf_total; l += THREADS) {
    if (oxvdb_leaf_cursor_f32_at(cursor, l, &leaf) != OXVDB_STATUS_OK) {
      w->failures++;
      continue;
    }
    for (i = 0; i < 512; i++)
      if (leaf.value_mask[i >> 6] >> (i & 63) & 1u) {
        w->leaf_sum += leaf.values[i];
        w->leaf_active++;
      }
  }
  if (oxvdb_accessor_f32_free(acc) != OXVDB_STATUS_OK) w->failures++;
  return NULL;
}

/* Frees the accessor `arg` points to; the status is left in *arg's pair. */
struct race {
  oxvdb_accessor_f32 *acc;
  oxvdb_status status[2];
};
static struct race races[64];
static void *free_racer(void *arg) {
  long k = (long)(intptr_t)arg;
  races[k / 2].status[k % 2] = oxvdb_accessor_f32_free(races[k / 2].acc);
  return NULL;
}

/* 64 pairs of threads, each pair freeing one accessor at once. */
static void free_races(void) {
  pthread_t threads[2 * 64];
  long k;
  for (k = 0; k < 64; k++) OK(oxvdb_accessor_f32_new(grid, &races[k].acc));
  for (k = 0; k < 2 * 64; k++)
    CHECK(pthread_create(&threads[k], NULL, free_racer, (void *)(intptr_t)k) == 0);
  for (k = 0; k < 2 * 64; k++) CHECK(pthread_join(threads[k], NULL) == 0);
  for (k = 0; k < 64; k++) {
    oxvdb_status a = races[k].status[0], b = races[k].status[1];
    CHECK((a == OXVDB_STATUS_OK && b == OXVDB_STATUS_FREED_HANDLE) ||
          (b == OXVDB_STATUS_OK && a == OXVDB_STATUS_FREED_HANDLE));
  }
}

int main(void) {
  pthread_t threads[THREADS];
  struct work work[THREADS];
  double sum = 0.0, serial_sum = 0.0;
  uint64_t active = 0, total_active, tile_voxels;
  oxvdb_leaf_f32 leaf;
  bool found;
  int t, i;

  build();
  OK(oxvdb_leaf_cursor_f32_new(grid, &cursor));
  OK(oxvdb_leaf_cursor_f32_count(cursor, &leaf_total));
  CHECK(leaf_total > 100);
  for (t = 0; t < THREADS; t++) {
    memset(&work[t], 0, sizeof work[t]);
    work[t].id = t;
    CHECK(pthread_create(&threads[t], NULL, reader, &work[t]) == 0);
  }
  for (t = 0; t < THREADS; t++) {
    CHECK(pthread_join(threads[t], NULL) == 0);
    CHECK(work[t].failures == 0);
    CHECK(work[t].checked > 300000);
    sum += work[t].leaf_sum;
    active += work[t].leaf_active;
  }
  /* The same leaves read on one thread, in order. */
  for (;;) {
    OK(oxvdb_leaf_cursor_f32_next(cursor, &leaf, &found));
    if (!found) break;
    for (i = 0; i < 512; i++)
      if (leaf.value_mask[i >> 6] >> (i & 63) & 1u) serial_sum += leaf.values[i];
  }
  OK(oxvdb_grid_f32_active_voxel_count(grid, &total_active));
  tile_voxels = (uint64_t)(BOX_HI - BOX_LO + 1) * (BOX_HI - BOX_LO + 1) * (BOX_HI - BOX_LO + 1);
  CHECK(active + tile_voxels == total_active);
  CHECK(fabs(sum - serial_sum) < 1e-6 * (fabs(serial_sum) + 1.0));
  OK(oxvdb_leaf_cursor_f32_free(cursor));
  free_races();
  OK(oxvdb_grid_f32_free(grid));
  printf("test_threads: %ld checks passed (%d threads, %lu leaves)\n", checks_passed, THREADS,
         (unsigned long)leaf_total);
  return 0;
}
