// bench_compare: times the same f32 workloads on OpenVDB and on oxvdb (C API) in one
// run, alternating A B A B ..., a warm-up then N repeats; reports medians.
//
//   bench_compare [--radius R] [--full] [--repeats N] [--out DIR] [--name STEM]
//                 [--only SUBSTR] [--tool-radius R]
//
// Default: sphere radius 100 voxels. --full: radius 300 and larger op counts (10^7
// inserts). The level-set tool rows (ls_*) use spheres of --tool-radius (default 300)
// at 1 and 2 threads, and so do the ray and render rows (ray_*, render_diffuse). Writes
// DIR/STEM.json and DIR/STEM.md (default results/latest).
#include <openvdb/openvdb.h>
#include <openvdb/math/Stencils.h>
#include <openvdb/math/FiniteDifference.h>
#include <openvdb/io/File.h>
#include <openvdb/tools/Composite.h>
#include <openvdb/tools/FastSweeping.h>
#include <openvdb/tools/Dense.h>
#include <openvdb/tools/GridOperators.h>
#include <openvdb/tools/GridTransformer.h>
#include <openvdb/tools/LevelSetMeasure.h>
#include <openvdb/tools/LevelSetSphere.h>
#include <openvdb/tools/LevelSetFilter.h>
#include <openvdb/tools/LevelSetAdvect.h>
#include <openvdb/tools/LevelSetTracker.h>
#include <openvdb/tools/LevelSetUtil.h>
#include <openvdb/tools/Morphology.h>
#include <openvdb/tools/ParticlesToLevelSet.h>
#include <openvdb/tools/RayIntersector.h>
#include <openvdb/tools/RayTracer.h>
#include <openvdb/tools/SignedFloodFill.h>
#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include "openvdb_local.h"

extern "C" {
#include <oxvdb.h>
}

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <unistd.h>
#include <vector>

// bench-compare/native: the Rust engine itself (staticlib), for the "native" rows. (Its
// handles are declared without it too, so that rows can name them.)
extern "C" {
struct Bn;
struct BnPool;
}
#ifdef OXBN_NATIVE
extern "C" {
Bn* oxbn_sphere_new(float radius, float half_width);
void oxbn_free(Bn*);
uint64_t oxbn_active_voxel_count(const Bn*);
uint64_t oxbn_mem_usage(const Bn*);
double oxbn_lookup_accessor(const Bn*, const oxvdb_coord*, size_t);
double oxbn_lookup_tree(const Bn*, const oxvdb_coord*, size_t);
double oxbn_insert(const oxvdb_coord*, const float*, size_t, Bn**);
double oxbn_sum_value_on(const Bn*);
double oxbn_sum_leaves(const Bn*);
double oxbn_laplacian(const Bn*);
Bn* oxbn_clone(const Bn*);
double oxbn_set_off_prune(Bn*, const oxvdb_coord*, size_t);
double oxbn_grad_cd(const Bn*);
double oxbn_weno_norm(const Bn*);
double oxbn_file_write(const BnPool*, const Bn*, const char* path, uint32_t codec);
double oxbn_file_read(const BnPool*, const char* path);
double oxbn_fill_root_tiles(const oxvdb_coord*, const float* values, size_t, Bn**);
double oxbn_bits_active(const Bn*);
uint32_t oxbn_threads();
// tool rows (each tool inside a rayon pool of the row's thread count)
struct BnVec;
BnPool* oxbn_pool_new(uint32_t threads);
void oxbn_pool_free(BnPool*);
Bn* oxbn_level_set_sphere(const BnPool*, float radius, float cx, float cy, float cz,
                          float voxel_size, float half_width);
Bn* oxbn_unfilled(const Bn*);
void oxbn_signed_flood_fill(const BnPool*, Bn*);
double oxbn_csg_union(const BnPool*, Bn* a, Bn* b);  // frees b
void oxbn_dilate(const BnPool*, Bn*, uint32_t iterations);
BnVec* oxbn_gradient(const BnPool*, const Bn*);
Bn* oxbn_mean_curvature(const BnPool*, const Bn*);
void oxbn_level_set_normalize(const BnPool*, Bn*);
void oxbn_level_set_track(const BnPool*, Bn*);
double oxbn_ls_measure(const BnPool*, const Bn*);
Bn* oxbn_fog_to_sdf(const BnPool*, const Bn*);
Bn* oxbn_particles_to_level_set(const BnPool*, const float (*positions)[3], const float* radii,
                                size_t n, double voxel_size, double half_width);
bool oxbn_volume_to_mesh(const BnPool*, const Bn*, double adaptivity, size_t* counts);
Bn* oxbn_mesh_to_level_set(const BnPool*, const float (*points)[3], size_t n_points,
                           const uint32_t (*quads)[4], size_t n_quads, double voxel_size);
// LevelSetFilter: op 0 mean, 1 gaussian, 2 median (of `width`), 3 offset by `offset`.
void oxbn_level_set_filter(const BnPool*, Bn*, int op, int width, float offset);
// conversion rows (issue 17, item 6)
bool oxbn_copy_to_dense(const BnPool*, const Bn*, const int32_t (*min)[3], const int32_t (*max)[3],
                        float* out, size_t len);
void oxbn_sdf_to_fog(const BnPool*, Bn*);
Bn* oxbn_resample_box(const BnPool*, const Bn*, double voxel_size);
void oxbn_vec_free(BnVec*);
double oxbn_sum_active(const Bn*);
double oxbn_level_set_advect_enright(const BnPool*, Bn*, float t1);
double oxbn_negative_count(const Bn*);
uint64_t oxbn_vec_active_voxel_count(const BnVec*);
double oxbn_vec_sum_length(const BnVec*);
// ray rows (in the pool given; the intersector built inside)
double oxbn_ls_intersect_rays(const BnPool*, const Bn*, size_t n, const double (*origins)[3],
                              const double (*directions)[3], uint8_t* hit, double* t,
                              double (*position)[3], double (*normal)[3]);
double oxbn_volume_spans(const BnPool*, const Bn*, uint32_t dilation, size_t n,
                         const double (*origins)[3], const double (*directions)[3],
                         double (*spans)[2], size_t capacity, size_t* offsets);
Bn* oxbn_voxels_and_tiles(float background, const oxvdb_coord* voxels, const float* values,
                          size_t n, const oxvdb_bbox* tiles, const float* tile_values, size_t m);
// render row
struct BnFilm;
BnFilm* oxbn_film_new(size_t width, size_t height);
void oxbn_film_free(BnFilm*);
void oxbn_film_clear(BnFilm*);
void oxbn_film_rgba(const BnFilm*, float* rgba);
double oxbn_render_diffuse(const BnPool*, const Bn*, BnFilm*, const double (*eye)[3],
                           const double (*target)[3], const double (*up)[3], double focal,
                           double aperture);
}
#define NATIVE(...) __VA_ARGS__
#else
#define NATIVE(...)
#endif

#ifndef BENCH_CXXFLAGS
#define BENCH_CXXFLAGS "(unknown)"
#endif
#ifndef BENCH_RUSTFLAGS
#define BENCH_RUSTFLAGS "(unknown)"
#endif

using openvdb::FloatGrid;
using openvdb::FloatTree;
using openvdb::Coord;

static void ck(oxvdb_status st, const char* what) {
    if (st != OXVDB_STATUS_OK) {
        std::fprintf(stderr, "oxvdb error %u in %s: %s\n", (unsigned)st, what,
                     oxvdb_last_error_message());
        std::exit(2);
    }
}
#define CK(x) ck((x), #x)

static volatile double g_sink = 0;
// Items per batched call (accessor get_batch, value chunks): 1024 coordinates and values
// (16 KB) stay in L1 between the call that writes them and the loop that reads them.
static constexpr size_t kBatch = 1024;

// The checksum of every row whose results are values read unchanged (lookups, iteration,
// inserts): the sum of the floats' bit patterns, modulo 2^52 so that it is exact in a
// double. Both sides must agree exactly: one wrong value changes it. Integer adds take a
// cycle, so the harness's own reduction costs the rows next to nothing, and batched rows
// sum a returned batch in one loop the compiler vectorises.
struct Bits {
    uint64_t s = 0;
    inline void add(float v) {
        uint32_t u;
        std::memcpy(&u, &v, sizeof u);
        s += u;
    }
    inline void add(const float* v, size_t m) {
        for (size_t i = 0; i < m; ++i) add(v[i]);
    }
    // A value standing for `voxels` voxels (a tile).
    inline void add(float v, uint64_t voxels) {
        uint32_t u;
        std::memcpy(&u, &v, sizeof u);
        s += (uint64_t)u * voxels;
    }
    double get() const { return (double)(s & ((1ull << 52) - 1)); }
};
// Exact integers in a double (voxel counts of tiled grids exceed 2^53 otherwise).
static double exact_count(uint64_t n) { return (double)(n & ((1ull << 52) - 1)); }
// The tolerance, in absolute units, of rows whose results each side computes in float
// arithmetic of its own (stencils, operators): per result, about 8 float ulps of a value of
// the stencils' size; a row's checksum sums `n` results.
static constexpr double kPerResultTol = 1e-6;
// ls_advect: the time advected, below the first CFL sub-step of the Enright field on the
// radius-0.15 sphere of --tool-radius voxels (0.9 / sqrt(3) voxel over |V| <= sqrt(6)),
// so each side takes exactly one sub-step.
static constexpr float kAdvectTime = 5e-5f;

// ---------------------------------------------------------------- sphere --
// The analytic narrow-band loop of src/tools/sphere.rs, producing coordinate/value
// arrays that both sides are built from.
struct Band {
    std::vector<oxvdb_coord> coords;
    std::vector<float> values;
};

static Band sphere_band(float radius, float half_width) {
    Band b;
    double r = radius, w = half_width;
    int outer = (int)std::ceil(r + w);
    double r_in2 = std::pow(std::max(r - w, 0.0), 2), r_out2 = std::pow(r + w, 2);
    for (int x = -outer; x <= outer; ++x)
        for (int y = -outer; y <= outer; ++y) {
            double xy2 = (double)x * x + (double)y * y;
            if (xy2 >= r_out2) continue;
            int z_out = (int)std::floor(std::sqrt(r_out2 - xy2));
            int z_in = xy2 < r_in2 ? (int)std::ceil(std::sqrt(r_in2 - xy2)) - 1 : -1;
            for (int z0 = z_in + 1; z0 <= z_out; ++z0) {
                int zs[2] = {z0, -z0};
                for (int k = 0; k < 2; ++k) {
                    int z = zs[k];
                    float d = (float)(std::sqrt(xy2 + (double)z * z) - r);
                    if (std::fabs(d) < half_width) {
                        b.coords.push_back({x, y, z});
                        b.values.push_back(d);
                    }
                    if (z == 0) break;
                }
            }
        }
    return b;
}

// ---------------------------------------------------------------- timing --
struct Stat {
    double med, mn, mx;
};
static Stat stat_of(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    size_t n = v.size();
    double med = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    return {med, v.front(), v.back()};
}

using Clock = std::chrono::steady_clock;

// A side of a workload: optional untimed setup, a timed body returning a checksum,
// optional untimed teardown. With `verify` (tools, inserts), the checksum is what it
// returns instead: (active voxel count, value checksum) of the result, computed after
// every run, untimed, before the teardown.
struct Side {
    std::function<void()> setup;
    std::function<double()> body;
    std::function<void()> teardown;
    std::function<std::pair<double, double>()> verify;
};

// Set while the threaded tool rows run: each timed run starts after a pause, so that the
// other side's worker threads (TBB's or rayon's, spinning for work after the previous
// run) are asleep and do not take the cores from this one.
static bool g_settle = false;
// The thread count the stderr progress line shows (0: none).
static int g_threads_label = 0;

// One run of a side: its time in ns, and what it computed (checksum, and with `verify` the
// active voxel count; -1 without).
struct Run {
    double ns, checksum, count = -1;
};
static Run run_once(Side& s) {
    if (s.setup) s.setup();
    if (g_settle) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    auto t0 = Clock::now();
    double c = s.body();
    auto t1 = Clock::now();
    g_sink = g_sink + c;
    Run r{std::chrono::duration<double, std::nano>(t1 - t0).count(), c};
    if (s.verify) std::tie(r.count, r.checksum) = s.verify();
    if (s.teardown) s.teardown();
    return r;
}

struct Row {
    std::string workload, mode;
    double ov_ns, ox_ns;
    Stat ov, ox;
    // OpenVDB's tools compiled in the harness (openvdb_local.cpp); ovl_ns < 0: no such side.
    double ovl_ns = -1;
    Stat ovl{};
    double ov_bytes = -1, ox_bytes = -1;
    // file rows: the sizes of the files each side wrote (also in the *_bytes columns)
    double ov_file = -1, ox_file = -1;
    // oxvdb's threads, and OpenVDB's where they differ (-1: the same)
    int threads = 1, ov_threads = -1;
    std::string check;
};

static int g_repeats = 5;
static int g_mismatches = 0;
// --only SUBSTR: run only the workloads whose name contains SUBSTR (profiling).
static std::string g_only;

// Times OpenVDB (`a`; `local`, if given, is OpenVDB's tools compiled here) against oxvdb
// (`b`): a warm-up of each, then `repeats` rounds (default --repeats), each running every
// side once, the first side rotating from round to round. Every run is checked, the
// warm-up and each timed one: a side must compute exactly what its warm-up computed (the
// workloads are deterministic), and the sides must agree with OpenVDB's: the active voxel
// counts exactly, the checksums within `tol`, in the checksum's own absolute units (0:
// exactly; rows of values read unchanged use exact Bits sums).
static Row compare(const std::string& workload, const std::string& mode, double nops, Side a,
                   Side b, double tol = 0, int repeats = 0, Side* local = nullptr) {
    Row r;
    r.workload = workload;
    r.mode = mode;
    if (workload.find(g_only) == std::string::npos) {
        r.check = "skipped";
        return r;
    }
    std::vector<Side*> sides = {&a};
    if (local) sides.push_back(local);
    sides.push_back(&b);
    const size_t n = sides.size();
    const char* names[3] = {"openvdb", local ? "openvdb(local)" : "oxvdb", "oxvdb"};
    std::vector<Run> ref(n);
    for (size_t k = 0; k < n; ++k) ref[k] = run_once(*sides[k]);  // warm-up
    int bad = 0;
    for (size_t k = 1; k < n; ++k)
        if (ref[k].count != ref[0].count || !(std::fabs(ref[k].checksum - ref[0].checksum) <= tol)) {
            std::fprintf(stderr,
                         "error: %s/%s: %s computed (count %.0f, checksum %.9g), openvdb (count "
                         "%.0f, checksum %.9g), tolerance %.3g\n",
                         workload.c_str(), mode.c_str(), names[k], ref[k].count, ref[k].checksum,
                         ref[0].count, ref[0].checksum, tol);
            bad++;
        }
    std::vector<std::vector<double>> t(n);
    for (int i = 0; i < (repeats > 0 ? repeats : g_repeats); ++i)
        for (size_t j = 0; j < n; ++j) {
            const size_t k = (i + j) % n;
            Run run = run_once(*sides[k]);
            t[k].push_back(run.ns / nops);
            if (run.count != ref[k].count || run.checksum != ref[k].checksum) {
                std::fprintf(stderr,
                             "error: %s/%s: %s's repeat %d computed (count %.0f, checksum %.9g), "
                             "its warm-up (%.0f, %.9g)\n",
                             workload.c_str(), mode.c_str(), names[k], i + 1, run.count,
                             run.checksum, ref[k].count, ref[k].checksum);
                bad++;
            }
        }
    r.ov = stat_of(t[0]);
    r.ox = stat_of(t[n - 1]);
    r.ov_ns = r.ov.med;
    r.ox_ns = r.ox.med;
    if (local) {
        r.ovl = stat_of(t[1]);
        r.ovl_ns = r.ovl.med;
    }
    r.check = bad ? "MISMATCH" : "ok";
    g_mismatches += bad;
    std::string lo = local ? " (compiled here " + std::to_string(r.ovl_ns).substr(0, 8) + ")" : "";
    std::fprintf(stderr, "  %-28s %-8s openvdb %9.2f ns/op%s  oxvdb %9.2f ns/op  x%.2f%s\n",
                 workload.c_str(), mode.c_str(), r.ov_ns, lo.c_str(), r.ox_ns,
                 r.ox_ns / (local ? r.ovl_ns : r.ov_ns),
                 g_threads_label > 0 ? (" threads " + std::to_string(g_threads_label)).c_str() : "");
    return r;
}

// ---------------------------------------------------------------- helpers --
static inline int ctz64(uint64_t w) { return __builtin_ctzll(w); }

// ------------------------------------------------------------- stencils --
// Stencil offsets in OpenVDB's order: GradStencil (centre, -x, +x, -y, +y, -z, +z) and
// WenoStencil (centre, then per axis -3, -2, -1, +1, +2, +3).
static const int k7[7][3] = {{0, 0, 0}, {-1, 0, 0}, {1, 0, 0}, {0, -1, 0},
                             {0, 1, 0}, {0, 0, -1}, {0, 0, 1}};
static int k19[19][3];
static void init_k19() {
    const int d[6] = {-3, -2, -1, 1, 2, 3};
    k19[0][0] = k19[0][1] = k19[0][2] = 0;
    for (int a = 0; a < 3; ++a)
        for (int j = 0; j < 6; ++j) {
            int* o = k19[1 + 6 * a + j];
            o[0] = o[1] = o[2] = 0;
            o[a] = d[j];
        }
}

// The arithmetic of the oxvdb C API rows is OpenVDB's own (math::WENO5,
// GodunovsNormSqrd, Vec3s), applied to the values oxvdb delivers, exactly as
// WenoStencil::normSqGrad and GradStencil::gradient apply them: the rows then differ
// only in how the values are fetched, and the checksums must agree to rounding.
static inline float laplacian7(const float* v) {
    return v[1] + v[2] + v[3] + v[4] + v[5] + v[6] - 6 * v[0];
}
static inline float grad_len7(const float* v) {
    return (openvdb::Vec3s(v[2] - v[1], v[4] - v[3], v[6] - v[5]) * 0.5f).length();
}
static inline float weno_len19(const float* v) {
    using openvdb::math::WENO5;
    const float dx2 = 1.f, inv_dx2 = 1.f;
    const openvdb::Real
        xm = WENO5(v[2] - v[1], v[3] - v[2], v[0] - v[3], v[4] - v[0], v[5] - v[4], dx2),
        xp = WENO5(v[6] - v[5], v[5] - v[4], v[4] - v[0], v[0] - v[3], v[3] - v[2], dx2),
        ym = WENO5(v[8] - v[7], v[9] - v[8], v[0] - v[9], v[10] - v[0], v[11] - v[10], dx2),
        yp = WENO5(v[12] - v[11], v[11] - v[10], v[10] - v[0], v[0] - v[9], v[9] - v[8], dx2),
        zm = WENO5(v[14] - v[13], v[15] - v[14], v[0] - v[15], v[16] - v[0], v[17] - v[16], dx2),
        zp = WENO5(v[18] - v[17], v[17] - v[16], v[16] - v[0], v[0] - v[15], v[15] - v[14], dx2);
    return std::sqrt(static_cast<float>(
        inv_dx2 * openvdb::math::GodunovsNormSqrd(v[0] > 0.f, xm, xp, ym, yp, zm, zp)));
}

