// Particles to a level set against OpenVDB 10.0.1's tools::ParticlesToLevelSet, as
// particlesToSdf and particleTrailsToSdf run it (rasterize, then pruneLevelSet), on the
// same fixed-seed particles: one radius for all, a radius per particle (some under the
// 1.5-voxel minimum, some over the 100-voxel maximum, some of tens of voxels), a radius
// scale, other minimum and maximum radii, trails with velocities (some at rest) and a
// velocity scale, float and double grids.
//
// oxvdb evaluates OpenVDB's arithmetic in the same order, and its union is a minimum,
// so the grids must be equal: the same topology (leaves, tiles, states) and every value
// with the same bits (compareGrids with tolerance 0, and a bit count), the same sign
// everywhere, and the same counts of particles left out. OpenVDB runs at 1 and at 2 TBB
// threads; its grid must not depend on that (oxvdb's own 1- and 2-thread identity is a
// unit test in src/tools/particles_to_level_set.rs). OpenVDB's counts are compared at 1
// thread only: with 2, Raster::operator() writes each body's running count to the
// parent and join() never updates it, so 10.0.1 reports the count of one body (the
// counts are also checked against the radii directly).
#include "bridge.h"

#include <openvdb/tools/ParticlesToLevelSet.h>
#include <openvdb/tools/Prune.h>

#include <tbb/global_control.h>

using namespace tools;

namespace {

template <class T> struct P2L;
template <> struct P2L<TF32> {
    static constexpr auto run = &oxvdb_particles_to_level_set_f32;
};
template <> struct P2L<TF64> {
    static constexpr auto run = &oxvdb_particles_to_level_set_f64;
};

// Particles as OpenVDB's ParticleList interface reads them: radius (per particle or the
// one radius) times the radius scale, velocity times the velocity scale, in double.
struct ParticleList {
    using PosType = openvdb::Vec3R;
    const std::vector<openvdb::Vec3f>& pos;
    const std::vector<float>* radii; // null: `radius` for every particle
    const std::vector<openvdb::Vec3f>& vel;
    double radius, radiusScale, velocityScale;

