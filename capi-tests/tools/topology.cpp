// Topology booleans between grids of two value types (oxvdb_grid_<a>_topology_<b>)
// against OpenVDB's Tree::topologyUnion / topologyIntersection / topologyDifference:
// the same algorithm, so results must be identical (active states, values of `a`, tiles,
// node counts). Inputs mix a level-set sphere with random voxels and active and inactive
// tiles at every level, overlapping each other's nodes both ways, at negative
// coordinates and across node boundaries.
#include "bridge.h"

#include <openvdb/tools/LevelSetSphere.h>

using namespace tools;

namespace {

template <class T>
typename T::CV someValue(Rng& r, typename T::CV bg)
{
    using CV = typename T::CV;
    if constexpr (std::is_same_v<CV, oxvdb_vec3f>) {
        return CV{float(r.range(-8, 8)), 1.f, -2.f};
    } else if constexpr (std::is_same_v<CV, bool>) {
        return r.chance(0.5) != bg;
    } else {
        return CV(r.range(-40, 40));
    }
}

// A tile's value; a mask grid's tiles hold their state (it has no other value).
template <class T>
typename T::VV tileValue(Rng& r, typename T::CV bg, bool on)
{
    if constexpr (T::kMask) return T::toV(on);
    else return T::toV(someValue<T>(r, bg));
}

// Random voxels and tiles around `center`; `sphere` adds a level-set sphere's topology
// (its active band and leaves).
template <class T>
typename T::VGrid::Ptr pattern(uint64_t seed, Coord center, bool sphere)
{
    Rng r(seed);
    const typename T::CV bg = T::initBg(r);
    auto g = T::VGrid::create(T::toV(bg));
    auto& tree = g->tree();
    if (sphere) {
        auto s = openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(
            float(r.range(10, 40)), openvdb::Vec3f(float(center.x()), float(center.y()),
                                                   float(center.z())),
            1.f);
        tree.topologyUnion(s->tree());
    }
    for (int n = 0; n < 2000; ++n) {
        const Coord c = center.offsetBy(int(r.range(-60, 60)), int(r.range(-60, 60)),
                                        int(r.range(-60, 60)));
        if (r.chance(0.75)) tree.setValue(c, T::toV(someValue<T>(r, bg)));
        else tree.setValueOff(c, T::toV(someValue<T>(r, bg)));
    }
    for (int n = 0; n < 12; ++n) {
        const Coord c = center.offsetBy(int(r.range(-200, 200)), int(r.range(-200, 200)),
                                        int(r.range(-200, 200)));
        const Index level = 1 + Index(r.below(2));
        const bool on = r.chance(0.6);
        tree.addTile(level, c, tileValue<T>(r, bg, on), on);
    }
    bool on = r.chance(0.6);
    tree.addTile(3, center.offsetBy(4096 * int(r.range(-1, 1)), 4096, 0),
                 tileValue<T>(r, bg, on), on);
    on = r.chance(0.6);
    tree.addTile(2, center.offsetBy(0, 0, -128 * int(r.range(1, 40))), tileValue<T>(r, bg, on),
                 on);
    // A mask grid has no inactive values: drop what only a value could tell apart
    // (inactive leaves and tiles), which the copy into oxvdb cannot carry either.
    if constexpr (T::kMask) openvdb::tools::pruneInactive(tree);
    return g;
}

const char* opName(uint32_t op)
{
    return op == OXVDB_TOPOLOGY_UNION ? "union" : op == OXVDB_TOPOLOGY_INTERSECTION
                                                      ? "intersection"
                                                      : "difference";
}

template <class TA, class TB, class Fn>
void topologyCase(Fn fn)
{
    const Coord centers[] = {Coord(0, 0, 0), Coord(-4100, -70, 4090), Coord(-9, 130, -257)};
    for (uint64_t seed = 1; seed <= 4; ++seed) {
        const Coord ca = centers[seed % 3];
        const Coord cb = ca.offsetBy(int(seed * 7) - 20, 3, -int(seed));
        auto va0 = pattern<TA>(seed, ca, seed % 2 == 1);
        auto vb0 = pattern<TB>(seed * 31 + 5, cb, seed % 2 == 0);
        for (uint32_t op : {OXVDB_TOPOLOGY_UNION, OXVDB_TOPOLOGY_INTERSECTION,
                            OXVDB_TOPOLOGY_DIFFERENCE}) {
            const std::string what = fmt("topology %s %s/%s seed %d", opName(op), TA::name,
                                         TB::name, int(seed));
            auto va = va0->deepCopy();
            if (op == OXVDB_TOPOLOGY_UNION) va->tree().topologyUnion(vb0->tree());
            else if (op == OXVDB_TOPOLOGY_INTERSECTION) va->tree().topologyIntersection(vb0->tree());
            else va->tree().topologyDifference(vb0->tree());
            // OpenVDB leaves deactivated mask tiles holding `true`; a mask grid has no
            // values (oxvdb's report a voxel's state), so inactive means false.
            if constexpr (TA::kMask) {
                for (auto it = va->tree().beginValueOff(); it; ++it)
                    if (!it.isVoxelValue()) it.setValue(false);
            }
            typename TA::Grid* a = toOxvdb<TA>(*va0);
            typename TB::Grid* b = toOxvdb<TB>(*vb0);
            if (okStatus(fn(a, b, op), what)) {
                compareGrids<TA>(what, a, *va, 0.0);
                compareGrids<TB>(what + ": b unchanged", b, *vb0, 0.0);
            }
            TA::grid_free(a);
            TB::grid_free(b);
        }
    }
}

} // namespace

