// Level-set filters and the generic filter (issue 17, item 3):
// oxvdb_grid_<T>_level_set_{mean,median,gaussian,laplacian,mean_curvature,offset}[_masked]
// against OpenVDB's tools::LevelSetFilter, and oxvdb_grid_<T>_filter_{mean,median,
// gaussian}[_masked] against tools::Filter. Inputs are OpenVDB grids copied into oxvdb
// exactly: a sphere off the grid's axes, a CSG union of two spheres and a noisy sphere
// (a deterministic perturbation of every active value). Masks are float grids with a
// ramp along x, at the grid's transform and (once) at another voxel size, with a mask
// range and inverted. Both sides compute in the value type with the same expressions;
// results must be identical: topology, states and values (tolerance 0).
#include "bridge.h"

#include <openvdb/tools/Composite.h>
#include <openvdb/tools/Filter.h>
#include <openvdb/tools/LevelSetFilter.h>
#include <openvdb/tools/LevelSetSphere.h>

#include <cmath>

using namespace tools;

namespace {

template <class T>
struct Fil;
#define FILTER_API(TT, S)                                                                 \
    template <>                                                                           \
    struct Fil<TT> {                                                                      \
        static constexpr auto mean = &oxvdb_grid_##S##_level_set_mean;                    \
        static constexpr auto median = &oxvdb_grid_##S##_level_set_median;                \
        static constexpr auto gaussian = &oxvdb_grid_##S##_level_set_gaussian;            \
        static constexpr auto laplacian = &oxvdb_grid_##S##_level_set_laplacian;          \
        static constexpr auto mean_curvature = &oxvdb_grid_##S##_level_set_mean_curvature; \
        static constexpr auto offset = &oxvdb_grid_##S##_level_set_offset;                \
        static constexpr auto mean_m = &oxvdb_grid_##S##_level_set_mean_masked;           \
        static constexpr auto median_m = &oxvdb_grid_##S##_level_set_median_masked;       \
        static constexpr auto gaussian_m = &oxvdb_grid_##S##_level_set_gaussian_masked;   \
        static constexpr auto laplacian_m = &oxvdb_grid_##S##_level_set_laplacian_masked; \
        static constexpr auto mean_curvature_m =                                          \
            &oxvdb_grid_##S##_level_set_mean_curvature_masked;                            \
        static constexpr auto offset_m = &oxvdb_grid_##S##_level_set_offset_masked;       \
        static constexpr auto f_mean = &oxvdb_grid_##S##_filter_mean;                     \
        static constexpr auto f_median = &oxvdb_grid_##S##_filter_median;                 \
        static constexpr auto f_gaussian = &oxvdb_grid_##S##_filter_gaussian;             \
        static constexpr auto f_mean_m = &oxvdb_grid_##S##_filter_mean_masked;            \
        static constexpr auto f_median_m = &oxvdb_grid_##S##_filter_median_masked;        \
        static constexpr auto f_gaussian_m = &oxvdb_grid_##S##_filter_gaussian_masked;    \
        static constexpr auto set_string = &oxvdb_grid_##S##_meta_set_string;             \
    };
FILTER_API(TF32, f32)
FILTER_API(TF64, f64)
#undef FILTER_API

template <class G>
typename G::Ptr sphere(double r, openvdb::Vec3f c, float vs)
{
    return openvdb::tools::createLevelSetSphere<G>(float(r), c, vs, 3.f);
}

// The three inputs, by name.
template <class G>
std::vector<std::pair<std::string, typename G::Ptr>> inputs()
{
    using V = typename G::ValueType;
    std::vector<std::pair<std::string, typename G::Ptr>> out;
    out.push_back({"sphere", sphere<G>(7.3, {0.31f, -0.27f, 0.13f}, 0.5f)});
    {
        auto a = sphere<G>(5.0, {-2.f, 0.f, 0.f}, 0.5f);
        auto b = sphere<G>(4.0, {2.5f, 1.f, 0.5f}, 0.5f);
        openvdb::tools::csgUnion(*a, *b);
        out.push_back({"csg", a});
    }
    {
        auto g = sphere<G>(6.0, {0.f, 0.f, 0.f}, 0.5f);
        for (auto it = g->tree().beginValueOn(); it; ++it) {
            const openvdb::Coord c = it.getCoord();
            const double n = std::sin(0.9 * c.x()) * std::cos(1.3 * c.y()) * std::sin(0.7 * c.z() + 1.0);
            it.setValue(V(*it + V(0.2 * n)));
        }
        out.push_back({"noisy", g});
    }
    for (auto& [what, g] : out) g->setGridClass(openvdb::GRID_LEVEL_SET);
    return out;
}

// A float mask over the inputs: a ramp along x from -0.5 to 1.5 (world x from -4 to 4),
// at voxel size `vs` (0.5: the inputs' transform).
openvdb::FloatGrid::Ptr ramp(float vs)
{
    auto m = openvdb::FloatGrid::create(0.f);
    m->setTransform(openvdb::math::Transform::createLinearTransform(vs));
    const int n = int(std::ceil(8.f / vs));
    auto acc = m->getAccessor();
    for (int x = -n; x <= n; ++x)
        for (int y = -n; y <= n; y += 1)
            for (int z = -n; z <= n; z += 1)
                if ((x + y + z) % 3 != 0) acc.setValue(openvdb::Coord(x, y, z), -0.5f + (x * vs + 4.f) / 4.f);
    return m;
}

template <class T>
typename T::Grid* copyOf(const typename T::VGrid& v, bool levelSet = true)
{
    typename T::Grid* g = toOxvdb<T>(v);
    if (g && levelSet) okStatus(Fil<T>::set_string(g, "class", "level set"), "class");
    return g;
}

// Runs `ov` on a copy of `input` and `ox` on its oxvdb copy, then compares exactly; the
// input must have changed (an equal result of two no-ops would prove nothing).
template <class T, class OV, class OX>
void compareOne(const std::string& name, const typename T::VGrid& input, OV ov, OX ox,
                bool levelSet = true)
{
    auto v = input.deepCopy();
    typename T::Grid* o = copyOf<T>(*v, levelSet);
    if (!o) return;
    ov(*v);
    auto acc = input.getConstAccessor();
    size_t changed = 0;
    for (auto it = v->cbeginValueOn(); it; ++it) changed += acc.getValue(it.getCoord()) != *it;
    check(changed > 0, name + ": OpenVDB changed the input");
    if (okStatus(ox(o), name)) compareGrids<T>(name, o, *v, 0.0);
    T::grid_free(o);
}

template <class T>
void levelSetAll()
{
    using G = typename T::VGrid;
    using V = typename G::ValueType;
    using F = openvdb::tools::LevelSetFilter<G>;
    for (const auto& [what, g] : inputs<G>()) {
        auto name = [&](const char* op) { return fmt("filter %s %s %s", what.c_str(), op, T::name); };
        for (int w : {1, 2}) {
            compareOne<T>(fmt("%s w=%d", name("mean").c_str(), w), *g, [&](G& v) { F(v).mean(w); },
                          [&](auto* o) { return Fil<T>::mean(o, nullptr, w); });
        }
        compareOne<T>(name("median"), *g, [](G& v) { F(v).median(1); },
                      [](auto* o) { return Fil<T>::median(o, nullptr, 1); });
        compareOne<T>(name("gaussian"), *g, [](G& v) { F(v).gaussian(1); },
                      [](auto* o) { return Fil<T>::gaussian(o, nullptr, 1); });
        compareOne<T>(name("laplacian"), *g, [](G& v) { F(v).laplacian(); },
                      [](auto* o) { return Fil<T>::laplacian(o, nullptr); });
        compareOne<T>(name("mean-curvature"), *g, [](G& v) { F(v).meanCurvature(); },
                      [](auto* o) { return Fil<T>::mean_curvature(o, nullptr); });
        for (double d : {0.7, -0.4, 0.25}) {
            compareOne<T>(fmt("%s %g", name("offset").c_str(), d), *g, [&](G& v) { F(v).offset(V(d)); },
                          [&](auto* o) { return Fil<T>::offset(o, nullptr, V(d)); });
        }
    }
    // Other tracker options once: the filter's tracking follows them.
    auto g = inputs<G>()[2].second;
    const oxvdb_tracker_options opts{OXVDB_BIAS_WENO5, OXVDB_TVD_RK2, 2, OXVDB_TRIM_ALL, false};
    compareOne<T>(fmt("filter noisy mean WENO5/RK2/2 %s", T::name), *g,
                  [](G& v) {
                      F f(v);
                      f.setState({openvdb::math::WENO5_BIAS, openvdb::math::TVD_RK2, 2, 1});
                      f.mean(1);
                  },
                  [&](auto* o) { return Fil<T>::mean(o, &opts, 1); });
}

TOOLS_TEST("filter/level set f32") { levelSetAll<TF32>(); }
TOOLS_TEST("filter/level set f64") { levelSetAll<TF64>(); }

// Every level-set filter with a mask: the ramp at the grid's transform with OpenVDB's
// default range, a narrower range inverted, and at another voxel size (sampled
// trilinearly).
template <class T>
void levelSetMasked()
{
    using G = typename T::VGrid;
    using V = typename G::ValueType;
    using F = openvdb::tools::LevelSetFilter<G>;
    struct Case {
        const char* what;
        float vs, min, max;
        bool invert;
    };
    const Case cases[] = {{"aligned", 0.5f, 0.f, 1.f, false},
                          {"range+inverted", 0.5f, 0.2f, 0.8f, true},
                          {"other voxel size", 0.3f, 0.f, 1.f, false}};
    const auto in = inputs<G>();
    for (const Case& c : cases) {
        auto mask = ramp(c.vs);
        oxvdb_grid_f32* m = toOxvdb<TF32>(*mask);
        if (!m) continue;
        auto setup = [&](F& f) {
            f.setMaskRange(c.min, c.max);
            f.invertMask(c.invert);
        };
        for (const auto& [what, g] : in) {
            auto name = [&](const char* op) {
                return fmt("filter %s %s masked %s %s", what.c_str(), op, c.what, T::name);
            };
            compareOne<T>(name("mean"), *g, [&](G& v) { F f(v); setup(f); f.mean(1, mask.get()); },
                          [&](auto* o) { return Fil<T>::mean_m(o, nullptr, 1, m, c.min, c.max, c.invert); });
            compareOne<T>(name("median"), *g, [&](G& v) { F f(v); setup(f); f.median(1, mask.get()); },
                          [&](auto* o) { return Fil<T>::median_m(o, nullptr, 1, m, c.min, c.max, c.invert); });
            compareOne<T>(name("gaussian"), *g, [&](G& v) { F f(v); setup(f); f.gaussian(1, mask.get()); },
                          [&](auto* o) { return Fil<T>::gaussian_m(o, nullptr, 1, m, c.min, c.max, c.invert); });
            compareOne<T>(name("laplacian"), *g, [&](G& v) { F f(v); setup(f); f.laplacian(mask.get()); },
                          [&](auto* o) { return Fil<T>::laplacian_m(o, nullptr, m, c.min, c.max, c.invert); });
            compareOne<T>(name("mean-curvature"), *g,
                          [&](G& v) { F f(v); setup(f); f.meanCurvature(mask.get()); },
                          [&](auto* o) {
                              return Fil<T>::mean_curvature_m(o, nullptr, m, c.min, c.max, c.invert);
                          });
            compareOne<T>(name("offset"), *g, [&](G& v) { F f(v); setup(f); f.offset(V(0.6), mask.get()); },
                          [&](auto* o) {
                              return Fil<T>::offset_m(o, nullptr, V(0.6), m, c.min, c.max, c.invert);
                          });
        }
        oxvdb_grid_f32_free(m);
    }
}

TOOLS_TEST("filter/level set masked f32") { levelSetMasked<TF32>(); }
TOOLS_TEST("filter/level set masked f64") { levelSetMasked<TF64>(); }

// The generic filter on the inputs read as plain grids (no level-set class, no
// tracking), with iterations and masks.
template <class T>
void genericAll()
{
    using G = typename T::VGrid;
    using F = openvdb::tools::Filter<G>;
    auto mask = ramp(0.5f);
    oxvdb_grid_f32* m = toOxvdb<TF32>(*mask);
    if (!m) return;
    for (auto [what, g] : inputs<G>()) {
        g->setGridClass(openvdb::GRID_UNKNOWN);
        auto name = [&](const char* op, int w, int n) {
            return fmt("filter generic %s %s w=%d n=%d %s", what.c_str(), op, w, n, T::name);
        };
        for (auto [w, n] : {std::pair{1, 1}, std::pair{2, 3}}) {
            compareOne<T>(name("mean", w, n), *g, [&](G& v) { F(v).mean(w, n); },
                          [&](auto* o) { return Fil<T>::f_mean(o, w, n); }, false);
            compareOne<T>(name("median", w, n), *g, [&](G& v) { F(v).median(w, n); },
                          [&](auto* o) { return Fil<T>::f_median(o, w, n); }, false);
            compareOne<T>(name("gaussian", w, n), *g, [&](G& v) { F(v).gaussian(w, n); },
                          [&](auto* o) { return Fil<T>::f_gaussian(o, w, n); }, false);
        }
        auto masked = [&](G& v) {
            F f(v);
            f.setMaskRange(0.1f, 0.9f);
            f.invertMask(true);
            return f;
        };
        compareOne<T>(name("mean masked", 1, 2), *g, [&](G& v) { masked(v).mean(1, 2, mask.get()); },
                      [&](auto* o) { return Fil<T>::f_mean_m(o, 1, 2, m, 0.1f, 0.9f, true); }, false);
        compareOne<T>(name("median masked", 1, 1), *g, [&](G& v) { masked(v).median(1, 1, mask.get()); },
                      [&](auto* o) { return Fil<T>::f_median_m(o, 1, 1, m, 0.1f, 0.9f, true); }, false);
        compareOne<T>(name("gaussian masked", 1, 1), *g,
                      [&](G& v) { masked(v).gaussian(1, 1, mask.get()); },
                      [&](auto* o) { return Fil<T>::f_gaussian_m(o, 1, 1, m, 0.1f, 0.9f, true); }, false);
    }
    oxvdb_grid_f32_free(m);
}

TOOLS_TEST("filter/generic f32") { genericAll<TF32>(); }
TOOLS_TEST("filter/generic f64") { genericAll<TF64>(); }

// Refusals: not a level set, a zero width, zero iterations, a bad mask range, a bad
// offset; nothing changes.
TOOLS_TEST("filter/errors")
{
    auto g = sphere<openvdb::FloatGrid>(5.0, {0.f, 0.f, 0.f}, 0.5f);
    oxvdb_grid_f32* o = toOxvdb<TF32>(*g);
    if (!o) return;
    const auto bad = OXVDB_STATUS_INVALID_ARGUMENT;
    check(oxvdb_grid_f32_level_set_mean(o, nullptr, 1) == bad, "filter: no class is refused");
    okStatus(oxvdb_grid_f32_meta_set_string(o, "class", "level set"), "class");
    check(oxvdb_grid_f32_level_set_mean(o, nullptr, 0) == bad, "filter: width 0 is refused");
    check(oxvdb_grid_f32_level_set_median(o, nullptr, 65) == bad, "filter: width 65 is refused");
    check(oxvdb_grid_f32_level_set_offset(o, nullptr, NAN) == bad, "filter: a NaN offset is refused");
    check(oxvdb_grid_f32_level_set_offset(o, nullptr, 1e9f) == bad, "filter: a huge offset is refused");
    check(oxvdb_grid_f32_level_set_mean_masked(o, nullptr, 1, o, 1.f, 1.f, false) == bad,
          "filter: an empty mask range is refused");
    check(oxvdb_grid_f32_filter_mean(o, 1, 0) == bad, "filter: zero iterations are refused");
    check(oxvdb_grid_f32_filter_gaussian(o, 0, 1) == bad, "filter: generic width 0 is refused");
    g->setGridClass(openvdb::GRID_LEVEL_SET);
    compareGrids<TF32>("filter: refusals change nothing", o, *g, 0.0);
    // A grid that masks itself reads the mask as it was before the call.
    auto v = g->deepCopy();
    openvdb::tools::Filter<openvdb::FloatGrid> f(*v);
    f.setMaskRange(-1.f, 1.f);
    auto maskCopy = g->deepCopy();
    f.mean(1, 1, maskCopy.get());
    if (okStatus(oxvdb_grid_f32_filter_mean_masked(o, 1, 1, o, -1.f, 1.f, false), "self mask"))
        compareGrids<TF32>("filter: a grid masking itself", o, *v, 0.0);
    oxvdb_grid_f32_free(o);
}

} // namespace
