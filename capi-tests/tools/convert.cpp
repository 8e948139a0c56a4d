// Conversions (issue 17, item 6): oxvdb_grid_<T>_sdf_to_fog_volume and
// _sdf_interior_mask against OpenVDB's tools::sdfToFogVolume and tools::sdfInteriorMask
// (the copies instantiated in libopenvdb.so). Inputs are OpenVDB level sets copied into
// oxvdb exactly: a sphere off the grid's axes, a CSG union of two spheres, a noisy
// sphere (a deterministic perturbation of every active value), and a large sphere with
// interior tiles at the lower and upper levels plus a negative root tile (the tile
// passes of both tools, and their quirks: a lower node of tiles alone becomes one upper
// tile; the fog keeps root tiles, the mask drops them). Both sides compute the same
// expressions in the value type, so results must be identical (tolerance 0).
#include "bridge.h"

#include <openvdb/tools/Clip.h>
#include <openvdb/tools/Composite.h>
#include <openvdb/tools/Dense.h>
#include <openvdb/tools/GridTransformer.h>
#include <openvdb/tools/LevelSetSphere.h>
#include <openvdb/tools/LevelSetUtil.h>

#include <cfloat>
#include <cstring>
#include <cmath>
#include <limits>

#include <tbb/global_control.h>

using namespace tools;

namespace {

template <class T>
struct Conv;
#define CONV_API(TT, S)                                                       \
    template <>                                                               \
    struct Conv<TT> {                                                         \
        static constexpr auto to_fog = &oxvdb_grid_##S##_sdf_to_fog_volume;   \
        static constexpr auto interior = &oxvdb_grid_##S##_sdf_interior_mask; \
        static constexpr auto set_string = &oxvdb_grid_##S##_meta_set_string; \
        static constexpr auto get_string = &oxvdb_grid_##S##_meta_get_string; \
        static constexpr auto to_dense = &oxvdb_grid_##S##_copy_to_dense;     \
        static constexpr auto from_dense = &oxvdb_grid_##S##_copy_from_dense; \
        static constexpr auto clip_box = &oxvdb_grid_##S##_clip_box;          \
        static constexpr auto clip_mask = &oxvdb_grid_##S##_clip_mask;        \
        static constexpr auto resample = &oxvdb_grid_##S##_resample;          \
        static constexpr auto resample_to_match = &oxvdb_grid_##S##_resample_to_match; \
    };
CONV_API(TF32, f32)
CONV_API(TF64, f64)
#undef CONV_API

template <class G>
typename G::Ptr sphere(double r, openvdb::Vec3f c, float vs)
{
    return openvdb::tools::createLevelSetSphere<G>(float(r), c, vs, 3.f);
}

// The inputs, by name (small grids: the large sphere has about 1M active voxels).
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
        auto g = sphere<G>(131.0, {0.4f, -0.3f, 0.2f}, 1.f);
        // A negative root tile far away (a solid block outside the sphere's band).
        g->tree().addTile(3, openvdb::Coord(8192, 0, 0), -g->background(), false);
        out.push_back({"large", g});
    }
    for (auto& [what, g] : out) g->setGridClass(openvdb::GRID_LEVEL_SET);
    return out;
}

// A level-set copy of `v` in oxvdb (class "level set", as OpenVDB's).
template <class T>
typename T::Grid* copyOf(const typename T::VGrid& v)
{
    typename T::Grid* g = toOxvdb<T>(v);
    if (g) okStatus(Conv<T>::set_string(g, "class", "level set"), "class");
    return g;
}

template <class T>
void fogAll()
{
    using V = typename T::VGrid::ValueType;
    const V kMax = std::numeric_limits<V>::max();
    for (const auto& [what, g] : inputs<typename T::VGrid>()) {
        for (V cutoff : {kMax, V(0.7)}) {
            const std::string name =
                fmt("convert %s fog cutoff=%g %s", what.c_str(), double(cutoff), T::name);
            typename T::Grid* o = copyOf<T>(*g);
            if (!o) continue;
            auto v = g->deepCopy();
            openvdb::tools::sdfToFogVolume(*v, cutoff);
            // The tool did something: active interior values in (0, 1], and for the
            // large sphere active tiles inside.
            size_t tiles = 0, voxels = 0;
            for (auto it = v->cbeginValueOn(); it; ++it) (it.isVoxelValue() ? voxels : tiles)++;
            check(voxels > 0 && (what != "large" || tiles > 0), name + ": OpenVDB made a fog");
            if (okStatus(Conv<T>::to_fog(o, cutoff), name)) {
                compareGrids<T>(name, o, *v, 0.0);
                char buf[32];
                size_t len = 0;
                okStatus(Conv<T>::get_string(o, "class", buf, sizeof buf, &len), name + " class");
                check(std::string(buf) == "fog volume", name + ": class fog volume");
            }
            T::grid_free(o);
        }
    }
}

