// vdb_compare: oxvdb against OpenVDB (issue 4, correctness). Long seeded random
// sequences of tree operations go to an oxvdb grid through the installed C API and to
// an OpenVDB grid of the same value type (FloatGrid, DoubleGrid, Int32Grid, Int64Grid,
// BoolGrid, Vec3SGrid, MaskGrid); both are compared after every batch.
//
//   vdb_compare [--type f32|f64|i32|i64|bool|vec3f|mask|all] [--seed S] [--seeds N]
//               [--batches B] [--ops K] [--plant] [--strict] [--no-shrink] [--show-ops]
//
// Runs seeds S, S+1, ..., S+N-1 (default S=1, N=2; B=24 batches of K=40 ops) for each
// selected type. A run depends only on its type and seed: `vdb_compare --type f32
// --seed 7 --seeds 1` repeats the f32 run of seed 7 of any sweep. The environment
// variables OXVDB_SEED, OXVDB_SEEDS, OXVDB_BATCHES and OXVDB_OPS set the defaults and
// OXVDB_PLANT=1 is --plant. The last line is "openvdb-test: N passed, M failed" (checks);
// the exit status is 0 only when nothing failed.
//
// Operations, with identical inputs on both sides: set, set_only, set_off, set_active,
// fill (tiles where the box covers whole nodes), add_tile (levels 0-3), prune (mostly
// tolerance 0, sometimes > 0), clear, set_background (OpenVDB root().setBackground(v,
// true)), voxelize_active_tiles, set_batch, accessor clear. Reads (get / probe / is_on,
// get_batch, accessor probe_leaf) are compared where they happen. Reads and writes go
// through the grid or one of two oxvdb accessors (OpenVDB: the tree or a ValueAccessor),
// interleaved; the oxvdb accessors are never cleared after node-freeing operations
// (their invalidation is under test; the OpenVDB accessor is). Coordinates cluster
// around points spread over the whole int32 range: 0, node boundaries, INT32_MIN,
// INT32_MAX, mixed corners, random points. Mask grids: oxvdb ignores values, so
// OpenVDB gets value == state (set: true; fill / add_tile: the state).
//
// After each batch: background; active voxel count; node counts of every level (leaf
// count included); active bounding box; the leaf origins (leaf cursor vs cbeginLeaf, as
// a set and in order) and each leaf's 512 values and 8 value-mask words (cursor views vs
// OpenVDB leaf buffers; cursor _at vs _next); the value-on iteration (coordinate,
// value, extent, level; next_chunk vs next) vs ValueOnCIter; the tiles (position, level,
// value, state), active ones from the on iteration and inactive ones from the off
// iteration vs OpenVDB's value iterators above the leaves, leaving out only inactive
// internal-node tiles holding exactly the background; every value and active state over
// each touched region plus a 2-voxel margin (grid probe, accessor probe and get_batch vs
// OpenVDB probeValue), 616 samples (corners, faces, node boundaries) where a region
// holds more than 1000 voxels.
//
// --plant perturbs one oxvdb value (oxvdb only, after the first batch of the first
// run): the harness's self-test, that run must fail.
//
// On a mismatch the run stops; the operation sequence is shrunk (delta debugging,
// replaying from empty grids) and the shortest failing sequence found is printed.
//
// Known differences (g_known below) are steered around unless --strict, which shows
// them failing. OpenVDB limits kept out of the sequences in every mode: its fill loops
// overflow int32 (`x = tileMax + 1`) once a box reaches the last 4096 voxels below
// INT32_MAX on an axis, so fill boxes stay below 2^31 - 4096 (all other operations use
// the whole range); integer values stay within +-2^30 (int32) and +-2^62 (int64), as
// OpenVDB's prune computes max - min in the value type, which overflows beyond that.
#ifndef OXVDB_VDB_COMPARE_H
#define OXVDB_VDB_COMPARE_H

#include <oxvdb.h>

#include <openvdb/openvdb.h>
#include <openvdb/tools/Prune.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cinttypes>
#include <climits>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <map>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

