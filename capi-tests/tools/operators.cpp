// Grid operators and samplers (issue 5, item 7) against OpenVDB's tools::gradient,
// laplacian, meanCurvature, divergence, curl, magnitude (GridOperators.h), WenoStencil
// and the Point/Box/Quadratic samplers (Interpolation.h). Inputs are built with OpenVDB
// (level-set spheres of several radii, centres and voxel sizes, non-uniform scale maps,
// active tiles, analytic vec3 fields), copied into oxvdb exactly, and each side runs its
// own tool. Topology must be identical; values agree within 1e-5 of the result's value
// scale (the largest |value| OpenVDB produced), samplers within 1e-6.
#include "bridge.h"

#include <openvdb/math/Stencils.h>
#include <openvdb/tools/GridOperators.h>
#include <openvdb/tools/Interpolation.h>
#include <openvdb/tools/LevelSetSphere.h>

#include <random>

using namespace tools;

namespace {

struct SphereCase {
    float radius;
    openvdb::Vec3f centre;
    float voxel;
};

const SphereCase kSpheres[] = {
    {10.f, {-7.5f, 3.f, 130.f}, 0.5f},
    {30.f, {-100.25f, -50.f, -20.f}, 1.f},
    {17.f, {0.f, -40.3f, 5.f}, 0.3f},
    {4.f, {-1.f, -1.f, -1.f}, 0.25f},
};

std::string label(const SphereCase& s)
{
    return fmt("r=%g c=(%g,%g,%g) dx=%g", s.radius, s.centre.x(), s.centre.y(), s.centre.z(),
               s.voxel);
}

openvdb::FloatGrid::Ptr sphere(const SphereCase& s)
{
    return openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(s.radius, s.centre, s.voxel,
                                                                    3.f);
}

// The largest |active value| of an OpenVDB result (at least `floor`): the value scale the
// tolerance is relative to.
template <class G>
double scaleOf(const G& g, double floor = 1e-3)
{
    double m = floor;
    for (auto it = g.cbeginValueOn(); it; ++it) {
        if constexpr (std::is_same_v<typename G::ValueType, openvdb::Vec3s>) {
            const auto v = *it;
            m = std::max({m, std::fabs(double(v.x())), std::fabs(double(v.y())),
                          std::fabs(double(v.z()))});
        } else {
            m = std::max(m, std::fabs(double(*it)));
        }
    }
    return m;
}

// A non-uniform scale map with a translation (OpenVDB's ScaleTranslateMap).
openvdb::math::Transform::Ptr scaleTranslate(openvdb::Vec3d scale, openvdb::Vec3d t)
{
    return openvdb::math::Transform::Ptr(new openvdb::math::Transform(
        openvdb::math::MapBase::Ptr(new openvdb::math::ScaleTranslateMap(scale, t))));
}

// Runs the four scalar operators on `v` on both sides and compares.
void compareScalarOps(const std::string& what, const openvdb::FloatGrid& v)
{
    TF32::Grid* g = toOxvdb<TF32>(v);
    if (!g) return;
    {
        auto ref = openvdb::tools::gradient(v);
        oxvdb_grid_vec3f* out = nullptr;
        if (okStatus(oxvdb_grid_f32_gradient(g, &out), what + " gradient"))
            compareGrids<TVec3>(what + " gradient", out, *ref, 1e-5 * scaleOf(*ref));
        oxvdb_grid_vec3f_free(out);
    }
    {
        auto ref = openvdb::tools::laplacian(v);
        TF32::Grid* out = nullptr;
        if (okStatus(oxvdb_grid_f32_laplacian(g, &out), what + " laplacian"))
            compareGrids<TF32>(what + " laplacian", out, *ref, 1e-5 * scaleOf(*ref));
        TF32::grid_free(out);
    }
    {
        auto ref = openvdb::tools::meanCurvature(v);
        TF32::Grid* out = nullptr;
        if (okStatus(oxvdb_grid_f32_mean_curvature(g, &out), what + " mean curvature"))
            compareGrids<TF32>(what + " mean curvature", out, *ref, 1e-5 * scaleOf(*ref));
        TF32::grid_free(out);
    }
    TF32::grid_free(g);
}

// Runs divergence, curl and magnitude on `v` on both sides and compares.
void compareVectorOps(const std::string& what, const openvdb::Vec3SGrid& v)
{
    TVec3::Grid* g = toOxvdb<TVec3>(v);
    if (!g) return;
    {
        auto ref = openvdb::tools::divergence(v);
        TF32::Grid* out = nullptr;
        if (okStatus(oxvdb_grid_vec3f_divergence(g, &out), what + " divergence"))
            compareGrids<TF32>(what + " divergence", out, *ref, 1e-5 * scaleOf(*ref));
        TF32::grid_free(out);
    }
    {
        auto ref = openvdb::tools::curl(v);
        TVec3::Grid* out = nullptr;
        if (okStatus(oxvdb_grid_vec3f_curl(g, &out), what + " curl"))
            compareGrids<TVec3>(what + " curl", out, *ref, 1e-5 * scaleOf(*ref));
        TVec3::grid_free(out);
    }
    {
        auto ref = openvdb::tools::magnitude(v);
        TF32::Grid* out = nullptr;
        if (okStatus(oxvdb_grid_vec3f_magnitude(g, &out), what + " magnitude"))
            compareGrids<TF32>(what + " magnitude", out, *ref, 1e-5 * scaleOf(*ref));
        TF32::grid_free(out);
    }
    TVec3::grid_free(g);
}

// An analytic vector field set voxel by voxel over a box straddling the origin and leaf
// boundaries, with an active tile beside it, a voxel size of 0.4 and a translation.
openvdb::Vec3SGrid::Ptr analyticField()
{
    auto v = openvdb::Vec3SGrid::create(openvdb::Vec3s(0.f, 0.f, 0.f));
    v->setTransform(openvdb::math::Transform::createLinearTransform(0.4));
    v->transform().postTranslate(openvdb::Vec3d(1.0, -2.0, 3.0));
    auto acc = v->getAccessor();
    for (int x = -21; x < 19; ++x)
        for (int y = -13; y < 22; ++y)
            for (int z = -30; z < 5; ++z) {
                const double px = 0.4 * x, py = 0.4 * y, pz = 0.4 * z;
                acc.setValue(Coord(x, y, z),
                             openvdb::Vec3s(float(std::sin(0.3 * py) + 0.05 * px * pz),
                                            float(std::cos(0.2 * pz) * px * 0.1),
                                            float(0.03 * px * py - 0.2 * pz)));
            }
    v->tree().addTile(1, Coord(32, 0, 0), openvdb::Vec3s(1.f, -2.f, 0.5f), true);
    return v;
}

} // namespace

