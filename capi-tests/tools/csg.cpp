// Level-set CSG (oxvdb_grid_*_csg, _csg_move, _csg_copy) and composites (oxvdb_grid_*_composite)
// against OpenVDB's csgUnion / csgIntersection / csgDifference (in place, pruned),
// csg*Copy, and compMax / compMin / compSum / compMul / compReplace.
//
// Inputs are OpenVDB level sets (createLevelSetSphere, createLevelSetBox): overlapping,
// disjoint, nested (one inside the other's interior tiles), straddling internal-node
// boundaries at negative coordinates, with different half widths.
//
// In-place CSG and the composites run the same algorithm as OpenVDB: the results must be
// identical (topology, tiles, node counts, values exactly). oxvdb's _csg_copy returns what
// the in-place form leaves in a copy of `a`, so it is compared exactly with OpenVDB's
// in-place result; OpenVDB's csg*Copy builds its result from leaves only and sign-fills
// it afterwards (other tiles, and leaves that the pruned form drops), so against it the
// test checks the property that matters: the same active voxels with the same values,
// and the same inside/outside sign at every voxel of its leaves.
#include "bridge.h"

#include <openvdb/tools/Composite.h>
#include <openvdb/tools/LevelSetSphere.h>
#include <openvdb/tools/LevelSetPlatonic.h>

using namespace tools;

namespace {

using FloatGrid = openvdb::FloatGrid;
using DoubleGrid = openvdb::DoubleGrid;

template <class G>
typename G::Ptr sphere(float r, openvdb::Vec3f c, float vs = 1.f, float hw = 3.f)
{
    return openvdb::tools::createLevelSetSphere<G>(r, c, vs, hw);
}

FloatGrid::Ptr box(openvdb::Vec3d lo, openvdb::Vec3d hi, float vs = 1.f, float hw = 3.f)
{
    auto xf = openvdb::math::Transform::createLinearTransform(vs);
    return openvdb::tools::createLevelSetBox<FloatGrid>(openvdb::math::BBox<openvdb::Vec3d>(lo, hi),
                                                        *xf, hw);
}

struct Pair {
    const char* name;
    FloatGrid::Ptr a, b;
};

std::vector<Pair> pairs()
{
    using V = openvdb::Vec3f;
    std::vector<Pair> p;
    p.push_back({"overlapping spheres", sphere<FloatGrid>(20.f, V(0, 0, 0)),
                 sphere<FloatGrid>(15.f, V(12, 5, -3))});
    p.push_back({"disjoint spheres", sphere<FloatGrid>(10.f, V(-60, 0, 0)),
                 sphere<FloatGrid>(12.f, V(70, 3, -2))});
    // Big enough for interior tiles at the lower-node level: the small sphere lies wholly
    // under the big one's inside tiles, the hierarchical case.
    p.push_back({"nested spheres", sphere<FloatGrid>(150.f, V(0, 0, 0)),
                 sphere<FloatGrid>(10.f, V(20, -30, 10))});
    p.push_back({"node boundaries, negative", sphere<FloatGrid>(40.f, V(-4096, -128, 4095)),
                 sphere<FloatGrid>(30.f, V(-4070, -100, 4120))});
    p.push_back({"box and sphere, voxel 0.5", box({-20, -5, -9}, {14, 30, 3}, 0.5f),
                 sphere<FloatGrid>(9.f, V(10, 5, 0), 0.5f)});
    p.push_back({"half widths 3 and 2", sphere<FloatGrid>(25.f, V(0, 0, 0), 1.f, 3.f),
                 sphere<FloatGrid>(20.f, V(-20, 10, 4), 1.f, 2.f)});
    p.push_back({"identical spheres", sphere<FloatGrid>(18.f, V(3, 3, 3)),
                 sphere<FloatGrid>(18.f, V(3, 3, 3))});
    return p;
}

const char* opName(uint32_t op)
{
    return op == OXVDB_CSG_UNION ? "union" : op == OXVDB_CSG_INTERSECTION ? "intersection"
                                                                          : "difference";
}

template <class G>
void vdbCsg(G& a, G& b, uint32_t op)
{
    if (op == OXVDB_CSG_UNION) openvdb::tools::csgUnion(a, b);
    else if (op == OXVDB_CSG_INTERSECTION) openvdb::tools::csgIntersection(a, b);
    else openvdb::tools::csgDifference(a, b);
}

FloatGrid::Ptr vdbCsgCopy(const FloatGrid& a, const FloatGrid& b, uint32_t op)
{
    if (op == OXVDB_CSG_UNION) return openvdb::tools::csgUnionCopy(a, b);
    if (op == OXVDB_CSG_INTERSECTION) return openvdb::tools::csgIntersectionCopy(a, b);
    return openvdb::tools::csgDifferenceCopy(a, b);
}

// The property against OpenVDB's csg*Copy: the same active voxels (values within `tol`)
// and, at every voxel of its leaves, the same sign.
void compareWithCopy(const std::string& what, TF32::Grid* o, const FloatGrid& v)
{
    uint64_t count = 0;
    okStatus(TF32::active_voxel_count(o, &count), what + " count");
    check(count == v.tree().activeVoxelCount(),
          what + fmt(": active voxels %" PRIu64 " vs %" PRIu64, count,
                     uint64_t(v.tree().activeVoxelCount())));
    long bad = 0;
    for (auto leaf = v.tree().cbeginLeaf(); leaf; ++leaf) {
        for (Index i = 0; i < 512; ++i) {
            const Coord c = leaf->offsetToGlobalCoord(i);
            float val = 0.f;
            bool on = false;
            okStatus(TF32::probe(o, oc(c), &val, &on), what + " probe");
            const float want = leaf->getValue(i);
            const bool wantOn = leaf->isValueOn(i);
            const bool ok = wantOn ? (on && val == want) : (!on && ((val < 0) == (want < 0)));
            if (!ok && bad++ < 4)
                check(false, what + ": voxel " + cstr(c) + fmt(": %g %s vs %g %s", val,
                                                               on ? "on" : "off", want,
                                                               wantOn ? "on" : "off"));
        }
    }
    check(bad == 0, what + ": active voxels and signs agree");
}

} // namespace