namespace vdbcmp {

using openvdb::Coord;
using openvdb::CoordBBox;
using openvdb::Index;

// ------------------------------------------------------------------------------------
// Random numbers: splitmix64, own range reduction (same sequence on every platform).

struct Rng {
    uint64_t s;
    explicit Rng(uint64_t seed) : s(seed) {}
    uint64_t next()
    {
        uint64_t z = (s += 0x9E3779B97F4A7C15ULL);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
        return z ^ (z >> 31);
    }
    uint64_t below(uint64_t n) { return next() % n; }
    int64_t range(int64_t lo, int64_t hi) { return lo + int64_t(next() % uint64_t(hi - lo + 1)); }
    bool chance(double p) { return double(next() >> 11) * (1.0 / 9007199254740992.0) < p; }
};

inline uint64_t mixSeed(uint64_t seed, const char* name)
{
    uint64_t h = 0xcbf29ce484222325ULL;
    for (const char* c = name; *c; ++c) h = (h ^ uint64_t(*c)) * 0x100000001b3ULL;
    Rng r(seed ^ h);
    return r.next();
}

constexpr int64_t I32MIN = INT32_MIN, I32MAX = INT32_MAX;
// Fill boxes stay below the last root region of each axis (see the top comment).
constexpr int64_t FILL_MAX = I32MAX - 4096;

inline int32_t clamp32(int64_t v) { return int32_t(std::min(I32MAX, std::max(I32MIN, v))); }

inline std::string fmt(const char* f, ...) __attribute__((format(printf, 1, 2)));
inline std::string fmt(const char* f, ...)
{
    char buf[1024];
    va_list ap;
    va_start(ap, f);
    vsnprintf(buf, sizeof buf, f, ap);
    va_end(ap);
    return buf;
}

inline std::string cstr(const oxvdb_coord& c) { return fmt("(%d,%d,%d)", c.x, c.y, c.z); }
inline std::string cstr(const Coord& c) { return fmt("(%d,%d,%d)", c.x(), c.y(), c.z()); }
inline std::string bstr(const oxvdb_bbox& b) { return cstr(b.min) + ".." + cstr(b.max); }
inline Coord vc(const oxvdb_coord& c) { return Coord(c.x, c.y, c.z); }
inline oxvdb_coord oc(const Coord& c) { return oxvdb_coord{c.x(), c.y(), c.z()}; }
inline bool ceq(const oxvdb_coord& a, const oxvdb_coord& b) { return a.x == b.x && a.y == b.y && a.z == b.z; }
inline bool cless(const oxvdb_coord& a, const oxvdb_coord& b)
{
    if (a.x != b.x) return a.x < b.x;
    if (a.y != b.y) return a.y < b.y;
    return a.z < b.z;
}

// ------------------------------------------------------------------------------------
// Per-type glue: the oxvdb functions of one value type, the OpenVDB grid type, value
// conversion, comparison, printing and the random value palettes.

#define OX_API(S)                                                                      \
    using Grid = oxvdb_grid_##S;                                                       \
    using Acc = oxvdb_accessor_##S;                                                    \
    using Iter = oxvdb_value_iter_##S;                                                 \
    using Cursor = oxvdb_leaf_cursor_##S;                                              \
    using Leaf = oxvdb_leaf_##S;                                                       \
    using Item = oxvdb_value_item_##S;                                                 \
    static constexpr const char* name = #S;                                            \
    static constexpr auto grid_new = &oxvdb_grid_##S##_new;                            \
    static constexpr auto grid_free = &oxvdb_grid_##S##_free;                          \
    static constexpr auto active_voxel_count = &oxvdb_grid_##S##_active_voxel_count;   \
    static constexpr auto leaf_count = &oxvdb_grid_##S##_leaf_count;                   \
    static constexpr auto node_count = &oxvdb_grid_##S##_node_count;                   \
    static constexpr auto active_bbox = &oxvdb_grid_##S##_active_bbox;                 \
    static constexpr auto background = &oxvdb_grid_##S##_background;                  \
    static constexpr auto set_background = &oxvdb_grid_##S##_set_background;          \
    static constexpr auto set_scale_translation = &oxvdb_grid_##S##_set_scale_translation; \
    static constexpr auto get = &oxvdb_grid_##S##_get;                                 \
    static constexpr auto probe = &oxvdb_grid_##S##_probe;                             \
    static constexpr auto is_on = &oxvdb_grid_##S##_is_on;                             \
    static constexpr auto set = &oxvdb_grid_##S##_set;                                 \
    static constexpr auto set_only = &oxvdb_grid_##S##_set_only;                       \
    static constexpr auto set_off = &oxvdb_grid_##S##_set_off;                         \
    static constexpr auto set_active = &oxvdb_grid_##S##_set_active;                   \
    static constexpr auto fill = &oxvdb_grid_##S##_fill;                               \
    static constexpr auto add_tile = &oxvdb_grid_##S##_add_tile;                       \
    static constexpr auto clear = &oxvdb_grid_##S##_clear;                             \
    static constexpr auto prune = &oxvdb_grid_##S##_prune;                             \
    static constexpr auto voxelize = &oxvdb_grid_##S##_voxelize_active_tiles;          \
    static constexpr auto get_batch = &oxvdb_grid_##S##_get_batch;                     \
    static constexpr auto set_batch = &oxvdb_grid_##S##_set_batch;                     \
    static constexpr auto acc_new = &oxvdb_accessor_##S##_new;                         \
    static constexpr auto acc_free = &oxvdb_accessor_##S##_free;                       \
    static constexpr auto acc_get = &oxvdb_accessor_##S##_get;                         \
    static constexpr auto acc_probe = &oxvdb_accessor_##S##_probe;                     \
    static constexpr auto acc_is_on = &oxvdb_accessor_##S##_is_on;                     \
    static constexpr auto acc_set = &oxvdb_accessor_##S##_set;                         \
    static constexpr auto acc_set_off = &oxvdb_accessor_##S##_set_off;                 \
    static constexpr auto acc_set_active = &oxvdb_accessor_##S##_set_active;           \
    static constexpr auto acc_probe_leaf = &oxvdb_accessor_##S##_probe_leaf;           \
    static constexpr auto acc_get_batch = &oxvdb_accessor_##S##_get_batch;             \
    static constexpr auto acc_set_batch = &oxvdb_accessor_##S##_set_batch;             \
    static constexpr auto acc_clear = &oxvdb_accessor_##S##_clear;                     \
    static constexpr auto it_new = &oxvdb_value_iter_##S##_new;                        \
    static constexpr auto it_free = &oxvdb_value_iter_##S##_free;                      \
    static constexpr auto it_next = &oxvdb_value_iter_##S##_next;                      \
    static constexpr auto it_chunk = &oxvdb_value_iter_##S##_next_chunk;               \
    static constexpr auto cur_new = &oxvdb_leaf_cursor_##S##_new;                      \
    static constexpr auto cur_free = &oxvdb_leaf_cursor_##S##_free;                    \
    static constexpr auto cur_count = &oxvdb_leaf_cursor_##S##_count;                  \
    static constexpr auto cur_next = &oxvdb_leaf_cursor_##S##_next;                    \
    static constexpr auto cur_at = &oxvdb_leaf_cursor_##S##_at;

// Scalars stored as themselves in leaves (float, double, int32, int64).
template <class CVT, class GridT>
struct Scalar {
    using CV = CVT;
    using VGrid = GridT;
    using VV = typename GridT::ValueType;
    static constexpr bool kBits = false, kMask = false;
    static VV toV(CV v) { return VV(v); }
    static CV toC(VV v) { return CV(v); }
    static bool eq(CV a, CV b) { return a == b; }
    static bool less(CV a, CV b) { return a < b; }
    static CV neg(CV v) { return CV(-v); }
    static CV plant(CV v) { return v == CV(1) ? CV(2) : CV(1); }
};

struct TF32 : Scalar<float, openvdb::FloatGrid> {
    OX_API(f32)
    static std::string str(float v) { return fmt("%.9g", double(v)); }
    static float pick(Rng& r, float bg)
    {
        static const float pal[] = {0.f, 1.f, -1.f, 0.5f, 2.25f, 1e-9f, -3e30f, 7.f};
        switch (r.below(10)) {
        case 0: return bg;
        case 1: return -bg;
        case 2:
        case 3: return float(r.range(-400, 400)) / 4.f;
        default: return pal[r.below(8)];
        }
    }
    static float tol(Rng& r)
    {
        static const float t[] = {0.5f, 1e-3f, 3.f, 1e-8f};
        return r.chance(0.75) ? 0.f : t[r.below(4)];
    }
    static float initBg(Rng& r)
    {
        static const float b[] = {0.f, 1.5f, -2.f, 3.f};
        return b[r.below(4)];
    }
};

struct TF64 : Scalar<double, openvdb::DoubleGrid> {
    OX_API(f64)
    static std::string str(double v) { return fmt("%.17g", v); }
    static double pick(Rng& r, double bg)
    {
        static const double pal[] = {0., 1., -1., 0.5, 2.25, 1e-16, -3e300, 7.};
        switch (r.below(10)) {
        case 0: return bg;
        case 1: return -bg;
        case 2:
        case 3: return double(r.range(-100000, 100000)) / 64.;
        default: return pal[r.below(8)];
        }
    }
    static double tol(Rng& r)
    {
        static const double t[] = {0.5, 1e-3, 3., 1e-15};
        return r.chance(0.75) ? 0. : t[r.below(4)];
    }
    static double initBg(Rng& r)
    {
        static const double b[] = {0., 1.5, -2., 3.};
        return b[r.below(4)];
    }
};

template <class CVT, class GridT, int64_t BIG>
struct IntT : Scalar<CVT, GridT> {
    static std::string str(CVT v) { return fmt("%" PRId64, int64_t(v)); }
    static CVT pick(Rng& r, CVT bg)
    {
        static const CVT pal[] = {0, 1, -1, 5, CVT(BIG), CVT(-BIG), 3, -7};
        switch (r.below(10)) {
        case 0: return bg;
        case 1: return CVT(-bg);
        case 2:
        case 3: return CVT(r.range(-1000, 1000));
        default: return pal[r.below(8)];
        }
    }
    static CVT tol(Rng& r)
    {
        static const CVT t[] = {1, 2, 10, 1000};
        return r.chance(0.75) ? CVT(0) : t[r.below(4)];
    }
    static CVT initBg(Rng& r)
    {
        static const CVT b[] = {0, 1, -3, CVT(BIG)};
        return b[r.below(4)];
    }
};

struct TI32 : IntT<int32_t, openvdb::Int32Grid, (int64_t(1) << 30) - 1> {
    OX_API(i32)
};
struct TI64 : IntT<int64_t, openvdb::Int64Grid, (int64_t(1) << 62) - 1> {
    OX_API(i64)
};

struct TVec3 {
    OX_API(vec3f)
    using CV = oxvdb_vec3f;
    using VGrid = openvdb::Vec3SGrid;
    using VV = openvdb::Vec3s;
    static constexpr bool kBits = false, kMask = false;
    static VV toV(CV v) { return VV(v.x, v.y, v.z); }
    static CV toC(const VV& v) { return CV{v.x(), v.y(), v.z()}; }
    static bool eq(CV a, CV b) { return a.x == b.x && a.y == b.y && a.z == b.z; }
    static bool less(CV a, CV b)
    {
        if (a.x != b.x) return a.x < b.x;
        if (a.y != b.y) return a.y < b.y;
        return a.z < b.z;
    }
    static CV neg(CV v) { return CV{-v.x, -v.y, -v.z}; }
    static CV plant(CV v) { return CV{v.x == 1.f ? 2.f : 1.f, v.y, v.z}; }
    static std::string str(CV v)
    {
        return fmt("{%.9g,%.9g,%.9g}", double(v.x), double(v.y), double(v.z));
    }
    static CV pick(Rng& r, CV bg)
    {
        static const CV pal[] = {{0, 0, 0}, {1, 2, 3}, {1, 2, 3.5f}, {-1, -1, -1},
                                 {0, 0, 1e-9f}, {0.5f, 0, 0}, {1, 2, 2.5f}, {7, -7, 0}};
        switch (r.below(10)) {
        case 0: return bg;
        case 1: return neg(bg);
        case 2:
            return CV{float(r.range(-40, 40)) / 4.f, float(r.range(-40, 40)) / 4.f,
                      float(r.range(-40, 40)) / 4.f};
        default: return pal[r.below(8)];
        }
    }
    static CV tol(Rng& r)
    {
        static const CV t[] = {{0.5f, 0.5f, 0.5f}, {1, 1, 1}, {0, 0, 1}, {3, 0, 0}};
        return r.chance(0.75) ? CV{0, 0, 0} : t[r.below(4)];
    }
    static CV initBg(Rng& r)
    {
        static const CV b[] = {{0, 0, 0}, {1, 2, 3}, {-0.5f, 0, 0.5f}};
        return b[r.below(3)];
    }
};

struct TBool {
    OX_API(bool)
    using CV = bool;
    using VGrid = openvdb::BoolGrid;
    using VV = bool;
    static constexpr bool kBits = true, kMask = false;
    static VV toV(CV v) { return v; }
    static CV toC(VV v) { return v; }
    static bool eq(CV a, CV b) { return a == b; }
    static bool less(CV a, CV b) { return a < b; }
    static CV neg(CV v) { return !v; }
    static CV plant(CV v) { return !v; }
    static std::string str(CV v) { return v ? "true" : "false"; }
    static CV pick(Rng& r, CV bg) { return r.chance(0.2) ? bg : r.chance(0.5); }
    static CV tol(Rng& r) { return r.chance(0.2); }
    static CV initBg(Rng& r) { return r.chance(0.3); }
};

// Mask grids: no values. oxvdb ignores value arguments and reports the active state;
// OpenVDB's MaskGrid is fed value == state everywhere (set: true; fill / add_tile: the
// state), which makes its tile values equal their states too.
struct TMask {
    OX_API(mask)
    using CV = bool;
    using VGrid = openvdb::MaskGrid;
    using VV = bool;
    static constexpr bool kBits = true, kMask = true;
    static VV toV(CV v) { return v; }
    static CV toC(VV v) { return v; }
    static bool eq(CV a, CV b) { return a == b; }
    static bool less(CV a, CV b) { return a < b; }
    static CV neg(CV v) { return !v; }
    static CV plant(CV v) { return !v; }
    static std::string str(CV v) { return v ? "true" : "false"; }
    static CV pick(Rng&, CV) { return true; }
    static CV tol(Rng& r) { return r.chance(0.2); }
    static CV initBg(Rng&) { return false; }
};

// A value in a vector that is never std::vector<bool> (its data() goes to the C API).
template <class CV>
struct W {
    CV v;
};

// ------------------------------------------------------------------------------------
// Operations

enum Kind {
    K_SET,
    K_SET_ONLY,
    K_SET_OFF,
    K_SET_ACTIVE,
    K_FILL,
    K_ADD_TILE,
    K_PRUNE,
    K_CLEAR,
    K_SET_BG,
    K_VOXELIZE,
    K_SET_BATCH,
    K_READ,       // level: 0 get, 1 probe, 2 is_on
    K_READ_BATCH, // get_batch
    K_PROBE_LEAF, // accessor probe_leaf
    K_ACC_CLEAR,
    K_PLANT, // oxvdb only: the deliberate mismatch
};

template <class CV>
struct Op {
    Kind k;
    int acc = -1; // -1: grid / tree; 0 or 1: that oxvdb accessor / the OpenVDB accessor
    oxvdb_coord p{0, 0, 0};
    oxvdb_bbox box{{0, 0, 0}, {0, 0, 0}};
    CV v{};
    bool on = false;
    uint32_t level = 0;
    std::vector<oxvdb_coord> cs;
    std::vector<W<CV>> vs;
};

struct Box64 {
    int64_t lo[3], hi[3];
};

// ------------------------------------------------------------------------------------
// Check bookkeeping

struct Report {
    bool failed = false;
    std::vector<std::string> msgs;
    void fail(const std::string& m)
    {
        if (!failed) failed = true;
        if (msgs.size() < 10) msgs.push_back(m);
    }
};

inline long g_passed = 0, g_failed = 0;

// Known oxvdb-vs-OpenVDB differences. Without --strict the harness steers around each
// (counting how often), so that the rest stays comparable; --strict feeds both sides
// the raw sequence and lets them fail.
inline bool g_strict = false;
struct Known {
    const char* what;
    const char* workaround;
    long hits;
};
inline Known g_known[3] = {
    {"set_only(xyz, v) with v == background where no root entry covers xyz: OpenVDB's "
     "RootNode::setValueOnly adds an empty upper internal node (node count level 2 "
     "+1), oxvdb adds nothing",
     "the OpenVDB call is skipped (it changes no value)", 0},
    {"vec3f prune with tolerance > 0: OpenVDB tests (max - v) > tolerance with Vec3's "
     "lexicographic operator>, oxvdb per component, so OpenVDB merges nodes oxvdb keeps",
     "vec3f prunes use tolerance 0", 0},
    {"bool prune with tolerance true: OpenVDB treats all bool values as equal (leaf tile "
     "value: all true ? true : false; internal nodes: the first value), oxvdb merges "
     "only equal values",
     "bool prunes use tolerance false", 0},
};

struct Options {
    uint64_t seed = 1;
    int seeds = 2;
    int batches = 24;
    int ops = 40;
    bool plant = false;
    bool shrink = true;
    bool showOps = false;
    std::string type = "all";
};

// ------------------------------------------------------------------------------------
// One comparison session: an oxvdb grid and an OpenVDB grid fed the same operations.

template <class T>
class Session {
public:
    using CV = typename T::CV;
    using VGrid = typename T::VGrid;
    using VTree = typename VGrid::TreeType;
    using VLeaf = typename VTree::LeafNodeType;
    using Item = typename T::Item;

