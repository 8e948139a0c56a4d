/* The ray calls (issue 16): level-set ray intersection in batches (world and index
 * space, nearest and farthest, optional outputs, misses leaving outputs untouched), all
 * crossings of one ray, volume spans of every value type, bad input, and two threads
 * querying one grid at once with the results of one thread. The comparison with
 * OpenVDB is capi-tests/tools/ray.cpp; here the expectations are exact or analytic.
 * Run under ASan+UBSan and valgrind. */
#include <math.h>
#include <pthread.h>
#include <stdint.h>

#include "check.h"

#define N_RAYS 2000

static double ray_o[N_RAYS][3], ray_d[N_RAYS][3];
/* The rays as the input arrays take them: C before C23 converts `double (*)[3]` to
 * `const double (*)[3]` only by a cast (C++ and C23 implicitly). */
static const double (*const origins)[3] = (const double (*)[3])ray_o;
static const double (*const directions)[3] = (const double (*)[3])ray_d;

/* A fixed-seed generator in [-1, 1). */
static uint64_t seed = 12345;
static double rnd(void)
{
    seed = seed * 6364136223846793005ull + 1442695040888963407ull;
    return (double)(seed >> 11) / 9007199254740992.0 * 2.0 - 1.0;
}

/* Rays from a shell of radius 40 around (1, 2, 3) towards points within 15 of it. */
static void make_rays(void)
{
    for (int i = 0; i < N_RAYS; i++) {
        double e[3], d[3], len = 0, dl = 0;
        for (int k = 0; k < 3; k++) e[k] = rnd(), len += e[k] * e[k];
        len = sqrt(len);
        for (int k = 0; k < 3; k++) {
            const double c = k + 1.0;
            ray_o[i][k] = c + 40.0 * e[k] / len;
            d[k] = c + 15.0 * rnd() - ray_o[i][k];
            dl += d[k] * d[k];
        }
        for (int k = 0; k < 3; k++) ray_d[i][k] = d[k] / sqrt(dl);
    }
}

static oxvdb_grid_f32* sphere_f32(void)
{
    oxvdb_grid_f32* g = NULL;
    const oxvdb_vec3f c = {1, 2, 3};
    OK(oxvdb_level_set_sphere_f32(10.0f, c, 0.5f, 3.0f, &g));
    return g;
}

/* Axis rays through the centre of the radius-10 sphere: the nearest crossing 10 before
 * the centre, the farthest 10 after it, normals along the axis; all crossings both. */
static void axis_rays(void)
{
    oxvdb_grid_f32* g = sphere_f32();
    const double o[2][3] = {{-29, 2, 3}, {1, 2, 53}};
    const double d[2][3] = {{1, 0, 0}, {0, 0, -2}}; /* the second not unit length */
    uint8_t hit[2] = {9, 9};
    double t[2], p[2][3], nml[2][3];
    oxvdb_ray_options opts = {OXVDB_RAY_WORLD, OXVDB_CROSSING_NEAREST, 0.0, 0};
    OK(oxvdb_grid_f32_intersect_rays(g, &opts, 2, o, d, hit, t, p, nml));
    CHECK(hit[0] == 1 && hit[1] == 1);
    CHECK(fabs(t[0] - 20.0) < 0.01 && fabs(t[1] - 20.0) < 0.005);
    CHECK(fabs(p[0][0] + 9.0) < 0.01 && fabs(p[1][2] - 13.0) < 0.01);
    CHECK(nml[0][0] < -0.999 && nml[1][2] > 0.999);
    opts.crossing = OXVDB_CROSSING_FARTHEST;
    OK(oxvdb_grid_f32_intersect_rays(g, &opts, 2, o, d, hit, t, p, nml));
    CHECK(fabs(t[0] - 40.0) < 0.01 && fabs(t[1] - 30.0) < 0.005);
    CHECK(nml[0][0] > 0.999 && nml[1][2] < -0.999);
    /* Index space (voxel 0.5, no translation): the same ray in index units. */
    const double oi[3] = {-58, 4, 6}, di[3] = {1, 0, 0};
    double times[4] = {0};
    size_t count = 0;
    opts.space = OXVDB_RAY_INDEX;
    OK(oxvdb_grid_f32_ray_crossings(g, &opts, oi, di, times, 4, &count));
    CHECK(count == 2 && fabs(times[0] - 40.0) < 0.02 && fabs(times[1] - 80.0) < 0.02);
    /* Too small: the count, no times. */
    times[0] = -1;
    EXPECT_STATUS(OXVDB_STATUS_BUFFER_TOO_SMALL,
                  oxvdb_grid_f32_ray_crossings(g, &opts, oi, di, times, 1, &count));
    CHECK(count == 2 && times[0] == -1);
    CHECK_ERROR_MENTIONS("crossings");
    OK(oxvdb_grid_f32_free(g));
}

