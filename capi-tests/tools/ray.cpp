// Rays (issue 16) against OpenVDB 10.0.1: oxvdb_grid_f32_intersect_rays against
// tools::LevelSetRayIntersector<FloatGrid>, oxvdb_grid_f32_volume_spans against
// tools::VolumeRayIntersector<FloatGrid>::hits, on inputs identical on both sides (built
// by OpenVDB and copied exactly, or combined by each library's own CSG and compared node
// for node first).
//
// Level sets: a sphere (createLevelSetSphere), a tilted torus (its analytic distance
// sampled into a narrow band by this file, then signed-flood-filled), a CSG shape (union
// and difference of spheres, each library's csg), and a dodecahedron written to a .vdb
// file by OpenVDB and read back by each library. 10^5 world rays each, fixed seed: 60%
// from a shell around the active box through random points of it, 20% parallel to an
// axis (an eighth of them on voxel centres, where samples fall exactly on the stored
// values), 20% starting inside the box in random directions. Per case: hit or miss must
// agree, and on hits the time, point and normal (OpenVDB writes the time before it knows
// whether the ray hits, so only hits are compared):
//   - a ray counts as grazing where the smallest |sample| the linear search takes (the
//     trilinear value where the ray leaves each active voxel within two voxels of the
//     isovalue, and where it enters each leaf) is under 1e-3 voxel: there the sign test
//     of two samples depends on the last bits of a float, and a hit/miss difference is
//     allowed; a non-grazing disagreement fails;
//   - |t difference| <= 1e-4 voxel (the times are the same interpolation of the same
//     float samples: the difference comes from the world time (OpenVDB: index time times
//     the voxel size; oxvdb: the index time over the index length of the world
//     direction, so that t is the parameter of the ray as given), a few ulps).
// Also: index-space rays (intersectsIS, non-unit index directions) on the sphere; two
// refinement iterations (LinearSearchImpl<FloatGrid, 2>) on the torus; the farthest
// crossing against OpenVDB's nearest crossing of the reversed ray started beyond the
// active box (the same voxel-face samples, walked the other way: the same crossing,
// interpolated between the same two samples); all crossings of a ray: the first and
// last equal oxvdb's nearest and farthest, and on the sphere each crossing lies on the
// analytic sphere (within the narrow band's interpolation error) with the analytic count
// wherever the ray is not within a voxel of tangent.
//
// Volumes: a fog volume (the sphere through OpenVDB's sdfToFogVolume: active interior
// tiles and band leaves) and a grid of scattered leaves and active tiles of every level
// (a voxel size of 0.5 and a translation), copied exactly; dilation 0 and 1; index rays
// compared bit for bit (count, t0, t1), world rays to 1e-12 relative (OpenVDB's index
// times over the index length of the direction, the parameter oxvdb reports).
#include "bridge.h"

#include <openvdb/io/File.h>
#include <openvdb/math/Ray.h>
#include <openvdb/tools/Interpolation.h>
#include <openvdb/tools/LevelSetPlatonic.h>
#include <openvdb/tools/LevelSetSphere.h>
#include <openvdb/tools/LevelSetUtil.h>
#include <openvdb/tools/RayIntersector.h>
#include <openvdb/tools/SignedFloodFill.h>
#include <openvdb/tools/Composite.h>

#include <unistd.h>

using namespace tools;