// A leaf of the batched stencil loops and its six face neighbours: zero-copy views, or,
// where there is no neighbour leaf, a block holding the one value (tile or background)
// that covers it. Every point of an axis-aligned stencil of radius <= 8 around a voxel
// of the leaf lies in the leaf or in the face neighbour along its axis.
struct LeafNbhd {
    const float* c = nullptr;
    const float* n[6] = {};  // -x, +x, -y, +y, -z, +z
    float constant[6][512];
    void load(oxvdb_accessor_f32* acc, const oxvdb_leaf_f32& leaf) {
        c = leaf.values;
        for (int k = 0; k < 6; ++k) {
            oxvdb_coord o = leaf.origin;
            int* axis = k < 2 ? &o.x : k < 4 ? &o.y : &o.z;
            *axis += (k & 1) ? 8 : -8;
            oxvdb_leaf_f32 nl;
            bool found;
            CK(oxvdb_accessor_f32_probe_leaf(acc, o, &nl, &found));
            if (found) {
                n[k] = nl.values;
            } else {
                float v;
                CK(oxvdb_accessor_f32_get(acc, o, &v));
                std::fill(constant[k], constant[k] + 512, v);
                n[k] = constant[k];
            }
        }
    }
    // The same from an OpenVDB leaf and accessor: the batched rows' OpenVDB side does the
    // same leaf-local work over its own leaf buffers.
    void load(const FloatGrid::ConstAccessor& acc, const FloatTree::LeafNodeType& leaf) {
        c = leaf.buffer().data();
        for (int k = 0; k < 6; ++k) {
            Coord o = leaf.origin();
            o[k / 2] += (k & 1) ? 8 : -8;
            if (const auto* nl = acc.probeConstLeaf(o)) {
                n[k] = nl->buffer().data();
            } else {
                std::fill(constant[k], constant[k] + 512, acc.getValue(o));
                n[k] = constant[k];
            }
        }
    }
    // The value d voxels along axis a from voxel offset i, whose coordinate along a is l.
    inline float at(int i, int a, int l, int d) const {
        const int stride = a == 0 ? 64 : a == 1 ? 8 : 1;
        const int m = l + d;
        if (m < 0) return n[2 * a][i + (d + 8) * stride];
        if (m > 7) return n[2 * a + 1][i + (d - 8) * stride];
        return c[i + d * stride];
    }
    // The K stencil values of `off` around voxel offset i.
    template <int K>
    inline void gather(int i, const int (*off)[3], float* v) const {
        const int l[3] = {i >> 6, (i >> 3) & 7, i & 7};
        v[0] = c[i];
        for (int k = 1; k < K; ++k) {
            const int a = off[k][0] ? 0 : off[k][1] ? 1 : 2;
            v[k] = at(i, a, l[a], off[k][a]);
        }
    }
};

// Sum of f(values) over the active voxels, leaves in order (as OpenVDB's ValueOnCIter).
// batched: leaf cursor views plus LeafNbhd; per call: one accessor get per point.
template <int K, class F>
static double stencil_sum(oxvdb_grid_f32* g, const int (*off)[3], bool batched, F f) {
    oxvdb_leaf_cursor_f32* cur;
    oxvdb_accessor_f32* acc;
    CK(oxvdb_leaf_cursor_f32_new(g, &cur));
    CK(oxvdb_accessor_f32_new(g, &acc));
    static LeafNbhd nb;
    double s = 0;
    oxvdb_leaf_f32 leaf;
    bool found;
    float v[K];
    oxvdb_coord offs[K];
    for (int k = 0; k < K; ++k) offs[k] = {off[k][0], off[k][1], off[k][2]};
    for (;;) {
        CK(oxvdb_leaf_cursor_f32_next(cur, &leaf, &found));
        if (!found) break;
        if (batched) nb.load(acc, leaf);
        for (int w = 0; w < 8; ++w) {
            uint64_t bits = leaf.value_mask[w];
            while (bits) {
                const int i = w * 64 + __builtin_ctzll(bits);
                bits &= bits - 1;
                if (batched) {
                    nb.gather<K>(i, off, v);
                } else {
                    const oxvdb_coord c = {leaf.origin.x + (i >> 6), leaf.origin.y + ((i >> 3) & 7),
                                           leaf.origin.z + (i & 7)};
                    if (oxvdb_accessor_f32_get_stencil(acc, c, offs, K, v))
                        ck(OXVDB_STATUS_PANIC, "get_stencil");
                }
                s += f(v);
            }
        }
    }
    oxvdb_accessor_f32_free(acc);
    oxvdb_leaf_cursor_f32_free(cur);
    return s;
}

// stencil_sum's batched loop on OpenVDB: its leaves in order, the same LeafNbhd gather
// and arithmetic, so both sides do the same leaf-local work.
template <int K, class F>
static double ov_stencil_sum_leaves(const FloatGrid& g, const int (*off)[3], F f) {
    auto acc = g.getConstAccessor();
    static LeafNbhd nb;
    double s = 0;
    float v[K];
    for (auto it = g.tree().cbeginLeaf(); it; ++it) {
        nb.load(acc, *it);
        const auto& mask = it->getValueMask();
        for (int w = 0; w < 8; ++w) {
            uint64_t bits = mask.template getWord<uint64_t>(w);
            while (bits) {
                const int i = w * 64 + ctz64(bits);
                bits &= bits - 1;
                nb.gather<K>(i, off, v);
                s += f(v);
            }
        }
    }
    return s;
}

// ----------------------------------------------------------------- rays --
// The rays of the ray rows: the primary rays of a pinhole camera, one through each pixel
// centre, origin at the eye, unit direction, OpenVDB's default times [1e-9, max]. Rows
// of the image are rows of the arrays (ray `j * w + i` is pixel (i, j), j = 0 at the top).
struct RaySet {
    size_t w = 0, h = 0;
    std::vector<double> origins, dirs;  // 3 per ray
    size_t size() const { return w * h; }
    const double (*o3() const)[3] { return reinterpret_cast<const double(*)[3]>(origins.data()); }
    const double (*d3() const)[3] { return reinterpret_cast<const double(*)[3]>(dirs.data()); }
};
// A camera at `eye` looking at `target`, `up` the image's up, the image's half width at
// unit distance `tan_half` (its half height in proportion).
static RaySet pinhole_rays(size_t w, size_t h, openvdb::Vec3d eye, openvdb::Vec3d target,
                           openvdb::Vec3d up, double tan_half) {
    using openvdb::Vec3d;
    const Vec3d f = (target - eye).unitSafe(), r = f.cross(up).unitSafe(), u = r.cross(f);
    const double th = tan_half * (double)h / (double)w;
    RaySet rs;
    rs.w = w;
    rs.h = h;
    rs.origins.reserve(3 * w * h);
    rs.dirs.reserve(3 * w * h);
    for (size_t j = 0; j < h; ++j)
        for (size_t i = 0; i < w; ++i) {
            const double x = (2.0 * ((double)i + 0.5) / (double)w - 1.0) * tan_half;
            const double y = (1.0 - 2.0 * ((double)j + 0.5) / (double)h) * th;
            const Vec3d d = (f + r * x + u * y).unitSafe();
            for (int k = 0; k < 3; ++k) {
                rs.origins.push_back(eye[k]);
                rs.dirs.push_back(d[k]);
            }
        }
    return rs;
}

// What a level-set ray row computes per ray: hit or miss and, on a hit, the world-space
// time, position and unit normal.
struct RayHits {
    std::vector<uint8_t> hit;
    std::vector<double> t, pos, nml;  // pos, nml: 3 per ray
    explicit RayHits(size_t n) : hit(n), t(n), pos(3 * n), nml(3 * n) {}
    double (*pos3())[3] { return reinterpret_cast<double(*)[3]>(pos.data()); }
    double (*nml3())[3] { return reinterpret_cast<double(*)[3]>(nml.data()); }
    // Before each run, untimed: no result of an earlier run can pass for this one's.
    void reset() {
        std::fill(hit.begin(), hit.end(), 2);
        const double nan = std::nan("");
        std::fill(t.begin(), t.end(), nan);
        std::fill(pos.begin(), pos.end(), nan);
        std::fill(nml.begin(), nml.end(), nan);
    }
    double hits() const {
        size_t n = 0;
        for (uint8_t h : hit) n += h == 1;
        return (double)n;
    }
};
// How far a row's results may be from OpenVDB's and still agree (see ray_mismatches).
struct RayTol {
    double t, pos, nml;
};
// The largest difference from OpenVDB's result seen in a row's runs (printed after it).
struct RayDev {
    double t = 0, pos = 0, nml = 0;
};
// The number of rays whose result differs from `ref`: hit against miss, or on a hit the
// time, a coordinate of the position or of the normal off by more than `tol`. A run
// agrees with OpenVDB when that is 0; `dev` keeps the largest differences.
static double ray_mismatches(const RayHits& a, const RayHits& ref, RayTol tol, RayDev& dev) {
    size_t bad = 0;
    for (size_t i = 0; i < ref.hit.size(); ++i) {
        if (a.hit[i] != ref.hit[i]) {
            bad++;
            continue;
        }
        if (ref.hit[i] != 1) continue;
        double dt = std::fabs(a.t[i] - ref.t[i]), dp = 0, dn = 0;
        for (int k = 0; k < 3; ++k) {
            dp = std::max(dp, std::fabs(a.pos[3 * i + k] - ref.pos[3 * i + k]));
            dn = std::max(dn, std::fabs(a.nml[3 * i + k] - ref.nml[3 * i + k]));
        }
        // NaN (a value never written) fails every comparison.
        if (!(dt <= tol.t && dp <= tol.pos && dn <= tol.nml)) bad++;
        if (dt == dt) dev.t = std::max(dev.t, dt);
        if (dp == dp) dev.pos = std::max(dev.pos, dp);
        if (dn == dn) dev.nml = std::max(dev.nml, dn);
    }
    return (double)bad;
}

// What a volume ray row computes: every ray's spans over active regions, as index-space
// times, laid out ray after ray (ray i's are spans[2 offsets[i] .. 2 offsets[i+1])).
struct RaySpans {
    std::vector<double> spans;    // 2 per span, `capacity` spans
    std::vector<size_t> offsets;  // n + 1
    RaySpans(size_t n, size_t capacity) : spans(2 * capacity), offsets(n + 1) {}
    double (*spans2())[2] { return reinterpret_cast<double(*)[2]>(spans.data()); }
    void reset() {
        std::fill(offsets.begin(), offsets.end(), SIZE_MAX);
        std::fill(spans.begin(), spans.end(), std::nan(""));
    }
    double count() const { return offsets.back() == SIZE_MAX ? -1.0 : (double)offsets.back(); }
};
// The number of rays whose spans differ from `ref`: another count, or a time off by more
// than `tol`; `dev` keeps the largest time difference.
static double span_mismatches(const RaySpans& a, const RaySpans& ref, double tol, double& dev) {
    size_t bad = 0;
    const size_t n = ref.offsets.size() - 1;
    for (size_t i = 0; i < n; ++i) {
        const size_t b = ref.offsets[i], e = ref.offsets[i + 1];
        if (a.offsets[i] != b || a.offsets[i + 1] != e) {
            bad++;
            continue;
        }
        bool ok = true;
        for (size_t k = 2 * b; k < 2 * e; ++k) {
            const double d = std::fabs(a.spans[k] - ref.spans[k]);
            ok = ok && d <= tol;
            if (d == d) dev = std::max(dev, d);
        }
        bad += !ok;
    }
    return (double)bad;
}

// OpenVDB's level-set ray intersection of every ray as a C++ user writes it: one
// LevelSetRayIntersector for the grid, a copy of it in each TBB body (TBB copies the body
// for each task it splits off, so every task has its own accessor: what
// tools::LevelSetRayTracer does), parallel over image rows; intersectsWS(ray, xyz,
// normal, time) per ray.
struct OvLsBody {
    openvdb::tools::LevelSetRayIntersector<FloatGrid> inter;
    const RaySet* rs;
    RayHits* out;
    void operator()(const tbb::blocked_range<size_t>& rows) const {
        using openvdb::Vec3d;
        const double *o = rs->origins.data(), *d = rs->dirs.data();
        for (size_t j = rows.begin(); j < rows.end(); ++j)
            for (size_t i = j * rs->w; i < (j + 1) * rs->w; ++i) {
                const openvdb::math::Ray<double> ray(Vec3d(o[3 * i], o[3 * i + 1], o[3 * i + 2]),
                                                     Vec3d(d[3 * i], d[3 * i + 1], d[3 * i + 2]));
                Vec3d xyz, nml;
                double t;
                if (inter.intersectsWS(ray, xyz, nml, t)) {
                    out->hit[i] = 1;
                    out->t[i] = t;
                    for (int k = 0; k < 3; ++k) {
                        out->pos[3 * i + k] = xyz[k];
                        out->nml[3 * i + k] = nml[k];
                    }
                } else {
                    out->hit[i] = 0;
                }
            }
    }
};
static void ov_ls_rays(const FloatGrid& grid, const RaySet& rs, RayHits& out) {
    OvLsBody body{openvdb::tools::LevelSetRayIntersector<FloatGrid>(grid), &rs, &out};
    tbb::parallel_for(tbb::blocked_range<size_t>(0, rs.h), body);
}

// OpenVDB's span marching of every ray (VolumeRayIntersector::hits), as a C++ user writes
// it: one intersector (the topology copy, built here), a shallow copy in each TBB body
// (its own accessor), parallel over image rows; each row's spans into a list of its own,
// then laid out in ray order.
struct OvSpanRows {
    std::vector<std::vector<openvdb::math::Ray<double>::TimeSpan>> spans;
    std::vector<std::vector<size_t>> counts;
};
struct OvSpanBody {
    mutable openvdb::tools::VolumeRayIntersector<FloatGrid> inter;
    const RaySet* rs;
    OvSpanRows* rows;
    void operator()(const tbb::blocked_range<size_t>& r) const {
        using openvdb::Vec3d;
        const double *o = rs->origins.data(), *d = rs->dirs.data();
        std::vector<openvdb::math::Ray<double>::TimeSpan> found;
        for (size_t j = r.begin(); j < r.end(); ++j) {
            auto& all = rows->spans[j];
            auto& counts = rows->counts[j];
            all.clear();
            counts.clear();
            for (size_t i = j * rs->w; i < (j + 1) * rs->w; ++i) {
                const openvdb::math::Ray<double> ray(Vec3d(o[3 * i], o[3 * i + 1], o[3 * i + 2]),
                                                     Vec3d(d[3 * i], d[3 * i + 1], d[3 * i + 2]));
                found.clear();
                if (inter.setWorldRay(ray)) inter.hits(found);
                counts.push_back(found.size());
                all.insert(all.end(), found.begin(), found.end());
            }
        }
    }
};
static void ov_volume_spans(const FloatGrid& grid, const RaySet& rs, RaySpans& out) {
    OvSpanRows rows;
    rows.spans.resize(rs.h);
    rows.counts.resize(rs.h);
    OvSpanBody body{openvdb::tools::VolumeRayIntersector<FloatGrid>(grid), &rs, &rows};
    tbb::parallel_for(tbb::blocked_range<size_t>(0, rs.h), body);
    size_t at = 0, i = 0;
    out.offsets[0] = 0;
    for (size_t j = 0; j < rs.h; ++j) {
        if (at + rows.spans[j].size() > out.spans.size() / 2) {
            out.offsets.back() = SIZE_MAX;  // over capacity: fails the check
            return;
        }
        for (const auto& s : rows.spans[j]) {
            out.spans[2 * at] = s.t0;
            out.spans[2 * at + 1] = s.t1;
            at++;
        }
        for (size_t c : rows.counts[j]) {
            out.offsets[i + 1] = out.offsets[i] + c;
            i++;
        }
    }
}

static std::string machine_desc() {
    std::string model = "unknown cpu";
    std::ifstream f("/proc/cpuinfo");
    std::string line;
    while (std::getline(f, line))
        if (line.rfind("model name", 0) == 0) {
            auto p = line.find(':');
            if (p != std::string::npos) model = line.substr(p + 2);
            break;
        }
    char host[256] = {0};
    FILE* h = popen("uname -srm 2>/dev/null", "r");
    std::string un;
    if (h) {
        if (fgets(host, sizeof host, h)) un = host;
        pclose(h);
        while (!un.empty() && (un.back() == '\n' || un.back() == '\r')) un.pop_back();
    }
    std::ostringstream os;
    os << model << ", " << std::thread::hardware_concurrency() << " hw threads, " << un;
    return os.str();
}

static std::string json_str(const std::string& s) {
    std::string o = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') o += '\\';
        o += c;
    }
    return o + "\"";
}

int main(int argc, char** argv) {
    int radius = 100, tool_radius = 300;
    bool full = false;
    std::string outdir = "results", stem = "latest";
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        if (a == "--radius" && i + 1 < argc) radius = std::atoi(argv[++i]);
        else if (a == "--full") full = true;
        else if (a == "--repeats" && i + 1 < argc) g_repeats = std::max(1, std::atoi(argv[++i]));
        else if (a == "--out" && i + 1 < argc) outdir = argv[++i];
        else if (a == "--name" && i + 1 < argc) stem = argv[++i];
        else if (a == "--only" && i + 1 < argc) g_only = argv[++i];
        else if (a == "--tool-radius" && i + 1 < argc) tool_radius = std::max(2, std::atoi(argv[++i]));
        else {
            std::fprintf(stderr, "usage: %s [--radius R] [--full] [--repeats N] [--out DIR] [--name STEM] [--only SUBSTR] [--tool-radius R]\n",
                         argv[0]);
            return 1;
        }
    }
    if (full && radius == 100) radius = 300;
    const size_t n_lookup = full ? 4000000 : 1000000;
    const size_t n_walk = full ? 4000000 : 1000000;
    const size_t n_scan_cap = full ? 16000000 : 4000000;
    const size_t n_insert = full ? 10000000 : 1000000;
    const size_t n_setoff_cap = full ? 1000000 : 200000;
    // The root rows: points and root tiles uniform over [-2^30, 2^30)^3.
    const size_t kRootPoints = 20000, kRootTiles = 5000;
    const float half_width = 3.0f;

    openvdb::initialize();
    std::mt19937_64 rng(12345);

    // ------------------------------------------------------------ grids --
    std::fprintf(stderr, "building sphere R=%d half width %.0f ...\n", radius, half_width);
    Band band = sphere_band((float)radius, half_width);
    const size_t n_active = band.coords.size();

    FloatGrid::Ptr ovg = FloatGrid::create(half_width);
    {
        auto acc = ovg->getAccessor();
        for (size_t i = 0; i < n_active; ++i) {
            auto& c = band.coords[i];
            acc.setValue(Coord(c.x, c.y, c.z), band.values[i]);
        }
    }
    oxvdb_grid_f32* oxg = nullptr;
    CK(oxvdb_grid_f32_new(half_width, &oxg));
    CK(oxvdb_grid_f32_set_batch(oxg, band.coords.data(), band.values.data(), n_active));

    uint64_t ox_count = 0, ox_leaves = 0, ox_mem = 0;
    CK(oxvdb_grid_f32_active_voxel_count(oxg, &ox_count));
    CK(oxvdb_grid_f32_leaf_count(oxg, &ox_leaves));
    CK(oxvdb_grid_f32_mem_usage(oxg, &ox_mem));
    const double ov_mem = (double)ovg->memUsage();
    std::fprintf(stderr,
                 "active voxels: openvdb %llu oxvdb %llu; leaves: openvdb %llu oxvdb %llu\n",
                 (unsigned long long)ovg->activeVoxelCount(), (unsigned long long)ox_count,
                 (unsigned long long)ovg->tree().leafCount(), (unsigned long long)ox_leaves);
    if (ovg->activeVoxelCount() != ox_count) {
        std::fprintf(stderr, "error: active voxel counts differ\n");
        return 3;
    }