TOOLS_TEST("convert/fog f32") { fogAll<TF32>(); }
TOOLS_TEST("convert/fog f64") { fogAll<TF64>(); }

template <class T>
void interiorAll()
{
    using V = typename T::VGrid::ValueType;
    for (const auto& [what, g] : inputs<typename T::VGrid>()) {
        for (V iso : {V(0), V(-0.3), V(1e9)}) {
            const std::string name =
                fmt("convert %s interior iso=%g %s", what.c_str(), double(iso), T::name);
            typename T::Grid* o = copyOf<T>(*g);
            if (!o) continue;
            auto v = openvdb::tools::sdfInteriorMask(*g, iso);
            check(v->activeVoxelCount() > 0, name + ": OpenVDB made a mask");
            oxvdb_grid_bool* m = nullptr;
            if (okStatus(Conv<T>::interior(o, iso, &m), name)) compareGrids<TBool>(name, m, *v, 0.0);
            oxvdb_grid_bool_free(m);
            T::grid_free(o);
        }
    }
}

TOOLS_TEST("convert/interior f32") { interiorAll<TF32>(); }
TOOLS_TEST("convert/interior f64") { interiorAll<TF64>(); }

oxvdb_bbox obox(const openvdb::CoordBBox& b)
{
    return oxvdb_bbox{oc(b.min()), oc(b.max())};
}

// The boxes copied: one across the band and the interior of each input (unaligned to
// leaves), one far outside (background only), and one across a root boundary.
std::vector<openvdb::CoordBBox> boxes(const openvdb::CoordBBox& active)
{
    using openvdb::Coord;
    std::vector<openvdb::CoordBBox> out;
    out.push_back(openvdb::CoordBBox(active.min().offsetBy(3, -2, 5), active.max().offsetBy(-1, 4, -6)));
    out.push_back(openvdb::CoordBBox(Coord(-7, 1, -30), Coord(11, 29, 2)));
    out.push_back(openvdb::CoordBBox(Coord(4090, -13, 5), Coord(4101, 3, 17)));
    return out;
}

// copyToDense in both layouts: the same array, bit for bit.
template <class T>
void toDenseAll()
{
    using V = typename T::VGrid::ValueType;
    for (const auto& [what, g] : inputs<typename T::VGrid>()) {
        if (what == "large") continue;
        typename T::Grid* o = copyOf<T>(*g);
        if (!o) continue;
        for (const auto& b : boxes(g->evalActiveVoxelBoundingBox())) {
            const size_t n = b.volume();
            for (int layout : {0, 1}) {
                const std::string name = fmt("convert %s to_dense box=%s layout=%d %s", what.c_str(),
                                             fmt("%d,%d,%d..%d,%d,%d", b.min().x(), b.min().y(), b.min().z(),
                                                 b.max().x(), b.max().y(), b.max().z()).c_str(),
                                             layout, T::name);
                std::vector<V> ov(n, V(0)), ox(n + 1, V(7));
                if (layout == 0) {
                    openvdb::tools::Dense<V, openvdb::tools::LayoutZYX> d(b, ov.data());
                    openvdb::tools::copyToDense(*g, d);
                } else {
                    openvdb::tools::Dense<V, openvdb::tools::LayoutXYZ> d(b, ov.data());
                    openvdb::tools::copyToDense(*g, d);
                }
                if (!okStatus(Conv<T>::to_dense(o, obox(b), uint32_t(layout), ox.data(), n + 1), name)) continue;
                size_t diff = 0;
                for (size_t i = 0; i < n; ++i) diff += std::memcmp(&ov[i], &ox[i], sizeof(V)) != 0;
                check(diff == 0, name + fmt(": %zu values differ", diff));
                check(ox[n] == V(7), name + ": nothing written past the box");
            }
        }
        T::grid_free(o);
    }
}

