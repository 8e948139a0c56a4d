// Level-set measures (oxvdb_grid_*_level_set_measure, _level_set_area_volume) against
// OpenVDB 10.0.1's tools::LevelSetMeasure and levelSetArea / levelSetVolume /
// levelSetEulerCharacteristic / levelSetGenus, float and double grids, world and index
// units.
//
// Inputs, built with OpenVDB and copied into oxvdb exactly (toOxvdb, plus the class):
// spheres (radius 20 at the origin, a non-integer centre, voxel size 0.5), the CSG union
// of two overlapping spheres, a noisy sphere (every active value perturbed by a fixed
// smooth function), a torus (genus 1) and two disjoint spheres (Euler characteristic 4).
//
// oxvdb runs OpenVDB's arithmetic step for step (differences and gradients in the value
// type, the delta and the sums in double, per-leaf sums sorted before they are added),
// so every measure must have OpenVDB's bits; the check that counts is the issue's
// tolerance, 1e-6 relative, and the exact one is reported beside it. Against the analytic
// sphere oxvdb's error must not exceed OpenVDB's own. The grids that OpenVDB refuses
// (not a level set, non-uniform voxels, empty) fail with OXVDB_STATUS_INVALID_ARGUMENT.
#include "bridge.h"

#include <openvdb/tools/Composite.h>
#include <openvdb/tools/LevelSetMeasure.h>
#include <openvdb/tools/LevelSetSphere.h>

#include <cstring>

using namespace tools;