#ifdef OXBN_NATIVE
    Bn* nb = oxbn_sphere_new((float)radius, half_width);
    if (oxbn_active_voxel_count(nb) != ox_count) {
        std::fprintf(stderr, "error: native active voxel count differs\n");
        return 3;
    }
    const double nb_mem = (double)oxbn_mem_usage(nb);
    // rayon pools of 1 and 2 threads: the file rows and the native tool rows run in them.
    BnPool* pools[3] = {nullptr, oxbn_pool_new(1), oxbn_pool_new(2)};
    if (!pools[1] || !pools[2]) return 2;
#endif
    const int lo = -radius - 3, hi = radius + 3;  // bbox of the band (inclusive)
    std::vector<Row> rows;
    auto add = [&](Row r, bool sphere_mem) {
        if (r.check == "skipped") return;
        if (sphere_mem) {
            r.ov_bytes = ov_mem;
            r.ox_bytes = r.mode == "native" ? NATIVE(nb_mem +) 0.0 : (double)ox_mem;
        }
        if (r.check != "skipped") rows.push_back(r);
    };

    std::vector<float> outbuf(std::max({n_lookup, n_walk, n_scan_cap}));

    // --------------------------------------------- random lookup (uniform) --
    std::vector<oxvdb_coord> rnd(n_lookup);
    {
        std::uniform_int_distribution<int> d(lo, hi);
        for (auto& c : rnd) c = {d(rng), d(rng), d(rng)};
    }
    // Lookups through an accessor: OpenVDB's ConstAccessor, oxvdb's _get and _get_batch.
    auto ov_acc_lookup = [](const FloatGrid& grid, const std::vector<oxvdb_coord>& cs) {
        return [&grid, p = &cs]() {
            auto acc = grid.getConstAccessor();
            Bits s;
            for (auto& c : *p) s.add(acc.getValue(Coord(c.x, c.y, c.z)));
            return s.get();
        };
    };
    auto ox_acc_lookup_pc = [](oxvdb_grid_f32* grid, const std::vector<oxvdb_coord>& cs) {
        return [grid, p = &cs]() {
            oxvdb_accessor_f32* acc;
            CK(oxvdb_accessor_f32_new(grid, &acc));
            Bits s;
            for (auto& c : *p) {
                float v;
                if (oxvdb_accessor_f32_get_inline(acc, c, &v)) ck(OXVDB_STATUS_PANIC, "get");
                s.add(v);
            }
            oxvdb_accessor_f32_free(acc);
            return s.get();
        };
    };
    auto ox_acc_lookup_b = [&outbuf](oxvdb_grid_f32* grid, const std::vector<oxvdb_coord>& cs) {
        return [grid, p = &cs, &outbuf]() {
            oxvdb_accessor_f32* acc;
            CK(oxvdb_accessor_f32_new(grid, &acc));
            // In chunks that stay in L1, as a caller streaming its points would.
            Bits s;
            for (size_t k = 0; k < p->size(); k += kBatch) {
                size_t m = std::min(kBatch, p->size() - k);
                CK(oxvdb_accessor_f32_get_batch(acc, p->data() + k, m, outbuf.data()));
                s.add(outbuf.data(), m);
            }
            oxvdb_accessor_f32_free(acc);
            return s.get();
        };
    };
    // Lookups without an accessor: OpenVDB's tree.getValue, oxvdb's grid _get and _get_batch.
    auto ov_tree_lookup = [](const FloatGrid& grid, const std::vector<oxvdb_coord>& cs) {
        return Side{{}, [&grid, p = &cs]() {
                        const FloatTree& t = grid.tree();
                        Bits s;
                        for (auto& c : *p) s.add(t.getValue(Coord(c.x, c.y, c.z)));
                        return s.get();
                    }, {}};
    };
    auto ox_tree_lookup_pc = [](const oxvdb_grid_f32* grid, const std::vector<oxvdb_coord>& cs) {
        return Side{{}, [grid, p = &cs]() {
                        Bits s;
                        for (auto& c : *p) {
                            float v;
                            if (oxvdb_grid_f32_get(grid, c, &v)) ck(OXVDB_STATUS_PANIC, "get");
                            s.add(v);
                        }
                        return s.get();
                    }, {}};
    };
    auto ox_tree_lookup_b = [&outbuf](const oxvdb_grid_f32* grid,
                                      const std::vector<oxvdb_coord>& cs) {
        return Side{{}, [grid, p = &cs, &outbuf]() {
                        Bits s;
                        for (size_t k = 0; k < p->size(); k += kBatch) {
                            size_t m = std::min(kBatch, p->size() - k);
                            CK(oxvdb_grid_f32_get_batch(grid, p->data() + k, m, outbuf.data()));
                            s.add(outbuf.data(), m);
                        }
                        return s.get();
                    }, {}};
    };
    std::fprintf(stderr, "workloads (%d repeats + warm-up each):\n", g_repeats);
    add(compare("random_lookup_accessor", "per_call", n_lookup, {{}, ov_acc_lookup(*ovg, rnd), {}},
                {{}, ox_acc_lookup_pc(oxg, rnd), {}}),
        true);
    add(compare("random_lookup_accessor", "batched", n_lookup, {{}, ov_acc_lookup(*ovg, rnd), {}},
                {{}, ox_acc_lookup_b(oxg, rnd), {}}),
        true);
    NATIVE(add(compare("random_lookup_accessor", "native", n_lookup, {{}, ov_acc_lookup(*ovg, rnd), {}},
                       {{}, [&]() { return oxbn_lookup_accessor(nb, rnd.data(), rnd.size()); }, {}}),
               true);)
    {
        Side a = ov_tree_lookup(*ovg, rnd);
        Side b = ox_tree_lookup_pc(oxg, rnd);
        add(compare("random_lookup_no_accessor", "per_call", n_lookup, a, b), true);
        Side bb = ox_tree_lookup_b(oxg, rnd);
        add(compare("random_lookup_no_accessor", "batched", n_lookup, a, bb), true);
        NATIVE(add(compare("random_lookup_no_accessor", "native", n_lookup, a,
                           {{}, [&]() { return oxbn_lookup_tree(nb, rnd.data(), rnd.size()); }, {}}),
                   true);)
    }

    // ---------------------------------------------- coherent: random walk --
    std::vector<oxvdb_coord> walk(n_walk);
    {
        std::uniform_int_distribution<int> axis(0, 2), sgn(0, 1);
        int p[3] = {radius, 0, 0};
        for (auto& c : walk) {
            int a = axis(rng);
            p[a] += sgn(rng) ? 1 : -1;
            p[a] = std::min(hi, std::max(lo, p[a]));
            c = {p[0], p[1], p[2]};
        }
    }
    add(compare("coherent_walk_accessor", "per_call", n_walk, {{}, ov_acc_lookup(*ovg, walk), {}},
                {{}, ox_acc_lookup_pc(oxg, walk), {}}),
        true);
    add(compare("coherent_walk_accessor", "batched", n_walk, {{}, ov_acc_lookup(*ovg, walk), {}},
                {{}, ox_acc_lookup_b(oxg, walk), {}}),
        true);
    NATIVE(add(compare("coherent_walk_accessor", "native", n_walk, {{}, ov_acc_lookup(*ovg, walk), {}},
                       {{}, [&]() { return oxbn_lookup_accessor(nb, walk.data(), walk.size()); }, {}}),
               true);)

    // ---------------------------------------- coherent: z-fastest slab scan --
    std::vector<oxvdb_coord> scan;
    {
        size_t side = (size_t)(hi - lo + 1);
        size_t nx = std::max<size_t>(1, std::min(side, n_scan_cap / (side * side)));
        int x0 = std::max(lo, -(int)nx / 2);
        for (int x = x0; x < x0 + (int)nx; ++x)
            for (int y = lo; y <= hi; ++y)
                for (int z = lo; z <= hi; ++z) scan.push_back({x, y, z});
        std::fprintf(stderr, "  (scan slab: x in [%d,%d], y,z in [%d,%d]: %zu voxels)\n", x0,
                     x0 + (int)nx - 1, lo, hi, scan.size());
    }
    add(compare("coherent_scan_accessor", "per_call", scan.size(),
                {{}, ov_acc_lookup(*ovg, scan), {}}, {{}, ox_acc_lookup_pc(oxg, scan), {}}),
        true);
    add(compare("coherent_scan_accessor", "batched", scan.size(), {{}, ov_acc_lookup(*ovg, scan), {}},
                {{}, ox_acc_lookup_b(oxg, scan), {}}),
        true);
    NATIVE(add(compare("coherent_scan_accessor", "native", scan.size(), {{}, ov_acc_lookup(*ovg, scan), {}},
                       {{}, [&]() { return oxbn_lookup_accessor(nb, scan.data(), scan.size()); }, {}}),
               true);)
    scan.clear();
    scan.shrink_to_fit();

    // The exact checksum (Bits) of a grid's active values, tiles weighted by their voxels,
    // and its active voxel count: what the insert and tool rows verify after every run.
    auto ov_bits_active = [](const FloatGrid& g) {
        Bits s;
        for (auto it = g.cbeginValueOn(); it; ++it) s.add(*it, it.getVoxelCount());
        return std::make_pair(exact_count(g.activeVoxelCount()), s.get());
    };
    // The same over the leaves alone, for grids of voxels only (the inserts): OpenVDB's value
    // iterator rescans the root table past every child to find its next tile, which takes
    // quadratic time on a root of 20,000 children. The count is -1 if the grid has active
    // tiles, which then fails the check.
    auto ov_bits_leaves = [](const FloatGrid& g) {
        Bits s;
        uint64_t n = 0;
        for (auto it = g.tree().cbeginLeaf(); it; ++it) {
            const float* v = it->buffer().data();
            for (auto vi = it->cbeginValueOn(); vi; ++vi) s.add(v[vi.pos()]);
            n += it->onVoxelCount();
        }
        return std::make_pair(n == g.activeVoxelCount() ? exact_count(n) : -1.0, s.get());
    };
    auto ox_bits_active = [](const oxvdb_grid_f32* grid) {
        oxvdb_value_iter_f32* it;
        CK(oxvdb_value_iter_f32_new(grid, OXVDB_VALUE_FILTER_ON, &it));
        const size_t cap = 4096;
        std::vector<oxvdb_coord> cc(cap);
        std::vector<float> vv(cap);
        std::vector<uint32_t> dd(cap);
        Bits s;
        size_t got;
        do {
            CK(oxvdb_value_iter_f32_next_chunk(it, cap, cc.data(), vv.data(), dd.data(), &got));
            for (size_t i = 0; i < got; ++i) s.add(vv[i], (uint64_t)dd[i] * dd[i] * dd[i]);
        } while (got == cap);
        oxvdb_value_iter_f32_free(it);
        uint64_t n;
        CK(oxvdb_grid_f32_active_voxel_count(grid, &n));
        return std::make_pair(exact_count(n), s.get());
    };

    // ------------------------------------------------------ random insert --
    // Uniform random coordinates into an empty grid: sparse (1.3 inserts per new leaf in the
    // default run), the issue's dense case, 10^7 into [0,256)^3 (about 300 per leaf), and
    // 20,000 points over [-2^30, 2^30)^3 (a root entry each: 2^18 root regions per axis).
    // Every run is verified: the active count and the Bits of every active value.
    struct InsertCase {
        const char* name;
        size_t n;
        int lo, hi;
    };
    for (InsertCase ic : {InsertCase{"random_insert_accessor", n_insert, 0, 1023},
                          InsertCase{"random_insert_dense", 10000000, 0, 255},
                          InsertCase{"root_sparse_insert", kRootPoints, -(1 << 30), (1 << 30) - 1}}) {
        if (std::string(ic.name).find(g_only) == std::string::npos) continue;
        std::vector<oxvdb_coord> ins(ic.n);
        std::vector<float> insv(ic.n);
        std::uniform_int_distribution<int> d(ic.lo, ic.hi);
        std::uniform_real_distribution<float> dv(-1.f, 1.f);
        for (size_t i = 0; i < ic.n; ++i) {
            ins[i] = {d(rng), d(rng), d(rng)};
            insv[i] = dv(rng);
        }
        FloatGrid::Ptr g;
        oxvdb_grid_f32* xg = nullptr;
        double ovb = 0, oxb = 0;
        auto mk_a = [&]() {
            return Side{[&]() { g = FloatGrid::create(0.f); },
                        [&]() {
                            auto acc = g->getAccessor();
                            for (size_t i = 0; i < ic.n; ++i)
                                acc.setValue(Coord(ins[i].x, ins[i].y, ins[i].z), insv[i]);
                            return (double)g->activeVoxelCount();
                        },
                        [&]() {
                            ovb = (double)g->memUsage();
                            g.reset();
                        },
                        [&]() { return ov_bits_leaves(*g); }};
        };
        auto xsetup = [&]() { CK(oxvdb_grid_f32_new(0.f, &xg)); };
        auto xteardown = [&]() {
            uint64_t m;
            CK(oxvdb_grid_f32_mem_usage(xg, &m));
            oxb = (double)m;
            oxvdb_grid_f32_free(xg);
            xg = nullptr;
        };
        auto xcount = [&]() {
            uint64_t n;
            CK(oxvdb_grid_f32_active_voxel_count(xg, &n));
            return (double)n;
        };
        Side b{xsetup,
               [&]() {
                   oxvdb_accessor_f32* acc;
                   CK(oxvdb_accessor_f32_new(xg, &acc));
                   for (size_t i = 0; i < ic.n; ++i)
                       if (oxvdb_accessor_f32_set_inline(acc, ins[i], insv[i]))
                           ck(OXVDB_STATUS_PANIC, "set");
                   oxvdb_accessor_f32_free(acc);
                   return xcount();
               },
               xteardown, [&]() { return ox_bits_active(xg); }};
        Row r = compare(ic.name, "per_call", ic.n, mk_a(), b);
        r.ov_bytes = ovb;
        r.ox_bytes = oxb;
        if (r.check != "skipped") rows.push_back(r);
        Side bb{xsetup,
                [&]() {
                    oxvdb_accessor_f32* acc;
                    CK(oxvdb_accessor_f32_new(xg, &acc));
                    CK(oxvdb_accessor_f32_set_batch(acc, ins.data(), insv.data(), ic.n));
                    oxvdb_accessor_f32_free(acc);
                    return xcount();
                },
                xteardown, [&]() { return ox_bits_active(xg); }};
        r = compare(ic.name, "batched", ic.n, mk_a(), bb);
        r.ov_bytes = ovb;
        r.ox_bytes = oxb;
        if (r.check != "skipped") rows.push_back(r);
#ifdef OXBN_NATIVE
        Bn* nt = nullptr;
        Side bn{{}, [&]() { return oxbn_insert(ins.data(), insv.data(), ic.n, &nt); },
                [&]() {
                    oxb = (double)oxbn_mem_usage(nt);
                    oxbn_free(nt);
                    nt = nullptr;
                },
                [&]() {
                    return std::make_pair(exact_count(oxbn_active_voxel_count(nt)), oxbn_bits_active(nt));
                }};
        r = compare(ic.name, "native", ic.n, mk_a(), bn);
        r.ov_bytes = ovb;
        r.ox_bytes = oxb;
        if (r.check != "skipped") rows.push_back(r);
#endif
    }

    // ------------------------------------------- random set_off + prune --
    {
        std::vector<size_t> idx(n_active);
        for (size_t i = 0; i < n_active; ++i) idx[i] = i;
        std::shuffle(idx.begin(), idx.end(), rng);
        size_t m = std::min(n_setoff_cap, n_active / 2);
        std::vector<oxvdb_coord> off(m);
        for (size_t i = 0; i < m; ++i) off[i] = band.coords[idx[i]];
        FloatGrid::Ptr g;
        oxvdb_grid_f32* xg = nullptr;
        Side a{[&]() { g = ovg->deepCopy(); },
               [&]() {
                   auto acc = g->getAccessor();
                   for (auto& c : off) acc.setValueOff(Coord(c.x, c.y, c.z));
                   g->tree().prune();
                   return (double)g->activeVoxelCount();
               },
               [&]() { g.reset(); }};
        Side b{[&]() { CK(oxvdb_grid_f32_clone(oxg, &xg)); },
               [&]() {
                   oxvdb_accessor_f32* acc;
                   CK(oxvdb_accessor_f32_new(xg, &acc));
                   for (auto& c : off)
                       if (oxvdb_accessor_f32_set_off_inline(acc, c))
                           ck(OXVDB_STATUS_PANIC, "set_off");
                   oxvdb_accessor_f32_free(acc);
                   CK(oxvdb_grid_f32_prune(xg, 0.f));
                   uint64_t n;
                   CK(oxvdb_grid_f32_active_voxel_count(xg, &n));
                   return (double)n;
               },
               [&]() {
                   oxvdb_grid_f32_free(xg);
                   xg = nullptr;
               }};
        add(compare("set_off_then_prune", "per_call", m, a, b), true);
        Side bb{b.setup,
                [&]() {
                    oxvdb_accessor_f32* acc;
                    CK(oxvdb_accessor_f32_new(xg, &acc));
                    CK(oxvdb_accessor_f32_set_off_batch(acc, off.data(), off.size()));
                    oxvdb_accessor_f32_free(acc);
                    CK(oxvdb_grid_f32_prune(xg, 0.f));
                    uint64_t n;
                    CK(oxvdb_grid_f32_active_voxel_count(xg, &n));
                    return (double)n;
                },
                b.teardown};
        add(compare("set_off_then_prune", "batched", m, a, bb), true);
#ifdef OXBN_NATIVE
        Bn* nx = nullptr;
        Side bn{[&]() { nx = oxbn_clone(nb); },
                [&]() { return oxbn_set_off_prune(nx, off.data(), off.size()); },
                [&]() {
                    oxbn_free(nx);
                    nx = nullptr;
                }};
        add(compare("set_off_then_prune", "native", m, a, bn), true);
#endif
    }

    // ------------------------------------------------- value-on iteration --
    {
        Side a{{}, [&]() {
                   Bits s;
                   for (auto it = ovg->tree().cbeginValueOn(); it; ++it) s.add(*it);
                   return s.get();
               }, {}};
        Side b{{}, [&]() {
                   oxvdb_value_iter_f32* it;
                   CK(oxvdb_value_iter_f32_new(oxg, OXVDB_VALUE_FILTER_ON, &it));
                   Bits s;
                   oxvdb_value_item_f32 item;
                   bool found;
                   for (;;) {
                       if (oxvdb_value_iter_f32_next(it, &item, &found))
                           ck(OXVDB_STATUS_PANIC, "next");
                       if (!found) break;
                       s.add(item.value);
                   }
                   oxvdb_value_iter_f32_free(it);
                   return s.get();
               }, {}};
        add(compare("sum_active_value_iter", "per_call", n_active, a, b), true);
        const size_t cap = kBatch;
        std::vector<oxvdb_coord> cc(cap);
        std::vector<float> vv(cap);
        Side bb{{}, [&]() {
                    oxvdb_value_iter_f32* it;
                    CK(oxvdb_value_iter_f32_new(oxg, OXVDB_VALUE_FILTER_ON, &it));
                    Bits s;
                    size_t got;
                    do {
                        CK(oxvdb_value_iter_f32_next_chunk(it, cap, cc.data(), vv.data(), nullptr,
                                                           &got));
                        s.add(vv.data(), got);
                    } while (got == cap);
                    oxvdb_value_iter_f32_free(it);
                    return s.get();
                }, {}};
        add(compare("sum_active_value_iter", "batched", n_active, a, bb), true);
        NATIVE(add(compare("sum_active_value_iter", "native", n_active, a,
                           {{}, [&]() { return oxbn_sum_value_on(nb); }, {}}),
                   true);)
    }

    // --------------------------------------------------- leaf iteration --
    {
        Side a{{}, [&]() {
                   Bits s;
                   for (auto it = ovg->tree().cbeginLeaf(); it; ++it) {
                       const float* v = it->buffer().data();
                       const auto& mask = it->getValueMask();
                       for (int w = 0; w < 8; ++w) {
                           uint64_t bits = mask.template getWord<uint64_t>(w);
                           while (bits) {
                               s.add(v[w * 64 + ctz64(bits)]);
                               bits &= bits - 1;
                           }
                       }
                   }
                   return s.get();
               }, {}};
        Side b{{}, [&]() {
                   oxvdb_leaf_cursor_f32* cur;
                   CK(oxvdb_leaf_cursor_f32_new(oxg, &cur));
                   Bits s;
                   oxvdb_leaf_f32 leaf;
                   bool found;
                   for (;;) {
                       CK(oxvdb_leaf_cursor_f32_next(cur, &leaf, &found));
                       if (!found) break;
                       for (int w = 0; w < 8; ++w) {
                           uint64_t bits = leaf.value_mask[w];
                           while (bits) {
                               s.add(leaf.values[w * 64 + ctz64(bits)]);
                               bits &= bits - 1;
                           }
                       }
                   }
                   oxvdb_leaf_cursor_f32_free(cur);
                   return s.get();
               }, {}};
        add(compare("sum_active_leaf_iter", "batched", n_active, a, b), true);
        NATIVE(add(compare("sum_active_leaf_iter", "native", n_active, a,
                           {{}, [&]() { return oxbn_sum_leaves(nb); }, {}}),
                   true);)
    }

    // --------------------------------------------------------- stencils --
    // Every active voxel, leaves in order. OpenVDB: GradStencil / WenoStencil moveTo the
    // ValueOnCIter; oxvdb per_call: one accessor _get_stencil call per voxel; batched: leaf views
    // (stencil_sum) against the same leaf-local loop over OpenVDB's leaves
    // (ov_stencil_sum_leaves), exactly equal; native: the engine's Stencil
    // (src/math/stencil.rs). Rows where each side does its own float arithmetic agree to
    // kPerResultTol per voxel.
    init_k19();
    const double stencil_tol = kPerResultTol * (double)n_active;
    auto ov_grad = [&](auto f) {
        return Side{{}, [&, f]() {
                        openvdb::math::GradStencil<FloatGrid> st(*ovg);
                        double s = 0;
                        for (auto it = ovg->cbeginValueOn(); it; ++it) {
                            st.moveTo(it);
                            s += f(st);
                        }
                        return s;
                    }, {}};
    };
    {
        Side a = ov_grad([](auto& st) { return st.laplacian(); });
        auto f = [](const float* v) { return laplacian7(v); };
        add(compare("laplacian_7pt", "per_call", n_active, a,
                    {{}, [&]() { return stencil_sum<7>(oxg, k7, false, f); }, {}}, stencil_tol),
            true);
        add(compare("laplacian_7pt", "batched", n_active,
                    {{}, [&]() { return ov_stencil_sum_leaves<7>(*ovg, k7, f); }, {}},
                    {{}, [&]() { return stencil_sum<7>(oxg, k7, true, f); }, {}}),
            true);
        NATIVE(add(compare("laplacian_7pt", "native", n_active, a,
                           {{}, [&]() { return oxbn_laplacian(nb); }, {}}, stencil_tol),
                   true);)
    }
    {
        Side a = ov_grad([](auto& st) { return st.gradient().length(); });
        auto f = [](const float* v) { return grad_len7(v); };
        add(compare("gradient_cd_norm", "per_call", n_active, a,
                    {{}, [&]() { return stencil_sum<7>(oxg, k7, false, f); }, {}}, stencil_tol),
            true);
        add(compare("gradient_cd_norm", "batched", n_active,
                    {{}, [&]() { return ov_stencil_sum_leaves<7>(*ovg, k7, f); }, {}},
                    {{}, [&]() { return stencil_sum<7>(oxg, k7, true, f); }, {}}),
            true);
        NATIVE(add(compare("gradient_cd_norm", "native", n_active, a,
                           {{}, [&]() { return oxbn_grad_cd(nb); }, {}}, stencil_tol),
                   true);)
    }
    {
        Side a{{}, [&]() {
                   openvdb::math::WenoStencil<FloatGrid> st(*ovg);
                   double s = 0;
                   for (auto it = ovg->cbeginValueOn(); it; ++it) {
                       st.moveTo(it);
                       s += std::sqrt(st.normSqGrad());
                   }
                   return s;
               }, {}};
        auto f = [](const float* v) { return weno_len19(v); };
        add(compare("weno5_upwind_grad_norm", "per_call", n_active, a,
                    {{}, [&]() { return stencil_sum<19>(oxg, k19, false, f); }, {}}, stencil_tol),
            true);
        add(compare("weno5_upwind_grad_norm", "batched", n_active,
                    {{}, [&]() { return ov_stencil_sum_leaves<19>(*ovg, k19, f); }, {}},
                    {{}, [&]() { return stencil_sum<19>(oxg, k19, true, f); }, {}}),
            true);
        NATIVE(add(compare("weno5_upwind_grad_norm", "native", n_active, a,
                           {{}, [&]() { return oxbn_weno_norm(nb); }, {}}, stencil_tol),
                   true);)
    }


    // ------------------------------------------------------- large root tables --
    // Trees whose root table is large (OpenVDB's root is a std::map, oxvdb's a hash map):
    // kRootPoints points uniform over [-2^30, 2^30)^3 (a root child each, 2^18 root regions
    // per axis) and kRootTiles root-level tiles (a 4096^3 region each, one value), then
    // n_lookup lookups at random among them, with and without an accessor. And lookups
    // without an accessor on the level-set sphere of --tool-radius (a handful of root
    // entries): every active voxel in storage order, and a +-1 walk of n_walk steps.
    auto wanted = [](std::initializer_list<const char*> names) {
        for (const char* n : names)
            if (std::string(n).find(g_only) != std::string::npos) return true;
        return false;
    };
    // The six lookup rows of a workload: accessor and tree lookups, per_call, batched and
    // native, on grids that hold the same values.
    auto lookup_rows = [&](const std::string& name, const FloatGrid& ovr, oxvdb_grid_f32* oxr,
                           NATIVE(Bn* nr, ) const std::vector<oxvdb_coord>& q, bool accessor) {
        const std::string w = name + (accessor ? "_accessor" : "_no_accessor");
        if (w.find(g_only) == std::string::npos) return;
        if (accessor) {
            add(compare(w, "per_call", q.size(), {{}, ov_acc_lookup(ovr, q), {}},
                        {{}, ox_acc_lookup_pc(oxr, q), {}}),
                false);
            add(compare(w, "batched", q.size(), {{}, ov_acc_lookup(ovr, q), {}},
                        {{}, ox_acc_lookup_b(oxr, q), {}}),
                false);
            NATIVE(add(compare(w, "native", q.size(), {{}, ov_acc_lookup(ovr, q), {}},
                               {{}, [&, nr]() { return oxbn_lookup_accessor(nr, q.data(), q.size()); }, {}}),
                       false);)
        } else {
            add(compare(w, "per_call", q.size(), ov_tree_lookup(ovr, q), ox_tree_lookup_pc(oxr, q)),
                false);
            add(compare(w, "batched", q.size(), ov_tree_lookup(ovr, q), ox_tree_lookup_b(oxr, q)),
                false);
            NATIVE(add(compare(w, "native", q.size(), ov_tree_lookup(ovr, q),
                               {{}, [&, nr]() { return oxbn_lookup_tree(nr, q.data(), q.size()); }, {}}),
                       false);)
        }
    };
    std::uniform_int_distribution<int> anywhere(-(1 << 30), (1 << 30) - 1);
    if (wanted({"root_sparse_lookup_accessor", "root_sparse_lookup_no_accessor"})) {
        std::vector<oxvdb_coord> pts(kRootPoints);
        std::vector<float> pv(kRootPoints);
        for (size_t i = 0; i < kRootPoints; ++i) {
            pts[i] = {anywhere(rng), anywhere(rng), anywhere(rng)};
            pv[i] = 0.25f * (float)i - 1000.f;
        }
        FloatGrid::Ptr ovr = FloatGrid::create(0.f);
        {
            auto acc = ovr->getAccessor();
            for (size_t i = 0; i < kRootPoints; ++i)
                acc.setValue(Coord(pts[i].x, pts[i].y, pts[i].z), pv[i]);
        }
        oxvdb_grid_f32* oxr = nullptr;
        CK(oxvdb_grid_f32_new(0.f, &oxr));
        CK(oxvdb_grid_f32_set_batch(oxr, pts.data(), pv.data(), kRootPoints));
        NATIVE(Bn* nr = nullptr; oxbn_insert(pts.data(), pv.data(), kRootPoints, &nr);)
        std::uniform_int_distribution<size_t> pick(0, kRootPoints - 1);
        std::vector<oxvdb_coord> q(n_lookup);
        for (auto& c : q) c = pts[pick(rng)];
        for (bool accessor : {true, false})
            lookup_rows("root_sparse_lookup", *ovr, oxr, NATIVE(nr, ) q, accessor);
        oxvdb_grid_f32_free(oxr);
        NATIVE(oxbn_free(nr);)
    }
    if (wanted({"root_tile_fill", "root_tile_lookup_accessor", "root_tile_lookup_no_accessor"})) {
        std::vector<oxvdb_coord> tiles(kRootTiles);
        std::vector<float> tv(kRootTiles);
        for (size_t i = 0; i < kRootTiles; ++i) {
            tiles[i] = {anywhere(rng) & ~4095, anywhere(rng) & ~4095, anywhere(rng) & ~4095};
            tv[i] = 0.5f * (float)i + 1.f;
        }
        auto region = [&](size_t i) {
            const oxvdb_coord& o = tiles[i];
            return oxvdb_bbox{o, {o.x + 4095, o.y + 4095, o.z + 4095}};
        };
        auto ov_fill = [&](FloatGrid& g) {
            for (size_t i = 0; i < kRootTiles; ++i) {
                oxvdb_bbox b = region(i);
                g.tree().fill(openvdb::CoordBBox(Coord(b.min.x, b.min.y, b.min.z),
                                                 Coord(b.max.x, b.max.y, b.max.z)),
                              tv[i], true);
            }
            return exact_count(g.activeVoxelCount());
        };
        auto ox_fill = [&](oxvdb_grid_f32* g) {
            for (size_t i = 0; i < kRootTiles; ++i)
                if (oxvdb_grid_f32_fill(g, region(i), tv[i], true)) ck(OXVDB_STATUS_PANIC, "fill");
            uint64_t n;
            CK(oxvdb_grid_f32_active_voxel_count(g, &n));
            return exact_count(n);
        };
        {
            FloatGrid::Ptr g;
            oxvdb_grid_f32* xg = nullptr;
            Side a{[&]() { g = FloatGrid::create(0.f); }, [&]() { return ov_fill(*g); },
                   [&]() { g.reset(); }, [&]() { return ov_bits_active(*g); }};
            Side b{[&]() { CK(oxvdb_grid_f32_new(0.f, &xg)); }, [&]() { return ox_fill(xg); },
                   [&]() {
                       oxvdb_grid_f32_free(xg);
                       xg = nullptr;
                   },
                   [&]() { return ox_bits_active(xg); }};
            add(compare("root_tile_fill", "per_call", kRootTiles, a, b), false);
#ifdef OXBN_NATIVE
            Bn* nt = nullptr;
            Side bn{{}, [&]() { return oxbn_fill_root_tiles(tiles.data(), tv.data(), kRootTiles, &nt); },
                    [&]() {
                        oxbn_free(nt);
                        nt = nullptr;
                    },
                    [&]() {
                        return std::make_pair(exact_count(oxbn_active_voxel_count(nt)),
                                              oxbn_bits_active(nt));
                    }};
            add(compare("root_tile_fill", "native", kRootTiles, a, bn), false);
#endif
        }
        FloatGrid::Ptr ovr = FloatGrid::create(0.f);
        ov_fill(*ovr);
        oxvdb_grid_f32* oxr = nullptr;
        CK(oxvdb_grid_f32_new(0.f, &oxr));
        ox_fill(oxr);
        NATIVE(Bn* nr = nullptr; oxbn_fill_root_tiles(tiles.data(), tv.data(), kRootTiles, &nr);)
        std::uniform_int_distribution<size_t> pick(0, kRootTiles - 1);
        std::uniform_int_distribution<int> within(0, 4095);
        std::vector<oxvdb_coord> q(n_lookup);
        for (auto& c : q) {
            const oxvdb_coord& o = tiles[pick(rng)];
            c = {o.x + within(rng), o.y + within(rng), o.z + within(rng)};
        }
        for (bool accessor : {true, false})
            lookup_rows("root_tile_lookup", *ovr, oxr, NATIVE(nr, ) q, accessor);
        oxvdb_grid_f32_free(oxr);
        NATIVE(oxbn_free(nr);)
    }
    if (wanted({"root_sphere_storage_no_accessor", "root_sphere_walk_no_accessor"})) {
        const float tr = (float)tool_radius;
        FloatGrid::Ptr ovr =
            openvdb::tools::createLevelSetSphere<FloatGrid>(tr, openvdb::Vec3f(0.f), 1.f, 3.f);
        oxvdb_grid_f32* oxr = nullptr;
        CK(oxvdb_level_set_sphere_f32(tr, {0.f, 0.f, 0.f}, 1.f, 3.f, &oxr));
        NATIVE(Bn* nr = oxbn_level_set_sphere(pools[2], tr, 0.f, 0.f, 0.f, 1.f, 3.f);)
        std::vector<oxvdb_coord> q;
        for (auto it = ovr->cbeginValueOn(); it; ++it)
            q.push_back({it.getCoord().x(), it.getCoord().y(), it.getCoord().z()});
        lookup_rows("root_sphere_storage", *ovr, oxr, NATIVE(nr, ) q, false);
        const int wlo = -tool_radius - 3, whi = tool_radius + 3;
        std::uniform_int_distribution<int> axis(0, 2), sgn(0, 1);
        int p[3] = {tool_radius, 0, 0};
        q.resize(n_walk);
        for (auto& c : q) {
            int a = axis(rng);
            p[a] = std::min(whi, std::max(wlo, p[a] + (sgn(rng) ? 1 : -1)));
            c = {p[0], p[1], p[2]};
        }
        lookup_rows("root_sphere_walk", *ovr, oxr, NATIVE(nr, ) q, false);
        oxvdb_grid_f32_free(oxr);
        NATIVE(oxbn_free(nr);)
    }

    // ------------------------------------------------------------ files --
    // Write and read the sphere grid as a .vdb file: OpenVDB io::File vs oxvdb's src/io
    // (native). ns/op = per active voxel; the *_bytes columns hold the file sizes.
    bool have_blosc = openvdb::io::Archive::hasBloscCompression();