TOOLS_TEST("convert/to_dense f32") { toDenseAll<TF32>(); }
TOOLS_TEST("convert/to_dense f64") { toDenseAll<TF64>(); }

// copyFromDense of each input's values (plus a little noise, so that some values fall
// within the tolerance of the background and some do not) into an empty grid and into
// another level set (leaves and tiles merged), both layouts, tolerances 0 and 0.3.
template <class T>
void fromDenseAll()
{
    using V = typename T::VGrid::ValueType;
    const auto ins = inputs<typename T::VGrid>();
    for (const auto& [what, g] : ins) {
        if (what == "large") continue;
        const auto& other = ins[1].second; // the CSG union
        for (const auto& b : boxes(g->evalActiveVoxelBoundingBox())) {
            const size_t n = b.volume();
            std::vector<V> data(n);
            {
                openvdb::tools::Dense<V, openvdb::tools::LayoutZYX> d(b, data.data());
                openvdb::tools::copyToDense(*g, d);
            }
            for (size_t i = 0; i < n; ++i) data[i] = V(data[i] + V(0.2 * std::sin(0.37 * double(i))));
            for (int layout : {0, 1})
                for (V tol : {V(0), V(0.3)})
                    for (bool empty : {true, false}) {
                        const std::string name =
                            fmt("convert %s from_dense box=%d,%d,%d layout=%d tol=%g into=%s %s", what.c_str(),
                                b.min().x(), b.min().y(), b.min().z(), layout, double(tol),
                                empty ? "empty" : "csg", T::name);
                        auto v = empty ? T::VGrid::create(g->background()) : other->deepCopy();
                        typename T::Grid* o = toOxvdb<T>(*v);
                        if (!o) continue;
                        if (layout == 0) {
                            openvdb::tools::Dense<V, openvdb::tools::LayoutZYX> d(b, data.data());
                            openvdb::tools::copyFromDense(d, *v, tol);
                        } else {
                            openvdb::tools::Dense<V, openvdb::tools::LayoutXYZ> d(b, data.data());
                            openvdb::tools::copyFromDense(d, *v, tol);
                        }
                        // (The background box's noise is within the tolerance 0.3: nothing to copy.)
                        if (tol == V(0) || !empty)
                            check(v->activeVoxelCount() > 0, name + ": OpenVDB copied something");
                        if (okStatus(Conv<T>::from_dense(o, obox(b), uint32_t(layout), data.data(), n, tol), name))
                            compareGrids<T>(name, o, *v, 0.0);
                        T::grid_free(o);
                    }
        }
    }
}

TOOLS_TEST("convert/from_dense f32") { fromDenseAll<TF32>(); }
TOOLS_TEST("convert/from_dense f64") { fromDenseAll<TF64>(); }