/* Misses leave t, position and normal untouched; every output may be NULL and the
 * others stay the same. */
static void optional_outputs(void)
{
    static uint8_t hit[N_RAYS], hit2[N_RAYS];
    static double t[N_RAYS], t2[N_RAYS], p[N_RAYS][3], nml[N_RAYS][3];
    oxvdb_grid_f32* g = sphere_f32();
    for (int i = 0; i < N_RAYS; i++) t[i] = t2[i] = -7, p[i][0] = nml[i][0] = -7;
    OK(oxvdb_grid_f32_intersect_rays(g, NULL, N_RAYS, origins, directions, hit, t, p, nml));
    OK(oxvdb_grid_f32_intersect_rays(g, NULL, N_RAYS, origins, directions, hit2, NULL, NULL,
                                     NULL));
    OK(oxvdb_grid_f32_intersect_rays(g, NULL, N_RAYS, origins, directions, NULL, t2, NULL,
                                     NULL));
    long hits = 0;
    for (int i = 0; i < N_RAYS; i++) {
        CHECK(hit[i] == hit2[i] && t[i] == t2[i]);
        if (hit[i]) {
            hits++;
            /* The point is on the ray, about 10 from the centre. */
            double r2 = 0;
            for (int k = 0; k < 3; k++) {
                CHECK(fabs(origins[i][k] + t[i] * directions[i][k] - p[i][k]) < 1e-9);
                r2 += (p[i][k] - (k + 1)) * (p[i][k] - (k + 1));
            }
            CHECK(fabs(sqrt(r2) - 10.0) < 0.05);
        } else {
            CHECK(t[i] == -7 && p[i][0] == -7 && nml[i][0] == -7);
        }
    }
    CHECK(hits > N_RAYS / 4 && hits < N_RAYS);
    OK(oxvdb_grid_f32_intersect_rays(g, NULL, 0, NULL, NULL, NULL, NULL, NULL, NULL));
    OK(oxvdb_grid_f32_free(g));
}

/* Bad input: a status and a message, nothing written. */
static void bad_input(void)
{
    oxvdb_grid_f32* g = sphere_f32();
    oxvdb_grid_f32* plain = NULL;
    uint8_t hit[2] = {9, 9};
    size_t offsets[3] = {5, 5, 5};
    oxvdb_ray_options opts = {OXVDB_RAY_WORLD, OXVDB_CROSSING_NEAREST, 0.0, 0};
    EXPECT_STATUS(OXVDB_STATUS_NULL_POINTER,
                  oxvdb_grid_f32_intersect_rays(g, NULL, 2, NULL, directions, hit, NULL, NULL,
                                                NULL));
    opts.space = 7;
    EXPECT_STATUS(OXVDB_STATUS_INVALID_ENUM,
                  oxvdb_grid_f32_intersect_rays(g, &opts, 2, origins, directions, hit, NULL,
                                                NULL, NULL));
    opts.space = OXVDB_RAY_WORLD;
    opts.crossing = 2;
    EXPECT_STATUS(OXVDB_STATUS_INVALID_ENUM,
                  oxvdb_grid_f32_intersect_rays(g, &opts, 2, origins, directions, hit, NULL,
                                                NULL, NULL));
    opts.crossing = OXVDB_CROSSING_NEAREST;
    opts.isovalue = 2.0; /* the band is +-1.5 */
    EXPECT_STATUS(OXVDB_STATUS_INVALID_ARGUMENT,
                  oxvdb_grid_f32_intersect_rays(g, &opts, 2, origins, directions, hit, NULL,
                                                NULL, NULL));
    CHECK_ERROR_MENTIONS("narrow band");
    opts.isovalue = 0.0;
    opts.iterations = 1000;
    EXPECT_STATUS(OXVDB_STATUS_INVALID_ARGUMENT,
                  oxvdb_grid_f32_intersect_rays(g, &opts, 2, origins, directions, hit, NULL,
                                                NULL, NULL));
    /* n * 3 doubles do not fit in memory. */
    EXPECT_STATUS(OXVDB_STATUS_INVALID_ARGUMENT,
                  oxvdb_grid_f32_intersect_rays(g, NULL, SIZE_MAX / 4, origins, directions,
                                                hit, NULL, NULL, NULL));
    EXPECT_STATUS(OXVDB_STATUS_INVALID_ARGUMENT,
                  oxvdb_grid_f32_volume_spans(g, OXVDB_RAY_WORLD, 0, SIZE_MAX, origins,
                                              directions, NULL, 0, offsets));
    EXPECT_STATUS(OXVDB_STATUS_INVALID_ENUM,
                  oxvdb_grid_f32_volume_spans(g, 2, 0, 2, origins, directions, NULL, 0,
                                              offsets));
    /* Not a level set: the intersector refuses, the volume spans take it. */
    OK(oxvdb_grid_f32_new(1.0f, &plain));
    OK(oxvdb_grid_f32_set(plain, (oxvdb_coord){0, 0, 0}, 0.5f));
    EXPECT_STATUS(OXVDB_STATUS_INVALID_ARGUMENT,
                  oxvdb_grid_f32_intersect_rays(plain, NULL, 2, origins, directions, hit, NULL,
                                                NULL, NULL));
    CHECK_ERROR_MENTIONS("level set");
    CHECK(hit[0] == 9 && hit[1] == 9 && offsets[0] == 5);
    /* A freed grid. */
    OK(oxvdb_grid_f32_free(g));
    EXPECT_STATUS(OXVDB_STATUS_FREED_HANDLE,
                  oxvdb_grid_f32_intersect_rays(g, NULL, 2, origins, directions, hit, NULL,
                                                NULL, NULL));
    EXPECT_STATUS(OXVDB_STATUS_FREED_HANDLE,
                  oxvdb_grid_f32_volume_spans(g, OXVDB_RAY_WORLD, 0, 2, origins, directions,
                                              NULL, 0, offsets));
    OK(oxvdb_grid_f32_free(plain));
}