TOOLS_TEST("operators/scalar_spheres")
{
    for (const SphereCase& s : kSpheres) compareScalarOps("sphere " + label(s), *sphere(s));
}

TOOLS_TEST("operators/scalar_double")
{
    // Double grids: Laplacian and mean curvature stay double; the gradient comes back as
    // vec3f (oxvdb has no vec3d grid), compared with OpenVDB's Vec3DGrid rounded to float.
    for (const SphereCase& s : {kSpheres[0], kSpheres[1]}) {
        const std::string what = "double sphere " + label(s);
        auto v = openvdb::tools::createLevelSetSphere<openvdb::DoubleGrid>(s.radius, s.centre,
                                                                           s.voxel, 3.f);
        TF64::Grid* g = toOxvdb<TF64>(*v);
        if (!g) continue;
        {
            auto ref = openvdb::tools::laplacian(*v);
            TF64::Grid* out = nullptr;
            if (okStatus(oxvdb_grid_f64_laplacian(g, &out), what + " laplacian"))
                compareGrids<TF64>(what + " laplacian", out, *ref, 1e-5 * scaleOf(*ref));
            TF64::grid_free(out);
        }
        {
            auto ref = openvdb::tools::meanCurvature(*v);
            TF64::Grid* out = nullptr;
            if (okStatus(oxvdb_grid_f64_mean_curvature(g, &out), what + " mean curvature"))
                compareGrids<TF64>(what + " mean curvature", out, *ref, 1e-5 * scaleOf(*ref));
            TF64::grid_free(out);
        }
        {
            auto ref = openvdb::tools::gradient(*v);
            openvdb::Vec3SGrid rounded(openvdb::Vec3s(0.f));
            rounded.setTree(openvdb::Vec3STree::Ptr(
                new openvdb::Vec3STree(ref->tree(), openvdb::Vec3s(0.f), openvdb::TopologyCopy())));
            auto acc = rounded.getAccessor();
            for (auto it = ref->cbeginValueOn(); it; ++it)
                acc.setValueOnly(it.getCoord(), openvdb::Vec3s(*it));
            oxvdb_grid_vec3f* out = nullptr;
            if (okStatus(oxvdb_grid_f64_gradient(g, &out), what + " gradient"))
                compareGrids<TVec3>(what + " gradient", out, rounded, 1e-5 * scaleOf(rounded));
            oxvdb_grid_vec3f_free(out);
        }
        TF64::grid_free(g);
    }
}