    Report rep;
    bool counting; // count checks into g_passed / g_failed

    Session(CV bg, bool count) : counting(count), mBg(bg)
    {
        mV = VGrid::create(T::toV(bg));
        mVA.reset(new typename VGrid::Accessor(mV->getAccessor()));
        if (!ok(T::grid_new(bg, &mG), "grid_new")) return;
        for (auto& a : mAcc) ok(T::acc_new(mG, &a), "accessor_new");
        ok(T::acc_new(mG, &mReader), "accessor_new");
    }
    ~Session()
    {
        for (auto& a : mAcc) T::acc_free(a);
        T::acc_free(mReader);
        T::grid_free(mG);
    }
    Session(const Session&) = delete;
    Session& operator=(const Session&) = delete;

    VTree& vtree() { return mV->tree(); }

    // Applies one operation to both sides; read ops are compared here.
    bool apply(const Op<CV>& op)
    {
        VTree& t = vtree();
        auto& va = *mVA;
        const bool viaAcc = op.acc >= 0;
        typename T::Acc* a = viaAcc ? mAcc[op.acc] : nullptr;
        const Coord p = vc(op.p);
        switch (op.k) {
        case K_SET: {
            if (!ok(viaAcc ? T::acc_set(a, op.p, op.v) : T::set(mG, op.p, op.v), "set"))
                return false;
            const auto v = vv(op.v, true);
            if (viaAcc) va.setValue(p, v); else t.setValue(p, v);
            break;
        }
        case K_SET_ONLY:
            if (!ok(T::set_only(mG, op.p, op.v), "set_only")) return false;
            if (T::kMask) break; // no effect (oxvdb's docs)
            if (!g_strict && T::eq(op.v, T::toC(t.background())) && t.getValueDepth(p) < 0) {
                if (counting) ++g_known[0].hits; // KNOWN 0
                break;
            }
            t.setValueOnly(p, T::toV(op.v));
            break;
        case K_SET_OFF:
            if (!ok(viaAcc ? T::acc_set_off(a, op.p) : T::set_off(mG, op.p), "set_off"))
                return false;
            if (viaAcc) va.setValueOff(p); else t.setValueOff(p);
            break;
        case K_SET_ACTIVE:
            if (!ok(T::set_active(mG, op.p, op.on), "set_active")) return false;
            t.setActiveState(p, op.on);
            break;
        case K_FILL:
            if (!ok(T::fill(mG, op.box, op.v, op.on), "fill")) return false;
            t.fill(CoordBBox(vc(op.box.min), vc(op.box.max)), vv(op.v, op.on),
                   op.on);
            va.clear();
            break;
        case K_ADD_TILE:
            if (!ok(T::add_tile(mG, op.level, op.p, op.v, op.on), "add_tile")) return false;
            t.addTile(op.level, p, vv(op.v, op.on), op.on);
            va.clear();
            break;
        case K_PRUNE:
            if (!ok(T::prune(mG, op.v), "prune")) return false;
            openvdb::tools::prune(t, T::toV(op.v), /*threaded=*/false);
            va.clear();
            break;
        case K_CLEAR:
            if (!ok(T::clear(mG), "clear")) return false;
            t.clear();
            va.clear();
            break;
        case K_SET_BG:
            if (!ok(T::set_background(mG, op.v), "set_background")) return false;
            t.root().setBackground(T::toV(op.v), true);
            mBg = op.v;
            va.clear();
            break;
        case K_VOXELIZE:
            if (!ok(T::voxelize(mG), "voxelize_active_tiles")) return false;
            t.voxelizeActiveTiles(/*threaded=*/false);
            va.clear();
            break;
        case K_SET_BATCH: {
            const CV* vals = reinterpret_cast<const CV*>(op.vs.data());
            if (!ok(viaAcc ? T::acc_set_batch(a, op.cs.data(), vals, op.cs.size())
                           : T::set_batch(mG, op.cs.data(), vals, op.cs.size()),
                    "set_batch"))
                return false;
            for (size_t i = 0; i < op.cs.size(); ++i) {
                const auto v = vv(op.vs[i].v, true);
                if (viaAcc) va.setValue(vc(op.cs[i]), v); else t.setValue(vc(op.cs[i]), v);
            }
            break;
        }
        case K_READ: {
            typename T::VV vv;
            const bool von = viaAcc ? va.probeValue(p, vv) : t.probeValue(p, vv);
            const CV want = T::toC(vv);
            CV got{};
            bool gon = false;
            if (op.level == 0) {
                if (!ok(viaAcc ? T::acc_get(a, op.p, &got) : T::get(mG, op.p, &got), "get"))
                    return false;
                check(T::eq(got, want), "read", [&] {
                    return fmt("get%s%s = %s, OpenVDB %s", viaAcc ? "(accessor) " : " ",
                               cstr(op.p).c_str(), T::str(got).c_str(), T::str(want).c_str());
                });
            } else if (op.level == 1) {
                if (!ok(viaAcc ? T::acc_probe(a, op.p, &got, &gon)
                               : T::probe(mG, op.p, &got, &gon),
                        "probe"))
                    return false;
                check(T::eq(got, want) && gon == von, "read", [&] {
                    return fmt("probe%s%s = %s/%d, OpenVDB %s/%d", viaAcc ? "(accessor) " : " ",
                               cstr(op.p).c_str(), T::str(got).c_str(), gon,
                               T::str(want).c_str(), von);
                });
            } else {
                if (!ok(viaAcc ? T::acc_is_on(a, op.p, &gon) : T::is_on(mG, op.p, &gon),
                        "is_on"))
                    return false;
                check(gon == von, "read", [&] {
                    return fmt("is_on%s%s = %d, OpenVDB %d", viaAcc ? "(accessor) " : " ",
                               cstr(op.p).c_str(), gon, von);
                });
            }
            break;
        }
        case K_READ_BATCH: {
            std::vector<W<CV>> got(op.cs.size());
            CV* out = reinterpret_cast<CV*>(got.data());
            if (!ok(viaAcc ? T::acc_get_batch(a, op.cs.data(), op.cs.size(), out)
                           : T::get_batch(mG, op.cs.data(), op.cs.size(), out),
                    "get_batch"))
                return false;
            size_t bad = op.cs.size();
            for (size_t i = 0; i < op.cs.size() && bad == op.cs.size(); ++i) {
                const CV want = T::toC(viaAcc ? va.getValue(vc(op.cs[i])) : t.getValue(vc(op.cs[i])));
                if (!T::eq(got[i].v, want)) bad = i;
            }
            check(bad == op.cs.size(), "read", [&] {
                return fmt("get_batch%s[%zu] at %s = %s, OpenVDB %s", viaAcc ? "(accessor)" : "",
                           bad, cstr(op.cs[bad]).c_str(), T::str(got[bad].v).c_str(),
                           T::str(T::toC(t.getValue(vc(op.cs[bad])))).c_str());
            });
            break;
        }
        case K_PROBE_LEAF: {
            typename T::Leaf leaf;
            bool found = false;
            if (!ok(T::acc_probe_leaf(mAcc[op.acc < 0 ? 0 : op.acc], op.p, &leaf, &found),
                    "probe_leaf"))
                return false;
            const VLeaf* vl = va.probeConstLeaf(p);
            check(found == (vl != nullptr), "read", [&] {
                return fmt("accessor probe_leaf%s found=%d, OpenVDB %d", cstr(op.p).c_str(),
                           found, vl != nullptr);
            });
            if (found && vl) compareLeaf(leaf, *vl, "accessor probe_leaf");
            break;
        }
        case K_ACC_CLEAR:
            if (!ok(T::acc_clear(mAcc[op.acc < 0 ? 0 : op.acc]), "accessor_clear")) return false;
            break;
        case K_PLANT: {
            CV cur{};
            bool on = false;
            if (!ok(T::probe(mG, op.p, &cur, &on), "probe")) return false;
            if (T::kMask) {
                if (!ok(T::set_active(mG, op.p, !on), "set_active")) return false;
            } else if (!ok(T::set_only(mG, op.p, T::plant(cur)), "set_only")) {
                return false;
            }
            break;
        }
        }
        return !rep.failed;
    }