/* A double sphere: the same hits as the float one within float rounding. */
static void double_sphere(void)
{
    oxvdb_grid_f64* g = NULL;
    oxvdb_grid_f32* f = sphere_f32();
    const oxvdb_vec3f c = {1, 2, 3};
    static uint8_t hit[N_RAYS], hitf[N_RAYS];
    static double t[N_RAYS], tf[N_RAYS];
    OK(oxvdb_level_set_sphere_f64(10.0f, c, 0.5f, 3.0f, &g));
    OK(oxvdb_grid_f64_intersect_rays(g, NULL, N_RAYS, origins, directions, hit, t, NULL, NULL));
    OK(oxvdb_grid_f32_intersect_rays(f, NULL, N_RAYS, origins, directions, hitf, tf, NULL,
                                     NULL));
    long same = 0, hits = 0;
    for (int i = 0; i < N_RAYS; i++) {
        if (hit[i]) hits++;
        if (hit[i] == hitf[i]) same++;
        if (hit[i] && hitf[i]) CHECK(fabs(t[i] - tf[i]) < 1e-3);
    }
    CHECK(hits > 0 && same >= N_RAYS - 2);
    double times[2];
    size_t count = 0;
    OK(oxvdb_grid_f64_ray_crossings(g, NULL, origins[0], directions[0], times, 2, &count));
    CHECK(count <= 2);
    OK(oxvdb_grid_f64_free(g));
    OK(oxvdb_grid_f32_free(f));
}

/* Volume spans of one ray along x through the active voxels (0..3, 0, 0) and (20, 0, 0)
 * (two leaves, 8 apart: two spans), the same in every value type; index space, and
 * world space with voxel size 1. A small capacity fills only the offsets. */
