// Morphology (issue 5, item 6): oxvdb_grid_<T>_dilate / _erode against OpenVDB's
// tools::dilateActiveValues / tools::erodeActiveValues (threaded, as by default), for
// 6, 18 and 26 neighbours, 1 to 3 iterations and each tile policy. Inputs are built
// with OpenVDB and copied into oxvdb exactly; results must be identical: topology
// (leaves, tiles, node counts), states and values (tolerance 0).
#include "bridge.h"

#include <openvdb/tools/LevelSetSphere.h>
#include <openvdb/tools/Morphology.h>

using namespace tools;
using openvdb::tools::NearestNeighbors;
using openvdb::tools::TilePolicy;

namespace {

template <class T>
struct Morph;
#define MORPH_API(TT, S)                                              \
    template <>                                                       \
    struct Morph<TT> {                                                \
        static constexpr auto dilate = &oxvdb_grid_##S##_dilate;      \
        static constexpr auto erode = &oxvdb_grid_##S##_erode;        \
    };
MORPH_API(TF32, f32)
MORPH_API(TF64, f64)
MORPH_API(TI32, i32)
MORPH_API(TBool, bool)
MORPH_API(TVec3, vec3f)
MORPH_API(TMask, mask)
#undef MORPH_API

const NearestNeighbors kNN[] = {openvdb::tools::NN_FACE, openvdb::tools::NN_FACE_EDGE,
                                openvdb::tools::NN_FACE_EDGE_VERTEX};
const TilePolicy kPolicies[] = {openvdb::tools::IGNORE_TILES, openvdb::tools::EXPAND_TILES,
                                openvdb::tools::PRESERVE_TILES};
const char* policyName(TilePolicy p)
{
    return p == openvdb::tools::IGNORE_TILES ? "ignore"
           : p == openvdb::tools::EXPAND_TILES ? "expand"
                                               : "preserve";
}

// The set of active voxels and tiles of an OpenVDB grid, as (min corner, dim) boxes
// expanded to voxels; used where only the active set can be compared.
template <class G>
std::set<std::tuple<int, int, int>> activeVoxels(const G& g)
{
    std::set<std::tuple<int, int, int>> s;
    for (auto it = g.tree().cbeginValueOn(); it; ++it) {
        openvdb::CoordBBox b;
        it.getBoundingBox(b);
        for (int x = b.min().x(); x <= b.max().x(); ++x)
            for (int y = b.min().y(); y <= b.max().y(); ++y)
                for (int z = b.min().z(); z <= b.max().z(); ++z) s.insert({x, y, z});
    }
    return s;
}

// Runs one dilation or erosion on a copy of `input` on both sides and compares.
// `exact` false: only the active sets are compared (see the mask/preserve note below).
template <class T>
void compareOne(const std::string& what, const typename T::VGrid& input, bool dilate, int n,
                NearestNeighbors nn, TilePolicy policy, bool exact = true)
{
    auto v = input.deepCopy();
    typename T::Grid* o = toOxvdb<T>(*v);
    if (!o) return;
    if (dilate) openvdb::tools::dilateActiveValues(v->tree(), n, nn, policy);
    else openvdb::tools::erodeActiveValues(v->tree(), n, nn, policy);
    const auto fn = dilate ? Morph<T>::dilate : Morph<T>::erode;
    const std::string name = fmt("%s %s n=%d nn=%d %s %s", what.c_str(), dilate ? "dilate" : "erode",
                                 n, int(nn), policyName(policy), T::name);
    if (okStatus(fn(o, n, uint32_t(nn), uint32_t(policy)), name)) {
        if (exact) {
            compareGrids<T>(name, o, *v, 0.0);
        } else {
            // The active sets, voxel by voxel through oxvdb's accessor, and the count.
            uint64_t count = 0;
            okStatus(T::active_voxel_count(o, &count), name + " count");
            check(count == v->tree().activeVoxelCount(), name + ": active voxel count");
            typename T::Acc* acc = nullptr;
            okStatus(T::acc_new(o, &acc), name + " accessor");
            bool same = true;
            for (const auto& [x, y, z] : activeVoxels(*v)) {
                bool on = false;
                okStatus(T::acc_is_on(acc, oxvdb_coord{x, y, z}, &on), name + " is_on");
                same &= on;
            }
            T::acc_free(acc);
            check(same, name + ": active set");
        }
    }
    T::grid_free(o);
}

// A random value of the grid's type, never the background for scalars.
template <class T>
typename T::VV randomValue(Rng& r, const typename T::VGrid& g)
{
    return T::toV(T::pick(r, T::toC(g.background())));
}

// A tile value: random, except that mask grids hold value == state (see compare.h).
template <class T>
typename T::VV tileValue(Rng& r, const typename T::VGrid& g, bool active)
{
    if constexpr (T::kMask) return active;
    else return randomValue<T>(r, g);
}

// `count` random active voxels, a third of them clustered around node boundaries
// (0, +-8, +-128, +-4096 on each axis) and the rest spread over [-300, 300]^3, plus a
// few inactive voxels with non-background values.
template <class T>
typename T::VGrid::Ptr randomSparse(uint64_t seed, int count, typename T::VV background)
{
    auto g = T::VGrid::create(background);
    Rng r(seed);
    auto acc = g->getAccessor();
    static const int edges[] = {0, 8, -8, 128, -128, 4096, -4096};
    for (int i = 0; i < count; ++i) {
        Coord c;
        if (i % 3 == 0) {
            c = Coord(edges[r.below(7)] + int(r.range(-3, 2)),
                      edges[r.below(7)] + int(r.range(-3, 2)),
                      edges[r.below(7)] + int(r.range(-3, 2)));
        } else {
            c = Coord(int(r.range(-300, 300)), int(r.range(-300, 300)), int(r.range(-300, 300)));
        }
        acc.setValueOn(c, randomValue<T>(r, *g));
        if (i % 10 == 0) acc.setValueOff(c.offsetBy(1, 0, 0), randomValue<T>(r, *g));
    }
    // A solid block across leaf and lower-node boundaries, to make dense leaves.
    g->tree().fill(openvdb::CoordBBox(Coord(-20, 120, -4), Coord(19, 140, 13)),
                   randomValue<T>(r, *g), true);
    return g;
}

// Random voxels plus active tiles at the leaf (8^3) and lower-node (128^3) levels, one
// next to voxels and one apart, and inactive tiles with other values; `rootTile` adds an
// active root-level tile (4096^3), which only IGNORE_TILES can take without voxelizing
// 2^36 voxels. `upperTile` false leaves out the active 128^3 tile (2M voxels once
// voxelized, the slowest part of a comparison), for the types run after float.
template <class T>
typename T::VGrid::Ptr withTiles(uint64_t seed, typename T::VV background, bool rootTile,
                                 bool upperTile = true)
{
    auto g = randomSparse<T>(seed, 150, background);
    Rng r(seed + 1);
    auto& tree = g->tree();
    tree.addTile(1, Coord(64, 64, 64), tileValue<T>(r, *g, true), true);
    tree.addTile(1, Coord(-16, 128, 0), tileValue<T>(r, *g, true), true); // by the block
    tree.addTile(1, Coord(-8, -8, -8), tileValue<T>(r, *g, true), true);
    if (upperTile) tree.addTile(2, Coord(-256, 0, 128), tileValue<T>(r, *g, true), true);
    tree.addTile(1, Coord(72, 64, 64), tileValue<T>(r, *g, false), false);
    tree.addTile(2, Coord(-384, 0, 128), tileValue<T>(r, *g, false), false);
    // A voxel touching the lower tile, one leaf away from it.
    tree.setValueOn(Coord(-129, 5, 200), randomValue<T>(r, *g));
    if (rootTile) tree.addTile(3, Coord(8192, 0, -4096), tileValue<T>(r, *g, true), true);
    return g;
}

// Every neighbour count, 1 to 3 iterations and tile policy on random sparse grids and
// grids with tiles, `seeds` times.
template <class T>
void randomCases(const char* what, typename T::VV background, int seeds, bool upperTile,
                 bool exactPreserveDilate = true)
{
    for (uint64_t seed = 1; seed <= uint64_t(seeds); ++seed) {
        auto sparse = randomSparse<T>(seed * 7919, 400, background);
        auto tiles = withTiles<T>(seed * 104729, background, false, upperTile);
        auto rootTile = withTiles<T>(seed * 1299709, background, true, upperTile);
        for (NearestNeighbors nn : kNN) {
            for (int n = 1; n <= 3; ++n) {
                for (TilePolicy p : kPolicies) {
                    const bool exactDilate =
                        exactPreserveDilate || p != openvdb::tools::PRESERVE_TILES;
                    const std::string s = fmt("%s seed %d", what, int(seed));
                    compareOne<T>(s + " sparse", *sparse, true, n, nn, p, exactDilate);
                    compareOne<T>(s + " sparse", *sparse, false, n, nn, p);
                    compareOne<T>(s + " tiles", *tiles, true, n, nn, p, exactDilate);
                    compareOne<T>(s + " tiles", *tiles, false, n, nn, p);
                }
                compareOne<T>(what + std::string(" root tile"), *rootTile, true, n, nn,
                              openvdb::tools::IGNORE_TILES);
                compareOne<T>(what + std::string(" root tile"), *rootTile, false, n, nn,
                              openvdb::tools::IGNORE_TILES);
            }
        }
    }
}

} // namespace