    // Compares the whole state; `touched`: regions whose every voxel is probed (+margin).
    bool compare(const std::vector<Box64>& touched, Rng& rng)
    {
        VTree& t = vtree();
        // Background.
        CV obg{};
        if (!ok(T::background(mG, &obg), "background")) return false;
        check(T::eq(obg, T::toC(t.background())), "background", [&] {
            return fmt("background %s, OpenVDB %s", T::str(obg).c_str(),
                       T::str(T::toC(t.background())).c_str());
        });
        // Counts.
        uint64_t n = 0;
        if (!ok(T::active_voxel_count(mG, &n), "active_voxel_count")) return false;
        check(n == t.activeVoxelCount(), "active voxel count", [&] {
            return fmt("active voxel count %" PRIu64 ", OpenVDB %" PRIu64, n,
                       uint64_t(t.activeVoxelCount()));
        });
        if (!ok(T::leaf_count(mG, &n), "leaf_count")) return false;
        check(n == t.leafCount(), "leaf count", [&] {
            return fmt("leaf count %" PRIu64 ", OpenVDB %u", n, unsigned(t.leafCount()));
        });
        const std::vector<openvdb::Index32> nc = t.nodeCount();
        for (uint32_t level = 0; level < 4; ++level) {
            if (!ok(T::node_count(mG, level, &n), "node_count")) return false;
            check(n == nc[level], "node count", [&] {
                return fmt("node count level %u: %" PRIu64 ", OpenVDB %u", level, n,
                           unsigned(nc[level]));
            });
        }
        // Active bounding box.
        oxvdb_bbox ob{};
        bool ofound = false;
        if (!ok(T::active_bbox(mG, &ob, &ofound), "active_bbox")) return false;
        CoordBBox vb;
        const bool vfound = t.evalActiveVoxelBoundingBox(vb);
        check(ofound == vfound && (!vfound || (vc(ob.min) == vb.min() && vc(ob.max) == vb.max())),
              "active bbox", [&] {
                  return fmt("active bbox %s%s, OpenVDB %s%s", ofound ? "" : "none ",
                             ofound ? bstr(ob).c_str() : "", vfound ? "" : "none ",
                             vfound ? (cstr(vb.min()) + ".." + cstr(vb.max())).c_str() : "");
              });
        compareLeaves(rng);
        compareValues();
        compareRegions(touched, rng);
        return !rep.failed;
    }

    CV background() const { return mBg; }
    typename T::Grid* grid() { return mG; }

private:
    typename T::Grid* mG = nullptr;
    typename T::Acc* mAcc[2] = {nullptr, nullptr};
    typename T::Acc* mReader = nullptr;
    typename VGrid::Ptr mV;
    std::unique_ptr<typename VGrid::Accessor> mVA;
    CV mBg;

    // The OpenVDB value for an oxvdb value: mask grids get `maskValue` (see TMask).
    static typename T::VV vv(const CV& v, bool maskValue)
    {
        if constexpr (T::kMask) {
            (void)v;
            return maskValue;
        } else {
            (void)maskValue;
            return T::toV(v);
        }
    }

    bool ok(oxvdb_status s, const char* what)
    {
        if (s == OXVDB_STATUS_OK) return true;
        rep.fail(fmt("oxvdb %s failed: %s: %s", what, oxvdb_status_name(s),
                     oxvdb_last_error_message()));
        if (counting) ++g_failed;
        return false;
    }

    template <class F>
    void check(bool cond, const char*, F&& msg)
    {
        if (cond) {
            if (counting) ++g_passed;
        } else {
            rep.fail(msg());
            if (counting) ++g_failed;
        }
    }

    static CV oxLeafValue(const typename T::Leaf& l, int i)
    {
        if constexpr (T::kBits) {
            return (l.values[i >> 6] >> (i & 63)) & 1;
        } else {
            return l.values[i];
        }
    }