#ifdef OXBN_NATIVE
    {
        const char* td = std::getenv("TMPDIR");
        const std::string base = std::string(td && *td ? td : "/tmp") + "/bench_compare_" +
                                 std::to_string((long)getpid());
        const std::string ovp = base + "_openvdb.vdb", oxp = base + "_oxvdb.vdb";
        ovg->setName("sphere");
        struct Codec {
            const char* name;
            uint32_t openvdb_flags, oxbn_codec;
        };
        std::vector<Codec> codecs = {
            {"none", openvdb::io::COMPRESS_NONE, 0},
            {"zip", openvdb::io::COMPRESS_ZIP | openvdb::io::COMPRESS_ACTIVE_MASK, 1}};
        if (have_blosc)
            codecs.push_back(
                {"blosc", openvdb::io::COMPRESS_BLOSC | openvdb::io::COMPRESS_ACTIVE_MASK, 2});
        else
            std::fprintf(stderr, "  (this OpenVDB has no blosc: no blosc file rows)\n");
        auto fsize = [](const std::string& p) {
            std::ifstream f(p, std::ios::binary | std::ios::ate);
            return f ? (double)f.tellg() : -1.0;
        };
        // OpenVDB's io::File encodes and decodes on one thread; oxvdb's src/io does leaves
        // in parallel: rows at 1 thread on both sides, then oxvdb's at 2 (OpenVDB still 1).
        for (const Codec& k : codecs) {
            Side wa{{}, [&]() {
                        openvdb::io::File f(ovp);
                        f.setCompression(k.openvdb_flags);
                        f.write(openvdb::GridCPtrVec{ovg});
                        f.close();
                        return (double)ovg->activeVoxelCount();
                    }, {}};
            auto file_row = [&](const std::string& name, Side a, auto body) {
                for (int n : {1, 2}) {
                    Side b{{}, [&, n]() { return body(pools[n]); }, {}};
                    Row r = compare(name, "native", n_active, a, b);
                    r.ov_bytes = r.ov_file = fsize(ovp);
                    r.ox_bytes = r.ox_file = fsize(oxp);
                    r.threads = n;
                    r.ov_threads = 1;
                    if (r.check != "skipped") rows.push_back(r);
                }
            };
            file_row(std::string("file_write_") + k.name, wa, [&](const BnPool* p) {
                return oxbn_file_write(p, nb, oxp.c_str(), k.oxbn_codec);
            });
            Side ra{{}, [&]() {
                        openvdb::io::File f(ovp);
                        f.open(false);  // no delayed loading: every leaf buffer is read now
                        openvdb::GridBase::Ptr g = f.readGrid("sphere");
                        f.close();
                        return (double)g->activeVoxelCount();
                    }, {}};
            file_row(std::string("file_read_") + k.name, ra,
                     [&](const BnPool* p) { return oxbn_file_read(p, oxp.c_str()); });
            if (std::string("file_read_").append(k.name).find(g_only) == std::string::npos) continue;
            // The formats agree: OpenVDB reads oxvdb's file back to the same grid.
            openvdb::io::File f(oxp);
            f.open(false);
            FloatGrid::Ptr back = openvdb::gridPtrCast<FloatGrid>(f.readGrid("sphere"));
            f.close();
            double sb = 0, sa = 0;
            if (back)
                for (auto it = back->cbeginValueOn(); it; ++it) sb += *it;
            for (auto it = ovg->cbeginValueOn(); it; ++it) sa += *it;
            if (!back || back->activeVoxelCount() != ovg->activeVoxelCount() || sa != sb) {
                std::fprintf(stderr, "error: OpenVDB reads oxvdb's %s file differently\n",
                             k.name);
                g_mismatches++;
            }
        }
        std::remove(ovp.c_str());
        std::remove(oxp.c_str());
    }