TOOLS_TEST("csg/in_place")
{
    for (const Pair& p : pairs()) {
        for (uint32_t op : {OXVDB_CSG_UNION, OXVDB_CSG_INTERSECTION, OXVDB_CSG_DIFFERENCE}) {
            const std::string what = std::string("csg ") + opName(op) + ", " + p.name;
            auto va = p.a->deepCopy(), vb = p.b->deepCopy();
            vdbCsg(*va, *vb, op);
            TF32::Grid* a = toOxvdb<TF32>(*p.a);
            TF32::Grid* b = toOxvdb<TF32>(*p.b);
            if (okStatus(oxvdb_grid_f32_csg(a, b, op), what)) {
                compareGrids<TF32>(what, a, *va, 0.0);
                compareGrids<TF32>(what + ": b unchanged", b, *p.b, 0.0);
            }
            TF32::grid_free(a);
            TF32::grid_free(b);
        }
    }
}

// OpenVDB documents that csgUnion etc. leave their second grid empty; 10.0.1 leaves the
// nodes it did not steal there. _csg_move leaves b empty as documented, so b is checked
// for that (no leaves, no active voxels, its background kept) instead of against vb.
TOOLS_TEST("csg/move")
{
    for (const Pair& p : pairs()) {
        for (uint32_t op : {OXVDB_CSG_UNION, OXVDB_CSG_INTERSECTION, OXVDB_CSG_DIFFERENCE}) {
            const std::string what = std::string("csg move ") + opName(op) + ", " + p.name;
            auto va = p.a->deepCopy(), vb = p.b->deepCopy();
            vdbCsg(*va, *vb, op);
            TF32::Grid* a = toOxvdb<TF32>(*p.a);
            TF32::Grid* b = toOxvdb<TF32>(*p.b);
            if (okStatus(oxvdb_grid_f32_csg_move(a, b, op), what)) {
                compareGrids<TF32>(what, a, *va, 0.0);
                uint64_t n = 1, leaves = 1;
                float bg = 0;
                okStatus(oxvdb_grid_f32_active_voxel_count(b, &n), what);
                okStatus(oxvdb_grid_f32_leaf_count(b, &leaves), what);
                okStatus(oxvdb_grid_f32_background(b, &bg), what);
                check(n == 0 && leaves == 0 && bg == p.b->background(), what + ": b left empty");
            }
            TF32::grid_free(a);
            TF32::grid_free(b);
        }
    }
}

