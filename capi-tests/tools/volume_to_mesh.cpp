// Level set to mesh (issue 15, item 3): oxvdb_grid_<T>_volume_to_mesh against OpenVDB's
// tools::volumeToMesh (points, triangles, quads; the copy instantiated in
// libopenvdb.so). Inputs are OpenVDB level sets copied into oxvdb exactly: a sphere off
// the grid's axes, a CSG union of two spheres (a crease) and a noisy sphere (every active
// value perturbed), meshed at isovalue 0 and 0.3, adaptivity 0 and 0.5, and once as
// triangles only. Per case it checks and reports:
//   - the point, triangle and quad counts (equal);
//   - point by point, the largest distance between the two sides' points, in voxels
//     (both compute the same expressions in the same order: 0 is expected);
//   - face by face, that each of ours is OpenVDB's with the winding reversed (ours face
//     outward, OpenVDB's inward);
//   - the largest distance from each side's points to the other side's surface
//     (point-to-triangle, quads split in two), in voxels;
//   - that our mesh is closed and consistently oriented (each directed edge once, and
//     its reverse once).
#include "bridge.h"

#include <openvdb/tools/Composite.h>
#include <openvdb/tools/LevelSetSphere.h>
#include <openvdb/tools/VolumeToMesh.h>

#include <array>
#include <cmath>
#include <map>
#include <unordered_map>

using namespace tools;

namespace {

template <class T>
struct Mesher;
#define MESHER_API(TT, S)                                                   \
    template <>                                                             \
    struct Mesher<TT> {                                                     \
        static constexpr auto mesh = &oxvdb_grid_##S##_volume_to_mesh;      \
        static constexpr auto set_string = &oxvdb_grid_##S##_meta_set_string; \
    };
MESHER_API(TF32, f32)
MESHER_API(TF64, f64)
#undef MESHER_API

using P3 = std::array<double, 3>;
using Tri = std::array<uint32_t, 3>;

struct Mesh {
    std::vector<P3> points;
    std::vector<std::array<uint32_t, 3>> tris;
    std::vector<std::array<uint32_t, 4>> quads;
};

template <class G>
typename G::Ptr sphere(double r, openvdb::Vec3f c, float vs)
{
    return openvdb::tools::createLevelSetSphere<G>(float(r), c, vs, 3.f);
}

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
    for (auto& [what, g] : out) g->setGridClass(openvdb::GRID_LEVEL_SET);
    return out;
}

// Our mesh through the C API: counts and the zero-copy arrays.
template <class T>
bool oxMesh(typename T::Grid* g, const oxvdb_volume_to_mesh_options& o, Mesh& m,
            const std::string& what)
{
    oxvdb_mesh* mesh = nullptr;
    if (!okStatus(Mesher<T>::mesh(g, &o, &mesh), what + " volume_to_mesh")) return false;
    size_t np = 0, nt = 0, nq = 0;
    const float(*pts)[3] = nullptr;
    const uint32_t(*tris)[3] = nullptr;
    const uint32_t(*quads)[4] = nullptr;
    bool ok = okStatus(oxvdb_mesh_point_count(mesh, &np), what + " point_count") &&
              okStatus(oxvdb_mesh_triangle_count(mesh, &nt), what + " triangle_count") &&
              okStatus(oxvdb_mesh_quad_count(mesh, &nq), what + " quad_count") &&
              okStatus(oxvdb_mesh_points(mesh, &pts), what + " points") &&
              okStatus(oxvdb_mesh_triangles(mesh, &tris), what + " triangles") &&
              okStatus(oxvdb_mesh_quads(mesh, &quads), what + " quads");
    if (ok) {
        for (size_t i = 0; i < np; ++i) m.points.push_back({pts[i][0], pts[i][1], pts[i][2]});
        for (size_t i = 0; i < nt; ++i) m.tris.push_back({tris[i][0], tris[i][1], tris[i][2]});
        for (size_t i = 0; i < nq; ++i)
            m.quads.push_back({quads[i][0], quads[i][1], quads[i][2], quads[i][3]});
    }
    oxvdb_mesh_free(mesh);
    return ok;
}