#define VOLUME_TEST(S, CT, BG, VAL)                                                   \
    static void volume_##S(void)                                                      \
    {                                                                                 \
        oxvdb_grid_##S* g = NULL;                                                     \
        const CT bg = BG, val = VAL;                                                  \
        const double o[3][3] = {{-10.5, 0.5, 0.5}, {-10.5, 9.5, 0.5}, {0, 0, 0}};     \
        const double d[3][3] = {{1, 0, 0}, {1, 0, 0}, {0, 0, 0}};                     \
        double spans[4][2] = {{-1, -1}, {-1, -1}, {-1, -1}, {-1, -1}};                \
        size_t offsets[4] = {9, 9, 9, 9};                                             \
        OK(oxvdb_grid_##S##_new(bg, &g));                                             \
        for (int x = 0; x < 4; x++) OK(oxvdb_grid_##S##_set(g, (oxvdb_coord){x, 0, 0}, val)); \
        OK(oxvdb_grid_##S##_set(g, (oxvdb_coord){20, 0, 0}, val));                    \
        for (uint32_t space = 0; space < 2; space++) {                                \
            OK(oxvdb_grid_##S##_volume_spans(g, space, 0, 3, o, d, spans, 4, offsets)); \
            CHECK(offsets[0] == 0 && offsets[1] == 2 && offsets[2] == 2 && offsets[3] == 2); \
            CHECK(spans[0][0] == 10.5 && spans[0][1] == 18.5);                        \
            CHECK(spans[1][0] == 26.5 && spans[1][1] == 34.5);                        \
        }                                                                             \
        offsets[3] = 9;                                                               \
        spans[0][0] = -1;                                                             \
        EXPECT_STATUS(OXVDB_STATUS_BUFFER_TOO_SMALL,                                  \
                      oxvdb_grid_##S##_volume_spans(g, OXVDB_RAY_INDEX, 0, 3, o, d, spans, 1, \
                                                    offsets));                        \
        CHECK(offsets[3] == 2 && spans[0][0] == -1);                                  \
        /* Dilated by one voxel: (-1, 0, 0) makes the leaf before the first one active, \
         * so the first span starts a leaf earlier. */                                \
        OK(oxvdb_grid_##S##_volume_spans(g, OXVDB_RAY_INDEX, 1, 3, o, d, spans, 4, offsets)); \
        CHECK(offsets[1] == 2 && spans[0][0] == 2.5 && spans[0][1] == 18.5);          \
        CHECK(spans[1][0] == 26.5 && spans[1][1] == 34.5);                            \
        OK(oxvdb_grid_##S##_free(g));                                                 \
    }

static const oxvdb_vec3f V0 = {0, 0, 0}, V1 = {1, 2, 3};
VOLUME_TEST(f32, float, 0.0f, 1.0f)
VOLUME_TEST(f64, double, 0.0, 1.0)
VOLUME_TEST(i32, int32_t, 0, 1)
VOLUME_TEST(i64, int64_t, 0, 1)
VOLUME_TEST(bool, bool, false, true)
VOLUME_TEST(vec3f, oxvdb_vec3f, V0, V1)
VOLUME_TEST(mask, bool, false, true)

/* Two threads call on one grid at once (reads: Rule 3); each gets what one thread
 * alone gets. */
struct job {
    const oxvdb_grid_f32* grid;
    int which; /* its row of job_spans */
    uint8_t hit[N_RAYS];
    double t[N_RAYS];
    size_t offsets[N_RAYS + 1];
    oxvdb_status s1, s2;
};
static double job_spans[2][8 * N_RAYS][2];

static void* run_job(void* arg)
{
    struct job* j = arg;
    j->s1 = oxvdb_grid_f32_intersect_rays(j->grid, NULL, N_RAYS, origins, directions, j->hit,
                                          j->t, NULL, NULL);
    return NULL;
}

static void* run_spans(void* arg)
{
    struct job* j = arg;
    j->s2 = oxvdb_grid_f32_volume_spans(j->grid, OXVDB_RAY_WORLD, 1, N_RAYS, origins,
                                        directions, job_spans[j->which], 8 * N_RAYS,
                                        j->offsets);
    return NULL;
}

static void threads(void)
{
    static struct job jobs[3];
    oxvdb_grid_f32* g = sphere_f32();
    pthread_t th[4];
    for (int i = 0; i < 3; i++) jobs[i].grid = g, jobs[i].which = i % 2;
    /* jobs[2]: the reference, alone. */
    run_job(&jobs[2]);
    run_spans(&jobs[2]);
    static double alone[8 * N_RAYS][2];
    memcpy(alone, job_spans[0], sizeof alone);
    for (int i = 0; i < 2; i++) {
        CHECK(pthread_create(&th[2 * i], NULL, run_job, &jobs[i]) == 0);
        CHECK(pthread_create(&th[2 * i + 1], NULL, run_spans, &jobs[i]) == 0);
    }
    for (int i = 0; i < 4; i++) CHECK(pthread_join(th[i], NULL) == 0);
    for (int i = 0; i < 3; i++)
        CHECK(jobs[i].s1 == OXVDB_STATUS_OK && jobs[i].s2 == OXVDB_STATUS_OK);
    for (int i = 0; i < 2; i++) {
        CHECK(memcmp(jobs[i].hit, jobs[2].hit, sizeof jobs[i].hit) == 0);
        for (int r = 0; r < N_RAYS; r++)
            if (jobs[2].hit[r]) CHECK(jobs[i].t[r] == jobs[2].t[r]);
        CHECK(memcmp(jobs[i].offsets, jobs[2].offsets, sizeof jobs[i].offsets) == 0);
        CHECK(memcmp(job_spans[i], alone, jobs[2].offsets[N_RAYS] * sizeof alone[0]) == 0);
    }
    CHECK(jobs[2].offsets[N_RAYS] > N_RAYS / 4);
    OK(oxvdb_grid_f32_free(g));
}

int main(void)
{
    make_rays();
    axis_rays();
    optional_outputs();
    bad_input();
    double_sphere();
    volume_f32();
    volume_f64();
    volume_i32();
    volume_i64();
    volume_bool();
    volume_vec3f();
    volume_mask();
    threads();
    printf("test_rays: %ld checks passed\n", checks_passed);
    return 0;
}