    // One leaf view against an OpenVDB leaf: origin, 512 values, 8 mask words.
    void compareLeaf(const typename T::Leaf& l, const VLeaf& vl, const char* what)
    {
        check(vc(l.origin) == vl.origin(), "leaf", [&] {
            return fmt("%s: origin %s, OpenVDB %s", what, cstr(l.origin).c_str(),
                       cstr(vl.origin()).c_str());
        });
        int badMask = -1, badVal = -1;
        const auto& m = vl.getValueMask();
        for (int w = 0; w < 8 && badMask < 0; ++w)
            if (l.value_mask[w] != m.template getWord<uint64_t>(w)) badMask = w;
        if constexpr (T::kMask) {
            for (int w = 0; w < 8 && badVal < 0; ++w)
                if (l.values[w] != l.value_mask[w]) badVal = w * 64;
        }
        for (int i = 0; i < 512 && badVal < 0; ++i)
            if (!T::eq(oxLeafValue(l, i), T::toC(vl.getValue(Index(i))))) badVal = i;
        check(badMask < 0, "leaf", [&] {
            return fmt("%s: leaf %s value mask word %d = %016" PRIx64 ", OpenVDB %016" PRIx64,
                       what, cstr(l.origin).c_str(), badMask, l.value_mask[badMask],
                       m.template getWord<uint64_t>(badMask));
        });
        check(badVal < 0, "leaf", [&] {
            const int i = badVal;
            const Coord c = vl.origin() + Coord(i >> 6, (i >> 3) & 7, i & 7);
            return fmt("%s: leaf %s voxel %d %s value %s, OpenVDB %s", what,
                       cstr(l.origin).c_str(), i, cstr(c).c_str(),
                       T::str(oxLeafValue(l, i)).c_str(),
                       T::str(T::toC(vl.getValue(Index(i)))).c_str());
        });
    }

    void compareLeaves(Rng& rng)
    {
        const VTree& t = vtree();
        typename T::Cursor* cur = nullptr;
        if (!ok(T::cur_new(mG, &cur), "leaf_cursor_new")) return;
        size_t count = 0;
        ok(T::cur_count(cur, &count), "leaf_cursor_count");
        std::vector<oxvdb_coord> ox;
        std::vector<const void*> views;
        typename T::Leaf l;
        bool found = true;
        bool leafOk = true;
        while (true) {
            if (!ok(T::cur_next(cur, &l, &found), "leaf_cursor_next")) break;
            if (!found) break;
            ox.push_back(l.origin);
            views.push_back(l.values);
            const VLeaf* vl = t.probeConstLeaf(vc(l.origin));
            if (!vl) {
                if (leafOk)
                    check(false, "leaf", [&] {
                        return fmt("oxvdb leaf at %s: OpenVDB has none there",
                                   cstr(l.origin).c_str());
                    });
                leafOk = false;
                continue;
            }
            const size_t before = rep.msgs.size();
            compareLeaf(l, *vl, "leaf cursor");
            if (rep.msgs.size() != before) leafOk = false;
            if (!leafOk) break;
        }
        check(count == ox.size() || !leafOk, "leaf", [&] {
            return fmt("leaf cursor count %zu, next gave %zu", count, ox.size());
        });
        // _at agrees with _next.
        for (int k = 0; k < 3 && !ox.empty() && leafOk; ++k) {
            const size_t i = rng.below(ox.size());
            typename T::Leaf a;
            if (!ok(T::cur_at(cur, i, &a), "leaf_cursor_at")) break;
            check(ceq(a.origin, ox[i]) && static_cast<const void*>(a.values) == views[i],
                  "leaf", [&] {
                      return fmt("leaf cursor at(%zu) %s, next gave %s", i,
                                 cstr(a.origin).c_str(), cstr(ox[i]).c_str());
                  });
        }
        T::cur_free(cur);
        if (!leafOk) return;
        std::vector<oxvdb_coord> vdb;
        for (auto it = t.cbeginLeaf(); it; ++it) vdb.push_back(oc(it->origin()));
        const bool same = ox.size() == vdb.size() &&
                          std::equal(ox.begin(), ox.end(), vdb.begin(), ceq);
        if (same) {
            check(true, "leaf origins", [] { return std::string(); });
            return;
        }
        auto so = ox, sv = vdb;
        std::sort(so.begin(), so.end(), cless);
        std::sort(sv.begin(), sv.end(), cless);
        std::vector<oxvdb_coord> onlyOx, onlyV;
        std::set_difference(so.begin(), so.end(), sv.begin(), sv.end(),
                            std::back_inserter(onlyOx), cless);
        std::set_difference(sv.begin(), sv.end(), so.begin(), so.end(),
                            std::back_inserter(onlyV), cless);
        check(false, "leaf origins", [&] {
            if (onlyOx.empty() && onlyV.empty())
                return fmt("leaf origins: same set of %zu, different order", ox.size());
            return fmt("leaf origins: %zu only in oxvdb (first %s), %zu only in OpenVDB "
                       "(first %s)",
                       onlyOx.size(), onlyOx.empty() ? "-" : cstr(onlyOx[0]).c_str(),
                       onlyV.size(), onlyV.empty() ? "-" : cstr(onlyV[0]).c_str());
        });
    }

    struct Entry {
        oxvdb_coord c;
        uint32_t dim, level;
        CV v;
        bool on;
    };
    static bool entryLess(const Entry& a, const Entry& b)
    {
        if (!ceq(a.c, b.c)) return cless(a.c, b.c);
        return a.level < b.level;
    }
    static bool entryEq(const Entry& a, const Entry& b)
    {
        return ceq(a.c, b.c) && a.dim == b.dim && a.level == b.level && T::eq(a.v, b.v) &&
               a.on == b.on;
    }
    static std::string estr(const Entry& e)
    {
        return fmt("%s dim %u level %u value %s %s", cstr(e.c).c_str(), e.dim, e.level,
                   T::str(e.v).c_str(), e.on ? "on" : "off");
    }
    static uint32_t levelOfDim(uint32_t dim)
    {
        return dim == 1 ? 0 : dim == 8 ? 1 : dim == 128 ? 2 : dim == 4096 ? 3 : 99;
    }

    // Drains an iterator with next_chunk; entries get levels from their extents.
    // tilesOnly: skip voxels; skipBg: also skip internal-node tiles holding *skipBg.
    bool drain(uint32_t filter, bool on, std::vector<Entry>& out, bool tilesOnly,
               const CV* skipBg = nullptr)
    {
        typename T::Iter* it = nullptr;
        if (!ok(T::it_new(mG, filter, &it), "value_iter_new")) return false;
        constexpr size_t CAP = 4096;
        std::vector<oxvdb_coord> cs(CAP);
        std::unique_ptr<CV[]> vs(new CV[CAP]);
        std::vector<uint32_t> ds(CAP);
        bool good = true;
        while (true) {
            size_t got = 0;
            if (!ok(T::it_chunk(it, CAP, cs.data(), vs.get(), ds.data(), &got),
                    "value_iter_next_chunk")) {
                good = false;
                break;
            }
            for (size_t i = 0; i < got; ++i) {
                if (tilesOnly && ds[i] == 1) continue;
                if (skipBg && ds[i] < 4096 && T::eq(vs[i], *skipBg)) continue;
                out.push_back(Entry{cs[i], ds[i], levelOfDim(ds[i]), vs[i], on});
            }
            if (got < CAP) break;
        }
        T::it_free(it);
        return good;
    }

    // Sorted-set comparison with the first differences spelled out.
    void compareSets(std::vector<Entry> ox, std::vector<Entry> vdb, const char* what)
    {
        if (ox.size() == vdb.size() && std::equal(ox.begin(), ox.end(), vdb.begin(), entryEq)) {
            check(true, what, [] { return std::string(); });
            return;
        }
        std::sort(ox.begin(), ox.end(), entryLess);
        std::sort(vdb.begin(), vdb.end(), entryLess);
        if (ox.size() == vdb.size() && std::equal(ox.begin(), ox.end(), vdb.begin(), entryEq)) {
            check(false, what, [&] {
                return fmt("%s: same %zu entries, different order", what, ox.size());
            });
            return;
        }
        std::string m = fmt("%s: oxvdb %zu entries, OpenVDB %zu;", what, ox.size(), vdb.size());
        size_t i = 0, j = 0;
        int shown = 0;
        while ((i < ox.size() || j < vdb.size()) && shown < 4) {
            if (i < ox.size() && j < vdb.size() && entryEq(ox[i], vdb[j])) {
                ++i, ++j;
            } else if (j >= vdb.size() || (i < ox.size() && entryLess(ox[i], vdb[j]))) {
                m += "\n      only oxvdb:   " + estr(ox[i++]), ++shown;
            } else if (i >= ox.size() || entryLess(vdb[j], ox[i])) {
                m += "\n      only OpenVDB: " + estr(vdb[j++]), ++shown;
            } else {
                m += "\n      oxvdb   " + estr(ox[i++]) + "\n      OpenVDB " + estr(vdb[j++]);
                ++shown;
            }
        }
        check(false, what, [&] { return m; });
    }