TOOLS_TEST("operators/scalar_scale_map")
{
    // The same band under a per-axis voxel size: OpenVDB's ScaleMap formulas.
    auto g = sphere(kSpheres[0]);
    g->setTransform(scaleTranslate(openvdb::Vec3d(0.5, 0.7, 0.35), openvdb::Vec3d(-3, 2, 1)));
    compareScalarOps("sphere under a scale map", *g);
}

TOOLS_TEST("operators/scalar_active_tiles")
{
    // A smooth field in voxels with active tiles at two levels beside and inside it: the
    // tiles are voxelized and their border voxels see the neighbouring leaves.
    openvdb::FloatGrid g(0.5f);
    g.setTransform(openvdb::math::Transform::createLinearTransform(0.7));
    auto acc = g.getAccessor();
    for (int x = -20; x < 12; ++x)
        for (int y = -9; y < 17; ++y)
            for (int z = -4; z < 30; ++z)
                acc.setValue(Coord(x, y, z),
                             float(std::sin(0.1 * x) * std::cos(0.13 * y) + 0.01 * z * z));
    g.tree().addTile(1, Coord(16, 0, 0), 2.f, true);
    g.tree().addTile(1, Coord(-32, -8, 8), -1.f, true);
    g.tree().addTile(2, Coord(-256, 0, 0), 3.f, true);
    compareScalarOps("field with active tiles", g);
}

TOOLS_TEST("operators/vector_fields")
{
    compareVectorOps("analytic vec3 field", *analyticField());
    for (const SphereCase& s : kSpheres) {
        auto grad = openvdb::tools::gradient(*sphere(s));
        compareVectorOps("gradient of sphere " + label(s), *grad);
    }
}

