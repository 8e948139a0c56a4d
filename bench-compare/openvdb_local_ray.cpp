// OpenVDB's level-set ray tracer instantiated here, with the harness's compiler flags,
// instead of taken from libopenvdb.so's explicit instantiation of tools::rayTrace (built
// for generic x86-64), as openvdb_local.cpp does for the level-set tools. Its own
// translation unit, so that changing it does not recompile those. The intersector and
// the shaders are header-only and not instantiated by the library: bench_compare.cpp
// compiles them with these flags itself.
#include <openvdb/version.h>
#undef OPENVDB_USE_EXPLICIT_INSTANTIATION
#include <openvdb/openvdb.h>
#include <openvdb/tools/RayTracer.h>

#include "openvdb_local.h"

using namespace openvdb;

extern "C" {
void ovl_ray_trace(const FloatGrid* grid, const tools::BaseShader* shader,
                   tools::BaseCamera* camera) {
    tools::rayTrace(*grid, *shader, *camera);
}
}
