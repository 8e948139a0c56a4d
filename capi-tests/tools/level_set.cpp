// Level-set tools against OpenVDB 10.0.1: sphere creation (same algorithm: bit for bit),
// platonic solids (both through mesh-to-volume: bit for bit), boxes (OpenVDB uses
// mesh-to-volume, oxvdb the analytic distance: values compared where both are active,
// the rest checked as properties), signed flood fill and
// pruning (same algorithms on the same input: exact), statistics and histograms, and
// the level-set check.
#include "bridge.h"

#include <openvdb/tools/Composite.h>
#include <openvdb/tools/Diagnostics.h>
#include <openvdb/tools/LevelSetPlatonic.h>
#include <openvdb/tools/LevelSetSphere.h>
#include <openvdb/tools/MeshToVolume.h>
#include <openvdb/tools/Prune.h>
#include <openvdb/tools/SignedFloodFill.h>
#include <openvdb/tools/Statistics.h>

using namespace tools;

namespace {

// The level-set family of one value type.
template <class T> struct LS;
template <> struct LS<TF32> {
    static constexpr auto sphere = &oxvdb_level_set_sphere_f32;
    static constexpr auto box = &oxvdb_level_set_box_f32;
    static constexpr auto platonic = &oxvdb_level_set_platonic_f32;
    static constexpr auto flood = &oxvdb_grid_f32_signed_flood_fill;
    static constexpr auto prune_ls = &oxvdb_grid_f32_prune_level_set;
    static constexpr auto prune_inactive = &oxvdb_grid_f32_prune_inactive;
    static constexpr auto check = &oxvdb_grid_f32_check_level_set;
    static constexpr auto stats = &oxvdb_grid_f32_statistics;
    static constexpr auto histogram = &oxvdb_grid_f32_histogram;
    static constexpr auto meta_set_string = &oxvdb_grid_f32_meta_set_string;
    static constexpr auto voxel_size = &oxvdb_grid_f32_voxel_size;
};
template <> struct LS<TF64> {
    static constexpr auto sphere = &oxvdb_level_set_sphere_f64;
    static constexpr auto box = &oxvdb_level_set_box_f64;
    static constexpr auto platonic = &oxvdb_level_set_platonic_f64;
    static constexpr auto flood = &oxvdb_grid_f64_signed_flood_fill;
    static constexpr auto prune_ls = &oxvdb_grid_f64_prune_level_set;
    static constexpr auto prune_inactive = &oxvdb_grid_f64_prune_inactive;
    static constexpr auto check = &oxvdb_grid_f64_check_level_set;
    static constexpr auto stats = &oxvdb_grid_f64_statistics;
    static constexpr auto histogram = &oxvdb_grid_f64_histogram;
    static constexpr auto meta_set_string = &oxvdb_grid_f64_meta_set_string;
    static constexpr auto voxel_size = &oxvdb_grid_f64_voxel_size;
};

oxvdb_vec3f ov(const openvdb::Vec3f& v) { return oxvdb_vec3f{v.x(), v.y(), v.z()}; }

struct SphereCase {
    float radius;
    openvdb::Vec3f center;
    float voxel, half;
};
// Several radii (one under the 1.5-voxel Nyquist limit), centres off the origin and
// across node boundaries at negative coordinates, several voxel sizes and band widths.
const SphereCase kSpheres[] = {
    {1.0f, {0.f, 0.f, 0.f}, 1.f, 3.f},        {5.f, {0.f, 0.f, 0.f}, 1.f, 3.f},
    {20.5f, {-7.5f, 3.f, 130.f}, 0.5f, 3.f},  {12.f, {-64.f, -64.f, -64.f}, 1.f, 2.f},
    {3.3f, {0.1f, 0.2f, 0.3f}, 0.1f, 4.5f},   {60.f, {-4096.f, 4090.f, 0.5f}, 1.f, 3.f},
    {100.f, {0.f, 0.f, 0.f}, 1.f, 3.f},       {7.f, {-1.f, 2.f, -3.f}, 0.25f, 6.f},
};

// Every value OpenVDB's grid stores (voxels and tiles, active or not) and its background
// have the same bits in oxvdb's grid (so -0 and +0 differ).
template <class T>
void sameBits(const std::string& what, typename T::Grid* g, const typename T::VGrid& vdb)
{
    using CV = typename T::CV;
    const CV wantBg = T::toC(vdb.background());
    CV bg{};
    okStatus(T::background(g, &bg), what + " background");
    check(std::memcmp(&bg, &wantBg, sizeof bg) == 0, what + ": background bits");
    typename T::Acc* acc = nullptr;
    if (!okStatus(T::acc_new(g, &acc), what + " accessor")) return;
    long values = 0, differ = 0;
    for (auto it = vdb.tree().cbeginValueAll(); it; ++it) {
        CV v{};
        bool on = false;
        okStatus(T::acc_probe(acc, oc(it.getCoord()), &v, &on), what + " probe");
        const CV want = T::toC(*it);
        ++values;
        if (std::memcmp(&v, &want, sizeof v) != 0) {
            if (differ++ < 4)
                std::printf("  %s: %s holds %s, OpenVDB %s\n", what.c_str(),
                            cstr(it.getCoord()).c_str(), T::str(v).c_str(),
                            T::str(want).c_str());
        }
    }
    T::acc_free(acc);
    check(differ == 0, fmt("%s: %ld of %ld values differ in their bits", what.c_str(), differ,
                           values));
}

// oxvdb's sphere equals OpenVDB's: the same topology, and every value and the background
// bit for bit; the same voxel size and class.
template <class T>
void sphereCase(const SphereCase& s)
{
    using V = typename T::VGrid;
    const std::string what = fmt("sphere %s r=%g c=(%g,%g,%g) dx=%g w=%g", T::name, s.radius,
                                 s.center.x(), s.center.y(), s.center.z(), s.voxel, s.half);
    auto vdb = openvdb::tools::createLevelSetSphere<V>(s.radius, s.center, s.voxel, s.half);
    typename T::Grid* g = nullptr;
    if (!okStatus(LS<T>::sphere(s.radius, ov(s.center), s.voxel, s.half, &g), what)) return;
    compareGrids<T>(what, g, *vdb, 0.0);
    sameBits<T>(what, g, *vdb);
    oxvdb_vec3d vs{};
    okStatus(LS<T>::voxel_size(g, &vs), what + " voxel_size");
    check(vs.x == vdb->voxelSize().x() && vs.z == vdb->voxelSize().z(), what + " voxel size");
    T::grid_free(g);
}

// The check of both sides agrees: OpenVDB's first failing check number (by running
// 1..9 checks) equals oxvdb's issue code.
template <class T>
void sameCheck(const std::string& what, typename T::Grid* g, const typename T::VGrid& v,
               uint32_t expect)
{
    uint32_t first = 0;
    for (size_t n = 1; n <= 9 && !first; ++n)
        if (!openvdb::tools::checkLevelSet(v, n).empty()) first = uint32_t(n);
    oxvdb_level_set_issue issue = OXVDB_LEVEL_SET_OK;
    uint64_t count = 0;
    okStatus(LS<T>::check(g, 9, &issue, &count), what + " check");
    check(uint32_t(issue) == first && first == expect,
          fmt("%s: oxvdb check %u, OpenVDB %u, expected %u", what.c_str(), uint32_t(issue), first,
              expect));
}

// A copy of `v` in oxvdb with the class metadata OpenVDB's grid has.
template <class T>
typename T::Grid* copyLevelSet(const typename T::VGrid& v)
{
    typename T::Grid* g = toOxvdb<T>(v);
    if (g && v.getGridClass() == openvdb::GRID_LEVEL_SET)
        okStatus(LS<T>::meta_set_string(g, "class", "level set"), "meta class");
    return g;
}

// Every inactive value of `grid` set to +background: the narrow band alone, as a
// level-set tool that has not flood-filled yet leaves it.
template <class VGrid>
void resetInactive(VGrid& grid)
{
    const auto bg = grid.background();
    for (auto it = grid.tree().beginValueOff(); it; ++it) it.setValue(bg);
}

// Flood fill of the same band on both sides: identical results.
template <class T>
void floodCase(const std::string& what, typename T::VGrid& vdb)
{
    resetInactive(vdb);
    // Leaves left with no active voxel hold only the background now: the copy cannot
    // tell them from no leaf, so both sides start without them.
    openvdb::tools::pruneInactive(vdb.tree());
    typename T::Grid* g = copyLevelSet<T>(vdb);
    compareGrids<T>(what + " (input copied)", g, vdb, 0.0);
    openvdb::tools::signedFloodFill(vdb.tree());
    okStatus(LS<T>::flood(g), what + " flood fill");
    compareGrids<T>(what, g, vdb, 0.0);
    T::grid_free(g);
}

// A shape built by OpenVDB's mesh-to-volume (`vdb`) against oxvdb's analytic one (`g`).
// The algorithms differ, so the test checks what must hold for both:
// - oxvdb's value is the exact distance; OpenVDB's is the exact distance to the mesh
//   too, then renormalized (|grad| = 1 iterations) at voxels next to the surface, which
//   moves values near sharp edges (cube and octahedron, whose exact field is already
//   smooth there, are untouched): equal to `tol` on 98% of the shared voxels, and
//   never more than 0.6 voxel apart;
// - a voxel active only in OpenVDB lies at the band's edge (within `edge` voxels of
//   half width); OpenVDB dilates its band by face neighbours, so around convex edges and
//   corners it leaves out band voxels that oxvdb keeps (reported, not failed);
// - every value of oxvdb, active or not, has OpenVDB's sign where |OpenVDB| > tol;
// - oxvdb passes OpenVDB's checks 1-8, and check 9 (|grad| = 1 at zero crossings,
//   broken by both near sharp edges) fails on no more voxels than OpenVDB's own.
template <class T>
void meshShapeCase(const std::string& what, typename T::Grid* g, const typename T::VGrid& vdb,
                   double dx, double half, double tol, double edge)
{
    typename T::Acc* acc = nullptr;
    okStatus(T::acc_new(g, &acc), what + " accessor");
    auto vacc = vdb.getConstAccessor();
    long both = 0, equal = 0, wild = 0, onlyVdb = 0, onlyOx = 0, far = 0, signBad = 0;
    double worst = 0;
    for (auto it = vdb.tree().cbeginValueOn(); it; ++it) {
        typename T::CV v{};
        bool on = false;
        T::acc_probe(acc, oc(it.getCoord()), &v, &on);
        if (on) {
            ++both;
            const double d = std::fabs(double(v) - double(*it));
            worst = std::max(worst, d);
            if (d <= tol) ++equal;
            if (d > 0.6 * dx) ++wild;
        } else {
            ++onlyVdb;
            if (std::fabs(double(*it)) < (half - edge) * dx) ++far;
        }
    }
    typename T::Iter* iter = nullptr;
    okStatus(T::it_new(g, OXVDB_VALUE_FILTER_ALL, &iter), what + " iter");
    typename T::Item item;
    bool found = true;
    while (T::it_next(iter, &item, &found) == OXVDB_STATUS_OK && found) {
        const Coord c(item.coord.x, item.coord.y, item.coord.z);
        const double w = double(vacc.getValue(c));
        if (item.active && !vacc.isValueOn(c)) ++onlyOx;
        if (std::fabs(w) > tol && (w < 0) != (double(item.value) < 0)) ++signBad;
    }
    T::it_free(iter);
    T::acc_free(acc);
    openvdb::tools::CheckLevelSet<typename T::VGrid> vcheck(vdb);
    vcheck.checkEikonal();
    const uint64_t vdbEikonal = vcheck.failureCount();
    oxvdb_level_set_issue issue = OXVDB_LEVEL_SET_OK;
    uint64_t count = 0;
    okStatus(LS<T>::check(g, 9, &issue, &count), what + " check");
    std::printf("  %s: %ld voxels active on both sides, %.2f%% equal (max |diff| %.2e voxel), "
                "%ld only in OpenVDB, %ld only in oxvdb; |grad| off at %llu (oxvdb) / %llu "
                "(OpenVDB) zero crossings\n",
                what.c_str(), both, 100.0 * double(equal) / double(std::max(both, 1L)),
                worst / dx, onlyVdb, onlyOx,
                (unsigned long long)(issue == OXVDB_LEVEL_SET_EIKONAL ? count : 0),
                (unsigned long long)vdbEikonal);
    check(both > 0 && wild == 0,
          fmt("%s: %ld shared values differ by more than 0.6 voxel", what.c_str(), wild));
    check(equal * 50 >= both * 49, what + ": 98% of the shared voxels equal");
    check(far == 0, fmt("%s: %ld OpenVDB-only voxels inside the band", what.c_str(), far));
    check(signBad == 0, fmt("%s: %ld values of the other sign", what.c_str(), signBad));
    okStatus(LS<T>::check(g, 8, &issue, &count), what + " check 8");
    check(issue == OXVDB_LEVEL_SET_OK, fmt("%s: level-set check %u (%llu values)", what.c_str(),
                                           uint32_t(issue), (unsigned long long)count));
    okStatus(LS<T>::check(g, 9, &issue, &count), what + " check 9");
    check(issue == OXVDB_LEVEL_SET_OK || (issue == OXVDB_LEVEL_SET_EIKONAL && count <= vdbEikonal),
          what + ": |grad| = 1 where OpenVDB's holds it");
}

template <class T>
void platonicCase(int faces, float scale, openvdb::Vec3f center, float dx, float half)
{
    const std::string what = fmt("platonic %s %d faces scale %g c=(%g,%g,%g) dx=%g w=%g",
                                 T::name, faces, scale, center.x(), center.y(), center.z(), dx,
                                 half);
    auto vdb = openvdb::tools::createLevelSetPlatonic<typename T::VGrid>(faces, scale, center, dx,
                                                                       half);
    typename T::Grid* g = nullptr;
    if (!okStatus(LS<T>::platonic(uint32_t(faces), scale, ov(center), dx, half, &g), what))
        return;
    // Both make the solid's mesh and convert it with mesh-to-volume: the same grid.
    check(vdb->activeVoxelCount() > 0, what + ": OpenVDB made a band");
    compareGrids<T>(what, g, *vdb, 0.0);
    T::grid_free(g);
}

} // namespace