std::vector<Tri> triangles(const Mesh& m)
{
    std::vector<Tri> t(m.tris.begin(), m.tris.end());
    for (const auto& q : m.quads) {
        t.push_back({q[0], q[1], q[2]});
        t.push_back({q[0], q[2], q[3]});
    }
    return t;
}

double dist2(const P3& a, const P3& b)
{
    const double x = a[0] - b[0], y = a[1] - b[1], z = a[2] - b[2];
    return x * x + y * y + z * z;
}

// The distance from p to triangle abc (Ericson, Real-Time Collision Detection 5.1.5).
double pointTriangle(const P3& p, const P3& a, const P3& b, const P3& c)
{
    auto sub = [](const P3& u, const P3& v) { return P3{u[0] - v[0], u[1] - v[1], u[2] - v[2]}; };
    auto dot = [](const P3& u, const P3& v) { return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]; };
    auto at = [&](double v, double w) {
        return P3{a[0] + (b[0] - a[0]) * v + (c[0] - a[0]) * w,
                  a[1] + (b[1] - a[1]) * v + (c[1] - a[1]) * w,
                  a[2] + (b[2] - a[2]) * v + (c[2] - a[2]) * w};
    };
    const P3 ab = sub(b, a), ac = sub(c, a), ap = sub(p, a);
    const double d1 = dot(ab, ap), d2 = dot(ac, ap);
    if (d1 <= 0 && d2 <= 0) return std::sqrt(dist2(p, a));
    const P3 bp = sub(p, b);
    const double d3 = dot(ab, bp), d4 = dot(ac, bp);
    if (d3 >= 0 && d4 <= d3) return std::sqrt(dist2(p, b));
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) return std::sqrt(dist2(p, at(d1 / (d1 - d3), 0)));
    const P3 cp = sub(p, c);
    const double d5 = dot(ab, cp), d6 = dot(ac, cp);
    if (d6 >= 0 && d5 <= d6) return std::sqrt(dist2(p, c));
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) return std::sqrt(dist2(p, at(0, d2 / (d2 - d6))));
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
        const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return std::sqrt(dist2(p, at(1 - w, w)));
    }
    const double denom = 1 / (va + vb + vc);
    return std::sqrt(dist2(p, at(vb * denom, vc * denom)));
}

// The largest distance from `from`'s points to `to`'s surface. Triangles are bucketed by
// their bounding boxes into cubes of `cell`; a point searches its cube and the 26 around
// it (exact for distances up to `cell`), else every triangle.
double maxDistance(const Mesh& from, const Mesh& to, double cell)
{
    const std::vector<Tri> tris = triangles(to);
    using Key = std::array<int, 3>;
    struct KeyHash {
        size_t operator()(const Key& k) const
        {
            return size_t(k[0]) * 73856093u ^ size_t(k[1]) * 19349663u ^ size_t(k[2]) * 83492791u;
        }
    };
    std::unordered_map<Key, std::vector<uint32_t>, KeyHash> buckets;
    auto key = [&](double x, double y, double z) {
        return Key{int(std::floor(x / cell)), int(std::floor(y / cell)), int(std::floor(z / cell))};
    };
    for (uint32_t t = 0; t < tris.size(); ++t) {
        Key lo{INT32_MAX, INT32_MAX, INT32_MAX}, hi{INT32_MIN, INT32_MIN, INT32_MIN};
        for (uint32_t v : tris[t]) {
            const P3& p = to.points[v];
            const Key k = key(p[0], p[1], p[2]);
            for (int i = 0; i < 3; ++i) lo[i] = std::min(lo[i], k[i]), hi[i] = std::max(hi[i], k[i]);
        }
        for (int x = lo[0]; x <= hi[0]; ++x)
            for (int y = lo[1]; y <= hi[1]; ++y)
                for (int z = lo[2]; z <= hi[2]; ++z) buckets[{x, y, z}].push_back(t);
    }
    auto triDist = [&](const P3& p, uint32_t t) {
        return pointTriangle(p, to.points[tris[t][0]], to.points[tris[t][1]], to.points[tris[t][2]]);
    };
    double worst = 0;
    for (const P3& p : from.points) {
        const Key k = key(p[0], p[1], p[2]);
        double best = INFINITY;
        for (int dx = -1; dx <= 1; ++dx)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dz = -1; dz <= 1; ++dz) {
                    const auto f = buckets.find({k[0] + dx, k[1] + dy, k[2] + dz});
                    if (f == buckets.end()) continue;
                    for (uint32_t t : f->second) best = std::min(best, triDist(p, t));
                }
        if (!(best <= cell))
            for (uint32_t t = 0; t < tris.size(); ++t) best = std::min(best, triDist(p, t));
        worst = std::max(worst, best);
    }
    return worst;
}

