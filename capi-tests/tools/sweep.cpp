// Fast sweeping (issue 17, item 5): oxvdb_grid_<T>_fog_to_sdf / _sdf_to_sdf / _dilate_sdf
// / _mask_sdf / _extend_field / _extend_field_vec3 against OpenVDB's tools::FastSweeping
// (fogToSdf, sdfToSdf, dilateSdf, maskSdf, fogToSdfAndExt, sdfToSdfAndExt). Inputs are
// OpenVDB grids copied into oxvdb exactly: the fog volume of a sphere (sdfToFogVolume,
// with active tiles inside), a noisy sphere (a deterministic perturbation of every
// active value), a CSG union of two spheres and a stretched sphere (values times 1.7).
// Both sides compute in the value type with the same expressions and the same order of
// dependent updates, so the distance fields must be identical (tolerance 0): topology,
// states, values, tiles and background. The extended fields too: the callback is the
// same function of the world position on both sides (OpenVDB 10.0.1 passes the index
// position, which the OpenVDB side maps to world through the input's transform).
#include "bridge.h"

#include <openvdb/tools/Composite.h>
#include <openvdb/tools/FastSweeping.h>
#include <openvdb/tools/LevelSetSphere.h>
#include <openvdb/tools/LevelSetUtil.h>

#include <cmath>

using namespace tools;

