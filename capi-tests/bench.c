/* Timings of the C API on a narrow-band sphere SDF (radius 100, half width 3: value
 * |p| - r for voxels with ||p| - r| < 3). Measured, never asserted: `make -C capi-tests
 * bench` after `make capi-test`. Each figure is the best of REPEAT runs, in ns per
 * voxel (per call for single gets). */
#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include <oxvdb.h>

#define RADIUS 100.0
#define HALF_WIDTH 3.0
#define REPEAT 5
#define CHUNK 4096

static void check(oxvdb_status s, const char *what) {
  if (s != OXVDB_STATUS_OK) {
    fprintf(stderr, "%s: %s: %s\n", what, oxvdb_status_name(s), oxvdb_last_error_message());
    exit(1);
  }
}

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static oxvdb_coord *coords;
static size_t ncoords;
static float *values;
static volatile double sink;

static void report(const char *what, double best, size_t n) {
  printf("%-44s %8.2f ns/voxel\n", what, 1e9 * best / (double)n);
}

int main(void) {
  oxvdb_grid_f32 *grid = NULL;
  oxvdb_accessor_f32 *acc = NULL;
  oxvdb_leaf_cursor_f32 *cursor = NULL;
  oxvdb_value_iter_f32 *iter = NULL;
  const int e = (int)(RADIUS + HALF_WIDTH) + 1;
  size_t cap = 1 << 20, i, n, leaves, count;
  uint64_t active;
  double t0, best, sum;
  int x, y, z, r;
  oxvdb_coord *chunk_coords = malloc(CHUNK * sizeof *chunk_coords);
  float *chunk_values = malloc(CHUNK * sizeof *chunk_values);

  coords = malloc(cap * sizeof *coords);
  values = malloc(cap * sizeof *values);
  for (x = -e; x <= e; x++)
    for (y = -e; y <= e; y++)
      for (z = -e; z <= e; z++) {
        double d = sqrt((double)x * x + (double)y * y + (double)z * z) - RADIUS;
        if (fabs(d) >= HALF_WIDTH) continue;
        if (ncoords == cap) {
          cap *= 2;
          coords = realloc(coords, cap * sizeof *coords);
          values = realloc(values, cap * sizeof *values);
        }
        coords[ncoords].x = x;
        coords[ncoords].y = y;
        coords[ncoords].z = z;
        values[ncoords++] = (float)d;
      }

  check(oxvdb_grid_f32_new((float)HALF_WIDTH, &grid), "new");
  check(oxvdb_accessor_f32_new(grid, &acc), "accessor");
  t0 = now();
  for (i = 0; i < ncoords; i++) check(oxvdb_accessor_f32_set(acc, coords[i], values[i]), "set");
  best = now() - t0;
  check(oxvdb_grid_f32_active_voxel_count(grid, &active), "count");
  printf("sphere r=%.0f w=%.0f: %lu active voxels\n", RADIUS, HALF_WIDTH, (unsigned long)active);
  report("build: accessor set (scan order)", best, ncoords);

  for (best = 1e9, r = 0; r < REPEAT; r++) {
    float v;
    t0 = now();
    for (sum = 0, i = 0; i < ncoords; i++) {
      oxvdb_accessor_f32_get(acc, coords[i], &v);
      sum += v;
    }
    sink = sum;
    best = fmin(best, now() - t0);
  }
  report("accessor get, one call per voxel", best, ncoords);

  for (best = 1e9, r = 0; r < REPEAT; r++) {
    float v;
    t0 = now();
    for (sum = 0, i = 0; i < ncoords; i++) {
      oxvdb_accessor_f32_get_inline(acc, coords[i], &v);
      sum += v;
    }
    sink = sum;
    best = fmin(best, now() - t0);
  }
  report("accessor get_inline (header), per voxel", best, ncoords);

  for (best = 1e9, r = 0; r < REPEAT; r++) {
    t0 = now();
    for (i = 0; i < ncoords; i++) oxvdb_accessor_f32_set(acc, coords[i], values[i]);
    best = fmin(best, now() - t0);
  }
  report("accessor set again, one call per voxel", best, ncoords);

  for (best = 1e9, r = 0; r < REPEAT; r++) {
    t0 = now();
    for (i = 0; i < ncoords; i++) oxvdb_accessor_f32_set_inline(acc, coords[i], values[i]);
    best = fmin(best, now() - t0);
  }
  report("accessor set_inline (header) again, per voxel", best, ncoords);

  for (best = 1e9, r = 0; r < REPEAT; r++) {
    float v;
    t0 = now();
    for (sum = 0, i = 0; i < ncoords; i++) {
      oxvdb_grid_f32_get(grid, coords[i], &v);
      sum += v;
    }
    sink = sum;
    best = fmin(best, now() - t0);
  }
  report("grid get (no cache), one call per voxel", best, ncoords);

  for (best = 1e9, r = 0; r < REPEAT; r++) {
    t0 = now();
    for (sum = 0, i = 0; i < ncoords; i += CHUNK) {
      n = ncoords - i < CHUNK ? ncoords - i : CHUNK;
      oxvdb_accessor_f32_get_batch(acc, coords + i, n, chunk_values);
      sum += chunk_values[0];
    }
    sink = sum;
    best = fmin(best, now() - t0);
  }
  report("accessor get_batch, 4096 per call", best, ncoords);

  for (best = 1e9, r = 0; r < REPEAT; r++) {
    t0 = now();
    for (sum = 0, i = 0; i < ncoords; i += CHUNK) {
      n = ncoords - i < CHUNK ? ncoords - i : CHUNK;
      oxvdb_grid_f32_get_batch(grid, coords + i, n, chunk_values);
      sum += chunk_values[0];
    }
    sink = sum;
    best = fmin(best, now() - t0);
  }
  report("grid get_batch, 4096 per call", best, ncoords);

  check(oxvdb_leaf_cursor_f32_new(grid, &cursor), "cursor");
  check(oxvdb_leaf_cursor_f32_count(cursor, &leaves), "count");
  for (best = 1e9, r = 0; r < REPEAT; r++) {
    oxvdb_leaf_f32 leaf;
    size_t l;
    int w;
    t0 = now();
    for (sum = 0, l = 0; l < leaves; l++) {
      oxvdb_leaf_cursor_f32_at(cursor, l, &leaf);
      for (w = 0; w < 8; w++) {
        uint64_t bits = leaf.value_mask[w];
        const float *vals = leaf.values + 64 * w;
        while (bits) {
          sum += vals[__builtin_ctzll(bits)];
          bits &= bits - 1;
        }
      }
    }
    sink = sum;
    best = fmin(best, now() - t0);
  }
  report("leaf cursor sum of active values", best, ncoords);

  for (best = 1e9, r = 0; r < REPEAT; r++) {
    oxvdb_leaf_f32 leaf;
    size_t l;
    int k;
    t0 = now();
    for (sum = 0, l = 0; l < leaves; l++) {
      oxvdb_leaf_cursor_f32_at(cursor, l, &leaf);
      for (k = 0; k < 512; k++) sum += leaf.values[k]; /* dense: inactive values too */
    }
    sink = sum;
    best = fmin(best, now() - t0);
  }
  report("leaf cursor dense sum (512 per leaf)", best, leaves * 512);

  for (best = 1e9, r = 0; r < REPEAT; r++) {
    t0 = now();
    check(oxvdb_value_iter_f32_new(grid, OXVDB_VALUE_FILTER_ON, &iter), "iter");
    for (sum = 0;;) {
      check(oxvdb_value_iter_f32_next_chunk(iter, CHUNK, chunk_coords, chunk_values, NULL, &count),
            "chunk");
      sum += count ? chunk_values[0] : 0.0f;
      if (count < CHUNK) break;
    }
    check(oxvdb_value_iter_f32_free(iter), "free");
    sink = sum;
    best = fmin(best, now() - t0);
  }
  report("export active voxels, next_chunk 4096", best, ncoords);

  check(oxvdb_leaf_cursor_f32_free(cursor), "free");
  check(oxvdb_accessor_f32_free(acc), "free");
  check(oxvdb_grid_f32_free(grid), "free");
  free(coords);
  free(values);
  free(chunk_coords);
  free(chunk_values);
  return 0;
}
