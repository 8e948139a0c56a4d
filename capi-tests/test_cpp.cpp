// The header from C++17: extern "C" linkage, RAII ownership through unique_ptr with
// the library's _free functions, concurrent readers on std::thread, and the header's
// inline accessor calls.
#include <cmath>
#include <memory>
#include <thread>
#include <vector>

#include "check.h"

namespace {

struct GridFree {
  void operator()(oxvdb_grid_f32 *g) const { OK(oxvdb_grid_f32_free(g)); }
};
struct AccessorFree {
  void operator()(oxvdb_accessor_f32 *a) const { OK(oxvdb_accessor_f32_free(a)); }
};
struct VecGridFree {
  void operator()(oxvdb_grid_vec3f *g) const { OK(oxvdb_grid_vec3f_free(g)); }
};
using Grid = std::unique_ptr<oxvdb_grid_f32, GridFree>;
using Accessor = std::unique_ptr<oxvdb_accessor_f32, AccessorFree>;
using VecGrid = std::unique_ptr<oxvdb_grid_vec3f, VecGridFree>;

oxvdb_coord at(int32_t x, int32_t y, int32_t z) { return oxvdb_coord{x, y, z}; }

Grid make_grid(float background) {
  oxvdb_grid_f32 *g = nullptr;
  OK(oxvdb_grid_f32_new(background, &g));
  return Grid(g);
}

float value_at(int x, int y, int z) { return static_cast<float>(x * 10000 + y * 100 + z); }

}  // namespace

int main() {
  Grid grid = make_grid(-1.0f);
  std::vector<oxvdb_coord> coords;
  std::vector<float> values;
  for (int x = 0; x < 40; ++x)
    for (int y = 0; y < 40; y += 3)
      for (int z = 0; z < 40; z += 7) {
        coords.push_back(at(x, y, z));
        values.push_back(value_at(x, y, z));
      }
  OK(oxvdb_grid_f32_set_batch(grid.get(), coords.data(), values.data(), coords.size()));
  uint64_t active = 0;
  OK(oxvdb_grid_f32_active_voxel_count(grid.get(), &active));
  CHECK(active == coords.size());

  // Readers on four std::threads, each with its own accessor.
  std::vector<std::thread> readers;
  std::vector<long> failures(4, 0);
  for (int t = 0; t < 4; ++t)
    readers.emplace_back([&, t] {
      oxvdb_accessor_f32 *raw = nullptr;
      if (oxvdb_accessor_f32_new(grid.get(), &raw) != OXVDB_STATUS_OK) {
        failures[t]++;
        return;
      }
      Accessor acc(raw);
      for (size_t i = static_cast<size_t>(t); i < coords.size(); i += 4) {
        float v = 0.0f;
        bool on = false;
        if (oxvdb_accessor_f32_probe(acc.get(), coords[i], &v, &on) != OXVDB_STATUS_OK ||
            v != values[i] || !on)
          failures[t]++;
        // The inline read, a hit in the leaf the probe cached.
        v = 0.0f;
        if (oxvdb_accessor_f32_get_inline(acc.get(), coords[i], &v) != OXVDB_STATUS_OK ||
            v != values[i])
          failures[t]++;
      }
      float v = 0.0f;
      if (oxvdb_accessor_f32_get(acc.get(), at(1, 1, 1), &v) != OXVDB_STATUS_OK || v != -1.0f)
        failures[t]++;
    });
  for (auto &r : readers) r.join();
  for (long f : failures) CHECK(f == 0);

  // Inline writes in the cached leaf, seen by the grid and by another accessor.
  oxvdb_accessor_f32 *raw = nullptr;
  OK(oxvdb_accessor_f32_new(grid.get(), &raw));
  Accessor writer(raw);
  OK(oxvdb_accessor_f32_new(grid.get(), &raw));
  Accessor reader(raw);
  float v = 0.0f;
  OK(oxvdb_accessor_f32_get_inline(reader.get(), at(1, 2, 3), &v));
  for (int i = 0; i < 8; ++i) OK(oxvdb_accessor_f32_set_inline(writer.get(), at(1, 2, i), 0.5f * i));
  OK(oxvdb_accessor_f32_set_off_inline(writer.get(), at(1, 2, 7)));
  for (int i = 0; i < 8; ++i) {
    bool on = false;
    OK(oxvdb_accessor_f32_get_inline(reader.get(), at(1, 2, i), &v));
    CHECK(v == 0.5f * i);
    OK(oxvdb_grid_f32_probe(grid.get(), at(1, 2, i), &v, &on));
    CHECK(v == 0.5f * i && on == (i != 7));
  }
  oxvdb_accessor_prefix *p = oxvdb_accessor_prefix_of(writer.get(), OXVDB_VALUE_TYPE_F32);
  CHECK(p != nullptr && p->writable != 0 && *p->grid_epoch == p->epoch);

  // Accessors outliving their grid fail cleanly, inline too.
  OK(oxvdb_accessor_f32_new(grid.get(), &raw));
  Accessor orphan(raw);
  OK(oxvdb_accessor_f32_get(orphan.get(), at(1, 2, 3), &v));
  grid.reset();
  EXPECT_STATUS(OXVDB_STATUS_FREED_HANDLE, oxvdb_accessor_f32_get(orphan.get(), at(0, 0, 0), &v));
  EXPECT_STATUS(OXVDB_STATUS_FREED_HANDLE,
                oxvdb_accessor_f32_get_inline(orphan.get(), at(1, 2, 3), &v));
  EXPECT_STATUS(OXVDB_STATUS_FREED_HANDLE,
                oxvdb_accessor_f32_set_inline(writer.get(), at(1, 2, 3), 1.0f));

  // A vec3f grid and its leaf view in C++.
  oxvdb_grid_vec3f *vraw = nullptr;
  OK(oxvdb_grid_vec3f_new(oxvdb_vec3f{0.0f, 0.0f, 0.0f}, &vraw));
  VecGrid vgrid(vraw);
  OK(oxvdb_grid_vec3f_set(vgrid.get(), at(9, 10, 11), oxvdb_vec3f{1.0f, 2.0f, 3.0f}));
  oxvdb_leaf_cursor_vec3f *cursor = nullptr;
  OK(oxvdb_leaf_cursor_vec3f_new(vgrid.get(), &cursor));
  oxvdb_leaf_vec3f leaf;
  OK(oxvdb_leaf_cursor_vec3f_at(cursor, 0, &leaf));
  CHECK(leaf.origin.x == 8 && leaf.origin.y == 8 && leaf.origin.z == 8);
  const int offset = 64 * 1 + 8 * 2 + 3;
  CHECK(leaf.values[offset].y == 2.0f);
  CHECK((leaf.value_mask[offset / 64] >> (offset % 64) & 1u) == 1u);
  OK(oxvdb_leaf_cursor_vec3f_free(cursor));

  printf("test_cpp: %ld checks passed\n", checks_passed);
  return 0;
}
