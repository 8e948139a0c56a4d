// Mesh to volume (issue 15): oxvdb_mesh_to_level_set_* against OpenVDB's meshToVolume on
// meshes generated here (a lat-long sphere of quads at two voxel sizes, a torus, a cube,
// a non-convex L prism, a plate two voxels thick), the same float arrays on both sides.
// Reported per case: the fraction of the active voxels the two grids share, the largest
// and mean value difference (voxels) on the shared ones, and sign agreement over every
// voxel active on either side. Then unsigned fields, the closest-primitive grid, a full
// interior, and OpenVDB's flags. oxvdb reproduces OpenVDB bit for bit on all of them,
// which is what is required (at 1 vs 2 threads: see the engine's unit tests).
#include "bridge.h"

#include <openvdb/tools/MeshToVolume.h>

#include <cmath>

using namespace tools;

namespace {

struct Mesh {
    std::vector<openvdb::Vec3s> points;
    std::vector<openvdb::Vec3I> tris;
    std::vector<openvdb::Vec4I> quads;
};

// A latitude-longitude sphere: quads, triangle fans at the poles.
Mesh sphere(float r, int rings, int segments, openvdb::Vec3s c = {0.f, 0.f, 0.f})
{
    Mesh m;
    const float pi = 3.14159265358979f;
    m.points.push_back(c + openvdb::Vec3s(0.f, 0.f, r));
    for (int i = 1; i < rings; ++i) {
        const float t = pi * float(i) / float(rings);
        for (int s = 0; s < segments; ++s) {
            const float p = 2.f * pi * float(s) / float(segments);
            m.points.push_back(c + r * openvdb::Vec3s(std::sin(t) * std::cos(p),
                                                      std::sin(t) * std::sin(p), std::cos(t)));
        }
    }
    m.points.push_back(c + openvdb::Vec3s(0.f, 0.f, -r));
    const uint32_t south = uint32_t(m.points.size() - 1);
    auto at = [&](int i, int s) { return uint32_t(1 + (i - 1) * segments + s % segments); };
    for (int s = 0; s < segments; ++s) {
        m.tris.push_back({0, at(1, s), at(1, s + 1)});
        m.tris.push_back({south, at(rings - 1, s + 1), at(rings - 1, s)});
        for (int i = 1; i < rings - 1; ++i)
            m.quads.push_back({at(i, s), at(i + 1, s), at(i + 1, s + 1), at(i, s + 1)});
    }
    return m;
}

// A torus of radii R (tube centre) and r (tube), n x k quads.
Mesh torus(float R, float r, int n, int k)
{
    Mesh m;
    const float pi = 3.14159265358979f;
    for (int i = 0; i < n; ++i) {
        const float u = 2.f * pi * float(i) / float(n);
        for (int j = 0; j < k; ++j) {
            const float v = 2.f * pi * float(j) / float(k);
            m.points.push_back({(R + r * std::cos(v)) * std::cos(u),
                                (R + r * std::cos(v)) * std::sin(u), r * std::sin(v)});
        }
    }
    auto at = [&](int i, int j) { return uint32_t((i % n) * k + j % k); };
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < k; ++j)
            m.quads.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
    return m;
}

// An axis-aligned box of 6 quads.
Mesh box(openvdb::Vec3s lo, openvdb::Vec3s hi)
{
    Mesh m;
    for (int i = 0; i < 8; ++i)
        m.points.push_back({i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(),
                            i & 4 ? hi.z() : lo.z()});
    m.quads = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    return m;
}

