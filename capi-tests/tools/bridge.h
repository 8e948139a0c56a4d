// tools_compare: oxvdb's tools (issue 5) against the same tools of OpenVDB 10.0.1.
// Each test file in this folder builds its inputs with OpenVDB, copies them into oxvdb
// grids exactly (`toOxvdb`), runs the tool on both sides and compares the results
// (`compareGrids`): the same topology (leaf origins, active states, tiles, node counts)
// and values within a tolerance. Tests register themselves with TOOLS_TEST; the
// program runs all of them or those whose name contains its first argument.
//
//   tools_compare [NAME-FILTER]
//
// The last line is "tools-test: N passed, M failed" (checks); exit status 0 only when
// nothing failed. The per-type glue (TF32, TF64, TI32, TI64, TBool, TVec3, TMask) is the
// OpenVDB harness's (../openvdb/compare.h).
#ifndef OXVDB_TOOLS_BRIDGE_H
#define OXVDB_TOOLS_BRIDGE_H

#include "../openvdb/compare.h"

#include <functional>
#include <set>
#include <tuple>

namespace tools {

using namespace vdbcmp;

// ------------------------------------------------------------------------------------
// Checks

inline long g_pass = 0, g_fail = 0;
// Set while a mismatch is expected (a planted change): failures are not printed.
inline bool g_quiet = false;

// Counts one check; prints it when it fails. Returns `cond`.
inline bool check(bool cond, const std::string& what)
{
    if (cond) {
        ++g_pass;
    } else {
        ++g_fail;
        if (!g_quiet) std::printf("FAIL %s\n", what.c_str());
    }
    return cond;
}

// Checks an oxvdb status; prints the library's message when it is not OK.
inline bool okStatus(oxvdb_status s, const std::string& what)
{
    if (s == OXVDB_STATUS_OK) return true;
    return check(false, what + ": " + oxvdb_status_name(s) + ": " + oxvdb_last_error_message());
}

struct Test {
    const char* name;
    std::function<void()> run;
};
inline std::vector<Test>& registry()
{
    static std::vector<Test> tests;
    return tests;
}
struct Register {
    Register(const char* name, std::function<void()> run) { registry().push_back({name, run}); }
};
#define TOOLS_CAT2(a, b) a##b
#define TOOLS_CAT(a, b) TOOLS_CAT2(a, b)
// Defines and registers a test: TOOLS_TEST("csg/union") { ... }
#define TOOLS_TEST(NAME)                                                                \
    static void TOOLS_CAT(toolsTest, __LINE__)();                                       \
    static ::tools::Register TOOLS_CAT(toolsReg, __LINE__)(NAME, TOOLS_CAT(toolsTest, __LINE__)); \
    static void TOOLS_CAT(toolsTest, __LINE__)()

// ------------------------------------------------------------------------------------
// Values within a tolerance (absolute; vec3 per component; exact for bool and mask).

template <class T>
inline bool near(typename T::CV a, typename T::CV b, double tol)
{
    if constexpr (std::is_same_v<typename T::CV, oxvdb_vec3f>) {
        return std::fabs(double(a.x) - b.x) <= tol && std::fabs(double(a.y) - b.y) <= tol &&
               std::fabs(double(a.z) - b.z) <= tol;
    } else if constexpr (std::is_same_v<typename T::CV, bool>) {
        return a == b;
    } else {
        return std::fabs(double(a) - double(b)) <= tol;
    }
}

// ------------------------------------------------------------------------------------
// OpenVDB -> oxvdb, exactly

// A new oxvdb grid equal to `v`: background, voxel size and translation (linear
// uniform-or-not scale transforms), every root, upper and lower tile (value, state) and
// every leaf voxel (value, state; inactive ones too, so every leaf of `v`, even one
// holding only inactive background values). The caller frees it.
template <class T>
typename T::Grid* toOxvdb(const typename T::VGrid& v)
{
    typename T::Grid* g = nullptr;
    if (!okStatus(T::grid_new(T::toC(v.background()), &g), "toOxvdb grid_new")) return nullptr;
    const openvdb::Vec3d vs = v.voxelSize();
    const openvdb::Vec3d t = v.transform().indexToWorld(openvdb::Vec3d(0, 0, 0));
    okStatus(T::set_scale_translation(g, oxvdb_vec3d{vs.x(), vs.y(), vs.z()},
                                      oxvdb_vec3d{t.x(), t.y(), t.z()}),
             "toOxvdb set_scale_translation");
    typename T::Acc* acc = nullptr;
    okStatus(T::acc_new(g, &acc), "toOxvdb accessor_new");
    for (auto it = v.tree().cbeginValueAll(); it; ++it) {
        const Coord c = it.getCoord();
        const typename T::CV val = T::toC(*it);
        if (!it.isVoxelValue()) {
            okStatus(T::add_tile(g, uint32_t(it.getLevel()), oc(c), val, it.isValueOn()),
                     "toOxvdb add_tile");
        } else if (it.isValueOn()) {
            okStatus(T::acc_set(acc, oc(c), val), "toOxvdb set");
        } else {
            // Set, then switch off: also makes the leaf where it holds nothing but
            // inactive background values (set_only of the background adds no leaf).
            okStatus(T::acc_set(acc, oc(c), val), "toOxvdb set");
            okStatus(T::acc_set_active(acc, oc(c), false), "toOxvdb set_active");
        }
    }
    T::acc_free(acc);
    return g;
}

// ------------------------------------------------------------------------------------
// oxvdb vs OpenVDB

using TileKey = std::tuple<int32_t, int32_t, int32_t, uint32_t>; // x, y, z, level

// Compares grid `o` with OpenVDB's `v`: background; active voxel count; node counts of
// levels 0-2; the set of leaf origins; every value and state of every leaf (within
// `tol`, states exactly); the tiles of every level (position, level, state, value
// within `tol`), leaving out inactive tiles that hold exactly the background on both
// sides (OpenVDB keeps them in internal nodes where oxvdb may have none). Counts one
// check per item compared; prints at most a few mismatches. Returns true when equal.
template <class T>
bool compareGrids(const std::string& what, typename T::Grid* o, const typename T::VGrid& v,
                  double tol)
{
    using CV = typename T::CV;
    const auto& tree = v.tree();
    bool same = true;
    int shown = 0;
    auto differ = [&](const std::string& m) {
        same = false;
        if (shown++ < 8) check(false, what + ": " + m);
        else ++g_fail;
    };
    CV bg{};
    okStatus(T::background(o, &bg), what + " background");
    if (!T::eq(bg, T::toC(tree.background())))
        differ("background " + T::str(bg) + " vs " + T::str(T::toC(tree.background())));
    uint64_t count = 0;
    okStatus(T::active_voxel_count(o, &count), what + " active_voxel_count");
    if (count != tree.activeVoxelCount())
        differ(fmt("active voxel count %" PRIu64 " vs %" PRIu64, count,
                   uint64_t(tree.activeVoxelCount())));
    const std::vector<openvdb::Index32> nodes = tree.nodeCount();
    for (uint32_t level = 0; level < 3; ++level) {
        uint64_t n = 0;
        okStatus(T::node_count(o, level, &n), what + " node_count");
        if (n != nodes[level])
            differ(fmt("node count at level %u: %" PRIu64 " vs %u", level, n, nodes[level]));
    }
    // Leaves: origins as sets, then every voxel.
    std::set<TileKey> oxLeaves, vdbLeaves;
    typename T::Cursor* cur = nullptr;
    if (okStatus(T::cur_new(o, &cur), what + " leaf_cursor_new")) {
        typename T::Leaf leaf;
        bool found = true;
        while (okStatus(T::cur_next(cur, &leaf, &found), what + " leaf_cursor_next") && found)
            oxLeaves.insert({leaf.origin.x, leaf.origin.y, leaf.origin.z, 0});
        T::cur_free(cur);
    }
    for (auto it = tree.cbeginLeaf(); it; ++it) {
        const Coord c = it->origin();
        vdbLeaves.insert({c.x(), c.y(), c.z(), 0});
    }
    if (oxLeaves != vdbLeaves)
        differ(fmt("leaf origins differ (%zu vs %zu leaves)", oxLeaves.size(), vdbLeaves.size()));
    typename T::Acc* acc = nullptr;
    okStatus(T::acc_new(o, &acc), what + " accessor_new");
    for (auto it = tree.cbeginLeaf(); it && acc; ++it) {
        for (Index i = 0; i < 512; ++i) {
            const Coord c = it->offsetToGlobalCoord(i);
            CV val{};
            bool on = false;
            okStatus(T::acc_probe(acc, oc(c), &val, &on), what + " probe");
            const CV want = T::toC(it->getValue(i));
            const bool wantOn = it->isValueOn(i);
            if (on != wantOn || (!T::kMask && !near<T>(val, want, tol)))
                differ("voxel " + cstr(c) + ": " + T::str(val) + (on ? " on" : " off") +
                       " vs " + T::str(want) + (wantOn ? " on" : " off"));
        }
    }
    T::acc_free(acc);
    // Tiles: (position, level) -> (value, state) on each side.
    std::map<TileKey, std::pair<CV, bool>> oxTiles, vdbTiles;
    const CV vbg = T::toC(tree.background());
    typename T::Iter* iter = nullptr;
    if (okStatus(T::it_new(o, OXVDB_VALUE_FILTER_ALL, &iter), what + " value_iter_new")) {
        typename T::Item item;
        bool found = true;
        while (okStatus(T::it_next(iter, &item, &found), what + " value_iter_next") && found) {
            if (item.level == 0 || (!item.active && T::eq(item.value, vbg))) continue;
            oxTiles[{item.coord.x, item.coord.y, item.coord.z, item.level}] = {item.value,
                                                                               item.active};
        }
        T::it_free(iter);
    }
    for (auto it = tree.cbeginValueAll(); it; ++it) {
        if (it.isVoxelValue()) continue;
        const CV val = T::toC(*it);
        if (!it.isValueOn() && T::eq(val, vbg)) continue;
        const Coord c = it.getCoord();
        vdbTiles[{c.x(), c.y(), c.z(), uint32_t(it.getLevel())}] = {val, it.isValueOn()};
    }
    if (oxTiles.size() != vdbTiles.size())
        differ(fmt("%zu tiles vs %zu", oxTiles.size(), vdbTiles.size()));
    for (const auto& [key, vdb] : vdbTiles) {
        const auto f = oxTiles.find(key);
        const std::string at = fmt("tile (%d,%d,%d) level %u", std::get<0>(key),
                                   std::get<1>(key), std::get<2>(key), std::get<3>(key));
        if (f == oxTiles.end()) {
            differ(at + " missing in oxvdb");
        } else if (f->second.second != vdb.second ||
                   (!T::kMask && !near<T>(f->second.first, vdb.first, tol))) {
            differ(at + ": " + T::str(f->second.first) + " vs " + T::str(vdb.first));
        }
    }
    if (same) check(true, what);
    return same;
}

} // namespace tools

#endif