TOOLS_TEST("operators/weno5_gradient")
{
    // OpenVDB's WenoStencil gives the one-sided WENO5 derivatives per axis through
    // gradient(V) (V > 0: backward, else forward); Godunov's rule (upwind away from the
    // zero crossing) picks one per axis. oxvdb's gradient_weno5 must equal that choice,
    // and its squared length WenoStencil::normSqGrad.
    for (const SphereCase& s : kSpheres) {
        const std::string what = "weno5 gradient " + label(s);
        auto v = sphere(s);
        TF32::Grid* g = toOxvdb<TF32>(*v);
        oxvdb_grid_vec3f* out = nullptr;
        if (!g || !okStatus(oxvdb_grid_f32_gradient_weno5(g, 0.f, &out), what)) continue;
        uint64_t count = 0;
        okStatus(oxvdb_grid_vec3f_active_voxel_count(out, &count), what + " count");
        check(count == v->activeVoxelCount(), what + ": active topology");
        openvdb::math::WenoStencil<openvdb::FloatGrid> st(*v);
        oxvdb_accessor_vec3f* acc = nullptr;
        okStatus(oxvdb_accessor_vec3f_new(out, &acc), what + " accessor");
        long bad = 0, n = 0;
        for (auto it = v->cbeginValueOn(); it && acc; ++it, ++n) {
            st.moveTo(it.getCoord());
            const openvdb::Vec3s m = st.gradient(openvdb::Vec3s(1.f));
            const openvdb::Vec3s p = st.gradient(openvdb::Vec3s(-1.f));
            const bool outside = *it > 0.f;
            float want[3];
            for (int a = 0; a < 3; ++a) {
                const float bm = outside ? std::max(m[a], 0.f) : std::min(m[a], 0.f);
                const float bp = outside ? std::min(p[a], 0.f) : std::max(p[a], 0.f);
                want[a] = bm * bm >= bp * bp ? bm : bp;
            }
            oxvdb_vec3f got{};
            bool on = false;
            okStatus(oxvdb_accessor_vec3f_probe(acc, oc(it.getCoord()), &got, &on), what);
            const double tol = 1e-5 / s.voxel;
            const double n2 = double(got.x) * got.x + double(got.y) * got.y +
                              double(got.z) * got.z;
            const double ref2 = st.normSqGrad(0.f);
            if (!on || std::fabs(got.x - want[0]) > tol || std::fabs(got.y - want[1]) > tol ||
                std::fabs(got.z - want[2]) > tol || std::fabs(n2 - ref2) > 1e-4 * (1 + ref2)) {
                if (bad++ < 5)
                    check(false, what + " at " + cstr(it.getCoord()) +
                                     fmt(": {%g,%g,%g} vs {%g,%g,%g}, |g|^2 %g vs %g", got.x,
                                         got.y, got.z, want[0], want[1], want[2], n2, ref2));
            }
        }
        if (bad == 0) check(n > 0, what);
        oxvdb_accessor_vec3f_free(acc);
        oxvdb_grid_vec3f_free(out);
        TF32::grid_free(g);
    }
}

