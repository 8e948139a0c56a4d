/* A minimal program: the version agrees with the header, a grid round-trips a value.
 * Built against the static library (pkg-config --static) and through CMake. */
#include <stdio.h>
#include <string.h>

#include <oxvdb.h>

int main(void) {
  char want[32];
  oxvdb_grid_f32 *grid = NULL;
  oxvdb_coord c = {1, -2, 3};
  float v = 0.0f;
  snprintf(want, sizeof want, "%d.%d.%d", OXVDB_VERSION_MAJOR, OXVDB_VERSION_MINOR,
           OXVDB_VERSION_PATCH);
  if (strcmp(oxvdb_version(), want) != 0) {
    fprintf(stderr, "library %s, header %s\n", oxvdb_version(), want);
    return 1;
  }
  if (oxvdb_grid_f32_new(0.0f, &grid) != OXVDB_STATUS_OK ||
      oxvdb_grid_f32_set(grid, c, 2.5f) != OXVDB_STATUS_OK ||
      oxvdb_grid_f32_get(grid, c, &v) != OXVDB_STATUS_OK || v != 2.5f ||
      oxvdb_grid_f32_free(grid) != OXVDB_STATUS_OK) {
    fprintf(stderr, "smoke failed: %s\n", oxvdb_last_error_message());
    return 1;
  }
  printf("smoke: oxvdb %s ok\n", oxvdb_version());
  return 0;
}