namespace {

template <class T> struct MS;
template <> struct MS<TF32> {
    static constexpr auto measure = &oxvdb_grid_f32_level_set_measure;
    static constexpr auto area_volume = &oxvdb_grid_f32_level_set_area_volume;
    static constexpr auto meta_set_string = &oxvdb_grid_f32_meta_set_string;
};
template <> struct MS<TF64> {
    static constexpr auto measure = &oxvdb_grid_f64_level_set_measure;
    static constexpr auto area_volume = &oxvdb_grid_f64_level_set_area_volume;
    static constexpr auto meta_set_string = &oxvdb_grid_f64_meta_set_string;
};

constexpr double kPi = 3.14159265358979323846;
constexpr double kRel = 1e-6;  // the tolerance against OpenVDB

// OpenVDB's measures in the layout of oxvdb's.
template <class VGrid>
oxvdb_level_set_measures vdbMeasures(const VGrid& v, bool world)
{
    openvdb::tools::LevelSetMeasure<VGrid> m(v);
    oxvdb_level_set_measures r{};
    r.area = m.area(world);
    r.volume = m.volume(world);
    r.average_mean_curvature = m.avgMeanCurvature(world);
    r.total_mean_curvature = m.totMeanCurvature(world);
    r.total_gaussian_curvature = m.totGaussianCurvature(world);
    r.euler_characteristic = m.eulerCharacteristic();
    r.genus = m.genus();
    return r;
}

double relDiff(double a, double b)
{
    if (a == b) return 0.0;
    return std::fabs(a - b) / std::max(std::fabs(a), std::fabs(b));
}

// The largest relative difference over the fields, and whether all bits agree.
struct Diff {
    double worst = 0;
    bool sameBits = true;
};
Diff compareMeasures(const oxvdb_level_set_measures& o, const oxvdb_level_set_measures& v)
{
    Diff d;
    const double ov[] = {o.area, o.volume, o.average_mean_curvature, o.total_mean_curvature,
                         o.total_gaussian_curvature};
    const double vv[] = {v.area, v.volume, v.average_mean_curvature, v.total_mean_curvature,
                         v.total_gaussian_curvature};
    for (int i = 0; i < 5; ++i) {
        d.worst = std::max(d.worst, relDiff(ov[i], vv[i]));
        d.sameBits = d.sameBits && std::memcmp(&ov[i], &vv[i], sizeof(double)) == 0;
    }
    return d;
}

std::string show(const oxvdb_level_set_measures& m)
{
    return fmt("area %.17g volume %.17g H %.17g totH %.17g totK %.17g chi %lld genus %lld",
               m.area, m.volume, m.average_mean_curvature, m.total_mean_curvature,
               m.total_gaussian_curvature, (long long)m.euler_characteristic,
               (long long)m.genus);
}

// A copy of `v` in oxvdb, class "level set".
template <class T>
typename T::Grid* copyLevelSet(const typename T::VGrid& v)
{
    typename T::Grid* g = toOxvdb<T>(v);
    if (g) okStatus(MS<T>::meta_set_string(g, "class", "level set"), "meta class");
    return g;
}

// oxvdb's measures of `vdb` against OpenVDB's, world and index units; returns oxvdb's
// world-unit ones. `chi`: the Euler characteristic both must find.
template <class T>
oxvdb_level_set_measures measureCase(const std::string& what, const typename T::VGrid& vdb,
                                     int64_t chi)
{
    oxvdb_level_set_measures world{};
    typename T::Grid* g = copyLevelSet<T>(vdb);
    if (!g) return world;
    for (bool w : {true, false}) {
        const std::string at = fmt("%s %s (%s units)", what.c_str(), T::name, w ? "world" : "index");
        oxvdb_level_set_measures o{};
        if (!okStatus(MS<T>::measure(g, w, &o), at)) continue;
        const oxvdb_level_set_measures v = vdbMeasures(vdb, w);
        const Diff d = compareMeasures(o, v);
        if (!check(d.worst <= kRel && o.euler_characteristic == v.euler_characteristic &&
                       o.genus == v.genus,
                   fmt("%s: relative difference %.3g\n  oxvdb   %s\n  OpenVDB %s", at.c_str(),
                       d.worst, show(o).c_str(), show(v).c_str())))
            continue;
        check(d.sameBits, fmt("%s: within %.3g but not the same bits\n  oxvdb   %s\n  OpenVDB %s",
                              at.c_str(), d.worst, show(o).c_str(), show(v).c_str()));
        check(v.euler_characteristic == chi && v.genus == 1 - chi / 2,
              fmt("%s: Euler characteristic %lld, expected %lld", at.c_str(),
                  (long long)v.euler_characteristic, (long long)chi));
        if (w) world = o;
    }
    // The area and volume alone are the same numbers; OpenVDB's free functions are its
    // class's measures.
    double area = 0, volume = 0;
    okStatus(MS<T>::area_volume(g, true, &area, &volume), what + " area_volume");
    check(area == world.area && volume == world.volume, what + " " + T::name + ": area_volume");
    check(openvdb::tools::levelSetArea(vdb) == world.area &&
              openvdb::tools::levelSetVolume(vdb, true) == world.volume &&
              openvdb::tools::levelSetEulerCharacteristic(vdb) == world.euler_characteristic &&
              openvdb::tools::levelSetGenus(vdb) == world.genus,
          what + " " + T::name + ": levelSetArea/Volume/EulerCharacteristic/Genus");
    T::grid_free(g);
    return world;
}

// A sphere of radius `r` at `c` (world units): oxvdb against OpenVDB, and both against
// the analytic area, volume and mean curvature, where oxvdb's error must not exceed
// OpenVDB's (nor the smeared delta's usual 0.2 / r^2, 1 / r^2 and 0.5 / r^2, r in voxels).
template <class T>
void sphereCase(float r, openvdb::Vec3f c, float dx)
{
    const std::string what = fmt("sphere r=%g c=(%g,%g,%g) dx=%g", r, c.x(), c.y(), c.z(), dx);
    auto vdb = openvdb::tools::createLevelSetSphere<typename T::VGrid>(r, c, dx, 3.f);
    const oxvdb_level_set_measures o = measureCase<T>(what, *vdb, 2);
    const oxvdb_level_set_measures v = vdbMeasures(*vdb, true);
    const double R = r, rv2 = double(r / dx) * double(r / dx);
    const struct {
        const char* name;
        double ox, vdb, exact, bound;
    } cases[] = {{"area", o.area, v.area, 4 * kPi * R * R, 0.2 / rv2},
                 {"volume", o.volume, v.volume, 4.0 / 3.0 * kPi * R * R * R, 1.0 / rv2},
                 {"mean curvature", o.average_mean_curvature, v.average_mean_curvature, 1 / R,
                  0.5 / rv2}};
    for (const auto& k : cases) {
        const double eo = relDiff(k.ox, k.exact), ev = relDiff(k.vdb, k.exact);
        check(eo <= ev * (1 + kRel) + 1e-15 && eo <= k.bound,
              fmt("%s %s: %s relative error %.3g (OpenVDB's %.3g, bound %.3g)", what.c_str(),
                  T::name, k.name, eo, ev, k.bound));
    }
}

// Every active value of `grid` plus a smooth bump of at most `amp` voxels: a level set
// whose surface is no sphere but still a closed, genus-0 band.
template <class VGrid>
void perturb(VGrid& grid, double amp)
{
    using V = typename VGrid::ValueType;
    const double dx = grid.voxelSize().x();
    for (auto it = grid.tree().beginValueOn(); it; ++it) {
        const openvdb::Coord p = it.getCoord();
        const double n = std::sin(0.31 * p.x() + 0.2) * std::cos(0.23 * p.y() - 0.4) *
                         std::sin(0.17 * p.z() + 1.1);
        it.setValue(V(double(*it) + amp * dx * n));
    }
}

// A 3-voxel band of the torus around the z axis (tube centre radius `big`, tube radius
// `small`, in voxels), voxel size `dx`.
template <class VGrid>
typename VGrid::Ptr torus(double big, double small, double dx)
{
    using V = typename VGrid::ValueType;
    auto g = VGrid::create(V(3 * dx));
    g->setTransform(openvdb::math::Transform::createLinearTransform(dx));
    g->setGridClass(openvdb::GRID_LEVEL_SET);
    auto acc = g->getAccessor();
    const int xy = int(big + small + 4), zr = int(small + 4);
    for (int i = -xy; i <= xy; ++i)
        for (int j = -xy; j <= xy; ++j)
            for (int k = -zr; k <= zr; ++k) {
                const double ring = std::sqrt(double(i * i + j * j)) - big;
                const double d = std::sqrt(ring * ring + double(k * k)) - small;
                if (std::fabs(d) < 3) acc.setValue(openvdb::Coord(i, j, k), V(d * dx));
            }
    return g;
}

template <class T>
void shapes()
{
    using VG = typename T::VGrid;
    using V3 = openvdb::Vec3f;
    {
        auto a = openvdb::tools::createLevelSetSphere<VG>(20.f, V3(0, 0, 0), 1.f, 3.f);
        auto b = openvdb::tools::createLevelSetSphere<VG>(15.f, V3(18, 4, -3), 1.f, 3.f);
        openvdb::tools::csgUnion(*a, *b);
        measureCase<T>("union of two spheres", *a, 2);
    }
    {
        auto s = openvdb::tools::createLevelSetSphere<VG>(18.f, V3(0.4f, -2.2f, 1.7f), 1.f, 3.f);
        perturb(*s, 0.3);
        measureCase<T>("noisy sphere", *s, 2);
    }
    measureCase<T>("torus", *torus<VG>(14, 6, 0.5), 0);
    {
        auto a = openvdb::tools::createLevelSetSphere<VG>(6.f, V3(-10, 0, 0), 1.f, 3.f);
        auto b = openvdb::tools::createLevelSetSphere<VG>(6.f, V3(10, 0, 0), 1.f, 3.f);
        openvdb::tools::csgUnion(*a, *b);
        measureCase<T>("two disjoint spheres", *a, 4);
    }
}

// A grid OpenVDB's LevelSetMeasure refuses (RuntimeError) fails in oxvdb with
// OXVDB_STATUS_INVALID_ARGUMENT and leaves the output alone.
template <class T>
void refused(const std::string& what, const typename T::VGrid& vdb, bool classLevelSet)
{
    bool threw = false;
    try {
        openvdb::tools::LevelSetMeasure<typename T::VGrid> m(vdb);
    } catch (const openvdb::RuntimeError&) {
        threw = true;
    }
    typename T::Grid* g = classLevelSet ? copyLevelSet<T>(vdb) : toOxvdb<T>(vdb);
    if (!g) return;
    oxvdb_level_set_measures o{};
    o.genus = 7;
    const oxvdb_status s = MS<T>::measure(g, true, &o);
    check(threw && s == OXVDB_STATUS_INVALID_ARGUMENT && o.genus == 7,
          fmt("%s %s: OpenVDB %s, oxvdb %s", what.c_str(), T::name, threw ? "threw" : "measured",
              oxvdb_status_name(s)));
    T::grid_free(g);
}

template <class T>
void refusals()
{
    using VG = typename T::VGrid;
    auto s = openvdb::tools::createLevelSetSphere<VG>(5.f, openvdb::Vec3f(0.f), 1.f, 3.f);
    auto fog = s->deepCopy();
    fog->setGridClass(openvdb::GRID_FOG_VOLUME);
    refused<T>("fog volume", *fog, false);
    auto squashed = s->deepCopy();
    squashed->transform().postScale(openvdb::Vec3d(1, 2, 1));
    refused<T>("non-uniform voxels", *squashed, true);
    auto empty = VG::create(typename VG::ValueType(3));
    empty->setGridClass(openvdb::GRID_LEVEL_SET);
    refused<T>("empty grid", *empty, true);
}

}  // namespace

TOOLS_TEST("measure/sphere")
{
    const openvdb::Vec3f origin(0.f), off(0.3f, -1.7f, 2.45f);
    sphereCase<TF32>(20.f, origin, 1.f);
    sphereCase<TF32>(20.f, off, 1.f);
    sphereCase<TF32>(9.5f, off, 0.5f);
    sphereCase<TF64>(20.f, off, 1.f);
    sphereCase<TF64>(9.5f, origin, 0.5f);
}

TOOLS_TEST("measure/shapes")
{
    shapes<TF32>();
    shapes<TF64>();
}

TOOLS_TEST("measure/refused")
{
    refusals<TF32>();
    refusals<TF64>();
}