// Each directed edge once and its reverse once: closed and consistently oriented.
bool closedOriented(const Mesh& m, size_t& badEdges)
{
    std::map<std::pair<uint32_t, uint32_t>, int> edges;
    auto add = [&](const uint32_t* v, int n) {
        for (int i = 0; i < n; ++i) ++edges[{v[i], v[(i + 1) % n]}];
    };
    for (const auto& t : m.tris) add(t.data(), 3);
    for (const auto& q : m.quads) add(q.data(), 4);
    badEdges = 0;
    for (const auto& [e, n] : edges) {
        const auto r = edges.find({e.second, e.first});
        if (n != 1 || r == edges.end() || r->second != 1) ++badEdges;
    }
    return !edges.empty() && badEdges == 0;
}

template <class T>
void meshCase(const std::string& what, const typename T::VGrid& v, double iso, double adaptivity,
              bool trianglesOnly)
{
    const double vs = v.voxelSize()[0];
    const std::string name = fmt("volume_to_mesh %s iso=%g adaptivity=%g%s %s", what.c_str(), iso,
                                 adaptivity, trianglesOnly ? " triangles" : "", T::name);
    typename T::Grid* g = toOxvdb<T>(v);
    if (!g) return;
    okStatus(Mesher<T>::set_string(g, "class", "level set"), name + " class");
    oxvdb_volume_to_mesh_options o;
    okStatus(oxvdb_volume_to_mesh_options_default(&o), name + " options");
    o.isovalue = iso;
    o.adaptivity = adaptivity;
    o.triangles_only = trianglesOnly;
    Mesh ox;
    const bool ok = oxMesh<T>(g, o, ox, name);
    T::grid_free(g);
    if (!ok) return;

    std::vector<openvdb::Vec3s> points;
    std::vector<openvdb::Vec3I> tris;
    std::vector<openvdb::Vec4I> quads;
    openvdb::tools::volumeToMesh(v, points, tris, quads, iso, adaptivity, true);
    Mesh vdb;
    for (const auto& p : points) vdb.points.push_back({p.x(), p.y(), p.z()});
    for (const auto& t : tris) vdb.tris.push_back({t[0], t[1], t[2]});
    for (const auto& q : quads) vdb.quads.push_back({q[0], q[1], q[2], q[3]});

    // The inputs are not trivial: a surface of thousands of points (over a hundred once
    // adaptivity merged the flat regions).
    check(vdb.points.size() > (adaptivity > 0 ? 100u : 1000u),
          name + fmt(": OpenVDB made %zu points", vdb.points.size()));
    const size_t wantTris = trianglesOnly ? vdb.tris.size() + 2 * vdb.quads.size() : vdb.tris.size();
    const size_t wantQuads = trianglesOnly ? 0 : vdb.quads.size();
    const bool counts = check(ox.points.size() == vdb.points.size() && ox.tris.size() == wantTris &&
                                  ox.quads.size() == wantQuads,
                              name + fmt(": counts %zu/%zu/%zu vs %zu/%zu/%zu (points/tris/quads)",
                                         ox.points.size(), ox.tris.size(), ox.quads.size(),
                                         vdb.points.size(), wantTris, wantQuads));
    double pointDiff = -1;
    size_t faceDiff = 0;
    if (counts) {
        pointDiff = 0;
        for (size_t i = 0; i < ox.points.size(); ++i)
            pointDiff = std::max(pointDiff, std::sqrt(dist2(ox.points[i], vdb.points[i])) / vs);
        check(pointDiff <= 1e-6, name + fmt(": points differ by up to %g voxels", pointDiff));
        // Ours reversed: OpenVDB's triangle (a, b, c) is our (c, b, a), its quad
        // (a, b, c, d) our (d, c, b, a), split into (d, c, b), (d, b, a) when triangles only.
        std::vector<Tri> want;
        for (const auto& t : vdb.tris) want.push_back({t[2], t[1], t[0]});
        if (trianglesOnly) {
            for (const auto& q : vdb.quads) {
                want.push_back({q[3], q[2], q[1]});
                want.push_back({q[3], q[1], q[0]});
            }
        }
        for (size_t i = 0; i < ox.tris.size(); ++i)
            if (ox.tris[i] != want[i]) ++faceDiff;
        for (size_t i = 0; i < ox.quads.size(); ++i) {
            const auto& q = vdb.quads[i];
            if (ox.quads[i] != std::array<uint32_t, 4>{q[3], q[2], q[1], q[0]}) ++faceDiff;
        }
        check(faceDiff == 0, name + fmt(": %zu faces differ from OpenVDB's reversed", faceDiff));
    }
    const double toVdb = maxDistance(ox, vdb, 2 * vs) / vs;
    const double toOx = maxDistance(vdb, ox, 2 * vs) / vs;
    check(toVdb <= 1e-5 && toOx <= 1e-5,
          name + fmt(": surface distances %g, %g voxels", toVdb, toOx));
    size_t bad = 0;
    check(closedOriented(ox, bad), name + fmt(": %zu open or misoriented edges", bad));
    std::printf("  %s: %zu points, %zu triangles, %zu quads; points match to %g voxels, %zu faces "
                "differ; surface distances %.3g / %.3g voxels; closed\n",
                name.c_str(), ox.points.size(), ox.tris.size(), ox.quads.size(), pointDiff,
                faceDiff, toVdb, toOx);
}