TOOLS_TEST("csg/copy")
{
    for (const Pair& p : pairs()) {
        for (uint32_t op : {OXVDB_CSG_UNION, OXVDB_CSG_INTERSECTION, OXVDB_CSG_DIFFERENCE}) {
            const std::string what = std::string("csg copy ") + opName(op) + ", " + p.name;
            TF32::Grid* a = toOxvdb<TF32>(*p.a);
            TF32::Grid* b = toOxvdb<TF32>(*p.b);
            TF32::Grid* out = nullptr;
            if (okStatus(oxvdb_grid_f32_csg_copy(a, b, op, &out), what)) {
                auto va = p.a->deepCopy(), vb = p.b->deepCopy();
                vdbCsg(*va, *vb, op);
                compareGrids<TF32>(what + " vs in place", out, *va, 0.0);
                compareWithCopy(what + " vs csg*Copy", out, *vdbCsgCopy(*p.a, *p.b, op));
                compareGrids<TF32>(what + ": a unchanged", a, *p.a, 0.0);
                compareGrids<TF32>(what + ": b unchanged", b, *p.b, 0.0);
                double vs[3] = {0, 0, 0};
                oxvdb_vec3d got{};
                okStatus(oxvdb_grid_f32_voxel_size(out, &got), what + " voxel size");
                vs[0] = got.x;
                check(vs[0] == p.a->voxelSize().x(), what + ": keeps a's transform");
            }
            TF32::grid_free(out);
            TF32::grid_free(a);
            TF32::grid_free(b);
        }
    }
}

TOOLS_TEST("csg/double_and_self")
{
    using V = openvdb::Vec3f;
    auto da = sphere<DoubleGrid>(22.f, V(-5, 0, 0)), db = sphere<DoubleGrid>(16.f, V(14, 0, 2));
    for (uint32_t op : {OXVDB_CSG_UNION, OXVDB_CSG_INTERSECTION, OXVDB_CSG_DIFFERENCE}) {
        const std::string what = std::string("csg f64 ") + opName(op);
        auto va = da->deepCopy(), vb = db->deepCopy();
        vdbCsg(*va, *vb, op);
        TF64::Grid* a = toOxvdb<TF64>(*da);
        TF64::Grid* b = toOxvdb<TF64>(*db);
        if (okStatus(oxvdb_grid_f64_csg(a, b, op), what)) compareGrids<TF64>(what, a, *va, 0.0);
        TF64::grid_free(a);
        TF64::grid_free(b);
    }
    // One grid as both operands: union and intersection keep it, difference empties it.
    auto s = sphere<FloatGrid>(17.f, V(1, 2, 3));
    for (uint32_t op : {OXVDB_CSG_UNION, OXVDB_CSG_INTERSECTION, OXVDB_CSG_DIFFERENCE}) {
        const std::string what = std::string("csg self ") + opName(op);
        auto va = s->deepCopy(), vb = s->deepCopy();
        vdbCsg(*va, *vb, op);
        TF32::Grid* a = toOxvdb<TF32>(*s);
        if (okStatus(oxvdb_grid_f32_csg(a, a, op), what)) compareGrids<TF32>(what, a, *va, 0.0);
        TF32::grid_free(a);
    }
}