// A planted difference is seen: the comparison of a dense copy can fail.
TOOLS_TEST("convert/dense errors")
{
    auto g = sphere<openvdb::FloatGrid>(5.0, {0.f, 0.f, 0.f}, 0.5f);
    oxvdb_grid_f32* o = toOxvdb<TF32>(*g);
    if (!o) return;
    const oxvdb_bbox b{{-4, -4, -4}, {3, 3, 3}};
    std::vector<float> buf(512);
    check(oxvdb_grid_f32_copy_to_dense(o, b, 0, buf.data(), 511) == OXVDB_STATUS_BUFFER_TOO_SMALL,
          "convert: a box larger than the buffer is refused");
    check(std::string(oxvdb_last_error_message()).find("512") != std::string::npos,
          "convert: the message says the box's size");
    const oxvdb_bbox empty{{0, 0, 0}, {-1, 0, 0}};
    check(oxvdb_grid_f32_copy_to_dense(o, empty, 0, buf.data(), 512) == OXVDB_STATUS_BAD_BBOX,
          "convert: an empty box is refused");
    check(oxvdb_grid_f32_copy_to_dense(o, b, 2, buf.data(), 512) == OXVDB_STATUS_INVALID_ENUM,
          "convert: an unknown layout is refused");
    check(oxvdb_grid_f32_copy_from_dense(o, b, 0, buf.data(), 511, 0.f) == OXVDB_STATUS_BUFFER_TOO_SMALL,
          "convert: from_dense: a box larger than the buffer is refused");
    check(oxvdb_grid_f32_copy_from_dense(o, b, 0, buf.data(), 512, -1.f) == OXVDB_STATUS_INVALID_ARGUMENT,
          "convert: a negative tolerance is refused");
    compareGrids<TF32>("convert: dense refusals change nothing", o, *g, 0.0);
    // Planted: one value changed in oxvdb's copy makes the comparison fail.
    okStatus(oxvdb_grid_f32_copy_to_dense(o, b, 0, buf.data(), 512), "to_dense");
    buf[77] += 1.f;
    okStatus(oxvdb_grid_f32_copy_from_dense(o, b, 0, buf.data(), 512, 0.f), "from_dense");
    auto v = g->deepCopy();
    std::vector<float> ov(512);
    {
        openvdb::tools::Dense<float> d(openvdb::CoordBBox({-4, -4, -4}, {3, 3, 3}), ov.data());
        openvdb::tools::copyToDense(*v, d);
        openvdb::tools::copyFromDense(d, *v, 0.f);
    }
    const long pass = g_pass, fail = g_fail;
    g_quiet = true;
    const bool same = compareGrids<TF32>("planted", o, *v, 0.0);
    g_quiet = false;
    g_pass = pass, g_fail = fail;
    check(!same, "convert: a planted difference is caught");
    oxvdb_grid_f32_free(o);
}

// clip by a world box and by a mask, keeping the interior or the exterior, of the level
// sets and of a fog volume (no level-set interior; active tiles, which come out
// inactive on both sides).
template <class T>
void clipAll()
{
    using VGrid = typename T::VGrid;
    auto ins = inputs<VGrid>();
    {
        auto fog = ins[0].second->deepCopy();
        openvdb::tools::sdfToFogVolume(*fog);
        ins.push_back({"fog", fog});
    }
    const openvdb::BBoxd wbox(openvdb::Vec3d(-1.3, -20.0, -2.2), openvdb::Vec3d(20.0, 3.7, 20.0));
    for (const auto& [what, g] : ins) {
        if (what == "large") continue;
        const bool ls = g->getGridClass() == openvdb::GRID_LEVEL_SET;
        typename T::Grid* o = ls ? copyOf<T>(*g) : toOxvdb<T>(*g);
        if (!o) continue;
        if (!ls) okStatus(Conv<T>::set_string(o, "class", "fog volume"), "class");
        // A mask: the active voxels with y > 1 of the grid's topology, dilated a little,
        // and one lower-node tile.
        openvdb::MaskGrid mask(false);
        mask.setTransform(g->transform().copy());
        for (auto it = g->cbeginValueOn(); it; ++it)
            if (it.getCoord().y() > 1) mask.tree().setValueOn(it.getCoord().offsetBy(1, 0, 0));
        mask.tree().addTile(1, openvdb::Coord(-16, -16, -8), true, true);
        oxvdb_grid_mask* m = toOxvdb<TMask>(mask);
        for (bool keep : {true, false}) {
            const std::string name = fmt("convert %s clip box keep=%d %s", what.c_str(), int(keep), T::name);
            auto v = openvdb::tools::clip(*g, wbox, keep);
            check(v->activeVoxelCount() > 0 && v->activeVoxelCount() < g->activeVoxelCount(),
                  name + ": OpenVDB clipped something");
            typename T::Grid* c = nullptr;
            const oxvdb_vec3d lo{wbox.min().x(), wbox.min().y(), wbox.min().z()};
            const oxvdb_vec3d hi{wbox.max().x(), wbox.max().y(), wbox.max().z()};
            if (okStatus(Conv<T>::clip_box(o, lo, hi, keep, &c), name)) compareGrids<T>(name, c, *v, 0.0);
            T::grid_free(c);

            const std::string mname = fmt("convert %s clip mask keep=%d %s", what.c_str(), int(keep), T::name);
            auto mv = openvdb::tools::clip(*g, mask, keep);
            check(mv->activeVoxelCount() > 0 && mv->activeVoxelCount() < g->activeVoxelCount(),
                  mname + ": OpenVDB clipped something");
            c = nullptr;
            if (okStatus(Conv<T>::clip_mask(o, m, keep, &c), mname)) compareGrids<T>(mname, c, *mv, 0.0);
            T::grid_free(c);
        }
        oxvdb_grid_mask_free(m);
        T::grid_free(o);
    }
}