    void compareValues()
    {
        const VTree& t = vtree();
        // Value-on iteration: chunk export, then next() against it for the first items.
        std::vector<Entry> oxOn;
        if (!drain(OXVDB_VALUE_FILTER_ON, true, oxOn, false)) return;
        {
            typename T::Iter* it = nullptr;
            if (!ok(T::it_new(mG, OXVDB_VALUE_FILTER_ON, &it), "value_iter_new")) return;
            Item item;
            bool found = true;
            size_t i = 0;
            bool same = true;
            for (; i < oxOn.size() + 1 && i < 2000 && same; ++i) {
                if (!ok(T::it_next(it, &item, &found), "value_iter_next")) break;
                if (!found) break;
                const Entry e{item.coord, item.dim, item.level, item.value, item.active};
                same = i < oxOn.size() && entryEq(e, oxOn[i]);
                if (!same)
                    check(false, "iter", [&] {
                        return fmt("value iterator next() item %zu: %s; next_chunk gave %s", i,
                                   estr(e).c_str(),
                                   i < oxOn.size() ? estr(oxOn[i]).c_str() : "nothing");
                    });
            }
            if (same) {
                check(i == std::min<size_t>(oxOn.size(), 2000) ||
                          (i == 2000 && oxOn.size() >= 2000),
                      "iter", [&] {
                          return fmt("value iterator next() ended after %zu items, "
                                     "next_chunk gave %zu",
                                     i, oxOn.size());
                      });
            }
            T::it_free(it);
        }
        static const uint32_t kDim[4] = {1, 8, 128, 4096};
        std::vector<Entry> vOn;
        vOn.reserve(oxOn.size());
        for (auto it = t.cbeginValueOn(); it; ++it) {
            const Index level = it.getLevel();
            vOn.push_back(Entry{oc(it.getCoord()), kDim[level & 3], uint32_t(level), T::toC(*it),
                                true});
        }
        compareSets(oxOn, vOn, "value-on iteration");

        // Tiles (position, level, value, state): the active ones from the on iterations,
        // the inactive ones from the off iteration (OpenVDB: the value-off iterator above
        // the leaves), leaving out internal-node tiles that are inactive background.
        std::vector<Entry> oxT, vT;
        for (const Entry& e : oxOn)
            if (e.dim > 1) oxT.push_back(e);
        for (const Entry& e : vOn)
            if (e.level > 0) vT.push_back(e);
        compareSets(std::move(oxT), std::move(vT), "active tiles");
        const CV bg = T::toC(t.background());
        std::vector<Entry> oxOff;
        if (!drain(OXVDB_VALUE_FILTER_OFF, false, oxOff, true, &bg)) return;
        std::vector<Entry> vOff;
        vOff.reserve(oxOff.size());
        auto it = t.cbeginValueOff();
        it.setMaxDepth(it.getLeafDepth() - 1);
        for (; it; ++it) {
            const Index level = it.getLevel();
            const CV v = T::toC(*it);
            if (level < 3 && T::eq(v, bg)) continue;
            vOff.push_back(Entry{oc(it.getCoord()), kDim[level & 3], uint32_t(level), v, false});
        }
        compareSets(std::move(oxOff), std::move(vOff), "inactive tiles");
    }

    // Every voxel of small regions (+margin), samples of large ones.
    void compareRegions(const std::vector<Box64>& touched, Rng& rng)
    {
        const VTree& t = vtree();
        openvdb::tree::ValueAccessor<const VTree> va(t);
        std::vector<oxvdb_coord> pts;
        const int64_t M = 2;
        for (const Box64& b : touched) {
            int64_t lo[3], hi[3], vol = 1;
            for (int a = 0; a < 3; ++a) {
                lo[a] = std::max(I32MIN, b.lo[a] - M);
                hi[a] = std::min(I32MAX, b.hi[a] + M);
                vol *= hi[a] - lo[a] + 1;
            }
            if (vol <= 1000) {
                for (int64_t x = lo[0]; x <= hi[0]; ++x)
                    for (int64_t y = lo[1]; y <= hi[1]; ++y)
                        for (int64_t z = lo[2]; z <= hi[2]; ++z)
                            pts.push_back(oxvdb_coord{int32_t(x), int32_t(y), int32_t(z)});
                continue;
            }
            // Corners of the box and of the margin, then points on and near the faces and
            // node boundaries, then uniform points.
            for (int k = 0; k < 8; ++k) {
                pts.push_back(oxvdb_coord{clamp32(k & 1 ? b.hi[0] : b.lo[0]),
                                          clamp32(k & 2 ? b.hi[1] : b.lo[1]),
                                          clamp32(k & 4 ? b.hi[2] : b.lo[2])});
                pts.push_back(oxvdb_coord{clamp32(k & 1 ? hi[0] : lo[0]),
                                          clamp32(k & 2 ? hi[1] : lo[1]),
                                          clamp32(k & 4 ? hi[2] : lo[2])});
            }
            for (int k = 0; k < 600; ++k) {
                int64_t c[3];
                for (int a = 0; a < 3; ++a) c[a] = rng.range(lo[a], hi[a]);
                if (k % 2 == 0) { // on / next to a face
                    const int a = int(rng.below(3));
                    const int64_t f = rng.chance(0.5) ? b.lo[a] : b.hi[a];
                    c[a] = std::max(lo[a], std::min(hi[a], f + rng.range(-2, 2)));
                } else if (k % 4 == 1) { // next to a node boundary (8, 128 or 4096)
                    const int a = int(rng.below(3));
                    const int64_t s = int64_t(8) << (4 * rng.below(3));
                    const int64_t edge = (c[a] & ~(s - 1)) + (rng.chance(0.5) ? 0 : s);
                    c[a] = std::max(lo[a], std::min(hi[a], edge + rng.range(-1, 0)));
                }
                pts.push_back(oxvdb_coord{int32_t(c[0]), int32_t(c[1]), int32_t(c[2])});
            }
        }
        if (pts.empty()) return;
        std::vector<W<CV>> batch(pts.size());
        if (!ok(T::get_batch(mG, pts.data(), pts.size(), reinterpret_cast<CV*>(batch.data())),
                "get_batch"))
            return;
        size_t bad = pts.size();
        std::string why;
        for (size_t i = 0; i < pts.size() && bad == pts.size(); ++i) {
            typename T::VV vv;
            const bool von = va.probeValue(vc(pts[i]), vv);
            const CV want = T::toC(vv);
            CV got{};
            bool gon = false;
            const bool viaAcc = (i & 1) != 0;
            if (!ok(viaAcc ? T::acc_probe(mReader, pts[i], &got, &gon)
                           : T::probe(mG, pts[i], &got, &gon),
                    "probe"))
                return;
            if (!T::eq(got, want) || gon != von) {
                bad = i;
                why = fmt("%s %s: value %s %s, OpenVDB %s %s", viaAcc ? "accessor probe" : "probe",
                          cstr(pts[i]).c_str(), T::str(got).c_str(), gon ? "on" : "off",
                          T::str(want).c_str(), von ? "on" : "off");
            } else if (!T::eq(batch[i].v, want)) {
                bad = i;
                why = fmt("get_batch %s: %s, OpenVDB %s", cstr(pts[i]).c_str(),
                          T::str(batch[i].v).c_str(), T::str(want).c_str());
            }
        }
        check(bad == pts.size(), "regions",
              [&] { return fmt("region values (%zu points): ", pts.size()) + why; });
    }
};

// ------------------------------------------------------------------------------------
// The operation generator.

template <class T>
class Gen {
public:
    using CV = typename T::CV;
    explicit Gen(Rng& r) : mR(r)
    {
        auto rnd32 = [&] { return int64_t(int32_t(uint32_t(mR.next()))); };
        mCenters = {
            {0, 0, 0},
            {4096, -4096, 127},
            {I32MIN, I32MIN, I32MIN},
            {I32MAX, I32MAX, I32MAX},
            {I32MIN, I32MAX, -1},
            {FILL_MAX, -FILL_MAX - 1, FILL_MAX},
            {rnd32(), rnd32(), rnd32()},
            {rnd32(), rnd32(), rnd32()},
        };
    }

