// Level-set tracking (issue 17, item 1): oxvdb_grid_<T>_level_set_normalize / _trim /
// _track / _dilate / _erode / _resize against OpenVDB's tools::LevelSetTracker (the
// copy instantiated in libopenvdb.so). Inputs are OpenVDB level sets copied into oxvdb
// exactly: a sphere off the grid's axes, a CSG union of two spheres, a noisy sphere (a
// deterministic perturbation of every active value) and a stretched sphere (values
// times 1.5, so far from a distance field, some beyond the band). Every spatial scheme
// with every temporal scheme, masked renormalization, each trim mode, tracking,
// dilation with and without renormalization, erosion and resizing. Both sides compute
// in the value type with the same expressions (oxvdb mirrors OpenVDB's mixed float and
// double arithmetic of the WENO5 and third-order formulas); results must be identical:
// topology, states and values (tolerance 0).
#include "bridge.h"

#include <openvdb/tools/Composite.h>
#include <openvdb/tools/LevelSetSphere.h>
#include <openvdb/tools/LevelSetTracker.h>

#include <cmath>

using namespace tools;

namespace {

template <class T>
struct Track;
#define TRACK_API(TT, S)                                                      \
    template <>                                                               \
    struct Track<TT> {                                                        \
        static constexpr auto normalize = &oxvdb_grid_##S##_level_set_normalize;    \
        static constexpr auto trim = &oxvdb_grid_##S##_level_set_trim;        \
        static constexpr auto track = &oxvdb_grid_##S##_level_set_track;      \
        static constexpr auto dilate = &oxvdb_grid_##S##_level_set_dilate;    \
        static constexpr auto erode = &oxvdb_grid_##S##_level_set_erode;      \
        static constexpr auto resize = &oxvdb_grid_##S##_level_set_resize;    \
        static constexpr auto set_string = &oxvdb_grid_##S##_meta_set_string; \
    };
TRACK_API(TF32, f32)
TRACK_API(TF64, f64)
#undef TRACK_API

using openvdb::math::BiasedGradientScheme;
using openvdb::math::TemporalIntegrationScheme;
using TrimMode = openvdb::tools::lstrack::TrimMode;

const BiasedGradientScheme kSpatial[] = {openvdb::math::FIRST_BIAS, openvdb::math::SECOND_BIAS,
                                         openvdb::math::THIRD_BIAS, openvdb::math::WENO5_BIAS,
                                         openvdb::math::HJWENO5_BIAS};
const TemporalIntegrationScheme kTemporal[] = {openvdb::math::TVD_RK1, openvdb::math::TVD_RK2,
                                               openvdb::math::TVD_RK3};

template <class G>
typename G::Ptr sphere(double r, openvdb::Vec3f c, float vs)
{
    return openvdb::tools::createLevelSetSphere<G>(float(r), c, vs, 3.f);
}

// The four inputs, by name.
template <class G>
std::vector<std::pair<std::string, typename G::Ptr>> inputs()
{
    using V = typename G::ValueType;
    std::vector<std::pair<std::string, typename G::Ptr>> out;
    out.push_back({"sphere", sphere<G>(9.3, {0.31f, -0.27f, 0.13f}, 0.5f)});
    {
        auto a = sphere<G>(6.0, {-2.f, 0.f, 0.f}, 0.5f);
        auto b = sphere<G>(5.0, {3.f, 1.f, 0.5f}, 0.5f);
        openvdb::tools::csgUnion(*a, *b);
        out.push_back({"csg", a});
    }
    {
        auto g = sphere<G>(8.0, {0.f, 0.f, 0.f}, 0.5f);
        for (auto it = g->tree().beginValueOn(); it; ++it) {
            const openvdb::Coord c = it.getCoord();
            const double n = std::sin(0.9 * c.x()) * std::cos(1.3 * c.y()) * std::sin(0.7 * c.z() + 1.0);
            it.setValue(V(*it + V(0.2 * n)));
        }
        out.push_back({"noisy", g});
    }
    {
        auto g = sphere<G>(7.0, {0.f, 0.f, 0.f}, 0.5f);
        for (auto it = g->tree().beginValueOn(); it; ++it) it.setValue(V(*it * V(1.5)));
        g->setName("stretched");
        out.push_back({"stretched", g});
    }
    return out;
}

// A level-set copy of `v` in oxvdb (class "level set", as OpenVDB's).
template <class T>
typename T::Grid* copyOf(const typename T::VGrid& v)
{
    typename T::Grid* g = toOxvdb<T>(v);
    if (g) okStatus(Track<T>::set_string(g, "class", "level set"), "class");
    return g;
}

oxvdb_tracker_options optionsOf(BiasedGradientScheme s, TemporalIntegrationScheme t, int n,
                                TrimMode trim = TrimMode::kAll)
{
    return oxvdb_tracker_options{uint32_t(s), uint32_t(t), uint32_t(n), uint32_t(trim), false};
}

// Runs `ov` on an OpenVDB tracker and `ox` on the oxvdb copy of the same input, then
// compares the grids exactly.
template <class T, class OV, class OX>
void compareOne(const std::string& name, const typename T::VGrid& input, BiasedGradientScheme s,
                TemporalIntegrationScheme t, int n, TrimMode trim, OV ov, OX ox,
                bool renormalizes = false)
{
    auto v = input.deepCopy();
    v->setGridClass(openvdb::GRID_LEVEL_SET);
    typename T::Grid* o = copyOf<T>(*v);
    if (!o) return;
    openvdb::tools::LevelSetTracker<typename T::VGrid> tracker(*v);
    tracker.setState({s, t, n, 1});
    tracker.setTrimming(trim);
    ov(tracker);
    // The tool did something (an equal result of two no-ops would prove nothing): the
    // stretched sphere is far from a distance field, so any renormalization changes it.
    if (renormalizes && input.getName() == "stretched") {
        auto acc = input.getConstAccessor();
        size_t changed = 0;
        for (auto it = v->cbeginValueOn(); it; ++it) changed += acc.getValue(it.getCoord()) != *it;
        check(changed > 0, name + ": OpenVDB changed the input");
    }
    const oxvdb_tracker_options opts = optionsOf(s, t, n, trim);
    if (okStatus(ox(o, &opts), name)) compareGrids<T>(name, o, *v, 0.0);
    T::grid_free(o);
}

template <class T>
void normalizeAll()
{
    for (const auto& [what, g] : inputs<typename T::VGrid>()) {
        g->setGridClass(openvdb::GRID_LEVEL_SET);
        for (auto s : kSpatial)
            for (auto t : kTemporal) {
                const std::string name = fmt("tracker %s normalize spatial=%d temporal=%d %s",
                                             what.c_str(), int(s), int(t), T::name);
                compareOne<T>(
                    name, *g, s, t, 3, TrimMode::kAll, [](auto& tr) { tr.normalize(); },
                    [](auto* o, auto* opts) { return Track<T>::normalize(o, opts); }, true);
            }
    }
}

TOOLS_TEST("tracker/normalize f32") { normalizeAll<TF32>(); }
TOOLS_TEST("tracker/normalize f64") { normalizeAll<TF64>(); }

// Renormalization of only the voxels of a mask (those with x > 0 and a few tiles, which
// count for nothing on either side).
TOOLS_TEST("tracker/normalize masked")
{
    for (const auto& [what, g] : inputs<openvdb::FloatGrid>()) {
        g->setGridClass(openvdb::GRID_LEVEL_SET);
        openvdb::MaskGrid mask(false);
        for (auto it = g->tree().cbeginValueOn(); it; ++it)
            if (it.getCoord().x() > 0 && (it.getCoord().y() & 1)) mask.tree().setValueOn(it.getCoord());
        mask.tree().addTile(1, openvdb::Coord(-64, -64, -64), true, true);
        oxvdb_grid_mask* m = toOxvdb<TMask>(mask);
        if (!m) continue;
        for (auto t : kTemporal) {
            const std::string name = fmt("tracker %s masked temporal=%d", what.c_str(), int(t));
            compareOne<TF32>(
                name, *g, openvdb::math::HJWENO5_BIAS, t, 4, TrimMode::kAll,
                [&](auto& tr) { tr.normalize(&mask.tree()); },
                [&](auto* o, auto* opts) { return oxvdb_grid_f32_level_set_normalize_masked(o, opts, m); });
        }
        oxvdb_grid_mask_free(m);
    }
    // A double grid once.
    auto g = inputs<openvdb::DoubleGrid>()[3].second;
    g->setGridClass(openvdb::GRID_LEVEL_SET);
    openvdb::MaskGrid mask(false);
    for (auto it = g->tree().cbeginValueOn(); it; ++it)
        if (it.getCoord().z() < 0) mask.tree().setValueOn(it.getCoord());
    oxvdb_grid_mask* m = toOxvdb<TMask>(mask);
    if (!m) return;
    compareOne<TF64>(
        "tracker stretched masked f64", *g, openvdb::math::HJWENO5_BIAS, openvdb::math::TVD_RK2, 3,
        TrimMode::kAll, [&](auto& tr) { tr.normalize(&mask.tree()); },
        [&](auto* o, auto* opts) { return oxvdb_grid_f64_level_set_normalize_masked(o, opts, m); });
    oxvdb_grid_mask_free(m);
}

// Trimming by each mode, tracking, and band resizing.
TOOLS_TEST("tracker/trim track dilate erode resize")
{
    const auto hj = openvdb::math::HJWENO5_BIAS;
    for (const auto& [what, g] : inputs<openvdb::FloatGrid>()) {
        g->setGridClass(openvdb::GRID_LEVEL_SET);
        for (auto trim : {TrimMode::kNone, TrimMode::kInterior, TrimMode::kExterior, TrimMode::kAll}) {
            const std::string name = fmt("tracker %s trim=%d", what.c_str(), int(trim));
            compareOne<TF32>(
                name, *g, hj, openvdb::math::TVD_RK1, 3, trim, [](auto& tr) { tr.prune(); },
                [](auto* o, auto* opts) { return oxvdb_grid_f32_level_set_trim(o, opts); });
        }
        for (auto t : kTemporal)
            compareOne<TF32>(
                fmt("tracker %s track temporal=%d", what.c_str(), int(t)), *g, hj, t, 3, TrimMode::kAll,
                [](auto& tr) { tr.track(); },
                [](auto* o, auto* opts) { return oxvdb_grid_f32_level_set_track(o, opts); }, true);
        for (int n : {0, 3})
            compareOne<TF32>(
                fmt("tracker %s dilate 2 norm=%d", what.c_str(), n), *g, hj, openvdb::math::TVD_RK1, n,
                TrimMode::kAll, [](auto& tr) { tr.dilate(2); },
                [](auto* o, auto* opts) { return oxvdb_grid_f32_level_set_dilate(o, opts, 2); });
        compareOne<TF32>(
            fmt("tracker %s erode 1", what.c_str()), *g, hj, openvdb::math::TVD_RK1, 3, TrimMode::kAll,
            [](auto& tr) { tr.erode(1); },
            [](auto* o, auto* opts) { return oxvdb_grid_f32_level_set_erode(o, opts, 1); });
        for (unsigned w : {2u, 3u, 5u}) {
            bool changed = false;
            compareOne<TF32>(
                fmt("tracker %s resize %u", what.c_str(), w), *g, hj, openvdb::math::TVD_RK2, 2,
                TrimMode::kAll, [&](auto& tr) { check(tr.resize(w) == (w != 3), "resize result"); },
                [&](auto* o, auto* opts) {
                    const oxvdb_status st = oxvdb_grid_f32_level_set_resize(o, opts, w, &changed);
                    check(changed == (w != 3), "oxvdb resize result");
                    return st;
                });
        }
    }
    // A double grid through the whole cycle once.
    auto g = inputs<openvdb::DoubleGrid>()[2].second;
    g->setGridClass(openvdb::GRID_LEVEL_SET);
    compareOne<TF64>(
        "tracker noisy f64 track+resize", *g, hj, openvdb::math::TVD_RK3, 3, TrimMode::kAll,
        [](auto& tr) {
            tr.track();
            tr.resize(4);
        },
        [](auto* o, auto* opts) {
            oxvdb_status st = oxvdb_grid_f64_level_set_track(o, opts);
            return st != OXVDB_STATUS_OK ? st : oxvdb_grid_f64_level_set_resize(o, opts, 4, nullptr);
        });
}

// Refusals: not a level set, bad options, a band eroded away; nothing changes.
TOOLS_TEST("tracker/errors")
{
    auto g = sphere<openvdb::FloatGrid>(5.0, {0.f, 0.f, 0.f}, 0.5f);
    oxvdb_grid_f32* o = toOxvdb<TF32>(*g);
    if (!o) return;
    check(oxvdb_grid_f32_level_set_normalize(o, nullptr) == OXVDB_STATUS_INVALID_ARGUMENT,
          "tracker: no class is refused");
    okStatus(oxvdb_grid_f32_meta_set_string(o, "class", "level set"), "class");
    oxvdb_tracker_options opts;
    okStatus(oxvdb_tracker_options_default(&opts), "defaults");
    check(opts.spatial_scheme == OXVDB_BIAS_HJWENO5 && opts.temporal_scheme == OXVDB_TVD_RK1 &&
              opts.iterations == 3 && opts.trim == OXVDB_TRIM_ALL && !opts.subcell,
          "tracker: defaults are OpenVDB's");
    oxvdb_tracker_options bad = opts;
    bad.spatial_scheme = 5;
    check(oxvdb_grid_f32_level_set_track(o, &bad) == OXVDB_STATUS_INVALID_ENUM, "tracker: bad scheme");
    bad = opts;
    bad.trim = 4;
    check(oxvdb_grid_f32_level_set_track(o, &bad) == OXVDB_STATUS_INVALID_ENUM, "tracker: bad trim");
    check(oxvdb_grid_f32_level_set_erode(o, nullptr, 3) == OXVDB_STATUS_INVALID_ARGUMENT,
          "tracker: eroding the whole band is refused");
    check(oxvdb_grid_f32_level_set_resize(o, nullptr, 0, nullptr) == OXVDB_STATUS_INVALID_ARGUMENT,
          "tracker: a zero half width is refused");
    check(oxvdb_grid_f32_level_set_dilate(o, nullptr, 100000) == OXVDB_STATUS_INVALID_ARGUMENT,
          "tracker: a huge dilation is refused");
    g->setGridClass(openvdb::GRID_LEVEL_SET);
    compareGrids<TF32>("tracker: refusals change nothing", o, *g, 0.0);
    oxvdb_grid_f32_free(o);
}

} // namespace