#endif

    // ------------------------------------------------------ level-set tools --
    // The tools of issue 5 on level sets of radius --tool-radius (default 300), voxel
    // size 1, half width 3. native: at 1 and at 2 threads, OpenVDB's TBB limited by a
    // tbb::global_control(max_allowed_parallelism, n), the Rust engine run inside a rayon
    // pool of n threads (pool.install). per_call: the C API (liboxvdb's default rayon
    // pool) against OpenVDB at TBB's default concurrency. Inputs are prepared untimed;
    // each side's result is checked after the warm-up (active voxel count equal, a
    // checksum of the values within the row's tolerance). ns/op: per active voxel of the
    // input sphere.
    uint64_t tool_active = 0;  // active voxels of the tools' input sphere (0: no tool rows)
    {
        const std::vector<std::string> tool_names = {
            "ls_sphere_create", "ls_signed_flood_fill", "ls_csg_union", "ls_dilate_26nn_x1",
            "ls_dilate_26nn_x3", "ls_gradient", "ls_mean_curvature", "ls_normalize",
            "ls_track", "ls_measure",
            "ls_mean", "ls_gaussian", "ls_median", "ls_offset", "ls_advect",
            "conv_copy_to_dense", "conv_to_fog", "conv_resample"};
        bool any_tool = false;
        for (auto& n : tool_names) any_tool |= n.find(g_only) != std::string::npos;
        const bool any_measure = std::string("ls_measure").find(g_only) != std::string::npos;
        if (any_tool) {
            using namespace openvdb::tools;
            const float tr = (float)tool_radius, hw = 3.f;
            // The second sphere of the CSG union: same radius, centre off by half a radius
            // and more, so that the bands cross and overlap partly.
            const openvdb::Vec3f cb(0.5f * tr, tr / 3.f, tr / 6.f);
            std::fprintf(stderr, "level-set tools: spheres R=%d ...\n", tool_radius);
            FloatGrid::Ptr ls = createLevelSetSphere<FloatGrid>(tr, openvdb::Vec3f(0.f), 1.f, hw);
            FloatGrid::Ptr ls_b = createLevelSetSphere<FloatGrid>(tr, cb, 1.f, hw);
            // The band before flood filling: the active voxels only, all else +background.
            FloatGrid::Ptr ls_u = FloatGrid::create(ls->background());
            std::vector<oxvdb_coord> uc;
            std::vector<float> uv;
            {
                auto acc = ls_u->getAccessor();
                for (auto it = ls->cbeginValueOn(); it; ++it) {
                    acc.setValue(it.getCoord(), *it);
                    uc.push_back({it.getCoord().x(), it.getCoord().y(), it.getCoord().z()});
                    uv.push_back(*it);
                }
            }
            const double nops = (double)ls->activeVoxelCount();
            tool_active = ls->activeVoxelCount();
            auto ov_sum_active = [](const FloatGrid& g) {
                double s = 0;
                for (auto it = g.cbeginValueOn(); it; ++it)
                    s += (double)*it * (double)it.getVoxelCount();
                return s;
            };
            auto ov_neg_count = [](const FloatGrid& g) {
                double s = 0;
                for (auto it = g.cbeginValueAll(); it; ++it)
                    if (*it < 0.f) s += (double)it.getVoxelCount();
                return s;
            };
            auto ov_count = [](const openvdb::GridBase& g) { return (double)g.activeVoxelCount(); };
            auto push = [&](Row r, int threads) {
                r.threads = threads;
                if (r.check != "skipped") rows.push_back(r);
            };
            // OpenVDB's sides (the same at every thread count: TBB is limited around them).
            FloatGrid::Ptr g, g2;
            openvdb::Vec3SGrid::Ptr gv;
            // Tools that copy or compute values exactly are checked with Bits; the operators,
            // whose float expressions may round differently, to kPerResultTol per voxel.
            auto ov_verify = [&]() { return ov_bits_active(*g); };
            auto ov_verify_sum = [&]() { return std::make_pair(ov_count(*g), ov_sum_active(*g)); };
            auto ov_verify_neg = [&]() { return std::make_pair(ov_count(*g), ov_neg_count(*g)); };
            auto ov_verify_grad = [&]() {
                double s = 0;
                for (auto it = gv->cbeginValueOn(); it; ++it)
                    s += (double)(*it).length() * (double)it.getVoxelCount();
                return std::make_pair(ov_count(*gv), s);
            };
            auto ov_reset = [&]() {
                g.reset();
                g2.reset();
                gv.reset();
            };
            Side ov_sphere{{}, [&]() {
                               g = createLevelSetSphere<FloatGrid>(tr, openvdb::Vec3f(0.f), 1.f, hw);
                               return 0.0;
                           }, ov_reset, ov_verify};
            Side ov_flood{[&]() { g = ls_u->deepCopy(); },
                          [&]() {
                              signedFloodFill(g->tree());
                              return 0.0;
                          },
                          ov_reset, ov_verify_neg};
            Side ov_csg{[&]() {
                            g = ls->deepCopy();
                            g2 = ls_b->deepCopy();
                        },
                        [&]() {
                            csgUnion(*g, *g2);
                            return 0.0;
                        },
                        ov_reset, ov_verify};
            auto ov_dilate = [&](int k) {
                return Side{[&]() { g = ls->deepCopy(); },
                            [&, k]() {
                                dilateActiveValues(g->tree(), k, NN_FACE_EDGE_VERTEX, IGNORE_TILES);
                                return 0.0;
                            },
                            ov_reset, ov_verify};
            };
            Side ov_grad{{}, [&]() {
                             gv = openvdb::tools::gradient(*ls);
                             return 0.0;
                         },
                         ov_reset, ov_verify_grad};
            Side ov_curv{{}, [&]() {
                             g = meanCurvature(*ls);
                             return 0.0;
                         }, ov_reset, ov_verify_sum};
            // The level-set tracker in its default state (HJWENO5, TVD-RK1, 3 steps):
            // renormalization alone, and one tracking step (dilate, renormalize, trim).
            Side ov_norm{[&]() { g = ls->deepCopy(); },
                         [&]() {
                             LevelSetTracker<FloatGrid>(*g).normalize();
                             return 0.0;
                         },
                         ov_reset, ov_verify_sum};
            Side ov_track{[&]() { g = ls->deepCopy(); },
                          [&]() {
                              LevelSetTracker<FloatGrid>(*g).track();
                              return 0.0;
                          },
                          ov_reset, ov_verify_sum};
            // ls_measure: area and volume of one LevelSetMeasure (its first pass; the
            // curvatures are a second), checksum area + volume.
            Side ov_measure{{}, [&]() {
                                openvdb::tools::LevelSetMeasure<FloatGrid> m(*ls);
                                return m.area(true) + m.volume(true);
                            }, {}, {}};
            // The same tools compiled here (openvdb_local.cpp), on the same inputs.
            const openvdb::Vec3f c0(0.f);
            Side ovl_sphere{{}, [&]() {
                                ovl_level_set_sphere(&g, tr, &c0, 1.f, hw);
                                return 0.0;
                            }, ov_reset, ov_verify};
            Side ovl_flood{ov_flood.setup,
                           [&]() {
                               ovl_signed_flood_fill(&g->tree());
                               return 0.0;
                           },
                           ov_reset, ov_verify_neg};
            Side ovl_csg{ov_csg.setup,
                         [&]() {
                             ovl_csg_union(g.get(), g2.get());
                             return 0.0;
                         },
                         ov_reset, ov_verify};
            auto ovl_dilate_side = [&](int k) {
                return Side{[&]() { g = ls->deepCopy(); },
                            [&, k]() {
                                ovl_dilate(&g->tree(), k);
                                return 0.0;
                            },
                            ov_reset, ov_verify};
            };
            Side ovl_grad{{}, [&]() {
                              ovl_gradient(&gv, ls.get());
                              return 0.0;
                          }, ov_reset, ov_verify_grad};
            Side ovl_curv{{}, [&]() {
                              ovl_mean_curvature(&g, ls.get());
                              return 0.0;
                          }, ov_reset, ov_verify_sum};
            Side ovl_norm{ov_norm.setup,
                          [&]() {
                              ovl_level_set_normalize(g.get());
                              return 0.0;
                          },
                          ov_reset, ov_verify_sum};
            Side ovl_track{ov_track.setup,
                           [&]() {
                               ovl_level_set_track(g.get());
                               return 0.0;
                           },
                           ov_reset, ov_verify_sum};
            Side ovl_measure{{}, [&]() { return ovl_level_set_measure(ls.get()); }, {}, {}};
            // LevelSetFilter in its tracker's default state: mean, Gaussian and median of
            // width 1, and offset by 2 voxels (OpenVDB's sign: the sphere shrinks), each
            // with its tracking (`ovl`: the same compiled here).
            struct LsFilter {
                const char* row;
                int op;
            };
            const LsFilter ls_filters[] = {
                {"ls_mean", 0}, {"ls_gaussian", 1}, {"ls_median", 2}, {"ls_offset", 3}};
            const float ls_offset_by = 2.f;
            auto ov_filter = [&](int op) {
                return Side{[&]() { g = ls->deepCopy(); },
                            [&, op]() {
                                LevelSetFilter<FloatGrid> f(*g);
                                if (op == 0) f.mean(1);
                                else if (op == 1) f.gaussian(1);
                                else if (op == 2) f.median(1);
                                else f.offset(ls_offset_by);
                                return 0.0;
                            },
                            ov_reset, ov_verify_sum};
            };
            auto ovl_filter = [&](int op) {
                return Side{[&]() { g = ls->deepCopy(); },
                            [&, op]() {
                                ovl_level_set_filter(g.get(), op, 1, ls_offset_by);
                                return 0.0;
                            },
                            ov_reset, ov_verify_sum};
            };
            // ls_advect: one advection sub-step (sampling the field, two TVD-RK2 stages, one
            // track) of OpenVDB's Enright test sphere, radius 0.15 at (0.35, 0.35, 0.35)
            // resolved by --tool-radius voxels, in the Enright field, in OpenVDB's default
            // state (HJWENO5, TVD-RK2, the tracker's defaults). The body returns the
            // sub-step count (1 on each side).
            const bool any_advect = std::string("ls_advect").find(g_only) != std::string::npos;
            const float tr_e = any_advect ? tr : 8.f;  // a token sphere when not timed
            FloatGrid::Ptr ls_e =
                createLevelSetSphere<FloatGrid>(0.15f, openvdb::Vec3f(0.35f), 0.15f / tr_e, hw);
            const double ops_e = kPerResultTol * (double)ls_e->activeVoxelCount();
            Side ov_advect{[&]() { g = ls_e->deepCopy(); },
                           [&]() {
                               LevelSetAdvection<FloatGrid> a(*g, EnrightField<float>());
                               return (double)a.advect(0.f, kAdvectTime);
                           },
                           ov_reset, ov_verify_sum};
            Side ovl_advect{ov_advect.setup,
                            [&]() {
                                return (double)ovl_level_set_advect_enright(g.get(), 0.f,
                                                                            kAdvectTime);
                            },
                            ov_reset, ov_verify_sum};
            // Tolerances: creation, flood fill, dilation and the union copy or compute
            // values exactly as OpenVDB does (exact Bits checksums); the operators are the
            // same float stencils, whose expressions may round differently.
            const double exact = 0.0, ops = kPerResultTol * nops;
            // The measures: OpenVDB's arithmetic in the same order on both sides (the same
            // bits against libopenvdb.so), but the copy compiled here may fuse a*b+c
            // (-march=native): 1e-6 of the result, the issue's tolerance.
            const double measure_tol = any_measure ? 1e-6 * std::fabs(ov_measure.body()) : 0.0;

#ifdef OXBN_NATIVE
            Bn* xs = oxbn_level_set_sphere(pools[2], tr, 0.f, 0.f, 0.f, 1.f, hw);
            Bn* xs_b = oxbn_level_set_sphere(pools[2], tr, cb.x(), cb.y(), cb.z(), 1.f, hw);
            Bn* xs_u = xs ? oxbn_unfilled(xs) : nullptr;
            if (!xs || !xs_b || oxbn_active_voxel_count(xs) != ls->activeVoxelCount() ||
                oxbn_active_voxel_count(xs_b) != ls_b->activeVoxelCount() ||
                oxbn_bits_active(xs) != ov_bits_active(*ls).second) {
                std::fprintf(stderr, "error: the native level-set spheres differ from OpenVDB's\n");
                return 3;
            }
            Bn *x = nullptr, *x2 = nullptr;
            BnVec* xv = nullptr;
            auto nx_verify = [&]() {
                return std::make_pair(exact_count(oxbn_active_voxel_count(x)), oxbn_bits_active(x));
            };
            auto nx_verify_sum = [&]() {
                return std::make_pair((double)oxbn_active_voxel_count(x), oxbn_sum_active(x));
            };
            auto nx_reset = [&]() {
                oxbn_free(x);
                oxbn_free(x2);
                oxbn_vec_free(xv);
                x = x2 = nullptr;
                xv = nullptr;
            };
            // One row per thread count, OpenVDB limited to the same count.
            auto native_rows = [&](const std::string& name, Side a, Side l,
                                   std::function<Side(const BnPool*)> b, double tol) {
                if (name.find(g_only) == std::string::npos) return;
                for (int n : {1, 2}) {
                    tbb::global_control gc(tbb::global_control::max_allowed_parallelism, n);
                    g_settle = true;
                    g_threads_label = n;
                    push(compare(name, "native", nops, a, b(pools[n]), tol, 0, &l), n);
                    g_settle = false;
                    g_threads_label = 0;
                }
            };
            native_rows("ls_sphere_create", ov_sphere, ovl_sphere, [&](const BnPool* p) {
                return Side{{}, [&, p]() {
                                x = oxbn_level_set_sphere(p, tr, 0.f, 0.f, 0.f, 1.f, hw);
                                return 0.0;
                            }, nx_reset, nx_verify};
            }, exact);
            native_rows("ls_signed_flood_fill", ov_flood, ovl_flood, [&](const BnPool* p) {
                return Side{[&]() { x = oxbn_clone(xs_u); },
                            [&, p]() {
                                oxbn_signed_flood_fill(p, x);
                                return 0.0;
                            },
                            nx_reset, [&]() {
                                return std::make_pair((double)oxbn_active_voxel_count(x),
                                                      oxbn_negative_count(x));
                            }};
            }, 0.0);
            native_rows("ls_csg_union", ov_csg, ovl_csg, [&](const BnPool* p) {
                return Side{[&]() {
                                x = oxbn_clone(xs);
                                x2 = oxbn_clone(xs_b);
                            },
                            [&, p]() {
                                double r = oxbn_csg_union(p, x, x2);  // frees x2
                                x2 = nullptr;
                                return r;
                            },
                            nx_reset, nx_verify};
            }, exact);
            for (int k : {1, 3})
                native_rows("ls_dilate_26nn_x" + std::to_string(k), ov_dilate(k),
                            ovl_dilate_side(k), [&, k](const BnPool* p) {
                                return Side{[&]() { x = oxbn_clone(xs); },
                                            [&, p, k]() {
                                                oxbn_dilate(p, x, (uint32_t)k);
                                                return 0.0;
                                            },
                                            nx_reset, nx_verify};
                            }, exact);
            native_rows("ls_gradient", ov_grad, ovl_grad, [&](const BnPool* p) {
                return Side{{}, [&, p]() {
                                xv = oxbn_gradient(p, xs);
                                return 0.0;
                            },
                            nx_reset, [&]() {
                                return std::make_pair((double)oxbn_vec_active_voxel_count(xv),
                                                      oxbn_vec_sum_length(xv));
                            }};
            }, ops);
            native_rows("ls_mean_curvature", ov_curv, ovl_curv, [&](const BnPool* p) {
                return Side{{}, [&, p]() {
                                x = oxbn_mean_curvature(p, xs);
                                return 0.0;
                            }, nx_reset, nx_verify_sum};
            }, ops);
            native_rows("ls_normalize", ov_norm, ovl_norm, [&](const BnPool* p) {
                return Side{[&]() { x = oxbn_clone(xs); },
                            [&, p]() {
                                oxbn_level_set_normalize(p, x);
                                return 0.0;
                            },
                            nx_reset, nx_verify_sum};
            }, ops);
            native_rows("ls_track", ov_track, ovl_track, [&](const BnPool* p) {
                return Side{[&]() { x = oxbn_clone(xs); },
                            [&, p]() {
                                oxbn_level_set_track(p, x);
                                return 0.0;
                            },
                            nx_reset, nx_verify_sum};
            }, ops);
            native_rows("ls_measure", ov_measure, ovl_measure, [&](const BnPool* p) {
                return Side{{}, [&, p]() { return oxbn_ls_measure(p, xs); }, {}, {}};
            }, measure_tol);
            for (const LsFilter& lf : ls_filters)
                native_rows(lf.row, ov_filter(lf.op), ovl_filter(lf.op), [&, lf](const BnPool* p) {
                    return Side{[&]() { x = oxbn_clone(xs); },
                                [&, p, lf]() {
                                    oxbn_level_set_filter(p, x, lf.op, 1, ls_offset_by);
                                    return 0.0;
                                },
                                nx_reset, nx_verify_sum};
                }, ops);
            Bn* xs_e = oxbn_level_set_sphere(pools[2], 0.15f, 0.35f, 0.35f, 0.35f, 0.15f / tr_e, hw);
            if (!xs_e || oxbn_active_voxel_count(xs_e) != ls_e->activeVoxelCount()) {
                std::fprintf(stderr, "error: the native Enright sphere differs from OpenVDB's\n");
                return 3;
            }
            native_rows("ls_advect", ov_advect, ovl_advect, [&](const BnPool* p) {
                return Side{[&]() { x = oxbn_clone(xs_e); },
                            [&, p]() { return oxbn_level_set_advect_enright(p, x, kAdvectTime); },
                            nx_reset, nx_verify_sum};
            }, ops_e);
            oxbn_free(xs_e);
            // Conversions (issue 17, item 6). conv_copy_to_dense: the 256^3 box from
            // (-128, -128, 172) of the sphere, x-major (OpenVDB's LayoutZYX), across the
            // band and the interior tiles; checksum: the exact Bits of the array.
            // conv_to_fog: sdfToFogVolume in place (default cutoff). conv_resample:
            // doResampleToMatch with the box sampler of the radius-100 sphere to half the
            // voxel size, the same algorithm on both sides (resampleToMatch would rebuild
            // a level set through a mesh, which oxvdb does not do).
            {
                const openvdb::CoordBBox dbox(openvdb::Coord(-128, -128, 172),
                                              openvdb::Coord(127, 127, 427));
                const size_t dn = dbox.volume();
                std::vector<float> dov(dn), dox(dn);
                auto dense_bits = [dn](const std::vector<float>& d) {
                    uint64_t s = 0;
                    for (float v : d) {
                        uint32_t b;
                        std::memcpy(&b, &v, 4);
                        s += b;
                    }
                    return std::make_pair((double)dn, (double)(s & ((1ull << 52) - 1)));
                };
                Side ov_dense{[&]() { std::fill(dov.begin(), dov.end(), 0.f); },
                              [&]() {
                                  openvdb::tools::Dense<float, openvdb::tools::LayoutZYX> d(dbox, dov.data());
                                  copyToDense(*ls, d);
                                  return 0.0;
                              },
                              {}, [&]() { return dense_bits(dov); }};
                Side ovl_dense{ov_dense.setup,
                               [&]() {
                                   ovl_copy_to_dense(ls.get(), &dbox, dov.data());
                                   return 0.0;
                               },
                               {}, [&]() { return dense_bits(dov); }};
                native_rows("conv_copy_to_dense", ov_dense, ovl_dense, [&](const BnPool* p) {
                    return Side{[&]() { std::fill(dox.begin(), dox.end(), 0.f); },
                                [&, p]() {
                                    const int32_t lo[3] = {-128, -128, 172}, hi[3] = {127, 127, 427};
                                    return oxbn_copy_to_dense(p, xs, &lo, &hi, dox.data(), dn) ? 0.0 : -1.0;
                                },
                                {}, [&]() { return dense_bits(dox); }};
                }, exact);
                Side ov_fog{[&]() { g = ls->deepCopy(); },
                            [&]() {
                                sdfToFogVolume(*g);
                                return 0.0;
                            },
                            ov_reset, ov_verify};
                Side ovl_fog{ov_fog.setup,
                             [&]() {
                                 ovl_sdf_to_fog(g.get());
                                 return 0.0;
                             },
                             ov_reset, ov_verify};
                native_rows("conv_to_fog", ov_fog, ovl_fog, [&](const BnPool* p) {
                    return Side{[&]() { x = oxbn_clone(xs); },
                                [&, p]() {
                                    oxbn_sdf_to_fog(p, x);
                                    return 0.0;
                                },
                                nx_reset, nx_verify};
                }, exact);
                if (std::string("conv_resample").find(g_only) != std::string::npos) {
                    FloatGrid::Ptr ls100 = createLevelSetSphere<FloatGrid>(100.f, openvdb::Vec3f(0.f), 1.f, hw);
                    Bn* xs100 = oxbn_level_set_sphere(pools[2], 100.f, 0.f, 0.f, 0.f, 1.f, hw);
                    auto half = [&]() {
                        g = FloatGrid::create(ls100->background());
                        g->setTransform(openvdb::math::Transform::createLinearTransform(0.5));
                    };
                    Side ov_res{half,
                                [&]() {
                                    openvdb::util::NullInterrupter interrupt;
                                    doResampleToMatch<BoxSampler>(*ls100, *g, interrupt);
                                    return 0.0;
                                },
                                ov_reset, ov_verify};
                    Side ovl_res{half,
                                 [&]() {
                                     ovl_resample_box(ls100.get(), g.get());
                                     return 0.0;
                                 },
                                 ov_reset, ov_verify};
                    native_rows("conv_resample", ov_res, ovl_res, [&](const BnPool* p) {
                        return Side{{}, [&, p]() {
                                        x = oxbn_resample_box(p, xs100, 0.5);
                                        return x ? 0.0 : -1.0;
                                    }, nx_reset, nx_verify};
                    }, exact);
                    oxbn_free(xs100);
                }
            }
            oxbn_free(xs);
            oxbn_free(xs_b);
            oxbn_free(xs_u);
            const int lib_threads = (int)oxbn_threads();
#else
            const int lib_threads = (int)std::thread::hardware_concurrency();
#endif

            // per_call: one C API call per tool run, liboxvdb's default threads (its
            // rayon pool: one thread per CPU) against TBB's default.
            oxvdb_grid_f32 *cs = nullptr, *cs_b = nullptr, *cs_u = nullptr, *c = nullptr;
            oxvdb_grid_vec3f* cv = nullptr;
            CK(oxvdb_level_set_sphere_f32(tr, {0.f, 0.f, 0.f}, 1.f, hw, &cs));
            CK(oxvdb_level_set_sphere_f32(tr, {cb.x(), cb.y(), cb.z()}, 1.f, hw, &cs_b));
            oxvdb_grid_f32* cs_e = nullptr;
            CK(oxvdb_level_set_sphere_f32(0.15f, {0.35f, 0.35f, 0.35f}, 0.15f / tr_e, hw, &cs_e));
            CK(oxvdb_grid_f32_new(ls->background(), &cs_u));
            CK(oxvdb_grid_f32_set_batch(cs_u, uc.data(), uv.data(), uc.size()));
            uc = {};
            uv = {};
            // (active count, sum of active values) or the negative-value count of `c`.
            auto cx_sums = [&](oxvdb_grid_f32* grid, bool negatives) {
                oxvdb_value_iter_f32* it;
                CK(oxvdb_value_iter_f32_new(
                    grid, negatives ? OXVDB_VALUE_FILTER_ALL : OXVDB_VALUE_FILTER_ON, &it));
                const size_t cap = 4096;
                std::vector<oxvdb_coord> cc(cap);
                std::vector<float> vv(cap);
                std::vector<uint32_t> dd(cap);
                double s = 0;
                size_t got;
                do {
                    CK(oxvdb_value_iter_f32_next_chunk(it, cap, cc.data(), vv.data(), dd.data(), &got));
                    for (size_t i = 0; i < got; ++i) {
                        const double vox = (double)dd[i] * dd[i] * dd[i];
                        if (negatives) s += vv[i] < 0.f ? vox : 0.0;
                        else s += vv[i] * vox;
                    }
                } while (got == cap);
                oxvdb_value_iter_f32_free(it);
                uint64_t n;
                CK(oxvdb_grid_f32_active_voxel_count(grid, &n));
                return std::make_pair((double)n, s);
            };
            auto cx_verify = [&]() { return ox_bits_active(c); };
            auto cx_verify_sum = [&]() { return cx_sums(c, false); };
            auto cx_reset = [&]() {
                oxvdb_grid_f32_free(c);
                oxvdb_grid_vec3f_free(cv);
                c = nullptr;
                cv = nullptr;
            };
            auto pc = [&](const std::string& name, Side a, Side l, Side b, double tol) {
                g_threads_label = lib_threads;
                push(compare(name, "per_call", nops, a, b, tol, 0, &l), lib_threads);
                g_threads_label = 0;
            };
            g_settle = true;
            pc("ls_sphere_create", ov_sphere, ovl_sphere,
               {{}, [&]() {
                    CK(oxvdb_level_set_sphere_f32(tr, {0.f, 0.f, 0.f}, 1.f, hw, &c));
                    return 0.0;
                }, cx_reset, cx_verify}, exact);
            pc("ls_signed_flood_fill", ov_flood, ovl_flood,
               {[&]() { CK(oxvdb_grid_f32_clone(cs_u, &c)); },
                [&]() {
                    CK(oxvdb_grid_f32_signed_flood_fill(c));
                    return 0.0;
                },
                cx_reset, [&]() {
                    auto r = cx_sums(c, true);
                    return r;
                }}, 0.0);
            oxvdb_grid_f32* c_b = nullptr;
            pc("ls_csg_union", ov_csg, ovl_csg,
               {[&]() {
                    CK(oxvdb_grid_f32_clone(cs, &c));
                    CK(oxvdb_grid_f32_clone(cs_b, &c_b));
                },
                [&]() {
                    CK(oxvdb_grid_f32_csg_move(c, c_b, OXVDB_CSG_UNION));
                    return 0.0;
                },
                [&]() {
                    cx_reset();
                    oxvdb_grid_f32_free(c_b);
                    c_b = nullptr;
                }, cx_verify}, exact);
            for (int k : {1, 3})
                pc("ls_dilate_26nn_x" + std::to_string(k), ov_dilate(k), ovl_dilate_side(k),
                   {[&]() { CK(oxvdb_grid_f32_clone(cs, &c)); },
                    [&, k]() {
                        CK(oxvdb_grid_f32_dilate(c, k, OXVDB_NEIGHBORS_FACE_EDGE_VERTEX,
                                                 OXVDB_TILE_POLICY_IGNORE));
                        return 0.0;
                    },
                    cx_reset, cx_verify}, exact);
            pc("ls_gradient", ov_grad, ovl_grad,
               {{}, [&]() {
                    CK(oxvdb_grid_f32_gradient(cs, &cv));
                    return 0.0;
                },
                cx_reset, [&]() {
                    oxvdb_value_iter_vec3f* it;
                    CK(oxvdb_value_iter_vec3f_new(cv, OXVDB_VALUE_FILTER_ON, &it));
                    const size_t cap = 4096;
                    std::vector<oxvdb_coord> cc(cap);
                    std::vector<oxvdb_vec3f> vv(cap);
                    std::vector<uint32_t> dd(cap);
                    double s = 0;
                    size_t got;
                    do {
                        CK(oxvdb_value_iter_vec3f_next_chunk(it, cap, cc.data(), vv.data(), dd.data(), &got));
                        for (size_t i = 0; i < got; ++i)
                            s += (double)openvdb::Vec3s(vv[i].x, vv[i].y, vv[i].z).length() *
                                 ((double)dd[i] * dd[i] * dd[i]);
                    } while (got == cap);
                    oxvdb_value_iter_vec3f_free(it);
                    uint64_t n;
                    CK(oxvdb_grid_vec3f_active_voxel_count(cv, &n));
                    return std::make_pair((double)n, s);
                }}, ops);
            pc("ls_mean_curvature", ov_curv, ovl_curv,
               {{}, [&]() {
                    CK(oxvdb_grid_f32_mean_curvature(cs, &c));
                    return 0.0;
                }, cx_reset, cx_verify_sum}, ops);
            pc("ls_normalize", ov_norm, ovl_norm,
               {[&]() { CK(oxvdb_grid_f32_clone(cs, &c)); },
                [&]() {
                    CK(oxvdb_grid_f32_level_set_normalize(c, nullptr));
                    return 0.0;
                },
                cx_reset, cx_verify_sum}, ops);
            pc("ls_track", ov_track, ovl_track,
               {[&]() { CK(oxvdb_grid_f32_clone(cs, &c)); },
                [&]() {
                    CK(oxvdb_grid_f32_level_set_track(c, nullptr));
                    return 0.0;
                },
                cx_reset, cx_verify_sum}, ops);
            pc("ls_measure", ov_measure, ovl_measure,
               {{}, [&]() {
                    double area = 0, volume = 0;
                    CK(oxvdb_grid_f32_level_set_area_volume(cs, true, &area, &volume));
                    return area + volume;
                }, {}, {}}, measure_tol);
            for (const LsFilter& lf : ls_filters)
                pc(lf.row, ov_filter(lf.op), ovl_filter(lf.op),
                   {[&]() { CK(oxvdb_grid_f32_clone(cs, &c)); },
                    [&, lf]() {
                        if (lf.op == 0) CK(oxvdb_grid_f32_level_set_mean(c, nullptr, 1));
                        else if (lf.op == 1) CK(oxvdb_grid_f32_level_set_gaussian(c, nullptr, 1));
                        else if (lf.op == 2) CK(oxvdb_grid_f32_level_set_median(c, nullptr, 1));
                        else CK(oxvdb_grid_f32_level_set_offset(c, nullptr, ls_offset_by));
                        return 0.0;
                    },
                    cx_reset, cx_verify_sum}, ops);
            pc("ls_advect", ov_advect, ovl_advect,
               {[&]() { CK(oxvdb_grid_f32_clone(cs_e, &c)); },
                [&]() {
                    size_t steps = 0;
                    CK(oxvdb_grid_f32_level_set_advect_enright(c, nullptr, 0.0, kAdvectTime, &steps));
                    return (double)steps;
                },
                cx_reset, cx_verify_sum}, ops_e);
            g_settle = false;
            oxvdb_grid_f32_free(cs);
            oxvdb_grid_f32_free(cs_b);
            oxvdb_grid_f32_free(cs_u);
            oxvdb_grid_f32_free(cs_e);
        }
    }

    // ---------------------------------------------------------- fog_to_sdf --
    // Issue 17's fast sweeping: tools::fogToSdf(fog, 0.5, 1 iteration of 8 sweeps) of the
    // fog volume of a sphere of radius 100 (tools::sdfToFogVolume of the level-set sphere
    // of voxel size 1, half width 3, its interior tiles voxelized so that both sides get
    // the same voxels: the native copy is made voxel by voxel). native: at 1 and 2
    // threads, OpenVDB's TBB limited around it, the engine in a rayon pool of as many;
    // the library's copy and the copy compiled here (openvdb_local.cpp). Checked after
    // every run: active voxel count exactly, the sum of the active values (tolerance
    // below). ns/op: per active voxel of the fog.
    if (wanted({"fog_to_sdf"})) {
        using namespace openvdb::tools;
        const float fr = 100.f;
        std::fprintf(stderr, "fog_to_sdf: fog of a sphere R=%g ...\n", fr);
        FloatGrid::Ptr fog = createLevelSetSphere<FloatGrid>(fr, openvdb::Vec3f(0.f), 1.f, 3.f);
        sdfToFogVolume(*fog);
        fog->tree().voxelizeActiveTiles();
        const double nops = (double)fog->activeVoxelCount();
        auto push = [&](Row r, int threads) {
            r.threads = threads;
            if (r.check != "skipped") rows.push_back(r);
        };
        auto sum_active = [](const FloatGrid& g) {
            double s = 0;
            for (auto it = g.cbeginValueOn(); it; ++it) s += (double)*it * (double)it.getVoxelCount();
            return s;
        };
        FloatGrid::Ptr g;
        auto ov_reset = [&]() { g.reset(); };
        auto ov_verify = [&]() { return std::make_pair((double)g->activeVoxelCount(), sum_active(*g)); };
        Side ov{{}, [&]() {
                    g = fogToSdf(*fog, 0.5f, 1);
                    return 0.0;
                }, ov_reset, ov_verify};
        Side ovl{{}, [&]() {
                     ovl_fog_to_sdf(&g, fog.get(), 0.5f);
                     return 0.0;
                 }, ov_reset, ov_verify};
        // The library's copy and oxvdb agree to kPerResultTol per voxel; the copy compiled
        // here may fuse a*b+c (-march=native) in the Godunov solve, which moves distances
        // of up to 100 voxels by a float ulp or two (7.6e-6 each): 1e-6 of the sum, as
        // for ls_measure.
        const double tol = std::max(kPerResultTol * nops, 1e-6 * std::fabs(sum_active(*fogToSdf(*fog, 0.5f, 1))));
#ifdef OXBN_NATIVE
        std::vector<oxvdb_coord> pts;
        std::vector<float> vals;
        for (auto it = fog->cbeginValueOn(); it; ++it) {
            pts.push_back({it.getCoord().x(), it.getCoord().y(), it.getCoord().z()});
            vals.push_back(*it);
        }
        Bn* xf = nullptr;
        oxbn_insert(pts.data(), vals.data(), pts.size(), &xf);
        if (!xf || oxbn_active_voxel_count(xf) != fog->activeVoxelCount()) {
            std::fprintf(stderr, "error: the native fog differs from OpenVDB's\n");
            return 3;
        }
        Bn* x = nullptr;
        for (int n : {1, 2}) {
            tbb::global_control gc(tbb::global_control::max_allowed_parallelism, n);
            g_settle = true;
            g_threads_label = n;
            const BnPool* p = pools[n];
            Side nx{{}, [&, p]() {
                        x = oxbn_fog_to_sdf(p, xf);
                        return 0.0;
                    },
                    [&]() {
                        oxbn_free(x);
                        x = nullptr;
                    },
                    [&]() {
                        return std::make_pair((double)oxbn_active_voxel_count(x), oxbn_sum_active(x));
                    }};
            push(compare("fog_to_sdf", "native", nops, ov, nx, tol, 0, &ovl), n);
            g_settle = false;
            g_threads_label = 0;
        }
        oxbn_free(xf);
#endif
    }

    // -------------------------------------------------------- volume_to_mesh --
    // Issue 15's level set to mesh: tools::volumeToMesh(sphere, points, triangles, quads,
    // isovalue 0, adaptivity 0 or 0.5, relaxation on) of the level-set sphere of
    // --tool-radius (default 300; voxel size 1, half width 3; each side made by its own
    // creation tool, the same bits). Each run builds the mesh into its own arrays and
    // frees them. native: at 1 and 2 threads, OpenVDB's TBB limited around it, the engine
    // in a rayon pool of as many; the library's copy and the copy compiled here
    // (openvdb_local.cpp). per_call: oxvdb_grid_f32_volume_to_mesh and oxvdb_mesh_free at
    // both libraries' default threads. Checked after every run: the point count, and the
    // triangle and quad counts (checksum triangles * 1e7 + quads), exactly. ns/op: per
    // point of the adaptivity-0 mesh.
    if (wanted({"volume_to_mesh"})) {
        const float tr = (float)tool_radius;
        std::fprintf(stderr, "volume_to_mesh: sphere R=%d ...\n", tool_radius);
        FloatGrid::Ptr ls =
            openvdb::tools::createLevelSetSphere<FloatGrid>(tr, openvdb::Vec3f(0.f), 1.f, 3.f);
        size_t counts[3] = {0, 0, 0};
        auto verify = [&]() {
            return std::make_pair((double)counts[0], (double)counts[1] * 1e7 + (double)counts[2]);
        };
        auto reset = [&]() { counts[0] = counts[1] = counts[2] = 0; };
        double nops = 0;
        {
            ovl_volume_to_mesh(ls.get(), 0.0, counts);
            nops = (double)counts[0];
        }
        oxvdb_grid_f32* cs = nullptr;
        CK(oxvdb_level_set_sphere_f32(tr, {0.f, 0.f, 0.f}, 1.f, 3.f, &cs));
#ifdef OXBN_NATIVE
        Bn* xs = oxbn_level_set_sphere(pools[2], tr, 0.f, 0.f, 0.f, 1.f, 3.f);
        const int lib_threads = (int)oxbn_threads();
#else
        const int lib_threads = (int)std::thread::hardware_concurrency();
#endif
        for (double adaptivity : {0.0, 0.5}) {
            const std::string name = adaptivity == 0.0 ? "volume_to_mesh_a0" : "volume_to_mesh_a05";
            if (name.find(g_only) == std::string::npos) continue;
            Side ov{{}, [&, adaptivity]() {
                        std::vector<openvdb::Vec3s> points;
                        std::vector<openvdb::Vec3I> tris;
                        std::vector<openvdb::Vec4I> quads;
                        openvdb::tools::volumeToMesh(*ls, points, tris, quads, 0.0, adaptivity, true);
                        counts[0] = points.size();
                        counts[1] = tris.size();
                        counts[2] = quads.size();
                        return 0.0;
                    }, reset, verify};
            Side ovl{{}, [&, adaptivity]() {
                         ovl_volume_to_mesh(ls.get(), adaptivity, counts);
                         return 0.0;
                     }, reset, verify};
            g_settle = true;
#ifdef OXBN_NATIVE
            for (int n : {1, 2}) {
                tbb::global_control gc(tbb::global_control::max_allowed_parallelism, n);
                g_threads_label = n;
                const BnPool* p = pools[n];
                Side nx{{}, [&, p, adaptivity]() {
                            if (!oxbn_volume_to_mesh(p, xs, adaptivity, counts)) counts[0] = 0;
                            return 0.0;
                        }, reset, verify};
                Row r = compare(name, "native", nops, ov, nx, 0, 0, &ovl);
                r.threads = n;
                if (r.check != "skipped") rows.push_back(r);
            }
#endif
            g_threads_label = lib_threads;
            oxvdb_volume_to_mesh_options opts;
            CK(oxvdb_volume_to_mesh_options_default(&opts));
            opts.adaptivity = adaptivity;
            Side pc{{}, [&, opts]() {
                        oxvdb_mesh* m = nullptr;
                        CK(oxvdb_grid_f32_volume_to_mesh(cs, &opts, &m));
                        CK(oxvdb_mesh_point_count(m, &counts[0]));
                        CK(oxvdb_mesh_triangle_count(m, &counts[1]));
                        CK(oxvdb_mesh_quad_count(m, &counts[2]));
                        CK(oxvdb_mesh_free(m));
                        return 0.0;
                    }, reset, verify};
            Row r = compare(name, "per_call", nops, ov, pc, 0, 0, &ovl);
            r.threads = lib_threads;
            if (r.check != "skipped") rows.push_back(r);
            g_threads_label = 0;
            g_settle = false;
        }
        NATIVE(oxbn_free(xs);)
        oxvdb_grid_f32_free(cs);
    }

    // ---------------------------------------------------------- mesh_to_ls --
    // Issue 15's mesh to level set: tools::meshToLevelSet<FloatGrid>(linear transform,
    // points, quads, half width 3) of a torus (R 1, r 0.35, 320 x 160 quads: 102400
    // triangles) at voxel size 0.016 and of a cube-sphere (radius 1, 6 x 178^2 = 190104
    // quads) at 0.008, about one quad per voxel. native: at 1 and 2 threads (OpenVDB's
    // TBB limited around it, the engine in a rayon pool of as many), the library's copy
    // and the copy compiled here; per_call: oxvdb_mesh_to_level_set_f32 against TBB's
    // default. Checked after every run: active voxel count exactly, the sum of the
    // active values within 1e-6 of it. ns/op: per quad.
    if (wanted({"mesh_to_ls_torus", "mesh_to_ls_sphere"})) {
        using openvdb::Vec3s;
        using openvdb::Vec4I;
        struct MeshRow {
            const char* name;
            std::vector<Vec3s> pts;
            std::vector<Vec4I> quads;
            double dx;
        };
        std::vector<MeshRow> meshes;
        {
            MeshRow t{"mesh_to_ls_torus", {}, {}, 0.016};
            const int n = 320, k = 160;
            const double pi = 3.14159265358979323846;
            for (int i = 0; i < n; ++i)
                for (int j = 0; j < k; ++j) {
                    const double u = 2 * pi * i / n, v = 2 * pi * j / k;
                    t.pts.push_back(Vec3s(float((1 + 0.35 * std::cos(v)) * std::cos(u)),
                                          float((1 + 0.35 * std::cos(v)) * std::sin(u)),
                                          float(0.35 * std::sin(v))));
                }
            auto at = [&](int i, int j) { return uint32_t((i % n) * k + j % k); };
            for (int i = 0; i < n; ++i)
                for (int j = 0; j < k; ++j)
                    t.quads.push_back(Vec4I(at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)));
            meshes.push_back(std::move(t));
        }
        {
            MeshRow s{"mesh_to_ls_sphere", {}, {}, 0.008};
            const int m = 178;
            // Each cube face's (m+1)^2 grid projected onto the unit sphere (shared edges
            // duplicated: the surface is closed, the quads meet exactly).
            for (int f = 0; f < 6; ++f) {
                const uint32_t base = uint32_t(s.pts.size());
                for (int a = 0; a <= m; ++a)
                    for (int b = 0; b <= m; ++b) {
                        const double u = 2.0 * a / m - 1, v = 2.0 * b / m - 1;
                        double p[3];
                        const int ax = f / 2;
                        const double sign = f % 2 ? 1.0 : -1.0;
                        p[ax] = sign;
                        p[(ax + 1) % 3] = u;
                        p[(ax + 2) % 3] = v;
                        const double len = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
                        s.pts.push_back(Vec3s(float(p[0] / len), float(p[1] / len), float(p[2] / len)));
                    }
                auto at = [&](int a, int b) { return base + uint32_t(a * (m + 1) + b); };
                for (int a = 0; a < m; ++a)
                    for (int b = 0; b < m; ++b)
                        s.quads.push_back(Vec4I(at(a, b), at(a + 1, b), at(a + 1, b + 1), at(a, b + 1)));
            }
            meshes.push_back(std::move(s));
        }
        auto push = [&](Row r, int threads) {
            r.threads = threads;
            if (r.check != "skipped") rows.push_back(r);
        };
        auto sum_active = [](const FloatGrid& g) {
            double s = 0;
            for (auto it = g.cbeginValueOn(); it; ++it) s += (double)*it;
            return s;
        };
        for (const MeshRow& mr : meshes) {
            if (std::string(mr.name).find(g_only) == std::string::npos) continue;
            std::fprintf(stderr, "%s: %zu quads, voxel size %g ...\n", mr.name, mr.quads.size(), mr.dx);
            const double nops = (double)mr.quads.size();
            auto xf = openvdb::math::Transform::createLinearTransform(mr.dx);
            FloatGrid::Ptr g;
            auto ov_reset = [&]() { g.reset(); };
            auto ov_verify = [&]() { return std::make_pair((double)g->activeVoxelCount(), sum_active(*g)); };
            Side ov{{}, [&]() {
                        g = openvdb::tools::meshToLevelSet<FloatGrid>(*xf, mr.pts, mr.quads, 3.f);
                        return 0.0;
                    }, ov_reset, ov_verify};
            Side ovl{{}, [&]() {
                         ovl_mesh_to_level_set(&g, &mr.pts, &mr.quads, mr.dx);
                         return 0.0;
                     }, ov_reset, ov_verify};
            const double tol = 1e-6 * std::fabs(sum_active(*openvdb::tools::meshToLevelSet<FloatGrid>(
                                          *xf, mr.pts, mr.quads, 3.f)));
            const auto* cp = reinterpret_cast<const float(*)[3]>(mr.pts.data());
            const auto* cq = reinterpret_cast<const uint32_t(*)[4]>(mr.quads.data());
#ifdef OXBN_NATIVE
            Bn* x = nullptr;
            for (int n : {1, 2}) {
                tbb::global_control gc(tbb::global_control::max_allowed_parallelism, n);
                g_settle = true;
                g_threads_label = n;
                const BnPool* p = pools[n];
                Side nx{{}, [&, p]() {
                            x = oxbn_mesh_to_level_set(p, cp, mr.pts.size(), cq, mr.quads.size(), mr.dx);
                            return 0.0;
                        },
                        [&]() {
                            oxbn_free(x);
                            x = nullptr;
                        },
                        [&]() {
                            return std::make_pair((double)oxbn_active_voxel_count(x), oxbn_sum_active(x));
                        }};
                push(compare(mr.name, "native", nops, ov, nx, tol, 0, &ovl), n);
                g_settle = false;
                g_threads_label = 0;
            }
            const int lib_threads = (int)oxbn_threads();
#else
            const int lib_threads = (int)std::thread::hardware_concurrency();
#endif
            oxvdb_grid_f32* c = nullptr;
            Side cx{{}, [&]() {
                        CK(oxvdb_mesh_to_level_set_f32(cp, mr.pts.size(), nullptr, 0, cq,
                                                       mr.quads.size(), mr.dx, nullptr, &c));
                        return 0.0;
                    },
                    [&]() {
                        oxvdb_grid_f32_free(c);
                        c = nullptr;
                    },
                    [&]() {
                        oxvdb_stats st;
                        CK(oxvdb_grid_f32_statistics(c, &st));
                        return std::make_pair((double)st.count, st.mean * (double)st.count);
                    }};
            g_settle = true;
            g_threads_label = lib_threads;
            push(compare(mr.name, "per_call", nops, ov, cx, tol, 0, &ovl), lib_threads);
            g_settle = false;
            g_threads_label = 0;
        }
    }

    // ----------------------------------------------------- particles_to_ls --
    // Issue 15's particles to a level set: tools::particlesToSdf (ParticlesToLevelSet::
    // rasterizeSpheres with a radius per particle, then pruneLevelSet) of 1,000,000
    // particles (fixed seed) uniform in a box of 400 voxels, radii 2-4 voxels, voxel size
    // 0.1, half width 3, into createLevelSet<FloatGrid>(0.1, 3). native: at 1 and 2
    // threads, OpenVDB's TBB limited around it, the engine in a rayon pool of as many;
    // per_call: oxvdb_particles_to_level_set_f32 at both libraries' default threads. The
    // library's side and the copy compiled here (openvdb_local.cpp) are the same header
    // template: both built with the harness's flags. Checked after every run: the active
    // voxel count exactly, the sum of the active values to 1e-6 per voxel (the harness's
    // -march=native fuses a*b+c in OpenVDB's squared distances, which moves a distance by
    // a float ulp here and there; capi-tests/tools/particles.cpp compares bit for bit).
    // ns/op: per particle.
    if (wanted({"particles_to_ls"})) {
        const size_t np = 1000000;
        const double pdx = 0.1, phw = 3.0;
        std::fprintf(stderr, "particles_to_ls: %zu particles ...\n", np);
        std::vector<std::array<float, 3>> ppos(np);
        std::vector<float> prad(np);
        {
            std::mt19937_64 prng(15);
            auto u = [&](double lo, double hi) {
                return lo + (hi - lo) * (double(prng() >> 11) * (1.0 / 9007199254740992.0));
            };
            for (size_t i = 0; i < np; ++i) {
                for (float& c : ppos[i]) c = float(u(0.0, 400.0 * pdx));
                prad[i] = float(u(2.0, 4.0) * pdx);
            }
        }
        const auto* pp = reinterpret_cast<const float(*)[3]>(ppos.data());
        const OvlParticles plist{pp, prad.data(), np};
        auto push = [&](Row r, int threads) {
            r.threads = threads;
            if (r.check != "skipped") rows.push_back(r);
        };
        auto sum_active = [](const FloatGrid& g) {
            double s = 0;
            for (auto it = g.cbeginValueOn(); it; ++it) s += (double)*it * (double)it.getVoxelCount();
            return s;
        };
        FloatGrid::Ptr g;
        auto ov_reset = [&]() { g.reset(); };
        auto ov_verify = [&]() { return std::make_pair((double)g->activeVoxelCount(), sum_active(*g)); };
        Side ov{{}, [&]() {
                    g = openvdb::createLevelSet<FloatGrid>(pdx, phw);
                    openvdb::tools::particlesToSdf(plist, *g);
                    return 0.0;
                }, ov_reset, ov_verify};
        Side ovl{{}, [&]() {
                     ovl_particles_to_level_set(&g, &plist, pdx, phw);
                     return 0.0;
                 }, ov_reset, ov_verify};
        ovl.body();
        const double tol = kPerResultTol * (double)g->activeVoxelCount();
        std::fprintf(stderr, "particles_to_ls: %llu active voxels\n",
                     (unsigned long long)g->activeVoxelCount());
        g.reset();
#ifdef OXBN_NATIVE
        Bn* x = nullptr;
        for (int n : {1, 2}) {
            tbb::global_control gc(tbb::global_control::max_allowed_parallelism, n);
            g_settle = true;
            g_threads_label = n;
            const BnPool* p = pools[n];
            Side nx{{}, [&, p]() {
                        x = oxbn_particles_to_level_set(p, pp, prad.data(), np, pdx, phw);
                        return 0.0;
                    },
                    [&]() {
                        oxbn_free(x);
                        x = nullptr;
                    },
                    [&]() {
                        return std::make_pair((double)oxbn_active_voxel_count(x), oxbn_sum_active(x));
                    }};
            push(compare("particles_to_ls", "native", (double)np, ov, nx, tol, 0, &ovl), n);
            g_settle = false;
            g_threads_label = 0;
        }
        const int lib_threads = (int)oxbn_threads();
#else
        const int lib_threads = (int)std::thread::hardware_concurrency();
#endif
        oxvdb_particles_options po;
        CK(oxvdb_particles_options_default(&po));
        po.half_width = phw;
        oxvdb_grid_f32* c = nullptr;
        Side cx{{}, [&]() {
                    CK(oxvdb_particles_to_level_set_f32(pp, prad.data(), nullptr, np, pdx, &po, &c,
                                                        nullptr));
                    return 0.0;
                },
                [&]() {
                    oxvdb_grid_f32_free(c);
                    c = nullptr;
                },
                [&]() {
                    oxvdb_value_iter_f32* it;
                    CK(oxvdb_value_iter_f32_new(c, OXVDB_VALUE_FILTER_ON, &it));
                    const size_t cap = 4096;
                    std::vector<oxvdb_coord> cc(cap);
                    std::vector<float> vv(cap);
                    std::vector<uint32_t> dd(cap);
                    double s = 0;
                    size_t got;
                    do {
                        CK(oxvdb_value_iter_f32_next_chunk(it, cap, cc.data(), vv.data(), dd.data(), &got));
                        for (size_t i = 0; i < got; ++i) s += vv[i] * (double)dd[i] * dd[i] * dd[i];
                    } while (got == cap);
                    oxvdb_value_iter_f32_free(it);
                    uint64_t n;
                    CK(oxvdb_grid_f32_active_voxel_count(c, &n));
                    return std::make_pair((double)n, s);
                }};
        g_settle = true;
        g_threads_label = lib_threads;
        push(compare("particles_to_ls", "per_call", (double)np, ov, cx, tol, 0, &ovl), lib_threads);
        g_settle = false;
        g_threads_label = 0;
    }

    // ------------------------------------------------------------------ rays --
    // Issue 16's rows, on the level-set sphere of --tool-radius (default 300, each side's
    // own creation tool, as the ls_* rows): 512x512 primary rays of a pinhole camera at
    // 10/3 radii from the centre, from a direction off every axis, looking at the centre,
    // the image's half width a little less than the sphere's apparent radius (84% of the
    // rays hit). ray_ls_sphere: the nearest crossing of each ray (isovalue 0, no
    // refinement); ray_volume_spans: every ray's spans over the leaves and active tiles of
    // the sphere turned into a fog volume (tools::sdfToFogVolume, copied to oxvdb voxel
    // for voxel and tile for tile), no dilation. Each run builds its intersector (OpenVDB's
    // constructor, oxvdb's inside the call) and writes every ray's result into arrays;
    // ns/op is per ray. native: at 1 and 2 threads, OpenVDB's TBB limited around it, the
    // engine inside a rayon pool of as many threads; per_call: one batched C call for all
    // the rays at both libraries' default threads. Checked after every run, ray by ray,
    // against OpenVDB's result (computed once, untimed): see kRayTol and kSpanTol.
    if (wanted({"ray_ls_sphere", "ray_volume_spans", "render_diffuse"})) {
        const float tr = (float)tool_radius;
        std::fprintf(stderr, "rays: sphere R=%d ...\n", tool_radius);
        FloatGrid::Ptr ls =
            openvdb::tools::createLevelSetSphere<FloatGrid>(tr, openvdb::Vec3f(0.f), 1.f, 3.f);
        const double dist = 10.0 / 3.0 * tool_radius;
        const openvdb::Vec3d view = openvdb::Vec3d(0.31, 0.23, 0.92).unitSafe();
        const openvdb::Vec3d eye = view * dist;
        const RaySet rs = pinhole_rays(512, 512, eye, openvdb::Vec3d(0.0),
                                       openvdb::Vec3d(0.0, 1.0, 0.0), 0.3);
        const size_t n = rs.size();
#ifdef OXBN_NATIVE
        const int lib_threads = (int)oxbn_threads();
#else
        const int lib_threads = (int)std::thread::hardware_concurrency();
#endif
        auto push = [&](Row r, int threads) {
            r.threads = threads;
            if (r.check != "skipped") rows.push_back(r);
        };
        NATIVE(Bn* xs = oxbn_level_set_sphere(pools[2], tr, 0.f, 0.f, 0.f, 1.f, 3.f);)
        // A workload's rows: `native(pool)` at 1 and 2 threads (OpenVDB's TBB limited to
        // the same count), then `per_call`, if given, at the libraries' defaults; `note`
        // after each (the largest difference from OpenVDB seen).
        auto thread_rows = [&](const std::string& name, Side ov,
                               std::function<Side(const BnPool*)> native, Side* per_call,
                               std::function<void()> note) {
            if (name.find(g_only) == std::string::npos) return;
            g_settle = true;
#ifdef OXBN_NATIVE
            for (int k : {1, 2}) {
                tbb::global_control gc(tbb::global_control::max_allowed_parallelism, k);
                g_threads_label = k;
                push(compare(name, "native", (double)n, ov, native(pools[k])), k);
                note();
            }
#else
            (void)native;
#endif
            if (per_call) {
                g_threads_label = lib_threads;
                push(compare(name, "per_call", (double)n, ov, *per_call), lib_threads);
                note();
            }
            g_threads_label = 0;
            g_settle = false;
        };

        if (wanted({"ray_ls_sphere"})) {
            // Tolerances, in voxels (voxel size 1: world units), per ray. Both sides run
            // the same algorithm in the same precisions (DDA and times in double, the
            // trilinear samples in float, the root by linear interpolation in double); they
            // differ only in how the float expressions round (the C++ side contracts a*b+c
            // into fused multiply-adds under -march=native, the Rust side never does),
            // about 1e-7 in a sample of the band's values, which the interpolation
            // v0 / (v0 - v1) turns into some 1e-7 voxel along the ray unless the two
            // samples nearly agree (grazing rays). 1e-4 voxel (the issue's tolerance for t)
            // bounds the time and the position; the normal, a normalized trilinear gradient
            // in float, to 1e-4 per component. Hit or miss must agree on every ray.
            const RayTol kRayTol{1e-4, 1e-4, 1e-4};
            RayHits ref(n), out(n);
            ref.reset();
            ov_ls_rays(*ls, rs, ref);
            std::fprintf(stderr, "  (ray_ls_sphere: %zu rays, %.0f hits)\n", n, ref.hits());
            RayDev dev;
            auto verify = [&]() { return std::make_pair(out.hits(), ray_mismatches(out, ref, kRayTol, dev)); };
            auto reset = [&]() { out.reset(); };
            auto note = [&]() {
                std::fprintf(stderr,
                             "    largest difference from OpenVDB: t %.3g, position %.3g, "
                             "normal %.3g\n",
                             dev.t, dev.pos, dev.nml);
                dev = RayDev{};
            };
            Side ov{reset, [&]() {
                        ov_ls_rays(*ls, rs, out);
                        return 0.0;
                    }, {}, verify};
            std::function<Side(const BnPool*)> native;
#ifdef OXBN_NATIVE
            native = [&](const BnPool* p) {
                return Side{reset, [&, p]() {
                                if (oxbn_ls_intersect_rays(p, xs, n, rs.o3(), rs.d3(), out.hit.data(),
                                                           out.t.data(), out.pos3(), out.nml3()) < 0)
                                    std::exit(2);
                                return 0.0;
                            }, {}, verify};
            };
#endif
            // per_call: the batched C call for all the rays (NULL options: world space,
            // the nearest crossing, isovalue 0, no refinement).
            oxvdb_grid_f32* cs = nullptr;
            CK(oxvdb_level_set_sphere_f32(tr, {0.f, 0.f, 0.f}, 1.f, 3.f, &cs));
            Side per_call{reset, [&]() {
                              CK(oxvdb_grid_f32_intersect_rays(cs, nullptr, n, rs.o3(), rs.d3(),
                                                               out.hit.data(), out.t.data(),
                                                               out.pos3(), out.nml3()));
                              return 0.0;
                          }, {}, verify};
            thread_rows("ray_ls_sphere", ov, native, &per_call, note);
            oxvdb_grid_f32_free(cs);
        }

        if (wanted({"ray_volume_spans"})) {
            // Span times are node boundaries found by the same double DDA on both sides;
            // only the rounding of a*b+c (fused on the C++ side) differs, some 1e-13 of
            // times of a few thousand voxels. 1e-6 voxel per time; counts exactly.
            const double kSpanTol = 1e-6;
            FloatGrid::Ptr fog = ls->deepCopy();
            openvdb::tools::sdfToFogVolume(*fog);
            // The same grid on the oxvdb sides: the fog's active voxels (every leaf of
            // sdfToFogVolume's result has some) and its active tiles.
            std::vector<oxvdb_coord> fc;
            std::vector<float> fv, tv;
            std::vector<oxvdb_bbox> tiles;
            for (auto it = fog->cbeginValueOn(); it; ++it) {
                const Coord p = it.getCoord();
                if (it.isVoxelValue()) {
                    fc.push_back({p.x(), p.y(), p.z()});
                    fv.push_back(*it);
                } else {
                    openvdb::CoordBBox b;
                    it.getBoundingBox(b);
                    tiles.push_back({{b.min().x(), b.min().y(), b.min().z()},
                                     {b.max().x(), b.max().y(), b.max().z()}});
                    tv.push_back(*it);
                }
            }
            oxvdb_grid_f32* cf = nullptr;
            CK(oxvdb_grid_f32_new(0.f, &cf));
            CK(oxvdb_grid_f32_set_batch(cf, fc.data(), fv.data(), fc.size()));
            for (size_t i = 0; i < tiles.size(); ++i) CK(oxvdb_grid_f32_fill(cf, tiles[i], tv[i], true));
            uint64_t cf_count = 0, cf_leaves = 0;
            CK(oxvdb_grid_f32_active_voxel_count(cf, &cf_count));
            CK(oxvdb_grid_f32_leaf_count(cf, &cf_leaves));
            NATIVE(Bn* xf = oxbn_voxels_and_tiles(0.f, fc.data(), fv.data(), fc.size(), tiles.data(),
                                                  tv.data(), tiles.size());)
            if (cf_count != fog->activeVoxelCount() || cf_leaves != fog->tree().leafCount()
                    NATIVE(|| oxbn_active_voxel_count(xf) != fog->activeVoxelCount())) {
                std::fprintf(stderr, "error: the oxvdb fog volumes differ from OpenVDB's\n");
                return 3;
            }
            const size_t capacity = 4 * n;
            RaySpans ref(n, capacity), out(n, capacity);
            ref.reset();
            ov_volume_spans(*fog, rs, ref);
            if (ref.count() < 0) {
                std::fprintf(stderr, "error: more than %zu spans\n", capacity);
                return 3;
            }
            std::fprintf(stderr,
                         "  (ray_volume_spans: fog of %zu leaves, %zu active tiles; %zu rays, "
                         "%.0f spans)\n",
                         (size_t)fog->tree().leafCount(), tiles.size(), n, ref.count());
            double dev = 0;
            auto verify = [&]() { return std::make_pair(out.count(), span_mismatches(out, ref, kSpanTol, dev)); };
            auto reset = [&]() { out.reset(); };
            auto note = [&]() {
                std::fprintf(stderr, "    largest difference from OpenVDB: %.3g\n", dev);
                dev = 0;
            };
            Side ov{reset, [&]() {
                        ov_volume_spans(*fog, rs, out);
                        return 0.0;
                    }, {}, verify};
            std::function<Side(const BnPool*)> native;
#ifdef OXBN_NATIVE
            native = [&](const BnPool* p) {
                return Side{reset, [&, p]() {
                                if (oxbn_volume_spans(p, xf, 0, n, rs.o3(), rs.d3(), out.spans2(),
                                                      capacity, out.offsets.data()) < 0)
                                    std::exit(2);
                                return 0.0;
                            }, {}, verify};
            };
#endif
            // per_call: the batched C call for all the rays, in world space (unit
            // directions and voxel size 1: the times are OpenVDB's index-space times).
            Side per_call{reset, [&]() {
                              CK(oxvdb_grid_f32_volume_spans(cf, OXVDB_RAY_WORLD, 0, n, rs.o3(),
                                                             rs.d3(), out.spans2(), capacity,
                                                             out.offsets.data()));
                              return 0.0;
                          }, {}, verify};
            thread_rows("ray_volume_spans", ov, native, &per_call, note);
            NATIVE(oxbn_free(xf);)
            oxvdb_grid_f32_free(cf);
        }

        if (wanted({"render_diffuse"})) {
            // A 640x480 image of the sphere, one ray per pixel at its centre:
            // tools::rayTrace(grid, DiffuseShader (white), PerspectiveCamera) against the
            // engine's tools::render::render_level_set with DiffuseShader::default(), both
            // through vdb_render's lens (focal length 50 mm, aperture 41.2136 mm) from the
            // rays' direction at 11/3 radii, lookAt(centre, +y): the whole sphere in the
            // frame, about half the pixels on it. Each run builds its intersector inside
            // (rayTrace does) and writes a film cleared, untimed, before it; ns/op is per
            // pixel. OpenVDB twice, as the ls_* rows: libopenvdb.so's generic x86-64
            // rayTrace and the same template compiled here (openvdb_local_ray.cpp), the
            // target's reference.
            //
            // Check: the mean absolute difference of each channel (floats in [0, 1]) from
            // the library's image (rendered once, untimed), the largest of the four, at most
            // kImageTol. A pixel is |normal . dir| of its hit on both sides, whose normals
            // agree to some 1e-7 (ray_ls_sphere); a pixel that one side hits and the other
            // misses (a ray grazing the silhouette, where |normal . dir| is near 0 anyway)
            // adds at most 1 / 307200 = 3.3e-6. 1e-5 admits such a pixel or two, and
            // rounding, and nothing a reader could see (an 8-bit level is 3.9e-3).
            const double kImageTol = 1e-5;
            const size_t W = 640, H = 480;
            using openvdb::Vec3d;
            const Vec3d reye = view * (11.0 / 3.0 * tool_radius), target(0.0), up(0.0, 1.0, 0.0);
            const double focal = 50.0, aperture = 41.2136;
            openvdb::tools::Film film(W, H);
            openvdb::tools::PerspectiveCamera camera(film, Vec3d(0.0), reye, focal, aperture);
            camera.lookAt(target, up);
            const openvdb::tools::DiffuseShader<> shader;
            std::vector<float> ref(4 * W * H), img(4 * W * H);
            auto grab = [&](std::vector<float>& v) {
                const openvdb::tools::Film::RGBA* p = film.pixels();
                for (size_t i = 0; i < W * H; ++i) {
                    v[4 * i] = p[i].r;
                    v[4 * i + 1] = p[i].g;
                    v[4 * i + 2] = p[i].b;
                    v[4 * i + 3] = p[i].a;
                }
            };
            film.fill();
            openvdb::tools::rayTrace(*ls, shader, camera);
            grab(ref);
            double max_diff = 0;
            auto mad = [&]() {
                double sum[4] = {0, 0, 0, 0};
                for (size_t i = 0; i < 4 * W * H; ++i) {
                    const double d = std::fabs((double)img[i] - (double)ref[i]);
                    sum[i & 3] += d;
                    if (d == d) max_diff = std::max(max_diff, d);
                    else sum[i & 3] = std::nan("");
                }
                double m = 0;
                for (double c : sum) m = !(c == c) || !(m == m) ? std::nan("") : std::max(m, c);
                return m / (double)(W * H);
            };
            size_t on = 0;
            for (size_t i = 0; i < W * H; ++i) on += ref[4 * i] > 0.f;
            std::fprintf(stderr, "  (render_diffuse: %zux%zu, %zu pixels on the sphere)\n", W, H, on);
            auto ov_verify = [&]() {
                grab(img);
                return std::make_pair(0.0, mad());
            };
            Side ov{[&]() { film.fill(); },
                    [&]() {
                        openvdb::tools::rayTrace(*ls, shader, camera);
                        return 0.0;
                    }, {}, ov_verify};
            Side ovl{[&]() { film.fill(); },
                     [&]() {
                         ovl_ray_trace(ls.get(), &shader, &camera);
                         return 0.0;
                     }, {}, ov_verify};
#ifdef OXBN_NATIVE
            BnFilm* xfilm = oxbn_film_new(W, H);
            const double e3[3] = {reye[0], reye[1], reye[2]}, t3[3] = {0, 0, 0}, u3[3] = {0, 1, 0};
            if (std::string("render_diffuse").find(g_only) != std::string::npos) {
                g_settle = true;
                for (int k : {1, 2}) {
                    tbb::global_control gc(tbb::global_control::max_allowed_parallelism, k);
                    g_threads_label = k;
                    Side nx{[&]() { oxbn_film_clear(xfilm); },
                            [&, k]() {
                                if (oxbn_render_diffuse(pools[k], xs, xfilm, &e3, &t3, &u3, focal,
                                                        aperture) < 0)
                                    std::exit(2);
                                return 0.0;
                            },
                            {}, [&]() {
                                oxbn_film_rgba(xfilm, img.data());
                                return std::make_pair(0.0, mad());
                            }};
                    max_diff = 0;
                    push(compare("render_diffuse", "native", (double)(W * H), ov, nx, kImageTol, 0, &ovl), k);
                    std::fprintf(stderr, "    largest pixel difference from OpenVDB: %.3g\n", max_diff);
                }
                g_threads_label = 0;
                g_settle = false;
            }
            oxbn_film_free(xfilm);
#endif
        }
        NATIVE(oxbn_free(xs);)
    }

    // ----------------------------------------------------------- report --
    std::string machine = machine_desc();
    char buf[512];
    std::ostringstream tbl, md, js, files;
    std::snprintf(buf, sizeof buf, "%-31s %-8s %7s %12s %12s %12s %8s %8s  %-21s %-21s\n",
                  "workload", "mode", "thr", "OpenVDB ns", "OV here ns", "oxvdb ns", "ox/ovdb",
                  "ox/here", "OpenVDB min-max", "oxvdb min-max");
    tbl << buf;
    md << "| workload | mode | threads | OpenVDB ns/op | OpenVDB compiled here ns/op | oxvdb ns/op "
          "| ratio oxvdb/OpenVDB | ratio oxvdb/OpenVDB compiled here | OpenVDB min-max | oxvdb "
          "min-max | check |\n|---|---|---:|---:|---:|---:|---:|---:|---|---|---|\n";
    js << "{\n  \"machine\": " << json_str(machine) << ",\n";
    js << "  \"compiler_flags\": " << json_str(BENCH_CXXFLAGS) << ",\n";
    js << "  \"rust_flags\": " << json_str(BENCH_RUSTFLAGS) << ",\n";
    js << "  \"radius\": " << radius << ", \"half_width\": 3, \"repeats\": " << g_repeats
       << ", \"active_voxels\": " << n_active << ",\n  \"tool_radius\": " << tool_radius
       << ", \"tool_active_voxels\": " << tool_active << ",\n  \"rows\": [\n";
    for (size_t i = 0; i < rows.size(); ++i) {
        auto& r = rows[i];
        double ratio = r.ox_ns / r.ov_ns;
        const bool local = r.ovl_ns >= 0;
        char sa[64], sb[64], thr[32], ovl[32], rl[32];
        std::snprintf(sa, sizeof sa, "%.2f-%.2f", r.ov.mn, r.ov.mx);
        std::snprintf(sb, sizeof sb, "%.2f-%.2f", r.ox.mn, r.ox.mx);
        if (r.ov_threads >= 0) std::snprintf(thr, sizeof thr, "%d/ov%d", r.threads, r.ov_threads);
        else std::snprintf(thr, sizeof thr, "%d", r.threads);
        std::snprintf(ovl, sizeof ovl, local ? "%.2f" : "-", r.ovl_ns);
        std::snprintf(rl, sizeof rl, local ? "%.2f" : "-", r.ox_ns / r.ovl_ns);
        std::snprintf(buf, sizeof buf, "%-31s %-8s %7s %12.2f %12s %12.2f %8.2f %8s  %-21s %-21s%s\n",
                      r.workload.c_str(), r.mode.c_str(), thr, r.ov_ns, ovl, r.ox_ns, ratio, rl,
                      sa, sb, r.check == "ok" ? "" : "  CHECKSUM MISMATCH");
        tbl << buf;
        if (r.ov_threads >= 0)
            std::snprintf(thr, sizeof thr, "%d (OpenVDB %d)", r.threads, r.ov_threads);
        std::snprintf(buf, sizeof buf,
                      "| %s | %s | %s | %.2f | %s | %.2f | %.2f | %s | %s | %s | %s |\n",
                      r.workload.c_str(), r.mode.c_str(), thr, r.ov_ns, ovl, r.ox_ns, ratio, rl,
                      sa, sb, r.check.c_str());
        md << buf;
        auto num = [](double b) {
            if (b < 0) return std::string("null");
            char t[64];
            std::snprintf(t, sizeof t, "%.0f", b);
            return std::string(t);
        };
        std::snprintf(buf, sizeof buf,
                      "    {\"workload\": \"%s\", \"mode\": \"%s\", \"threads\": %d, "
                      "\"openvdb_ns\": %.3f, \"oxvdb_ns\": %.3f, \"ratio\": %.4f, "
                      "\"openvdb_bytes\": %s, \"oxvdb_bytes\": %s, "
                      "\"openvdb_min_ns\": %.3f, \"openvdb_max_ns\": %.3f, "
                      "\"oxvdb_min_ns\": %.3f, \"oxvdb_max_ns\": %.3f, \"check\": \"%s\"%s}%s\n",
                      r.workload.c_str(), r.mode.c_str(), r.threads, r.ov_ns, r.ox_ns, ratio,
                      num(r.ov_bytes).c_str(), num(r.ox_bytes).c_str(), r.ov.mn, r.ov.mx,
                      r.ox.mn, r.ox.mx, r.check.c_str(),
                      ((r.ov_file < 0 ? ""
                                      : ", \"openvdb_file_bytes\": " + num(r.ov_file) +
                                            ", \"oxvdb_file_bytes\": " + num(r.ox_file)) +
                       (r.ov_threads < 0 ? "" : ", \"openvdb_threads\": " + std::to_string(r.ov_threads)) +
                       (!local ? ""
                               : ", \"openvdb_local_ns\": " + std::to_string(r.ovl_ns) +
                                     ", \"ratio_local\": " + std::to_string(r.ox_ns / r.ovl_ns)))
                          .c_str(),
                      i + 1 < rows.size() ? "," : "");
        js << buf;
        if (r.ov_file >= 0) {
            std::snprintf(buf, sizeof buf, "| %s | %.0f | %.0f | %.3f | %d |\n",
                          r.workload.c_str(), r.ov_file, r.ox_file, r.ox_file / r.ov_file,
                          r.threads);
            files << buf;
        }
    }
    js << "  ]\n}\n";
    std::snprintf(buf, sizeof buf,
                  "memory of the sphere grid (R=%d, %zu active voxels, %llu leaves): OpenVDB "
                  "memUsage() %.0f bytes, oxvdb_grid_f32_mem_usage %llu bytes (ratio %.3f)\n",
                  radius, n_active, (unsigned long long)ox_leaves, ov_mem,
                  (unsigned long long)ox_mem, (double)ox_mem / ov_mem);
    std::string memline = buf;
    const std::string tool_note =
        "ls_* rows: level-set tools on spheres of radius " + std::to_string(tool_radius) +
        " (voxel size 1, half width 3), ns per active voxel of the input sphere; native rows "
        "at 1 and 2 threads (TBB limited by tbb::global_control, oxvdb in a rayon pool of as "
        "many threads), per_call rows at both libraries' default threads. \"OpenVDB compiled "
        "here\": the same OpenVDB tools instantiated in the harness with its flags "
        "(openvdb_local.cpp) instead of libopenvdb.so's generic x86-64 copies; the tool rows' "
        "target is the ratio against it. root_* rows: root tables of 20,000 children or 5,000 "
        "tiles over [-2^30, 2^30)^3, and lookups without an accessor on the tool-radius sphere. "
        "ray_* and render_diffuse rows: 512x512 primary rays (ns per ray) and a 640x480 "
        "diffuse image (ns per pixel) of the tool-radius sphere (spans: the sphere as a fog "
        "volume), native at 1 and 2 threads, per_call one batched C call; checked ray by ray, "
        "span by span and by image against OpenVDB (bench-compare/README.md). "
        "Every run of every side is checked: values read unchanged by an exact sum of their "
        "bits, counts exactly, float results to 1e-6 per result; each timed round starts "
        "with the next side in turn";
    std::string filetbl;
    if (!files.str().empty())
        filetbl = "\nfiles (the sphere grid written by each side; ns/op above is per active "
                  "voxel; OpenVDB's io::File encodes and decodes on one thread, oxvdb's src/io "
                  "on the threads given):\n\n| workload | OpenVDB file bytes | oxvdb file bytes | ratio | oxvdb "
                  "threads |\n|---|---:|---:|---:|---:|\n" +
                  files.str();
    if (!have_blosc) filetbl += "\nno blosc file rows: this OpenVDB was built without blosc.\n";

    std::printf("machine: %s\ncompiler flags: %s; oxvdb: %s\nsphere R=%d, half width 3, voxel "
                "size 1; threads 1 unless the thr column says otherwise; warm-up + %d repeats, "
                "medians (ns/op)\n\n%s\n",
                machine.c_str(), BENCH_CXXFLAGS, BENCH_RUSTFLAGS, radius, g_repeats,
                tool_note.c_str());
    std::printf("%s\n%s%s\n", tbl.str().c_str(), memline.c_str(), filetbl.c_str());