    oxvdb_coord point()
    {
        static const int64_t radii[] = {3, 12, 40, 100, 300, 700, 5000};
        const auto& c = mCenters[mR.below(mCenters.size())];
        const int64_t R = radii[mR.below(7)];
        return oxvdb_coord{clamp32(c[0] + mR.range(-R, R)), clamp32(c[1] + mR.range(-R, R)),
                           clamp32(c[2] + mR.range(-R, R))};
    }

    oxvdb_bbox fillBox()
    {
        const oxvdb_coord p = point();
        const int32_t pc[3] = {p.x, p.y, p.z};
        int64_t lo[3], hi[3];
        const uint64_t kind = mR.below(10);
        if (kind < 6) { // small, unaligned
            for (int a = 0; a < 3; ++a) {
                lo[a] = pc[a];
                hi[a] = lo[a] + mR.range(0, mR.chance(0.5) ? 7 : 20);
            }
        } else { // node-aligned, faces sometimes nudged
            const int64_t S = kind < 8 ? 8 : kind < 9 ? 128 : 4096;
            const int64_t nudge = S == 4096 ? 128 : 1;
            for (int a = 0; a < 3; ++a) {
                lo[a] = int64_t(pc[a]) & ~(S - 1);
                hi[a] = lo[a] + S * mR.range(1, S == 8 ? 4 : 2) - 1;
            }
            const int faces = S == 128 ? 1 : 2;
            for (int f = 0; f < faces; ++f) {
                if (!mR.chance(0.6)) continue;
                const int a = int(mR.below(3));
                const int64_t d = mR.chance(0.5) ? nudge : -nudge;
                if (mR.chance(0.5)) lo[a] += d; else hi[a] += d;
                if (lo[a] > hi[a]) std::swap(lo[a], hi[a]);
            }
        }
        oxvdb_bbox b;
        int32_t* mn[3] = {&b.min.x, &b.min.y, &b.min.z};
        int32_t* mx[3] = {&b.max.x, &b.max.y, &b.max.z};
        for (int a = 0; a < 3; ++a) {
            if (hi[a] > FILL_MAX) { // keep the box's shape, below OpenVDB's limit
                lo[a] -= hi[a] - FILL_MAX;
                hi[a] = FILL_MAX;
            }
            if (lo[a] < I32MIN) lo[a] = I32MIN;
            *mn[a] = int32_t(lo[a]);
            *mx[a] = int32_t(hi[a]);
        }
        return b;
    }

    // Active tiles by level (OpenVDB side), to keep voxelize_active_tiles small.
    template <class Tree>
    static bool smallActiveTiles(const Tree& t)
    {
        int big = 0;
        auto it = t.cbeginValueOn();
        it.setMaxDepth(it.getLeafDepth() - 1);
        for (; it; ++it)
            if (it.getLevel() >= 2 || ++big > 64) return false;
        return true;
    }

    template <class Tree>
    Op<CV> next(const Tree& t, CV bg)
    {
        Op<CV> op;
        const uint64_t roll = mR.below(1000);
        op.acc = mR.chance(0.45) ? int(mR.below(2)) : -1;
        op.p = point();
        op.v = T::pick(mR, bg);
        op.on = mR.chance(0.6);
        if (roll < 260) {
            op.k = K_SET;
        } else if (roll < 300) {
            op.k = K_SET_ONLY;
            op.acc = -1;
        } else if (roll < 370) {
            op.k = K_SET_OFF;
        } else if (roll < 440) {
            op.k = K_SET_ACTIVE;
            op.acc = -1;
        } else if (roll < 530) {
            op.k = K_FILL;
            op.acc = -1;
            op.box = fillBox();
        } else if (roll < 590) {
            op.k = K_ADD_TILE;
            op.acc = -1;
            const uint64_t l = mR.below(20);
            op.level = l < 4 ? 0 : l < 11 ? 1 : l < 17 ? 2 : 3;
        } else if (roll < 620) {
            op.k = K_PRUNE;
            op.acc = -1;
            op.v = tolerance();
        } else if (roll < 628) {
            op.k = K_CLEAR;
            op.acc = -1;
        } else if (roll < 660) {
            op.k = T::kMask ? K_PRUNE : K_SET_BG;
            op.acc = -1;
            if (T::kMask) op.v = tolerance();
        } else if (roll < 670) {
            op.k = smallActiveTiles(t) ? K_VOXELIZE : K_PRUNE;
            op.acc = -1;
            if (op.k == K_PRUNE) op.v = tolerance();
        } else if (roll < 700) {
            op.k = K_SET_BATCH;
            const size_t n = size_t(mR.range(1, 24));
            for (size_t i = 0; i < n; ++i) {
                op.cs.push_back(mR.chance(0.7) ? near(op.p) : point());
                op.vs.push_back(W<CV>{T::pick(mR, bg)});
            }
        } else if (roll < 900) {
            op.k = K_READ;
            op.level = uint32_t(mR.below(3));
        } else if (roll < 930) {
            op.k = K_READ_BATCH;
            const size_t n = size_t(mR.range(1, 40));
            for (size_t i = 0; i < n; ++i) op.cs.push_back(mR.chance(0.7) ? near(op.p) : point());
        } else if (roll < 990) {
            op.k = K_PROBE_LEAF;
            if (op.acc < 0) op.acc = 0;
        } else {
            op.k = K_ACC_CLEAR;
            if (op.acc < 0) op.acc = 1;
        }
        return op;
    }

private:
    Rng& mR;
    std::vector<std::array<int64_t, 3>> mCenters;

    // KNOWN 1 (vec3f) and 2 (bool): prune tolerances OpenVDB treats differently.
    CV tolerance()
    {
        const CV t = T::tol(mR);
        constexpr int known = std::is_same_v<T, TVec3> ? 1 : std::is_same_v<T, TBool> ? 2 : -1;
        if constexpr (known >= 0) {
            if (!g_strict && !T::eq(t, CV{})) {
                ++g_known[known].hits;
                return CV{};
            }
        }
        return t;
    }