TOOLS_TEST("topology/same_type")
{
    topologyCase<TF32, TF32>(oxvdb_grid_f32_topology_f32);
    topologyCase<TMask, TMask>(oxvdb_grid_mask_topology_mask);
    topologyCase<TI64, TI64>(oxvdb_grid_i64_topology_i64);
}

TOOLS_TEST("topology/mixed_types")
{
    topologyCase<TF32, TMask>(oxvdb_grid_f32_topology_mask);
    topologyCase<TMask, TF32>(oxvdb_grid_mask_topology_f32);
    topologyCase<TF64, TBool>(oxvdb_grid_f64_topology_bool);
    topologyCase<TBool, TVec3>(oxvdb_grid_bool_topology_vec3f);
    topologyCase<TVec3, TI32>(oxvdb_grid_vec3f_topology_i32);
    topologyCase<TI32, TF64>(oxvdb_grid_i32_topology_f64);
}

TOOLS_TEST("topology/self_and_status")
{
    auto g = pattern<TF32>(9, Coord(0, 0, 0), true);
    for (uint32_t op : {OXVDB_TOPOLOGY_UNION, OXVDB_TOPOLOGY_INTERSECTION,
                        OXVDB_TOPOLOGY_DIFFERENCE}) {
        const std::string what = fmt("topology self %s", opName(op));
        auto v = g->deepCopy();
        auto w = g->deepCopy();
        if (op == OXVDB_TOPOLOGY_UNION) v->tree().topologyUnion(w->tree());
        else if (op == OXVDB_TOPOLOGY_INTERSECTION) v->tree().topologyIntersection(w->tree());
        else v->tree().topologyDifference(w->tree());
        TF32::Grid* a = toOxvdb<TF32>(*g);
        if (okStatus(oxvdb_grid_f32_topology_f32(a, a, op), what))
            compareGrids<TF32>(what, a, *v, 0.0);
        TF32::grid_free(a);
    }
    TF32::Grid* a = nullptr;
    TMask::Grid* m = nullptr;
    okStatus(TF32::grid_new(0.f, &a), "new");
    okStatus(TMask::grid_new(false, &m), "new");
    check(oxvdb_grid_f32_topology_mask(a, m, 3) == OXVDB_STATUS_INVALID_ENUM, "topology: bad op");
    check(oxvdb_grid_f32_topology_mask(nullptr, m, 0) == OXVDB_STATUS_NULL_POINTER,
          "topology: null a");
    check(oxvdb_grid_f32_topology_mask(a, nullptr, 0) == OXVDB_STATUS_NULL_POINTER,
          "topology: null b");
    check(oxvdb_grid_f32_topology_mask(a, reinterpret_cast<TMask::Grid*>(a), 0) ==
              OXVDB_STATUS_WRONG_HANDLE_TYPE,
          "topology: float grid passed as mask");
    TMask::grid_free(m);
    check(oxvdb_grid_f32_topology_mask(a, m, 0) == OXVDB_STATUS_FREED_HANDLE,
          "topology: freed b");
    TF32::grid_free(a);
}
