// OpenVDB's level-set tools instantiated here, with the harness's compiler flags
// (-O3 -march=native), instead of taken from libopenvdb.so's explicit instantiations
// (built for generic x86-64). Undefining OPENVDB_USE_EXPLICIT_INSTANTIATION after
// version.h removes the headers' `extern template` declarations, so every template
// these tools use is compiled in this translation unit. Linked as its own shared object
// with a version script that keeps only ovl_* global, so these copies never interpose
// on, or get interposed by, the library's.
#include <openvdb/version.h>
#undef OPENVDB_USE_EXPLICIT_INSTANTIATION
#include <openvdb/openvdb.h>
#include <openvdb/tools/Composite.h>
#include <openvdb/tools/FastSweeping.h>
#include <openvdb/tools/Dense.h>
#include <openvdb/tools/GridTransformer.h>
#include <openvdb/tools/GridOperators.h>
#include <openvdb/tools/LevelSetFilter.h>
#include <openvdb/tools/LevelSetAdvect.h>
#include <openvdb/tools/LevelSetMeasure.h>
#include <openvdb/tools/LevelSetSphere.h>
#include <openvdb/tools/LevelSetTracker.h>
#include <openvdb/tools/LevelSetUtil.h>
#include <openvdb/tools/MeshToVolume.h>
#include <openvdb/tools/Morphology.h>
#include <openvdb/tools/ParticlesToLevelSet.h>
#include <openvdb/tools/SignedFloodFill.h>
#include <openvdb/tools/VolumeToMesh.h>

#include "openvdb_local.h"

using namespace openvdb;

extern "C" {
void ovl_volume_to_mesh(const FloatGrid* grid, double adaptivity, size_t counts[3]) {
    std::vector<Vec3s> points;
    std::vector<Vec3I> triangles;
    std::vector<Vec4I> quads;
    tools::volumeToMesh(*grid, points, triangles, quads, 0.0, adaptivity, true);
    counts[0] = points.size();
    counts[1] = triangles.size();
    counts[2] = quads.size();
}
void ovl_fog_to_sdf(FloatGrid::Ptr* out, const FloatGrid* fog, float isovalue) {
    *out = tools::fogToSdf(*fog, isovalue, 1);
}
void ovl_level_set_sphere(FloatGrid::Ptr* out, float radius, const Vec3f* center,
                          float voxel_size, float half_width) {
    *out = tools::createLevelSetSphere<FloatGrid>(radius, *center, voxel_size, half_width);
}
void ovl_signed_flood_fill(FloatTree* tree) { tools::signedFloodFill(*tree); }
void ovl_csg_union(FloatGrid* a, FloatGrid* b) { tools::csgUnion(*a, *b); }
void ovl_dilate(FloatTree* tree, int iterations) {
    tools::dilateActiveValues(*tree, iterations, tools::NN_FACE_EDGE_VERTEX, tools::IGNORE_TILES);
}
void ovl_gradient(Vec3SGrid::Ptr* out, const FloatGrid* grid) { *out = tools::gradient(*grid); }
void ovl_mean_curvature(FloatGrid::Ptr* out, const FloatGrid* grid) {
    *out = tools::meanCurvature(*grid);
}
void ovl_level_set_normalize(FloatGrid* grid) {
    tools::LevelSetTracker<FloatGrid> tracker(*grid);
    tracker.normalize();
}
void ovl_level_set_track(FloatGrid* grid) {
    tools::LevelSetTracker<FloatGrid> tracker(*grid);
    tracker.track();
}
void ovl_level_set_filter(FloatGrid* grid, int op, int width, float offset) {
    tools::LevelSetFilter<FloatGrid> f(*grid);
    if (op == 0) f.mean(width);
    else if (op == 1) f.gaussian(width);
    else if (op == 2) f.median(width);
    else f.offset(offset);
}
size_t ovl_level_set_advect_enright(FloatGrid* grid, float t0, float t1) {
    tools::LevelSetAdvection<FloatGrid> a(*grid, tools::EnrightField<float>());
    return a.advect(t0, t1);
}
double ovl_level_set_measure(const FloatGrid* grid) {
    tools::LevelSetMeasure<FloatGrid> m(*grid);
    return m.area(true) + m.volume(true);
}
// Conversions (issue 17, item 6).
void ovl_copy_to_dense(const FloatGrid* grid, const CoordBBox* bbox, float* data) {
    tools::Dense<float, tools::LayoutZYX> dense(*bbox, data);
    tools::copyToDense(*grid, dense);
}
void ovl_sdf_to_fog(FloatGrid* grid) { tools::sdfToFogVolume(*grid); }
void ovl_resample_box(const FloatGrid* in, FloatGrid* out) {
    util::NullInterrupter interrupt;
    tools::doResampleToMatch<tools::BoxSampler>(*in, *out, interrupt);
}
void ovl_mesh_to_level_set(FloatGrid::Ptr* out, const std::vector<Vec3s>* points,
                           const std::vector<Vec4I>* quads, double voxel_size) {
    *out = tools::meshToLevelSet<FloatGrid>(*math::Transform::createLinearTransform(voxel_size),
                                            *points, *quads, 3.f);
}
}
// Particles to a level set (issue 15).
extern "C" void ovl_particles_to_level_set(FloatGrid::Ptr* out, const OvlParticles* particles,
                                           double voxel_size, double half_width) {
    *out = createLevelSet<FloatGrid>(voxel_size, half_width);
    tools::particlesToSdf(*particles, **out);
}