namespace {

// Points to sample: in the band (an active voxel plus a random offset of up to 1.5
// voxels), near leaf faces (a multiple of 8 plus a small offset), and far outside.
std::vector<openvdb::Vec3d> samplePoints(const openvdb::GridBase& grid,
                                         const std::vector<Coord>& active, std::mt19937_64& rng)
{
    std::uniform_real_distribution<double> u(-1.5, 1.5), tiny(-0.02, 0.02);
    std::vector<openvdb::Vec3d> pts;
    for (int i = 0; i < 3000; ++i) {
        const Coord c = active[rng() % active.size()];
        pts.emplace_back(c.x() + u(rng), c.y() + u(rng), c.z() + u(rng));
    }
    for (int i = 0; i < 1000; ++i) {
        const Coord c = active[rng() % active.size()];
        auto face = [&](int v) { return double((v >> 3) << 3) + tiny(rng) - 0.5; };
        pts.emplace_back(face(c.x()), c.y() + u(rng), face(c.z()));
        pts.emplace_back(c.x() + tiny(rng), face(c.y()), c.z() + u(rng));
    }
    for (int i = 0; i < 500; ++i)
        pts.emplace_back(5000 * u(rng), -3000 * u(rng), 7000 * u(rng));
    (void)grid;
    return pts;
}

template <class T>
double diff(typename T::CV a, const typename T::VV& b)
{
    if constexpr (std::is_same_v<typename T::CV, oxvdb_vec3f>) {
        return std::max({std::fabs(double(a.x) - b.x()), std::fabs(double(a.y) - b.y()),
                         std::fabs(double(a.z) - b.z())});
    } else {
        return std::fabs(double(a) - double(b));
    }
}

template <class T>
struct Sample;
template <>
struct Sample<TF32> {
    static constexpr auto one = &oxvdb_grid_f32_sample;
    static constexpr auto batch = &oxvdb_grid_f32_sample_batch;
};
template <>
struct Sample<TF64> {
    static constexpr auto one = &oxvdb_grid_f64_sample;
    static constexpr auto batch = &oxvdb_grid_f64_sample_batch;
};
template <>
struct Sample<TVec3> {
    static constexpr auto one = &oxvdb_grid_vec3f_sample;
    static constexpr auto batch = &oxvdb_grid_vec3f_sample_batch;
};

// One OpenVDB sampler against oxvdb's `kind` at every point, in index space (the points)
// and in world space (the points mapped by the grid's transform), single and batched.
template <class T, class VSampler>
void compareSampler(const std::string& what, typename T::Grid* g, const typename T::VGrid& v,
                    uint32_t kind, const std::vector<openvdb::Vec3d>& pts, double tol)
{
    openvdb::tools::GridSampler<typename T::VGrid, VSampler> ref(v);
    for (uint32_t space : {uint32_t(OXVDB_SPACE_INDEX), uint32_t(OXVDB_SPACE_WORLD)}) {
        const std::string at = what + (space == OXVDB_SPACE_INDEX ? " index" : " world");
        std::vector<oxvdb_vec3d> in;
        std::vector<typename T::VV> want;
        for (const auto& p : pts) {
            const openvdb::Vec3d q = space == OXVDB_SPACE_INDEX ? p : v.indexToWorld(p);
            in.push_back(oxvdb_vec3d{q.x(), q.y(), q.z()});
            want.push_back(space == OXVDB_SPACE_INDEX ? ref.isSample(q) : ref.wsSample(q));
        }
        std::vector<typename T::CV> batch(in.size());
        if (!okStatus(Sample<T>::batch(g, kind, space, in.data(), in.size(), batch.data()),
                      at + " batch"))
            continue;
        long bad = 0;
        for (size_t i = 0; i < in.size(); ++i) {
            typename T::CV got{};
            okStatus(Sample<T>::one(g, kind, space, in[i], &got), at);
            const double d = std::max(diff<T>(got, want[i]), diff<T>(batch[i], want[i]));
            if (d > tol && bad++ < 5)
                check(false, at + fmt(" at (%.9g,%.9g,%.9g): ", in[i].x, in[i].y, in[i].z) +
                                 T::str(got) + " / batch " + T::str(batch[i]) + " vs " +
                                 T::str(T::toC(want[i])));
        }
        check(bad == 0, at + fmt(": %zu points", in.size()));
    }
}

template <class T>
void compareSamplers(const std::string& what, const typename T::VGrid& v, uint64_t seed)
{
    std::vector<Coord> active;
    for (auto it = v.cbeginValueOn(); it; ++it)
        if (it.isVoxelValue()) active.push_back(it.getCoord());
    std::mt19937_64 rng(seed);
    const std::vector<openvdb::Vec3d> pts = samplePoints(v, active, rng);
    typename T::Grid* g = toOxvdb<T>(v);
    if (!g) return;
    const double tol = 1e-6 * std::max(1.0, scaleOf(v));
    compareSampler<T, openvdb::tools::PointSampler>(what + " point", g, v, OXVDB_SAMPLER_POINT,
                                                    pts, tol);
    compareSampler<T, openvdb::tools::BoxSampler>(what + " box", g, v, OXVDB_SAMPLER_BOX, pts,
                                                  tol);
    compareSampler<T, openvdb::tools::QuadraticSampler>(what + " quadratic", g, v,
                                                        OXVDB_SAMPLER_QUADRATIC, pts, tol);
    T::grid_free(g);
}

} // namespace