TOOLS_TEST("convert/clip f32") { clipAll<TF32>(); }
TOOLS_TEST("convert/clip f64") { clipAll<TF64>(); }

// The output transforms: half and double the voxel size (0.5), a translated one, a
// quarter of the resolution (OpenVDB's mipmapping: two halvings, then the remainder),
// all dyadic so that OpenVDB's running sums of positions are exact.
std::vector<std::pair<std::string, openvdb::math::Mat4d>> targets()
{
    using openvdb::math::Mat4d;
    auto scaleT = [](double s, openvdb::Vec3d t) {
        Mat4d m = Mat4d::identity();
        m.preScale(openvdb::Vec3d(s));
        m.postTranslate(t);
        return m;
    };
    return {{"half", scaleT(0.25, {0, 0, 0})},
            {"double", scaleT(1.0, {0, 0, 0})},
            {"shifted", scaleT(0.25, {0.125, -0.375, 0.5})},
            {"quarter", scaleT(2.0, {0.5, 0, -1})}};
}

oxvdb_mat34 m34(const openvdb::math::Mat4d& m)
{
    // OpenVDB's matrices act on row vectors: world = index * m.
    oxvdb_mat34 o{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 4; ++j) o.m[i][j] = j < 3 ? m(j, i) : m(3, i);
    return o;
}

template <class S, class G>
typename G::Ptr ovResample(const G& in, const openvdb::math::Mat4d& m, bool rebuild)
{
    auto out = G::create(in.background());
    out->setTransform(openvdb::math::Transform::createLinearTransform(m));
    if (rebuild) {
        openvdb::tools::resampleToMatch<S>(in, *out);
    } else {
        openvdb::util::NullInterrupter interrupt;
        openvdb::tools::doResampleToMatch<S>(in, *out, interrupt);
    }
    return out;
}

// doResampleToMatch, exactly (OpenVDB run on one thread: its threaded merge can leave
// other inactive values), of each level set, of the same grid with no class (the generic
// path) and of a fog volume (active tiles), with each sampler, to each target.
template <class T>
void resampleAll()
{
    using VGrid = typename T::VGrid;
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    auto ins = inputs<VGrid>();
    ins.erase(ins.begin() + 3); // the large sphere
    {
        auto plain = ins[2].second->deepCopy();
        plain->setGridClass(openvdb::GRID_UNKNOWN);
        ins.push_back({"noisy-unclassed", plain});
        auto fog = ins[0].second->deepCopy();
        openvdb::tools::sdfToFogVolume(*fog);
        ins.push_back({"fog", fog});
    }
    const char* samplers[] = {"point", "box", "quadratic"};
    for (const auto& [what, g] : ins) {
        const bool ls = g->getGridClass() == openvdb::GRID_LEVEL_SET;
        typename T::Grid* o = ls ? copyOf<T>(*g) : toOxvdb<T>(*g);
        if (!o) continue;
        if (what == "fog") okStatus(Conv<T>::set_string(o, "class", "fog volume"), "class");
        for (const auto& [tname, m] : targets()) {
            for (int s = 0; s < 3; ++s) {
                const std::string name = fmt("convert %s resample %s %s %s", what.c_str(), tname.c_str(),
                                             samplers[s], T::name);
                typename VGrid::Ptr v = s == 0   ? ovResample<openvdb::tools::PointSampler>(*g, m, false)
                                        : s == 1 ? ovResample<openvdb::tools::BoxSampler>(*g, m, false)
                                                 : ovResample<openvdb::tools::QuadraticSampler>(*g, m, false);
                check(v->activeVoxelCount() > 0, name + ": OpenVDB resampled something");
                const oxvdb_mat34 mm = m34(m);
                typename T::Grid* r = nullptr;
                if (okStatus(Conv<T>::resample(o, &mm, uint32_t(s), &r), name)) compareGrids<T>(name, r, *v, 0.0);
                T::grid_free(r);
            }
        }
        T::grid_free(o);
    }
}

TOOLS_TEST("convert/resample f32") { resampleAll<TF32>(); }
TOOLS_TEST("convert/resample f64") { resampleAll<TF64>(); }