// An L-shaped prism (non-convex): the L outline extruded along z, its caps as triangles.
Mesh lPrism()
{
    Mesh m;
    const float xy[6][2] = {{0, 0}, {2, 0}, {2, 0.8f}, {0.8f, 0.8f}, {0.8f, 2}, {0, 2}};
    for (float z : {0.f, 0.7f})
        for (auto& p : xy) m.points.push_back({p[0] - 1.f, p[1] - 1.f, z - 0.35f});
    for (uint32_t i = 0; i < 6; ++i) m.quads.push_back({i, (i + 1) % 6, 6 + (i + 1) % 6, 6 + i});
    const uint32_t cap[4][3] = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 5}};
    for (auto& t : cap) {
        m.tris.push_back({t[0], t[2], t[1]});
        m.tris.push_back({6 + t[0], 6 + t[1], 6 + t[2]});
    }
    return m;
}

struct Result {
    openvdb::FloatGrid::Ptr vdb;
    openvdb::Int32Grid::Ptr vdbIndex;
};

// OpenVDB's conversion, as doMeshConversion calls it (points to index space in single
// precision, triangles and quads packed), with flags and the index grid.
template <class V>
typename V::Ptr vdbConvert(const Mesh& m, double dx, float ex, float in, int flags,
                           openvdb::Int32Grid* index = nullptr)
{
    auto xform = openvdb::math::Transform::createLinearTransform(dx);
    std::vector<openvdb::Vec3s> pts(m.points.size());
    for (size_t i = 0; i < pts.size(); ++i)
        pts[i] = openvdb::Vec3s(xform->worldToIndex(openvdb::Vec3d(m.points[i])));
    std::vector<openvdb::Vec4I> prims;
    for (auto& t : m.tris) prims.push_back({t[0], t[1], t[2], openvdb::util::INVALID_IDX});
    for (auto& q : m.quads) prims.push_back(q);
    openvdb::tools::QuadAndTriangleDataAdapter<openvdb::Vec3s, openvdb::Vec4I> adapter(
        pts.data(), pts.size(), prims.data(), prims.size());
    using IndexGrid = typename V::template ValueConverter<openvdb::Int32>::Type;
    return openvdb::tools::meshToVolume<V>(adapter, *xform, ex, in, flags,
                                           reinterpret_cast<IndexGrid*>(index));
}

template <class T> struct MV;
template <> struct MV<TF32> {
    static constexpr auto convert = &oxvdb_mesh_to_level_set_f32;
    static constexpr auto convert_index = &oxvdb_mesh_to_level_set_index_f32;
};
template <> struct MV<TF64> {
    static constexpr auto convert = &oxvdb_mesh_to_level_set_f64;
    static constexpr auto convert_index = &oxvdb_mesh_to_level_set_index_f64;
};

oxvdb_mesh_to_volume_options optionsOf(float ex, float in, int flags)
{
    oxvdb_mesh_to_volume_options o;
    okStatus(oxvdb_mesh_to_volume_options_default(&o), "options_default");
    o.exterior_width = ex;
    o.interior_width = in;
    o.unsigned_distance = (flags & openvdb::tools::UNSIGNED_DISTANCE_FIELD) != 0;
    o.remove_intersecting_voxels =
        (flags & openvdb::tools::DISABLE_INTERSECTING_VOXEL_REMOVAL) == 0;
    o.renormalize = (flags & openvdb::tools::DISABLE_RENORMALIZATION) == 0;
    o.trim_band = (flags & openvdb::tools::DISABLE_NARROW_BAND_TRIMMING) == 0;
    return o;
}

// The figures of one comparison.
struct Figures {
    uint64_t ox = 0, vdb = 0, common = 0, signDiffer = 0, over = 0, bitsDiffer = 0;
    double maxDiff = 0, sumDiff = 0;
};