TOOLS_TEST("level_set/sphere")
{
    for (const auto& s : kSpheres) sphereCase<TF32>(s);
    for (const auto& s : kSpheres) sphereCase<TF64>(s);
}

TOOLS_TEST("level_set/platonic")
{
    for (int faces : {4, 6, 8, 12, 20}) {
        platonicCase<TF32>(faces, 1.f, openvdb::Vec3f(0.f), 0.05f, 3.f);
        platonicCase<TF32>(faces, 30.f, openvdb::Vec3f(-64.f, 3.5f, -0.25f), 0.5f, 3.f);
    }
    platonicCase<TF64>(20, 12.f, openvdb::Vec3f(100.f, -100.f, 7.f), 0.25f, 4.f);
    platonicCase<TF64>(6, 12.f, openvdb::Vec3f(0.f), 1.f, 3.f);
}

TOOLS_TEST("level_set/box")
{
    const openvdb::BBoxd boxes[] = {
        {{-10.0, -4.0, 0.5}, {10.0, 4.0, 30.0}},
        {{-130.25, -2.0, -2.0}, {-120.0, 6.5, 9.0}},
    };
    for (const auto& b : boxes) {
        for (double dx : {1.0, 0.5}) {
            const std::string what = fmt("box (%g,%g,%g)..(%g,%g,%g) dx=%g", b.min().x(),
                                         b.min().y(), b.min().z(), b.max().x(), b.max().y(),
                                         b.max().z(), dx);
            auto xform = openvdb::math::Transform::createLinearTransform(dx);
            auto vdb = openvdb::tools::createLevelSetBox<openvdb::FloatGrid>(b, *xform, 3.0);
            TF32::Grid* g = nullptr;
            const oxvdb_vec3d lo{b.min().x(), b.min().y(), b.min().z()};
            const oxvdb_vec3d hi{b.max().x(), b.max().y(), b.max().z()};
            if (!okStatus(LS<TF32>::box(lo, hi, dx, 3.0, &g), what)) continue;
            meshShapeCase<TF32>(what, g, *vdb, dx, 3.0, 1e-4 * dx, 0.05);
            TF32::grid_free(g);
        }
    }
}