TOOLS_TEST("csg/status")
{
    TF32::Grid *a = nullptr, *neg = nullptr, *out = nullptr;
    TF64::Grid* d = nullptr;
    okStatus(TF32::grid_new(3.f, &a), "new");
    okStatus(TF32::grid_new(-3.f, &neg), "new");
    okStatus(TF64::grid_new(3.0, &d), "new");
    check(oxvdb_grid_f32_csg(a, a, 3) == OXVDB_STATUS_INVALID_ENUM, "csg: bad op");
    check(oxvdb_grid_f32_csg(nullptr, a, 0) == OXVDB_STATUS_NULL_POINTER, "csg: null a");
    check(oxvdb_grid_f32_csg(a, nullptr, 0) == OXVDB_STATUS_NULL_POINTER, "csg: null b");
    check(oxvdb_grid_f32_csg(a, reinterpret_cast<TF32::Grid*>(d), 0) ==
              OXVDB_STATUS_WRONG_HANDLE_TYPE,
          "csg: double grid as float");
    check(oxvdb_grid_f32_csg(a, neg, 0) == OXVDB_STATUS_INVALID_ARGUMENT,
          "csg: negative background of b");
    check(oxvdb_grid_f32_csg(neg, a, 1) == OXVDB_STATUS_INVALID_ARGUMENT,
          "csg: negative background of a");
    check(oxvdb_grid_f32_csg_copy(a, a, 0, nullptr) == OXVDB_STATUS_NULL_POINTER,
          "csg_copy: null out");
    check(oxvdb_grid_f32_csg_copy(a, neg, 2, &out) == OXVDB_STATUS_INVALID_ARGUMENT &&
              out == nullptr,
          "csg_copy: error leaves out alone");
    check(oxvdb_grid_f32_composite(a, a, 5) == OXVDB_STATUS_INVALID_ENUM, "composite: bad op");
    TF32::grid_free(a);
    check(oxvdb_grid_f32_csg(a, neg, 0) == OXVDB_STATUS_FREED_HANDLE, "csg: freed a");
    TF32::grid_free(neg);
    TF64::grid_free(d);
}

// ------------------------------------------------------------------------------------
// Composites