// Compares oxvdb's `g` with OpenVDB's `v` voxel by voxel (values in voxels of `dx`).
template <class T>
Figures measure(typename T::Grid* g, const typename T::VGrid& v, double dx, double tol)
{
    Figures f;
    okStatus(T::active_voxel_count(g, &f.ox), "active_voxel_count");
    f.vdb = v.activeVoxelCount();
    typename T::Acc* acc = nullptr;
    if (!okStatus(T::acc_new(g, &acc), "accessor")) return f;
    auto vacc = v.getConstAccessor();
    for (auto it = v.cbeginValueOn(); it; ++it) {
        typename T::CV o{};
        bool on = false;
        okStatus(T::acc_probe(acc, oc(it.getCoord()), &o, &on), "probe");
        const double w = double(*it);
        if ((o < 0) != (w < 0)) ++f.signDiffer;
        if (!on) continue;
        ++f.common;
        const double d = std::fabs(double(o) - w) / dx;
        f.maxDiff = std::max(f.maxDiff, d);
        f.sumDiff += d;
        if (d > tol) ++f.over;
        if (typename T::CV(w) != o) ++f.bitsDiffer;
    }
    // Voxels active in oxvdb only: their sign against OpenVDB's value there.
    typename T::Cursor* cur = nullptr;
    if (okStatus(T::cur_new(g, &cur), "leaf_cursor")) {
        typename T::Leaf leaf;
        bool found = true;
        while (okStatus(T::cur_next(cur, &leaf, &found), "leaf_cursor_next") && found) {
            for (int i = 0; i < 512; ++i) {
                if (!((leaf.value_mask[i >> 6] >> (i & 63)) & 1)) continue;
                const openvdb::Coord c(leaf.origin.x + (i >> 6), leaf.origin.y + ((i >> 3) & 7),
                                       leaf.origin.z + (i & 7));
                if (vacc.isValueOn(c)) continue;
                if ((leaf.values[i] < 0) != (vacc.getValue(c) < 0)) ++f.signDiffer;
            }
        }
        T::cur_free(cur);
    }
    T::acc_free(acc);
    return f;
}

// One mesh converted by both: reports the figures and requires what oxvdb reaches:
// OpenVDB's grid exactly (every active voxel shared, every value's bits, signs
// everywhere, and compareGrids' topology, inactive values and tiles). Returns the oxvdb
// grid (caller frees).
template <class T>
typename T::Grid* meshCase(const std::string& name, const Mesh& m, double dx, float ex, float in,
                           int flags, openvdb::Int32Grid* vdbIndex = nullptr,
                           oxvdb_grid_i32** index = nullptr)
{
    const std::string what = fmt("mesh %s %s dx=%g ex=%g in=%g flags=%d (%zu tris, %zu quads)",
                                 name.c_str(), T::name, dx, ex, in, flags, m.tris.size(),
                                 m.quads.size());
    auto vdb = vdbConvert<typename T::VGrid>(m, dx, ex, in, flags, vdbIndex);
    const oxvdb_mesh_to_volume_options o = optionsOf(ex, in, flags);
    typename T::Grid* g = nullptr;
    const auto* pts = reinterpret_cast<const float(*)[3]>(m.points.data());
    const auto* tris = reinterpret_cast<const uint32_t(*)[3]>(m.tris.data());
    const auto* quads = reinterpret_cast<const uint32_t(*)[4]>(m.quads.data());
    const oxvdb_status s =
        index ? MV<T>::convert_index(pts, m.points.size(), tris, m.tris.size(), quads,
                                     m.quads.size(), dx, &o, &g, index)
              : MV<T>::convert(pts, m.points.size(), tris, m.tris.size(), quads, m.quads.size(),
                               dx, &o, &g);
    if (!okStatus(s, what)) return nullptr;
    const double tol = 1e-6;
    const Figures f = measure<T>(g, *vdb, dx, tol);
    const uint64_t uni = f.ox + f.vdb - f.common;
    std::printf("  %s: %" PRIu64 " / %" PRIu64 " active (oxvdb / OpenVDB), %.6f in common, "
                "max %.3g mean %.3g voxel, %" PRIu64 " over %g, %" PRIu64
                " values not bit-equal, %" PRIu64 " signs differ\n",
                what.c_str(), f.ox, f.vdb, uni ? double(f.common) / double(uni) : 1.0,
                f.maxDiff, f.common ? f.sumDiff / double(f.common) : 0.0, f.over, tol,
                f.bitsDiffer, f.signDiffer);
    check(f.vdb > 1000, what + ": a non-trivial band");
    check(f.signDiffer == 0, what + ": signs agree");
    check(f.common == uni, what + ": the same active voxels");
    check(f.bitsDiffer == 0, what + ": the same values, bit for bit");
    compareGrids<T>(what, g, *vdb, 0.0);
    typename T::CV bg{};
    okStatus(T::background(g, &bg), what + " background");
    check(bg == typename T::CV(vdb->background()), what + ": background");
    return g;
}