TOOLS_TEST("level_set/flood_fill")
{
    // Spheres of several radii, across node boundaries.
    for (const auto& s : kSpheres) {
        auto f = openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(s.radius, s.center,
                                                                         s.voxel, s.half);
        floodCase<TF32>(fmt("flood fill sphere r=%g", s.radius), *f);
    }
    auto d = openvdb::tools::createLevelSetSphere<openvdb::DoubleGrid>(
        30.f, openvdb::Vec3f(-100.f, 50.f, -3000.f), 1.f, 3.f);
    floodCase<TF64>("flood fill sphere f64", *d);
    // Platonic solids (mesh-to-volume's topology).
    for (int faces : {4, 12, 20}) {
        auto p = openvdb::tools::createLevelSetPlatonic<openvdb::FloatGrid>(
            faces, 40.f, openvdb::Vec3f(-20.f, 0.f, 5.f), 1.f, 3.f);
        floodCase<TF32>(fmt("flood fill platonic %d", faces), *p);
    }
    // Two overlapping and two disjoint spheres in one band.
    {
        auto a = openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(
            40.f, openvdb::Vec3f(0.f), 1.f, 3.f);
        auto b = openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(
            30.f, openvdb::Vec3f(50.f, 10.f, 0.f), 1.f, 3.f);
        auto c = openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(
            25.f, openvdb::Vec3f(0.f, 0.f, 9000.f), 1.f, 3.f);
        openvdb::tools::csgUnion(a->tree(), b->tree());
        openvdb::tools::csgUnion(a->tree(), c->tree());
        floodCase<TF32>("flood fill three spheres", *a);
    }
    // A slab |z| < 6000 over a small (x, y) patch: its band leaves sit in upper nodes
    // two regions apart on one z-scanline (the root's gap rule).
    {
        openvdb::FloatGrid slab(3.f);
        auto acc = slab.getAccessor();
        for (int x = -20; x < 20; ++x)
            for (int y = -20; y < 20; ++y)
                for (int z : {-6000, 6000})
                    for (int k = -2; k <= 2; ++k) {
                        const float v = float(std::abs(z + k) - 6000);
                        acc.setValue(Coord(x, y, z + k), v);
                    }
        floodCase<TF32>("flood fill slab", slab);
    }
    // Holes in the band: every third voxel deactivated.
    {
        auto h = openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(
            33.f, openvdb::Vec3f(-60.f, 1.f, 2.f), 1.f, 3.f);
        for (auto it = h->tree().beginValueOn(); it; ++it)
            if ((it.getCoord().x() + it.getCoord().y() + it.getCoord().z()) % 3 == 0)
                it.setValueOff();
        floodCase<TF32>("flood fill holed band", *h);
    }
}