TOOLS_TEST("sampler/spheres")
{
    uint64_t seed = 1;
    for (const SphereCase& s : kSpheres) compareSamplers<TF32>("sphere " + label(s), *sphere(s), seed++);
    auto g = sphere(kSpheres[2]);
    g->setTransform(scaleTranslate(openvdb::Vec3d(0.5, 0.7, 0.35), openvdb::Vec3d(-3, 2, 1)));
    compareSamplers<TF32>("sphere under a scale map", *g, seed++);
}

TOOLS_TEST("sampler/double_and_vec3")
{
    auto f = sphere(kSpheres[1]);
    openvdb::DoubleGrid d(double(f->background()));
    d.setTransform(f->transform().copy());
    for (auto it = f->cbeginValueAll(); it; ++it) {
        if (it.isVoxelValue())
            d.tree().setValueOnly(it.getCoord(), 1.0 / 3.0 + double(*it));
        else
            d.tree().addTile(it.getLevel(), it.getCoord(), double(*it), it.isValueOn());
        if (it.isVoxelValue() && it.isValueOn()) d.tree().setValueOn(it.getCoord());
    }
    compareSamplers<TF64>("double sphere", d, 11);
    compareSamplers<TVec3>("analytic vec3 field", *analyticField(), 12);
    compareSamplers<TVec3>("gradient of a sphere", *openvdb::tools::gradient(*sphere(kSpheres[0])),
                           13);
}

TOOLS_TEST("operators/status")
{
    oxvdb_grid_vec3f* out = nullptr;
    check(oxvdb_grid_f32_gradient(nullptr, &out) == OXVDB_STATUS_NULL_POINTER && !out,
          "gradient(NULL)");
    TF32::Grid* g = nullptr;
    okStatus(TF32::grid_new(1.f, &g), "grid_new");
    check(oxvdb_grid_f32_gradient(g, nullptr) == OXVDB_STATUS_NULL_POINTER, "gradient out NULL");
    check(oxvdb_grid_vec3f_curl(reinterpret_cast<const oxvdb_grid_vec3f*>(g), &out) ==
              OXVDB_STATUS_WRONG_HANDLE_TYPE,
          "curl of a float grid");
    float v = 0.f;
    check(oxvdb_grid_f32_sample(g, 3, OXVDB_SPACE_INDEX, oxvdb_vec3d{0, 0, 0}, &v) ==
              OXVDB_STATUS_INVALID_ENUM,
          "sampler 3");
    check(oxvdb_grid_f32_sample(g, OXVDB_SAMPLER_BOX, 2, oxvdb_vec3d{0, 0, 0}, &v) ==
              OXVDB_STATUS_INVALID_ENUM,
          "space 2");
    check(oxvdb_grid_f32_sample_batch(g, OXVDB_SAMPLER_BOX, OXVDB_SPACE_INDEX, nullptr, 4, &v) ==
              OXVDB_STATUS_NULL_POINTER,
          "batch points NULL");
    check(oxvdb_grid_f32_sample_batch(g, OXVDB_SAMPLER_BOX, OXVDB_SPACE_INDEX, nullptr, 0,
                                      nullptr) == OXVDB_STATUS_OK,
          "empty batch");
    // An empty grid: every operator gives an empty grid with background 0.
    TF32::Grid* lap = nullptr;
    if (okStatus(oxvdb_grid_f32_laplacian(g, &lap), "laplacian of empty")) {
        float bg = 1.f;
        uint64_t n = 1;
        okStatus(TF32::background(lap, &bg), "background");
        okStatus(TF32::active_voxel_count(lap, &n), "count");
        check(bg == 0.f && n == 0, "empty laplacian");
    }
    TF32::grid_free(lap);
    TF32::grid_free(g);
}
