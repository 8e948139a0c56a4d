/* The tool entry points the OpenVDB comparisons (capi-tests/tools) leave out, checked
 * against exact expectations on tiny grids: statistics and histograms of every value
 * type, prune_inactive (with a value), flood fill with values, dilate/erode of int64
 * grids and the WENO5 gradient of a double grid. (prune_inactive_with_value makes an
 * all-inactive leaf a tile of the given value; leaves with active voxels stay.) Run under ASan+UBSan and valgrind. */
#include <math.h>

#include "check.h"

static oxvdb_coord at(int x, int y, int z)
{
    oxvdb_coord c = {x, y, z};
    return c;
}

/* Three active values whose samples are 1, 2 and 3 (bool: 1, 0, 1), at voxels of two
 * leaves, plus one inactive voxel in a third leaf that prune_inactive removes. */
#define STATS_TEST(S, CT, V1, V2, V3, WANT_MIN, WANT_MAX, WANT_SUM)                  \
    static void stats_##S(void)                                                     \
    {                                                                               \
        oxvdb_grid_##S* g = NULL;                                                   \
        CT zero;                                                                    \
        oxvdb_stats st;                                                             \
        uint64_t counts[4] = {9, 9, 9, 9}, leaves = 0, n = 0;                       \
        memset(&zero, 0, sizeof zero);                                              \
        OK(oxvdb_grid_##S##_new(zero, &g));                                         \
        OK(oxvdb_grid_##S##_set(g, at(1, 2, 3), V1));                               \
        OK(oxvdb_grid_##S##_set(g, at(-9, 2, 3), V2));                              \
        OK(oxvdb_grid_##S##_set(g, at(2, 2, 3), V3));                               \
        OK(oxvdb_grid_##S##_set(g, at(100, 0, 0), V1));                             \
        OK(oxvdb_grid_##S##_set_active(g, at(100, 0, 0), false));                   \
        OK(oxvdb_grid_##S##_statistics(g, &st));                                    \
        CHECK(st.count == 3 && st.min == (WANT_MIN) && st.max == (WANT_MAX));       \
        CHECK(fabs(st.mean - (WANT_SUM) / 3.0) < 1e-12);                            \
        OK(oxvdb_grid_##S##_histogram(g, 0.5, 3.5, 3, counts));                     \
        CHECK(counts[0] + counts[1] + counts[2] == ((WANT_MIN) > 0.5 ? 3u : 2u));   \
        CHECK(counts[3] == 9); /* only `bins` entries are written */                \
        EXPECT_STATUS(OXVDB_STATUS_INVALID_ARGUMENT,                                \
                      oxvdb_grid_##S##_histogram(g, 1.0, 1.0, 3, counts));          \
        OK(oxvdb_grid_##S##_leaf_count(g, &leaves));                                \
        CHECK(leaves == 3);                                                         \
        OK(oxvdb_grid_##S##_prune_inactive(g));                                     \
        OK(oxvdb_grid_##S##_leaf_count(g, &leaves));                                \
        CHECK(leaves == 2);                                                         \
        OK(oxvdb_grid_##S##_set_active(g, at(-9, 2, 3), false));                    \
        OK(oxvdb_grid_##S##_prune_inactive_with_value(g, V3));                      \
        OK(oxvdb_grid_##S##_leaf_count(g, &leaves));                                \
        CHECK(leaves == 1);                                                         \
        OK(oxvdb_grid_##S##_active_voxel_count(g, &n));                             \
        CHECK(n == 2);                                                              \
        EXPECT_STATUS(OXVDB_STATUS_NULL_POINTER, oxvdb_grid_##S##_statistics(g, NULL)); \
        OK(oxvdb_grid_##S##_free(g));                                               \
    }

static const oxvdb_vec3f X1 = {1, 0, 0}, Y2 = {0, -2, 0}, Z3 = {0, 0, 3};
STATS_TEST(i32, int32_t, 1, 2, 3, 1.0, 3.0, 6.0)
STATS_TEST(i64, int64_t, 1, 2, 3, 1.0, 3.0, 6.0)
STATS_TEST(bool, bool, true, false, true, 0.0, 1.0, 2.0)
STATS_TEST(vec3f, oxvdb_vec3f, X1, Y2, Z3, 1.0, 3.0, 6.0)

/* Mask grids: pruning only (no values to count). */
static void prune_mask(void)
{
    oxvdb_grid_mask* g = NULL;
    uint64_t leaves = 0;
    OK(oxvdb_grid_mask_new(false, &g));
    OK(oxvdb_grid_mask_set(g, at(0, 0, 0), true));
    OK(oxvdb_grid_mask_set(g, at(50, 0, 0), true));
    OK(oxvdb_grid_mask_set_active(g, at(50, 0, 0), false));
    OK(oxvdb_grid_mask_prune_inactive(g));
    OK(oxvdb_grid_mask_leaf_count(g, &leaves));
    CHECK(leaves == 1);
    OK(oxvdb_grid_mask_set_active(g, at(0, 0, 0), false));
    OK(oxvdb_grid_mask_prune_inactive_with_value(g, false));
    OK(oxvdb_grid_mask_leaf_count(g, &leaves));
    CHECK(leaves == 0);
    OK(oxvdb_grid_mask_free(g));
}

/* A slab level set (band |z| <= 2, values z) flood-filled with other magnitudes. */
#define FLOOD_TEST(S, CT)                                                              \
    static void flood_##S(void)                                                        \
    {                                                                                  \
        oxvdb_grid_##S* g = NULL;                                                      \
        CT v = 0;                                                                      \
        OK(oxvdb_grid_##S##_new((CT)3, &g));                                           \
        for (int x = 0; x < 16; ++x)                                                   \
            for (int y = 0; y < 16; ++y)                                               \
                for (int z = -2; z <= 2; ++z) OK(oxvdb_grid_##S##_set(g, at(x, y, z), (CT)z)); \
        OK(oxvdb_grid_##S##_set_active(g, at(3, 3, -2), false));                       \
        OK(oxvdb_grid_##S##_set_active(g, at(3, 3, 2), false));                        \
        OK(oxvdb_grid_##S##_signed_flood_fill_with_values(g, (CT)5, (CT)7));           \
        OK(oxvdb_grid_##S##_get(g, at(3, 3, -2), &v));                                 \
        CHECK(v == (CT)-7);                                                            \
        OK(oxvdb_grid_##S##_get(g, at(3, 3, 2), &v));                                  \
        CHECK(v == (CT)5);                                                             \
        OK(oxvdb_grid_##S##_get(g, at(3, 3, -5), &v));                                 \
        CHECK(v == (CT)-7);                                                            \
        OK(oxvdb_grid_##S##_background(g, &v));                                        \
        CHECK(v == (CT)5);                                                             \
        OK(oxvdb_grid_##S##_set(g, at(64, 64, 64), (CT)1));                            \
        OK(oxvdb_grid_##S##_set_active(g, at(64, 64, 64), false));                     \
        OK(oxvdb_grid_##S##_prune_inactive_with_value(g, (CT)-2));                     \
        OK(oxvdb_grid_##S##_get(g, at(65, 65, 65), &v));                               \
        CHECK(v == (CT)-2);                                                            \
        OK(oxvdb_grid_##S##_get(g, at(3, 3, 2), &v));                                  \
        CHECK(v == (CT)5);                                                             \
        OK(oxvdb_grid_##S##_free(g));                                                  \
    }
FLOOD_TEST(f32, float)
FLOOD_TEST(f64, double)

/* A dense model over [-6,6]^3 around the seed: dilate by Chebyshev-1 or face steps,
 * erode by face steps (a voxel stays if its six face neighbours are on). */
#define M 13
static int model[M][M][M];
static int on_at(int x, int y, int z)
{
    return x >= 0 && y >= 0 && z >= 0 && x < M && y < M && z < M && model[x][y][z];
}
static void model_step(int dilate, int cube)
{
    static int next[M][M][M];
    for (int x = 0; x < M; ++x)
        for (int y = 0; y < M; ++y)
            for (int z = 0; z < M; ++z) {
                int any = 0, all = 1;
                for (int dx = -1; dx <= 1; ++dx)
                    for (int dy = -1; dy <= 1; ++dy)
                        for (int dz = -1; dz <= 1; ++dz) {
                            int d = abs(dx) + abs(dy) + abs(dz);
                            if (d == 0 || (!cube && d > 1)) continue;
                            int o = on_at(x + dx, y + dy, z + dz);
                            any |= o;
                            all &= o;
                        }
                next[x][y][z] = dilate ? (model[x][y][z] || any) : (model[x][y][z] && all);
            }
    memcpy(model, next, sizeof model);
}
static uint64_t model_count(void)
{
    uint64_t n = 0;
    for (int x = 0; x < M; ++x)
        for (int y = 0; y < M; ++y)
            for (int z = 0; z < M; ++z) n += (uint64_t)model[x][y][z];
    return n;
}

static void morph_i64(void)
{
    oxvdb_grid_i64* g = NULL;
    uint64_t n = 0;
    bool on = false;
    OK(oxvdb_grid_i64_new(0, &g));
    OK(oxvdb_grid_i64_set(g, at(-8, 7, 0), 4));
    memset(model, 0, sizeof model);
    model[6][6][6] = 1;
    OK(oxvdb_grid_i64_dilate(g, 1, OXVDB_NEIGHBORS_FACE, OXVDB_TILE_POLICY_PRESERVE));
    model_step(1, 0);
    OK(oxvdb_grid_i64_active_voxel_count(g, &n));
    CHECK(n == 7 && model_count() == 7);
    OK(oxvdb_grid_i64_dilate(g, 2, OXVDB_NEIGHBORS_FACE_EDGE_VERTEX, OXVDB_TILE_POLICY_IGNORE));
    model_step(1, 1);
    model_step(1, 1);
    OK(oxvdb_grid_i64_active_voxel_count(g, &n));
    CHECK(n == model_count());
    OK(oxvdb_grid_i64_erode(g, 1, OXVDB_NEIGHBORS_FACE, OXVDB_TILE_POLICY_IGNORE));
    model_step(0, 0);
    OK(oxvdb_grid_i64_active_voxel_count(g, &n));
    CHECK(n == model_count());
    for (int x = 0; x < M; ++x)
        for (int y = 0; y < M; ++y)
            for (int z = 0; z < M; ++z) {
                OK(oxvdb_grid_i64_is_on(g, at(x - 14, y + 1, z - 6), &on));
                CHECK(on == (model[x][y][z] != 0));
            }
    EXPECT_STATUS(OXVDB_STATUS_INVALID_ENUM, oxvdb_grid_i64_erode(g, 1, 7, 0));
    EXPECT_STATUS(OXVDB_STATUS_INVALID_ENUM, oxvdb_grid_i64_dilate(g, 1, 6, 9));
    OK(oxvdb_grid_i64_free(g));
}

/* The WENO5 gradient of the linear field 2x - y + 0.5z (voxel size 1) is exact. */
static void weno_f64(void)
{
    oxvdb_grid_f64* g = NULL;
    oxvdb_grid_vec3f* grad = NULL;
    oxvdb_vec3f v = {0, 0, 0};
    OK(oxvdb_grid_f64_new(0.0, &g));
    for (int x = -6; x <= 6; ++x)
        for (int y = -6; y <= 6; ++y)
            for (int z = -6; z <= 6; ++z)
                OK(oxvdb_grid_f64_set(g, at(x, y, z), 2.0 * x - y + 0.5 * z));
    OK(oxvdb_grid_f64_gradient_weno5(g, 0.0, &grad));
    OK(oxvdb_grid_vec3f_get(grad, at(0, 1, -1), &v));
    CHECK(fabs(v.x - 2.0) < 1e-5 && fabs(v.y + 1.0) < 1e-5 && fabs(v.z - 0.5) < 1e-5);
    EXPECT_STATUS(OXVDB_STATUS_NULL_POINTER, oxvdb_grid_f64_gradient_weno5(g, 0.0, NULL));
    OK(oxvdb_grid_vec3f_free(grad));
    OK(oxvdb_grid_f64_free(g));
}

int main(void)
{
    stats_i32();
    stats_i64();
    stats_bool();
    stats_vec3f();
    prune_mask();
    flood_f32();
    flood_f64();
    morph_i64();
    weno_f64();
    printf("test_tools: %ld checks passed\n", checks_passed);
    return 0;
}