TOOLS_TEST("level_set/prune")
{
    for (const auto& s : kSpheres) {
        const std::string what = fmt("prune r=%g", s.radius);
        auto vdb = openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(s.radius, s.center,
                                                                           s.voxel, s.half);
        // Half the band deactivated: whole leaves and lower nodes become prunable.
        const float cx = s.center.x() / s.voxel;
        for (auto it = vdb->tree().beginValueOn(); it; ++it)
            if (it.getCoord().x() > cx) it.setValueOff();
        auto vdb2 = vdb->deepCopy();
        TF32::Grid* g = copyLevelSet<TF32>(*vdb);
        TF32::Grid* g2 = copyLevelSet<TF32>(*vdb2);
        openvdb::tools::pruneLevelSet(vdb->tree());
        okStatus(LS<TF32>::prune_ls(g), what + " prune_level_set");
        compareGrids<TF32>(what + " level set", g, *vdb, 0.0);
        openvdb::tools::pruneInactive(vdb2->tree());
        okStatus(LS<TF32>::prune_inactive(g2), what + " prune_inactive");
        compareGrids<TF32>(what + " inactive", g2, *vdb2, 0.0);
        TF32::grid_free(g);
        TF32::grid_free(g2);
    }
    // Integer grid with inactive leaves, an inactive lower tile region and an active tile.
    openvdb::Int32Grid ig(4);
    ig.tree().setValueOff(Coord(1, 2, 3), 9);
    ig.tree().setValueOff(Coord(-300, 2, 3), 4);
    ig.tree().setValue(Coord(-7000, 2, 3), 8);
    ig.tree().setValueOff(Coord(-7000, 2, 3), 8);
    ig.tree().setValue(Coord(500, 500, 500), 1);
    ig.tree().addTile(1, Coord(4096, 0, 0), 3, true);
    TI32::Grid* gi = toOxvdb<TI32>(ig);
    openvdb::tools::pruneInactive(ig.tree());
    okStatus(oxvdb_grid_i32_prune_inactive(gi), "prune_inactive i32");
    compareGrids<TI32>("prune inactive i32", gi, ig, 0.0);
    TI32::grid_free(gi);
}

