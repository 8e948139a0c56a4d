// The bridge itself: an OpenVDB grid copied into oxvdb compares equal, and a planted
// one-voxel change, a changed state and a changed tile are each caught.
#include "bridge.h"

#include <openvdb/tools/LevelSetSphere.h>

using namespace tools;

namespace {

// Runs `compareGrids` expecting a mismatch: counts one passing check when it is found.
template <class T>
void expectMismatch(const std::string& what, typename T::Grid* o, const typename T::VGrid& v)
{
    const long pass = g_pass, fail = g_fail;
    g_quiet = true;
    const bool same = compareGrids<T>(what, o, v, 0.0);
    g_quiet = false;
    g_pass = pass, g_fail = fail;
    check(!same, what + ": planted mismatch caught");
}

} // namespace

TOOLS_TEST("bridge/sphere_f32")
{
    auto sphere = openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(
        20.f, openvdb::Vec3f(-7.5f, 3.f, 130.f), 0.5f, 3.f);
    // An active upper-level tile and an inactive lower tile beside the band.
    sphere->tree().addTile(2, Coord(8192, -4096, 0), 1.25f, true);
    sphere->tree().addTile(1, Coord(-4096, 128, 256), -1.5f, false);
    TF32::Grid* g = toOxvdb<TF32>(*sphere);
    check(g != nullptr, "bridge: copy made");
    compareGrids<TF32>("bridge: sphere copied", g, *sphere, 0.0);
    // A value, a state, a tile: each must be caught.
    const Coord c = sphere->tree().cbeginLeaf()->offsetToGlobalCoord(17);
    float v = 0.f;
    bool on = false;
    okStatus(TF32::probe(g, oc(c), &v, &on), "probe");
    okStatus(TF32::set(g, oc(c), v + 1e-3f), "set");
    expectMismatch<TF32>("bridge: value +1e-3", g, *sphere);
    okStatus(TF32::set_only(g, oc(c), v), "set_only");
    if (!on) okStatus(TF32::set_active(g, oc(c), false), "set_active");
    compareGrids<TF32>("bridge: value restored", g, *sphere, 0.0);
    okStatus(TF32::set_active(g, oc(c), !on), "set_active");
    expectMismatch<TF32>("bridge: state flipped", g, *sphere);
    okStatus(TF32::set_active(g, oc(c), on), "set_active");
    okStatus(TF32::add_tile(g, 1, oxvdb_coord{-4096, 128, 256}, -1.5f, true), "add_tile");
    expectMismatch<TF32>("bridge: tile activated", g, *sphere);
    TF32::grid_free(g);
}

TOOLS_TEST("bridge/types")
{
    openvdb::Int32Grid i(7);
    i.tree().setValue(Coord(-1, 2, -3), 9);
    i.tree().setValueOff(Coord(100, 2, 3), -4);
    i.tree().addTile(1, Coord(1024, 0, 0), 3, true);
    TI32::Grid* gi = toOxvdb<TI32>(i);
    compareGrids<TI32>("bridge: int32", gi, i, 0.0);
    TI32::grid_free(gi);
    // A leaf holding only inactive background values is copied too.
    openvdb::FloatGrid f(2.f);
    f.tree().setValueOff(Coord(-40, 40, 4000), 2.f);
    TF32::Grid* gf = toOxvdb<TF32>(f);
    compareGrids<TF32>("bridge: background-only leaf", gf, f, 0.0);
    TF32::grid_free(gf);
    openvdb::Vec3SGrid w(openvdb::Vec3s(0, 0, 1));
    w.tree().setValue(Coord(5, -6, 7), openvdb::Vec3s(1, 2, 3));
    TVec3::Grid* gw = toOxvdb<TVec3>(w);
    compareGrids<TVec3>("bridge: vec3f", gw, w, 0.0);
    TVec3::grid_free(gw);
    openvdb::MaskGrid m(false);
    m.tree().setValue(Coord(-9, 9, -9), true);
    m.tree().addTile(2, Coord(0, 4096, 0), true, true);
    TMask::Grid* gm = toOxvdb<TMask>(m);
    compareGrids<TMask>("bridge: mask", gm, m, 0.0);
    TMask::grid_free(gm);
}