// Frees a grid the case made.
template <class T> void done(typename T::Grid* g)
{
    if (g) T::grid_free(g);
}

} // namespace

TOOLS_TEST("mesh_to_volume/level_set")
{
    const int none = 0;
    struct Case {
        const char* name;
        Mesh mesh;
        double dx;
    };
    const Case cases[] = {
        {"sphere", sphere(1.f, 40, 80), 0.03},
        {"sphere-fine", sphere(1.f, 40, 80), 0.015},
        {"torus", torus(1.f, 0.35f, 96, 32), 0.02},
        {"cube", box({-0.5f, -0.4f, -0.3f}, {0.5f, 0.6f, 0.7f}), 0.025},
        {"l-prism", lPrism(), 0.02},
        {"plate", box({-0.6f, -0.6f, -0.02f}, {0.6f, 0.6f, 0.02f}), 0.02},
    };
    for (const auto& c : cases)
        done<TF32>(meshCase<TF32>(c.name, c.mesh, c.dx, 3.f, 3.f, none));
    done<TF64>(meshCase<TF64>("sphere", cases[0].mesh, 0.03, 3.f, 3.f, none));
    // Wider bands, a full interior, OpenVDB's flags.
    done<TF32>(meshCase<TF32>("torus", cases[2].mesh, 0.02, 5.f, 2.f, none));
    done<TF32>(meshCase<TF32>("sphere", cases[0].mesh, 0.05, 3.f,
                                std::numeric_limits<float>::max(), none));
    for (int flags : {int(openvdb::tools::DISABLE_RENORMALIZATION),
                      int(openvdb::tools::DISABLE_NARROW_BAND_TRIMMING),
                      int(openvdb::tools::DISABLE_INTERSECTING_VOXEL_REMOVAL)})
        done<TF32>(meshCase<TF32>("l-prism", cases[4].mesh, 0.02, 3.f, 3.f, flags));
}

TOOLS_TEST("mesh_to_volume/unsigned")
{
    const int udf = openvdb::tools::UNSIGNED_DISTANCE_FIELD;
    done<TF32>(meshCase<TF32>("torus", torus(1.f, 0.35f, 96, 32), 0.02, 3.f, 3.f, udf));
    // An open mesh: a sphere without its caps.
    Mesh open = sphere(1.f, 30, 60);
    open.tris.clear();
    done<TF32>(meshCase<TF32>("open-sphere", open, 0.03, 2.f, 2.f, udf));
}