    size_t size() const { return pos.size(); }
    void getPos(size_t n, openvdb::Vec3R& xyz) const { xyz = openvdb::Vec3R(pos[n]); }
    void getPosRad(size_t n, openvdb::Vec3R& xyz, openvdb::Real& rad) const
    {
        xyz = openvdb::Vec3R(pos[n]);
        rad = (radii ? double((*radii)[n]) : radius) * radiusScale;
    }
    void getPosRadVel(size_t n, openvdb::Vec3R& xyz, openvdb::Real& rad,
                      openvdb::Vec3R& v) const
    {
        getPosRad(n, xyz, rad);
        v = openvdb::Vec3R(vel[n]) * velocityScale;
    }
};

struct Case {
    const char* name;
    uint64_t seed;
    size_t n;
    double box;       // positions uniform in [-box, box]^3, world units
    bool perParticle; // radii per particle (else one radius)
    double dx, half, radius, radiusScale, minR, maxR;
    bool trails;
    double delta, velocityScale;
};

constexpr double kMinR = 1.5, kMaxR = 100.0; // OpenVDB's defaults

// The particles of a case: a fixed seed; radii in voxels mostly 2-4, 10% under the
// minimum (0 to 1.4), 4% of 10-30 voxels, 2% over the maximum (105-120); velocities up
// to 30 voxels per axis, one in ten at rest.
struct Cloud {
    std::vector<openvdb::Vec3f> pos, vel;
    std::vector<float> radii;
};
Cloud makeCloud(const Case& c)
{
    Rng r(c.seed);
    auto u = [&](double lo, double hi) {
        return lo + (hi - lo) * (double(r.next() >> 11) * (1.0 / 9007199254740992.0));
    };
    Cloud cl;
    for (size_t i = 0; i < c.n; ++i) {
        cl.pos.emplace_back(float(u(-c.box, c.box)), float(u(-c.box, c.box)),
                            float(u(-c.box, c.box)));
        const double k = u(0, 1);
        const double vox = k < 0.10 ? u(0, 1.4) : k < 0.14 ? u(10, 30) : k < 0.16 ? u(105, 120)
                                                                            : u(2, 4);
        cl.radii.push_back(float(vox * c.dx));
        const double s = r.below(10) == 0 ? 0.0 : 30.0 * c.dx;
        cl.vel.emplace_back(float(u(-s, s)), float(u(-s, s)), float(u(-s, s)));
    }
    return cl;
}

// OpenVDB's level set of the case, with its counts of particles left out.
template <class VGrid>
typename VGrid::Ptr vdbLevelSet(const Case& c, const ParticleList& list, size_t& small,
                                size_t& large)
{
    auto grid = openvdb::createLevelSet<VGrid>(c.dx, c.half);
    openvdb::tools::ParticlesToLevelSet<VGrid> p2ls(*grid);
    p2ls.setRmin(c.minR);
    p2ls.setRmax(c.maxR);
    if (c.trails) p2ls.rasterizeTrails(list, c.delta);
    else if (list.radii) p2ls.rasterizeSpheres(list);
    else p2ls.rasterizeSpheres(list, c.radius * c.radiusScale);
    openvdb::tools::pruneLevelSet(grid->tree());
    small = p2ls.getMinCount();
    large = p2ls.getMaxCount();
    return grid;
}

// The figures of oxvdb's grid against OpenVDB's: active voxels in common, value
// differences in voxels over them (and how many differ in their bits), and the signs
// of both at every voxel active on either side.
template <class T>
void figures(const std::string& what, typename T::Grid* g, const typename T::VGrid& v,
             double dx)
{
    typename T::Acc* acc = nullptr;
    if (!okStatus(T::acc_new(g, &acc), what + " accessor")) return;
    auto vacc = v.getConstAccessor();
    uint64_t common = 0, onlyVdb = 0, bits = 0, signs = 0, signBad = 0, oxActive = 0;
    double worst = 0, sum = 0;
    auto sameSign = [](double a, double b) { return (a < 0) == (b < 0); };
    for (auto it = v.tree().cbeginValueOn(); it; ++it) {
        typename T::CV val{};
        bool on = false;
        T::acc_probe(acc, oc(it.getCoord()), &val, &on);
        const typename T::CV want = T::toC(*it);
        ++signs;
        signBad += !sameSign(double(val), double(want));
        if (!on) {
            ++onlyVdb;
            continue;
        }
        ++common;
        const double d = std::fabs(double(val) - double(want)) / dx;
        worst = std::max(worst, d);
        sum += d;
        bits += std::memcmp(&val, &want, sizeof val) != 0;
    }
    typename T::Iter* iter = nullptr;
    if (okStatus(T::it_new(g, OXVDB_VALUE_FILTER_ON, &iter), what + " iter")) {
        typename T::Item item;
        bool found = true;
        while (T::it_next(iter, &item, &found) == OXVDB_STATUS_OK && found) {
            ++oxActive;
            const Coord c(item.coord.x, item.coord.y, item.coord.z);
            if (vacc.isValueOn(c)) continue;
            ++signs;
            signBad += !sameSign(double(item.value), double(vacc.getValue(c)));
        }
        T::it_free(iter);
    }
    T::acc_free(acc);
    const uint64_t onlyOx = oxActive - common;
    std::printf("  %s: %" PRIu64 " active in common (%" PRIu64 " only OpenVDB, %" PRIu64
                " only oxvdb), max |diff| %.3g voxel, mean %.3g, %" PRIu64
                " differ in bits, signs agree at %" PRIu64 " of %" PRIu64 "\n",
                what.c_str(), common, onlyVdb, onlyOx, worst, common ? sum / common : 0.0, bits,
                signs - signBad, signs);
    check(common > 1000, what + ": a non-trivial band");
    check(onlyVdb == 0 && onlyOx == 0, what + ": the same active voxels");
    check(worst == 0 && bits == 0, what + ": every common value with OpenVDB's bits");
    check(signBad == 0, what + ": the same signs");
}

template <class T>
void particleCase(const Case& c)
{
    using VGrid = typename T::VGrid;
    const std::string what = fmt("particles %s %s", c.name, T::name);
    const Cloud cl = makeCloud(c);
    const ParticleList list{cl.pos, c.perParticle ? &cl.radii : nullptr, cl.vel, c.radius,
                            c.radiusScale, c.velocityScale};

    // The counts from the radii directly.
    size_t wantSmall = 0, wantLarge = 0;
    for (size_t i = 0; i < c.n; ++i) {
        openvdb::Vec3R p;
        openvdb::Real rad;
        list.getPosRad(i, p, rad);
        const double R = c.perParticle || c.trails ? (1 / c.dx) * rad : rad / c.dx;
        wantSmall += R < c.minR;
        wantLarge += R >= c.minR && R > c.maxR;
    }

    oxvdb_particles_options o;
    okStatus(oxvdb_particles_options_default(&o), what + " options_default");
    o.half_width = c.half;
    o.radius = c.radius;
    o.radius_scale = c.radiusScale;
    o.min_radius = c.minR;
    o.max_radius = c.maxR;
    o.trails = c.trails;
    o.trail_delta = c.delta;
    o.velocity_scale = c.velocityScale;
    static_assert(sizeof(openvdb::Vec3f) == 3 * sizeof(float), "packed Vec3f");
    const auto* pos = reinterpret_cast<const float(*)[3]>(cl.pos.data());
    const auto* vel = reinterpret_cast<const float(*)[3]>(cl.vel.data());
    typename T::Grid* g = nullptr;
    oxvdb_particles_report rep{};
    if (!okStatus(P2L<T>::run(pos, c.perParticle ? cl.radii.data() : nullptr,
                              c.trails ? vel : nullptr, c.n, c.dx, &o, &g, &rep),
                  what))
        return;
    check(rep.too_small == wantSmall && rep.too_large == wantLarge &&
              rep.rasterized == c.n - wantSmall - wantLarge,
          fmt("%s: oxvdb left out %" PRIu64 " small, %" PRIu64 " large; the radii say %zu, %zu",
              what.c_str(), rep.too_small, rep.too_large, wantSmall, wantLarge));

    for (int threads : {1, 2}) {
        tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
        size_t small = 0, large = 0;
        auto vdb = vdbLevelSet<VGrid>(c, list, small, large);
        const std::string at = fmt("%s (OpenVDB at %d threads)", what.c_str(), threads);
        if (threads == 1)
            check(small == rep.too_small && large == rep.too_large,
                  fmt("%s: OpenVDB left out %zu small, %zu large", at.c_str(), small, large));
        compareGrids<T>(at, g, *vdb, 0.0);
        if (threads == 1) figures<T>(at, g, *vdb, c.dx);
    }
    T::grid_free(g);
}

// name, seed, n, box, per particle, dx, half width, radius, radius scale, min, max,
// trails, delta, velocity scale
const Case kCases[] = {
    {"one-radius", 1, 4000, 6.0, false, 0.1, 3.0, 0.25, 1.0, kMinR, kMaxR, false, 1, 1},
    {"radii", 2, 3000, 8.0, true, 0.1, 3.0, 0, 1.0, kMinR, kMaxR, false, 1, 1},
    {"radius-scale", 3, 3000, 5.0, true, 0.07, 4.0, 0, 1.7, kMinR, kMaxR, false, 1, 1},
    {"min-max", 4, 3000, 8.0, true, 0.1, 2.5, 0, 1.0, 2.5, 6.0, false, 1, 1},
    {"trails", 5, 1500, 8.0, true, 0.1, 3.0, 0, 1.0, kMinR, kMaxR, true, 1.0, 1.0},
    {"trails-one-radius", 6, 1500, 8.0, false, 0.25, 3.0, 0.8, 1.0, 2.0, kMaxR, true, 0.5,
     0.6},
};

TOOLS_TEST("particles/level-set")
{
    for (const Case& c : kCases) particleCase<TF32>(c);
    particleCase<TF64>(kCases[1]);
    particleCase<TF64>(kCases[4]);
}

// One radius for all out of range: every particle is counted, the grid is empty (both
// sides, the same counts).
TOOLS_TEST("particles/limits")
{
    for (double radius : {0.14, 10.5}) {
        Case c{"limit", 7, 500, 4.0, false, 0.1, 3.0, radius, 1.0, kMinR, kMaxR, false, 1, 1};
        const Cloud cl = makeCloud(c);
        const ParticleList list{cl.pos, nullptr, cl.vel, c.radius, 1.0, 1.0};
        size_t small = 0, large = 0;
        auto vdb = vdbLevelSet<openvdb::FloatGrid>(c, list, small, large);
        oxvdb_particles_options o;
        oxvdb_particles_options_default(&o);
        o.radius = radius;
        oxvdb_grid_f32* g = nullptr;
        oxvdb_particles_report rep{};
        const std::string what = fmt("particles radius %g", radius);
        if (!okStatus(oxvdb_particles_to_level_set_f32(
                          reinterpret_cast<const float(*)[3]>(cl.pos.data()), nullptr, nullptr,
                          c.n, c.dx, &o, &g, &rep),
                      what))
            continue;
        check(rep.too_small == small && rep.too_large == large && small + large == c.n &&
                  rep.rasterized == 0,
              fmt("%s: oxvdb %" PRIu64 "/%" PRIu64 ", OpenVDB %zu/%zu", what.c_str(),
                  rep.too_small, rep.too_large, small, large));
        compareGrids<TF32>(what, g, *vdb, 0.0);
        oxvdb_grid_f32_free(g);
    }
}

} // namespace