    oxvdb_coord near(const oxvdb_coord& p)
    {
        return oxvdb_coord{clamp32(int64_t(p.x) + mR.range(-9, 9)),
                           clamp32(int64_t(p.y) + mR.range(-9, 9)),
                           clamp32(int64_t(p.z) + mR.range(-9, 9))};
    }
};

// The region an op touches (what compareRegions probes), if any.
template <class CV>
bool touchedBox(const Op<CV>& op, Box64& b)
{
    auto point = [&](const oxvdb_coord& c, int64_t s) {
        const int64_t cc[3] = {c.x, c.y, c.z};
        for (int a = 0; a < 3; ++a) {
            b.lo[a] = cc[a] & ~(s - 1);
            b.hi[a] = b.lo[a] + s - 1;
        }
    };
    switch (op.k) {
    case K_SET:
    case K_SET_ONLY:
    case K_SET_OFF:
    case K_SET_ACTIVE:
    case K_PLANT:
        point(op.p, 1);
        return true;
    case K_ADD_TILE: {
        static const int64_t dim[4] = {1, 8, 128, 4096};
        point(op.p, dim[op.level & 3]);
        return true;
    }
    case K_FILL:
        b.lo[0] = op.box.min.x, b.lo[1] = op.box.min.y, b.lo[2] = op.box.min.z;
        b.hi[0] = op.box.max.x, b.hi[1] = op.box.max.y, b.hi[2] = op.box.max.z;
        return true;
    case K_SET_BATCH: // the first coordinate (the others: leaves and iteration)
        point(op.cs[0], 1);
        return true;
    default:
        return false;
    }
}

template <class T>
std::string opStr(const Op<typename T::CV>& op)
{
    const char* via = op.acc < 0 ? "" : op.acc == 0 ? " [accessor 0]" : " [accessor 1]";
    switch (op.k) {
    case K_SET: return fmt("set(%s, %s)%s", cstr(op.p).c_str(), T::str(op.v).c_str(), via);
    case K_SET_ONLY: return fmt("set_only(%s, %s)", cstr(op.p).c_str(), T::str(op.v).c_str());
    case K_SET_OFF: return fmt("set_off(%s)%s", cstr(op.p).c_str(), via);
    case K_SET_ACTIVE: return fmt("set_active(%s, %s)", cstr(op.p).c_str(), op.on ? "true" : "false");
    case K_FILL:
        return fmt("fill(%s, %s, %s)", bstr(op.box).c_str(), T::str(op.v).c_str(),
                   op.on ? "true" : "false");
    case K_ADD_TILE:
        return fmt("add_tile(level %u, %s, %s, %s)", op.level, cstr(op.p).c_str(),
                   T::str(op.v).c_str(), op.on ? "true" : "false");
    case K_PRUNE: return fmt("prune(tolerance %s)", T::str(op.v).c_str());
    case K_CLEAR: return "clear()";
    case K_SET_BG: return fmt("set_background(%s)", T::str(op.v).c_str());
    case K_VOXELIZE: return "voxelize_active_tiles()";
    case K_SET_BATCH: {
        std::string s = "set_batch(";
        for (size_t i = 0; i < op.cs.size(); ++i)
            s += (i ? ", " : "") + cstr(op.cs[i]) + "=" + T::str(op.vs[i].v);
        return s + ")" + via;
    }
    case K_READ: {
        static const char* n[] = {"get", "probe", "is_on"};
        return fmt("%s(%s)%s   [read, compared]", n[op.level % 3], cstr(op.p).c_str(), via);
    }
    case K_READ_BATCH: {
        std::string s = "get_batch(";
        for (size_t i = 0; i < op.cs.size(); ++i) s += (i ? ", " : "") + cstr(op.cs[i]);
        return s + ")" + via + "   [read, compared]";
    }
    case K_PROBE_LEAF: return fmt("probe_leaf(%s) [accessor %d]   [read, compared]", cstr(op.p).c_str(), op.acc);
    case K_ACC_CLEAR: return fmt("accessor %d clear()", op.acc);
    case K_PLANT: return fmt("PLANT: oxvdb-only change of the voxel at %s", cstr(op.p).c_str());
    }
    return "?";
}

// Replays `ops` from empty grids; returns the report (failed or not).
template <class T>
Report replay(typename T::CV bg, const std::vector<Op<typename T::CV>>& ops, uint64_t seed)
{
    Session<T> s(bg, false);
    std::vector<Box64> touched;
    for (const auto& op : ops) {
        Box64 b;
        if (touchedBox(op, b)) touched.push_back(b);
        if (!s.apply(op)) return s.rep;
    }
    Rng r(seed);
    s.compare(touched, r);
    return s.rep;
}

// Delta debugging: the shortest failing subsequence found within the budget.
template <class T>
std::vector<Op<typename T::CV>> shrink(typename T::CV bg, std::vector<Op<typename T::CV>> ops,
                                       uint64_t seed)
{
    const auto t0 = std::chrono::steady_clock::now();
    int replays = 0;
    auto budgetLeft = [&] {
        return replays < 4000 &&
               std::chrono::steady_clock::now() - t0 < std::chrono::seconds(40);
    };
    size_t chunk = std::max<size_t>(1, ops.size() / 2);
    while (budgetLeft()) {
        bool removed = false;
        for (size_t start = 0; start < ops.size() && budgetLeft();) {
            std::vector<Op<typename T::CV>> cand;
            cand.reserve(ops.size());
            for (size_t i = 0; i < ops.size(); ++i)
                if (i < start || i >= start + chunk) cand.push_back(ops[i]);
            ++replays;
            if (replay<T>(bg, cand, seed).failed) {
                ops.swap(cand);
                removed = true;
            } else {
                start += chunk;
            }
        }
        if (chunk == 1 && !removed) break;
        if (!removed) chunk = std::max<size_t>(1, chunk / 2);
    }
    return ops;
}

template <class T>
bool runOne(const Options& o, uint64_t seed, bool plant)
{
    using CV = typename T::CV;
    const auto t0 = std::chrono::steady_clock::now();
    Rng rng(mixSeed(seed, T::name));
    const CV bg = T::initBg(rng);
    Gen<T> gen(rng);
    Session<T> s(bg, true);
    std::vector<Op<CV>> history;
    long opsDone = 0;
    bool failed = s.rep.failed;
    int batch = 0;
    for (; batch < o.batches && !failed; ++batch) {
        std::vector<Box64> touched;
        for (int i = 0; i < o.ops && !failed; ++i) {
            Op<CV> op = gen.next(s.vtree(), s.background());
            Box64 b;
            if (touchedBox(op, b)) touched.push_back(b);
            history.push_back(op);
            ++opsDone;
            if (!s.apply(op)) failed = true;
        }
        if (plant && batch == 0 && !failed) {
            Op<CV> op;
            op.k = K_PLANT;
            op.p = history.front().p; // preferably a voxel that a leaf holds
            for (auto h = history.rbegin(); h != history.rend(); ++h)
                if (h->k == K_SET && s.vtree().probeConstLeaf(vc(h->p))) {
                    op.p = h->p;
                    break;
                }
            Box64 b;
            touchedBox(op, b);
            touched.push_back(b);
            history.push_back(op);
            std::printf("  planting a mismatch: oxvdb-only change at %s\n", cstr(op.p).c_str());
            if (!s.apply(op)) failed = true;
        }
        if (!failed && !s.compare(touched, rng)) failed = true;
    }
    const double secs =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!failed) {
        const auto nc = s.vtree().nodeCount();
        std::printf("ok   %-5s seed %-6" PRIu64 " %d batches, %ld ops (%.2f s); at the end %u "
                    "leaves, %u + %u internal nodes, %" PRIu64 " active voxels\n",
                    T::name, seed, batch, opsDone, secs, unsigned(nc[0]), unsigned(nc[1]),
                    unsigned(nc[2]), uint64_t(s.vtree().activeVoxelCount()));
        return true;
    }
    std::printf("FAIL %-5s seed %-6" PRIu64 " MISMATCH in batch %d after %ld ops (%.2f s)\n",
                T::name, seed, batch - 1, opsDone, secs);
    for (const auto& m : s.rep.msgs) std::printf("    %s\n", m.c_str());
    std::printf("  rerun: vdb_compare --type %s --seed %" PRIu64 " --seeds 1%s\n", T::name, seed,
                plant ? " --plant" : "");
    if (o.showOps) {
        std::printf("  all %zu ops (background %s):\n", history.size(), T::str(bg).c_str());
        for (const auto& op : history) std::printf("    %s\n", opStr<T>(op).c_str());
    }
    if (o.shrink) {
        const uint64_t rseed = 12345;
        if (!replay<T>(bg, history, rseed).failed) {
            std::printf("  (replay from scratch does not fail: not shrunk)\n");
        } else {
            const auto t1 = std::chrono::steady_clock::now();
            const auto small = shrink<T>(bg, history, rseed);
            const Report r = replay<T>(bg, small, rseed);
            std::printf("  minimal failing sequence (%zu of %zu ops, shrunk in %.1f s), %s grid "
                        "with background %s, empty at the start:\n",
                        small.size(), history.size(),
                        std::chrono::duration<double>(std::chrono::steady_clock::now() - t1)
                            .count(),
                        T::name, T::str(bg).c_str());
            for (const auto& op : small) std::printf("    %s\n", opStr<T>(op).c_str());
            std::printf("  then:\n");
            for (const auto& m : r.msgs) std::printf("    %s\n", m.c_str());
        }
    }
    return false;
}

template <class T>
int runType(const Options& o, bool& plantPending)
{
    int failures = 0;
    for (int i = 0; i < o.seeds; ++i) {
        const bool plant = plantPending;
        plantPending = false;
        if (!runOne<T>(o, o.seed + uint64_t(i), plant)) ++failures;
    }
    return failures;
}

inline long envLong(const char* name, long dflt)
{
    const char* v = std::getenv(name);
    return v && *v ? std::strtol(v, nullptr, 10) : dflt;
}

// The value types are split over two translation units (OpenVDB compiles slowly):
// vdb_compare.cpp runs f32, f64, i32; types_b.cpp runs i64, bool, vec3f, mask.
// Each returns the number of failed runs and adds its runs to `runs`.
int runGroupA(const Options& o, bool& plantPending, int& runs, bool& any);
int runGroupB(const Options& o, bool& plantPending, int& runs, bool& any);

// Whether --type selects the type `name` (and records that something matched).
inline bool wanted(const Options& o, const char* name, bool& any)
{
    const bool w = o.type == "all" || o.type == name;
    any |= w;
    return w;
}

} // namespace vdbcmp

#endif