template <class T>
void meshAll(bool full)
{
    for (const auto& [what, g] : inputs<typename T::VGrid>()) {
        for (double iso : {0.0, 0.3}) {
            for (double adaptivity : {0.0, 0.5}) {
                if (!full && (iso != 0.0 || what != "sphere")) continue;
                meshCase<T>(what, *g, iso, adaptivity, false);
            }
        }
        if (full) meshCase<T>(what, *g, 0.0, 0.5, true);
    }
}

} // namespace

TOOLS_TEST("volume_to_mesh/f32") { meshAll<TF32>(true); }
TOOLS_TEST("volume_to_mesh/f64") { meshAll<TF64>(false); }

// Misuse: bad options fail with a status and a message, the handle is not written.
TOOLS_TEST("volume_to_mesh/errors")
{
    auto v = sphere<openvdb::FloatGrid>(4.0, {0.f, 0.f, 0.f}, 0.5f);
    TF32::Grid* g = toOxvdb<TF32>(*v);
    if (!g) return;
    for (double a : {-0.5, 1.5, double(NAN)}) {
        oxvdb_volume_to_mesh_options o;
        oxvdb_volume_to_mesh_options_default(&o);
        o.adaptivity = a;
        oxvdb_mesh* m = nullptr;
        check(oxvdb_grid_f32_volume_to_mesh(g, &o, &m) == OXVDB_STATUS_INVALID_ARGUMENT &&
                  m == nullptr,
              fmt("volume_to_mesh adaptivity %g refused", a));
    }
    oxvdb_volume_to_mesh_options o;
    oxvdb_volume_to_mesh_options_default(&o);
    o.isovalue = NAN;
    oxvdb_mesh* m = nullptr;
    check(oxvdb_grid_f32_volume_to_mesh(g, &o, &m) == OXVDB_STATUS_INVALID_ARGUMENT,
          "volume_to_mesh NaN isovalue refused");
    check(oxvdb_grid_f32_volume_to_mesh(g, nullptr, &m) == OXVDB_STATUS_OK && m,
          "volume_to_mesh NULL options are the defaults");
    oxvdb_mesh_free(m);
    size_t n = 0;
    check(oxvdb_mesh_point_count(m, &n) == OXVDB_STATUS_FREED_HANDLE, "freed mesh refused");
    TF32::grid_free(g);
}