TOOLS_TEST("level_set/statistics")
{
    auto vdb = openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(
        40.f, openvdb::Vec3f(-3.f, 200.f, 1.f), 0.5f, 3.f);
    vdb->tree().addTile(1, Coord(-4096, 0, 0), 0.75f, true);
    TF32::Grid* g = toOxvdb<TF32>(*vdb);
    const openvdb::math::Stats s = openvdb::tools::statistics(vdb->cbeginValueOn());
    oxvdb_stats o{};
    okStatus(LS<TF32>::stats(g, &o), "statistics");
    check(o.count == s.size() && o.min == s.min() && o.max == s.max(),
          fmt("stats count/min/max %llu %g %g vs %llu %g %g", (unsigned long long)o.count, o.min,
              o.max, (unsigned long long)s.size(), s.min(), s.max()));
    check(std::fabs(o.mean - s.mean()) <= 1e-9 * std::fabs(s.mean()) + 1e-12,
          fmt("stats mean %.17g vs %.17g", o.mean, s.mean()));
    check(std::fabs(o.variance - s.variance()) <= 1e-9 * s.variance(),
          fmt("stats variance %.17g vs %.17g", o.variance, s.variance()));
    for (size_t bins : {1, 7, 64}) {
        // The top of the range above every value (|v| < 1.5): OpenVDB's histogram writes
        // one past its last bin for a value equal to max. The bottom cuts values off.
        const openvdb::math::Histogram h =
            openvdb::tools::histogram(vdb->cbeginValueOn(), -1.2, 1.6, bins);
        std::vector<uint64_t> counts(bins);
        okStatus(LS<TF32>::histogram(g, -1.2, 1.6, bins, counts.data()), "histogram");
        bool same = true;
        for (size_t i = 0; i < bins; ++i) same &= counts[i] == h.count(i);
        check(same, fmt("histogram of %zu bins", bins));
    }
    TF32::grid_free(g);
}