namespace {

template <class T>
struct Sweep;
#define SWEEP_API(TT, S)                                                          \
    template <>                                                                   \
    struct Sweep<TT> {                                                            \
        static constexpr auto fog_to_sdf = &oxvdb_grid_##S##_fog_to_sdf;          \
        static constexpr auto sdf_to_sdf = &oxvdb_grid_##S##_sdf_to_sdf;          \
        static constexpr auto dilate_sdf = &oxvdb_grid_##S##_dilate_sdf;          \
        static constexpr auto mask_sdf = &oxvdb_grid_##S##_mask_sdf;              \
        static constexpr auto extend = &oxvdb_grid_##S##_extend_field;            \
        static constexpr auto extend_vec3 = &oxvdb_grid_##S##_extend_field_vec3;  \
    };
SWEEP_API(TF32, f32)
SWEEP_API(TF64, f64)
#undef SWEEP_API

template <class G>
typename G::Ptr sphere(double r, openvdb::Vec3f c, float vs)
{
    return openvdb::tools::createLevelSetSphere<G>(float(r), c, vs, 3.f);
}

// The level-set inputs, by name.
template <class G>
std::vector<std::pair<std::string, typename G::Ptr>> levelSets()
{
    using V = typename G::ValueType;
    std::vector<std::pair<std::string, typename G::Ptr>> out;
    {
        auto g = sphere<G>(8.0, {0.2f, -0.1f, 0.3f}, 0.5f);
        for (auto it = g->tree().beginValueOn(); it; ++it) {
            const openvdb::Coord c = it.getCoord();
            const double n = std::sin(0.9 * c.x()) * std::cos(1.3 * c.y()) * std::sin(0.7 * c.z() + 1.0);
            it.setValue(V(*it + V(0.2 * n)));
        }
        out.push_back({"noisy", g});
    }
    {
        auto a = sphere<G>(6.0, {-2.f, 0.f, 0.f}, 0.5f);
        auto b = sphere<G>(5.0, {3.f, 1.f, 0.5f}, 0.5f);
        openvdb::tools::csgUnion(*a, *b);
        out.push_back({"csg", a});
    }
    {
        auto g = sphere<G>(7.0, {0.f, 0.f, 0.f}, 0.5f);
        for (auto it = g->tree().beginValueOn(); it; ++it) it.setValue(V(*it * V(1.7)));
        out.push_back({"stretched", g});
    }
    return out;
}

// The fog volume of a sphere (OpenVDB's sdfToFogVolume: a ramp across the inner half of
// the band, active tiles of 1 inside).
template <class G>
typename G::Ptr fog(double r, float vs)
{
    auto g = sphere<G>(r, {0.35f, 0.1f, -0.2f}, vs);
    openvdb::tools::sdfToFogVolume(*g);
    return g;
}

// How many active values of `after` differ from `before` (a guard that the tool did
// something: equal results of two no-ops would prove nothing).
template <class G>
size_t changed(const G& before, const G& after)
{
    auto acc = before.getConstAccessor();
    size_t n = 0;
    for (auto it = after.cbeginValueOn(); it; ++it) n += acc.getValue(it.getCoord()) != *it;
    return n;
}

oxvdb_sweep_options opts(int n)
{
    return oxvdb_sweep_options{uint32_t(n), 0.0};
}

// Compares oxvdb's distance field with OpenVDB's, checks the report, frees it.
template <class T>
void compareSdf(const std::string& name, oxvdb_status st, typename T::Grid* o,
                const typename T::VGrid& v, const oxvdb_sweep_report& rep, int n)
{
    if (!okStatus(st, name)) return;
    check(rep.iterations == uint32_t(n), name + ": iterations reported");
    compareGrids<T>(name, o, v, 0.0);
    T::grid_free(o);
}

template <class T>
void fogToSdf()
{
    using G = typename T::VGrid;
    using V = typename G::ValueType;
    for (float vs : {0.5f, 0.3f}) {
        auto f = fog<G>(6.0, vs);
        typename T::Grid* in = toOxvdb<T>(*f);
        if (!in) continue;
        for (double iso : {0.5, 0.3}) {
            for (int n : {1, 3}) {
                const std::string name = fmt("sweep fog_to_sdf vs=%g iso=%g n=%d %s", vs, iso, n, T::name);
                auto v = openvdb::tools::fogToSdf(*f, V(iso), n);
                check(changed(*f, *v) > 0, name + ": OpenVDB changed the fog");
                typename T::Grid* o = nullptr;
                oxvdb_sweep_report rep{};
                const auto op = opts(n);
                const oxvdb_status st = Sweep<T>::fog_to_sdf(in, V(iso), &op, &o, &rep);
                compareSdf<T>(name, st, o, *v, rep, n);
            }
        }
        T::grid_free(in);
    }
}
TOOLS_TEST("sweep/fog_to_sdf f32") { fogToSdf<TF32>(); }
TOOLS_TEST("sweep/fog_to_sdf f64") { fogToSdf<TF64>(); }

template <class T>
void sdfToSdf()
{
    using G = typename T::VGrid;
    using V = typename G::ValueType;
    for (const auto& [what, g] : levelSets<G>()) {
        typename T::Grid* in = toOxvdb<T>(*g);
        if (!in) continue;
        for (double iso : {0.0, 0.4}) {
            for (int n : {1, 2}) {
                const std::string name =
                    fmt("sweep sdf_to_sdf %s iso=%g n=%d %s", what.c_str(), iso, n, T::name);
                auto v = openvdb::tools::sdfToSdf(*g, V(iso), n);
                check(changed(*g, *v) > 0, name + ": OpenVDB changed the input");
                typename T::Grid* o = nullptr;
                oxvdb_sweep_report rep{};
                const auto op = opts(n);
                const oxvdb_status st = Sweep<T>::sdf_to_sdf(in, V(iso), &op, &o, &rep);
                compareSdf<T>(name, st, o, *v, rep, n);
            }
        }
        T::grid_free(in);
    }
}
TOOLS_TEST("sweep/sdf_to_sdf f32") { sdfToSdf<TF32>(); }
TOOLS_TEST("sweep/sdf_to_sdf f64") { sdfToSdf<TF64>(); }

template <class T>
void dilateSdf()
{
    using G = typename T::VGrid;
    using openvdb::tools::FastSweepingDomain;
    const auto inputs = levelSets<G>();
    for (size_t k = 0; k < inputs.size(); k += 2) { // noisy and stretched
        const auto& [what, g] = inputs[k];
        typename T::Grid* in = toOxvdb<T>(*g);
        if (!in) continue;
        for (auto nn : {openvdb::tools::NN_FACE, openvdb::tools::NN_FACE_EDGE_VERTEX}) {
            for (auto mode : {FastSweepingDomain::SWEEP_ALL, FastSweepingDomain::SWEEP_GREATER_THAN_ISOVALUE,
                              FastSweepingDomain::SWEEP_LESS_THAN_ISOVALUE}) {
                for (int d : {3, 7}) {
                    const std::string name = fmt("sweep dilate_sdf %s d=%d nn=%d mode=%d %s", what.c_str(),
                                                 d, int(nn), int(mode), T::name);
                    auto v = openvdb::tools::dilateSdf(*g, d, nn, 1, mode);
                    check(v->activeVoxelCount() > g->activeVoxelCount(), name + ": OpenVDB dilated");
                    typename T::Grid* o = nullptr;
                    oxvdb_sweep_report rep{};
                    const auto op = opts(1);
                    const oxvdb_status st = Sweep<T>::dilate_sdf(in, uint32_t(d), uint32_t(nn), uint32_t(mode), &op, &o, &rep);
                compareSdf<T>(name, st, o, *v, rep, 1);
                }
            }
        }
        T::grid_free(in);
    }
}
TOOLS_TEST("sweep/dilate_sdf f32") { dilateSdf<TF32>(); }
TOOLS_TEST("sweep/dilate_sdf f64") { dilateSdf<TF64>(); }

template <class T>
void maskSdf()
{
    using G = typename T::VGrid;
    auto g = sphere<G>(5.0, {0.2f, 0.f, -0.1f}, 0.5f);
    typename T::Grid* in = toOxvdb<T>(*g);
    if (!in) return;
    // A slab through the sphere, and a block of whole leaves (active tiles of the lower
    // nodes) beside it.
    openvdb::MaskGrid mask(false);
    mask.setTransform(g->transform().copy());
    mask.tree().fill(openvdb::CoordBBox({-30, -3, -2}, {30, 4, 2}), true, true);
    mask.tree().fill(openvdb::CoordBBox({16, 16, 0}, {31, 31, 15}), true, true);
    mask.tree().setValueOn(openvdb::Coord(0, 25, 3));
    check(mask.tree().hasActiveTiles(), "sweep mask_sdf: the mask has active tiles");
    oxvdb_grid_mask* m = toOxvdb<TMask>(mask);
    for (int n : {1, 2}) {
        const std::string name = fmt("sweep mask_sdf n=%d %s", n, T::name);
        auto v = openvdb::tools::maskSdf(*g, mask, false, n);
        check(v->activeVoxelCount() > g->activeVoxelCount(), name + ": OpenVDB extended");
        typename T::Grid* o = nullptr;
        oxvdb_sweep_report rep{};
        const auto op = opts(n);
        const oxvdb_status st = Sweep<T>::mask_sdf(in, m, false, &op, &o, &rep);
                compareSdf<T>(name, st, o, *v, rep, n);
    }
    oxvdb_grid_mask_free(m);
    T::grid_free(in);
}
TOOLS_TEST("sweep/mask_sdf f32") { maskSdf<TF32>(); }
TOOLS_TEST("sweep/mask_sdf f64") { maskSdf<TF64>(); }

// The fields extended: functions of the world position.
extern "C" double extScalar(void* user, oxvdb_vec3d w)
{
    (void)user;
    return std::sin(0.7 * w.x) + 0.3 * w.y * w.z - 0.1 * w.z;
}
extern "C" oxvdb_vec3d extVec3(void* user, oxvdb_vec3d w)
{
    (void)user;
    return oxvdb_vec3d{w.x, w.y * w.z, std::cos(w.x + 0.5 * w.y)};
}

template <class T>
void extend()
{
    using G = typename T::VGrid;
    using V = typename G::ValueType;
    struct In {
        std::string what;
        typename G::Ptr grid;
        bool isFog;
        double iso;
    };
    std::vector<In> ins;
    ins.push_back({"fog", fog<G>(6.0, 0.5f), true, 0.5});
    for (const auto& [what, g] : levelSets<G>()) ins.push_back({what, g, false, 0.0});
    for (const auto& in : ins) {
        typename T::Grid* o = toOxvdb<T>(*in.grid);
        if (!o) continue;
        const openvdb::math::Transform xform = in.grid->transform();
        auto scalar = [&](const openvdb::Vec3R& ijk) {
            const openvdb::Vec3d w = xform.indexToWorld(ijk);
            return extScalar(nullptr, oxvdb_vec3d{w.x(), w.y(), w.z()});
        };
        auto vector = [&](const openvdb::Vec3R& ijk) {
            const openvdb::Vec3d w = xform.indexToWorld(ijk);
            const oxvdb_vec3d r = extVec3(nullptr, oxvdb_vec3d{w.x(), w.y(), w.z()});
            // Rounded as oxvdb rounds the callback's vec3d.
            return openvdb::Vec3f(float(r.x), float(r.y), float(r.z));
        };
        const uint32_t input = in.isFog ? OXVDB_SWEEP_INPUT_FOG : OXVDB_SWEEP_INPUT_SDF;
        for (int n : {1, 2}) {
            const auto op = opts(n);
            {
                const std::string name = fmt("sweep extend %s n=%d %s", in.what.c_str(), n, T::name);
                auto [vs, ve] = in.isFog
                    ? openvdb::tools::fogToSdfAndExt(*in.grid, scalar, V(-7), V(in.iso), n)
                    : openvdb::tools::sdfToSdfAndExt(*in.grid, scalar, V(-7), V(in.iso), n);
                typename T::Grid *os = nullptr, *oe = nullptr;
                oxvdb_sweep_report rep{};
                const oxvdb_status st =
                    Sweep<T>::extend(o, input, V(in.iso), extScalar, nullptr, V(-7), &op, &os, &oe, &rep);
                if (okStatus(st, name)) {
                    compareGrids<T>(name + " sdf", os, *vs, 0.0);
                    compareGrids<T>(name + " field", oe, *ve, 0.0);
                    T::grid_free(os);
                    T::grid_free(oe);
                }
            }
            {
                const std::string name = fmt("sweep extend vec3 %s n=%d %s", in.what.c_str(), n, T::name);
                const openvdb::Vec3f bg(1, 2, 3);
                auto [vs, ve] = in.isFog
                    ? openvdb::tools::fogToSdfAndExt(*in.grid, vector, bg, V(in.iso), n)
                    : openvdb::tools::sdfToSdfAndExt(*in.grid, vector, bg, V(in.iso), n);
                typename T::Grid* os = nullptr;
                oxvdb_grid_vec3f* oe = nullptr;
                oxvdb_sweep_report rep{};
                const oxvdb_status st = Sweep<T>::extend_vec3(o, input, V(in.iso), extVec3, nullptr,
                                                              oxvdb_vec3f{1, 2, 3}, &op, &os, &oe, &rep);
                if (okStatus(st, name)) {
                    compareGrids<T>(name + " sdf", os, *vs, 0.0);
                    compareGrids<TVec3>(name + " field", oe, *ve, 0.0);
                    T::grid_free(os);
                    oxvdb_grid_vec3f_free(oe);
                }
            }
        }
        T::grid_free(o);
    }
}
TOOLS_TEST("sweep/extend f32") { extend<TF32>(); }
TOOLS_TEST("sweep/extend f64") { extend<TF64>(); }

// The tolerance (beyond OpenVDB) stops early with the result of that many iterations;
// refusals: zero iterations, no voxel next to the isovalue, a bad enum, a NULL callback.
TOOLS_TEST("sweep/tolerance and errors")
{
    auto f = fog<openvdb::FloatGrid>(12.0, 0.5f);
    check(f->tree().hasActiveTiles(), "sweep errors: the fog has active tiles");
    oxvdb_grid_f32* in = toOxvdb<TF32>(*f);
    if (!in) return;
    oxvdb_sweep_options def{};
    okStatus(oxvdb_sweep_options_default(&def), "sweep defaults");
    check(def.iterations == 1 && def.tolerance == 0.0, "sweep: defaults are OpenVDB's");
    oxvdb_sweep_options tol{50, 1e-4};
    oxvdb_grid_f32* o = nullptr;
    oxvdb_sweep_report rep{};
    if (okStatus(oxvdb_grid_f32_fog_to_sdf(in, 0.5f, &tol, &o, &rep), "sweep tolerance")) {
        check(rep.iterations >= 2 && rep.iterations < 50 && rep.max_change < 1e-4,
              fmt("sweep tolerance: stopped after %u iterations, change %g", rep.iterations, rep.max_change));
        auto v = openvdb::tools::fogToSdf(*f, 0.5f, int(rep.iterations));
        compareGrids<TF32>("sweep tolerance: OpenVDB with as many iterations", o, *v, 0.0);
        oxvdb_grid_f32_free(o);
    }
    o = nullptr;
    const oxvdb_sweep_options zero{0, 0.0};
    check(oxvdb_grid_f32_fog_to_sdf(in, 0.5f, &zero, &o, &rep) == OXVDB_STATUS_INVALID_ARGUMENT && !o,
          "sweep: zero iterations refused");
    check(oxvdb_grid_f32_fog_to_sdf(in, 2.0f, nullptr, &o, &rep) == OXVDB_STATUS_INVALID_ARGUMENT && !o,
          "sweep: an isovalue above the fog refused");
    check(oxvdb_grid_f32_dilate_sdf(in, 2, 7, OXVDB_SWEEP_ALL, nullptr, &o, &rep) == OXVDB_STATUS_INVALID_ENUM,
          "sweep: bad neighbours refused");
    check(oxvdb_grid_f32_dilate_sdf(in, 2, OXVDB_NEIGHBORS_FACE, 3, nullptr, &o, &rep) ==
              OXVDB_STATUS_INVALID_ENUM,
          "sweep: bad domain refused");
    oxvdb_grid_f32* e = nullptr;
    check(oxvdb_grid_f32_extend_field(in, OXVDB_SWEEP_INPUT_FOG, 0.5f, nullptr, nullptr, 0.f, nullptr, &o,
                                      &e, &rep) == OXVDB_STATUS_NULL_POINTER,
          "sweep: NULL callback refused");
    check(oxvdb_grid_f32_sdf_to_sdf(in, 0.5f, nullptr, &o, &rep) == OXVDB_STATUS_INVALID_ARGUMENT && !o,
          "sweep: a level set with active tiles refused");
    oxvdb_grid_f32_free(in);
}

} // namespace
