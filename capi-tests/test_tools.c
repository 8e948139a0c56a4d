/* The tool entry points the OpenVDB comparisons (capi-tests/tools) leave out, checked
 * against exact expectations on tiny grids: statistics and histograms of every value
 * type, prune_inactive (with a value), flood fill with values, dilate/erode of int64
 * grids, the WENO5 gradient of a double grid, the topology booleans of every pair of
 * value types and the CSG copy of double grids; and the level-set measures of a sphere
 * against the analytic sphere (tools/measure.cpp compares them with OpenVDB's).
 * (prune_inactive_with_value makes an all-inactive leaf a tile of the given value;
 * leaves with active voxels stay.) Run under ASan+UBSan and valgrind. */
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

/* Topology booleans of an `A` grid with a `B` grid: `a` is active at (0,0,0) and
 * (1,0,0), `b` at (1,0,0), (2,0,0) and (100,-3,7) (another leaf). Only a's active
 * states change; its values stay (the background where `a` held nothing; a mask
 * grid's value is its active state, MASK_A). */
#define TOPO_TEST(A, CA, VA, MASK_A, B, CB, VB)                                              \
    static void topo_##A##_##B(void)                                                   \
    {                                                                                  \
        static const oxvdb_coord pts[4] = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {100, -3, 7}}; \
        static const int want[3][4] = {{1, 1, 1, 1}, {0, 1, 0, 0}, {1, 0, 0, 0}};      \
        oxvdb_grid_##A* a = NULL;                                                      \
        oxvdb_grid_##B* b = NULL;                                                      \
        CA zero, va = (VA), got;                                                       \
        CB zero_b, vb = (VB);                                                          \
        uint64_t n = 0;                                                                \
        bool on = false;                                                               \
        memset(&zero, 0, sizeof zero);                                                 \
        memset(&zero_b, 0, sizeof zero_b);                                             \
        OK(oxvdb_grid_##B##_new(zero_b, &b));                                          \
        for (int i = 1; i < 4; ++i) OK(oxvdb_grid_##B##_set(b, pts[i], vb));           \
        for (uint32_t op = OXVDB_TOPOLOGY_UNION; op <= OXVDB_TOPOLOGY_DIFFERENCE; ++op) { \
            OK(oxvdb_grid_##A##_new(zero, &a));                                        \
            OK(oxvdb_grid_##A##_set(a, pts[0], va));                                   \
            OK(oxvdb_grid_##A##_set(a, pts[1], va));                                   \
            OK(oxvdb_grid_##A##_topology_##B(a, b, op));                               \
            OK(oxvdb_grid_##A##_active_voxel_count(a, &n));                            \
            CHECK(n == (op == OXVDB_TOPOLOGY_UNION ? 4u : 1u));                        \
            for (int i = 0; i < 4; ++i) {                                              \
                OK(oxvdb_grid_##A##_is_on(a, pts[i], &on));                            \
                CHECK(on == (want[op][i] != 0));                                       \
                OK(oxvdb_grid_##A##_get(a, pts[i], &got));                             \
                CHECK(memcmp(&got, ((MASK_A) ? on : i < 2) ? &va : &zero, sizeof got) == 0); \
            }                                                                          \
            OK(oxvdb_grid_##A##_free(a));                                              \
        }                                                                              \
        OK(oxvdb_grid_##A##_new(zero, &a));                                            \
        EXPECT_STATUS(OXVDB_STATUS_INVALID_ENUM, oxvdb_grid_##A##_topology_##B(a, b, 3)); \
        EXPECT_STATUS(OXVDB_STATUS_NULL_POINTER, oxvdb_grid_##A##_topology_##B(a, NULL, 0)); \
        OK(oxvdb_grid_##A##_active_voxel_count(a, &n));                                \
        CHECK(n == 0);                                                                 \
        OK(oxvdb_grid_##A##_free(a));                                                  \
        OK(oxvdb_grid_##B##_free(b));                                                  \
    }

static const oxvdb_vec3f V7 = {7, -1, 0.5f}, V9 = {9, 9, 9};
#define TOPO_ROW(A, CA, VA, MASK_A)                     \
    TOPO_TEST(A, CA, VA, MASK_A, f32, float, 2.5f)      \
    TOPO_TEST(A, CA, VA, MASK_A, f64, double, -4.0)     \
    TOPO_TEST(A, CA, VA, MASK_A, i32, int32_t, 3)       \
    TOPO_TEST(A, CA, VA, MASK_A, i64, int64_t, -8)      \
    TOPO_TEST(A, CA, VA, MASK_A, bool, bool, true)      \
    TOPO_TEST(A, CA, VA, MASK_A, vec3f, oxvdb_vec3f, V9) \
    TOPO_TEST(A, CA, VA, MASK_A, mask, bool, true)
TOPO_ROW(f32, float, 1.5f, 0)
TOPO_ROW(f64, double, -2.25, 0)
TOPO_ROW(i32, int32_t, 11, 0)
TOPO_ROW(i64, int64_t, -5, 0)
/* Not TOPO_ROW(bool, ...): TOPO_ROW would expand `bool` (stdbool's macro) to _Bool. */
TOPO_TEST(bool, bool, true, 0, f32, float, 2.5f)
TOPO_TEST(bool, bool, true, 0, f64, double, -4.0)
TOPO_TEST(bool, bool, true, 0, i32, int32_t, 3)
TOPO_TEST(bool, bool, true, 0, i64, int64_t, -8)
TOPO_TEST(bool, bool, true, 0, bool, bool, true)
TOPO_TEST(bool, bool, true, 0, vec3f, oxvdb_vec3f, V9)
TOPO_TEST(bool, bool, true, 0, mask, bool, true)
TOPO_ROW(vec3f, oxvdb_vec3f, V7, 0)
TOPO_ROW(mask, bool, true, 1)

#define TOPO_CALLS(A) \
    topo_##A##_f32(); topo_##A##_f64(); topo_##A##_i32(); topo_##A##_i64(); \
    topo_##A##_bool(); topo_##A##_vec3f(); topo_##A##_mask();

/* A handle of another type as `b` fails without touching `a`; one handle as both
 * operands is allowed (union and intersection keep it, difference empties it). */
static void topo_status(void)
{
    oxvdb_grid_f32* a = NULL;
    oxvdb_grid_f64* d = NULL;
    uint64_t n = 0;
    OK(oxvdb_grid_f32_new(0.0f, &a));
    OK(oxvdb_grid_f64_new(0.0, &d));
    OK(oxvdb_grid_f32_set(a, at(3, 4, 5), 1.0f));
    OK(oxvdb_grid_f32_set(a, at(-30, 4, 5), 1.0f));
    EXPECT_STATUS(OXVDB_STATUS_WRONG_HANDLE_TYPE,
                  oxvdb_grid_f32_topology_i32(a, (const oxvdb_grid_i32*)(const void*)d, 0));
    OK(oxvdb_grid_f32_topology_f32(a, a, OXVDB_TOPOLOGY_UNION));
    OK(oxvdb_grid_f32_topology_f32(a, a, OXVDB_TOPOLOGY_INTERSECTION));
    OK(oxvdb_grid_f32_active_voxel_count(a, &n));
    CHECK(n == 2);
    OK(oxvdb_grid_f32_topology_f32(a, a, OXVDB_TOPOLOGY_DIFFERENCE));
    OK(oxvdb_grid_f32_active_voxel_count(a, &n));
    CHECK(n == 0);
    OK(oxvdb_grid_f64_free(d));
    OK(oxvdb_grid_f32_free(a));
}

/* CSG copies and moves of double level sets: two disjoint spheres (union holds both bands,
 * intersection nothing, difference the first), overlapping ones equal to the in-place
 * result voxel for voxel; the copy keeps a's name and transform. */
static void csg_copy_f64(void)
{
    const oxvdb_vec3f c0 = {0, 0, 0}, c1 = {20, 0, 0}, c2 = {1.5f, 0, 0};
    oxvdb_grid_f64 *a = NULL, *far = NULL, *near = NULL, *out = NULL, *in_place = NULL;
    oxvdb_grid_f64 *moved = NULL;
    uint64_t na = 0, nf = 0, n = 0, leaves = 0;
    double v = 0, w = 0;
    bool on = false, on2 = false;
    oxvdb_vec3d vs;
    char name[16];
    size_t len = 0;
    OK(oxvdb_level_set_sphere_f64(3.0f, c0, 0.5f, 3.0f, &a));
    OK(oxvdb_level_set_sphere_f64(3.0f, c1, 0.5f, 3.0f, &far));
    OK(oxvdb_level_set_sphere_f64(3.0f, c2, 0.5f, 3.0f, &near));
    OK(oxvdb_grid_f64_set_name(a, "ball"));
    OK(oxvdb_grid_f64_active_voxel_count(a, &na));
    OK(oxvdb_grid_f64_active_voxel_count(far, &nf));
    CHECK(na > 0 && na == nf);

    OK(oxvdb_grid_f64_csg_copy(a, far, OXVDB_CSG_UNION, &out));
    OK(oxvdb_grid_f64_active_voxel_count(out, &n));
    CHECK(n == na + nf);
    OK(oxvdb_grid_f64_get(out, at(40, 0, 0), &v)); /* far's centre, index space */
    CHECK(v == -1.5);
    OK(oxvdb_grid_f64_name(out, name, sizeof name, &len));
    CHECK(len == 4 && strcmp(name, "ball") == 0);
    OK(oxvdb_grid_f64_voxel_size(out, &vs));
    CHECK(vs.x == 0.5 && vs.y == 0.5 && vs.z == 0.5);
    OK(oxvdb_grid_f64_free(out));

    OK(oxvdb_grid_f64_csg_copy(a, far, OXVDB_CSG_INTERSECTION, &out));
    OK(oxvdb_grid_f64_active_voxel_count(out, &n));
    CHECK(n == 0);
    OK(oxvdb_grid_f64_get(out, at(0, 0, 0), &v));
    CHECK(v == 1.5);
    OK(oxvdb_grid_f64_free(out));

    OK(oxvdb_grid_f64_csg_copy(a, far, OXVDB_CSG_DIFFERENCE, &out));
    OK(oxvdb_grid_f64_active_voxel_count(out, &n));
    CHECK(n == na);
    OK(oxvdb_grid_f64_get(out, at(0, 0, 0), &v));
    CHECK(v == -1.5);
    OK(oxvdb_grid_f64_free(out));

    for (uint32_t op = OXVDB_CSG_UNION; op <= OXVDB_CSG_DIFFERENCE; ++op) {
        OK(oxvdb_grid_f64_csg_copy(a, near, op, &out));
        OK(oxvdb_grid_f64_clone(a, &in_place));
        OK(oxvdb_grid_f64_csg(in_place, near, op));
        OK(oxvdb_grid_f64_active_voxel_count(out, &n));
        OK(oxvdb_grid_f64_active_voxel_count(in_place, &nf));
        CHECK(n == nf && n > 0);
        for (int x = -10; x <= 14; ++x)
            for (int y = -10; y <= 10; y += 2)
                for (int z = -10; z <= 10; z += 3) {
                    OK(oxvdb_grid_f64_get(out, at(x, y, z), &v));
                    OK(oxvdb_grid_f64_get(in_place, at(x, y, z), &w));
                    OK(oxvdb_grid_f64_is_on(out, at(x, y, z), &on));
                    OK(oxvdb_grid_f64_is_on(in_place, at(x, y, z), &on2));
                    CHECK(v == w && on == on2);
                }
        OK(oxvdb_grid_f64_free(in_place));
        /* _csg_move: the same result, and b left empty with its background */
        OK(oxvdb_grid_f64_clone(a, &in_place));
        OK(oxvdb_grid_f64_clone(near, &moved));
        OK(oxvdb_grid_f64_csg_move(in_place, moved, op));
        OK(oxvdb_grid_f64_active_voxel_count(in_place, &nf));
        CHECK(nf == n);
        OK(oxvdb_grid_f64_get(out, at(1, 0, 0), &v));
        OK(oxvdb_grid_f64_get(in_place, at(1, 0, 0), &w));
        CHECK(v == w);
        OK(oxvdb_grid_f64_active_voxel_count(moved, &nf));
        OK(oxvdb_grid_f64_leaf_count(moved, &leaves));
        OK(oxvdb_grid_f64_background(moved, &v));
        CHECK(nf == 0 && leaves == 0 && v == 1.5);
        OK(oxvdb_grid_f64_free(moved));
        OK(oxvdb_grid_f64_free(in_place));
        OK(oxvdb_grid_f64_free(out));
    }
    /* a refused _csg_move changes neither grid */
    OK(oxvdb_grid_f64_clone(near, &moved));
    OK(oxvdb_grid_f64_set_background(moved, -1.5));
    OK(oxvdb_grid_f64_active_voxel_count(moved, &nf));
    EXPECT_STATUS(OXVDB_STATUS_INVALID_ARGUMENT, oxvdb_grid_f64_csg_move(a, moved, 0));
    OK(oxvdb_grid_f64_active_voxel_count(moved, &n));
    CHECK(n == nf && n > 0);
    OK(oxvdb_grid_f64_active_voxel_count(a, &n));
    CHECK(n == na);
    EXPECT_STATUS(OXVDB_STATUS_INVALID_ENUM, oxvdb_grid_f64_csg_move(a, near, 3));
    EXPECT_STATUS(OXVDB_STATUS_NULL_POINTER, oxvdb_grid_f64_csg_move(a, NULL, 0));
    OK(oxvdb_grid_f64_free(moved));

    out = NULL;
    EXPECT_STATUS(OXVDB_STATUS_INVALID_ENUM, oxvdb_grid_f64_csg_copy(a, far, 3, &out));
    EXPECT_STATUS(OXVDB_STATUS_NULL_POINTER, oxvdb_grid_f64_csg_copy(a, far, 0, NULL));
    OK(oxvdb_grid_f64_set_background(far, -1.5));
    EXPECT_STATUS(OXVDB_STATUS_INVALID_ARGUMENT, oxvdb_grid_f64_csg_copy(a, far, 0, &out));
    CHECK(out == NULL);
    OK(oxvdb_grid_f64_free(near));
    OK(oxvdb_grid_f64_free(far));
    OK(oxvdb_grid_f64_free(a));
}

/* Level-set measures of a sphere of radius 6 (voxel size 0.5, 12 voxels): the analytic
 * area, volume and mean curvature within the smeared delta's error (about 0.1 / r^2,
 * 0.7 / r^2 and 0.35 / r^2, r in voxels), Euler characteristic 2, genus 0; index units
 * are world units over the voxel size's powers; f32 and f64 agree to float rounding;
 * _level_set_area_volume gives the same area and volume; a grid that is not a level set
 * fails and writes nothing. */
static void measure_sphere(void)
{
    const oxvdb_vec3f c = {0.25f, -1.0f, 2.0f};
    const double pi = 3.14159265358979323846, r = 6.0, r2 = 144.0; /* r2: r^2 in voxels */
    oxvdb_grid_f32* g = NULL;
    oxvdb_grid_f64* d = NULL;
    oxvdb_level_set_measures w, i, wd;
    double area = 0, volume = 0;
    OK(oxvdb_level_set_sphere_f32((float)r, c, 0.5f, 3.0f, &g));
    OK(oxvdb_level_set_sphere_f64((float)r, c, 0.5f, 3.0f, &d));
    OK(oxvdb_grid_f32_level_set_measure(g, true, &w));
    OK(oxvdb_grid_f32_level_set_measure(g, false, &i));
    OK(oxvdb_grid_f64_level_set_measure(d, true, &wd));
    CHECK(fabs(w.area / (4 * pi * r * r) - 1) < 0.2 / r2);
    CHECK(fabs(w.volume / (4.0 / 3.0 * pi * r * r * r) - 1) < 1.0 / r2);
    CHECK(fabs(w.average_mean_curvature * r - 1) < 0.5 / r2);
    CHECK(fabs(w.total_gaussian_curvature / (4 * pi) - 1) < 0.5 / r2);
    CHECK(w.euler_characteristic == 2 && w.genus == 0);
    CHECK(fabs(i.area * 0.25 / w.area - 1) < 1e-12 && fabs(i.volume * 0.125 / w.volume - 1) < 1e-12);
    CHECK(fabs(i.total_mean_curvature * 0.5 / w.total_mean_curvature - 1) < 1e-12);
    CHECK(i.total_gaussian_curvature == w.total_gaussian_curvature);
    CHECK(fabs(wd.area / w.area - 1) < 1e-5 && fabs(wd.volume / w.volume - 1) < 1e-5);
    CHECK(wd.euler_characteristic == 2 && wd.genus == 0);
    OK(oxvdb_grid_f32_level_set_area_volume(g, true, &area, &volume));
    CHECK(area == w.area && volume == w.volume);
    OK(oxvdb_grid_f64_level_set_area_volume(d, false, &area, &volume));
    CHECK(fabs(area * 0.25 / wd.area - 1) < 1e-12 && fabs(volume * 0.125 / wd.volume - 1) < 1e-12);
    OK(oxvdb_grid_f32_meta_set_string(g, "class", "fog volume"));
    i.genus = 7;
    EXPECT_STATUS(OXVDB_STATUS_INVALID_ARGUMENT, oxvdb_grid_f32_level_set_measure(g, true, &i));
    CHECK(i.genus == 7);
    EXPECT_STATUS(OXVDB_STATUS_NULL_POINTER, oxvdb_grid_f64_level_set_measure(d, true, NULL));
    OK(oxvdb_grid_f64_free(d));
    OK(oxvdb_grid_f32_free(g));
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
    TOPO_CALLS(f32)
    TOPO_CALLS(f64)
    TOPO_CALLS(i32)
    TOPO_CALLS(i64)
    TOPO_CALLS(bool)
    TOPO_CALLS(vec3f)
    TOPO_CALLS(mask)
    topo_status();
    csg_copy_f64();
    measure_sphere();
    printf("test_tools: %ld checks passed\n", checks_passed);
    return 0;
}