namespace {

using FloatGrid = openvdb::FloatGrid;
using RayT = openvdb::math::Ray<double>;
using Vec3d = openvdb::Vec3d;
using Row = std::array<double, 3>;
using Span = std::array<double, 2>;
static_assert(sizeof(Row) == 3 * sizeof(double) && sizeof(Span) == 2 * sizeof(double),
              "rows are plain arrays of doubles");

// The arrays of rows as the C API takes them (`double (*)[3]`, `double (*)[2]`).
const double (*rows(const std::vector<Row>& v))[3]
{
    return reinterpret_cast<const double(*)[3]>(v.data());
}
double (*rows(std::vector<Row>& v))[3] { return reinterpret_cast<double(*)[3]>(v.data()); }
double (*rows(std::vector<Span>& v))[2] { return reinterpret_cast<double(*)[2]>(v.data()); }

constexpr size_t kRays = 100000;

double uniform(Rng& r) { return double(r.next() >> 11) * (1.0 / 9007199254740992.0); }

Vec3d unitVector(Rng& r)
{
    for (;;) {
        const Vec3d v(2 * uniform(r) - 1, 2 * uniform(r) - 1, 2 * uniform(r) - 1);
        const double l = v.length();
        if (l > 1e-3 && l <= 1) return v / l;
    }
}

struct Rays {
    std::vector<Row> o, d;
    size_t size() const { return o.size(); }
    RayT ray(size_t i) const { return RayT(Vec3d(o[i].data()), Vec3d(d[i].data())); }
};

// `n` world rays through the index box `ib` of `g` (default: its active box; see the top
// comment), unit directions.
Rays makeRays(const openvdb::GridBase& g, size_t n, uint64_t seed, CoordBBox ib = CoordBBox())
{
    if (ib.empty()) ib = g.evalActiveVoxelBoundingBox();
    const Vec3d lo = g.indexToWorld(ib.min().asVec3d()), hi = g.indexToWorld(ib.max().asVec3d());
    const Vec3d c = 0.5 * (lo + hi), h = 0.5 * (hi - lo);
    const double radius = h.length();
    Rng r(seed);
    Rays rays;
    auto inBox = [&] {
        return Vec3d(lo.x() + uniform(r) * (hi.x() - lo.x()), lo.y() + uniform(r) * (hi.y() - lo.y()),
                     lo.z() + uniform(r) * (hi.z() - lo.z()));
    };
    for (size_t i = 0; i < n; ++i) {
        Vec3d eye, dir;
        const size_t kind = i % 10;
        if (kind < 6) {
            eye = c + 1.5 * radius * unitVector(r);
            dir = inBox() - eye;
            dir.normalize();
        } else if (kind < 8) {
            const int axis = int(r.below(3)), sign = r.chance(0.5) ? 1 : -1;
            eye = inBox();
            if (r.chance(0.125)) { // on voxel centres: samples exactly on stored values
                const Vec3d ijk = g.worldToIndex(eye);
                eye = g.indexToWorld(Vec3d(std::round(ijk.x()), std::round(ijk.y()),
                                           std::round(ijk.z())));
            }
            eye[axis] = c[axis] - sign * 1.5 * (h[axis] + 1);
            dir = Vec3d(0, 0, 0);
            dir[axis] = sign;
        } else {
            eye = inBox();
            dir = unitVector(r);
        }
        rays.o.push_back({eye.x(), eye.y(), eye.z()});
        rays.d.push_back({dir.x(), dir.y(), dir.z()});
    }
    return rays;
}

// A copy of `v` in oxvdb, class "level set" as in OpenVDB. The caller frees it.
oxvdb_grid_f32* copyLevelSet(const FloatGrid& v)
{
    oxvdb_grid_f32* g = toOxvdb<TF32>(v);
    if (g) okStatus(oxvdb_grid_f32_meta_set_string(g, "class", "level set"), "class");
    return g;
}

// The smallest |sample| (in voxels) of the linear search along the index ray `iray`
// (see the top comment): trilinear values where the ray enters each leaf and leaves each
// active voxel within two voxels of the isovalue. Walks every voxel of the clipped ray.
double minSample(const FloatGrid& g, RayT iray)
{
    CoordBBox bbox;
    g.tree().root().evalActiveBoundingBox(bbox, false);
    if (!iray.clip(bbox)) return 1e30;
    const double dx = g.voxelSize()[0];
    const float band = float(2 * dx);
    auto acc = g.getConstAccessor();
    double best = 1e30;
    auto sample = [&](double t) {
        const double v = openvdb::tools::BoxSampler::sample(acc, iray(t));
        best = std::min(best, std::fabs(v) / dx);
    };
    openvdb::math::DDA<RayT, 0> dda(iray);
    Coord leaf(INT32_MAX, 0, 0);
    do {
        const Coord ijk = dda.voxel();
        if ((ijk & ~7) != leaf && acc.probeConstLeaf(ijk)) {
            leaf = ijk & ~7;
            sample(dda.time());
        }
        float v = 0;
        if (acc.probeValue(ijk, v) && v > -band && v < band) sample(dda.next());
    } while (dda.step());
    return best;
}

struct HitStats {
    long rays = 0, hits = 0, disagree = 0, grazing = 0, creased = 0;
    double dt = 0, dp = 0, dn = 0; // max |differences| in voxels (normals: unit vectors)
};

// How compareHits reads and checks the hits.
struct HitCheck {
    double tscale = 1, pscale = 1; // time and position differences in voxels
    bool worldPositions = true;    // else index positions
    bool strict = true;            // else the differences on hits are reported only
};

// Compares oxvdb's hits (hit, t, position, normal) with OpenVDB's answer for each ray:
// `vdb(i, xyz, nml, t)` returns OpenVDB's hit; `index(i)` the index ray of ray i (for
// the grazing test). With `c.strict` false the differences on hits are reported, not
// checked (a reference that may pair other samples). Normals are compared where both
// points lie in one trilinear cell: across a cell face the gradient jumps (at a crease,
// e.g. where CSG cut two spheres, by anything), so points 1e-6 voxel apart on either side
// of a face have other normals.
template <class Vdb, class Index>
void compareHits(const std::string& what, const FloatGrid& g, const Rays& rays,
                 const std::vector<uint8_t>& hit, const std::vector<double>& t,
                 const std::vector<Row>& pos, const std::vector<Row>& nml, const HitCheck& c,
                 Vdb vdb, Index index)
{
    const double tscale = c.tscale, pscale = c.pscale;
    const bool strict = c.strict;
    HitStats s;
    long close = 0;
    int shown = 0;
    for (size_t i = 0; i < rays.size(); ++i) {
        ++s.rays;
        Vec3d xyz, n;
        double vt = -1;
        const bool vhit = vdb(i, xyz, n, vt);
        s.hits += vhit;
        if (vhit != bool(hit[i])) {
            ++s.disagree;
            const double m = minSample(g, index(i));
            if (m < 1e-3) {
                ++s.grazing;
            } else if (shown++ < 5) {
                check(false, fmt("%s: ray %zu: OpenVDB %s, oxvdb %s; min |sample| %.3g voxel",
                                 what.c_str(), i, vhit ? "hits" : "misses",
                                 hit[i] ? "hits" : "misses", m));
            } else {
                ++g_fail;
            }
            continue;
        }
        if (!vhit) continue;
        const double dt = std::fabs(t[i] - vt) * tscale;
        s.dt = std::max(s.dt, dt);
        close += dt <= 1e-4;
        const Vec3d p(pos[i].data());
        s.dp = std::max(s.dp, (p - xyz).length() * pscale);
        const Vec3d pi = c.worldPositions ? g.worldToIndex(p) : p;
        const Vec3d vi = c.worldPositions ? g.worldToIndex(xyz) : xyz;
        if (Coord::floor(pi) != Coord::floor(vi)) {
            ++s.creased;
            continue;
        }
        s.dn = std::max(s.dn, (Vec3d(nml[i].data()) - n).length());
    }
    std::printf("  %s: %ld rays, %ld hits, %ld disagreements (%ld grazing), max |dt| %.2e "
                "voxel, max |dp| %.2e voxel, max |dn| %.2e%s%s\n",
                what.c_str(), s.rays, s.hits, s.disagree, s.grazing, s.dt, s.dp, s.dn,
                s.creased ? fmt(" (%ld hits in adjacent cells)", s.creased).c_str() : "",
                strict ? "" : fmt("; |dt| <= 1e-4 voxel on %.2f%% of the hits",
                                  100.0 * double(close) / double(std::max(1L, s.hits))).c_str());
    check(s.hits > s.rays / 10, what + ": a tenth of the rays hit");
    check(s.disagree == s.grazing, fmt("%s: %ld non-grazing disagreements", what.c_str(),
                                       s.disagree - s.grazing));
    if (!strict) return;
    check(s.dt <= 1e-4, fmt("%s: max |dt| %.3g voxel > 1e-4", what.c_str(), s.dt));
    check(s.dp <= 1e-4, fmt("%s: max |dp| %.3g voxel > 1e-4", what.c_str(), s.dp));
    check(s.dn <= 1e-4, fmt("%s: max |dn| %.3g > 1e-4", what.c_str(), s.dn));
}

struct OxHits {
    std::vector<uint8_t> hit;
    std::vector<double> t;
    std::vector<Row> pos, nml;
};

OxHits oxIntersect(const std::string& what, oxvdb_grid_f32* g, const Rays& rays,
                   const oxvdb_ray_options& opts)
{
    const size_t n = rays.size();
    OxHits h{std::vector<uint8_t>(n, 7), std::vector<double>(n, -1), std::vector<Row>(n),
             std::vector<Row>(n)};
    okStatus(oxvdb_grid_f32_intersect_rays(g, &opts, n, rows(rays.o), rows(rays.d),
                                           h.hit.data(), h.t.data(), rows(h.pos),
                                           rows(h.nml)),
             what + " intersect_rays");
    return h;
}

// The nearest crossing, world space, Iterations refinements, against intersectsWS.
template <int Iterations = 0>
void worldCase(const std::string& what, const FloatGrid& v, oxvdb_grid_f32* g,
               const Rays& rays)
{
    using Search = openvdb::tools::LinearSearchImpl<FloatGrid, Iterations>;
    openvdb::tools::LevelSetRayIntersector<FloatGrid, Search> inter(v);
    const oxvdb_ray_options opts{OXVDB_RAY_WORLD, OXVDB_CROSSING_NEAREST, 0.0, Iterations};
    const OxHits h = oxIntersect(what, g, rays, opts);
    const double dx = v.voxelSize()[0];
    compareHits(
        what, v, rays, h.hit, h.t, h.pos, h.nml, HitCheck{1 / dx, 1 / dx},
        [&](size_t i, Vec3d& xyz, Vec3d& n, double& t) {
            return inter.intersectsWS(rays.ray(i), xyz, n, t);
        },
        [&](size_t i) { return rays.ray(i).worldToIndex(v); });
}

// Index-space rays with non-unit directions (the world rays mapped without
// normalizing), against intersectsIS; normals are not compared (OpenVDB's index form
// returns none).
void indexCase(const std::string& what, const FloatGrid& v, oxvdb_grid_f32* g,
               const Rays& world)
{
    Rays rays;
    const auto map = v.transform().baseMap();
    for (size_t i = 0; i < world.size(); ++i) {
        const Vec3d o = v.worldToIndex(Vec3d(world.o[i].data()));
        const Vec3d d = map->applyInverseJacobian(Vec3d(world.d[i].data()));
        rays.o.push_back({o.x(), o.y(), o.z()});
        rays.d.push_back({d.x(), d.y(), d.z()});
    }
    openvdb::tools::LevelSetRayIntersector<FloatGrid> inter(v);
    const oxvdb_ray_options opts{OXVDB_RAY_INDEX, OXVDB_CROSSING_NEAREST, 0.0, 0};
    OxHits h = oxIntersect(what, g, rays, opts);
    for (auto& n : h.nml) n = {0, 0, 0};
    const double len = Vec3d(rays.d[0].data()).length(); // 1 / voxel size for every ray
    compareHits(
        what, v, rays, h.hit, h.t, h.pos, h.nml, HitCheck{len, 1.0, false},
        [&](size_t i, Vec3d& xyz, Vec3d& n, double& t) {
            n = Vec3d(0, 0, 0);
            return inter.intersectsIS(rays.ray(i), xyz, t);
        },
        [&](size_t i) { return rays.ray(i); });
}

// OpenVDB's crossings of the index ray `r` (unit direction) as its nearest search finds
// them one after another: after each crossing the search restarts where the ray leaves
// the voxel that detected it (the first voxel from the crossing on that is active and
// within two voxels of the isovalue: the sample the search ends on), as oxvdb's walk goes
// on from that sample. A crossing found again at the same time (a sample exactly on the
// surface) is skipped. Index times.
std::vector<double> vdbCrossings(const FloatGrid& v,
                                 const openvdb::tools::LevelSetRayIntersector<FloatGrid>& inter,
                                 const RayT& r)
{
    const float band = float(2 * v.voxelSize()[0]);
    auto acc = v.getConstAccessor();
    std::vector<double> out;
    double start = r.t0();
    for (int guard = 0; guard < 64 && start < r.t1(); ++guard) {
        const RayT q(r.eye(), r.dir(), start, r.t1());
        Vec3d xyz;
        double t = 0;
        if (!inter.intersectsIS(q, xyz, t)) break;
        if (!(t >= start)) { // NaN: two samples exactly on the surface; go on one voxel
            openvdb::math::DDA<RayT, 0> dda(q, start);
            const double next = dda.next();
            start = next > start ? next : std::nextafter(start, r.t1());
            continue;
        }
        if (out.empty() || t > out.back()) out.push_back(t);
        openvdb::math::DDA<RayT, 0> dda(q, t);
        double exit = dda.next();
        do {
            float value = 0;
            if (acc.probeValue(dda.voxel(), value) && value > -band && value < band) {
                exit = dda.next();
                break;
            }
        } while (dda.step());
        start = exit > start ? exit : std::nextafter(start, r.t1());
    }
    return out;
}

// The world hit of index time `ti` of the world ray `w` as intersectsWS reports it.
void worldHit(const FloatGrid& v, const RayT& w, double ti, Vec3d& xyz, Vec3d& n, double& t)
{
    const RayT r = w.worldToIndex(v);
    const Vec3d p = r(ti);
    openvdb::math::BoxStencil<FloatGrid> st(v);
    st.moveTo(p);
    n = st.gradient(p);
    n.normalize();
    xyz = v.indexToWorld(p);
    t = ti * v.voxelSize()[0];
}

// The farthest crossing (world): against the last of OpenVDB's crossings (vdbCrossings,
// checked), and against OpenVDB's nearest crossing of the reversed index ray from one
// voxel beyond where the ray leaves the active box back to its origin (hit or miss
// checked; the times reported: the reversed walk pairs other samples where it skips
// voxels outside the two-voxel window, so it can find the crossing up to a voxel away).
void farthestCase(const std::string& what, const FloatGrid& v, oxvdb_grid_f32* g,
                  const Rays& rays)
{
    openvdb::tools::LevelSetRayIntersector<FloatGrid> inter(v);
    CoordBBox bbox;
    v.tree().root().evalActiveBoundingBox(bbox, false);
    const oxvdb_ray_options opts{OXVDB_RAY_WORLD, OXVDB_CROSSING_FARTHEST, 0.0, 0};
    const OxHits h = oxIntersect(what, g, rays, opts);
    const double dx = v.voxelSize()[0];
    auto index = [&](size_t i) { return rays.ray(i).worldToIndex(v); };
    compareHits(
        what + " vs OpenVDB's last crossing", v, rays, h.hit, h.t, h.pos, h.nml,
        HitCheck{1 / dx, 1 / dx},
        [&](size_t i, Vec3d& xyz, Vec3d& n, double& t) {
            const std::vector<double> all = vdbCrossings(v, inter, index(i));
            if (all.empty()) return false;
            worldHit(v, rays.ray(i), all.back(), xyz, n, t);
            return true;
        },
        index);
    compareHits(
        what + " vs the reversed ray", v, rays, h.hit, h.t, h.pos, h.nml,
        HitCheck{1 / dx, 1 / dx, true, false},
        [&](size_t i, Vec3d& xyz, Vec3d& n, double& t) {
            const RayT r = index(i); // unit direction, times scaled by 1 / dx
            RayT clipped = r;
            if (!clipped.clip(bbox)) return false;
            const double end = clipped.t1() + 1;
            const RayT back(r(end), -r.dir(), openvdb::math::Delta<double>::value(),
                            end - r.t0());
            double bt = 0;
            if (!inter.intersectsIS(back, xyz, bt)) return false;
            worldHit(v, rays.ray(i), end - bt, xyz, n, t);
            return true;
        },
        index);
}

// All crossings of each of the first `n` rays: the first and last are the nearest and
// farthest; on a sphere (radius > 0), each lies on it and their number is the analytic
// one where the ray is not within a voxel of tangent and does not start within a voxel
// of the surface.
void crossingsCase(const std::string& what, const FloatGrid& v, oxvdb_grid_f32* g,
                   const Rays& rays, size_t n, Vec3d center, double radius)
{
    const double dx = v.voxelSize()[0];
    oxvdb_ray_options opts{OXVDB_RAY_WORLD, OXVDB_CROSSING_NEAREST, 0.0, 0};
    Rays first;
    first.o.assign(rays.o.begin(), rays.o.begin() + long(n));
    first.d.assign(rays.d.begin(), rays.d.begin() + long(n));
    const OxHits near = oxIntersect(what + " nearest", g, first, opts);
    opts.crossing = OXVDB_CROSSING_FARTHEST;
    const OxHits far = oxIntersect(what + " farthest", g, first, opts);
    openvdb::tools::LevelSetRayIntersector<FloatGrid> inter(v);
    long total = 0, ends = 0, same = 0, counted = 0, countBad = 0, shown = 0;
    double worst = 0, dt = 0;
    std::vector<double> times(64);
    for (size_t i = 0; i < n; ++i) {
        size_t count = 0;
        if (!okStatus(oxvdb_grid_f32_ray_crossings(g, &opts, first.o[i].data(),
                                                   first.d[i].data(), times.data(),
                                                   times.size(), &count),
                      what + " ray_crossings"))
            return;
        total += long(count);
        const bool endsOk = (count > 0) == bool(near.hit[i]) &&
                            (count == 0 || (times[0] == near.t[i] && times[count - 1] == far.t[i]));
        ends += endsOk;
        const std::vector<double> want = vdbCrossings(v, inter, first.ray(i).worldToIndex(v));
        bool equal = want.size() == count;
        for (size_t k = 0; equal && k < count; ++k) {
            const double d = std::fabs(times[k] - want[k] * dx) / dx;
            dt = std::max(dt, d);
            equal = d <= 1e-4;
        }
        if (!equal && shown++ < 3)
            std::printf("  %s: ray %zu: %zu crossings, OpenVDB's search %zu\n", what.c_str(), i,
                        count, want.size());
        same += equal;
        if (radius <= 0) continue;
        // The analytic sphere: |o + t d - c| = R for t > 0.
        const Vec3d o(first.o[i].data()), d(first.d[i].data()), rel = o - center;
        const double b = rel.dot(d), c2 = rel.lengthSqr() - radius * radius, disc = b * b - c2;
        const double closest = std::sqrt(std::max(0.0, rel.lengthSqr() - b * b));
        if (std::fabs(closest - radius) < dx || std::fabs(rel.length() - radius) < dx) continue;
        std::vector<double> roots;
        if (disc > 0) {
            for (double t : {-b - std::sqrt(disc), -b + std::sqrt(disc)})
                if (t > 0) roots.push_back(t);
        }
        ++counted;
        if (roots.size() != count) {
            if (countBad++ < 3)
                std::printf("  %s: ray %zu: %zu crossings, the sphere has %zu\n", what.c_str(),
                            i, count, roots.size());
            continue;
        }
        for (size_t k = 0; k < count; ++k)
            worst = std::max(worst, std::fabs(times[k] - roots[k]) / dx);
    }
    std::printf("  %s: %zu rays, %ld crossings; first/last = nearest/farthest on %ld; equal "
                "to OpenVDB's restarted search on %ld (max |dt| %.2e voxel)",
                what.c_str(), n, total, ends, same, dt);
    if (radius > 0)
        std::printf("; %ld away from tangents against the analytic sphere: %ld counts differ, "
                    "max |t - root| %.3f voxel (the linear search's own error)",
                    counted, countBad, worst);
    std::printf("\n");
    check(ends == long(n), what + ": first and last crossings are the nearest and farthest");
    check(same == long(n), what + ": OpenVDB's crossings, one after another");
    check(countBad == 0, what + ": as many crossings as the analytic sphere");
}

// ------------------------------------------------------------------------------------
// Level-set cases

const Vec3d kCenter(3.2, -1.7, 0.4);
constexpr double kRadius = 50, kDx = 0.5;

TOOLS_TEST("ray/sphere")
{
    auto v = openvdb::tools::createLevelSetSphere<FloatGrid>(float(kRadius), kCenter, float(kDx));
    oxvdb_grid_f32* g = copyLevelSet(*v);
    const Rays rays = makeRays(*v, kRays, 1601);
    worldCase("sphere r=50 dx=0.5", *v, g, rays);
    indexCase("sphere, index rays", *v, g, rays);
    farthestCase("sphere, farthest", *v, g, rays);
    crossingsCase("sphere, all crossings", *v, g, rays, 20000, kCenter, kRadius);
    oxvdb_grid_f32_free(g);
}

// The analytic distance to a torus (major radius R, minor r, axis z tilted by 30 degrees
// about x, centred at the origin) sampled into a band of `hw` voxels, then flood-filled.
FloatGrid::Ptr torus(double R, double r, double dx, double hw)
{
    auto g = FloatGrid::create(float(hw * dx));
    g->setTransform(openvdb::math::Transform::createLinearTransform(dx));
    g->setGridClass(openvdb::GRID_LEVEL_SET);
    const double a = openvdb::math::pi<double>() / 6, ca = std::cos(a), sa = std::sin(a);
    const int e = int(std::ceil((R + r) / dx + hw + 1));
    auto acc = g->getAccessor();
    for (int i = -e; i <= e; ++i)
        for (int j = -e; j <= e; ++j)
            for (int k = -e; k <= e; ++k) {
                const Vec3d p = g->indexToWorld(Coord(i, j, k));
                const double y = ca * p.y() - sa * p.z(), z = sa * p.y() + ca * p.z();
                const double q = std::sqrt(p.x() * p.x() + y * y) - R;
                const double d = std::sqrt(q * q + z * z) - r;
                if (std::fabs(d) < hw * dx) acc.setValue(Coord(i, j, k), float(d));
            }
    openvdb::tools::signedFloodFill(g->tree());
    return g;
}

TOOLS_TEST("ray/torus")
{
    auto v = torus(12, 4, 0.4, 3);
    oxvdb_grid_f32* g = copyLevelSet(*v);
    compareGrids<TF32>("torus copy", g, *v, 0.0);
    const Rays rays = makeRays(*v, kRays, 1602);
    worldCase("torus R=12 r=4 dx=0.4", *v, g, rays);
    worldCase<2>("torus, 2 iterations", *v, g, rays);
    farthestCase("torus, farthest", *v, g, rays);
    crossingsCase("torus, all crossings", *v, g, rays, 20000, Vec3d(0, 0, 0), 0);
    oxvdb_grid_f32_free(g);
}

TOOLS_TEST("ray/csg")
{
    using openvdb::tools::createLevelSetSphere;
    auto a = createLevelSetSphere<FloatGrid>(20.f, Vec3d(0, 0, 0), 0.5f);
    auto b = createLevelSetSphere<FloatGrid>(15.f, Vec3d(14, 5, -3), 0.5f);
    auto c = createLevelSetSphere<FloatGrid>(9.f, Vec3d(-10, 6, 4), 0.5f);
    oxvdb_grid_f32* oa = copyLevelSet(*a);
    oxvdb_grid_f32* ob = copyLevelSet(*b);
    oxvdb_grid_f32* oc = copyLevelSet(*c);
    openvdb::tools::csgUnion(*a, *b);
    openvdb::tools::csgDifference(*a, *c);
    okStatus(oxvdb_grid_f32_csg(oa, ob, OXVDB_CSG_UNION), "csg union");
    okStatus(oxvdb_grid_f32_csg(oa, oc, OXVDB_CSG_DIFFERENCE), "csg difference");
    compareGrids<TF32>("csg (a | b) - c", oa, *a, 0.0);
    const Rays rays = makeRays(*a, kRays, 1603);
    worldCase("csg (a | b) - c", *a, oa, rays);
    farthestCase("csg, farthest", *a, oa, rays);
    for (auto* g : {oa, ob, oc}) oxvdb_grid_f32_free(g);
}

TOOLS_TEST("ray/file")
{
    const std::string path = fmt("/tmp/oxvdb_ray_%d.vdb", int(getpid()));
    {
        auto v = openvdb::tools::createLevelSetPlatonic<FloatGrid>(12, 20.f, Vec3d(1, 2, 3),
                                                                  0.5f, 3.f);
        v->setName("dodecahedron");
        v->transform().postTranslate(Vec3d(0.25, -0.3, 0.7));
        openvdb::io::File f(path);
        f.write({v});
        f.close();
    }
    openvdb::io::File f(path);
    f.open();
    auto v = openvdb::gridPtrCast<FloatGrid>(f.readGrid("dodecahedron"));
    f.close();
    oxvdb_file* file = nullptr;
    oxvdb_grid_f32* g = nullptr;
    if (okStatus(oxvdb_file_open(path.c_str(), &file), "file open") &&
        okStatus(oxvdb_file_read_grid_f32_by_name(file, "dodecahedron", &g), "read grid")) {
        compareGrids<TF32>("dodecahedron read", g, *v, 0.0);
        const Rays rays = makeRays(*v, kRays, 1604);
        worldCase("dodecahedron from a .vdb file", *v, g, rays);
    }
    oxvdb_grid_f32_free(g);
    oxvdb_file_free(file);
    std::remove(path.c_str());
}

// ------------------------------------------------------------------------------------
// Volume spans

void spansCase(const std::string& what, const FloatGrid& v, oxvdb_grid_f32* g,
               const Rays& world)
{
    const size_t n = world.size();
    Rays index;
    const auto map = v.transform().baseMap();
    for (size_t i = 0; i < n; ++i) {
        const Vec3d o = v.worldToIndex(Vec3d(world.o[i].data()));
        const Vec3d d = map->applyInverseJacobian(Vec3d(world.d[i].data()));
        index.o.push_back({o.x(), o.y(), o.z()});
        index.d.push_back({d.x(), d.y(), d.z()});
    }
    for (uint32_t dilation : {0u, 1u}) {
        openvdb::tools::VolumeRayIntersector<FloatGrid> inter(v, int(dilation));
        for (uint32_t space : {uint32_t(OXVDB_RAY_INDEX), uint32_t(OXVDB_RAY_WORLD)}) {
            const Rays& rays = space == OXVDB_RAY_INDEX ? index : world;
            std::vector<size_t> offsets(n + 1);
            const std::string name = fmt("%s, dilation %u, %s rays", what.c_str(), dilation,
                                         space == OXVDB_RAY_INDEX ? "index" : "world");
            oxvdb_status s = oxvdb_grid_f32_volume_spans(g, space, dilation, n, rows(rays.o),
                                                         rows(rays.d), nullptr, 0,
                                                         offsets.data());
            if (s != OXVDB_STATUS_BUFFER_TOO_SMALL && !okStatus(s, name)) continue;
            std::vector<Span> spans(offsets[n]);
            if (!okStatus(oxvdb_grid_f32_volume_spans(g, space, dilation, n, rows(rays.o),
                                                      rows(rays.d), rows(spans),
                                                      spans.size(), offsets.data()),
                          name))
                continue;
            long total = 0, countBad = 0, timeBad = 0, withSpans = 0;
            double worst = 0;
            std::vector<RayT::TimeSpan> hits;
            for (size_t i = 0; i < n; ++i) {
                hits.clear();
                const RayT r = rays.ray(i);
                const bool in = space == OXVDB_RAY_INDEX ? inter.setIndexRay(r)
                                                         : inter.setWorldRay(r);
                if (in) inter.hits(hits);
                const double len =
                    space == OXVDB_RAY_INDEX ? 1.0 : map->applyInverseJacobian(r.dir()).length();
                const size_t got = offsets[i + 1] - offsets[i];
                total += long(hits.size());
                withSpans += !hits.empty();
                if (got != hits.size()) {
                    if (countBad++ < 3)
                        std::printf("  %s: ray %zu: %zu spans, OpenVDB %zu\n", name.c_str(), i,
                                    got, hits.size());
                    continue;
                }
                for (size_t k = 0; k < got; ++k) {
                    const auto& o = spans[offsets[i] + k];
                    const double w0 = hits[k].t0 / len, w1 = hits[k].t1 / len;
                    if (space == OXVDB_RAY_INDEX) {
                        if (o[0] != w0 || o[1] != w1) ++timeBad;
                    } else {
                        const double e = std::max(std::fabs(o[0] - w0) / std::max(1.0, std::fabs(w0)),
                                                  std::fabs(o[1] - w1) / std::max(1.0, std::fabs(w1)));
                        worst = std::max(worst, e);
                        if (e > 1e-12) ++timeBad;
                    }
                }
            }
            std::printf("  %s: %zu rays (%ld with spans), %ld spans; %ld counts differ, %ld "
                        "times differ%s\n",
                        name.c_str(), n, withSpans, total, countBad, timeBad,
                        space == OXVDB_RAY_INDEX ? " (bit for bit)"
                                                 : fmt(" (max relative %.1e)", worst).c_str());
            check(withSpans > long(n) / 10, name + ": a tenth of the rays have spans");
            check(countBad == 0 && timeBad == 0 && long(offsets[n]) == total,
                  name + ": the spans of OpenVDB's hits");
        }
    }
}

TOOLS_TEST("ray/volume fog sphere")
{
    auto v = openvdb::tools::createLevelSetSphere<FloatGrid>(float(kRadius), kCenter, float(kDx));
    openvdb::tools::sdfToFogVolume(*v);
    oxvdb_grid_f32* g = toOxvdb<TF32>(*v);
    spansCase("fog sphere", *v, g, makeRays(*v, 20000, 1605));
    oxvdb_grid_f32_free(g);
}

TOOLS_TEST("ray/volume scattered")
{
    auto v = FloatGrid::create(0.f);
    v->setTransform(openvdb::math::Transform::createLinearTransform(0.5));
    v->transform().postTranslate(Vec3d(0.3, -0.2, 1.1));
    Rng r(1606);
    auto& tree = v->tree();
    for (int i = 0; i < 3000; ++i) // scattered voxels: leaves
        tree.setValueOn(Coord(int(r.range(-300, 300)), int(r.range(-300, 300)),
                              int(r.range(-300, 300))), 1.f);
    for (int i = 0; i < 300; ++i) // active tiles of 8^3 (level 1) and 128^3 (level 2)
        tree.addTile(1, Coord(int(r.range(-300, 300)), int(r.range(-300, 300)),
                              int(r.range(-300, 300))), 2.f, true);
    for (int i = 0; i < 3; ++i)
        tree.addTile(2, Coord(int(r.range(-600, 600)), int(r.range(-600, 600)),
                              int(r.range(-600, 600))), 3.f, true);
    tree.addTile(3, Coord(4096, 0, -4096), 4.f, true); // a root tile
    tree.addTile(1, Coord(40, 40, 40), 5.f, false);    // inactive: not a span
    oxvdb_grid_f32* g = toOxvdb<TF32>(*v);
    compareGrids<TF32>("scattered copy", g, *v, 0.0);
    // Rays through the box of the leaves and the small tiles, and a tenth through the
    // whole active box (the root tile).
    Rays rays = makeRays(*v, 18000, 1607, CoordBBox(Coord(-640), Coord(767)));
    const Rays all = makeRays(*v, 2000, 1608);
    rays.o.insert(rays.o.end(), all.o.begin(), all.o.end());
    rays.d.insert(rays.d.end(), all.d.begin(), all.d.end());
    spansCase("scattered leaves and tiles", *v, g, rays);
    oxvdb_grid_f32_free(g);
}

} // namespace
