// OpenVDB's level-set tools and its level-set ray tracer compiled in the harness
// (openvdb_local.cpp and openvdb_local_ray.cpp, built into build/libovlocal.so with the
// harness's own flags), beside the copies Debian's libopenvdb.so carries pre-instantiated
// for generic x86-64. Each function runs one tool exactly as bench_compare.cpp's library
// side calls it.
#pragma once
#include <openvdb/openvdb.h>

namespace openvdb {
OPENVDB_USE_VERSION_NAMESPACE
namespace OPENVDB_VERSION_NAME {
namespace tools {
class BaseShader;
class BaseCamera;
}  // namespace tools
}  // namespace OPENVDB_VERSION_NAME
}  // namespace openvdb

extern "C" {
/// tools::createLevelSetSphere<FloatGrid>(radius, centre, voxel size, half width).
void ovl_level_set_sphere(openvdb::FloatGrid::Ptr* out, float radius, const openvdb::Vec3f* center,
                          float voxel_size, float half_width);
/// tools::volumeToMesh(grid, points, triangles, quads, 0, adaptivity, true): the counts of
/// points, triangles and quads.
void ovl_volume_to_mesh(const openvdb::FloatGrid* grid, double adaptivity, size_t counts[3]);
/// tools::fogToSdf(fog, isovalue, 1): fast sweeping, one iteration of 8 sweeps.
void ovl_fog_to_sdf(openvdb::FloatGrid::Ptr* out, const openvdb::FloatGrid* fog, float isovalue);
/// tools::signedFloodFill(tree).
void ovl_signed_flood_fill(openvdb::FloatTree* tree);
/// tools::csgUnion(a, b).
void ovl_csg_union(openvdb::FloatGrid* a, openvdb::FloatGrid* b);
/// tools::dilateActiveValues(tree, iterations, NN_FACE_EDGE_VERTEX, IGNORE_TILES).
void ovl_dilate(openvdb::FloatTree* tree, int iterations);
/// tools::gradient(grid).
void ovl_gradient(openvdb::Vec3SGrid::Ptr* out, const openvdb::FloatGrid* grid);
/// tools::meanCurvature(grid).
void ovl_mean_curvature(openvdb::FloatGrid::Ptr* out, const openvdb::FloatGrid* grid);
/// LevelSetTracker(grid).normalize() in its default state (HJWENO5, TVD-RK1, 3 steps).
void ovl_level_set_normalize(openvdb::FloatGrid* grid);
/// LevelSetTracker(grid).track() in its default state.
void ovl_level_set_track(openvdb::FloatGrid* grid);
/// LevelSetAdvection<FloatGrid>(grid, EnrightField<float>()).advect(t0, t1) in its default
/// state (HJWENO5, TVD-RK2); returns the sub-steps.
size_t ovl_level_set_advect_enright(openvdb::FloatGrid* grid, float t0, float t1);
/// tools::LevelSetMeasure<FloatGrid>(grid): area(true) + volume(true), one pass.
double ovl_level_set_measure(const openvdb::FloatGrid* grid);
/// LevelSetFilter<FloatGrid>(grid) in its default state: op 0 mean(width), 1 gaussian(width),
/// 2 median(width), 3 offset(offset).
void ovl_level_set_filter(openvdb::FloatGrid* grid, int op, int width, float offset);
/// tools::rayTrace(grid, shader, camera): one sample per pixel, threaded (openvdb_local_ray.cpp).
void ovl_ray_trace(const openvdb::FloatGrid* grid, const openvdb::tools::BaseShader* shader,
                   openvdb::tools::BaseCamera* camera);
/// tools::copyToDense(grid, Dense<float, LayoutZYX>(bbox, data)), threaded.
void ovl_copy_to_dense(const openvdb::FloatGrid* grid, const openvdb::CoordBBox* bbox, float* data);
/// tools::sdfToFogVolume(grid) with its default cutoff.
void ovl_sdf_to_fog(openvdb::FloatGrid* grid);
/// tools::doResampleToMatch<BoxSampler>(in, out): `out` (empty, with the target
/// transform) receives `in` resampled (its GridTransformer, threaded).
void ovl_resample_box(const openvdb::FloatGrid* in, openvdb::FloatGrid* out);
/// tools::meshToLevelSet<FloatGrid>(linear transform of voxel_size, points, quads, 3).
void ovl_mesh_to_level_set(openvdb::FloatGrid::Ptr* out, const std::vector<openvdb::Vec3s>* points,
                           const std::vector<openvdb::Vec4I>* quads, double voxel_size);
}

/// Particles of the particles_to_ls row as tools::ParticlesToLevelSet reads them:
/// positions and radii in world units (float arrays of `n`).
struct OvlParticles {
    using PosType = openvdb::Vec3R;
    const float (*pos)[3];
    const float* radii;
    size_t n;
    size_t size() const { return n; }
    void getPos(size_t i, openvdb::Vec3R& xyz) const { xyz = openvdb::Vec3R(pos[i][0], pos[i][1], pos[i][2]); }
    void getPosRad(size_t i, openvdb::Vec3R& xyz, openvdb::Real& rad) const {
        getPos(i, xyz);
        rad = radii[i];
    }
};
extern "C" {
/// tools::particlesToSdf(particles, grid) into createLevelSet<FloatGrid>(voxel_size,
/// half_width): ParticlesToLevelSet::rasterizeSpheres (a radius per particle), then
/// pruneLevelSet.
void ovl_particles_to_level_set(openvdb::FloatGrid::Ptr* out, const OvlParticles* particles,
                                double voxel_size, double half_width);
}
