// Level-set advection (issue 17, item 2): oxvdb_grid_<T>_level_set_advect / _enright /
// _fn against OpenVDB's tools::LevelSetAdvection. Inputs: OpenVDB's Enright test sphere
// (radius 0.15 at (0.35, 0.35, 0.35), voxel 1/64) and a smaller sphere in a vec3 grid
// field. Fields: the Enright field (EnrightField<ValueType>), a vec3 grid sampled in
// world space (DiscreteField<Vec3SGrid, BoxSampler>), the same grid read at the voxels
// (equal transforms, OpenVDB's aligned case), the grid as staggered (DiscreteField with
// StaggeredBoxSampler, class "staggered" on the oxvdb side) and a C callback (on the
// OpenVDB side a field of Vec3d vectors calling the same function). Every spatial scheme
// for one step, every temporal scheme for a full run, forward and backward. Both sides
// compute with the same expressions in the same types; results must be identical
// (topology, states, values: tolerance 0) and the sub-step counts equal.
#include "bridge.h"

#include <openvdb/tools/Interpolation.h>
#include <openvdb/tools/LevelSetAdvect.h>
#include <openvdb/tools/LevelSetSphere.h>

#include <cmath>

using namespace tools;

namespace {

template <class T>
struct Adv;
#define ADV_API(TT, S)                                                               \
    template <>                                                                      \
    struct Adv<TT> {                                                                 \
        static constexpr auto grid = &oxvdb_grid_##S##_level_set_advect;             \
        static constexpr auto enright = &oxvdb_grid_##S##_level_set_advect_enright;  \
        static constexpr auto fn = &oxvdb_grid_##S##_level_set_advect_fn;            \
        static constexpr auto set_string = &oxvdb_grid_##S##_meta_set_string;        \
    };
ADV_API(TF32, f32)
ADV_API(TF64, f64)
#undef ADV_API

using openvdb::math::BiasedGradientScheme;
using openvdb::math::TemporalIntegrationScheme;

const BiasedGradientScheme kSpatial[] = {openvdb::math::FIRST_BIAS, openvdb::math::SECOND_BIAS,
                                         openvdb::math::THIRD_BIAS, openvdb::math::WENO5_BIAS,
                                         openvdb::math::HJWENO5_BIAS};
const TemporalIntegrationScheme kTemporal[] = {openvdb::math::TVD_RK1, openvdb::math::TVD_RK2,
                                               openvdb::math::TVD_RK3};

template <class G>
typename G::Ptr enrightSphere()
{
    auto g = openvdb::tools::createLevelSetSphere<G>(0.15f, openvdb::Vec3f(0.35f), 1.f / 64, 3.f);
    g->setGridClass(openvdb::GRID_LEVEL_SET);
    return g;
}

// A rotation about the axis through (0.5, 0.5, *) plus a drift along z, on a vec3 grid of
// voxel `vs` covering the unit cube and a margin.
openvdb::Vec3SGrid::Ptr swirl(double vs)
{
    auto v = openvdb::Vec3SGrid::create(openvdb::Vec3s(0.f));
    v->setTransform(openvdb::math::Transform::createLinearTransform(vs));
    const int n = int(std::lround(1.0 / vs));
    auto acc = v->getAccessor();
    for (int i = -4; i < n + 4; ++i)
        for (int j = -4; j < n + 4; ++j)
            for (int k = -4; k < n + 4; ++k) {
                const openvdb::Vec3d p = v->indexToWorld(openvdb::Coord(i, j, k));
                acc.setValue(openvdb::Coord(i, j, k),
                             openvdb::Vec3s(float(-(p.y() - 0.5)), float(p.x() - 0.5), 0.25f));
            }
    return v;
}

// The callback both sides call: the Enright field in double, at a phase.
extern "C" void enrightCallback(void* user, oxvdb_vec3d w, double time, oxvdb_vec3d* out)
{
    const double scale = user ? *static_cast<const double*>(user) : 1.0;
    const double pi = openvdb::math::pi<double>();
    const double px = pi * w.x, py = pi * w.y, pz = pi * w.z;
    const double tr = std::cos(time * pi / 3.0);
    const double a = std::sin(2 * py), b = -std::sin(2 * px), c = std::sin(2 * pz);
    out->x = scale * tr * (2 * std::sin(px) * std::sin(px) * a * c);
    out->y = scale * tr * (b * std::sin(py) * std::sin(py) * c);
    out->z = scale * tr * (b * a * std::sin(pz) * std::sin(pz));
}

// OpenVDB's side of the callback: a field of Vec3d vectors in world space.
template <class ScalarT>
struct CallbackField {
    using ValueType = ScalarT;
    using VectorType = openvdb::math::Vec3<double>;
    double* user;
    openvdb::math::Transform transform() const { return openvdb::math::Transform(); }
    VectorType operator()(const openvdb::Vec3d& xyz, ValueType time) const
    {
        oxvdb_vec3d out{};
        enrightCallback(user, oxvdb_vec3d{xyz.x(), xyz.y(), xyz.z()}, double(time), &out);
        return VectorType(out.x, out.y, out.z);
    }
    VectorType operator()(const openvdb::Coord& ijk, ValueType time) const
    {
        return (*this)(ijk.asVec3d(), time);
    }
};

oxvdb_advection_options optionsOf(BiasedGradientScheme s, TemporalIntegrationScheme t)
{
    oxvdb_advection_options o;
    okStatus(oxvdb_advection_options_default(&o), "advection defaults");
    o.spatial_scheme = uint32_t(s);
    o.temporal_scheme = uint32_t(t);
    return o;
}

// Advects a copy of `input` with OpenVDB's advection `adv` of it and oxvdb's `ox`, then
// compares the grids exactly and the sub-step counts.
template <class T, class MakeAdv, class OX>
void compareOne(const std::string& name, const typename T::VGrid& input, BiasedGradientScheme s,
                TemporalIntegrationScheme t, double t0, double t1, MakeAdv makeAdv, OX ox,
                size_t minSteps = 1)
{
    using V = typename T::VGrid::ValueType;
    auto v = input.deepCopy();
    typename T::Grid* o = toOxvdb<T>(*v);
    if (!o) return;
    okStatus(Adv<T>::set_string(o, "class", "level set"), "class");
    size_t vdbSteps = 0;
    {
        auto adv = makeAdv(*v);
        adv->setSpatialScheme(s);
        adv->setTemporalScheme(t);
        vdbSteps = adv->advect(V(t0), V(t1));
    }
    // The surface moved (equal results of two no-ops would prove nothing).
    size_t changed = 0;
    auto acc = input.getConstAccessor();
    for (auto it = v->cbeginValueOn(); it; ++it) changed += acc.getValue(it.getCoord()) != *it;
    check(changed > 0 && vdbSteps >= minSteps,
          name + fmt(": OpenVDB moved the surface (%zu sub-steps)", vdbSteps));
    const oxvdb_advection_options opts = optionsOf(s, t);
    size_t steps = 0;
    if (okStatus(ox(o, &opts, t0, t1, &steps), name)) {
        check(steps == vdbSteps, name + fmt(": %zu sub-steps vs %zu", steps, vdbSteps));
        compareGrids<T>(name, o, *v, 0.0);
    }
    T::grid_free(o);
}

template <class T>
auto enrightAdv()
{
    using G = typename T::VGrid;
    return [](G& g) {
        return std::make_unique<openvdb::tools::LevelSetAdvection<G>>(
            g, openvdb::tools::EnrightField<typename G::ValueType>());
    };
}

template <class T>
auto enrightOx()
{
    return [](auto* o, auto* opts, double t0, double t1, size_t* steps) {
        return Adv<T>::enright(o, opts, t0, t1, steps);
    };
}

// One sub-step (t1 below the first CFL step) of every spatial scheme with every temporal
// scheme, then full runs.
TOOLS_TEST("advect/enright f32")
{
    auto g = enrightSphere<openvdb::FloatGrid>();
    for (auto s : kSpatial)
        for (auto t : kTemporal)
            compareOne<TF32>(fmt("advect enright one step spatial=%d temporal=%d", int(s), int(t)), *g,
                             s, t, 0.0, 0.001, enrightAdv<TF32>(), enrightOx<TF32>());
    for (auto t : kTemporal)
        compareOne<TF32>(fmt("advect enright run temporal=%d", int(t)), *g,
                         openvdb::math::HJWENO5_BIAS, t, 0.0, 0.1, enrightAdv<TF32>(),
                         enrightOx<TF32>(), 10);
    // Backward in time (velocities reversed), from t = 1.
    compareOne<TF32>("advect enright backward", *g, openvdb::math::HJWENO5_BIAS,
                     openvdb::math::TVD_RK2, 1.0, 0.95, enrightAdv<TF32>(), enrightOx<TF32>(), 5);
}

TOOLS_TEST("advect/enright f64")
{
    auto g = enrightSphere<openvdb::DoubleGrid>();
    compareOne<TF64>("advect enright run f64", *g, openvdb::math::HJWENO5_BIAS, openvdb::math::TVD_RK2,
                     0.0, 0.05, enrightAdv<TF64>(), enrightOx<TF64>(), 5);
    compareOne<TF64>("advect enright one step f64 rk3", *g, openvdb::math::WENO5_BIAS,
                     openvdb::math::TVD_RK3, 0.0, 0.001, enrightAdv<TF64>(), enrightOx<TF64>());
}

// A vec3 grid field: sampled in world space (its voxel differs from the level set's),
// read at the voxels (the same transform), and as a staggered grid.
template <class T>
void discrete(const std::string& what)
{
    using G = typename T::VGrid;
    auto g = enrightSphere<G>();
    for (double vs : {1.0 / 48, 1.0 / 64}) {
        auto vel = swirl(vs);
        oxvdb_grid_vec3f* ov = toOxvdb<TVec3>(*vel);
        if (!ov) return;
        for (bool staggered : {false, true}) {
            okStatus(oxvdb_grid_vec3f_meta_set_string(ov, "class", staggered ? "staggered" : "unknown"),
                     "class");
            auto ox = [&](auto* o, auto* opts, double t0, double t1, size_t* steps) {
                return Adv<T>::grid(o, ov, opts, t0, t1, steps);
            };
            for (auto t : kTemporal) {
                const std::string name = fmt("advect %s grid voxel=1/%d staggered=%d temporal=%d",
                                             what.c_str(), int(std::lround(1 / vs)), int(staggered), int(t));
                if (staggered) {
                    using F = openvdb::tools::DiscreteField<openvdb::Vec3SGrid,
                                                            openvdb::tools::StaggeredBoxSampler>;
                    compareOne<T>(
                        name, *g, openvdb::math::HJWENO5_BIAS, t, 0.0, 0.2,
                        [&](G& gg) {
                            return std::make_unique<openvdb::tools::LevelSetAdvection<G, F>>(gg, F(*vel));
                        },
                        ox, 3);
                } else {
                    using F = openvdb::tools::DiscreteField<openvdb::Vec3SGrid>;
                    compareOne<T>(
                        name, *g, openvdb::math::HJWENO5_BIAS, t, 0.0, 0.2,
                        [&](G& gg) {
                            return std::make_unique<openvdb::tools::LevelSetAdvection<G, F>>(gg, F(*vel));
                        },
                        ox, 3);
                }
            }
        }
        oxvdb_grid_vec3f_free(ov);
    }
}

TOOLS_TEST("advect/grid field f32") { discrete<TF32>("f32"); }
TOOLS_TEST("advect/grid field f64") { discrete<TF64>("f64"); }

// The callback path: the same C function on both sides, with a user pointer.
template <class T>
void callback(const std::string& what)
{
    using G = typename T::VGrid;
    auto g = enrightSphere<G>();
    static double scale = 0.75;
    for (auto t : kTemporal)
        compareOne<T>(
            fmt("advect %s callback temporal=%d", what.c_str(), int(t)), *g, openvdb::math::HJWENO5_BIAS, t,
            0.0, 0.05,
            [](G& gg) {
                using F = CallbackField<typename G::ValueType>;
                return std::make_unique<openvdb::tools::LevelSetAdvection<G, F>>(gg, F{&scale});
            },
            [](auto* o, auto* opts, double t0, double t1, size_t* steps) {
                return Adv<T>::fn(o, &enrightCallback, &scale, opts, t0, t1, steps);
            },
            3);
}

TOOLS_TEST("advect/callback f32") { callback<TF32>("f32"); }
TOOLS_TEST("advect/callback f64") { callback<TF64>("f64"); }

// Refusals: not a level set, NaN or infinite times, bad enums, a NULL callback; equal
// times and a zero field take no step; nothing changes.
TOOLS_TEST("advect/errors")
{
    auto g = enrightSphere<openvdb::FloatGrid>();
    oxvdb_grid_f32* o = toOxvdb<TF32>(*g);
    if (!o) return;
    size_t steps = 99;
    check(oxvdb_grid_f32_level_set_advect_enright(o, nullptr, 0.0, 0.1, &steps) ==
              OXVDB_STATUS_INVALID_ARGUMENT,
          "advect: no class is refused");
    okStatus(oxvdb_grid_f32_meta_set_string(o, "class", "level set"), "class");
    oxvdb_advection_options opts;
    okStatus(oxvdb_advection_options_default(&opts), "defaults");
    check(opts.spatial_scheme == OXVDB_BIAS_HJWENO5 && opts.temporal_scheme == OXVDB_TVD_RK2 &&
              opts.tracker.spatial_scheme == OXVDB_BIAS_HJWENO5 &&
              opts.tracker.temporal_scheme == OXVDB_TVD_RK1 && opts.tracker.iterations == 3,
          "advect: defaults are OpenVDB's");
    check(oxvdb_grid_f32_level_set_advect_enright(o, &opts, 0.0, NAN, &steps) ==
              OXVDB_STATUS_INVALID_ARGUMENT,
          "advect: a NaN time is refused");
    check(oxvdb_grid_f32_level_set_advect_enright(o, &opts, 0.0, INFINITY, &steps) ==
              OXVDB_STATUS_INVALID_ARGUMENT,
          "advect: an infinite time is refused");
    oxvdb_advection_options bad = opts;
    bad.temporal_scheme = 3;
    check(oxvdb_grid_f32_level_set_advect_enright(o, &bad, 0.0, 0.1, &steps) == OXVDB_STATUS_INVALID_ENUM,
          "advect: a bad temporal scheme is refused");
    bad = opts;
    bad.tracker.trim = 9;
    check(oxvdb_grid_f32_level_set_advect_enright(o, &bad, 0.0, 0.1, &steps) == OXVDB_STATUS_INVALID_ENUM,
          "advect: a bad tracker option is refused");
    check(oxvdb_grid_f32_level_set_advect_fn(o, nullptr, nullptr, &opts, 0.0, 0.1, &steps) ==
              OXVDB_STATUS_NULL_POINTER,
          "advect: a NULL callback is refused");
    check(steps == 99, "advect: refusals write no step count");
    check(oxvdb_grid_f32_level_set_advect_enright(o, &opts, 0.5, 0.5, &steps) == OXVDB_STATUS_OK &&
              steps == 0,
          "advect: equal times take no step");
    static double zero = 0.0;
    check(oxvdb_grid_f32_level_set_advect_fn(o, &enrightCallback, &zero, nullptr, 0.0, 1.0, &steps) ==
                  OXVDB_STATUS_OK &&
              steps == 0,
          "advect: a zero field takes no step");
    compareGrids<TF32>("advect: refusals change nothing", o, *g, 0.0);
    oxvdb_grid_f32_free(o);
}

} // namespace