#ifdef OXBN_NATIVE
    std::printf("native rows: the Rust engine (bench-compare/native staticlib, same sphere built "
                "natively; memory %.0f bytes)\n", nb_mem);
    oxbn_free(nb);
    oxbn_pool_free(pools[1]);
    oxbn_pool_free(pools[2]);
#else
    std::printf("native (Rust engine) rows: not built (make NATIVE=0)\n");
#endif

    std::string mdfull = "# bench-compare results\n\nmachine: " + machine +
                         "  \ncompiler flags: `" + BENCH_CXXFLAGS + "`; oxvdb: `" + BENCH_RUSTFLAGS +
                         "`  \nsphere R=" +
                         std::to_string(radius) + ", half width 3, voxel size 1; threads 1 "
                         "unless the threads column says otherwise; warm-up + " +
                         std::to_string(g_repeats) +
                         " repeats, each round starting with the next side, medians  \n" + tool_note +
                         "\n\n" +
                         md.str() + "\n" +
                         memline + filetbl +
#ifdef OXBN_NATIVE
                         "\nnative rows: the Rust engine itself (bench-compare/native staticlib), "
                         "same sphere built natively.\n";
#else
                         "\nNative (Rust engine) rows, file rows included: not built (NATIVE=0).\n";
#endif
    std::ofstream(outdir + "/" + stem + ".json") << js.str();
    std::ofstream(outdir + "/" + stem + ".md") << mdfull;
    std::fprintf(stderr, "wrote %s/%s.json and %s/%s.md\n", outdir.c_str(), stem.c_str(),
                 outdir.c_str(), stem.c_str());
    if (g_mismatches) {
        std::fprintf(stderr, "error: %d checksum mismatches (see above)\n", g_mismatches);
        return 4;
    }
    return 0;
}