TOOLS_TEST("level_set/check")
{
    using V = openvdb::FloatGrid;
    auto make = [] {
        return openvdb::tools::createLevelSetSphere<V>(15.f, openvdb::Vec3f(1.f, -2.f, 3.f),
                                                       0.5f, 3.f);
    };
    auto run = [](const std::string& what, V& v, uint32_t expect) {
        TF32::Grid* g = copyLevelSet<TF32>(v);
        sameCheck<TF32>(what, g, v, expect);
        TF32::grid_free(g);
    };
    auto ok = make();
    run("check valid sphere", *ok, 0);
    auto cls = make();
    cls->setGridClass(openvdb::GRID_FOG_VOLUME);
    run("check fog class", *cls, 2);
    auto narrow = make();
    narrow->tree().root().setBackground(0.5f, true);
    run("check narrow background", *narrow, 4);
    auto tile = make();
    tile->tree().addTile(1, Coord(4096, 0, 0), 1.f, true);
    run("check active tile", *tile, 5);
    auto nan = make();
    nan->tree().setValueOff(Coord(0, 0, 0), std::numeric_limits<float>::quiet_NaN());
    run("check NaN", *nan, 6);
    auto band = make();
    band->tree().setValue(band->tree().cbeginValueOn().getCoord(), 5.f);
    run("check out of band", *band, 7);
    auto off = make();
    off->tree().setValueOff(Coord(2, -4, 6), -0.25f);
    run("check inactive value", *off, 8);
    auto steep = make();
    for (auto it = steep->tree().beginValueOn(); it; ++it)
        it.setValue(std::max(-1.5f, std::min(1.5f, 2.f * *it)));
    run("check eikonal", *steep, 9);
}