TOOLS_TEST("morphology/sphere")
{
    const struct {
        float radius;
        openvdb::Vec3f center;
        float voxel;
    } spheres[] = {{5.f, {0.f, 0.f, 0.f}, 1.f},
                   {20.5f, {-7.5f, 3.f, 130.f}, 0.5f},
                   {47.f, {-64.f, -63.5f, 64.f}, 1.f}};
    for (const auto& s : spheres) {
        auto sphere = openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(
            s.radius, s.center, s.voxel, 3.f);
        const std::string what = fmt("sphere r=%g", double(s.radius));
        for (NearestNeighbors nn : kNN) {
            for (int n = 1; n <= 3; ++n) {
                for (TilePolicy p : kPolicies) {
                    compareOne<TF32>(what, *sphere, true, n, nn, p);
                    compareOne<TF32>(what, *sphere, false, n, nn, p);
                }
            }
        }
    }
}

TOOLS_TEST("morphology/float") { randomCases<TF32>("float", 2.5f, 2, true); }
TOOLS_TEST("morphology/double") { randomCases<TF64>("double", -1.0, 1, false); }
TOOLS_TEST("morphology/int32") { randomCases<TI32>("int32", 7, 1, true); }
TOOLS_TEST("morphology/bool") { randomCases<TBool>("bool", false, 1, false); }
TOOLS_TEST("morphology/vec3s")
{
    randomCases<TVec3>("vec3s", openvdb::Vec3s(0.f, 0.f, 1.f), 1, false);
}

// MaskGrid dilation with PRESERVE_TILES dilates the mask tree in place (OpenVDB's
// isMask branch): leaves that were dense before the last iteration collapse into tiles
// of value false, those that become dense in the last one are pruned into tiles of value
// true, and a node holding both is not pruned further; which leaves were dense when
// depends on how the leaves were split among threads. oxvdb's result is the canonical
// pruned one, so there only the active sets are compared; everything else is exact.
TOOLS_TEST("morphology/mask") { randomCases<TMask>("mask", false, 1, true, false); }

TOOLS_TEST("morphology/no iterations")
{
    auto g = withTiles<TF32>(3, 1.5f, true);
    for (bool dilate : {true, false})
        for (TilePolicy p : kPolicies)
            for (int n : {0, -2})
                compareOne<TF32>("zero", *g, dilate, n, openvdb::tools::NN_FACE, p);
}