// resampleToMatch of level sets: both rebuild them through a mesh (levelSetRebuild:
// volumeToMesh, then meshToVolume on the new voxels without renormalization). Compared
// as whole grids: values, states, tiles and background, to `kRebuildTol` of the new
// voxel size. The rebuild really moved the band: the sphere's active voxel count changes.
constexpr double kRebuildTol = 0.0;
template <class T>
void rebuildAll()
{
    using VGrid = typename T::VGrid;
    auto ins = inputs<VGrid>();
    ins.erase(ins.begin() + 3);
    for (const auto& [what, g] : ins) {
        typename T::Grid* o = copyOf<T>(*g);
        if (!o) continue;
        for (const auto& [tname, m] : targets()) {
            if (tname == "quarter") continue; // a band of 3/4 voxel: not a level set any more
            const std::string name = fmt("convert %s resample_to_match %s %s", what.c_str(), tname.c_str(), T::name);
            auto v = ovResample<openvdb::tools::BoxSampler>(*g, m, true);
            check(v->activeVoxelCount() != g->activeVoxelCount(), name + ": OpenVDB rebuilt the band");
            const oxvdb_mat34 mm = m34(m);
            typename T::Grid* r = nullptr;
            if (!okStatus(Conv<T>::resample_to_match(o, &mm, OXVDB_SAMPLER_BOX, &r), name)) continue;
            compareGrids<T>(name, r, *v, kRebuildTol * v->voxelSize()[0]);
            T::grid_free(r);
        }
        T::grid_free(o);
    }
}

TOOLS_TEST("convert/resample_to_match f32") { rebuildAll<TF32>(); }
TOOLS_TEST("convert/resample_to_match f64") { rebuildAll<TF64>(); }

// Refusals: fog of a grid that is not a level set, NaN parameters; nothing changes.
TOOLS_TEST("convert/fog errors")
{
    auto g = sphere<openvdb::FloatGrid>(5.0, {0.f, 0.f, 0.f}, 0.5f);
    oxvdb_grid_f32* o = toOxvdb<TF32>(*g);
    if (!o) return;
    check(oxvdb_grid_f32_sdf_to_fog_volume(o, FLT_MAX) == OXVDB_STATUS_INVALID_ARGUMENT,
          "convert: fog of a grid without class is refused");
    okStatus(oxvdb_grid_f32_meta_set_string(o, "class", "level set"), "class");
    check(oxvdb_grid_f32_sdf_to_fog_volume(o, NAN) == OXVDB_STATUS_INVALID_ARGUMENT,
          "convert: a NaN cutoff is refused");
    oxvdb_grid_bool* m = nullptr;
    check(oxvdb_grid_f32_sdf_interior_mask(o, NAN, &m) == OXVDB_STATUS_INVALID_ARGUMENT && !m,
          "convert: a NaN isovalue is refused");
    oxvdb_grid_f32* c = nullptr;
    check(oxvdb_grid_f32_clip_box(o, oxvdb_vec3d{1, 0, 0}, oxvdb_vec3d{0, 1, 1}, true, &c) ==
                  OXVDB_STATUS_INVALID_ARGUMENT && !c,
          "convert: an inverted clip box is refused");
    oxvdb_grid_mask* other = nullptr;
    okStatus(oxvdb_grid_mask_new(false, &other), "mask");
    check(oxvdb_grid_f32_clip_mask(o, other, true, &c) == OXVDB_STATUS_INVALID_ARGUMENT && !c,
          "convert: a mask with another transform is refused");
    oxvdb_grid_mask_free(other);
    const oxvdb_mat34 singular{};
    check(oxvdb_grid_f32_resample(o, &singular, OXVDB_SAMPLER_BOX, &c) == OXVDB_STATUS_SINGULAR_TRANSFORM && !c,
          "convert: a singular output transform is refused");
    const oxvdb_mat34 id{{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}}};
    check(oxvdb_grid_f32_resample_to_match(o, &id, 3, &c) == OXVDB_STATUS_INVALID_ENUM && !c,
          "convert: an unknown sampler is refused");
    compareGrids<TF32>("convert: refusals change nothing", o, *g, 0.0);
    oxvdb_grid_f32_free(o);
}

} // namespace