namespace {

template <class T>
void vdbComp(typename T::VGrid& a, typename T::VGrid& b, uint32_t op)
{
    switch (op) {
    case OXVDB_COMPOSITE_MAX: openvdb::tools::compMax(a, b); break;
    case OXVDB_COMPOSITE_MIN: openvdb::tools::compMin(a, b); break;
    case OXVDB_COMPOSITE_SUM: openvdb::tools::compSum(a, b); break;
    case OXVDB_COMPOSITE_MUL: openvdb::tools::compMul(a, b); break;
    default: openvdb::tools::compReplace(a, b); break;
    }
}

const char* compName(uint32_t op)
{
    static const char* n[] = {"max", "min", "sum", "mul", "replace"};
    return n[op];
}

// Small values (products and sums stay finite and exact enough to compare exactly).
template <class T>
typename T::CV smallPick(Rng& r, typename T::CV bg)
{
    using CV = typename T::CV;
    if (r.chance(0.2)) return bg;
    if constexpr (std::is_same_v<CV, oxvdb_vec3f>) {
        return CV{float(r.range(-8, 8)) / 4.f, float(r.range(-8, 8)) / 4.f,
                  float(r.range(-8, 8)) / 4.f};
    } else if constexpr (std::is_same_v<CV, bool>) {
        return r.chance(0.5);
    } else if constexpr (std::is_integral_v<CV>) {
        return CV(r.range(-40, 40));
    } else {
        return CV(r.range(-40, 40)) / CV(4);
    }
}

// A grid with random voxels in a few leaves around `center`, active and inactive, plus
// active and inactive tiles at each level, some overlapping the other operand's leaves.
template <class T>
typename T::VGrid::Ptr randomGrid(uint64_t seed, typename T::CV bg, Coord center)
{
    Rng r(seed);
    auto g = T::VGrid::create(T::toV(bg));
    auto& tree = g->tree();
    for (int n = 0; n < 3000; ++n) {
        const Coord c = center.offsetBy(int(r.range(-40, 40)), int(r.range(-40, 40)),
                                        int(r.range(-40, 40)));
        if (r.chance(0.8)) tree.setValue(c, T::toV(smallPick<T>(r, bg)));
        else tree.setValueOff(c, T::toV(smallPick<T>(r, bg)));
    }
    for (int n = 0; n < 6; ++n) {
        const Coord c = center.offsetBy(int(r.range(-300, 300)), int(r.range(-300, 300)),
                                        int(r.range(-300, 300)));
        tree.addTile(1, c, T::toV(smallPick<T>(r, bg)), r.chance(0.6));
    }
    tree.addTile(2, center.offsetBy(int(r.range(-5000, 5000)), 0, 0), T::toV(smallPick<T>(r, bg)),
                 r.chance(0.5));
    tree.addTile(3, center.offsetBy(0, 8192 * int(r.range(-2, 2)), 8192),
                 T::toV(smallPick<T>(r, bg)), r.chance(0.5));
    return g;
}

template <class T, class Fn>
void compositeCase(const char* type, Fn fn)
{
    for (uint32_t op = 0; op <= OXVDB_COMPOSITE_REPLACE; ++op) {
        for (uint64_t seed = 1; seed <= 3; ++seed) {
            Rng r(seed * 77);
            const typename T::CV abg = T::initBg(r), bbg = T::initBg(r);
            auto va0 = randomGrid<T>(seed, abg, Coord(0, 0, 0));
            auto vb0 = randomGrid<T>(seed + 100, bbg, Coord(int(r.range(-60, 60)), 5, -3));
            const std::string what = fmt("composite %s %s seed %d", type, compName(op),
                                         int(seed));
            auto va = va0->deepCopy(), vb = vb0->deepCopy();
            vdbComp<T>(*va, *vb, op);
            typename T::Grid* a = toOxvdb<T>(*va0);
            typename T::Grid* b = toOxvdb<T>(*vb0);
            if (okStatus(fn(a, b, op), what)) {
                compareGrids<T>(what, a, *va, 0.0);
                compareGrids<T>(what + ": b unchanged", b, *vb0, 0.0);
            }
            T::grid_free(a);
            T::grid_free(b);
        }
    }
}

} // namespace

TOOLS_TEST("composite/scalars")
{
    compositeCase<TF32>("f32", oxvdb_grid_f32_composite);
    compositeCase<TF64>("f64", oxvdb_grid_f64_composite);
    compositeCase<TI32>("i32", oxvdb_grid_i32_composite);
    compositeCase<TI64>("i64", oxvdb_grid_i64_composite);
}

TOOLS_TEST("composite/bool_vec3")
{
    compositeCase<TBool>("bool", oxvdb_grid_bool_composite);
    compositeCase<TVec3>("vec3f", oxvdb_grid_vec3f_composite);
}

TOOLS_TEST("composite/level_sets")
{
    // compMax / compMin of level sets: intersection / union without the CSG's pruning.
    for (const Pair& p : pairs()) {
        for (uint32_t op = 0; op <= OXVDB_COMPOSITE_REPLACE; ++op) {
            const std::string what = std::string("composite ") + compName(op) + ", " + p.name;
            auto va = p.a->deepCopy(), vb = p.b->deepCopy();
            vdbComp<TF32>(*va, *vb, op);
            TF32::Grid* a = toOxvdb<TF32>(*p.a);
            TF32::Grid* b = toOxvdb<TF32>(*p.b);
            if (okStatus(oxvdb_grid_f32_composite(a, b, op), what))
                compareGrids<TF32>(what, a, *va, 0.0);
            TF32::grid_free(a);
            TF32::grid_free(b);
        }
    }
}