TOOLS_TEST("mesh_to_volume/index")
{
    const Mesh m = sphere(1.f, 40, 80);
    auto vdbIndex = openvdb::Int32Grid::create(openvdb::Int32(openvdb::util::INVALID_IDX));
    oxvdb_grid_i32* index = nullptr;
    TF32::Grid* g = meshCase<TF32>("sphere+index", m, 0.03, 3.f, 3.f, 0,
                                   vdbIndex.get(), &index);
    if (!g || !index) return;
    // The index grids: the same active voxels, the same primitive at each.
    uint64_t count = 0, differ = 0, missing = 0;
    okStatus(oxvdb_grid_i32_active_voxel_count(index, &count), "index active_voxel_count");
    oxvdb_accessor_i32* acc = nullptr;
    okStatus(oxvdb_accessor_i32_new(index, &acc), "index accessor");
    for (auto it = vdbIndex->cbeginValueOn(); it && acc; ++it) {
        int32_t v = 0;
        bool on = false;
        okStatus(oxvdb_accessor_i32_probe(acc, oc(it.getCoord()), &v, &on), "index probe");
        if (!on) ++missing;
        else if (v != *it) ++differ;
    }
    oxvdb_accessor_i32_free(acc);
    std::printf("  index grid: %" PRIu64 " / %" PRIu64 " active, %" PRIu64 " missing, %" PRIu64
                " other primitives\n",
                count, uint64_t(vdbIndex->activeVoxelCount()), missing, differ);
    check(vdbIndex->activeVoxelCount() > 1000, "index grid: non-trivial");
    check(count == vdbIndex->activeVoxelCount() && missing == 0, "index grid: same voxels");
    check(differ == 0, "index grid: same primitives");
    oxvdb_grid_i32_free(index);
    TF32::grid_free(g);
    // Double precision: the same index grid.
    auto vdbIndex64 = openvdb::Int32Grid::create(openvdb::Int32(openvdb::util::INVALID_IDX));
    oxvdb_grid_i32* index64 = nullptr;
    done<TF64>(meshCase<TF64>("sphere+index", m, 0.05, 3.f, 3.f, 0, vdbIndex64.get(), &index64));
    uint64_t count64 = 0;
    if (index64) okStatus(oxvdb_grid_i32_active_voxel_count(index64, &count64), "index64 count");
    check(count64 == vdbIndex64->activeVoxelCount(), "index grid f64: same voxel count");
    oxvdb_grid_i32_free(index64);
}

TOOLS_TEST("mesh_to_volume/errors")
{
    const Mesh m = box({0.f, 0.f, 0.f}, {1.f, 1.f, 1.f});
    const auto* pts = reinterpret_cast<const float(*)[3]>(m.points.data());
    const auto* quads = reinterpret_cast<const uint32_t(*)[4]>(m.quads.data());
    oxvdb_grid_f32* g = nullptr;
    auto fails = [&](oxvdb_status s, const char* what) {
        check(s == OXVDB_STATUS_INVALID_ARGUMENT && g == nullptr &&
                  oxvdb_last_error_message()[0] != '\0',
              fmt("mesh_to_volume errors: %s fails with a message (%s)", what,
                  oxvdb_status_name(s)));
    };
    fails(oxvdb_mesh_to_level_set_f32(pts, 8, nullptr, 0, quads, 6, 0.0, nullptr, &g),
          "zero voxel size");
    fails(oxvdb_mesh_to_level_set_f32(pts, 8, nullptr, 0, quads, 6, -1.0, nullptr, &g),
          "negative voxel size");
    fails(oxvdb_mesh_to_level_set_f32(pts, 8, nullptr, 0, nullptr, 0, 0.1, nullptr, &g),
          "no faces");
    fails(oxvdb_mesh_to_level_set_f32(pts, 7, nullptr, 0, quads, 6, 0.1, nullptr, &g),
          "index out of range");
    std::vector<openvdb::Vec3s> nan = m.points;
    nan[3].y() = std::nanf("");
    fails(oxvdb_mesh_to_level_set_f32(reinterpret_cast<const float(*)[3]>(nan.data()), 8,
                                      nullptr, 0, quads, 6, 0.1, nullptr, &g),
          "NaN coordinate");
    oxvdb_mesh_to_volume_options o = optionsOf(0.f, 3.f, 0);
    fails(oxvdb_mesh_to_level_set_f32(pts, 8, nullptr, 0, quads, 6, 0.1, &o, &g),
          "zero exterior width");
    o = optionsOf(3.f, 3.f, 0);
    o.sign = 7;
    const oxvdb_status s = oxvdb_mesh_to_level_set_f32(pts, 8, nullptr, 0, quads, 6, 0.1, &o, &g);
    check(s == OXVDB_STATUS_INVALID_ENUM && g == nullptr, "mesh_to_volume errors: bad sign mode");
}
