/*
 * oxvdb.h: the C API of oxvdb, VDB sparse volumes (OpenVDB-compatible index math).
 * Link with `pkg-config --cflags --libs oxvdb` or CMake `find_package(oxvdb)`.
 *
 * API CONVENTIONS
 *
 * Names. Every symbol starts with oxvdb_ (types, functions) or OXVDB_ (constants).
 *   Functions are oxvdb_<object>_<verb>. Objects come per value type: suffix
 *   f32 (float), f64 (double), i32 (int32_t), i64 (int64_t), bool, vec3f
 *   (oxvdb_vec3f) and mask (topology only), e.g. oxvdb_grid_f32_get.
 *
 * Arguments. The receiver comes first (const when the call only reads it), then
 *   inputs, then outputs named *_out. Outputs are written only when the call
 *   returns OXVDB_STATUS_OK (a few document exceptions: outputs they leave alone
 *   even then, e.g. *_out of a `found_out == false` result; the counts and offsets
 *   that the ray calls still write with OXVDB_STATUS_BUFFER_TOO_SMALL).
 *
 * Strings out. Functions that return a string copy it into a caller buffer:
 *   (char *buf, size_t capacity, size_t *len_out). *len_out receives the length in
 *   bytes without the NUL; with capacity >= length + 1 the string and a NUL are
 *   written to buf; capacity 0 (buf may be NULL) asks for the length only; a
 *   smaller capacity fails with OXVDB_STATUS_BUFFER_TOO_SMALL.
 *
 * Rule 1, pointers. Every pointer argument is NULL or valid for its documented
 *   use for the whole call; a NULL that the function needs fails with
 *   OXVDB_STATUS_NULL_POINTER. Arrays of n elements may be NULL when n == 0, and
 *   input and output arrays must not overlap. Strings are NUL-terminated UTF-8.
 *
 * Rule 2, handles. Grids, accessors, value iterators, leaf cursors, files,
 *   file writers and meshes are opaque handles: made by *_new (or *_clone,
 *   oxvdb_file_open, oxvdb_file_read_grid_*, oxvdb_grid_*_volume_to_mesh), owned by
 *   the caller, freed with the matching *_free.
 *   *_free(NULL) does nothing. A handle is never reused after *_free: a later
 *   call with it (including a second *_free, also one racing the first on another
 *   thread) fails with OXVDB_STATUS_FREED_HANDLE, a handle of another type with
 *   OXVDB_STATUS_WRONG_HANDLE_TYPE, and a pointer that is no handle, where its
 *   memory is readable, with OXVDB_STATUS_INVALID_HANDLE. (A handle points to a
 *   16-byte slot that is reused for later handles under a new generation, which
 *   the handle value carries in its top bits: see HEADER-INLINE ACCESSOR CALLS at
 *   the end. Memory stays bounded by the handles alive at once; a slot retires
 *   after 65,535 handles, so that no stale handle ever reaches a new object.)
 *   Accessors, iterators and cursors refer to their grid: once it is freed their
 *   calls fail with OXVDB_STATUS_FREED_HANDLE; free them with their own *_free.
 *   A file writer refers to the grids added to it in the same way (instances
 *   too: _add_instance_* adds a grid that shares the tree of one added before, as
 *   OpenVDB's instancing).
 *
 * Rule 3, threads. A function either reads or writes a grid, as its comment says.
 *   - Reads of one grid may run concurrently from many threads.
 *   - A write needs that nothing else uses that grid meanwhile: no other call on
 *     it, its accessors, iterators or cursors, on any thread.
 *   - An accessor, value iterator or leaf-cursor _next belongs to one thread at a
 *     time; give each thread its own accessor (a leaf cursor's _count and _at are
 *     reads and may be shared).
 *   - Different grids are independent.
 *   - Every call on a file (oxvdb_file) but _free may run concurrently with
 *     others on it. A file writer is written by _add_grid_*, _add_instance_* and
 *     the setters, and read by _write, which also reads the grids added to it.
 *
 * Rule 4, invalidation. Accessors stay valid across every change to their grid:
 *   every change to the grid's tree made other than through the accessor itself
 *   (the grid's functions, another accessor) bumps the grid's epoch, and an
 *   accessor whose cache predates it forgets the cache first.
 *   Value iterators, leaf cursors and the leaf views they give (pointers into the
 *   grid) are valid until the grid's tree is next changed (any set, fill, ...):
 *   after that the handles fail with OXVDB_STATUS_STALE, and old views must not be
 *   read. Metadata, name and transform changes do not invalidate them.
 *
 * Errors. Every function that can fail returns oxvdb_status (0 = OK; values are
 *   fixed forever). oxvdb_last_error_message() gives the calling thread's message
 *   for its most recent failure. A panic inside the library is caught and returns
 *   OXVDB_STATUS_PANIC; if it happened while changing a handle, that handle is
 *   poisoned: later calls fail with OXVDB_STATUS_POISONED; only *_free works.
 *
 * Values. A voxel has a value and an active state. Mask grids have no values: the
 *   value arguments of their functions are ignored, and the value a mask grid
 *   reports is the voxel's active state. Coordinates are signed 32-bit index space;
 *   boxes are inclusive (oxvdb_bbox).
 */


#ifndef OXVDB_H
#define OXVDB_H

/* Generated by cbindgen from src/capi; do not edit. Regenerate: make header */

#include <stdarg.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
/** The version of this header; oxvdb_version() gives the library's. */
#define OXVDB_VERSION_MAJOR 0
#define OXVDB_VERSION_MINOR 1
#define OXVDB_VERSION_PATCH 0

/** Voxels per leaf (8 x 8 x 8), and 64-bit words in a leaf's value mask. */
#define OXVDB_LEAF_VOXELS 512
#define OXVDB_LEAF_MASK_WORDS 8


/**
 * The result of every fallible function. The numeric values are fixed forever;
 * new codes are only ever appended. `oxvdb_last_error_message()` tells the detail.
 */
enum oxvdb_status
#if defined(__cplusplus) || __STDC_VERSION__ >= 202311L
  : uint32_t
#endif // defined(__cplusplus) || __STDC_VERSION__ >= 202311L
 {
  /**
   * Success.
   */
  OXVDB_STATUS_OK = 0,
  /**
   * A required pointer argument was NULL.
   */
  OXVDB_STATUS_NULL_POINTER = 1,
  /**
   * The pointer is not an oxvdb handle (its tag is unknown).
   */
  OXVDB_STATUS_INVALID_HANDLE = 2,
  /**
   * The handle is of another type than the function takes (e.g. a double grid passed
   * as a float grid, or an accessor passed as a grid).
   */
  OXVDB_STATUS_WRONG_HANDLE_TYPE = 3,
  /**
   * The handle (or the grid an accessor, iterator or cursor reads) was freed.
   */
  OXVDB_STATUS_FREED_HANDLE = 4,
  /**
   * An earlier call panicked while changing this handle; only `_free` works on it.
   */
  OXVDB_STATUS_POISONED = 5,
  /**
   * The call panicked (an internal error); nothing was returned.
   */
  OXVDB_STATUS_PANIC = 6,
  /**
   * An enum argument is outside its declared values.
   */
  OXVDB_STATUS_INVALID_ENUM = 7,
  /**
   * Another argument is invalid (a string that is not UTF-8, an array too large).
   */
  OXVDB_STATUS_INVALID_ARGUMENT = 8,
  /**
   * A bounding box with `min` above `max` on some axis.
   */
  OXVDB_STATUS_BAD_BBOX = 9,
  /**
   * A bounding box spanning more root-level regions than one operation may touch.
   */
  OXVDB_STATUS_BBOX_TOO_LARGE = 10,
  /**
   * A tree level above the root (valid: 0 = voxel or leaf, 1, 2, 3 = root).
   */
  OXVDB_STATUS_BAD_LEVEL = 11,
  /**
   * A transform that is not invertible or not finite.
   */
  OXVDB_STATUS_SINGULAR_TRANSFORM = 12,
  /**
   * No metadata under that key, or no grid of that name in the file.
   */
  OXVDB_STATUS_NOT_FOUND = 13,
  /**
   * The metadata under that key, or the grid read from a file, has another type.
   */
  OXVDB_STATUS_TYPE_MISMATCH = 14,
  /**
   * The grid was changed after this iterator or cursor was made; make a new one.
   */
  OXVDB_STATUS_STALE = 15,
  /**
   * An index past the end.
   */
  OXVDB_STATUS_OUT_OF_RANGE = 16,
  /**
   * A caller's string buffer is too small for the string and its NUL.
   */
  OXVDB_STATUS_BUFFER_TOO_SMALL = 17,
  /**
   * The operating system failed to open, read, write or rename a file (a missing
   * file, a missing directory, no permission, a full disk).
   */
  OXVDB_STATUS_IO = 18,
  /**
   * The file is not a VDB file, is truncated, or its data is inconsistent.
   */
  OXVDB_STATUS_CORRUPT_FILE = 19,
  /**
   * A valid VDB file with something this library does not read: a format version
   * outside 222 to 225, a grid type other than the seven value types in a [5,4,3]
   * tree, a non-linear transform, an unknown codec.
   */
  OXVDB_STATUS_UNSUPPORTED = 20,
};
#ifndef __cplusplus
#if __STDC_VERSION__ >= 202311L
typedef enum oxvdb_status oxvdb_status;
#else
typedef uint32_t oxvdb_status;
#endif // __STDC_VERSION__ >= 202311L
#endif // __cplusplus

/**
 * The result of a level-set check: OK, or the first check that failed (the numbering
 * of OpenVDB's `checkLevelSet`).
 */
enum oxvdb_level_set_issue
#if defined(__cplusplus) || __STDC_VERSION__ >= 202311L
  : uint32_t
#endif // defined(__cplusplus) || __STDC_VERSION__ >= 202311L
 {
  /**
   * Every check asked for passed.
   */
  OXVDB_LEVEL_SET_OK = 0,
  /**
   * Check 2: the grid class (metadata "class") is not "level set".
   */
  OXVDB_LEVEL_SET_NOT_LEVEL_SET_CLASS = 2,
  /**
   * Check 3: the voxels are not cubes.
   */
  OXVDB_LEVEL_SET_NON_UNIFORM_VOXELS = 3,
  /**
   * Check 4: the background is under 3 voxels.
   */
  OXVDB_LEVEL_SET_NARROW_BACKGROUND = 4,
  /**
   * Check 5: the tree has active tiles.
   */
  OXVDB_LEVEL_SET_ACTIVE_TILES = 5,
  /**
   * Check 6: some values are NaN or infinite.
   */
  OXVDB_LEVEL_SET_NON_FINITE = 6,
  /**
   * Check 7: some active voxels are outside [-background, background].
   */
  OXVDB_LEVEL_SET_OUT_OF_BAND = 7,
  /**
   * Check 8: some inactive values do not have the magnitude of the background.
   */
  OXVDB_LEVEL_SET_INACTIVE_NOT_BACKGROUND = 8,
  /**
   * Check 9: some zero-crossing voxels have |grad|^2 outside [0.5, 1.5].
   */
  OXVDB_LEVEL_SET_EIKONAL = 9,
};
#ifndef __cplusplus
#if __STDC_VERSION__ >= 202311L
typedef enum oxvdb_level_set_issue oxvdb_level_set_issue;
#else
typedef uint32_t oxvdb_level_set_issue;
#endif // __STDC_VERSION__ >= 202311L
#endif // __cplusplus

/**
 * Which values an iterator visits. Passed as `uint32_t`; other values fail with
 * OXVDB_STATUS_INVALID_ENUM.
 */
enum oxvdb_value_filter
#if defined(__cplusplus) || __STDC_VERSION__ >= 202311L
  : uint32_t
#endif // defined(__cplusplus) || __STDC_VERSION__ >= 202311L
 {
  /**
   * Active voxels and active tiles.
   */
  OXVDB_VALUE_FILTER_ON = 0,
  /**
   * Inactive voxels and inactive tiles (not the background around them).
   */
  OXVDB_VALUE_FILTER_OFF = 1,
  /**
   * Every voxel and tile.
   */
  OXVDB_VALUE_FILTER_ALL = 2,
};
#ifndef __cplusplus
#if __STDC_VERSION__ >= 202311L
typedef enum oxvdb_value_filter oxvdb_value_filter;
#else
typedef uint32_t oxvdb_value_filter;
#endif // __STDC_VERSION__ >= 202311L
#endif // __cplusplus

/**
 * The type of a stored metadata value, as `_meta_type` reports it. The getters widen:
 * `_meta_get_int64` also reads INT32 values, `_meta_get_double` FLOAT values,
 * `_meta_get_vec3d` VEC3S and VEC3I values.
 */
enum oxvdb_meta_type
#if defined(__cplusplus) || __STDC_VERSION__ >= 202311L
  : uint32_t
#endif // defined(__cplusplus) || __STDC_VERSION__ >= 202311L
 {
  /**
   * A UTF-8 string.
   */
  OXVDB_META_TYPE_STRING = 0,
  /**
   * A signed 64-bit integer.
   */
  OXVDB_META_TYPE_INT64 = 1,
  /**
   * A double.
   */
  OXVDB_META_TYPE_DOUBLE = 2,
  /**
   * A bool.
   */
  OXVDB_META_TYPE_BOOL = 3,
  /**
   * Three doubles.
   */
  OXVDB_META_TYPE_VEC3D = 4,
  /**
   * A signed 32-bit integer (from a file).
   */
  OXVDB_META_TYPE_INT32 = 5,
  /**
   * A float (from a file).
   */
  OXVDB_META_TYPE_FLOAT = 6,
  /**
   * Three 32-bit integers (from a file).
   */
  OXVDB_META_TYPE_VEC3I = 7,
  /**
   * Three floats (from a file).
   */
  OXVDB_META_TYPE_VEC3S = 8,
  /**
   * A type oxvdb does not interpret (from a file): kept, not readable through the C API.
   */
  OXVDB_META_TYPE_OTHER = 9,
};
#ifndef __cplusplus
#if __STDC_VERSION__ >= 202311L
typedef enum oxvdb_meta_type oxvdb_meta_type;
#else
typedef uint32_t oxvdb_meta_type;
#endif // __STDC_VERSION__ >= 202311L
#endif // __cplusplus

/**
 * The value type of a grid in a file, as `oxvdb_file_grid_type` reports it: the
 * suffix of the `oxvdb_file_read_grid_*` function that reads it.
 */
enum oxvdb_value_type
#if defined(__cplusplus) || __STDC_VERSION__ >= 202311L
  : uint32_t
#endif // defined(__cplusplus) || __STDC_VERSION__ >= 202311L
 {
  /**
   * `float` (OpenVDB's FloatGrid): read with `oxvdb_file_read_grid_f32`.
   */
  OXVDB_VALUE_TYPE_F32 = 0,
  /**
   * `double` (DoubleGrid): `_f64`.
   */
  OXVDB_VALUE_TYPE_F64 = 1,
  /**
   * `int32` (Int32Grid): `_i32`.
   */
  OXVDB_VALUE_TYPE_I32 = 2,
  /**
   * `int64` (Int64Grid): `_i64`.
   */
  OXVDB_VALUE_TYPE_I64 = 3,
  /**
   * `bool` (BoolGrid): `_bool`.
   */
  OXVDB_VALUE_TYPE_BOOL = 4,
  /**
   * `vec3s` (Vec3SGrid): `_vec3f`.
   */
  OXVDB_VALUE_TYPE_VEC3F = 5,
  /**
   * `mask` (MaskGrid): `_mask`.
   */
  OXVDB_VALUE_TYPE_MASK = 6,
  /**
   * A grid type this library does not read (another value type or tree shape);
   * it can be listed, and its metadata read, but not the grid.
   */
  OXVDB_VALUE_TYPE_UNSUPPORTED = 7,
};
#ifndef __cplusplus
#if __STDC_VERSION__ >= 202311L
typedef enum oxvdb_value_type oxvdb_value_type;
#else
typedef uint32_t oxvdb_value_type;
#endif // __STDC_VERSION__ >= 202311L
#endif // __cplusplus

/**
 * The codec of a file's value arrays, for `oxvdb_file_writer_write`. Passed as
 * `uint32_t`; other values fail with OXVDB_STATUS_INVALID_ENUM. Every codec is written
 * with OpenVDB's active-mask compression (inactive values are stored only where they
 * cannot be rebuilt; lossless).
 */
enum oxvdb_compression
#if defined(__cplusplus) || __STDC_VERSION__ >= 202311L
  : uint32_t
#endif // defined(__cplusplus) || __STDC_VERSION__ >= 202311L
 {
  /**
   * Raw values.
   */
  OXVDB_COMPRESSION_NONE = 0,
  /**
   * zlib: small files, slow (OpenVDB's COMPRESS_ZIP).
   */
  OXVDB_COMPRESSION_ZIP = 1,
  /**
   * Blosc with LZ4: fast, nearly as small (OpenVDB's COMPRESS_BLOSC, its default).
   */
  OXVDB_COMPRESSION_BLOSC = 2,
};
#ifndef __cplusplus
#if __STDC_VERSION__ >= 202311L
typedef enum oxvdb_compression oxvdb_compression;
#else
typedef uint32_t oxvdb_compression;
#endif // __STDC_VERSION__ >= 202311L
#endif // __cplusplus

/**
 * An interpolation scheme (OpenVDB's samplers in tools/Interpolation.h).
 */
enum oxvdb_sampler
#if defined(__cplusplus) || __STDC_VERSION__ >= 202311L
  : uint32_t
#endif // defined(__cplusplus) || __STDC_VERSION__ >= 202311L
 {
  /**
   * The nearest voxel: coordinates rounded half away from zero (`PointSampler`).
   */
  OXVDB_SAMPLER_POINT = 0,
  /**
   * Trilinear over the 8 voxels from floor(p) to floor(p) + 1 (`BoxSampler`).
   */
  OXVDB_SAMPLER_BOX = 1,
  /**
   * Triquadratic over the 27 voxels floor(p) - 1 to floor(p) + 1
   * (`QuadraticSampler`).
   */
  OXVDB_SAMPLER_QUADRATIC = 2,
};
#ifndef __cplusplus
#if __STDC_VERSION__ >= 202311L
typedef enum oxvdb_sampler oxvdb_sampler;
#else
typedef uint32_t oxvdb_sampler;
#endif // __STDC_VERSION__ >= 202311L
#endif // __cplusplus

/**
 * The space sample positions are given in.
 */
enum oxvdb_space
#if defined(__cplusplus) || __STDC_VERSION__ >= 202311L
  : uint32_t
#endif // defined(__cplusplus) || __STDC_VERSION__ >= 202311L
 {
  /**
   * Fractional voxel coordinates (voxel centres at integers).
   */
  OXVDB_SPACE_INDEX = 0,
  /**
   * World coordinates, mapped to index space by the grid's transform.
   */
  OXVDB_SPACE_WORLD = 1,
};
#ifndef __cplusplus
#if __STDC_VERSION__ >= 202311L
typedef enum oxvdb_space oxvdb_space;
#else
typedef uint32_t oxvdb_space;
#endif // __STDC_VERSION__ >= 202311L
#endif // __cplusplus

/**
 * Which neighbours a voxel reaches in one morphology step (OpenVDB's
 * `NearestNeighbors`, same values). Passed as `uint32_t`; other values fail with
 * OXVDB_STATUS_INVALID_ENUM.
 */
enum oxvdb_neighbors
#if defined(__cplusplus) || __STDC_VERSION__ >= 202311L
  : uint32_t
#endif // defined(__cplusplus) || __STDC_VERSION__ >= 202311L
 {
  /**
   * The 6 face neighbours (`NN_FACE`).
   */
  OXVDB_NEIGHBORS_FACE = 6,
  /**
   * The 18 face and edge neighbours (`NN_FACE_EDGE`).
   */
  OXVDB_NEIGHBORS_FACE_EDGE = 18,
  /**
   * The 26 face, edge and vertex neighbours (`NN_FACE_EDGE_VERTEX`).
   */
  OXVDB_NEIGHBORS_FACE_EDGE_VERTEX = 26,
};
#ifndef __cplusplus
#if __STDC_VERSION__ >= 202311L
typedef enum oxvdb_neighbors oxvdb_neighbors;
#else
typedef uint32_t oxvdb_neighbors;
#endif // __STDC_VERSION__ >= 202311L
#endif // __cplusplus

/**
 * What morphology does with active tiles (OpenVDB's `TilePolicy`, same values). Passed
 * as `uint32_t`; other values fail with OXVDB_STATUS_INVALID_ENUM.
 */
enum oxvdb_tile_policy
#if defined(__cplusplus) || __STDC_VERSION__ >= 202311L
  : uint32_t
#endif // defined(__cplusplus) || __STDC_VERSION__ >= 202311L
 {
  /**
   * Active tiles are left alone (`IGNORE_TILES`): dilation spreads voxels only,
   * erosion counts tiles as active neighbours without eroding them.
   */
  OXVDB_TILE_POLICY_IGNORE = 0,
  /**
   * Active tiles are voxelized first and stay voxelized (`EXPAND_TILES`).
   */
  OXVDB_TILE_POLICY_EXPAND = 1,
  /**
   * Active tiles take part as voxels but stay tiles where whole; the result is
   * pruned (`PRESERVE_TILES`, OpenVDB's default).
   */
  OXVDB_TILE_POLICY_PRESERVE = 2,
};
#ifndef __cplusplus
#if __STDC_VERSION__ >= 202311L
typedef enum oxvdb_tile_policy oxvdb_tile_policy;
#else
typedef uint32_t oxvdb_tile_policy;
#endif // __STDC_VERSION__ >= 202311L
#endif // __cplusplus

/**
 * A CSG operation on two level sets (argument `op` of `oxvdb_grid_f32_csg` ...).
 */
enum oxvdb_csg_op
#if defined(__cplusplus) || __STDC_VERSION__ >= 202311L
  : uint32_t
#endif // defined(__cplusplus) || __STDC_VERSION__ >= 202311L
 {
  /**
   * Inside either grid: `min(a, b)`.
   */
  OXVDB_CSG_UNION = 0,
  /**
   * Inside both grids: `max(a, b)`.
   */
  OXVDB_CSG_INTERSECTION = 1,
  /**
   * Inside `a` and outside `b`: `max(a, -b)`.
   */
  OXVDB_CSG_DIFFERENCE = 2,
};
#ifndef __cplusplus
#if __STDC_VERSION__ >= 202311L
typedef enum oxvdb_csg_op oxvdb_csg_op;
#else
typedef uint32_t oxvdb_csg_op;
#endif // __STDC_VERSION__ >= 202311L
#endif // __cplusplus

/**
 * A composite of two grids (argument `op` of `oxvdb_grid_f32_composite` ...).
 */
enum oxvdb_composite_op
#if defined(__cplusplus) || __STDC_VERSION__ >= 202311L
  : uint32_t
#endif // defined(__cplusplus) || __STDC_VERSION__ >= 202311L
 {
  /**
   * The larger value (vectors: the longer one), OpenVDB's compMax.
   */
  OXVDB_COMPOSITE_MAX = 0,
  /**
   * The smaller value (vectors: the shorter one), compMin.
   */
  OXVDB_COMPOSITE_MIN = 1,
  /**
   * The sum (bool: or; integers wrap), compSum.
   */
  OXVDB_COMPOSITE_SUM = 2,
  /**
   * The product (vectors per component; bool: and; integers wrap), compMul.
   */
  OXVDB_COMPOSITE_MUL = 3,
  /**
   * `b`'s active values written over `a`, compReplace.
   */
  OXVDB_COMPOSITE_REPLACE = 4,
};
#ifndef __cplusplus
#if __STDC_VERSION__ >= 202311L
typedef enum oxvdb_composite_op oxvdb_composite_op;
#else
typedef uint32_t oxvdb_composite_op;
#endif // __STDC_VERSION__ >= 202311L
#endif // __cplusplus

/**
 * A topology boolean (argument `op` of `oxvdb_grid_f32_topology_f32` ...).
 */
enum oxvdb_topology_op
#if defined(__cplusplus) || __STDC_VERSION__ >= 202311L
  : uint32_t
#endif // defined(__cplusplus) || __STDC_VERSION__ >= 202311L
 {
  /**
   * Active where either grid is active.
   */
  OXVDB_TOPOLOGY_UNION = 0,
  /**
   * Active where both grids are active.
   */
  OXVDB_TOPOLOGY_INTERSECTION = 1,
  /**
   * Active where `a` is active and `b` is not.
   */
  OXVDB_TOPOLOGY_DIFFERENCE = 2,
};
#ifndef __cplusplus
#if __STDC_VERSION__ >= 202311L
typedef enum oxvdb_topology_op oxvdb_topology_op;
#else
typedef uint32_t oxvdb_topology_op;
#endif // __STDC_VERSION__ >= 202311L
#endif // __cplusplus

/**
 * The space rays are given in (and their results returned in).
 */
enum oxvdb_ray_space
#if defined(__cplusplus) || __STDC_VERSION__ >= 202311L
  : uint32_t
#endif // defined(__cplusplus) || __STDC_VERSION__ >= 202311L
 {
  /**
   * World coordinates: the ray `origin + t * direction` is mapped to index space by
   * the grid's transform; times are its own parameter `t`, points and normals world.
   */
  OXVDB_RAY_WORLD = 0,
  /**
   * Index coordinates (voxel centres at integers): times are the parameter of the
   * index-space ray as given, points index-space, normals index-space gradients.
   */
  OXVDB_RAY_INDEX = 1,
};
#ifndef __cplusplus
#if __STDC_VERSION__ >= 202311L
typedef enum oxvdb_ray_space oxvdb_ray_space;
#else
typedef uint32_t oxvdb_ray_space;
#endif // __STDC_VERSION__ >= 202311L
#endif // __cplusplus

/**
 * Which crossing of a level set a ray reports.
 */
enum oxvdb_crossing
#if defined(__cplusplus) || __STDC_VERSION__ >= 202311L
  : uint32_t
#endif // defined(__cplusplus) || __STDC_VERSION__ >= 202311L
 {
  /**
   * The first crossing along the ray (OpenVDB's only mode).
   */
  OXVDB_CROSSING_NEAREST = 0,
  /**
   * The last crossing along the ray.
   */
  OXVDB_CROSSING_FARTHEST = 1,
};
#ifndef __cplusplus
#if __STDC_VERSION__ >= 202311L
typedef enum oxvdb_crossing oxvdb_crossing;
#else
typedef uint32_t oxvdb_crossing;
#endif // __STDC_VERSION__ >= 202311L
#endif // __cplusplus

/**
 * The one-sided differences of Hamilton-Jacobi level-set schemes (OpenVDB's
 * `BiasedGradientScheme`, same values).
 */
enum oxvdb_biased_scheme
#if defined(__cplusplus) || __STDC_VERSION__ >= 202311L
  : uint32_t
#endif // defined(__cplusplus) || __STDC_VERSION__ >= 202311L
 {
  /**
   * First order.
   */
  OXVDB_BIAS_FIRST = 0,
  /**
   * Second order.
   */
  OXVDB_BIAS_SECOND = 1,
  /**
   * Third order.
   */
  OXVDB_BIAS_THIRD = 2,
  /**
   * Fifth-order WENO of the values.
   */
  OXVDB_BIAS_WENO5 = 3,
  /**
   * Fifth-order Hamilton-Jacobi WENO of the differences (OpenVDB's default).
   */
  OXVDB_BIAS_HJWENO5 = 4,
};
#ifndef __cplusplus
#if __STDC_VERSION__ >= 202311L
typedef enum oxvdb_biased_scheme oxvdb_biased_scheme;
#else
typedef uint32_t oxvdb_biased_scheme;
#endif // __STDC_VERSION__ >= 202311L
#endif // __cplusplus

/**
 * Time integration of level-set schemes (OpenVDB's `TemporalIntegrationScheme`, same
 * values): TVD Runge-Kutta of order 1, 2 or 3.
 */
enum oxvdb_temporal_scheme
#if defined(__cplusplus) || __STDC_VERSION__ >= 202311L
  : uint32_t
#endif // defined(__cplusplus) || __STDC_VERSION__ >= 202311L
 {
  /**
   * Forward Euler, pseudo time step 0.3 voxel (OpenVDB's default for tracking).
   */
  OXVDB_TVD_RK1 = 0,
  /**
   * Second order, step 0.9 voxel.
   */
  OXVDB_TVD_RK2 = 1,
  /**
   * Third order, step 1.0 voxel.
   */
  OXVDB_TVD_RK3 = 2,
};
#ifndef __cplusplus
#if __STDC_VERSION__ >= 202311L
typedef enum oxvdb_temporal_scheme oxvdb_temporal_scheme;
#else
typedef uint32_t oxvdb_temporal_scheme;
#endif // __STDC_VERSION__ >= 202311L
#endif // __cplusplus

/**
 * Which voxels outside the band trimming turns off (OpenVDB's `lstrack::TrimMode`).
 */
enum oxvdb_trim_mode
#if defined(__cplusplus) || __STDC_VERSION__ >= 202311L
  : uint32_t
#endif // defined(__cplusplus) || __STDC_VERSION__ >= 202311L
 {
  /**
   * None.
   */
  OXVDB_TRIM_NONE = 0,
  /**
   * Those at or below -background.
   */
  OXVDB_TRIM_INTERIOR = 1,
  /**
   * Those at or above background.
   */
  OXVDB_TRIM_EXTERIOR = 2,
  /**
   * Both (OpenVDB's default).
   */
  OXVDB_TRIM_ALL = 3,
};
#ifndef __cplusplus
#if __STDC_VERSION__ >= 202311L
typedef enum oxvdb_trim_mode oxvdb_trim_mode;
#else
typedef uint32_t oxvdb_trim_mode;
#endif // __STDC_VERSION__ >= 202311L
#endif // __cplusplus

/**
 * The order of a dense array's values over a box of `nx * ny * nz` voxels.
 */
enum oxvdb_dense_layout
#if defined(__cplusplus) || __STDC_VERSION__ >= 202311L
  : uint32_t
#endif // defined(__cplusplus) || __STDC_VERSION__ >= 202311L
 {
  /**
   * x slowest, z fastest: value `(x * ny + y) * nz + z` (box-relative coordinates;
   * OpenVDB's default `LayoutZYX`, C's `v[nx][ny][nz]`).
   */
  OXVDB_DENSE_X_MAJOR = 0,
  /**
   * z slowest, x fastest: value `(z * ny + y) * nx + x` (OpenVDB's `LayoutXYZ`,
   * image stacks, Fortran order of `v(nx, ny, nz)`).
   */
  OXVDB_DENSE_Z_MAJOR = 1,
};
#ifndef __cplusplus
#if __STDC_VERSION__ >= 202311L
typedef enum oxvdb_dense_layout oxvdb_dense_layout;
#else
typedef uint32_t oxvdb_dense_layout;
#endif // __STDC_VERSION__ >= 202311L
#endif // __cplusplus

/**
 * What the input grid of `_extend_field` holds (passed as `uint32_t`; other values fail
 * with OXVDB_STATUS_INVALID_ENUM).
 */
enum oxvdb_sweep_input
#if defined(__cplusplus) || __STDC_VERSION__ >= 202311L
  : uint32_t
#endif // defined(__cplusplus) || __STDC_VERSION__ >= 202311L
 {
  /**
   * A signed distance field (level set): above the isovalue is outside, positive.
   */
  OXVDB_SWEEP_INPUT_SDF = 0,
  /**
   * A fog volume (any scalar field): above the isovalue is inside, negative.
   */
  OXVDB_SWEEP_INPUT_FOG = 1,
};
#ifndef __cplusplus
#if __STDC_VERSION__ >= 202311L
typedef enum oxvdb_sweep_input oxvdb_sweep_input;
#else
typedef uint32_t oxvdb_sweep_input;
#endif // __STDC_VERSION__ >= 202311L
#endif // __cplusplus

/**
 * Which side of the surface `_dilate_sdf` grows (OpenVDB's `FastSweepingDomain`, same
 * values; passed as `uint32_t`, other values fail with OXVDB_STATUS_INVALID_ENUM).
 */
enum oxvdb_sweep_domain
#if defined(__cplusplus) || __STDC_VERSION__ >= 202311L
  : uint32_t
#endif // defined(__cplusplus) || __STDC_VERSION__ >= 202311L
 {
  /**
   * Both sides (`SWEEP_ALL`).
   */
  OXVDB_SWEEP_ALL = 0,
  /**
   * Only the positive side, outside (`SWEEP_GREATER_THAN_ISOVALUE`).
   */
  OXVDB_SWEEP_GREATER_THAN_ISOVALUE = 1,
  /**
   * Only the negative side, inside (`SWEEP_LESS_THAN_ISOVALUE`).
   */
  OXVDB_SWEEP_LESS_THAN_ISOVALUE = 2,
};
#ifndef __cplusplus
#if __STDC_VERSION__ >= 202311L
typedef enum oxvdb_sweep_domain oxvdb_sweep_domain;
#else
typedef uint32_t oxvdb_sweep_domain;
#endif // __STDC_VERSION__ >= 202311L
#endif // __cplusplus

/**
 * How a signed conversion tells inside from outside.
 */
enum oxvdb_mesh_sign
#if defined(__cplusplus) || __STDC_VERSION__ >= 202311L
  : uint32_t
#endif // defined(__cplusplus) || __STDC_VERSION__ >= 202311L
 {
  /**
   * OpenVDB's exterior sweeps: right for closed meshes (manifold or not,
   * self-intersecting, nested); a hole lets the outside leak in.
   */
  OXVDB_MESH_SIGN_SWEEP = 0,
  /**
   * The generalized winding number: survives holes, open patches, nested and
   * overlapping shells and mixed orientations (a hierarchical query per voxel next
   * to the surface).
   */
  OXVDB_MESH_SIGN_WINDING = 1,
};
#ifndef __cplusplus
#if __STDC_VERSION__ >= 202311L
typedef enum oxvdb_mesh_sign oxvdb_mesh_sign;
#else
typedef uint32_t oxvdb_mesh_sign;
#endif // __STDC_VERSION__ >= 202311L
#endif // __cplusplus

/**
 * A cached accessor of an `oxvdb_grid_bool`: remembers the nodes
 * of its last lookup so that nearby lookups skip the root (OpenVDB's
 * ValueAccessor).
 *
 * Opaque: made by `_new`, freed by `_free`. An accessor belongs to one thread at a
 * time; many accessors may read one grid from many threads at once.
 */
typedef struct oxvdb_accessor_bool oxvdb_accessor_bool;

/**
 * A cached accessor of an `oxvdb_grid_f32`: remembers the nodes
 * of its last lookup so that nearby lookups skip the root (OpenVDB's
 * ValueAccessor).
 *
 * Opaque: made by `_new`, freed by `_free`. An accessor belongs to one thread at a
 * time; many accessors may read one grid from many threads at once.
 */
typedef struct oxvdb_accessor_f32 oxvdb_accessor_f32;

/**
 * A cached accessor of an `oxvdb_grid_f64`: remembers the nodes
 * of its last lookup so that nearby lookups skip the root (OpenVDB's
 * ValueAccessor).
 *
 * Opaque: made by `_new`, freed by `_free`. An accessor belongs to one thread at a
 * time; many accessors may read one grid from many threads at once.
 */
typedef struct oxvdb_accessor_f64 oxvdb_accessor_f64;

/**
 * A cached accessor of an `oxvdb_grid_i32`: remembers the nodes
 * of its last lookup so that nearby lookups skip the root (OpenVDB's
 * ValueAccessor).
 *
 * Opaque: made by `_new`, freed by `_free`. An accessor belongs to one thread at a
 * time; many accessors may read one grid from many threads at once.
 */
typedef struct oxvdb_accessor_i32 oxvdb_accessor_i32;

/**
 * A cached accessor of an `oxvdb_grid_i64`: remembers the nodes
 * of its last lookup so that nearby lookups skip the root (OpenVDB's
 * ValueAccessor).
 *
 * Opaque: made by `_new`, freed by `_free`. An accessor belongs to one thread at a
 * time; many accessors may read one grid from many threads at once.
 */
typedef struct oxvdb_accessor_i64 oxvdb_accessor_i64;

/**
 * A cached accessor of an `oxvdb_grid_mask`: remembers the nodes
 * of its last lookup so that nearby lookups skip the root (OpenVDB's
 * ValueAccessor).
 *
 * Opaque: made by `_new`, freed by `_free`. An accessor belongs to one thread at a
 * time; many accessors may read one grid from many threads at once.
 */
typedef struct oxvdb_accessor_mask oxvdb_accessor_mask;

/**
 * A cached accessor of an `oxvdb_grid_vec3f`: remembers the nodes
 * of its last lookup so that nearby lookups skip the root (OpenVDB's
 * ValueAccessor).
 *
 * Opaque: made by `_new`, freed by `_free`. An accessor belongs to one thread at a
 * time; many accessors may read one grid from many threads at once.
 */
typedef struct oxvdb_accessor_vec3f oxvdb_accessor_vec3f;

/**
 * An open `.vdb` file (OpenVDB's `io::File` after `open()`).
 *
 * Opaque: made by `oxvdb_file_open`, freed by `oxvdb_file_free`.
 */
typedef struct oxvdb_file oxvdb_file;

/**
 * A file writer: a list of grids and the file's metadata.
 *
 * Opaque: made by `oxvdb_file_writer_new`, freed by `oxvdb_file_writer_free`.
 */
typedef struct oxvdb_file_writer oxvdb_file_writer;

/**
 * A grid of `bool` values (OpenVDB's BoolGrid).
 *
 * A sparse [5,4,3] tree with an index-to-world transform, a name and metadata.
 *
 * Opaque: made by `_new` or `_clone`, freed by `_free`.
 */
typedef struct oxvdb_grid_bool oxvdb_grid_bool;

/**
 * A grid of `float` values (OpenVDB's FloatGrid).
 *
 * A sparse [5,4,3] tree with an index-to-world transform, a name and metadata.
 *
 * Opaque: made by `_new` or `_clone`, freed by `_free`.
 */
typedef struct oxvdb_grid_f32 oxvdb_grid_f32;

/**
 * A grid of `double` values (OpenVDB's DoubleGrid).
 *
 * A sparse [5,4,3] tree with an index-to-world transform, a name and metadata.
 *
 * Opaque: made by `_new` or `_clone`, freed by `_free`.
 */
typedef struct oxvdb_grid_f64 oxvdb_grid_f64;

/**
 * A grid of `int32_t` values (OpenVDB's Int32Grid).
 *
 * A sparse [5,4,3] tree with an index-to-world transform, a name and metadata.
 *
 * Opaque: made by `_new` or `_clone`, freed by `_free`.
 */
typedef struct oxvdb_grid_i32 oxvdb_grid_i32;

/**
 * A grid of `int64_t` values (OpenVDB's Int64Grid).
 *
 * A sparse [5,4,3] tree with an index-to-world transform, a name and metadata.
 *
 * Opaque: made by `_new` or `_clone`, freed by `_free`.
 */
typedef struct oxvdb_grid_i64 oxvdb_grid_i64;

/**
 * A grid of active states only (OpenVDB's MaskGrid).
 *
 * A sparse [5,4,3] tree with an index-to-world transform, a name and metadata.
 *
 * Opaque: made by `_new` or `_clone`, freed by `_free`.
 */
typedef struct oxvdb_grid_mask oxvdb_grid_mask;

/**
 * A grid of `oxvdb_vec3f` values (OpenVDB's Vec3SGrid).
 *
 * A sparse [5,4,3] tree with an index-to-world transform, a name and metadata.
 *
 * Opaque: made by `_new` or `_clone`, freed by `_free`.
 */
typedef struct oxvdb_grid_vec3f oxvdb_grid_vec3f;

/**
 * A cursor over the leaves of an `oxvdb_grid_bool`, in the tree's order.
 *
 * Opaque: made by `_new`, freed by `_free`. It and the views it gives stay valid
 * until the grid is changed or freed; after that its calls fail with
 * OXVDB_STATUS_STALE or OXVDB_STATUS_FREED_HANDLE.
 */
typedef struct oxvdb_leaf_cursor_bool oxvdb_leaf_cursor_bool;

/**
 * A cursor over the leaves of an `oxvdb_grid_f32`, in the tree's order.
 *
 * Opaque: made by `_new`, freed by `_free`. It and the views it gives stay valid
 * until the grid is changed or freed; after that its calls fail with
 * OXVDB_STATUS_STALE or OXVDB_STATUS_FREED_HANDLE.
 */
typedef struct oxvdb_leaf_cursor_f32 oxvdb_leaf_cursor_f32;

/**
 * A cursor over the leaves of an `oxvdb_grid_f64`, in the tree's order.
 *
 * Opaque: made by `_new`, freed by `_free`. It and the views it gives stay valid
 * until the grid is changed or freed; after that its calls fail with
 * OXVDB_STATUS_STALE or OXVDB_STATUS_FREED_HANDLE.
 */
typedef struct oxvdb_leaf_cursor_f64 oxvdb_leaf_cursor_f64;

/**
 * A cursor over the leaves of an `oxvdb_grid_i32`, in the tree's order.
 *
 * Opaque: made by `_new`, freed by `_free`. It and the views it gives stay valid
 * until the grid is changed or freed; after that its calls fail with
 * OXVDB_STATUS_STALE or OXVDB_STATUS_FREED_HANDLE.
 */
typedef struct oxvdb_leaf_cursor_i32 oxvdb_leaf_cursor_i32;

/**
 * A cursor over the leaves of an `oxvdb_grid_i64`, in the tree's order.
 *
 * Opaque: made by `_new`, freed by `_free`. It and the views it gives stay valid
 * until the grid is changed or freed; after that its calls fail with
 * OXVDB_STATUS_STALE or OXVDB_STATUS_FREED_HANDLE.
 */
typedef struct oxvdb_leaf_cursor_i64 oxvdb_leaf_cursor_i64;

/**
 * A cursor over the leaves of an `oxvdb_grid_mask`, in the tree's order.
 *
 * Opaque: made by `_new`, freed by `_free`. It and the views it gives stay valid
 * until the grid is changed or freed; after that its calls fail with
 * OXVDB_STATUS_STALE or OXVDB_STATUS_FREED_HANDLE.
 */
typedef struct oxvdb_leaf_cursor_mask oxvdb_leaf_cursor_mask;

/**
 * A cursor over the leaves of an `oxvdb_grid_vec3f`, in the tree's order.
 *
 * Opaque: made by `_new`, freed by `_free`. It and the views it gives stay valid
 * until the grid is changed or freed; after that its calls fail with
 * OXVDB_STATUS_STALE or OXVDB_STATUS_FREED_HANDLE.
 */
typedef struct oxvdb_leaf_cursor_vec3f oxvdb_leaf_cursor_vec3f;

/**
 * A polygon mesh in world space: points, triangles and quads (quad `[a, b, c, d]` is
 * the polygon a-b-c-d), faces counter-clockwise seen from outside.
 *
 * Opaque: made by `oxvdb_grid_f32_volume_to_mesh` / `_f64_`, freed by `oxvdb_mesh_free`.
 * Never changed after it is made: every call but `_free` may run on any thread,
 * concurrently.
 */
typedef struct oxvdb_mesh oxvdb_mesh;

/**
 * An iterator over the values of an `oxvdb_grid_bool` (voxels and tiles),
 * in the tree's order: root entries by coordinate, each subtree in storage order.
 *
 * Opaque: made by `_new`, freed by `_free`. Once the grid is changed or freed,
 * its calls fail with OXVDB_STATUS_STALE or OXVDB_STATUS_FREED_HANDLE.
 */
typedef struct oxvdb_value_iter_bool oxvdb_value_iter_bool;

/**
 * An iterator over the values of an `oxvdb_grid_f32` (voxels and tiles),
 * in the tree's order: root entries by coordinate, each subtree in storage order.
 *
 * Opaque: made by `_new`, freed by `_free`. Once the grid is changed or freed,
 * its calls fail with OXVDB_STATUS_STALE or OXVDB_STATUS_FREED_HANDLE.
 */
typedef struct oxvdb_value_iter_f32 oxvdb_value_iter_f32;

/**
 * An iterator over the values of an `oxvdb_grid_f64` (voxels and tiles),
 * in the tree's order: root entries by coordinate, each subtree in storage order.
 *
 * Opaque: made by `_new`, freed by `_free`. Once the grid is changed or freed,
 * its calls fail with OXVDB_STATUS_STALE or OXVDB_STATUS_FREED_HANDLE.
 */
typedef struct oxvdb_value_iter_f64 oxvdb_value_iter_f64;

/**
 * An iterator over the values of an `oxvdb_grid_i32` (voxels and tiles),
 * in the tree's order: root entries by coordinate, each subtree in storage order.
 *
 * Opaque: made by `_new`, freed by `_free`. Once the grid is changed or freed,
 * its calls fail with OXVDB_STATUS_STALE or OXVDB_STATUS_FREED_HANDLE.
 */
typedef struct oxvdb_value_iter_i32 oxvdb_value_iter_i32;

/**
 * An iterator over the values of an `oxvdb_grid_i64` (voxels and tiles),
 * in the tree's order: root entries by coordinate, each subtree in storage order.
 *
 * Opaque: made by `_new`, freed by `_free`. Once the grid is changed or freed,
 * its calls fail with OXVDB_STATUS_STALE or OXVDB_STATUS_FREED_HANDLE.
 */
typedef struct oxvdb_value_iter_i64 oxvdb_value_iter_i64;

/**
 * An iterator over the values of an `oxvdb_grid_mask` (voxels and tiles),
 * in the tree's order: root entries by coordinate, each subtree in storage order.
 *
 * Opaque: made by `_new`, freed by `_free`. Once the grid is changed or freed,
 * its calls fail with OXVDB_STATUS_STALE or OXVDB_STATUS_FREED_HANDLE.
 */
typedef struct oxvdb_value_iter_mask oxvdb_value_iter_mask;

/**
 * An iterator over the values of an `oxvdb_grid_vec3f` (voxels and tiles),
 * in the tree's order: root entries by coordinate, each subtree in storage order.
 *
 * Opaque: made by `_new`, freed by `_free`. Once the grid is changed or freed,
 * its calls fail with OXVDB_STATUS_STALE or OXVDB_STATUS_FREED_HANDLE.
 */
typedef struct oxvdb_value_iter_vec3f oxvdb_value_iter_vec3f;

/**
 * A voxel coordinate in index space.
 */
typedef struct {
  /**
   * x component.
   */
  int32_t x;
  /**
   * y component.
   */
  int32_t y;
  /**
   * z component.
   */
  int32_t z;
} oxvdb_coord;

/**
 * A view of one leaf of an `oxvdb_grid_f32`: 8x8x8 voxels at
 * `origin`, voxel (x, y, z) of the leaf at offset `64*(x-origin.x) +
 * 8*(y-origin.y) + (z-origin.z)` (OpenVDB's order). `values` holds 512 values;
 * for bool grids it holds 8 words of value bits (bit `i % 64` of word `i / 64`),
 * for mask grids it equals `value_mask`. `value_mask` holds 8 words of active
 * bits in the same layout.
 *
 * Ownership: the pointers point into the grid; do not free them. Valid: until
 * the grid is next changed or freed.
 */
typedef struct {
  /**
   * The leaf's smallest voxel.
   */
  oxvdb_coord origin;
  /**
   * The values (512 elements, or 8 bit words for bool and mask).
   */
  const float *values;
  /**
   * The active states: 8 words, 512 bits.
   */
  const uint64_t *value_mask;
} oxvdb_leaf_f32;

/**
 * A view of one leaf of an `oxvdb_grid_f64`: 8x8x8 voxels at
 * `origin`, voxel (x, y, z) of the leaf at offset `64*(x-origin.x) +
 * 8*(y-origin.y) + (z-origin.z)` (OpenVDB's order). `values` holds 512 values;
 * for bool grids it holds 8 words of value bits (bit `i % 64` of word `i / 64`),
 * for mask grids it equals `value_mask`. `value_mask` holds 8 words of active
 * bits in the same layout.
 *
 * Ownership: the pointers point into the grid; do not free them. Valid: until
 * the grid is next changed or freed.
 */
typedef struct {
  /**
   * The leaf's smallest voxel.
   */
  oxvdb_coord origin;
  /**
   * The values (512 elements, or 8 bit words for bool and mask).
   */
  const double *values;
  /**
   * The active states: 8 words, 512 bits.
   */
  const uint64_t *value_mask;
} oxvdb_leaf_f64;

/**
 * A view of one leaf of an `oxvdb_grid_i32`: 8x8x8 voxels at
 * `origin`, voxel (x, y, z) of the leaf at offset `64*(x-origin.x) +
 * 8*(y-origin.y) + (z-origin.z)` (OpenVDB's order). `values` holds 512 values;
 * for bool grids it holds 8 words of value bits (bit `i % 64` of word `i / 64`),
 * for mask grids it equals `value_mask`. `value_mask` holds 8 words of active
 * bits in the same layout.
 *
 * Ownership: the pointers point into the grid; do not free them. Valid: until
 * the grid is next changed or freed.
 */
typedef struct {
  /**
   * The leaf's smallest voxel.
   */
  oxvdb_coord origin;
  /**
   * The values (512 elements, or 8 bit words for bool and mask).
   */
  const int32_t *values;
  /**
   * The active states: 8 words, 512 bits.
   */
  const uint64_t *value_mask;
} oxvdb_leaf_i32;

/**
 * A view of one leaf of an `oxvdb_grid_i64`: 8x8x8 voxels at
 * `origin`, voxel (x, y, z) of the leaf at offset `64*(x-origin.x) +
 * 8*(y-origin.y) + (z-origin.z)` (OpenVDB's order). `values` holds 512 values;
 * for bool grids it holds 8 words of value bits (bit `i % 64` of word `i / 64`),
 * for mask grids it equals `value_mask`. `value_mask` holds 8 words of active
 * bits in the same layout.
 *
 * Ownership: the pointers point into the grid; do not free them. Valid: until
 * the grid is next changed or freed.
 */
typedef struct {
  /**
   * The leaf's smallest voxel.
   */
  oxvdb_coord origin;
  /**
   * The values (512 elements, or 8 bit words for bool and mask).
   */
  const int64_t *values;
  /**
   * The active states: 8 words, 512 bits.
   */
  const uint64_t *value_mask;
} oxvdb_leaf_i64;

/**
 * A view of one leaf of an `oxvdb_grid_bool`: 8x8x8 voxels at
 * `origin`, voxel (x, y, z) of the leaf at offset `64*(x-origin.x) +
 * 8*(y-origin.y) + (z-origin.z)` (OpenVDB's order). `values` holds 512 values;
 * for bool grids it holds 8 words of value bits (bit `i % 64` of word `i / 64`),
 * for mask grids it equals `value_mask`. `value_mask` holds 8 words of active
 * bits in the same layout.
 *
 * Ownership: the pointers point into the grid; do not free them. Valid: until
 * the grid is next changed or freed.
 */
typedef struct {
  /**
   * The leaf's smallest voxel.
   */
  oxvdb_coord origin;
  /**
   * The values (512 elements, or 8 bit words for bool and mask).
   */
  const uint64_t *values;
  /**
   * The active states: 8 words, 512 bits.
   */
  const uint64_t *value_mask;
} oxvdb_leaf_bool;

/**
 * The value of a vec3f grid voxel (OpenVDB's Vec3s): three floats, 12 bytes.
 */
typedef struct {
  /**
   * x component.
   */
  float x;
  /**
   * y component.
   */
  float y;
  /**
   * z component.
   */
  float z;
} oxvdb_vec3f;

/**
 * A view of one leaf of an `oxvdb_grid_vec3f`: 8x8x8 voxels at
 * `origin`, voxel (x, y, z) of the leaf at offset `64*(x-origin.x) +
 * 8*(y-origin.y) + (z-origin.z)` (OpenVDB's order). `values` holds 512 values;
 * for bool grids it holds 8 words of value bits (bit `i % 64` of word `i / 64`),
 * for mask grids it equals `value_mask`. `value_mask` holds 8 words of active
 * bits in the same layout.
 *
 * Ownership: the pointers point into the grid; do not free them. Valid: until
 * the grid is next changed or freed.
 */
typedef struct {
  /**
   * The leaf's smallest voxel.
   */
  oxvdb_coord origin;
  /**
   * The values (512 elements, or 8 bit words for bool and mask).
   */
  const oxvdb_vec3f *values;
  /**
   * The active states: 8 words, 512 bits.
   */
  const uint64_t *value_mask;
} oxvdb_leaf_vec3f;

/**
 * A view of one leaf of an `oxvdb_grid_mask`: 8x8x8 voxels at
 * `origin`, voxel (x, y, z) of the leaf at offset `64*(x-origin.x) +
 * 8*(y-origin.y) + (z-origin.z)` (OpenVDB's order). `values` holds 512 values;
 * for bool grids it holds 8 words of value bits (bit `i % 64` of word `i / 64`),
 * for mask grids it equals `value_mask`. `value_mask` holds 8 words of active
 * bits in the same layout.
 *
 * Ownership: the pointers point into the grid; do not free them. Valid: until
 * the grid is next changed or freed.
 */
typedef struct {
  /**
   * The leaf's smallest voxel.
   */
  oxvdb_coord origin;
  /**
   * The values (512 elements, or 8 bit words for bool and mask).
   */
  const uint64_t *values;
  /**
   * The active states: 8 words, 512 bits.
   */
  const uint64_t *value_mask;
} oxvdb_leaf_mask;

/**
 * An inclusive box of voxels: `min` and `max` both belong to it. A box with
 * `min` above `max` on some axis is empty and refused as an input
 * (OXVDB_STATUS_BAD_BBOX).
 */
typedef struct {
  /**
   * Smallest corner (inclusive).
   */
  oxvdb_coord min;
  /**
   * Largest corner (inclusive).
   */
  oxvdb_coord max;
} oxvdb_bbox;

/**
 * A point or vector in double precision (world positions, voxel sizes, metadata).
 */
typedef struct {
  /**
   * x component.
   */
  double x;
  /**
   * y component.
   */
  double y;
  /**
   * z component.
   */
  double z;
} oxvdb_vec3d;

/**
 * An affine index-to-world map as a row-major 3x4 matrix:
 * `world[i] = m[i][0]*index.x + m[i][1]*index.y + m[i][2]*index.z + m[i][3]`.
 */
typedef struct {
  /**
   * Rows; column 3 is the translation.
   */
  double m[3][4];
} oxvdb_mat34;

/**
 * How long fast sweeping runs. NULL options mean `oxvdb_sweep_options_default`'s: 1
 * iteration, no tolerance (OpenVDB's default).
 */
typedef struct {
  /**
   * Iterations of 8 sweeps each (OpenVDB's `nIter`), 1 to 10000.
   */
  uint32_t iterations;
  /**
   * Beyond OpenVDB: stop once an iteration changes no value by `tolerance` (world
   * units) or more; 0 runs every iteration. Finite, not negative.
   */
  double tolerance;
} oxvdb_sweep_options;

/**
 * What a fast-sweeping call did.
 */
typedef struct {
  /**
   * Iterations done: fewer than asked when the tolerance was met.
   */
  uint32_t iterations;
  /**
   * The largest change of a distance in the last iteration (world units; a voxel's
   * first value counts as a change of FLT_MAX or DBL_MAX).
   */
  double max_change;
} oxvdb_sweep_report;

/**
 * The field to extend, called with a world position on the surface; returns the
 * field's value there. `user` is the pointer given with it. Called from several
 * threads at once (the library's thread pool): it must be thread-safe.
 */
typedef double (*oxvdb_ext_fn)(void *user, oxvdb_vec3d world);

/**
 * The vector field to extend, as `oxvdb_ext_fn` (several threads at once).
 */
typedef oxvdb_vec3d (*oxvdb_ext_vec3_fn)(void *user, oxvdb_vec3d world);

/**
 * One value met by an iterator: a voxel (`dim` 1, `level` 0) or a tile covering
 * the `dim`^3 voxels from `coord` (`level` 1, 2 or 3 for a root tile).
 */
typedef struct {
  /**
   * The voxel, or the tile's smallest voxel.
   */
  oxvdb_coord coord;
  /**
   * The value (mask grids: the active state).
   */
  float value;
  /**
   * Side length of the cube the value covers (1 for a voxel).
   */
  uint32_t dim;
  /**
   * 0 for a voxel, else the level of the node holding the tile.
   */
  uint32_t level;
  /**
   * The active state.
   */
  bool active;
} oxvdb_value_item_f32;

/**
 * One value met by an iterator: a voxel (`dim` 1, `level` 0) or a tile covering
 * the `dim`^3 voxels from `coord` (`level` 1, 2 or 3 for a root tile).
 */
typedef struct {
  /**
   * The voxel, or the tile's smallest voxel.
   */
  oxvdb_coord coord;
  /**
   * The value (mask grids: the active state).
   */
  double value;
  /**
   * Side length of the cube the value covers (1 for a voxel).
   */
  uint32_t dim;
  /**
   * 0 for a voxel, else the level of the node holding the tile.
   */
  uint32_t level;
  /**
   * The active state.
   */
  bool active;
} oxvdb_value_item_f64;

/**
 * One value met by an iterator: a voxel (`dim` 1, `level` 0) or a tile covering
 * the `dim`^3 voxels from `coord` (`level` 1, 2 or 3 for a root tile).
 */
typedef struct {
  /**
   * The voxel, or the tile's smallest voxel.
   */
  oxvdb_coord coord;
  /**
   * The value (mask grids: the active state).
   */
  int32_t value;
  /**
   * Side length of the cube the value covers (1 for a voxel).
   */
  uint32_t dim;
  /**
   * 0 for a voxel, else the level of the node holding the tile.
   */
  uint32_t level;
  /**
   * The active state.
   */
  bool active;
} oxvdb_value_item_i32;

/**
 * One value met by an iterator: a voxel (`dim` 1, `level` 0) or a tile covering
 * the `dim`^3 voxels from `coord` (`level` 1, 2 or 3 for a root tile).
 */
typedef struct {
  /**
   * The voxel, or the tile's smallest voxel.
   */
  oxvdb_coord coord;
  /**
   * The value (mask grids: the active state).
   */
  int64_t value;
  /**
   * Side length of the cube the value covers (1 for a voxel).
   */
  uint32_t dim;
  /**
   * 0 for a voxel, else the level of the node holding the tile.
   */
  uint32_t level;
  /**
   * The active state.
   */
  bool active;
} oxvdb_value_item_i64;

/**
 * One value met by an iterator: a voxel (`dim` 1, `level` 0) or a tile covering
 * the `dim`^3 voxels from `coord` (`level` 1, 2 or 3 for a root tile).
 */
typedef struct {
  /**
   * The voxel, or the tile's smallest voxel.
   */
  oxvdb_coord coord;
  /**
   * The value (mask grids: the active state).
   */
  bool value;
  /**
   * Side length of the cube the value covers (1 for a voxel).
   */
  uint32_t dim;
  /**
   * 0 for a voxel, else the level of the node holding the tile.
   */
  uint32_t level;
  /**
   * The active state.
   */
  bool active;
} oxvdb_value_item_bool;

/**
 * One value met by an iterator: a voxel (`dim` 1, `level` 0) or a tile covering
 * the `dim`^3 voxels from `coord` (`level` 1, 2 or 3 for a root tile).
 */
typedef struct {
  /**
   * The voxel, or the tile's smallest voxel.
   */
  oxvdb_coord coord;
  /**
   * The value (mask grids: the active state).
   */
  oxvdb_vec3f value;
  /**
   * Side length of the cube the value covers (1 for a voxel).
   */
  uint32_t dim;
  /**
   * 0 for a voxel, else the level of the node holding the tile.
   */
  uint32_t level;
  /**
   * The active state.
   */
  bool active;
} oxvdb_value_item_vec3f;

/**
 * One value met by an iterator: a voxel (`dim` 1, `level` 0) or a tile covering
 * the `dim`^3 voxels from `coord` (`level` 1, 2 or 3 for a root tile).
 */
typedef struct {
  /**
   * The voxel, or the tile's smallest voxel.
   */
  oxvdb_coord coord;
  /**
   * The value (mask grids: the active state).
   */
  bool value;
  /**
   * Side length of the cube the value covers (1 for a voxel).
   */
  uint32_t dim;
  /**
   * 0 for a voxel, else the level of the node holding the tile.
   */
  uint32_t level;
  /**
   * The active state.
   */
  bool active;
} oxvdb_value_item_mask;

/**
 * Statistics of a grid's active values (OpenVDB's `math::Stats`).
 */
typedef struct {
  /**
   * Number of active values, each active tile counted by its voxels.
   */
  uint64_t count;
  /**
   * Smallest value (vector grids: length); DBL_MAX when count is 0.
   */
  double min;
  /**
   * Largest value; -DBL_MAX when count is 0.
   */
  double max;
  /**
   * Mean.
   */
  double mean;
  /**
   * Population variance (0 under two values).
   */
  double variance;
} oxvdb_stats;

/**
 * How the level-set tracking calls renormalize and trim. NULL options mean
 * `oxvdb_tracker_options_default`'s: HJWENO5, TVD-RK1, 3 iterations, trim all (OpenVDB's
 * defaults, no sub-cell fix).
 */
typedef struct {
  /**
   * An `oxvdb_biased_scheme`.
   */
  uint32_t spatial_scheme;
  /**
   * An `oxvdb_temporal_scheme`.
   */
  uint32_t temporal_scheme;
  /**
   * Pseudo-time iterations of each renormalization (OpenVDB's `normCount`), at most
   * 10000.
   */
  uint32_t iterations;
  /**
   * An `oxvdb_trim_mode`.
   */
  uint32_t trim;
  /**
   * Beyond OpenVDB: Russo and Smereka's sub-cell fix, which keeps the surface in
   * place and thin features alive through renormalization (false: OpenVDB's scheme).
   */
  bool subcell;
} oxvdb_tracker_options;

/**
 * How the level-set advection calls integrate. NULL options mean
 * `oxvdb_advection_options_default`'s: HJWENO5, TVD-RK2 and the tracker's defaults
 * (OpenVDB's `LevelSetAdvection` defaults).
 */
typedef struct {
  /**
   * An `oxvdb_biased_scheme`: the upwind differences of grad(phi).
   */
  uint32_t spatial_scheme;
  /**
   * An `oxvdb_temporal_scheme`: the time integration; the CFL sub-steps are 0.3, 0.9
   * or 1.0 voxel (over sqrt(3)) per step for TVD-RK1, RK2, RK3.
   */
  uint32_t temporal_scheme;
  /**
   * How the `track` after each sub-step renormalizes and trims.
   */
  oxvdb_tracker_options tracker;
} oxvdb_advection_options;

/**
 * A velocity field given by the caller: writes the world-space velocity at world
 * position `world` and time `time` to `*out`. `user` is the pointer given with it.
 *
 * Threads: the advection calls it from several threads at once (the library's thread
 * pool), for different positions; it must be safe to call so, must not call back into
 * the advection's grid, and must not unwind (no C++ exception may leave it).
 */
typedef void (*oxvdb_velocity_fn)(void *user, oxvdb_vec3d world, double time, oxvdb_vec3d *out);

/**
 * The measures of a level set (OpenVDB's `tools::LevelSetMeasure`), in world units
 * (through the voxel size) or index units (one voxel = 1).
 */
typedef struct {
  /**
   * Surface area (`area`).
   */
  double area;
  /**
   * Enclosed volume (`volume`).
   */
  double volume;
  /**
   * Total mean curvature over area (`avgMeanCurvature`; 1 / r for a sphere of radius
   * r; NaN if the area is 0).
   */
  double average_mean_curvature;
  /**
   * Integral of the mean curvature (k1 + k2) / 2 over the surface
   * (`totMeanCurvature`).
   */
  double total_mean_curvature;
  /**
   * Integral of the Gaussian curvature k1 k2 over the surface, no unit
   * (`totGaussianCurvature`; 4 pi for a sphere).
   */
  double total_gaussian_curvature;
  /**
   * Total Gaussian curvature over 2 pi, rounded (`eulerCharacteristic`: 2 for a
   * sphere, 0 for a torus; summed over disjoint surfaces).
   */
  int64_t euler_characteristic;
  /**
   * 1 - euler_characteristic / 2, integer division (`genus`; meaningful for one
   * connected surface).
   */
  int64_t genus;
} oxvdb_level_set_measures;

/**
 * The settings of a mesh conversion. NULL options mean
 * `oxvdb_mesh_to_volume_options_default`'s: OpenVDB's `meshToLevelSet` with a half width
 * of 3 voxels.
 */
typedef struct {
  /**
   * Band width outside the surface, in voxels: positive and finite (default 3).
   */
  float exterior_width;
  /**
   * Band width inside, in voxels: positive (default 3); INFINITY fills the whole
   * inside with distances.
   */
  float interior_width;
  /**
   * An unsigned distance field (OpenVDB's `meshToUnsignedDistanceField`): band
   * `exterior_width` on both sides, no sign, grid class "unknown"; the mesh need not
   * be closed (default false).
   */
  bool unsigned_distance;
  /**
   * An `oxvdb_mesh_sign` (default OXVDB_MESH_SIGN_SWEEP).
   */
  uint32_t sign;
  /**
   * Removes the voxels of surfaces lying inside the solid (default true).
   */
  bool remove_intersecting_voxels;
  /**
   * Renormalizes the values next to the surface (default true).
   */
  bool renormalize;
  /**
   * Deactivates values beyond the widths when a width is under 4 voxels (default true).
   */
  bool trim_band;
} oxvdb_mesh_to_volume_options;

/**
 * How particles become a level set. NULL options mean
 * `oxvdb_particles_options_default`'s, which are OpenVDB's.
 */
typedef struct {
  /**
   * Half width of the narrow band in voxels, above 1 (default 3); the background is
   * `half_width * voxel_size`.
   */
  double half_width;
  /**
   * The radius of every particle when `radii` is NULL, world units, finite and not
   * negative (default 1).
   */
  double radius;
  /**
   * Multiplies every radius: finite, above 0 (default 1).
   */
  double radius_scale;
  /**
   * Particles under this radius in voxels are left out and trails end at it: finite,
   * not negative, above 0 with trails (default 1.5, OpenVDB's).
   */
  double min_radius;
  /**
   * Particles over this radius in voxels are left out: at least `min_radius`, may be
   * infinite (default 100, OpenVDB's).
   */
  double max_radius;
  /**
   * Rasterize each particle as a trail of spheres against its velocity (OpenVDB's
   * `rasterizeTrails`) instead of one sphere; needs `velocities` (default false).
   */
  bool trails;
  /**
   * OpenVDB's trail `delta`: consecutive spheres lie `0.5 * delta * R` apart (`R` the
   * radius in voxels of the one before); finite, above 0 (default 1).
   */
  double trail_delta;
  /**
   * Multiplies every velocity; a trail is as long as the scaled speed. Finite, not
   * negative (default 1).
   */
  double velocity_scale;
} oxvdb_particles_options;

/**
 * How many particles were rasterized and how many left out by their size.
 */
typedef struct {
  /**
   * Particles rasterized.
   */
  uint64_t rasterized;
  /**
   * Particles left out: radius under `min_radius` voxels (OpenVDB's `getMinCount`).
   */
  uint64_t too_small;
  /**
   * Particles left out: radius over `max_radius` voxels (OpenVDB's `getMaxCount`).
   */
  uint64_t too_large;
} oxvdb_particles_report;

/**
 * Options of the level-set ray calls. A NULL pointer stands for all zeros: world
 * space, the nearest crossing, isovalue 0, no refinement iterations.
 */
typedef struct {
  /**
   * An `oxvdb_ray_space`.
   */
  uint32_t space;
  /**
   * An `oxvdb_crossing` (ignored by `_ray_crossings`, which returns them all).
   */
  uint32_t crossing;
  /**
   * The isosurface to hit, in the grid's value units; strictly inside the narrow band
   * (-background, background).
   */
  double isovalue;
  /**
   * Refinements of each crossing by further linear interpolation (OpenVDB's
   * `LinearSearchImpl` `Iterations`; 0 as OpenVDB's default), at most 64.
   */
  uint32_t iterations;
} oxvdb_ray_options;

/**
 * How `_volume_to_mesh` meshes. NULL options mean `oxvdb_volume_to_mesh_options_default`'s:
 * isovalue 0, adaptivity 0, relaxation on, quads kept (OpenVDB's defaults).
 */
typedef struct {
  /**
   * The value whose isosurface is meshed; not NaN.
   */
  double isovalue;
  /**
   * How much the mesh may coarsen where the surface is flat: 0 (one point per surface
   * cell) to 1.
   */
  double adaptivity;
  /**
   * With adaptivity above 0, moves the points of triangles that face against the
   * gradient (OpenVDB's `relaxDisorientedTriangles`).
   */
  bool relax_disoriented_triangles;
  /**
   * Split every quad into two triangles: the mesh then has no quads.
   */
  bool triangles_only;
} oxvdb_volume_to_mesh_options;

/**
 * One value of any type, as `_get` answers it: the region value of
 * [`oxvdb_accessor_prefix`].
 */
typedef union {
  float as_f32;
  double as_f64;
  int32_t as_i32;
  int64_t as_i64;
  /**
   * bool and mask grids.
   */
  bool as_bool;
  oxvdb_vec3f as_vec3f;
} oxvdb_tile_value;

/**
 * The public prefix of an accessor, layout version 2 (OXVDB_ACCESSOR_PREFIX_VERSION):
 * what the header's inline functions (`oxvdb_accessor_*_get_inline` ...) read, and write
 * for a voxel of a leaf cached for writing. The library brings it up to date at the end
 * of every accessor call. Not for direct use: call the inline functions.
 */
typedef struct {
  /**
   * The cached leaf's origin; (1, 1, 1), which no leaf has, while none is cached.
   */
  oxvdb_coord leaf_origin;
  /**
   * Nonzero if the cached leaf may be written in place (the cache holds only nodes
   * found for writing).
   */
  uint32_t writable;
  /**
   * The cached leaf's 512 values in x-major order (bool grids: 8 words of bits, voxel i
   * in bit i % 64 of word i / 64; mask grids: the value mask).
   */
  void *values;
  /**
   * The cached leaf's value mask: 8 words, voxel i in bit i % 64 of word i / 64.
   */
  uint64_t *value_mask;
  /**
   * The grid epoch the cache belongs to.
   */
  uint64_t epoch;
  /**
   * The grid's epoch, bumped by every change of its tree.
   */
  uint64_t *grid_epoch;
  /**
   * The state word of the grid handle's slot, readable as long as the process lives.
   */
  const uint64_t *grid_state;
  /**
   * `*grid_state` while the grid is live and not poisoned.
   */
  uint64_t grid_live;
  /**
   * The cached lower internal node (16^3 slots of 8^3 voxels, 128^3 in all): its
   * origin; (1, 1, 1), which no node has, while none is cached.
   */
  oxvdb_coord node_origin;
  /**
   * Its child mask: 64 words, slot `s` in bit `s % 64` of word `s / 64`, where
   * `s = ((x & 127) >> 3) << 8 | ((y & 127) >> 3) << 4 | ((z & 127) >> 3)`; a slot
   * without a child is a tile.
   */
  const uint64_t *node_child_mask;
  /**
   * Its tiles' active states, in the same layout (mask grids: the tiles' values).
   */
  const uint64_t *node_value_mask;
  /**
   * Its 4096 tile values in slot order (bool grids: one `bool` each; mask grids: none,
   * the value mask is the value).
   */
  const void *node_tiles;
  /**
   * The region of the accessor's last `_get` when neither the leaf nor the node holds
   * it: a tile of an upper node or the root, or background, one value and state
   * throughout. Its origin; (1, 1, 1), which no region has, while none is shown.
   */
  oxvdb_coord tile_origin;
  /**
   * `~(side - 1)` for the region's side (128 or 4096 voxels): `xyz` is in the region
   * if `(xyz.x & tile_mask) == tile_origin.x` and the same for y and z.
   */
  int32_t tile_mask;
  /**
   * What `_get` answers for every voxel of the region.
   */
  oxvdb_tile_value tile_value;
} oxvdb_accessor_prefix;

/**
 * A handle's slot as the header's inline functions read it (layout version 2). Not for
 * direct use.
 */
typedef struct {
  /**
   * Layout version << 48 | generation << 32 | tag while the handle is live.
   */
  uint64_t state;
  /**
   * The object.
   */
  void *body;
} oxvdb_handle_slot;

#ifdef __cplusplus
extern "C" {
#endif // __cplusplus

/**
 * The library's version, "MAJOR.MINOR.PATCH"; equals the header's OXVDB_VERSION_*
 * macros when header and library match.
 *
 * Ownership: a static string; do not free it. Valid: for the life of the program.
 * Threads: may be called from any thread at any time.
 */
const char *oxvdb_version(void);

/**
 * Makes an accessor of `grid`. It reads and writes `grid` until freed; if the grid
 * is freed first, calls on the accessor fail with OXVDB_STATUS_FREED_HANDLE.
 * Operations that free nodes (clear, prune, fill, add_tile) are detected, and the
 * accessor then forgets its cache before the next lookup.
 *
 * Ownership: `*accessor_out` is a new handle owned by the caller; free it with
 * `oxvdb_accessor_*_free` (before or after the grid). Threads: reads `grid` (the
 * grid pointer is non-const because the accessor may later write through it).
 */
oxvdb_status oxvdb_accessor_f32_new(oxvdb_grid_f32 *grid, oxvdb_accessor_f32 **accessor_out);

/**
 * Frees the accessor (not its grid). NULL is a no-op.
 *
 * Ownership: takes `accessor`; the pointer is dead afterwards. Threads: the
 * accessor's thread.
 */
oxvdb_status oxvdb_accessor_f32_free(oxvdb_accessor_f32 *accessor);

/**
 * The value at `xyz` (mask grids: the active state).
 *
 * Ownership: borrows both for the call. Threads: reads the grid; the
 * accessor's thread only.
 */
oxvdb_status oxvdb_accessor_f32_get(oxvdb_accessor_f32 *accessor,
                                    oxvdb_coord xyz,
                                    float *value_out);

/**
 * Value and active state at `xyz`.
 *
 * Ownership: borrows both for the call. Threads: reads the grid; the
 * accessor's thread only.
 */
oxvdb_status oxvdb_accessor_f32_probe(oxvdb_accessor_f32 *accessor,
                                      oxvdb_coord xyz,
                                      float *value_out,
                                      bool *active_out);

/**
 * Whether the voxel at `xyz` is active.
 *
 * Ownership: borrows both for the call. Threads: reads the grid; the
 * accessor's thread only.
 */
oxvdb_status oxvdb_accessor_f32_is_on(oxvdb_accessor_f32 *accessor,
                                      oxvdb_coord xyz,
                                      bool *active_out);

/**
 * Sets the value at `xyz` and marks it active (mask grids: only activates).
 *
 * Ownership: borrows both for the call. Threads: writes the grid: nothing else
 * may use it meanwhile.
 */
oxvdb_status oxvdb_accessor_f32_set(oxvdb_accessor_f32 *accessor, oxvdb_coord xyz, float value);

/**
 * Marks the voxel at `xyz` inactive, keeping its value.
 *
 * Ownership: borrows both for the call. Threads: writes the grid: nothing else
 * may use it meanwhile.
 */
oxvdb_status oxvdb_accessor_f32_set_off(oxvdb_accessor_f32 *accessor, oxvdb_coord xyz);

/**
 * Sets the value at `xyz`, keeping its active state (mask grids: no change;
 * OpenVDB's `setValueOnly`).
 *
 * Ownership: borrows both for the call. Threads: writes the grid: nothing else
 * may use it meanwhile.
 */
oxvdb_status oxvdb_accessor_f32_set_only(oxvdb_accessor_f32 *accessor,
                                         oxvdb_coord xyz,
                                         float value);

/**
 * Sets the active state of the voxel at `xyz`, keeping its value (OpenVDB's
 * `setActiveState`).
 *
 * Ownership: borrows both for the call. Threads: writes the grid: nothing else
 * may use it meanwhile.
 */
oxvdb_status oxvdb_accessor_f32_set_active(oxvdb_accessor_f32 *accessor,
                                           oxvdb_coord xyz,
                                           bool active);

/**
 * The leaf containing `xyz`, for stencils that cross leaf borders: `*found_out`
 * tells whether there is one (a tile or the background covers `xyz`
 * otherwise); `*leaf_out` is written only then.
 *
 * Ownership: the view's pointers point into the grid; do not free them. Valid:
 * until the grid is next changed or freed. Threads: reads the grid; the
 * accessor's thread only.
 */
oxvdb_status oxvdb_accessor_f32_probe_leaf(oxvdb_accessor_f32 *accessor,
                                           oxvdb_coord xyz,
                                           oxvdb_leaf_f32 *leaf_out,
                                           bool *found_out);

/**
 * Reads the values at `n` coordinates into `values_out[0..n]` through the
 * accessor's cache. `n == 0` allows NULL arrays; the arrays must not overlap.
 *
 * Ownership: borrows the arrays for the call. Threads: reads the grid; the
 * accessor's thread only.
 */
oxvdb_status oxvdb_accessor_f32_get_batch(oxvdb_accessor_f32 *accessor,
                                          const oxvdb_coord *coords,
                                          size_t n,
                                          float *values_out);

/**
 * The values at `center + offsets[k]` into `values_out[k]`, k < n: one call per
 * stencil, the role of OpenVDB's `moveTo` on its stencils (a 7-point Laplacian
 * passes its 7 offsets and calls this once per voxel). Points wrap at the i32
 * limits, as the engine's stencils and OpenVDB's `Coord::offsetBy` do. `n == 0`
 * allows NULL arrays.
 *
 * Ownership: borrows the arrays for the call. Threads: reads the grid; the
 * accessor's thread only.
 */
oxvdb_status oxvdb_accessor_f32_get_stencil(oxvdb_accessor_f32 *accessor,
                                            oxvdb_coord center,
                                            const oxvdb_coord *offsets,
                                            size_t n,
                                            float *values_out);

/**
 * Sets `values[i]` at `coords[i]` (active), in order, through the accessor's
 * cache. `n == 0` allows NULL arrays.
 *
 * Ownership: borrows the arrays for the call. Threads: writes the grid: nothing
 * else may use it meanwhile.
 */
oxvdb_status oxvdb_accessor_f32_set_batch(oxvdb_accessor_f32 *accessor,
                                          const oxvdb_coord *coords,
                                          const float *values,
                                          size_t n);

/**
 * Marks the voxels at `coords[i]` inactive, keeping their values, in order,
 * through the accessor's cache (a batch of `_set_off`). `n == 0` allows NULL.
 *
 * Ownership: borrows the array for the call. Threads: writes the grid: nothing
 * else may use it meanwhile.
 */
oxvdb_status oxvdb_accessor_f32_set_off_batch(oxvdb_accessor_f32 *accessor,
                                              const oxvdb_coord *coords,
                                              size_t n);

/**
 * Forgets the cached nodes (never needed for correctness: changes made other
 * than through this accessor are detected). Fails with OXVDB_STATUS_FREED_HANDLE
 * once the grid is freed, as every other call on the accessor does.
 *
 * Ownership: borrows `accessor` for the call. Threads: reads the grid; the
 * accessor's thread only.
 */
oxvdb_status oxvdb_accessor_f32_clear(oxvdb_accessor_f32 *accessor);

/**
 * Makes an accessor of `grid`. It reads and writes `grid` until freed; if the grid
 * is freed first, calls on the accessor fail with OXVDB_STATUS_FREED_HANDLE.
 * Operations that free nodes (clear, prune, fill, add_tile) are detected, and the
 * accessor then forgets its cache before the next lookup.
 *
 * Ownership: `*accessor_out` is a new handle owned by the caller; free it with
 * `oxvdb_accessor_*_free` (before or after the grid). Threads: reads `grid` (the
 * grid pointer is non-const because the accessor may later write through it).
 */
oxvdb_status oxvdb_accessor_f64_new(oxvdb_grid_f64 *grid, oxvdb_accessor_f64 **accessor_out);

/**
 * Frees the accessor (not its grid). NULL is a no-op.
 *
 * Ownership: takes `accessor`; the pointer is dead afterwards. Threads: the
 * accessor's thread.
 */
oxvdb_status oxvdb_accessor_f64_free(oxvdb_accessor_f64 *accessor);

/**
 * The value at `xyz` (mask grids: the active state).
 *
 * Ownership: borrows both for the call. Threads: reads the grid; the
 * accessor's thread only.
 */
oxvdb_status oxvdb_accessor_f64_get(oxvdb_accessor_f64 *accessor,
                                    oxvdb_coord xyz,
                                    double *value_out);

/**
 * Value and active state at `xyz`.
 *
 * Ownership: borrows both for the call. Threads: reads the grid; the
 * accessor's thread only.
 */
oxvdb_status oxvdb_accessor_f64_probe(oxvdb_accessor_f64 *accessor,
                                      oxvdb_coord xyz,
                                      double *value_out,
                                      bool *active_out);

/**
 * Whether the voxel at `xyz` is active.
 *
 * Ownership: borrows both for the call. Threads: reads the grid; the
 * accessor's thread only.
 */
oxvdb_status oxvdb_accessor_f64_is_on(oxvdb_accessor_f64 *accessor,
                                      oxvdb_coord xyz,
                                      bool *active_out);

/**
 * Sets the value at `xyz` and marks it active (mask grids: only activates).
 *
 * Ownership: borrows both for the call. Threads: writes the grid: nothing else
 * may use it meanwhile.
 */
oxvdb_status oxvdb_accessor_f64_set(oxvdb_accessor_f64 *accessor, oxvdb_coord xyz, double value);

/**
 * Marks the voxel at `xyz` inactive, keeping its value.
 *
 * Ownership: borrows both for the call. Threads: writes the grid: nothing else
 * may use it meanwhile.
 */
oxvdb_status oxvdb_accessor_f64_set_off(oxvdb_accessor_f64 *accessor, oxvdb_coord xyz);

/**
 * Sets the value at `xyz`, keeping its active state (mask grids: no change;
 * OpenVDB's `setValueOnly`).
 *
 * Ownership: borrows both for the call. Threads: writes the grid: nothing else
 * may use it meanwhile.
 */
oxvdb_status oxvdb_accessor_f64_set_only(oxvdb_accessor_f64 *accessor,
                                         oxvdb_coord xyz,
                                         double value);

/**
 * Sets the active state of the voxel at `xyz`, keeping its value (OpenVDB's
 * `setActiveState`).
 *
 * Ownership: borrows both for the call. Threads: writes the grid: nothing else
 * may use it meanwhile.
 */
oxvdb_status oxvdb_accessor_f64_set_active(oxvdb_accessor_f64 *accessor,
                                           oxvdb_coord xyz,
                                           bool active);

/**
 * The leaf containing `xyz`, for stencils that cross leaf borders: `*found_out`
 * tells whether there is one (a tile or the background covers `xyz`
 * otherwise); `*leaf_out` is written only then.
 *
 * Ownership: the view's pointers point into the grid; do not free them. Valid:
 * until the grid is next changed or freed. Threads: reads the grid; the
 * accessor's thread only.
 */
oxvdb_status oxvdb_accessor_f64_probe_leaf(oxvdb_accessor_f64 *accessor,
                                           oxvdb_coord xyz,
                                           oxvdb_leaf_f64 *leaf_out,
                                           bool *found_out);

/**
 * Reads the values at `n` coordinates into `values_out[0..n]` through the
 * accessor's cache. `n == 0` allows NULL arrays; the arrays must not overlap.
 *
 * Ownership: borrows the arrays for the call. Threads: reads the grid; the
 * accessor's thread only.
 */
oxvdb_status oxvdb_accessor_f64_get_batch(oxvdb_accessor_f64 *accessor,
                                          const oxvdb_coord *coords,
                                          size_t n,
                                          double *values_out);

/**
 * The values at `center + offsets[k]` into `values_out[k]`, k < n: one call per
 * stencil, the role of OpenVDB's `moveTo` on its stencils (a 7-point Laplacian
 * passes its 7 offsets and calls this once per voxel). Points wrap at the i32
 * limits, as the engine's stencils and OpenVDB's `Coord::offsetBy` do. `n == 0`
 * allows NULL arrays.
 *
 * Ownership: borrows the arrays for the call. Threads: reads the grid; the
 * accessor's thread only.
 */
oxvdb_status oxvdb_accessor_f64_get_stencil(oxvdb_accessor_f64 *accessor,
                                            oxvdb_coord center,
                                            const oxvdb_coord *offsets,
                                            size_t n,
                                            double *values_out);

/**
 * Sets `values[i]` at `coords[i]` (active), in order, through the accessor's
 * cache. `n == 0` allows NULL arrays.
 *
 * Ownership: borrows the arrays for the call. Threads: writes the grid: nothing
 * else may use it meanwhile.
 */
oxvdb_status oxvdb_accessor_f64_set_batch(oxvdb_accessor_f64 *accessor,
                                          const oxvdb_coord *coords,
                                          const double *values,
                                          size_t n);

/**
 * Marks the voxels at `coords[i]` inactive, keeping their values, in order,
 * through the accessor's cache (a batch of `_set_off`). `n == 0` allows NULL.
 *
 * Ownership: borrows the array for the call. Threads: writes the grid: nothing
 * else may use it meanwhile.
 */
oxvdb_status oxvdb_accessor_f64_set_off_batch(oxvdb_accessor_f64 *accessor,
                                              const oxvdb_coord *coords,
                                              size_t n);

/**
 * Forgets the cached nodes (never needed for correctness: changes made other
 * than through this accessor are detected). Fails with OXVDB_STATUS_FREED_HANDLE
 * once the grid is freed, as every other call on the accessor does.
 *
 * Ownership: borrows `accessor` for the call. Threads: reads the grid; the
 * accessor's thread only.
 */
oxvdb_status oxvdb_accessor_f64_clear(oxvdb_accessor_f64 *accessor);

/**
 * Makes an accessor of `grid`. It reads and writes `grid` until freed; if the grid
 * is freed first, calls on the accessor fail with OXVDB_STATUS_FREED_HANDLE.
 * Operations that free nodes (clear, prune, fill, add_tile) are detected, and the
 * accessor then forgets its cache before the next lookup.
 *
 * Ownership: `*accessor_out` is a new handle owned by the caller; free it with
 * `oxvdb_accessor_*_free` (before or after the grid). Threads: reads `grid` (the
 * grid pointer is non-const because the accessor may later write through it).
 */
oxvdb_status oxvdb_accessor_i32_new(oxvdb_grid_i32 *grid, oxvdb_accessor_i32 **accessor_out);

/**
 * Frees the accessor (not its grid). NULL is a no-op.
 *
 * Ownership: takes `accessor`; the pointer is dead afterwards. Threads: the
 * accessor's thread.
 */
oxvdb_status oxvdb_accessor_i32_free(oxvdb_accessor_i32 *accessor);

/**
 * The value at `xyz` (mask grids: the active state).
 *
 * Ownership: borrows both for the call. Threads: reads the grid; the
 * accessor's thread only.
 */
oxvdb_status oxvdb_accessor_i32_get(oxvdb_accessor_i32 *accessor,
                                    oxvdb_coord xyz,
                                    int32_t *value_out);

/**
 * Value and active state at `xyz`.
 *
 * Ownership: borrows both for the call. Threads: reads the grid; the
 * accessor's thread only.
 */
oxvdb_status oxvdb_accessor_i32_probe(oxvdb_accessor_i32 *accessor,
                                      oxvdb_coord xyz,
                                      int32_t *value_out,
                                      bool *active_out);

/**
 * Whether the voxel at `xyz` is active.
 *
 * Ownership: borrows both for the call. Threads: reads the grid; the
 * accessor's thread only.
 */
oxvdb_status oxvdb_accessor_i32_is_on(oxvdb_accessor_i32 *accessor,
                                      oxvdb_coord xyz,
                                      bool *active_out);

/**
 * Sets the value at `xyz` and marks it active (mask grids: only activates).
 *
 * Ownership: borrows both for the call. Threads: writes the grid: nothing else
 * may use it meanwhile.
 */
oxvdb_status oxvdb_accessor_i32_set(oxvdb_accessor_i32 *accessor, oxvdb_coord xyz, int32_t value);

/**
 * Marks the voxel at `xyz` inactive, keeping its value.
 *
 * Ownership: borrows both for the call. Threads: writes the grid: nothing else
 * may use it meanwhile.
 */
oxvdb_status oxvdb_accessor_i32_set_off(oxvdb_accessor_i32 *accessor, oxvdb_coord xyz);

/**
 * Sets the value at `xyz`, keeping its active state (mask grids: no change;
 * OpenVDB's `setValueOnly`).
 *
 * Ownership: borrows both for the call. Threads: writes the grid: nothing else
 * may use it meanwhile.
 */
oxvdb_status oxvdb_accessor_i32_set_only(oxvdb_accessor_i32 *accessor,
                                         oxvdb_coord xyz,
                                         int32_t value);

/**
 * Sets the active state of the voxel at `xyz`, keeping its value (OpenVDB's
 * `setActiveState`).
 *
 * Ownership: borrows both for the call. Threads: writes the grid: nothing else
 * may use it meanwhile.
 */
oxvdb_status oxvdb_accessor_i32_set_active(oxvdb_accessor_i32 *accessor,
                                           oxvdb_coord xyz,
                                           bool active);

/**
 * The leaf containing `xyz`, for stencils that cross leaf borders: `*found_out`
 * tells whether there is one (a tile or the background covers `xyz`
 * otherwise); `*leaf_out` is written only then.
 *
 * Ownership: the view's pointers point into the grid; do not free them. Valid:
 * until the grid is next changed or freed. Threads: reads the grid; the
 * accessor's thread only.
 */
oxvdb_status oxvdb_accessor_i32_probe_leaf(oxvdb_accessor_i32 *accessor,
                                           oxvdb_coord xyz,
                                           oxvdb_leaf_i32 *leaf_out,
                                           bool *found_out);

/**
 * Reads the values at `n` coordinates into `values_out[0..n]` through the
 * accessor's cache. `n == 0` allows NULL arrays; the arrays must not overlap.
 *
 * Ownership: borrows the arrays for the call. Threads: reads the grid; the
 * accessor's thread only.
 */
oxvdb_status oxvdb_accessor_i32_get_batch(oxvdb_accessor_i32 *accessor,
                                          const oxvdb_coord *coords,
                                          size_t n,
                                          int32_t *values_out);

/**
 * The values at `center + offsets[k]` into `values_out[k]`, k < n: one call per
 * stencil, the role of OpenVDB's `moveTo` on its stencils (a 7-point Laplacian
 * passes its 7 offsets and calls this once per voxel). Points wrap at the i32
 * limits, as the engine's stencils and OpenVDB's `Coord::offsetBy` do. `n == 0`
 * allows NULL arrays.
 *
 * Ownership: borrows the arrays for the call. Threads: reads the grid; the
 * accessor's thread only.
 */
oxvdb_status oxvdb_accessor_i32_get_stencil(oxvdb_accessor_i32 *accessor,
                                            oxvdb_coord center,
                                            const oxvdb_coord *offsets,
                                            size_t n,
                                            int32_t *values_out);

/**
 * Sets `values[i]` at `coords[i]` (active), in order, through the accessor's
 * cache. `n == 0` allows NULL arrays.
 *
 * Ownership: borrows the arrays for the call. Threads: writes the grid: nothing
 * else may use it meanwhile.
 */
oxvdb_status oxvdb_accessor_i32_set_batch(oxvdb_accessor_i32 *accessor,
                                          const oxvdb_coord *coords,
                                          const int32_t *values,
                                          size_t n);

/**
 * Marks the voxels at `coords[i]` inactive, keeping their values, in order,
 * through the accessor's cache (a batch of `_set_off`). `n == 0` allows NULL.
 *
 * Ownership: borrows the array for the call. Threads: writes the grid: nothing
 * else may use it meanwhile.
 */
oxvdb_status oxvdb_accessor_i32_set_off_batch(oxvdb_accessor_i32 *accessor,
                                              const oxvdb_coord *coords,
                                              size_t n);

/**
 * Forgets the cached nodes (never needed for correctness: changes made other
 * than through this accessor are detected). Fails with OXVDB_STATUS_FREED_HANDLE
 * once the grid is freed, as every other call on the accessor does.
 *
 * Ownership: borrows `accessor` for the call. Threads: reads the grid; the
 * accessor's thread only.
 */
oxvdb_status oxvdb_accessor_i32_clear(oxvdb_accessor_i32 *accessor);

/**
 * Makes an accessor of `grid`. It reads and writes `grid` until freed; if the grid
 * is freed first, calls on the accessor fail with OXVDB_STATUS_FREED_HANDLE.
 * Operations that free nodes (clear, prune, fill, add_tile) are detected, and the
 * accessor then forgets its cache before the next lookup.
 *
 * Ownership: `*accessor_out` is a new handle owned by the caller; free it with
 * `oxvdb_accessor_*_free` (before or after the grid). Threads: reads `grid` (the
 * grid pointer is non-const because the accessor may later write through it).
 */
oxvdb_status oxvdb_accessor_i64_new(oxvdb_grid_i64 *grid, oxvdb_accessor_i64 **accessor_out);

/**
 * Frees the accessor (not its grid). NULL is a no-op.
 *
 * Ownership: takes `accessor`; the pointer is dead afterwards. Threads: the
 * accessor's thread.
 */
oxvdb_status oxvdb_accessor_i64_free(oxvdb_accessor_i64 *accessor);

/**
 * The value at `xyz` (mask grids: the active state).
 *
 * Ownership: borrows both for the call. Threads: reads the grid; the
 * accessor's thread only.
 */
oxvdb_status oxvdb_accessor_i64_get(oxvdb_accessor_i64 *accessor,
                                    oxvdb_coord xyz,
                                    int64_t *value_out);

/**
 * Value and active state at `xyz`.
 *
 * Ownership: borrows both for the call. Threads: reads the grid; the
 * accessor's thread only.
 */
oxvdb_status oxvdb_accessor_i64_probe(oxvdb_accessor_i64 *accessor,
                                      oxvdb_coord xyz,
                                      int64_t *value_out,
                                      bool *active_out);

/**
 * Whether the voxel at `xyz` is active.
 *
 * Ownership: borrows both for the call. Threads: reads the grid; the
 * accessor's thread only.
 */
oxvdb_status oxvdb_accessor_i64_is_on(oxvdb_accessor_i64 *accessor,
                                      oxvdb_coord xyz,
                                      bool *active_out);

/**
 * Sets the value at `xyz` and marks it active (mask grids: only activates).
 *
 * Ownership: borrows both for the call. Threads: writes the grid: nothing else
 * may use it meanwhile.
 */
oxvdb_status oxvdb_accessor_i64_set(oxvdb_accessor_i64 *accessor, oxvdb_coord xyz, int64_t value);

/**
 * Marks the voxel at `xyz` inactive, keeping its value.
 *
 * Ownership: borrows both for the call. Threads: writes the grid: nothing else
 * may use it meanwhile.
 */
oxvdb_status oxvdb_accessor_i64_set_off(oxvdb_accessor_i64 *accessor, oxvdb_coord xyz);

/**
 * Sets the value at `xyz`, keeping its active state (mask grids: no change;
 * OpenVDB's `setValueOnly`).
 *
 * Ownership: borrows both for the call. Threads: writes the grid: nothing else
 * may use it meanwhile.
 */
oxvdb_status oxvdb_accessor_i64_set_only(oxvdb_accessor_i64 *accessor,
                                         oxvdb_coord xyz,
                                         int64_t value);

/**
 * Sets the active state of the voxel at `xyz`, keeping its value (OpenVDB's
 * `setActiveState`).
 *
 * Ownership: borrows both for the call. Threads: writes the grid: nothing else
 * may use it meanwhile.
 */
oxvdb_status oxvdb_accessor_i64_set_active(oxvdb_accessor_i64 *accessor,
                                           oxvdb_coord xyz,
                                           bool active);

/**
 * The leaf containing `xyz`, for stencils that cross leaf borders: `*found_out`
 * tells whether there is one (a tile or the background covers `xyz`
 * otherwise); `*leaf_out` is written only then.
 *
 * Ownership: the view's pointers point into the grid; do not free them. Valid:
 * until the grid is next changed or freed. Threads: reads the grid; the
 * accessor's thread only.
 */
oxvdb_status oxvdb_accessor_i64_probe_leaf(oxvdb_accessor_i64 *accessor,
                                           oxvdb_coord xyz,
                                           oxvdb_leaf_i64 *leaf_out,
                                           bool *found_out);

/**
 * Reads the values at `n` coordinates into `values_out[0..n]` through the
 * accessor's cache. `n == 0` allows NULL arrays; the arrays must not overlap.
 *
 * Ownership: borrows the arrays for the call. Threads: reads the grid; the
 * accessor's thread only.
 */
oxvdb_status oxvdb_accessor_i64_get_batch(oxvdb_accessor_i64 *accessor,
                                          const oxvdb_coord *coords,
                                          size_t n,
                                          int64_t *values_out);

/**
 * The values at `center + offsets[k]` into `values_out[k]`, k < n: one call per
 * stencil, the role of OpenVDB's `moveTo` on its stencils (a 7-point Laplacian
 * passes its 7 offsets and calls this once per voxel). Points wrap at the i32
 * limits, as the engine's stencils and OpenVDB's `Coord::offsetBy` do. `n == 0`
 * allows NULL arrays.
 *
 * Ownership: borrows the arrays for the call. Threads: reads the grid; the
 * accessor's thread only.
 */
oxvdb_status oxvdb_accessor_i64_get_stencil(oxvdb_accessor_i64 *accessor,
                                            oxvdb_coord center,
                                            const oxvdb_coord *offsets,
                                            size_t n,
                                            int64_t *values_out);

/**
 * Sets `values[i]` at `coords[i]` (active), in order, through the accessor's
 * cache. `n == 0` allows NULL arrays.
 *
 * Ownership: borrows the arrays for the call. Threads: writes the grid: nothing
 * else may use it meanwhile.
 */
oxvdb_status oxvdb_accessor_i64_set_batch(oxvdb_accessor_i64 *accessor,
                                          const oxvdb_coord *coords,
                                          const int64_t *values,
                                          size_t n);

/**
 * Marks the voxels at `coords[i]` inactive, keeping their values, in order,
 * through the accessor's cache (a batch of `_set_off`). `n == 0` allows NULL.
 *
 * Ownership: borrows the array for the call. Threads: writes the grid: nothing
 * else may use it meanwhile.
 */
oxvdb_status oxvdb_accessor_i64_set_off_batch(oxvdb_accessor_i64 *accessor,
                                              const oxvdb_coord *coords,
                                              size_t n);

/**
 * Forgets the cached nodes (never needed for correctness: changes made other
 * than through this accessor are detected). Fails with OXVDB_STATUS_FREED_HANDLE
 * once the grid is freed, as every other call on the accessor does.
 *
 * Ownership: borrows `accessor` for the call. Threads: reads the grid; the
 * accessor's thread only.
 */
oxvdb_status oxvdb_accessor_i64_clear(oxvdb_accessor_i64 *accessor);

/**
 * Makes an accessor of `grid`. It reads and writes `grid` until freed; if the grid
 * is freed first, calls on the accessor fail with OXVDB_STATUS_FREED_HANDLE.
 * Operations that free nodes (clear, prune, fill, add_tile) are detected, and the
 * accessor then forgets its cache before the next lookup.
 *
 * Ownership: `*accessor_out` is a new handle owned by the caller; free it with
 * `oxvdb_accessor_*_free` (before or after the grid). Threads: reads `grid` (the
 * grid pointer is non-const because the accessor may later write through it).
 */
oxvdb_status oxvdb_accessor_bool_new(oxvdb_grid_bool *grid, oxvdb_accessor_bool **accessor_out);

/**
 * Frees the accessor (not its grid). NULL is a no-op.
 *
 * Ownership: takes `accessor`; the pointer is dead afterwards. Threads: the
 * accessor's thread.
 */
oxvdb_status oxvdb_accessor_bool_free(oxvdb_accessor_bool *accessor);

/**
 * The value at `xyz` (mask grids: the active state).
 *
 * Ownership: borrows both for the call. Threads: reads the grid; the
 * accessor's thread only.
 */
oxvdb_status oxvdb_accessor_bool_get(oxvdb_accessor_bool *accessor,
                                     oxvdb_coord xyz,
                                     bool *value_out);

/**
 * Value and active state at `xyz`.
 *
 * Ownership: borrows both for the call. Threads: reads the grid; the
 * accessor's thread only.
 */
oxvdb_status oxvdb_accessor_bool_probe(oxvdb_accessor_bool *accessor,
                                       oxvdb_coord xyz,
                                       bool *value_out,
                                       bool *active_out);

/**
 * Whether the voxel at `xyz` is active.
 *
 * Ownership: borrows both for the call. Threads: reads the grid; the
 * accessor's thread only.
 */
oxvdb_status oxvdb_accessor_bool_is_on(oxvdb_accessor_bool *accessor,
                                       oxvdb_coord xyz,
                                       bool *active_out);

/**
 * Sets the value at `xyz` and marks it active (mask grids: only activates).
 *
 * Ownership: borrows both for the call. Threads: writes the grid: nothing else
 * may use it meanwhile.
 */
oxvdb_status oxvdb_accessor_bool_set(oxvdb_accessor_bool *accessor, oxvdb_coord xyz, bool value);

/**
 * Marks the voxel at `xyz` inactive, keeping its value.
 *
 * Ownership: borrows both for the call. Threads: writes the grid: nothing else
 * may use it meanwhile.
 */
oxvdb_status oxvdb_accessor_bool_set_off(oxvdb_accessor_bool *accessor, oxvdb_coord xyz);

/**
 * Sets the value at `xyz`, keeping its active state (mask grids: no change;
 * OpenVDB's `setValueOnly`).
 *
 * Ownership: borrows both for the call. Threads: writes the grid: nothing else
 * may use it meanwhile.
 */
oxvdb_status oxvdb_accessor_bool_set_only(oxvdb_accessor_bool *accessor,
                                          oxvdb_coord xyz,
                                          bool value);

/**
 * Sets the active state of the voxel at `xyz`, keeping its value (OpenVDB's
 * `setActiveState`).
 *
 * Ownership: borrows both for the call. Threads: writes the grid: nothing else
 * may use it meanwhile.
 */
oxvdb_status oxvdb_accessor_bool_set_active(oxvdb_accessor_bool *accessor,
                                            oxvdb_coord xyz,
                                            bool active);

/**
 * The leaf containing `xyz`, for stencils that cross leaf borders: `*found_out`
 * tells whether there is one (a tile or the background covers `xyz`
 * otherwise); `*leaf_out` is written only then.
 *
 * Ownership: the view's pointers point into the grid; do not free them. Valid:
 * until the grid is next changed or freed. Threads: reads the grid; the
 * accessor's thread only.
 */
oxvdb_status oxvdb_accessor_bool_probe_leaf(oxvdb_accessor_bool *accessor,
                                            oxvdb_coord xyz,
                                            oxvdb_leaf_bool *leaf_out,
                                            bool *found_out);

/**
 * Reads the values at `n` coordinates into `values_out[0..n]` through the
 * accessor's cache. `n == 0` allows NULL arrays; the arrays must not overlap.
 *
 * Ownership: borrows the arrays for the call. Threads: reads the grid; the
 * accessor's thread only.
 */
oxvdb_status oxvdb_accessor_bool_get_batch(oxvdb_accessor_bool *accessor,
                                           const oxvdb_coord *coords,
                                           size_t n,
                                           bool *values_out);

/**
 * The values at `center + offsets[k]` into `values_out[k]`, k < n: one call per
 * stencil, the role of OpenVDB's `moveTo` on its stencils (a 7-point Laplacian
 * passes its 7 offsets and calls this once per voxel). Points wrap at the i32
 * limits, as the engine's stencils and OpenVDB's `Coord::offsetBy` do. `n == 0`
 * allows NULL arrays.
 *
 * Ownership: borrows the arrays for the call. Threads: reads the grid; the
 * accessor's thread only.
 */
oxvdb_status oxvdb_accessor_bool_get_stencil(oxvdb_accessor_bool *accessor,
                                             oxvdb_coord center,
                                             const oxvdb_coord *offsets,
                                             size_t n,
                                             bool *values_out);

/**
 * Sets `values[i]` at `coords[i]` (active), in order, through the accessor's
 * cache. `n == 0` allows NULL arrays.
 *
 * Ownership: borrows the arrays for the call. Threads: writes the grid: nothing
 * else may use it meanwhile.
 */
oxvdb_status oxvdb_accessor_bool_set_batch(oxvdb_accessor_bool *accessor,
                                           const oxvdb_coord *coords,
                                           const bool *values,
                                           size_t n);

/**
 * Marks the voxels at `coords[i]` inactive, keeping their values, in order,
 * through the accessor's cache (a batch of `_set_off`). `n == 0` allows NULL.
 *
 * Ownership: borrows the array for the call. Threads: writes the grid: nothing
 * else may use it meanwhile.
 */
oxvdb_status oxvdb_accessor_bool_set_off_batch(oxvdb_accessor_bool *accessor,
                                               const oxvdb_coord *coords,
                                               size_t n);

/**
 * Forgets the cached nodes (never needed for correctness: changes made other
 * than through this accessor are detected). Fails with OXVDB_STATUS_FREED_HANDLE
 * once the grid is freed, as every other call on the accessor does.
 *
 * Ownership: borrows `accessor` for the call. Threads: reads the grid; the
 * accessor's thread only.
 */
oxvdb_status oxvdb_accessor_bool_clear(oxvdb_accessor_bool *accessor);

/**
 * Makes an accessor of `grid`. It reads and writes `grid` until freed; if the grid
 * is freed first, calls on the accessor fail with OXVDB_STATUS_FREED_HANDLE.
 * Operations that free nodes (clear, prune, fill, add_tile) are detected, and the
 * accessor then forgets its cache before the next lookup.
 *
 * Ownership: `*accessor_out` is a new handle owned by the caller; free it with
 * `oxvdb_accessor_*_free` (before or after the grid). Threads: reads `grid` (the
 * grid pointer is non-const because the accessor may later write through it).
 */
oxvdb_status oxvdb_accessor_vec3f_new(oxvdb_grid_vec3f *grid, oxvdb_accessor_vec3f **accessor_out);

/**
 * Frees the accessor (not its grid). NULL is a no-op.
 *
 * Ownership: takes `accessor`; the pointer is dead afterwards. Threads: the
 * accessor's thread.
 */
oxvdb_status oxvdb_accessor_vec3f_free(oxvdb_accessor_vec3f *accessor);

/**
 * The value at `xyz` (mask grids: the active state).
 *
 * Ownership: borrows both for the call. Threads: reads the grid; the
 * accessor's thread only.
 */
oxvdb_status oxvdb_accessor_vec3f_get(oxvdb_accessor_vec3f *accessor,
                                      oxvdb_coord xyz,
                                      oxvdb_vec3f *value_out);

/**
 * Value and active state at `xyz`.
 *
 * Ownership: borrows both for the call. Threads: reads the grid; the
 * accessor's thread only.
 */
oxvdb_status oxvdb_accessor_vec3f_probe(oxvdb_accessor_vec3f *accessor,
                                        oxvdb_coord xyz,
                                        oxvdb_vec3f *value_out,
                                        bool *active_out);

/**
 * Whether the voxel at `xyz` is active.
 *
 * Ownership: borrows both for the call. Threads: reads the grid; the
 * accessor's thread only.
 */
oxvdb_status oxvdb_accessor_vec3f_is_on(oxvdb_accessor_vec3f *accessor,
                                        oxvdb_coord xyz,
                                        bool *active_out);

/**
 * Sets the value at `xyz` and marks it active (mask grids: only activates).
 *
 * Ownership: borrows both for the call. Threads: writes the grid: nothing else
 * may use it meanwhile.
 */
oxvdb_status oxvdb_accessor_vec3f_set(oxvdb_accessor_vec3f *accessor,
                                      oxvdb_coord xyz,
                                      oxvdb_vec3f value);

/**
 * Marks the voxel at `xyz` inactive, keeping its value.
 *
 * Ownership: borrows both for the call. Threads: writes the grid: nothing else
 * may use it meanwhile.
 */
oxvdb_status oxvdb_accessor_vec3f_set_off(oxvdb_accessor_vec3f *accessor, oxvdb_coord xyz);

/**
 * Sets the value at `xyz`, keeping its active state (mask grids: no change;
 * OpenVDB's `setValueOnly`).
 *
 * Ownership: borrows both for the call. Threads: writes the grid: nothing else
 * may use it meanwhile.
 */
oxvdb_status oxvdb_accessor_vec3f_set_only(oxvdb_accessor_vec3f *accessor,
                                           oxvdb_coord xyz,
                                           oxvdb_vec3f value);

/**
 * Sets the active state of the voxel at `xyz`, keeping its value (OpenVDB's
 * `setActiveState`).
 *
 * Ownership: borrows both for the call. Threads: writes the grid: nothing else
 * may use it meanwhile.
 */
oxvdb_status oxvdb_accessor_vec3f_set_active(oxvdb_accessor_vec3f *accessor,
                                             oxvdb_coord xyz,
                                             bool active);

/**
 * The leaf containing `xyz`, for stencils that cross leaf borders: `*found_out`
 * tells whether there is one (a tile or the background covers `xyz`
 * otherwise); `*leaf_out` is written only then.
 *
 * Ownership: the view's pointers point into the grid; do not free them. Valid:
 * until the grid is next changed or freed. Threads: reads the grid; the
 * accessor's thread only.
 */
oxvdb_status oxvdb_accessor_vec3f_probe_leaf(oxvdb_accessor_vec3f *accessor,
                                             oxvdb_coord xyz,
                                             oxvdb_leaf_vec3f *leaf_out,
                                             bool *found_out);

/**
 * Reads the values at `n` coordinates into `values_out[0..n]` through the
 * accessor's cache. `n == 0` allows NULL arrays; the arrays must not overlap.
 *
 * Ownership: borrows the arrays for the call. Threads: reads the grid; the
 * accessor's thread only.
 */
oxvdb_status oxvdb_accessor_vec3f_get_batch(oxvdb_accessor_vec3f *accessor,
                                            const oxvdb_coord *coords,
                                            size_t n,
                                            oxvdb_vec3f *values_out);

/**
 * The values at `center + offsets[k]` into `values_out[k]`, k < n: one call per
 * stencil, the role of OpenVDB's `moveTo` on its stencils (a 7-point Laplacian
 * passes its 7 offsets and calls this once per voxel). Points wrap at the i32
 * limits, as the engine's stencils and OpenVDB's `Coord::offsetBy` do. `n == 0`
 * allows NULL arrays.
 *
 * Ownership: borrows the arrays for the call. Threads: reads the grid; the
 * accessor's thread only.
 */
oxvdb_status oxvdb_accessor_vec3f_get_stencil(oxvdb_accessor_vec3f *accessor,
                                              oxvdb_coord center,
                                              const oxvdb_coord *offsets,
                                              size_t n,
                                              oxvdb_vec3f *values_out);

/**
 * Sets `values[i]` at `coords[i]` (active), in order, through the accessor's
 * cache. `n == 0` allows NULL arrays.
 *
 * Ownership: borrows the arrays for the call. Threads: writes the grid: nothing
 * else may use it meanwhile.
 */
oxvdb_status oxvdb_accessor_vec3f_set_batch(oxvdb_accessor_vec3f *accessor,
                                            const oxvdb_coord *coords,
                                            const oxvdb_vec3f *values,
                                            size_t n);

/**
 * Marks the voxels at `coords[i]` inactive, keeping their values, in order,
 * through the accessor's cache (a batch of `_set_off`). `n == 0` allows NULL.
 *
 * Ownership: borrows the array for the call. Threads: writes the grid: nothing
 * else may use it meanwhile.
 */
oxvdb_status oxvdb_accessor_vec3f_set_off_batch(oxvdb_accessor_vec3f *accessor,
                                                const oxvdb_coord *coords,
                                                size_t n);

/**
 * Forgets the cached nodes (never needed for correctness: changes made other
 * than through this accessor are detected). Fails with OXVDB_STATUS_FREED_HANDLE
 * once the grid is freed, as every other call on the accessor does.
 *
 * Ownership: borrows `accessor` for the call. Threads: reads the grid; the
 * accessor's thread only.
 */
oxvdb_status oxvdb_accessor_vec3f_clear(oxvdb_accessor_vec3f *accessor);

/**
 * Makes an accessor of `grid`. It reads and writes `grid` until freed; if the grid
 * is freed first, calls on the accessor fail with OXVDB_STATUS_FREED_HANDLE.
 * Operations that free nodes (clear, prune, fill, add_tile) are detected, and the
 * accessor then forgets its cache before the next lookup.
 *
 * Ownership: `*accessor_out` is a new handle owned by the caller; free it with
 * `oxvdb_accessor_*_free` (before or after the grid). Threads: reads `grid` (the
 * grid pointer is non-const because the accessor may later write through it).
 */
oxvdb_status oxvdb_accessor_mask_new(oxvdb_grid_mask *grid, oxvdb_accessor_mask **accessor_out);

/**
 * Frees the accessor (not its grid). NULL is a no-op.
 *
 * Ownership: takes `accessor`; the pointer is dead afterwards. Threads: the
 * accessor's thread.
 */
oxvdb_status oxvdb_accessor_mask_free(oxvdb_accessor_mask *accessor);

/**
 * The value at `xyz` (mask grids: the active state).
 *
 * Ownership: borrows both for the call. Threads: reads the grid; the
 * accessor's thread only.
 */
oxvdb_status oxvdb_accessor_mask_get(oxvdb_accessor_mask *accessor,
                                     oxvdb_coord xyz,
                                     bool *value_out);

/**
 * Value and active state at `xyz`.
 *
 * Ownership: borrows both for the call. Threads: reads the grid; the
 * accessor's thread only.
 */
oxvdb_status oxvdb_accessor_mask_probe(oxvdb_accessor_mask *accessor,
                                       oxvdb_coord xyz,
                                       bool *value_out,
                                       bool *active_out);

/**
 * Whether the voxel at `xyz` is active.
 *
 * Ownership: borrows both for the call. Threads: reads the grid; the
 * accessor's thread only.
 */
oxvdb_status oxvdb_accessor_mask_is_on(oxvdb_accessor_mask *accessor,
                                       oxvdb_coord xyz,
                                       bool *active_out);

/**
 * Sets the value at `xyz` and marks it active (mask grids: only activates).
 *
 * Ownership: borrows both for the call. Threads: writes the grid: nothing else
 * may use it meanwhile.
 */
oxvdb_status oxvdb_accessor_mask_set(oxvdb_accessor_mask *accessor, oxvdb_coord xyz, bool value);

/**
 * Marks the voxel at `xyz` inactive, keeping its value.
 *
 * Ownership: borrows both for the call. Threads: writes the grid: nothing else
 * may use it meanwhile.
 */
oxvdb_status oxvdb_accessor_mask_set_off(oxvdb_accessor_mask *accessor, oxvdb_coord xyz);

/**
 * Sets the value at `xyz`, keeping its active state (mask grids: no change;
 * OpenVDB's `setValueOnly`).
 *
 * Ownership: borrows both for the call. Threads: writes the grid: nothing else
 * may use it meanwhile.
 */
oxvdb_status oxvdb_accessor_mask_set_only(oxvdb_accessor_mask *accessor,
                                          oxvdb_coord xyz,
                                          bool value);

/**
 * Sets the active state of the voxel at `xyz`, keeping its value (OpenVDB's
 * `setActiveState`).
 *
 * Ownership: borrows both for the call. Threads: writes the grid: nothing else
 * may use it meanwhile.
 */
oxvdb_status oxvdb_accessor_mask_set_active(oxvdb_accessor_mask *accessor,
                                            oxvdb_coord xyz,
                                            bool active);

/**
 * The leaf containing `xyz`, for stencils that cross leaf borders: `*found_out`
 * tells whether there is one (a tile or the background covers `xyz`
 * otherwise); `*leaf_out` is written only then.
 *
 * Ownership: the view's pointers point into the grid; do not free them. Valid:
 * until the grid is next changed or freed. Threads: reads the grid; the
 * accessor's thread only.
 */
oxvdb_status oxvdb_accessor_mask_probe_leaf(oxvdb_accessor_mask *accessor,
                                            oxvdb_coord xyz,
                                            oxvdb_leaf_mask *leaf_out,
                                            bool *found_out);

/**
 * Reads the values at `n` coordinates into `values_out[0..n]` through the
 * accessor's cache. `n == 0` allows NULL arrays; the arrays must not overlap.
 *
 * Ownership: borrows the arrays for the call. Threads: reads the grid; the
 * accessor's thread only.
 */
oxvdb_status oxvdb_accessor_mask_get_batch(oxvdb_accessor_mask *accessor,
                                           const oxvdb_coord *coords,
                                           size_t n,
                                           bool *values_out);

/**
 * The values at `center + offsets[k]` into `values_out[k]`, k < n: one call per
 * stencil, the role of OpenVDB's `moveTo` on its stencils (a 7-point Laplacian
 * passes its 7 offsets and calls this once per voxel). Points wrap at the i32
 * limits, as the engine's stencils and OpenVDB's `Coord::offsetBy` do. `n == 0`
 * allows NULL arrays.
 *
 * Ownership: borrows the arrays for the call. Threads: reads the grid; the
 * accessor's thread only.
 */
oxvdb_status oxvdb_accessor_mask_get_stencil(oxvdb_accessor_mask *accessor,
                                             oxvdb_coord center,
                                             const oxvdb_coord *offsets,
                                             size_t n,
                                             bool *values_out);

/**
 * Sets `values[i]` at `coords[i]` (active), in order, through the accessor's
 * cache. `n == 0` allows NULL arrays.
 *
 * Ownership: borrows the arrays for the call. Threads: writes the grid: nothing
 * else may use it meanwhile.
 */
oxvdb_status oxvdb_accessor_mask_set_batch(oxvdb_accessor_mask *accessor,
                                           const oxvdb_coord *coords,
                                           const bool *values,
                                           size_t n);

/**
 * Marks the voxels at `coords[i]` inactive, keeping their values, in order,
 * through the accessor's cache (a batch of `_set_off`). `n == 0` allows NULL.
 *
 * Ownership: borrows the array for the call. Threads: writes the grid: nothing
 * else may use it meanwhile.
 */
oxvdb_status oxvdb_accessor_mask_set_off_batch(oxvdb_accessor_mask *accessor,
                                               const oxvdb_coord *coords,
                                               size_t n);

/**
 * Forgets the cached nodes (never needed for correctness: changes made other
 * than through this accessor are detected). Fails with OXVDB_STATUS_FREED_HANDLE
 * once the grid is freed, as every other call on the accessor does.
 *
 * Ownership: borrows `accessor` for the call. Threads: reads the grid; the
 * accessor's thread only.
 */
oxvdb_status oxvdb_accessor_mask_clear(oxvdb_accessor_mask *accessor);

/**
 * Combines `b` into `a` in place (`op`, an `oxvdb_composite_op`). Max, min, sum
 * and product combine every value and tile of `a` with `b`'s at the same place
 * (OpenVDB's combineExtended, no pruning): the result is active where either
 * grid is, and the backgrounds combine too. Replace makes the active set the
 * union of both and writes `b`'s active values (tiles as tiles) over `a`'s.
 * `b` is left unchanged and may be `a` itself. Frees nodes of `a` (its
 * accessors forget their caches; iterators and cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_f32_composite(oxvdb_grid_f32 *a, const oxvdb_grid_f32 *b, uint32_t op);

/**
 * Combines `b` into `a` in place (`op`, an `oxvdb_composite_op`). Max, min, sum
 * and product combine every value and tile of `a` with `b`'s at the same place
 * (OpenVDB's combineExtended, no pruning): the result is active where either
 * grid is, and the backgrounds combine too. Replace makes the active set the
 * union of both and writes `b`'s active values (tiles as tiles) over `a`'s.
 * `b` is left unchanged and may be `a` itself. Frees nodes of `a` (its
 * accessors forget their caches; iterators and cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_f64_composite(oxvdb_grid_f64 *a, const oxvdb_grid_f64 *b, uint32_t op);

/**
 * Combines `b` into `a` in place (`op`, an `oxvdb_composite_op`). Max, min, sum
 * and product combine every value and tile of `a` with `b`'s at the same place
 * (OpenVDB's combineExtended, no pruning): the result is active where either
 * grid is, and the backgrounds combine too. Replace makes the active set the
 * union of both and writes `b`'s active values (tiles as tiles) over `a`'s.
 * `b` is left unchanged and may be `a` itself. Frees nodes of `a` (its
 * accessors forget their caches; iterators and cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_i32_composite(oxvdb_grid_i32 *a, const oxvdb_grid_i32 *b, uint32_t op);

/**
 * Combines `b` into `a` in place (`op`, an `oxvdb_composite_op`). Max, min, sum
 * and product combine every value and tile of `a` with `b`'s at the same place
 * (OpenVDB's combineExtended, no pruning): the result is active where either
 * grid is, and the backgrounds combine too. Replace makes the active set the
 * union of both and writes `b`'s active values (tiles as tiles) over `a`'s.
 * `b` is left unchanged and may be `a` itself. Frees nodes of `a` (its
 * accessors forget their caches; iterators and cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_i64_composite(oxvdb_grid_i64 *a, const oxvdb_grid_i64 *b, uint32_t op);

/**
 * Combines `b` into `a` in place (`op`, an `oxvdb_composite_op`). Max, min, sum
 * and product combine every value and tile of `a` with `b`'s at the same place
 * (OpenVDB's combineExtended, no pruning): the result is active where either
 * grid is, and the backgrounds combine too. Replace makes the active set the
 * union of both and writes `b`'s active values (tiles as tiles) over `a`'s.
 * `b` is left unchanged and may be `a` itself. Frees nodes of `a` (its
 * accessors forget their caches; iterators and cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_bool_composite(oxvdb_grid_bool *a, const oxvdb_grid_bool *b, uint32_t op);

/**
 * Combines `b` into `a` in place (`op`, an `oxvdb_composite_op`). Max, min, sum
 * and product combine every value and tile of `a` with `b`'s at the same place
 * (OpenVDB's combineExtended, no pruning): the result is active where either
 * grid is, and the backgrounds combine too. Replace makes the active set the
 * union of both and writes `b`'s active values (tiles as tiles) over `a`'s.
 * `b` is left unchanged and may be `a` itself. Frees nodes of `a` (its
 * accessors forget their caches; iterators and cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_vec3f_composite(oxvdb_grid_vec3f *a,
                                        const oxvdb_grid_vec3f *b,
                                        uint32_t op);

/**
 * Turns the level set `grid` into a fog volume in place (OpenVDB's
 * `tools::sdfToFogVolume`): the interior band becomes the ramp
 * `phi / -|cutoff|`, 0 at the surface and 1 at depth `|cutoff|` (world units, as
 * the values), active where positive; interior tiles become active tiles of 1;
 * the rest inactive 0, the new background; the class becomes "fog volume". The
 * cutoff is clamped to the band's most negative value: pass FLT_MAX / DBL_MAX
 * (OpenVDB's default) to ramp across the whole interior band; a cutoff narrower
 * than the band gives values above 1 beyond it, as in OpenVDB. Fails with
 * OXVDB_STATUS_INVALID_ARGUMENT, changing nothing, if the class is not
 * "level set" or `cutoff` is NaN.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`; runs on the
 * library's thread pool; the result is the same at any thread count.
 */
oxvdb_status oxvdb_grid_f32_sdf_to_fog_volume(oxvdb_grid_f32 *grid, float cutoff);

/**
 * The interior of the signed distance field `grid` as a new bool grid (OpenVDB's
 * `tools::sdfInteriorMask`): true and active at every voxel, active or not, whose
 * value is below `iso` (clamped to the background minus 1e-8 for float, 1e-15
 * for double), and at the internal nodes' tiles whose value at their origin is;
 * false and inactive elsewhere; root tiles are dropped, as in OpenVDB. The mask
 * has `grid`'s transform, no name and no metadata. Any grid class is accepted.
 * Fails with OXVDB_STATUS_INVALID_ARGUMENT if `iso` is NaN.
 *
 * Ownership: `*mask_out` is a new handle owned by the caller; free it with
 * `oxvdb_grid_bool_free`. Threads: reads `grid`; runs on the library's thread
 * pool; the result is the same at any thread count.
 */
oxvdb_status oxvdb_grid_f32_sdf_interior_mask(const oxvdb_grid_f32 *grid,
                                              float iso,
                                              oxvdb_grid_bool **mask_out);

/**
 * Copies the value (active or not) of every voxel of `bbox` (inclusive, index
 * space) from `grid` into the caller's array `data` of `len` values, in
 * `layout` (OpenVDB's `tools::copyToDense`); values of `data` past the box's
 * `nx * ny * nz` are left alone. Fails, writing nothing, with
 * OXVDB_STATUS_BAD_BBOX for an empty box, OXVDB_STATUS_BUFFER_TOO_SMALL if the
 * box has more voxels than `len`, OXVDB_STATUS_INVALID_ENUM for an unknown
 * layout.
 *
 * Ownership: borrows `grid` and writes `data` (which must hold `len`
 * initialized values; NULL only with `len` 0) for the call. Threads: reads `grid`; runs in parallel inside.
 */
oxvdb_status oxvdb_grid_f32_copy_to_dense(const oxvdb_grid_f32 *grid,
                                          oxvdb_bbox bbox,
                                          uint32_t layout,
                                          float *data,
                                          size_t len);

/**
 * Copies every voxel of `bbox` from the caller's array `data` of `len` values
 * in `layout` into `grid`, sparsified as OpenVDB's `tools::copyFromDense`:
 * values within `tolerance` (>= 0) of the background become inactive background
 * voxels, the others active; blocks that end up constant become tiles and
 * constant lower and upper nodes tiles (their median value). Voxels outside the
 * box keep their values. Fails, changing nothing, as `_copy_to_dense`, and with
 * OXVDB_STATUS_INVALID_ARGUMENT for a negative or NaN tolerance.
 *
 * Ownership: borrows `grid` and reads `data` (which must hold `len` values) for
 * the call. Threads: writes `grid`; runs in parallel inside.
 */
oxvdb_status oxvdb_grid_f32_copy_from_dense(oxvdb_grid_f32 *grid,
                                            oxvdb_bbox bbox,
                                            uint32_t layout,
                                            const float *data,
                                            size_t len,
                                            float tolerance);

/**
 * The part of `grid` inside the world-space box `[min, max]`
 * (`keep_interior`) or outside it, as a new grid with `grid`'s transform, name
 * and metadata (OpenVDB's `tools::clip(grid, bbox, keepInterior)`, node for
 * node): the box covers the voxels from `floor` of its lowest corner in index
 * space to `floor` of its highest. Kept voxels keep their values and states;
 * the others become inactive background; internal tiles come out inactive (as
 * in OpenVDB). For a level set (class "level set"), the interior counts as
 * covered by the grid, so clipping keeps a closed solid. Fails with
 * OXVDB_STATUS_INVALID_ARGUMENT if a corner is not finite, `min` is above `max`
 * on some axis, or the box lies beyond the index range.
 *
 * Ownership: `*clipped_out` is a new handle owned by the caller; free it with
 * `_free`. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f32_clip_box(const oxvdb_grid_f32 *grid,
                                     oxvdb_vec3d min,
                                     oxvdb_vec3d max,
                                     bool keep_interior,
                                     oxvdb_grid_f32 **clipped_out);

/**
 * The part of `grid` where `mask` is active (`keep_interior`) or where it is
 * not, as `_clip_box` but by a mask (OpenVDB's `tools::clip(grid, mask,
 * keepInterior)`). `mask` must have `grid`'s transform (OpenVDB would resample
 * it; this library refuses with OXVDB_STATUS_INVALID_ARGUMENT).
 *
 * Ownership: `*clipped_out` is a new handle owned by the caller; free it with
 * `_free`. Threads: reads `grid` and `mask`.
 */
oxvdb_status oxvdb_grid_f32_clip_mask(const oxvdb_grid_f32 *grid,
                                      const oxvdb_grid_mask *mask,
                                      bool keep_interior,
                                      oxvdb_grid_f32 **clipped_out);

/**
 * `grid` resampled into the index space of the affine map `index_to_world`
 * with `sampler` (an `oxvdb_sampler`), as OpenVDB's `tools::doResampleToMatch`
 * (its `GridTransformer`, run serially): a new grid with that transform and
 * `grid`'s background, name and metadata. Non-background tiles and every leaf
 * are mapped, the output voxels they cover sampled (active where a stencil
 * voxel is); a level set (class "level set") is clipped to its active voxels,
 * pruned and signed-flood-filled. Bit-identical to OpenVDB where the maps'
 * arithmetic is exact (dyadic voxel sizes and offsets), otherwise within the
 * rounding of sample positions. Fails with OXVDB_STATUS_SINGULAR_TRANSFORM for
 * a map that is not invertible, OXVDB_STATUS_INVALID_ENUM for an unknown
 * sampler, OXVDB_STATUS_INVALID_ARGUMENT if the result would be too large.
 *
 * Ownership: `*resampled_out` is a new handle owned by the caller; free it with
 * `_free`. Threads: reads `grid`; runs on the library's thread pool; the result
 * is the same at any thread count.
 */
oxvdb_status oxvdb_grid_f32_resample(const oxvdb_grid_f32 *grid,
                                     const oxvdb_mat34 *index_to_world,
                                     uint32_t sampler,
                                     oxvdb_grid_f32 **resampled_out);

/**
 * As `_resample`, but a level set stays one, as OpenVDB's
 * `tools::resampleToMatch` intends: OpenVDB rebuilds it through a mesh; this
 * library resamples it with `sampler`, gives it a band of its old half width in
 * voxels of the new size and renormalizes it (HJWENO5, TVD-RK1, 3 iterations),
 * which agrees with OpenVDB's rebuild near the surface within about a tenth of
 * a voxel. A level set needs uniform voxels in both transforms
 * (OXVDB_STATUS_INVALID_ARGUMENT otherwise). Other grids: as `_resample`.
 *
 * Ownership: `*resampled_out` is a new handle owned by the caller; free it with
 * `_free`. Threads: reads `grid`; runs on the library's thread pool; the result
 * is the same at any thread count.
 */
oxvdb_status oxvdb_grid_f32_resample_to_match(const oxvdb_grid_f32 *grid,
                                              const oxvdb_mat34 *index_to_world,
                                              uint32_t sampler,
                                              oxvdb_grid_f32 **resampled_out);

/**
 * Turns the level set `grid` into a fog volume in place (OpenVDB's
 * `tools::sdfToFogVolume`): the interior band becomes the ramp
 * `phi / -|cutoff|`, 0 at the surface and 1 at depth `|cutoff|` (world units, as
 * the values), active where positive; interior tiles become active tiles of 1;
 * the rest inactive 0, the new background; the class becomes "fog volume". The
 * cutoff is clamped to the band's most negative value: pass FLT_MAX / DBL_MAX
 * (OpenVDB's default) to ramp across the whole interior band; a cutoff narrower
 * than the band gives values above 1 beyond it, as in OpenVDB. Fails with
 * OXVDB_STATUS_INVALID_ARGUMENT, changing nothing, if the class is not
 * "level set" or `cutoff` is NaN.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`; runs on the
 * library's thread pool; the result is the same at any thread count.
 */
oxvdb_status oxvdb_grid_f64_sdf_to_fog_volume(oxvdb_grid_f64 *grid, double cutoff);

/**
 * The interior of the signed distance field `grid` as a new bool grid (OpenVDB's
 * `tools::sdfInteriorMask`): true and active at every voxel, active or not, whose
 * value is below `iso` (clamped to the background minus 1e-8 for float, 1e-15
 * for double), and at the internal nodes' tiles whose value at their origin is;
 * false and inactive elsewhere; root tiles are dropped, as in OpenVDB. The mask
 * has `grid`'s transform, no name and no metadata. Any grid class is accepted.
 * Fails with OXVDB_STATUS_INVALID_ARGUMENT if `iso` is NaN.
 *
 * Ownership: `*mask_out` is a new handle owned by the caller; free it with
 * `oxvdb_grid_bool_free`. Threads: reads `grid`; runs on the library's thread
 * pool; the result is the same at any thread count.
 */
oxvdb_status oxvdb_grid_f64_sdf_interior_mask(const oxvdb_grid_f64 *grid,
                                              double iso,
                                              oxvdb_grid_bool **mask_out);

/**
 * Copies the value (active or not) of every voxel of `bbox` (inclusive, index
 * space) from `grid` into the caller's array `data` of `len` values, in
 * `layout` (OpenVDB's `tools::copyToDense`); values of `data` past the box's
 * `nx * ny * nz` are left alone. Fails, writing nothing, with
 * OXVDB_STATUS_BAD_BBOX for an empty box, OXVDB_STATUS_BUFFER_TOO_SMALL if the
 * box has more voxels than `len`, OXVDB_STATUS_INVALID_ENUM for an unknown
 * layout.
 *
 * Ownership: borrows `grid` and writes `data` (which must hold `len`
 * initialized values; NULL only with `len` 0) for the call. Threads: reads `grid`; runs in parallel inside.
 */
oxvdb_status oxvdb_grid_f64_copy_to_dense(const oxvdb_grid_f64 *grid,
                                          oxvdb_bbox bbox,
                                          uint32_t layout,
                                          double *data,
                                          size_t len);

/**
 * Copies every voxel of `bbox` from the caller's array `data` of `len` values
 * in `layout` into `grid`, sparsified as OpenVDB's `tools::copyFromDense`:
 * values within `tolerance` (>= 0) of the background become inactive background
 * voxels, the others active; blocks that end up constant become tiles and
 * constant lower and upper nodes tiles (their median value). Voxels outside the
 * box keep their values. Fails, changing nothing, as `_copy_to_dense`, and with
 * OXVDB_STATUS_INVALID_ARGUMENT for a negative or NaN tolerance.
 *
 * Ownership: borrows `grid` and reads `data` (which must hold `len` values) for
 * the call. Threads: writes `grid`; runs in parallel inside.
 */
oxvdb_status oxvdb_grid_f64_copy_from_dense(oxvdb_grid_f64 *grid,
                                            oxvdb_bbox bbox,
                                            uint32_t layout,
                                            const double *data,
                                            size_t len,
                                            double tolerance);

/**
 * The part of `grid` inside the world-space box `[min, max]`
 * (`keep_interior`) or outside it, as a new grid with `grid`'s transform, name
 * and metadata (OpenVDB's `tools::clip(grid, bbox, keepInterior)`, node for
 * node): the box covers the voxels from `floor` of its lowest corner in index
 * space to `floor` of its highest. Kept voxels keep their values and states;
 * the others become inactive background; internal tiles come out inactive (as
 * in OpenVDB). For a level set (class "level set"), the interior counts as
 * covered by the grid, so clipping keeps a closed solid. Fails with
 * OXVDB_STATUS_INVALID_ARGUMENT if a corner is not finite, `min` is above `max`
 * on some axis, or the box lies beyond the index range.
 *
 * Ownership: `*clipped_out` is a new handle owned by the caller; free it with
 * `_free`. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f64_clip_box(const oxvdb_grid_f64 *grid,
                                     oxvdb_vec3d min,
                                     oxvdb_vec3d max,
                                     bool keep_interior,
                                     oxvdb_grid_f64 **clipped_out);

/**
 * The part of `grid` where `mask` is active (`keep_interior`) or where it is
 * not, as `_clip_box` but by a mask (OpenVDB's `tools::clip(grid, mask,
 * keepInterior)`). `mask` must have `grid`'s transform (OpenVDB would resample
 * it; this library refuses with OXVDB_STATUS_INVALID_ARGUMENT).
 *
 * Ownership: `*clipped_out` is a new handle owned by the caller; free it with
 * `_free`. Threads: reads `grid` and `mask`.
 */
oxvdb_status oxvdb_grid_f64_clip_mask(const oxvdb_grid_f64 *grid,
                                      const oxvdb_grid_mask *mask,
                                      bool keep_interior,
                                      oxvdb_grid_f64 **clipped_out);

/**
 * `grid` resampled into the index space of the affine map `index_to_world`
 * with `sampler` (an `oxvdb_sampler`), as OpenVDB's `tools::doResampleToMatch`
 * (its `GridTransformer`, run serially): a new grid with that transform and
 * `grid`'s background, name and metadata. Non-background tiles and every leaf
 * are mapped, the output voxels they cover sampled (active where a stencil
 * voxel is); a level set (class "level set") is clipped to its active voxels,
 * pruned and signed-flood-filled. Bit-identical to OpenVDB where the maps'
 * arithmetic is exact (dyadic voxel sizes and offsets), otherwise within the
 * rounding of sample positions. Fails with OXVDB_STATUS_SINGULAR_TRANSFORM for
 * a map that is not invertible, OXVDB_STATUS_INVALID_ENUM for an unknown
 * sampler, OXVDB_STATUS_INVALID_ARGUMENT if the result would be too large.
 *
 * Ownership: `*resampled_out` is a new handle owned by the caller; free it with
 * `_free`. Threads: reads `grid`; runs on the library's thread pool; the result
 * is the same at any thread count.
 */
oxvdb_status oxvdb_grid_f64_resample(const oxvdb_grid_f64 *grid,
                                     const oxvdb_mat34 *index_to_world,
                                     uint32_t sampler,
                                     oxvdb_grid_f64 **resampled_out);

/**
 * As `_resample`, but a level set stays one, as OpenVDB's
 * `tools::resampleToMatch` intends: OpenVDB rebuilds it through a mesh; this
 * library resamples it with `sampler`, gives it a band of its old half width in
 * voxels of the new size and renormalizes it (HJWENO5, TVD-RK1, 3 iterations),
 * which agrees with OpenVDB's rebuild near the surface within about a tenth of
 * a voxel. A level set needs uniform voxels in both transforms
 * (OXVDB_STATUS_INVALID_ARGUMENT otherwise). Other grids: as `_resample`.
 *
 * Ownership: `*resampled_out` is a new handle owned by the caller; free it with
 * `_free`. Threads: reads `grid`; runs on the library's thread pool; the result
 * is the same at any thread count.
 */
oxvdb_status oxvdb_grid_f64_resample_to_match(const oxvdb_grid_f64 *grid,
                                              const oxvdb_mat34 *index_to_world,
                                              uint32_t sampler,
                                              oxvdb_grid_f64 **resampled_out);

/**
 * Combines level set `b` into level set `a` in place (`op`, an `oxvdb_csg_op`),
 * as OpenVDB's csgUnion / csgIntersection / csgDifference with pruning: where
 * one grid's tile decides a region, the other's nodes there are dropped or
 * copied whole; voxels are compared only where both grids have leaves; the
 * result is pruned to inactive +-background tiles. Works in index space (the
 * transforms are not compared); `b` is left unchanged and may be `a` itself.
 * Fails with OXVDB_STATUS_INVALID_ARGUMENT if a background is not positive (no
 * level set) and OXVDB_STATUS_INVALID_ENUM for an unknown `op`. Frees nodes of
 * `a` (its accessors forget their caches; iterators and cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_f32_csg(oxvdb_grid_f32 *a, const oxvdb_grid_f32 *b, uint32_t op);

/**
 * `a op b` in place as `oxvdb_grid_..._csg` computes it, but `b`'s nodes move
 * into `a` instead of being copied, and `b` is left an empty grid with its
 * background, transform, name and metadata, as OpenVDB documents for its
 * csgUnion / csgIntersection / csgDifference (10.0.1 itself leaves the nodes
 * it did not take in `b`); the faster call where `b` is no longer needed. If `b` is `a`, as `_csg`. Fails as
 * `_csg` does, and then changes neither grid. Frees nodes of both (their
 * accessors forget their caches; iterators and cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a` and `b`.
 */
oxvdb_status oxvdb_grid_f32_csg_move(oxvdb_grid_f32 *a,
                                     oxvdb_grid_f32 *b,
                                     uint32_t op);

/**
 * A new grid holding `a op b` (`op`, an `oxvdb_csg_op`) with `a`'s transform,
 * name and metadata: what `oxvdb_grid_..._csg` would leave in a copy of `a`.
 * Fails as that function does.
 *
 * Ownership: `*grid_out` is a new handle owned by the caller; free it with
 * `_free`. Threads: reads `a` and `b`.
 */
oxvdb_status oxvdb_grid_f32_csg_copy(const oxvdb_grid_f32 *a,
                                     const oxvdb_grid_f32 *b,
                                     uint32_t op,
                                     oxvdb_grid_f32 **grid_out);

/**
 * Combines level set `b` into level set `a` in place (`op`, an `oxvdb_csg_op`),
 * as OpenVDB's csgUnion / csgIntersection / csgDifference with pruning: where
 * one grid's tile decides a region, the other's nodes there are dropped or
 * copied whole; voxels are compared only where both grids have leaves; the
 * result is pruned to inactive +-background tiles. Works in index space (the
 * transforms are not compared); `b` is left unchanged and may be `a` itself.
 * Fails with OXVDB_STATUS_INVALID_ARGUMENT if a background is not positive (no
 * level set) and OXVDB_STATUS_INVALID_ENUM for an unknown `op`. Frees nodes of
 * `a` (its accessors forget their caches; iterators and cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_f64_csg(oxvdb_grid_f64 *a, const oxvdb_grid_f64 *b, uint32_t op);

/**
 * `a op b` in place as `oxvdb_grid_..._csg` computes it, but `b`'s nodes move
 * into `a` instead of being copied, and `b` is left an empty grid with its
 * background, transform, name and metadata, as OpenVDB documents for its
 * csgUnion / csgIntersection / csgDifference (10.0.1 itself leaves the nodes
 * it did not take in `b`); the faster call where `b` is no longer needed. If `b` is `a`, as `_csg`. Fails as
 * `_csg` does, and then changes neither grid. Frees nodes of both (their
 * accessors forget their caches; iterators and cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a` and `b`.
 */
oxvdb_status oxvdb_grid_f64_csg_move(oxvdb_grid_f64 *a,
                                     oxvdb_grid_f64 *b,
                                     uint32_t op);

/**
 * A new grid holding `a op b` (`op`, an `oxvdb_csg_op`) with `a`'s transform,
 * name and metadata: what `oxvdb_grid_..._csg` would leave in a copy of `a`.
 * Fails as that function does.
 *
 * Ownership: `*grid_out` is a new handle owned by the caller; free it with
 * `_free`. Threads: reads `a` and `b`.
 */
oxvdb_status oxvdb_grid_f64_csg_copy(const oxvdb_grid_f64 *a,
                                     const oxvdb_grid_f64 *b,
                                     uint32_t op,
                                     oxvdb_grid_f64 **grid_out);

/**
 * The message of the most recent failed call on the calling thread ("" if none failed
 * yet). Successful calls leave it unchanged.
 *
 * Ownership: the string belongs to the library; do not free it.
 * Valid: until the next failing oxvdb call on this thread, or the thread's exit.
 * Threads: each thread has its own message; may be called from any thread.
 */
const char *oxvdb_last_error_message(void);

/**
 * The name of a status constant ("OXVDB_STATUS_OK", ...), or "OXVDB_STATUS_UNKNOWN"
 * for a value that is none of them.
 *
 * Ownership: a static string; do not free it. Valid: for the life of the program.
 * Threads: may be called from any thread at any time.
 */
const char *oxvdb_status_name(uint32_t status);

/**
 * Writes the defaults (1 iteration, tolerance 0) to `*options_out`.
 *
 * Ownership: writes the caller's struct. Threads: any thread.
 */
oxvdb_status oxvdb_sweep_options_default(oxvdb_sweep_options *options_out);

/**
 * The signed distance field of the fog volume `grid` at `isovalue`, by fast
 * sweeping (OpenVDB's `tools::fogToSdf`): negative inside (values above the
 * isovalue), the active topology of `grid` (active tiles voxelized), class
 * "level set"; background and inactive values the largest distances found,
 * by sign. Fails with OXVDB_STATUS_INVALID_ARGUMENT if no active voxel has a
 * face neighbour across the isovalue, if every active voxel does, with bad
 * options or voxels that are not cubes.
 *
 * Ownership: borrows `grid` for the call; `*sdf_out` is a new handle owned by
 * the caller (free it with `_free`); writes `*report_out`. Threads: reads
 * `grid`; runs on the library's thread pool; the result is the same at any
 * thread count.
 */
oxvdb_status oxvdb_grid_f32_fog_to_sdf(const oxvdb_grid_f32 *grid,
                                       float isovalue,
                                       const oxvdb_sweep_options *options,
                                       oxvdb_grid_f32 **sdf_out,
                                       oxvdb_sweep_report *report_out);

/**
 * The level set `grid` redistanced to its `isovalue` surface by fast sweeping
 * (OpenVDB's `tools::sdfToSdf`). Fails as `_fog_to_sdf`, and if `grid` has
 * active tiles.
 *
 * Ownership and threads as `_fog_to_sdf`.
 */
oxvdb_status oxvdb_grid_f32_sdf_to_sdf(const oxvdb_grid_f32 *grid,
                                       float isovalue,
                                       const oxvdb_sweep_options *options,
                                       oxvdb_grid_f32 **sdf_out,
                                       oxvdb_sweep_report *report_out);

/**
 * The level set `grid` with its band widened by `dilation` voxels (at most
 * 1000) of `neighbors` (an `oxvdb_neighbors`) on the sides `domain` (an
 * `oxvdb_sweep_domain`) names, the new voxels solved by fast sweeping
 * (OpenVDB's `tools::dilateSdf`): the band's voxels below the background in
 * magnitude keep their values. Fails as `_sdf_to_sdf`; unknown enum values
 * with OXVDB_STATUS_INVALID_ENUM.
 *
 * Ownership and threads as `_fog_to_sdf`.
 */
oxvdb_status oxvdb_grid_f32_dilate_sdf(const oxvdb_grid_f32 *grid,
                                       uint32_t dilation,
                                       uint32_t neighbors,
                                       uint32_t domain,
                                       const oxvdb_sweep_options *options,
                                       oxvdb_grid_f32 **sdf_out,
                                       oxvdb_sweep_report *report_out);

/**
 * The level set `grid` extended into the active voxels of `mask` by fast
 * sweeping (OpenVDB's `tools::maskSdf`): the active topology is the union of
 * both, the level set's active voxels keep their values. The mask's active
 * tiles count as voxels unless `ignore_active_tiles` (then they are left
 * out). Fails as `_sdf_to_sdf`, and if the transforms differ.
 *
 * Ownership: borrows `grid` and `mask` for the call; otherwise as
 * `_fog_to_sdf`. Threads: reads both.
 */
oxvdb_status oxvdb_grid_f32_mask_sdf(const oxvdb_grid_f32 *grid,
                                     const oxvdb_grid_mask *mask,
                                     bool ignore_active_tiles,
                                     const oxvdb_sweep_options *options,
                                     oxvdb_grid_f32 **sdf_out,
                                     oxvdb_sweep_report *report_out);

/**
 * The signed distance field of `grid` (`input`: an `oxvdb_sweep_input`, a
 * level set or a fog volume) at `isovalue` and the field `f` extended off
 * that surface (OpenVDB's `sdfToSdfAndExt` / `fogToSdfAndExt` with
 * `SWEEP_ALL`). Each boundary voxel gets `f` at the surface crossings next to
 * it (world positions through `grid`'s transform; OpenVDB 10.0.1 passes index
 * positions), the other voxels the value of their upwind neighbours. The
 * field grid has the distance field's active topology and transform, the
 * value `background` wherever the sweep did not reach and off the band.
 * `f` returns double; the field holds it rounded to the grid's type. Fails
 * as `_fog_to_sdf` (`_sdf_to_sdf` for a level set); a NULL `f` with
 * OXVDB_STATUS_NULL_POINTER.
 *
 * Ownership: borrows `grid` for the call; `*sdf_out` and `*ext_out` are new
 * handles owned by the caller. `f` and `user` are used only during the call.
 * Threads: `f` is called from several threads at once.
 */
oxvdb_status oxvdb_grid_f32_extend_field(const oxvdb_grid_f32 *grid,
                                         uint32_t input,
                                         float isovalue,
                                         oxvdb_ext_fn f,
                                         void *user,
                                         float background,
                                         const oxvdb_sweep_options *options,
                                         oxvdb_grid_f32 **sdf_out,
                                         oxvdb_grid_f32 **ext_out,
                                         oxvdb_sweep_report *report_out);

/**
 * As `_extend_field`, for a vector field: `f` returns a vec3d, the field grid
 * holds vec3f (rounded).
 *
 * Ownership and threads as `_extend_field`; free `*ext_out` with
 * `oxvdb_grid_vec3f_free`.
 */
oxvdb_status oxvdb_grid_f32_extend_field_vec3(const oxvdb_grid_f32 *grid,
                                              uint32_t input,
                                              float isovalue,
                                              oxvdb_ext_vec3_fn f,
                                              void *user,
                                              oxvdb_vec3f background,
                                              const oxvdb_sweep_options *options,
                                              oxvdb_grid_f32 **sdf_out,
                                              oxvdb_grid_vec3f **ext_out,
                                              oxvdb_sweep_report *report_out);

/**
 * The signed distance field of the fog volume `grid` at `isovalue`, by fast
 * sweeping (OpenVDB's `tools::fogToSdf`): negative inside (values above the
 * isovalue), the active topology of `grid` (active tiles voxelized), class
 * "level set"; background and inactive values the largest distances found,
 * by sign. Fails with OXVDB_STATUS_INVALID_ARGUMENT if no active voxel has a
 * face neighbour across the isovalue, if every active voxel does, with bad
 * options or voxels that are not cubes.
 *
 * Ownership: borrows `grid` for the call; `*sdf_out` is a new handle owned by
 * the caller (free it with `_free`); writes `*report_out`. Threads: reads
 * `grid`; runs on the library's thread pool; the result is the same at any
 * thread count.
 */
oxvdb_status oxvdb_grid_f64_fog_to_sdf(const oxvdb_grid_f64 *grid,
                                       double isovalue,
                                       const oxvdb_sweep_options *options,
                                       oxvdb_grid_f64 **sdf_out,
                                       oxvdb_sweep_report *report_out);

/**
 * The level set `grid` redistanced to its `isovalue` surface by fast sweeping
 * (OpenVDB's `tools::sdfToSdf`). Fails as `_fog_to_sdf`, and if `grid` has
 * active tiles.
 *
 * Ownership and threads as `_fog_to_sdf`.
 */
oxvdb_status oxvdb_grid_f64_sdf_to_sdf(const oxvdb_grid_f64 *grid,
                                       double isovalue,
                                       const oxvdb_sweep_options *options,
                                       oxvdb_grid_f64 **sdf_out,
                                       oxvdb_sweep_report *report_out);

/**
 * The level set `grid` with its band widened by `dilation` voxels (at most
 * 1000) of `neighbors` (an `oxvdb_neighbors`) on the sides `domain` (an
 * `oxvdb_sweep_domain`) names, the new voxels solved by fast sweeping
 * (OpenVDB's `tools::dilateSdf`): the band's voxels below the background in
 * magnitude keep their values. Fails as `_sdf_to_sdf`; unknown enum values
 * with OXVDB_STATUS_INVALID_ENUM.
 *
 * Ownership and threads as `_fog_to_sdf`.
 */
oxvdb_status oxvdb_grid_f64_dilate_sdf(const oxvdb_grid_f64 *grid,
                                       uint32_t dilation,
                                       uint32_t neighbors,
                                       uint32_t domain,
                                       const oxvdb_sweep_options *options,
                                       oxvdb_grid_f64 **sdf_out,
                                       oxvdb_sweep_report *report_out);

/**
 * The level set `grid` extended into the active voxels of `mask` by fast
 * sweeping (OpenVDB's `tools::maskSdf`): the active topology is the union of
 * both, the level set's active voxels keep their values. The mask's active
 * tiles count as voxels unless `ignore_active_tiles` (then they are left
 * out). Fails as `_sdf_to_sdf`, and if the transforms differ.
 *
 * Ownership: borrows `grid` and `mask` for the call; otherwise as
 * `_fog_to_sdf`. Threads: reads both.
 */
oxvdb_status oxvdb_grid_f64_mask_sdf(const oxvdb_grid_f64 *grid,
                                     const oxvdb_grid_mask *mask,
                                     bool ignore_active_tiles,
                                     const oxvdb_sweep_options *options,
                                     oxvdb_grid_f64 **sdf_out,
                                     oxvdb_sweep_report *report_out);

/**
 * The signed distance field of `grid` (`input`: an `oxvdb_sweep_input`, a
 * level set or a fog volume) at `isovalue` and the field `f` extended off
 * that surface (OpenVDB's `sdfToSdfAndExt` / `fogToSdfAndExt` with
 * `SWEEP_ALL`). Each boundary voxel gets `f` at the surface crossings next to
 * it (world positions through `grid`'s transform; OpenVDB 10.0.1 passes index
 * positions), the other voxels the value of their upwind neighbours. The
 * field grid has the distance field's active topology and transform, the
 * value `background` wherever the sweep did not reach and off the band.
 * `f` returns double; the field holds it rounded to the grid's type. Fails
 * as `_fog_to_sdf` (`_sdf_to_sdf` for a level set); a NULL `f` with
 * OXVDB_STATUS_NULL_POINTER.
 *
 * Ownership: borrows `grid` for the call; `*sdf_out` and `*ext_out` are new
 * handles owned by the caller. `f` and `user` are used only during the call.
 * Threads: `f` is called from several threads at once.
 */
oxvdb_status oxvdb_grid_f64_extend_field(const oxvdb_grid_f64 *grid,
                                         uint32_t input,
                                         double isovalue,
                                         oxvdb_ext_fn f,
                                         void *user,
                                         double background,
                                         const oxvdb_sweep_options *options,
                                         oxvdb_grid_f64 **sdf_out,
                                         oxvdb_grid_f64 **ext_out,
                                         oxvdb_sweep_report *report_out);

/**
 * As `_extend_field`, for a vector field: `f` returns a vec3d, the field grid
 * holds vec3f (rounded).
 *
 * Ownership and threads as `_extend_field`; free `*ext_out` with
 * `oxvdb_grid_vec3f_free`.
 */
oxvdb_status oxvdb_grid_f64_extend_field_vec3(const oxvdb_grid_f64 *grid,
                                              uint32_t input,
                                              double isovalue,
                                              oxvdb_ext_vec3_fn f,
                                              void *user,
                                              oxvdb_vec3f background,
                                              const oxvdb_sweep_options *options,
                                              oxvdb_grid_f64 **sdf_out,
                                              oxvdb_grid_vec3f **ext_out,
                                              oxvdb_sweep_report *report_out);

/**
 * Opens the `.vdb` file at `path` (UTF-8) and reads its header, file metadata and grid
 * table; grids are read on request. Fails with OXVDB_STATUS_IO if the file cannot be
 * opened or read (the message says why, e.g. that it does not exist),
 * OXVDB_STATUS_CORRUPT_FILE if it is not a VDB file or its table is damaged, and
 * OXVDB_STATUS_UNSUPPORTED for format versions outside 222 to 225.
 *
 * The `oxvdb_file_grid_*` and `oxvdb_file_read_grid_*` functions take a grid index,
 * 0 .. count-1 in file order, and fail with OXVDB_STATUS_OUT_OF_RANGE past it. The
 * `oxvdb_file_grid_meta_*` functions read a grid's metadata without its tree (once per
 * grid; later calls reuse it), as OpenVDB's `readGridMetadata`.
 *
 * Ownership: `*file_out` is a new handle owned by the caller; free it with
 * `oxvdb_file_free`. The file stays open until then. Threads: may run on any thread;
 * every call on a file handle but `_free` may run concurrently with others on it (grid
 * data reads take turns).
 */
oxvdb_status oxvdb_file_open(const char *path, oxvdb_file **file_out);

/**
 * Closes the file and frees the handle. NULL is a no-op. Grids read from the file are
 * independent of it and stay valid.
 *
 * Ownership: takes `file`; the pointer is dead afterwards. Threads: nothing else may use
 * the file meanwhile or afterwards.
 */
oxvdb_status oxvdb_file_free(oxvdb_file *file);

/**
 * Number of grids in the file.
 *
 * Ownership: borrows `file` for the call. Threads: reads `file`.
 */
oxvdb_status oxvdb_file_grid_count(const oxvdb_file *file, size_t *count_out);

/**
 * The index of the grid called `name` (UTF-8): the first grid of that name, or, where
 * names repeat, OpenVDB's unique form `name[1]` for the second, `name[2]` for the
 * third... `*found_out` tells whether there is one; `*index_out` is written only then.
 *
 * Ownership: borrows everything for the call. Threads: reads `file`.
 */
oxvdb_status oxvdb_file_find(const oxvdb_file *file,
                             const char *name,
                             size_t *index_out,
                             bool *found_out);

/**
 * Copies the name of grid `index` (0 .. count-1, in file order) into `buf` (see
 * "Strings out" in the conventions); a larger index fails with OXVDB_STATUS_OUT_OF_RANGE.
 * Several grids may have one name (and a name may be empty).
 *
 * Ownership: borrows everything for the call; `buf` stays the caller's.
 * Threads: reads `file`.
 */
oxvdb_status oxvdb_file_grid_name(const oxvdb_file *file,
                                  size_t index,
                                  char *buf,
                                  size_t capacity,
                                  size_t *len_out);

/**
 * The value type of grid `index` (an `oxvdb_value_type`; OXVDB_VALUE_TYPE_UNSUPPORTED
 * for a grid this library does not read); a larger index fails with
 * OXVDB_STATUS_OUT_OF_RANGE.
 *
 * Ownership: borrows `file` for the call. Threads: reads `file`.
 */
oxvdb_status oxvdb_file_grid_type(const oxvdb_file *file, size_t index, uint32_t *type_out);

/**
 * Copies the value type name of grid `index` into `buf` (see "Strings out"): OpenVDB's
 * name ("float", "double", "int32", "int64", "bool", "vec3s" or "mask"), or for a grid
 * this library does not read, its tree type as stored (e.g. "Tree_vec3d_5_4_3").
 *
 * Ownership: borrows everything for the call; `buf` stays the caller's.
 * Threads: reads `file`.
 */
oxvdb_status oxvdb_file_grid_type_name(const oxvdb_file *file,
                                       size_t index,
                                       char *buf,
                                       size_t capacity,
                                       size_t *len_out);

/**
 * The smallest box holding every active voxel and tile of grid `index`, read from the
 * grid's topology only (its leaf values are not read or decompressed).
 * `*found_out` tells whether anything is active; `*bbox_out` is written only then.
 * A larger index fails with OXVDB_STATUS_OUT_OF_RANGE, a damaged grid with
 * OXVDB_STATUS_CORRUPT_FILE, a grid type this library does not read with
 * OXVDB_STATUS_UNSUPPORTED.
 *
 * Ownership: borrows `file` for the call. Threads: reads `file`.
 */
oxvdb_status oxvdb_file_grid_active_bbox(const oxvdb_file *file,
                                         size_t index,
                                         oxvdb_bbox *bbox_out,
                                         bool *found_out);

/**
 * The int64 value of metadata `key` of the file: OXVDB_STATUS_NOT_FOUND
 * if there is none, OXVDB_STATUS_TYPE_MISMATCH if it has another type (see
 * `oxvdb_meta_type` for the widening reads).
 *
 * Ownership: borrows `file` and `key` for the call. Threads: reads `file`.
 */
oxvdb_status oxvdb_file_meta_get_int64(const oxvdb_file *file, const char *key, int64_t *value_out);

/**
 * The double value of metadata `key` of the file: OXVDB_STATUS_NOT_FOUND
 * if there is none, OXVDB_STATUS_TYPE_MISMATCH if it has another type (see
 * `oxvdb_meta_type` for the widening reads).
 *
 * Ownership: borrows `file` and `key` for the call. Threads: reads `file`.
 */
oxvdb_status oxvdb_file_meta_get_double(const oxvdb_file *file, const char *key, double *value_out);

/**
 * The bool value of metadata `key` of the file: OXVDB_STATUS_NOT_FOUND
 * if there is none, OXVDB_STATUS_TYPE_MISMATCH if it has another type (see
 * `oxvdb_meta_type` for the widening reads).
 *
 * Ownership: borrows `file` and `key` for the call. Threads: reads `file`.
 */
oxvdb_status oxvdb_file_meta_get_bool(const oxvdb_file *file, const char *key, bool *value_out);

/**
 * The vec3d value of metadata `key` of the file: OXVDB_STATUS_NOT_FOUND
 * if there is none, OXVDB_STATUS_TYPE_MISMATCH if it has another type (see
 * `oxvdb_meta_type` for the widening reads).
 *
 * Ownership: borrows `file` and `key` for the call. Threads: reads `file`.
 */
oxvdb_status oxvdb_file_meta_get_vec3d(const oxvdb_file *file,
                                       const char *key,
                                       oxvdb_vec3d *value_out);

/**
 * Copies the string value of metadata `key` of the file into `buf` (see "Strings
 * out" in the conventions: `*len_out` is its length in bytes; `capacity` 0 with a
 * NULL `buf` asks for the length only). OXVDB_STATUS_NOT_FOUND if there is no such
 * key, OXVDB_STATUS_TYPE_MISMATCH if it is not a string.
 *
 * Ownership: borrows everything for the call; `buf` stays the caller's.
 * Threads: reads `file`.
 */
oxvdb_status oxvdb_file_meta_get_string(const oxvdb_file *file,
                                        const char *key,
                                        char *buf,
                                        size_t capacity,
                                        size_t *len_out);

/**
 * The type of metadata `key` of the file (an `oxvdb_meta_type`), or
 * OXVDB_STATUS_NOT_FOUND.
 *
 * Ownership: borrows `file` and `key` for the call. Threads: reads `file`.
 */
oxvdb_status oxvdb_file_meta_type(const oxvdb_file *file, const char *key, uint32_t *type_out);

/**
 * Number of metadata entries of the file.
 *
 * Ownership: borrows `file` for the call. Threads: reads `file`.
 */
oxvdb_status oxvdb_file_meta_count(const oxvdb_file *file, size_t *count_out);

/**
 * Copies the name of entry `meta_index` of the file (0 .. count-1, in bytewise
 * name order) into `buf`, as `_meta_get_string` copies values; a larger index fails
 * with OXVDB_STATUS_OUT_OF_RANGE.
 *
 * Ownership: borrows everything for the call; `buf` stays the caller's.
 * Threads: reads `file`.
 */
oxvdb_status oxvdb_file_meta_key_at(const oxvdb_file *file,
                                    size_t meta_index,
                                    char *buf,
                                    size_t capacity,
                                    size_t *len_out);

/**
 * The int64 value of metadata `key` of grid `index`: OXVDB_STATUS_NOT_FOUND
 * if there is none, OXVDB_STATUS_TYPE_MISMATCH if it has another type (see
 * `oxvdb_meta_type` for the widening reads).
 *
 * Ownership: borrows `file` and `key` for the call. Threads: reads `file`.
 */
oxvdb_status oxvdb_file_grid_meta_get_int64(const oxvdb_file *file,
                                            size_t index,
                                            const char *key,
                                            int64_t *value_out);

/**
 * The double value of metadata `key` of grid `index`: OXVDB_STATUS_NOT_FOUND
 * if there is none, OXVDB_STATUS_TYPE_MISMATCH if it has another type (see
 * `oxvdb_meta_type` for the widening reads).
 *
 * Ownership: borrows `file` and `key` for the call. Threads: reads `file`.
 */
oxvdb_status oxvdb_file_grid_meta_get_double(const oxvdb_file *file,
                                             size_t index,
                                             const char *key,
                                             double *value_out);

/**
 * The bool value of metadata `key` of grid `index`: OXVDB_STATUS_NOT_FOUND
 * if there is none, OXVDB_STATUS_TYPE_MISMATCH if it has another type (see
 * `oxvdb_meta_type` for the widening reads).
 *
 * Ownership: borrows `file` and `key` for the call. Threads: reads `file`.
 */
oxvdb_status oxvdb_file_grid_meta_get_bool(const oxvdb_file *file,
                                           size_t index,
                                           const char *key,
                                           bool *value_out);

/**
 * The vec3d value of metadata `key` of grid `index`: OXVDB_STATUS_NOT_FOUND
 * if there is none, OXVDB_STATUS_TYPE_MISMATCH if it has another type (see
 * `oxvdb_meta_type` for the widening reads).
 *
 * Ownership: borrows `file` and `key` for the call. Threads: reads `file`.
 */
oxvdb_status oxvdb_file_grid_meta_get_vec3d(const oxvdb_file *file,
                                            size_t index,
                                            const char *key,
                                            oxvdb_vec3d *value_out);

/**
 * Copies the string value of metadata `key` of grid `index` into `buf` (see "Strings
 * out" in the conventions: `*len_out` is its length in bytes; `capacity` 0 with a
 * NULL `buf` asks for the length only). OXVDB_STATUS_NOT_FOUND if there is no such
 * key, OXVDB_STATUS_TYPE_MISMATCH if it is not a string.
 *
 * Ownership: borrows everything for the call; `buf` stays the caller's.
 * Threads: reads `file`.
 */
oxvdb_status oxvdb_file_grid_meta_get_string(const oxvdb_file *file,
                                             size_t index,
                                             const char *key,
                                             char *buf,
                                             size_t capacity,
                                             size_t *len_out);

/**
 * The type of metadata `key` of grid `index` (an `oxvdb_meta_type`), or
 * OXVDB_STATUS_NOT_FOUND.
 *
 * Ownership: borrows `file` and `key` for the call. Threads: reads `file`.
 */
oxvdb_status oxvdb_file_grid_meta_type(const oxvdb_file *file,
                                       size_t index,
                                       const char *key,
                                       uint32_t *type_out);

/**
 * Number of metadata entries of grid `index`.
 *
 * Ownership: borrows `file` for the call. Threads: reads `file`.
 */
oxvdb_status oxvdb_file_grid_meta_count(const oxvdb_file *file, size_t index, size_t *count_out);

/**
 * Copies the name of entry `meta_index` of grid `index` (0 .. count-1, in bytewise
 * name order) into `buf`, as `_meta_get_string` copies values; a larger index fails
 * with OXVDB_STATUS_OUT_OF_RANGE.
 *
 * Ownership: borrows everything for the call; `buf` stays the caller's.
 * Threads: reads `file`.
 */
oxvdb_status oxvdb_file_grid_meta_key_at(const oxvdb_file *file,
                                         size_t index,
                                         size_t meta_index,
                                         char *buf,
                                         size_t capacity,
                                         size_t *len_out);

/**
 * Reads grid `index` of the file, which must hold `float` values (OpenVDB's FloatGrid),
 * into a new grid handle: tree (values, states, tiles), transform, name and
 * metadata, as OpenVDB reads it (16-bit floats are widened). A larger index fails
 * with OXVDB_STATUS_OUT_OF_RANGE, a grid of another value type with
 * OXVDB_STATUS_TYPE_MISMATCH (the message names the function that reads it, see
 * `oxvdb_file_grid_type`), a grid type this library does not read with
 * OXVDB_STATUS_UNSUPPORTED, damaged data with OXVDB_STATUS_CORRUPT_FILE and a
 * failing read with OXVDB_STATUS_IO.
 *
 * Ownership: `*grid_out` is a new handle owned by the caller, independent of the
 * file; free it with its `_free`. Threads: reads `file`.
 */
oxvdb_status oxvdb_file_read_grid_f32(const oxvdb_file *file,
                                      size_t index,
                                      oxvdb_grid_f32 **grid_out);

/**
 * Reads the grid called `name` (UTF-8, found as by `oxvdb_file_find`) as `oxvdb_file_read_grid_f32`
 * reads it by index; no such grid fails with OXVDB_STATUS_NOT_FOUND.
 *
 * Ownership: `*grid_out` is a new handle owned by the caller, independent of the
 * file; free it with its `_free`. Threads: reads `file`.
 */
oxvdb_status oxvdb_file_read_grid_f32_by_name(const oxvdb_file *file,
                                              const char *name,
                                              oxvdb_grid_f32 **grid_out);

/**
 * Reads grid `index` of the file, which must hold `double` values (OpenVDB's DoubleGrid),
 * into a new grid handle: tree (values, states, tiles), transform, name and
 * metadata, as OpenVDB reads it (16-bit floats are widened). A larger index fails
 * with OXVDB_STATUS_OUT_OF_RANGE, a grid of another value type with
 * OXVDB_STATUS_TYPE_MISMATCH (the message names the function that reads it, see
 * `oxvdb_file_grid_type`), a grid type this library does not read with
 * OXVDB_STATUS_UNSUPPORTED, damaged data with OXVDB_STATUS_CORRUPT_FILE and a
 * failing read with OXVDB_STATUS_IO.
 *
 * Ownership: `*grid_out` is a new handle owned by the caller, independent of the
 * file; free it with its `_free`. Threads: reads `file`.
 */
oxvdb_status oxvdb_file_read_grid_f64(const oxvdb_file *file,
                                      size_t index,
                                      oxvdb_grid_f64 **grid_out);

/**
 * Reads the grid called `name` (UTF-8, found as by `oxvdb_file_find`) as `oxvdb_file_read_grid_f64`
 * reads it by index; no such grid fails with OXVDB_STATUS_NOT_FOUND.
 *
 * Ownership: `*grid_out` is a new handle owned by the caller, independent of the
 * file; free it with its `_free`. Threads: reads `file`.
 */
oxvdb_status oxvdb_file_read_grid_f64_by_name(const oxvdb_file *file,
                                              const char *name,
                                              oxvdb_grid_f64 **grid_out);

/**
 * Reads grid `index` of the file, which must hold `int32_t` values (OpenVDB's Int32Grid),
 * into a new grid handle: tree (values, states, tiles), transform, name and
 * metadata, as OpenVDB reads it (16-bit floats are widened). A larger index fails
 * with OXVDB_STATUS_OUT_OF_RANGE, a grid of another value type with
 * OXVDB_STATUS_TYPE_MISMATCH (the message names the function that reads it, see
 * `oxvdb_file_grid_type`), a grid type this library does not read with
 * OXVDB_STATUS_UNSUPPORTED, damaged data with OXVDB_STATUS_CORRUPT_FILE and a
 * failing read with OXVDB_STATUS_IO.
 *
 * Ownership: `*grid_out` is a new handle owned by the caller, independent of the
 * file; free it with its `_free`. Threads: reads `file`.
 */
oxvdb_status oxvdb_file_read_grid_i32(const oxvdb_file *file,
                                      size_t index,
                                      oxvdb_grid_i32 **grid_out);

/**
 * Reads the grid called `name` (UTF-8, found as by `oxvdb_file_find`) as `oxvdb_file_read_grid_i32`
 * reads it by index; no such grid fails with OXVDB_STATUS_NOT_FOUND.
 *
 * Ownership: `*grid_out` is a new handle owned by the caller, independent of the
 * file; free it with its `_free`. Threads: reads `file`.
 */
oxvdb_status oxvdb_file_read_grid_i32_by_name(const oxvdb_file *file,
                                              const char *name,
                                              oxvdb_grid_i32 **grid_out);

/**
 * Reads grid `index` of the file, which must hold `int64_t` values (OpenVDB's Int64Grid),
 * into a new grid handle: tree (values, states, tiles), transform, name and
 * metadata, as OpenVDB reads it (16-bit floats are widened). A larger index fails
 * with OXVDB_STATUS_OUT_OF_RANGE, a grid of another value type with
 * OXVDB_STATUS_TYPE_MISMATCH (the message names the function that reads it, see
 * `oxvdb_file_grid_type`), a grid type this library does not read with
 * OXVDB_STATUS_UNSUPPORTED, damaged data with OXVDB_STATUS_CORRUPT_FILE and a
 * failing read with OXVDB_STATUS_IO.
 *
 * Ownership: `*grid_out` is a new handle owned by the caller, independent of the
 * file; free it with its `_free`. Threads: reads `file`.
 */
oxvdb_status oxvdb_file_read_grid_i64(const oxvdb_file *file,
                                      size_t index,
                                      oxvdb_grid_i64 **grid_out);

/**
 * Reads the grid called `name` (UTF-8, found as by `oxvdb_file_find`) as `oxvdb_file_read_grid_i64`
 * reads it by index; no such grid fails with OXVDB_STATUS_NOT_FOUND.
 *
 * Ownership: `*grid_out` is a new handle owned by the caller, independent of the
 * file; free it with its `_free`. Threads: reads `file`.
 */
oxvdb_status oxvdb_file_read_grid_i64_by_name(const oxvdb_file *file,
                                              const char *name,
                                              oxvdb_grid_i64 **grid_out);

/**
 * Reads grid `index` of the file, which must hold `bool` values (OpenVDB's BoolGrid),
 * into a new grid handle: tree (values, states, tiles), transform, name and
 * metadata, as OpenVDB reads it (16-bit floats are widened). A larger index fails
 * with OXVDB_STATUS_OUT_OF_RANGE, a grid of another value type with
 * OXVDB_STATUS_TYPE_MISMATCH (the message names the function that reads it, see
 * `oxvdb_file_grid_type`), a grid type this library does not read with
 * OXVDB_STATUS_UNSUPPORTED, damaged data with OXVDB_STATUS_CORRUPT_FILE and a
 * failing read with OXVDB_STATUS_IO.
 *
 * Ownership: `*grid_out` is a new handle owned by the caller, independent of the
 * file; free it with its `_free`. Threads: reads `file`.
 */
oxvdb_status oxvdb_file_read_grid_bool(const oxvdb_file *file,
                                       size_t index,
                                       oxvdb_grid_bool **grid_out);

/**
 * Reads the grid called `name` (UTF-8, found as by `oxvdb_file_find`) as `oxvdb_file_read_grid_bool`
 * reads it by index; no such grid fails with OXVDB_STATUS_NOT_FOUND.
 *
 * Ownership: `*grid_out` is a new handle owned by the caller, independent of the
 * file; free it with its `_free`. Threads: reads `file`.
 */
oxvdb_status oxvdb_file_read_grid_bool_by_name(const oxvdb_file *file,
                                               const char *name,
                                               oxvdb_grid_bool **grid_out);

/**
 * Reads grid `index` of the file, which must hold `oxvdb_vec3f` values (OpenVDB's Vec3SGrid),
 * into a new grid handle: tree (values, states, tiles), transform, name and
 * metadata, as OpenVDB reads it (16-bit floats are widened). A larger index fails
 * with OXVDB_STATUS_OUT_OF_RANGE, a grid of another value type with
 * OXVDB_STATUS_TYPE_MISMATCH (the message names the function that reads it, see
 * `oxvdb_file_grid_type`), a grid type this library does not read with
 * OXVDB_STATUS_UNSUPPORTED, damaged data with OXVDB_STATUS_CORRUPT_FILE and a
 * failing read with OXVDB_STATUS_IO.
 *
 * Ownership: `*grid_out` is a new handle owned by the caller, independent of the
 * file; free it with its `_free`. Threads: reads `file`.
 */
oxvdb_status oxvdb_file_read_grid_vec3f(const oxvdb_file *file,
                                        size_t index,
                                        oxvdb_grid_vec3f **grid_out);

/**
 * Reads the grid called `name` (UTF-8, found as by `oxvdb_file_find`) as `oxvdb_file_read_grid_vec3f`
 * reads it by index; no such grid fails with OXVDB_STATUS_NOT_FOUND.
 *
 * Ownership: `*grid_out` is a new handle owned by the caller, independent of the
 * file; free it with its `_free`. Threads: reads `file`.
 */
oxvdb_status oxvdb_file_read_grid_vec3f_by_name(const oxvdb_file *file,
                                                const char *name,
                                                oxvdb_grid_vec3f **grid_out);

/**
 * Reads grid `index` of the file, which must hold active states only (OpenVDB's MaskGrid),
 * into a new grid handle: tree (values, states, tiles), transform, name and
 * metadata, as OpenVDB reads it (16-bit floats are widened). A larger index fails
 * with OXVDB_STATUS_OUT_OF_RANGE, a grid of another value type with
 * OXVDB_STATUS_TYPE_MISMATCH (the message names the function that reads it, see
 * `oxvdb_file_grid_type`), a grid type this library does not read with
 * OXVDB_STATUS_UNSUPPORTED, damaged data with OXVDB_STATUS_CORRUPT_FILE and a
 * failing read with OXVDB_STATUS_IO.
 *
 * Ownership: `*grid_out` is a new handle owned by the caller, independent of the
 * file; free it with its `_free`. Threads: reads `file`.
 */
oxvdb_status oxvdb_file_read_grid_mask(const oxvdb_file *file,
                                       size_t index,
                                       oxvdb_grid_mask **grid_out);

/**
 * Reads the grid called `name` (UTF-8, found as by `oxvdb_file_find`) as `oxvdb_file_read_grid_mask`
 * reads it by index; no such grid fails with OXVDB_STATUS_NOT_FOUND.
 *
 * Ownership: `*grid_out` is a new handle owned by the caller, independent of the
 * file; free it with its `_free`. Threads: reads `file`.
 */
oxvdb_status oxvdb_file_read_grid_mask_by_name(const oxvdb_file *file,
                                               const char *name,
                                               oxvdb_grid_mask **grid_out);

/**
 * Makes a writer with no grids and no file metadata, adding OpenVDB's statistics
 * metadata to each grid (see `oxvdb_file_writer_set_grid_stats`).
 *
 * Ownership: `*writer_out` is a new handle owned by the caller; free it with
 * `oxvdb_file_writer_free`. Threads: may run on any thread.
 */
oxvdb_status oxvdb_file_writer_new(oxvdb_file_writer **writer_out);

/**
 * Frees the writer. NULL is a no-op. The grids added to it are not touched.
 *
 * Ownership: takes `writer`; the pointer is dead afterwards. Threads: nothing else may
 * use the writer meanwhile or afterwards.
 */
oxvdb_status oxvdb_file_writer_free(oxvdb_file_writer *writer);

/**
 * Whether `_write` adds OpenVDB's statistics metadata to each grid (file_bbox_min,
 * file_bbox_max, file_mem_bytes, file_voxel_count, file_compression), as OpenVDB's
 * `setGridStatsMetadataEnabled`. On by default; off, each grid's metadata is written
 * exactly as the grid holds it.
 *
 * Ownership: borrows `writer` for the call. Threads: writes `writer`.
 */
oxvdb_status oxvdb_file_writer_set_grid_stats(oxvdb_file_writer *writer, bool enabled);

/**
 * Copies every file-level metadata entry of `file` into the writer (replacing entries
 * of the same name), with the types the file stores: how a file is rewritten with its
 * metadata unchanged.
 *
 * Ownership: borrows both for the call. Threads: writes `writer`, reads `file`.
 */
oxvdb_status oxvdb_file_writer_meta_copy_from_file(oxvdb_file_writer *writer,
                                                   const oxvdb_file *file);

/**
 * Sets metadata `key` (UTF-8) to a int64 value, replacing any value there.
 *
 * Ownership: copies `key` and the value; the caller keeps them.
 * Threads: writes `writer`.
 */
oxvdb_status oxvdb_file_writer_meta_set_int64(oxvdb_file_writer *writer,
                                              const char *key,
                                              int64_t value);

/**
 * Sets metadata `key` (UTF-8) to a double value, replacing any value there.
 *
 * Ownership: copies `key` and the value; the caller keeps them.
 * Threads: writes `writer`.
 */
oxvdb_status oxvdb_file_writer_meta_set_double(oxvdb_file_writer *writer,
                                               const char *key,
                                               double value);

/**
 * Sets metadata `key` (UTF-8) to a bool value, replacing any value there.
 *
 * Ownership: copies `key` and the value; the caller keeps them.
 * Threads: writes `writer`.
 */
oxvdb_status oxvdb_file_writer_meta_set_bool(oxvdb_file_writer *writer,
                                             const char *key,
                                             bool value);

/**
 * Sets metadata `key` (UTF-8) to a vec3d value, replacing any value there.
 *
 * Ownership: copies `key` and the value; the caller keeps them.
 * Threads: writes `writer`.
 */
oxvdb_status oxvdb_file_writer_meta_set_vec3d(oxvdb_file_writer *writer,
                                              const char *key,
                                              oxvdb_vec3d value);

/**
 * Sets metadata `key` (UTF-8) to a copy of the UTF-8 string `value`, replacing
 * any value there; invalid UTF-8 fails with OXVDB_STATUS_INVALID_ARGUMENT.
 *
 * Ownership: copies `key` and `value`; the caller keeps them.
 * Threads: writes `writer`.
 */
oxvdb_status oxvdb_file_writer_meta_set_string(oxvdb_file_writer *writer,
                                               const char *key,
                                               const char *value);

/**
 * Removes metadata `key`, or fails with OXVDB_STATUS_NOT_FOUND.
 *
 * Ownership: borrows `writer` and `key` for the call. Threads: writes `writer`.
 */
oxvdb_status oxvdb_file_writer_meta_remove(oxvdb_file_writer *writer, const char *key);

/**
 * Adds a grid of `float` values (OpenVDB's FloatGrid) to the writer, as the next grid of the
 * file. The writer keeps a reference to `grid`, not a copy (adding costs nothing;
 * the grid is never changed): each `_write` writes the grid as it is then. Free
 * the grid only after the last `_write`: a grid freed before fails that `_write`
 * with OXVDB_STATUS_FREED_HANDLE (never a read of freed memory).
 *
 * Ownership: `grid` stays the caller's. Threads: writes `writer`, reads `grid`.
 */
oxvdb_status oxvdb_file_writer_add_grid_f32(oxvdb_file_writer *writer, const oxvdb_grid_f32 *grid);

/**
 * Adds a grid of `float` values (OpenVDB's FloatGrid) to the writer as an instance of grid
 * `parent` (its index among the grids added so far, from 0), as the next grid of
 * the file: OpenVDB's grid instancing. The file stores `grid`'s name, transform
 * and metadata and, in place of a tree, a reference to `parent`'s, which is
 * written once: readers (oxvdb's and OpenVDB's) give the instance `parent`'s tree,
 * and `grid`'s own tree is never read (an empty grid will do). If one of the two
 * is stored as 16-bit floats and the other is not, the instance is written with a
 * copy of `parent`'s tree instead, as OpenVDB does. As for
 * `_add_grid_*`, the writer keeps a reference to `grid`, read at each `_write`.
 * Fails with OXVDB_STATUS_OUT_OF_RANGE if `parent` is not the index of a grid
 * added so far, OXVDB_STATUS_INVALID_ARGUMENT if that grid is itself an instance
 * and OXVDB_STATUS_TYPE_MISMATCH if it holds another value type; nothing is
 * added then.
 *
 * Ownership: `grid` stays the caller's. Threads: writes `writer`, reads `grid`.
 */
oxvdb_status oxvdb_file_writer_add_instance_f32(oxvdb_file_writer *writer,
                                                const oxvdb_grid_f32 *grid,
                                                size_t parent);

/**
 * Adds a grid of `double` values (OpenVDB's DoubleGrid) to the writer, as the next grid of the
 * file. The writer keeps a reference to `grid`, not a copy (adding costs nothing;
 * the grid is never changed): each `_write` writes the grid as it is then. Free
 * the grid only after the last `_write`: a grid freed before fails that `_write`
 * with OXVDB_STATUS_FREED_HANDLE (never a read of freed memory).
 *
 * Ownership: `grid` stays the caller's. Threads: writes `writer`, reads `grid`.
 */
oxvdb_status oxvdb_file_writer_add_grid_f64(oxvdb_file_writer *writer, const oxvdb_grid_f64 *grid);

/**
 * Adds a grid of `double` values (OpenVDB's DoubleGrid) to the writer as an instance of grid
 * `parent` (its index among the grids added so far, from 0), as the next grid of
 * the file: OpenVDB's grid instancing. The file stores `grid`'s name, transform
 * and metadata and, in place of a tree, a reference to `parent`'s, which is
 * written once: readers (oxvdb's and OpenVDB's) give the instance `parent`'s tree,
 * and `grid`'s own tree is never read (an empty grid will do). If one of the two
 * is stored as 16-bit floats and the other is not, the instance is written with a
 * copy of `parent`'s tree instead, as OpenVDB does. As for
 * `_add_grid_*`, the writer keeps a reference to `grid`, read at each `_write`.
 * Fails with OXVDB_STATUS_OUT_OF_RANGE if `parent` is not the index of a grid
 * added so far, OXVDB_STATUS_INVALID_ARGUMENT if that grid is itself an instance
 * and OXVDB_STATUS_TYPE_MISMATCH if it holds another value type; nothing is
 * added then.
 *
 * Ownership: `grid` stays the caller's. Threads: writes `writer`, reads `grid`.
 */
oxvdb_status oxvdb_file_writer_add_instance_f64(oxvdb_file_writer *writer,
                                                const oxvdb_grid_f64 *grid,
                                                size_t parent);

/**
 * Adds a grid of `int32_t` values (OpenVDB's Int32Grid) to the writer, as the next grid of the
 * file. The writer keeps a reference to `grid`, not a copy (adding costs nothing;
 * the grid is never changed): each `_write` writes the grid as it is then. Free
 * the grid only after the last `_write`: a grid freed before fails that `_write`
 * with OXVDB_STATUS_FREED_HANDLE (never a read of freed memory).
 *
 * Ownership: `grid` stays the caller's. Threads: writes `writer`, reads `grid`.
 */
oxvdb_status oxvdb_file_writer_add_grid_i32(oxvdb_file_writer *writer, const oxvdb_grid_i32 *grid);

/**
 * Adds a grid of `int32_t` values (OpenVDB's Int32Grid) to the writer as an instance of grid
 * `parent` (its index among the grids added so far, from 0), as the next grid of
 * the file: OpenVDB's grid instancing. The file stores `grid`'s name, transform
 * and metadata and, in place of a tree, a reference to `parent`'s, which is
 * written once: readers (oxvdb's and OpenVDB's) give the instance `parent`'s tree,
 * and `grid`'s own tree is never read (an empty grid will do). If one of the two
 * is stored as 16-bit floats and the other is not, the instance is written with a
 * copy of `parent`'s tree instead, as OpenVDB does. As for
 * `_add_grid_*`, the writer keeps a reference to `grid`, read at each `_write`.
 * Fails with OXVDB_STATUS_OUT_OF_RANGE if `parent` is not the index of a grid
 * added so far, OXVDB_STATUS_INVALID_ARGUMENT if that grid is itself an instance
 * and OXVDB_STATUS_TYPE_MISMATCH if it holds another value type; nothing is
 * added then.
 *
 * Ownership: `grid` stays the caller's. Threads: writes `writer`, reads `grid`.
 */
oxvdb_status oxvdb_file_writer_add_instance_i32(oxvdb_file_writer *writer,
                                                const oxvdb_grid_i32 *grid,
                                                size_t parent);

/**
 * Adds a grid of `int64_t` values (OpenVDB's Int64Grid) to the writer, as the next grid of the
 * file. The writer keeps a reference to `grid`, not a copy (adding costs nothing;
 * the grid is never changed): each `_write` writes the grid as it is then. Free
 * the grid only after the last `_write`: a grid freed before fails that `_write`
 * with OXVDB_STATUS_FREED_HANDLE (never a read of freed memory).
 *
 * Ownership: `grid` stays the caller's. Threads: writes `writer`, reads `grid`.
 */
oxvdb_status oxvdb_file_writer_add_grid_i64(oxvdb_file_writer *writer, const oxvdb_grid_i64 *grid);

/**
 * Adds a grid of `int64_t` values (OpenVDB's Int64Grid) to the writer as an instance of grid
 * `parent` (its index among the grids added so far, from 0), as the next grid of
 * the file: OpenVDB's grid instancing. The file stores `grid`'s name, transform
 * and metadata and, in place of a tree, a reference to `parent`'s, which is
 * written once: readers (oxvdb's and OpenVDB's) give the instance `parent`'s tree,
 * and `grid`'s own tree is never read (an empty grid will do). If one of the two
 * is stored as 16-bit floats and the other is not, the instance is written with a
 * copy of `parent`'s tree instead, as OpenVDB does. As for
 * `_add_grid_*`, the writer keeps a reference to `grid`, read at each `_write`.
 * Fails with OXVDB_STATUS_OUT_OF_RANGE if `parent` is not the index of a grid
 * added so far, OXVDB_STATUS_INVALID_ARGUMENT if that grid is itself an instance
 * and OXVDB_STATUS_TYPE_MISMATCH if it holds another value type; nothing is
 * added then.
 *
 * Ownership: `grid` stays the caller's. Threads: writes `writer`, reads `grid`.
 */
oxvdb_status oxvdb_file_writer_add_instance_i64(oxvdb_file_writer *writer,
                                                const oxvdb_grid_i64 *grid,
                                                size_t parent);

/**
 * Adds a grid of `bool` values (OpenVDB's BoolGrid) to the writer, as the next grid of the
 * file. The writer keeps a reference to `grid`, not a copy (adding costs nothing;
 * the grid is never changed): each `_write` writes the grid as it is then. Free
 * the grid only after the last `_write`: a grid freed before fails that `_write`
 * with OXVDB_STATUS_FREED_HANDLE (never a read of freed memory).
 *
 * Ownership: `grid` stays the caller's. Threads: writes `writer`, reads `grid`.
 */
oxvdb_status oxvdb_file_writer_add_grid_bool(oxvdb_file_writer *writer,
                                             const oxvdb_grid_bool *grid);

/**
 * Adds a grid of `bool` values (OpenVDB's BoolGrid) to the writer as an instance of grid
 * `parent` (its index among the grids added so far, from 0), as the next grid of
 * the file: OpenVDB's grid instancing. The file stores `grid`'s name, transform
 * and metadata and, in place of a tree, a reference to `parent`'s, which is
 * written once: readers (oxvdb's and OpenVDB's) give the instance `parent`'s tree,
 * and `grid`'s own tree is never read (an empty grid will do). If one of the two
 * is stored as 16-bit floats and the other is not, the instance is written with a
 * copy of `parent`'s tree instead, as OpenVDB does. As for
 * `_add_grid_*`, the writer keeps a reference to `grid`, read at each `_write`.
 * Fails with OXVDB_STATUS_OUT_OF_RANGE if `parent` is not the index of a grid
 * added so far, OXVDB_STATUS_INVALID_ARGUMENT if that grid is itself an instance
 * and OXVDB_STATUS_TYPE_MISMATCH if it holds another value type; nothing is
 * added then.
 *
 * Ownership: `grid` stays the caller's. Threads: writes `writer`, reads `grid`.
 */
oxvdb_status oxvdb_file_writer_add_instance_bool(oxvdb_file_writer *writer,
                                                 const oxvdb_grid_bool *grid,
                                                 size_t parent);

/**
 * Adds a grid of `oxvdb_vec3f` values (OpenVDB's Vec3SGrid) to the writer, as the next grid of the
 * file. The writer keeps a reference to `grid`, not a copy (adding costs nothing;
 * the grid is never changed): each `_write` writes the grid as it is then. Free
 * the grid only after the last `_write`: a grid freed before fails that `_write`
 * with OXVDB_STATUS_FREED_HANDLE (never a read of freed memory).
 *
 * Ownership: `grid` stays the caller's. Threads: writes `writer`, reads `grid`.
 */
oxvdb_status oxvdb_file_writer_add_grid_vec3f(oxvdb_file_writer *writer,
                                              const oxvdb_grid_vec3f *grid);

/**
 * Adds a grid of `oxvdb_vec3f` values (OpenVDB's Vec3SGrid) to the writer as an instance of grid
 * `parent` (its index among the grids added so far, from 0), as the next grid of
 * the file: OpenVDB's grid instancing. The file stores `grid`'s name, transform
 * and metadata and, in place of a tree, a reference to `parent`'s, which is
 * written once: readers (oxvdb's and OpenVDB's) give the instance `parent`'s tree,
 * and `grid`'s own tree is never read (an empty grid will do). If one of the two
 * is stored as 16-bit floats and the other is not, the instance is written with a
 * copy of `parent`'s tree instead, as OpenVDB does. As for
 * `_add_grid_*`, the writer keeps a reference to `grid`, read at each `_write`.
 * Fails with OXVDB_STATUS_OUT_OF_RANGE if `parent` is not the index of a grid
 * added so far, OXVDB_STATUS_INVALID_ARGUMENT if that grid is itself an instance
 * and OXVDB_STATUS_TYPE_MISMATCH if it holds another value type; nothing is
 * added then.
 *
 * Ownership: `grid` stays the caller's. Threads: writes `writer`, reads `grid`.
 */
oxvdb_status oxvdb_file_writer_add_instance_vec3f(oxvdb_file_writer *writer,
                                                  const oxvdb_grid_vec3f *grid,
                                                  size_t parent);

/**
 * Adds a grid of active states only (OpenVDB's MaskGrid) to the writer, as the next grid of the
 * file. The writer keeps a reference to `grid`, not a copy (adding costs nothing;
 * the grid is never changed): each `_write` writes the grid as it is then. Free
 * the grid only after the last `_write`: a grid freed before fails that `_write`
 * with OXVDB_STATUS_FREED_HANDLE (never a read of freed memory).
 *
 * Ownership: `grid` stays the caller's. Threads: writes `writer`, reads `grid`.
 */
oxvdb_status oxvdb_file_writer_add_grid_mask(oxvdb_file_writer *writer,
                                             const oxvdb_grid_mask *grid);

/**
 * Adds a grid of active states only (OpenVDB's MaskGrid) to the writer as an instance of grid
 * `parent` (its index among the grids added so far, from 0), as the next grid of
 * the file: OpenVDB's grid instancing. The file stores `grid`'s name, transform
 * and metadata and, in place of a tree, a reference to `parent`'s, which is
 * written once: readers (oxvdb's and OpenVDB's) give the instance `parent`'s tree,
 * and `grid`'s own tree is never read (an empty grid will do). If one of the two
 * is stored as 16-bit floats and the other is not, the instance is written with a
 * copy of `parent`'s tree instead, as OpenVDB does. As for
 * `_add_grid_*`, the writer keeps a reference to `grid`, read at each `_write`.
 * Fails with OXVDB_STATUS_OUT_OF_RANGE if `parent` is not the index of a grid
 * added so far, OXVDB_STATUS_INVALID_ARGUMENT if that grid is itself an instance
 * and OXVDB_STATUS_TYPE_MISMATCH if it holds another value type; nothing is
 * added then.
 *
 * Ownership: `grid` stays the caller's. Threads: writes `writer`, reads `grid`.
 */
oxvdb_status oxvdb_file_writer_add_instance_mask(oxvdb_file_writer *writer,
                                                 const oxvdb_grid_mask *grid,
                                                 size_t parent);

/**
 * Writes the grids added so far (in order; repeated names get OpenVDB's unique forms)
 * and the file metadata as a `.vdb` file at `path` (UTF-8), replacing any file there:
 * format version 224, read by OpenVDB 10 and later. `compression` is an
 * `oxvdb_compression`; `half_float` stores every float, double and vec3f grid as 16-bit
 * floats (lossy; other grids keep full precision, and a grid whose
 * "is_saved_as_half_float" metadata is true is stored as 16-bit floats either way, as in
 * OpenVDB). The data goes to a temporary file beside `path`, renamed once complete: on
 * failure `path` is untouched. Fails with OXVDB_STATUS_INVALID_ENUM for a bad
 * `compression`, OXVDB_STATUS_FREED_HANDLE (or OXVDB_STATUS_POISONED) if an added grid
 * was freed (or poisoned), OXVDB_STATUS_IO if the file cannot be written and
 * OXVDB_STATUS_INVALID_ARGUMENT for metadata a file cannot hold; nothing is written then.
 * The writer keeps its grids and metadata: it can write again.
 *
 * Ownership: borrows everything for the call. Threads: reads `writer` and every grid
 * added to it (nothing may write them meanwhile).
 */
oxvdb_status oxvdb_file_writer_write(const oxvdb_file_writer *writer,
                                     const char *path,
                                     uint32_t compression,
                                     bool half_float);

/**
 * Makes an empty grid: every voxel reads `background`, inactive; identity
 * transform, empty name, no metadata. (Mask grids ignore `background`.)
 *
 * Ownership: `*grid_out` is a new handle owned by the caller; free it with
 * `_free`. Threads: may run on any thread.
 */
oxvdb_status oxvdb_grid_f32_new(float background, oxvdb_grid_f32 **grid_out);

/**
 * Makes a deep copy of `grid` (tree, transform, name, metadata).
 *
 * Ownership: `*clone_out` is a new handle owned by the caller; free it with
 * `_free`. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f32_clone(const oxvdb_grid_f32 *grid, oxvdb_grid_f32 **clone_out);

/**
 * Frees `grid` and everything it owns. NULL is a no-op. Accessors, iterators
 * and cursors of the grid stay allocated: calls on them then fail with
 * OXVDB_STATUS_FREED_HANDLE until they are freed with their own `_free`.
 *
 * Ownership: takes `grid`; the pointer is dead afterwards (a second `_free`
 * fails with OXVDB_STATUS_FREED_HANDLE). Threads: nothing else may use the grid
 * meanwhile or afterwards.
 */
oxvdb_status oxvdb_grid_f32_free(oxvdb_grid_f32 *grid);

/**
 * Number of active voxels, each active tile counted by its extent.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f32_active_voxel_count(const oxvdb_grid_f32 *grid, uint64_t *count_out);

/**
 * Number of leaf nodes (8x8x8 voxel blocks).
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f32_leaf_count(const oxvdb_grid_f32 *grid, uint64_t *count_out);

/**
 * Number of nodes at `level`: 0 leaves, 1 lower internal nodes (16^3 leaves
 * each), 2 upper internal nodes (32^3 lower nodes each), 3 the root (always 1).
 * Other levels fail with OXVDB_STATUS_BAD_LEVEL.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f32_node_count(const oxvdb_grid_f32 *grid,
                                       uint32_t level,
                                       uint64_t *count_out);

/**
 * The smallest box holding every active voxel and active tile.
 * `*found_out` tells whether anything is active; `*bbox_out` is written only then.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f32_active_bbox(const oxvdb_grid_f32 *grid,
                                        oxvdb_bbox *bbox_out,
                                        bool *found_out);

/**
 * Bytes of memory the tree uses (nodes, tiles and the root table).
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f32_mem_usage(const oxvdb_grid_f32 *grid, uint64_t *bytes_out);

/**
 * The background: the value of every voxel not stored in a node or tile.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f32_background(const oxvdb_grid_f32 *grid, float *background_out);

/**
 * Changes the background; inactive values equal to the old background (or its
 * negative) become the new one (or its negative), as in OpenVDB. Frees no
 * nodes: accessors keep their caches.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_f32_set_background(oxvdb_grid_f32 *grid, float background);

/**
 * The world-space size of a voxel along each index axis.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f32_voxel_size(const oxvdb_grid_f32 *grid, oxvdb_vec3d *voxel_size_out);

/**
 * The world position of the index-space origin.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f32_translation(const oxvdb_grid_f32 *grid, oxvdb_vec3d *translation_out);

/**
 * The index-to-world map as a 3x4 matrix.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f32_affine(const oxvdb_grid_f32 *grid, oxvdb_mat34 *affine_out);

/**
 * Replaces the transform by a general affine map. A map that is not invertible
 * or not finite fails with OXVDB_STATUS_SINGULAR_TRANSFORM (grid unchanged).
 *
 * Ownership: borrows `grid` and `affine` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_f32_set_affine(oxvdb_grid_f32 *grid, const oxvdb_mat34 *affine);

/**
 * Replaces the transform by a per-axis voxel size followed by a translation of
 * the index-space origin. A zero or non-finite size fails with
 * OXVDB_STATUS_SINGULAR_TRANSFORM (grid unchanged).
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_f32_set_scale_translation(oxvdb_grid_f32 *grid,
                                                  oxvdb_vec3d voxel_size,
                                                  oxvdb_vec3d translation);

/**
 * Maps a (fractional) index-space point to world space.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f32_index_to_world(const oxvdb_grid_f32 *grid,
                                           oxvdb_vec3d index,
                                           oxvdb_vec3d *world_out);

/**
 * Maps a world-space point to fractional index space (voxel centres are at
 * integer coordinates).
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f32_world_to_index(const oxvdb_grid_f32 *grid,
                                           oxvdb_vec3d world,
                                           oxvdb_vec3d *index_out);

/**
 * Copies the grid's name (UTF-8, "" by default) into `buf` (see "Strings out"
 * in the conventions: `*len_out` is its length in bytes; `capacity` 0 with a
 * NULL `buf` asks for the length only).
 *
 * Ownership: borrows everything for the call; `buf` stays the caller's.
 * Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f32_name(const oxvdb_grid_f32 *grid,
                                 char *buf,
                                 size_t capacity,
                                 size_t *len_out);

/**
 * Renames the grid; `name` must be UTF-8 (else OXVDB_STATUS_INVALID_ARGUMENT).
 *
 * Ownership: copies `name`; the caller keeps it. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_f32_set_name(oxvdb_grid_f32 *grid, const char *name);

/**
 * The value at `xyz` (the background where nothing is stored; mask grids: the
 * active state).
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f32_get(const oxvdb_grid_f32 *grid, oxvdb_coord xyz, float *value_out);

/**
 * Value and active state at `xyz`.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f32_probe(const oxvdb_grid_f32 *grid,
                                  oxvdb_coord xyz,
                                  float *value_out,
                                  bool *active_out);

/**
 * Whether the voxel at `xyz` is active.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f32_is_on(const oxvdb_grid_f32 *grid, oxvdb_coord xyz, bool *active_out);

/**
 * Sets the value at `xyz` and marks the voxel active (mask grids: only
 * activates). A tile is split into nodes only where the write changes it.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_f32_set(oxvdb_grid_f32 *grid, oxvdb_coord xyz, float value);

/**
 * Sets the value at `xyz`, keeping its active state (mask grids: no effect).
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_f32_set_only(oxvdb_grid_f32 *grid, oxvdb_coord xyz, float value);

/**
 * Marks the voxel at `xyz` inactive, keeping its value.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_f32_set_off(oxvdb_grid_f32 *grid, oxvdb_coord xyz);

/**
 * Sets the active state of the voxel at `xyz`, keeping its value.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_f32_set_active(oxvdb_grid_f32 *grid, oxvdb_coord xyz, bool active);

/**
 * Sets every voxel of `bbox` to `value` and `active`, as tiles where the box
 * covers whole nodes (OpenVDB's `fill`). Fails with OXVDB_STATUS_BAD_BBOX for
 * min > max and OXVDB_STATUS_BBOX_TOO_LARGE past 2^24 root regions (4096^3
 * voxels each), leaving the grid unchanged. May free nodes.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_f32_fill(oxvdb_grid_f32 *grid, oxvdb_bbox bbox, float value, bool active);

/**
 * Writes a tile at `level` covering `xyz` (0 = one voxel, 1 = 8^3, 2 = 128^3,
 * 3 = a 4096^3 root tile), replacing whatever was there; other levels fail with
 * OXVDB_STATUS_BAD_LEVEL. May free nodes.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_f32_add_tile(oxvdb_grid_f32 *grid,
                                     uint32_t level,
                                     oxvdb_coord xyz,
                                     float value,
                                     bool active);

/**
 * Removes every node and tile; the background stays. Frees nodes.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_f32_clear(oxvdb_grid_f32 *grid);

/**
 * Replaces nodes whose values are constant within `tolerance` (with one active
 * state) by tiles of their median value, and drops inactive background root
 * tiles (OpenVDB's `prune`). Frees nodes.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_f32_prune(oxvdb_grid_f32 *grid, float tolerance);

/**
 * Replaces every active tile by leaves of active voxels with the tile's value.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_f32_voxelize_active_tiles(oxvdb_grid_f32 *grid);

/**
 * Reads the values at `n` coordinates into `values_out[0..n]` (mask grids: the
 * states), each from the root down as `_get` (OpenVDB's `tree.getValue`): for
 * scattered points a cache only costs; for coherent ones use an accessor's
 * `_get_batch`. `n == 0` allows NULL arrays; the arrays must not overlap.
 *
 * Ownership: borrows the arrays for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f32_get_batch(const oxvdb_grid_f32 *grid,
                                      const oxvdb_coord *coords,
                                      size_t n,
                                      float *values_out);

/**
 * Sets the values at `n` coordinates (`values[i]` at `coords[i]`, in order) and
 * marks them active, with one accessor cache for the whole batch. `n == 0`
 * allows NULL arrays.
 *
 * Ownership: borrows the arrays for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_f32_set_batch(oxvdb_grid_f32 *grid,
                                      const oxvdb_coord *coords,
                                      const float *values,
                                      size_t n);

/**
 * Makes an empty grid: every voxel reads `background`, inactive; identity
 * transform, empty name, no metadata. (Mask grids ignore `background`.)
 *
 * Ownership: `*grid_out` is a new handle owned by the caller; free it with
 * `_free`. Threads: may run on any thread.
 */
oxvdb_status oxvdb_grid_f64_new(double background, oxvdb_grid_f64 **grid_out);

/**
 * Makes a deep copy of `grid` (tree, transform, name, metadata).
 *
 * Ownership: `*clone_out` is a new handle owned by the caller; free it with
 * `_free`. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f64_clone(const oxvdb_grid_f64 *grid, oxvdb_grid_f64 **clone_out);

/**
 * Frees `grid` and everything it owns. NULL is a no-op. Accessors, iterators
 * and cursors of the grid stay allocated: calls on them then fail with
 * OXVDB_STATUS_FREED_HANDLE until they are freed with their own `_free`.
 *
 * Ownership: takes `grid`; the pointer is dead afterwards (a second `_free`
 * fails with OXVDB_STATUS_FREED_HANDLE). Threads: nothing else may use the grid
 * meanwhile or afterwards.
 */
oxvdb_status oxvdb_grid_f64_free(oxvdb_grid_f64 *grid);

/**
 * Number of active voxels, each active tile counted by its extent.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f64_active_voxel_count(const oxvdb_grid_f64 *grid, uint64_t *count_out);

/**
 * Number of leaf nodes (8x8x8 voxel blocks).
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f64_leaf_count(const oxvdb_grid_f64 *grid, uint64_t *count_out);

/**
 * Number of nodes at `level`: 0 leaves, 1 lower internal nodes (16^3 leaves
 * each), 2 upper internal nodes (32^3 lower nodes each), 3 the root (always 1).
 * Other levels fail with OXVDB_STATUS_BAD_LEVEL.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f64_node_count(const oxvdb_grid_f64 *grid,
                                       uint32_t level,
                                       uint64_t *count_out);

/**
 * The smallest box holding every active voxel and active tile.
 * `*found_out` tells whether anything is active; `*bbox_out` is written only then.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f64_active_bbox(const oxvdb_grid_f64 *grid,
                                        oxvdb_bbox *bbox_out,
                                        bool *found_out);

/**
 * Bytes of memory the tree uses (nodes, tiles and the root table).
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f64_mem_usage(const oxvdb_grid_f64 *grid, uint64_t *bytes_out);

/**
 * The background: the value of every voxel not stored in a node or tile.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f64_background(const oxvdb_grid_f64 *grid, double *background_out);

/**
 * Changes the background; inactive values equal to the old background (or its
 * negative) become the new one (or its negative), as in OpenVDB. Frees no
 * nodes: accessors keep their caches.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_f64_set_background(oxvdb_grid_f64 *grid, double background);

/**
 * The world-space size of a voxel along each index axis.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f64_voxel_size(const oxvdb_grid_f64 *grid, oxvdb_vec3d *voxel_size_out);

/**
 * The world position of the index-space origin.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f64_translation(const oxvdb_grid_f64 *grid, oxvdb_vec3d *translation_out);

/**
 * The index-to-world map as a 3x4 matrix.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f64_affine(const oxvdb_grid_f64 *grid, oxvdb_mat34 *affine_out);

/**
 * Replaces the transform by a general affine map. A map that is not invertible
 * or not finite fails with OXVDB_STATUS_SINGULAR_TRANSFORM (grid unchanged).
 *
 * Ownership: borrows `grid` and `affine` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_f64_set_affine(oxvdb_grid_f64 *grid, const oxvdb_mat34 *affine);

/**
 * Replaces the transform by a per-axis voxel size followed by a translation of
 * the index-space origin. A zero or non-finite size fails with
 * OXVDB_STATUS_SINGULAR_TRANSFORM (grid unchanged).
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_f64_set_scale_translation(oxvdb_grid_f64 *grid,
                                                  oxvdb_vec3d voxel_size,
                                                  oxvdb_vec3d translation);

/**
 * Maps a (fractional) index-space point to world space.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f64_index_to_world(const oxvdb_grid_f64 *grid,
                                           oxvdb_vec3d index,
                                           oxvdb_vec3d *world_out);

/**
 * Maps a world-space point to fractional index space (voxel centres are at
 * integer coordinates).
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f64_world_to_index(const oxvdb_grid_f64 *grid,
                                           oxvdb_vec3d world,
                                           oxvdb_vec3d *index_out);

/**
 * Copies the grid's name (UTF-8, "" by default) into `buf` (see "Strings out"
 * in the conventions: `*len_out` is its length in bytes; `capacity` 0 with a
 * NULL `buf` asks for the length only).
 *
 * Ownership: borrows everything for the call; `buf` stays the caller's.
 * Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f64_name(const oxvdb_grid_f64 *grid,
                                 char *buf,
                                 size_t capacity,
                                 size_t *len_out);

/**
 * Renames the grid; `name` must be UTF-8 (else OXVDB_STATUS_INVALID_ARGUMENT).
 *
 * Ownership: copies `name`; the caller keeps it. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_f64_set_name(oxvdb_grid_f64 *grid, const char *name);

/**
 * The value at `xyz` (the background where nothing is stored; mask grids: the
 * active state).
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f64_get(const oxvdb_grid_f64 *grid, oxvdb_coord xyz, double *value_out);

/**
 * Value and active state at `xyz`.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f64_probe(const oxvdb_grid_f64 *grid,
                                  oxvdb_coord xyz,
                                  double *value_out,
                                  bool *active_out);

/**
 * Whether the voxel at `xyz` is active.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f64_is_on(const oxvdb_grid_f64 *grid, oxvdb_coord xyz, bool *active_out);

/**
 * Sets the value at `xyz` and marks the voxel active (mask grids: only
 * activates). A tile is split into nodes only where the write changes it.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_f64_set(oxvdb_grid_f64 *grid, oxvdb_coord xyz, double value);

/**
 * Sets the value at `xyz`, keeping its active state (mask grids: no effect).
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_f64_set_only(oxvdb_grid_f64 *grid, oxvdb_coord xyz, double value);

/**
 * Marks the voxel at `xyz` inactive, keeping its value.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_f64_set_off(oxvdb_grid_f64 *grid, oxvdb_coord xyz);

/**
 * Sets the active state of the voxel at `xyz`, keeping its value.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_f64_set_active(oxvdb_grid_f64 *grid, oxvdb_coord xyz, bool active);

/**
 * Sets every voxel of `bbox` to `value` and `active`, as tiles where the box
 * covers whole nodes (OpenVDB's `fill`). Fails with OXVDB_STATUS_BAD_BBOX for
 * min > max and OXVDB_STATUS_BBOX_TOO_LARGE past 2^24 root regions (4096^3
 * voxels each), leaving the grid unchanged. May free nodes.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_f64_fill(oxvdb_grid_f64 *grid, oxvdb_bbox bbox, double value, bool active);

/**
 * Writes a tile at `level` covering `xyz` (0 = one voxel, 1 = 8^3, 2 = 128^3,
 * 3 = a 4096^3 root tile), replacing whatever was there; other levels fail with
 * OXVDB_STATUS_BAD_LEVEL. May free nodes.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_f64_add_tile(oxvdb_grid_f64 *grid,
                                     uint32_t level,
                                     oxvdb_coord xyz,
                                     double value,
                                     bool active);

/**
 * Removes every node and tile; the background stays. Frees nodes.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_f64_clear(oxvdb_grid_f64 *grid);

/**
 * Replaces nodes whose values are constant within `tolerance` (with one active
 * state) by tiles of their median value, and drops inactive background root
 * tiles (OpenVDB's `prune`). Frees nodes.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_f64_prune(oxvdb_grid_f64 *grid, double tolerance);

/**
 * Replaces every active tile by leaves of active voxels with the tile's value.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_f64_voxelize_active_tiles(oxvdb_grid_f64 *grid);

/**
 * Reads the values at `n` coordinates into `values_out[0..n]` (mask grids: the
 * states), each from the root down as `_get` (OpenVDB's `tree.getValue`): for
 * scattered points a cache only costs; for coherent ones use an accessor's
 * `_get_batch`. `n == 0` allows NULL arrays; the arrays must not overlap.
 *
 * Ownership: borrows the arrays for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f64_get_batch(const oxvdb_grid_f64 *grid,
                                      const oxvdb_coord *coords,
                                      size_t n,
                                      double *values_out);

/**
 * Sets the values at `n` coordinates (`values[i]` at `coords[i]`, in order) and
 * marks them active, with one accessor cache for the whole batch. `n == 0`
 * allows NULL arrays.
 *
 * Ownership: borrows the arrays for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_f64_set_batch(oxvdb_grid_f64 *grid,
                                      const oxvdb_coord *coords,
                                      const double *values,
                                      size_t n);

/**
 * Makes an empty grid: every voxel reads `background`, inactive; identity
 * transform, empty name, no metadata. (Mask grids ignore `background`.)
 *
 * Ownership: `*grid_out` is a new handle owned by the caller; free it with
 * `_free`. Threads: may run on any thread.
 */
oxvdb_status oxvdb_grid_i32_new(int32_t background, oxvdb_grid_i32 **grid_out);

/**
 * Makes a deep copy of `grid` (tree, transform, name, metadata).
 *
 * Ownership: `*clone_out` is a new handle owned by the caller; free it with
 * `_free`. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_i32_clone(const oxvdb_grid_i32 *grid, oxvdb_grid_i32 **clone_out);

/**
 * Frees `grid` and everything it owns. NULL is a no-op. Accessors, iterators
 * and cursors of the grid stay allocated: calls on them then fail with
 * OXVDB_STATUS_FREED_HANDLE until they are freed with their own `_free`.
 *
 * Ownership: takes `grid`; the pointer is dead afterwards (a second `_free`
 * fails with OXVDB_STATUS_FREED_HANDLE). Threads: nothing else may use the grid
 * meanwhile or afterwards.
 */
oxvdb_status oxvdb_grid_i32_free(oxvdb_grid_i32 *grid);

/**
 * Number of active voxels, each active tile counted by its extent.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_i32_active_voxel_count(const oxvdb_grid_i32 *grid, uint64_t *count_out);

/**
 * Number of leaf nodes (8x8x8 voxel blocks).
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_i32_leaf_count(const oxvdb_grid_i32 *grid, uint64_t *count_out);

/**
 * Number of nodes at `level`: 0 leaves, 1 lower internal nodes (16^3 leaves
 * each), 2 upper internal nodes (32^3 lower nodes each), 3 the root (always 1).
 * Other levels fail with OXVDB_STATUS_BAD_LEVEL.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_i32_node_count(const oxvdb_grid_i32 *grid,
                                       uint32_t level,
                                       uint64_t *count_out);

/**
 * The smallest box holding every active voxel and active tile.
 * `*found_out` tells whether anything is active; `*bbox_out` is written only then.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_i32_active_bbox(const oxvdb_grid_i32 *grid,
                                        oxvdb_bbox *bbox_out,
                                        bool *found_out);

/**
 * Bytes of memory the tree uses (nodes, tiles and the root table).
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_i32_mem_usage(const oxvdb_grid_i32 *grid, uint64_t *bytes_out);

/**
 * The background: the value of every voxel not stored in a node or tile.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_i32_background(const oxvdb_grid_i32 *grid, int32_t *background_out);

/**
 * Changes the background; inactive values equal to the old background (or its
 * negative) become the new one (or its negative), as in OpenVDB. Frees no
 * nodes: accessors keep their caches.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_i32_set_background(oxvdb_grid_i32 *grid, int32_t background);

/**
 * The world-space size of a voxel along each index axis.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_i32_voxel_size(const oxvdb_grid_i32 *grid, oxvdb_vec3d *voxel_size_out);

/**
 * The world position of the index-space origin.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_i32_translation(const oxvdb_grid_i32 *grid, oxvdb_vec3d *translation_out);

/**
 * The index-to-world map as a 3x4 matrix.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_i32_affine(const oxvdb_grid_i32 *grid, oxvdb_mat34 *affine_out);

/**
 * Replaces the transform by a general affine map. A map that is not invertible
 * or not finite fails with OXVDB_STATUS_SINGULAR_TRANSFORM (grid unchanged).
 *
 * Ownership: borrows `grid` and `affine` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_i32_set_affine(oxvdb_grid_i32 *grid, const oxvdb_mat34 *affine);

/**
 * Replaces the transform by a per-axis voxel size followed by a translation of
 * the index-space origin. A zero or non-finite size fails with
 * OXVDB_STATUS_SINGULAR_TRANSFORM (grid unchanged).
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_i32_set_scale_translation(oxvdb_grid_i32 *grid,
                                                  oxvdb_vec3d voxel_size,
                                                  oxvdb_vec3d translation);

/**
 * Maps a (fractional) index-space point to world space.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_i32_index_to_world(const oxvdb_grid_i32 *grid,
                                           oxvdb_vec3d index,
                                           oxvdb_vec3d *world_out);

/**
 * Maps a world-space point to fractional index space (voxel centres are at
 * integer coordinates).
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_i32_world_to_index(const oxvdb_grid_i32 *grid,
                                           oxvdb_vec3d world,
                                           oxvdb_vec3d *index_out);

/**
 * Copies the grid's name (UTF-8, "" by default) into `buf` (see "Strings out"
 * in the conventions: `*len_out` is its length in bytes; `capacity` 0 with a
 * NULL `buf` asks for the length only).
 *
 * Ownership: borrows everything for the call; `buf` stays the caller's.
 * Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_i32_name(const oxvdb_grid_i32 *grid,
                                 char *buf,
                                 size_t capacity,
                                 size_t *len_out);

/**
 * Renames the grid; `name` must be UTF-8 (else OXVDB_STATUS_INVALID_ARGUMENT).
 *
 * Ownership: copies `name`; the caller keeps it. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_i32_set_name(oxvdb_grid_i32 *grid, const char *name);

/**
 * The value at `xyz` (the background where nothing is stored; mask grids: the
 * active state).
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_i32_get(const oxvdb_grid_i32 *grid, oxvdb_coord xyz, int32_t *value_out);

/**
 * Value and active state at `xyz`.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_i32_probe(const oxvdb_grid_i32 *grid,
                                  oxvdb_coord xyz,
                                  int32_t *value_out,
                                  bool *active_out);

/**
 * Whether the voxel at `xyz` is active.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_i32_is_on(const oxvdb_grid_i32 *grid, oxvdb_coord xyz, bool *active_out);

/**
 * Sets the value at `xyz` and marks the voxel active (mask grids: only
 * activates). A tile is split into nodes only where the write changes it.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_i32_set(oxvdb_grid_i32 *grid, oxvdb_coord xyz, int32_t value);

/**
 * Sets the value at `xyz`, keeping its active state (mask grids: no effect).
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_i32_set_only(oxvdb_grid_i32 *grid, oxvdb_coord xyz, int32_t value);

/**
 * Marks the voxel at `xyz` inactive, keeping its value.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_i32_set_off(oxvdb_grid_i32 *grid, oxvdb_coord xyz);

/**
 * Sets the active state of the voxel at `xyz`, keeping its value.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_i32_set_active(oxvdb_grid_i32 *grid, oxvdb_coord xyz, bool active);

/**
 * Sets every voxel of `bbox` to `value` and `active`, as tiles where the box
 * covers whole nodes (OpenVDB's `fill`). Fails with OXVDB_STATUS_BAD_BBOX for
 * min > max and OXVDB_STATUS_BBOX_TOO_LARGE past 2^24 root regions (4096^3
 * voxels each), leaving the grid unchanged. May free nodes.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_i32_fill(oxvdb_grid_i32 *grid, oxvdb_bbox bbox, int32_t value, bool active);

/**
 * Writes a tile at `level` covering `xyz` (0 = one voxel, 1 = 8^3, 2 = 128^3,
 * 3 = a 4096^3 root tile), replacing whatever was there; other levels fail with
 * OXVDB_STATUS_BAD_LEVEL. May free nodes.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_i32_add_tile(oxvdb_grid_i32 *grid,
                                     uint32_t level,
                                     oxvdb_coord xyz,
                                     int32_t value,
                                     bool active);

/**
 * Removes every node and tile; the background stays. Frees nodes.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_i32_clear(oxvdb_grid_i32 *grid);

/**
 * Replaces nodes whose values are constant within `tolerance` (with one active
 * state) by tiles of their median value, and drops inactive background root
 * tiles (OpenVDB's `prune`). Frees nodes.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_i32_prune(oxvdb_grid_i32 *grid, int32_t tolerance);

/**
 * Replaces every active tile by leaves of active voxels with the tile's value.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_i32_voxelize_active_tiles(oxvdb_grid_i32 *grid);

/**
 * Reads the values at `n` coordinates into `values_out[0..n]` (mask grids: the
 * states), each from the root down as `_get` (OpenVDB's `tree.getValue`): for
 * scattered points a cache only costs; for coherent ones use an accessor's
 * `_get_batch`. `n == 0` allows NULL arrays; the arrays must not overlap.
 *
 * Ownership: borrows the arrays for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_i32_get_batch(const oxvdb_grid_i32 *grid,
                                      const oxvdb_coord *coords,
                                      size_t n,
                                      int32_t *values_out);

/**
 * Sets the values at `n` coordinates (`values[i]` at `coords[i]`, in order) and
 * marks them active, with one accessor cache for the whole batch. `n == 0`
 * allows NULL arrays.
 *
 * Ownership: borrows the arrays for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_i32_set_batch(oxvdb_grid_i32 *grid,
                                      const oxvdb_coord *coords,
                                      const int32_t *values,
                                      size_t n);

/**
 * Makes an empty grid: every voxel reads `background`, inactive; identity
 * transform, empty name, no metadata. (Mask grids ignore `background`.)
 *
 * Ownership: `*grid_out` is a new handle owned by the caller; free it with
 * `_free`. Threads: may run on any thread.
 */
oxvdb_status oxvdb_grid_i64_new(int64_t background, oxvdb_grid_i64 **grid_out);

/**
 * Makes a deep copy of `grid` (tree, transform, name, metadata).
 *
 * Ownership: `*clone_out` is a new handle owned by the caller; free it with
 * `_free`. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_i64_clone(const oxvdb_grid_i64 *grid, oxvdb_grid_i64 **clone_out);

/**
 * Frees `grid` and everything it owns. NULL is a no-op. Accessors, iterators
 * and cursors of the grid stay allocated: calls on them then fail with
 * OXVDB_STATUS_FREED_HANDLE until they are freed with their own `_free`.
 *
 * Ownership: takes `grid`; the pointer is dead afterwards (a second `_free`
 * fails with OXVDB_STATUS_FREED_HANDLE). Threads: nothing else may use the grid
 * meanwhile or afterwards.
 */
oxvdb_status oxvdb_grid_i64_free(oxvdb_grid_i64 *grid);

/**
 * Number of active voxels, each active tile counted by its extent.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_i64_active_voxel_count(const oxvdb_grid_i64 *grid, uint64_t *count_out);

/**
 * Number of leaf nodes (8x8x8 voxel blocks).
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_i64_leaf_count(const oxvdb_grid_i64 *grid, uint64_t *count_out);

/**
 * Number of nodes at `level`: 0 leaves, 1 lower internal nodes (16^3 leaves
 * each), 2 upper internal nodes (32^3 lower nodes each), 3 the root (always 1).
 * Other levels fail with OXVDB_STATUS_BAD_LEVEL.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_i64_node_count(const oxvdb_grid_i64 *grid,
                                       uint32_t level,
                                       uint64_t *count_out);

/**
 * The smallest box holding every active voxel and active tile.
 * `*found_out` tells whether anything is active; `*bbox_out` is written only then.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_i64_active_bbox(const oxvdb_grid_i64 *grid,
                                        oxvdb_bbox *bbox_out,
                                        bool *found_out);

/**
 * Bytes of memory the tree uses (nodes, tiles and the root table).
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_i64_mem_usage(const oxvdb_grid_i64 *grid, uint64_t *bytes_out);

/**
 * The background: the value of every voxel not stored in a node or tile.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_i64_background(const oxvdb_grid_i64 *grid, int64_t *background_out);

/**
 * Changes the background; inactive values equal to the old background (or its
 * negative) become the new one (or its negative), as in OpenVDB. Frees no
 * nodes: accessors keep their caches.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_i64_set_background(oxvdb_grid_i64 *grid, int64_t background);

/**
 * The world-space size of a voxel along each index axis.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_i64_voxel_size(const oxvdb_grid_i64 *grid, oxvdb_vec3d *voxel_size_out);

/**
 * The world position of the index-space origin.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_i64_translation(const oxvdb_grid_i64 *grid, oxvdb_vec3d *translation_out);

/**
 * The index-to-world map as a 3x4 matrix.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_i64_affine(const oxvdb_grid_i64 *grid, oxvdb_mat34 *affine_out);

/**
 * Replaces the transform by a general affine map. A map that is not invertible
 * or not finite fails with OXVDB_STATUS_SINGULAR_TRANSFORM (grid unchanged).
 *
 * Ownership: borrows `grid` and `affine` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_i64_set_affine(oxvdb_grid_i64 *grid, const oxvdb_mat34 *affine);

/**
 * Replaces the transform by a per-axis voxel size followed by a translation of
 * the index-space origin. A zero or non-finite size fails with
 * OXVDB_STATUS_SINGULAR_TRANSFORM (grid unchanged).
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_i64_set_scale_translation(oxvdb_grid_i64 *grid,
                                                  oxvdb_vec3d voxel_size,
                                                  oxvdb_vec3d translation);

/**
 * Maps a (fractional) index-space point to world space.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_i64_index_to_world(const oxvdb_grid_i64 *grid,
                                           oxvdb_vec3d index,
                                           oxvdb_vec3d *world_out);

/**
 * Maps a world-space point to fractional index space (voxel centres are at
 * integer coordinates).
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_i64_world_to_index(const oxvdb_grid_i64 *grid,
                                           oxvdb_vec3d world,
                                           oxvdb_vec3d *index_out);

/**
 * Copies the grid's name (UTF-8, "" by default) into `buf` (see "Strings out"
 * in the conventions: `*len_out` is its length in bytes; `capacity` 0 with a
 * NULL `buf` asks for the length only).
 *
 * Ownership: borrows everything for the call; `buf` stays the caller's.
 * Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_i64_name(const oxvdb_grid_i64 *grid,
                                 char *buf,
                                 size_t capacity,
                                 size_t *len_out);

/**
 * Renames the grid; `name` must be UTF-8 (else OXVDB_STATUS_INVALID_ARGUMENT).
 *
 * Ownership: copies `name`; the caller keeps it. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_i64_set_name(oxvdb_grid_i64 *grid, const char *name);

/**
 * The value at `xyz` (the background where nothing is stored; mask grids: the
 * active state).
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_i64_get(const oxvdb_grid_i64 *grid, oxvdb_coord xyz, int64_t *value_out);

/**
 * Value and active state at `xyz`.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_i64_probe(const oxvdb_grid_i64 *grid,
                                  oxvdb_coord xyz,
                                  int64_t *value_out,
                                  bool *active_out);

/**
 * Whether the voxel at `xyz` is active.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_i64_is_on(const oxvdb_grid_i64 *grid, oxvdb_coord xyz, bool *active_out);

/**
 * Sets the value at `xyz` and marks the voxel active (mask grids: only
 * activates). A tile is split into nodes only where the write changes it.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_i64_set(oxvdb_grid_i64 *grid, oxvdb_coord xyz, int64_t value);

/**
 * Sets the value at `xyz`, keeping its active state (mask grids: no effect).
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_i64_set_only(oxvdb_grid_i64 *grid, oxvdb_coord xyz, int64_t value);

/**
 * Marks the voxel at `xyz` inactive, keeping its value.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_i64_set_off(oxvdb_grid_i64 *grid, oxvdb_coord xyz);

/**
 * Sets the active state of the voxel at `xyz`, keeping its value.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_i64_set_active(oxvdb_grid_i64 *grid, oxvdb_coord xyz, bool active);

/**
 * Sets every voxel of `bbox` to `value` and `active`, as tiles where the box
 * covers whole nodes (OpenVDB's `fill`). Fails with OXVDB_STATUS_BAD_BBOX for
 * min > max and OXVDB_STATUS_BBOX_TOO_LARGE past 2^24 root regions (4096^3
 * voxels each), leaving the grid unchanged. May free nodes.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_i64_fill(oxvdb_grid_i64 *grid, oxvdb_bbox bbox, int64_t value, bool active);

/**
 * Writes a tile at `level` covering `xyz` (0 = one voxel, 1 = 8^3, 2 = 128^3,
 * 3 = a 4096^3 root tile), replacing whatever was there; other levels fail with
 * OXVDB_STATUS_BAD_LEVEL. May free nodes.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_i64_add_tile(oxvdb_grid_i64 *grid,
                                     uint32_t level,
                                     oxvdb_coord xyz,
                                     int64_t value,
                                     bool active);

/**
 * Removes every node and tile; the background stays. Frees nodes.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_i64_clear(oxvdb_grid_i64 *grid);

/**
 * Replaces nodes whose values are constant within `tolerance` (with one active
 * state) by tiles of their median value, and drops inactive background root
 * tiles (OpenVDB's `prune`). Frees nodes.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_i64_prune(oxvdb_grid_i64 *grid, int64_t tolerance);

/**
 * Replaces every active tile by leaves of active voxels with the tile's value.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_i64_voxelize_active_tiles(oxvdb_grid_i64 *grid);

/**
 * Reads the values at `n` coordinates into `values_out[0..n]` (mask grids: the
 * states), each from the root down as `_get` (OpenVDB's `tree.getValue`): for
 * scattered points a cache only costs; for coherent ones use an accessor's
 * `_get_batch`. `n == 0` allows NULL arrays; the arrays must not overlap.
 *
 * Ownership: borrows the arrays for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_i64_get_batch(const oxvdb_grid_i64 *grid,
                                      const oxvdb_coord *coords,
                                      size_t n,
                                      int64_t *values_out);

/**
 * Sets the values at `n` coordinates (`values[i]` at `coords[i]`, in order) and
 * marks them active, with one accessor cache for the whole batch. `n == 0`
 * allows NULL arrays.
 *
 * Ownership: borrows the arrays for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_i64_set_batch(oxvdb_grid_i64 *grid,
                                      const oxvdb_coord *coords,
                                      const int64_t *values,
                                      size_t n);

/**
 * Makes an empty grid: every voxel reads `background`, inactive; identity
 * transform, empty name, no metadata. (Mask grids ignore `background`.)
 *
 * Ownership: `*grid_out` is a new handle owned by the caller; free it with
 * `_free`. Threads: may run on any thread.
 */
oxvdb_status oxvdb_grid_bool_new(bool background, oxvdb_grid_bool **grid_out);

/**
 * Makes a deep copy of `grid` (tree, transform, name, metadata).
 *
 * Ownership: `*clone_out` is a new handle owned by the caller; free it with
 * `_free`. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_bool_clone(const oxvdb_grid_bool *grid, oxvdb_grid_bool **clone_out);

/**
 * Frees `grid` and everything it owns. NULL is a no-op. Accessors, iterators
 * and cursors of the grid stay allocated: calls on them then fail with
 * OXVDB_STATUS_FREED_HANDLE until they are freed with their own `_free`.
 *
 * Ownership: takes `grid`; the pointer is dead afterwards (a second `_free`
 * fails with OXVDB_STATUS_FREED_HANDLE). Threads: nothing else may use the grid
 * meanwhile or afterwards.
 */
oxvdb_status oxvdb_grid_bool_free(oxvdb_grid_bool *grid);

/**
 * Number of active voxels, each active tile counted by its extent.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_bool_active_voxel_count(const oxvdb_grid_bool *grid, uint64_t *count_out);

/**
 * Number of leaf nodes (8x8x8 voxel blocks).
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_bool_leaf_count(const oxvdb_grid_bool *grid, uint64_t *count_out);

/**
 * Number of nodes at `level`: 0 leaves, 1 lower internal nodes (16^3 leaves
 * each), 2 upper internal nodes (32^3 lower nodes each), 3 the root (always 1).
 * Other levels fail with OXVDB_STATUS_BAD_LEVEL.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_bool_node_count(const oxvdb_grid_bool *grid,
                                        uint32_t level,
                                        uint64_t *count_out);

/**
 * The smallest box holding every active voxel and active tile.
 * `*found_out` tells whether anything is active; `*bbox_out` is written only then.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_bool_active_bbox(const oxvdb_grid_bool *grid,
                                         oxvdb_bbox *bbox_out,
                                         bool *found_out);

/**
 * Bytes of memory the tree uses (nodes, tiles and the root table).
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_bool_mem_usage(const oxvdb_grid_bool *grid, uint64_t *bytes_out);

/**
 * The background: the value of every voxel not stored in a node or tile.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_bool_background(const oxvdb_grid_bool *grid, bool *background_out);

/**
 * Changes the background; inactive values equal to the old background (or its
 * negative) become the new one (or its negative), as in OpenVDB. Frees no
 * nodes: accessors keep their caches.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_bool_set_background(oxvdb_grid_bool *grid, bool background);

/**
 * The world-space size of a voxel along each index axis.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_bool_voxel_size(const oxvdb_grid_bool *grid, oxvdb_vec3d *voxel_size_out);

/**
 * The world position of the index-space origin.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_bool_translation(const oxvdb_grid_bool *grid, oxvdb_vec3d *translation_out);

/**
 * The index-to-world map as a 3x4 matrix.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_bool_affine(const oxvdb_grid_bool *grid, oxvdb_mat34 *affine_out);

/**
 * Replaces the transform by a general affine map. A map that is not invertible
 * or not finite fails with OXVDB_STATUS_SINGULAR_TRANSFORM (grid unchanged).
 *
 * Ownership: borrows `grid` and `affine` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_bool_set_affine(oxvdb_grid_bool *grid, const oxvdb_mat34 *affine);

/**
 * Replaces the transform by a per-axis voxel size followed by a translation of
 * the index-space origin. A zero or non-finite size fails with
 * OXVDB_STATUS_SINGULAR_TRANSFORM (grid unchanged).
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_bool_set_scale_translation(oxvdb_grid_bool *grid,
                                                   oxvdb_vec3d voxel_size,
                                                   oxvdb_vec3d translation);

/**
 * Maps a (fractional) index-space point to world space.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_bool_index_to_world(const oxvdb_grid_bool *grid,
                                            oxvdb_vec3d index,
                                            oxvdb_vec3d *world_out);

/**
 * Maps a world-space point to fractional index space (voxel centres are at
 * integer coordinates).
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_bool_world_to_index(const oxvdb_grid_bool *grid,
                                            oxvdb_vec3d world,
                                            oxvdb_vec3d *index_out);

/**
 * Copies the grid's name (UTF-8, "" by default) into `buf` (see "Strings out"
 * in the conventions: `*len_out` is its length in bytes; `capacity` 0 with a
 * NULL `buf` asks for the length only).
 *
 * Ownership: borrows everything for the call; `buf` stays the caller's.
 * Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_bool_name(const oxvdb_grid_bool *grid,
                                  char *buf,
                                  size_t capacity,
                                  size_t *len_out);

/**
 * Renames the grid; `name` must be UTF-8 (else OXVDB_STATUS_INVALID_ARGUMENT).
 *
 * Ownership: copies `name`; the caller keeps it. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_bool_set_name(oxvdb_grid_bool *grid, const char *name);

/**
 * The value at `xyz` (the background where nothing is stored; mask grids: the
 * active state).
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_bool_get(const oxvdb_grid_bool *grid, oxvdb_coord xyz, bool *value_out);

/**
 * Value and active state at `xyz`.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_bool_probe(const oxvdb_grid_bool *grid,
                                   oxvdb_coord xyz,
                                   bool *value_out,
                                   bool *active_out);

/**
 * Whether the voxel at `xyz` is active.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_bool_is_on(const oxvdb_grid_bool *grid, oxvdb_coord xyz, bool *active_out);

/**
 * Sets the value at `xyz` and marks the voxel active (mask grids: only
 * activates). A tile is split into nodes only where the write changes it.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_bool_set(oxvdb_grid_bool *grid, oxvdb_coord xyz, bool value);

/**
 * Sets the value at `xyz`, keeping its active state (mask grids: no effect).
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_bool_set_only(oxvdb_grid_bool *grid, oxvdb_coord xyz, bool value);

/**
 * Marks the voxel at `xyz` inactive, keeping its value.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_bool_set_off(oxvdb_grid_bool *grid, oxvdb_coord xyz);

/**
 * Sets the active state of the voxel at `xyz`, keeping its value.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_bool_set_active(oxvdb_grid_bool *grid, oxvdb_coord xyz, bool active);

/**
 * Sets every voxel of `bbox` to `value` and `active`, as tiles where the box
 * covers whole nodes (OpenVDB's `fill`). Fails with OXVDB_STATUS_BAD_BBOX for
 * min > max and OXVDB_STATUS_BBOX_TOO_LARGE past 2^24 root regions (4096^3
 * voxels each), leaving the grid unchanged. May free nodes.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_bool_fill(oxvdb_grid_bool *grid, oxvdb_bbox bbox, bool value, bool active);

/**
 * Writes a tile at `level` covering `xyz` (0 = one voxel, 1 = 8^3, 2 = 128^3,
 * 3 = a 4096^3 root tile), replacing whatever was there; other levels fail with
 * OXVDB_STATUS_BAD_LEVEL. May free nodes.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_bool_add_tile(oxvdb_grid_bool *grid,
                                      uint32_t level,
                                      oxvdb_coord xyz,
                                      bool value,
                                      bool active);

/**
 * Removes every node and tile; the background stays. Frees nodes.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_bool_clear(oxvdb_grid_bool *grid);

/**
 * Replaces nodes whose values are constant within `tolerance` (with one active
 * state) by tiles of their median value, and drops inactive background root
 * tiles (OpenVDB's `prune`). Frees nodes.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_bool_prune(oxvdb_grid_bool *grid, bool tolerance);

/**
 * Replaces every active tile by leaves of active voxels with the tile's value.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_bool_voxelize_active_tiles(oxvdb_grid_bool *grid);

/**
 * Reads the values at `n` coordinates into `values_out[0..n]` (mask grids: the
 * states), each from the root down as `_get` (OpenVDB's `tree.getValue`): for
 * scattered points a cache only costs; for coherent ones use an accessor's
 * `_get_batch`. `n == 0` allows NULL arrays; the arrays must not overlap.
 *
 * Ownership: borrows the arrays for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_bool_get_batch(const oxvdb_grid_bool *grid,
                                       const oxvdb_coord *coords,
                                       size_t n,
                                       bool *values_out);

/**
 * Sets the values at `n` coordinates (`values[i]` at `coords[i]`, in order) and
 * marks them active, with one accessor cache for the whole batch. `n == 0`
 * allows NULL arrays.
 *
 * Ownership: borrows the arrays for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_bool_set_batch(oxvdb_grid_bool *grid,
                                       const oxvdb_coord *coords,
                                       const bool *values,
                                       size_t n);

/**
 * Makes an empty grid: every voxel reads `background`, inactive; identity
 * transform, empty name, no metadata. (Mask grids ignore `background`.)
 *
 * Ownership: `*grid_out` is a new handle owned by the caller; free it with
 * `_free`. Threads: may run on any thread.
 */
oxvdb_status oxvdb_grid_vec3f_new(oxvdb_vec3f background, oxvdb_grid_vec3f **grid_out);

/**
 * Makes a deep copy of `grid` (tree, transform, name, metadata).
 *
 * Ownership: `*clone_out` is a new handle owned by the caller; free it with
 * `_free`. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_vec3f_clone(const oxvdb_grid_vec3f *grid, oxvdb_grid_vec3f **clone_out);

/**
 * Frees `grid` and everything it owns. NULL is a no-op. Accessors, iterators
 * and cursors of the grid stay allocated: calls on them then fail with
 * OXVDB_STATUS_FREED_HANDLE until they are freed with their own `_free`.
 *
 * Ownership: takes `grid`; the pointer is dead afterwards (a second `_free`
 * fails with OXVDB_STATUS_FREED_HANDLE). Threads: nothing else may use the grid
 * meanwhile or afterwards.
 */
oxvdb_status oxvdb_grid_vec3f_free(oxvdb_grid_vec3f *grid);

/**
 * Number of active voxels, each active tile counted by its extent.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_vec3f_active_voxel_count(const oxvdb_grid_vec3f *grid, uint64_t *count_out);

/**
 * Number of leaf nodes (8x8x8 voxel blocks).
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_vec3f_leaf_count(const oxvdb_grid_vec3f *grid, uint64_t *count_out);

/**
 * Number of nodes at `level`: 0 leaves, 1 lower internal nodes (16^3 leaves
 * each), 2 upper internal nodes (32^3 lower nodes each), 3 the root (always 1).
 * Other levels fail with OXVDB_STATUS_BAD_LEVEL.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_vec3f_node_count(const oxvdb_grid_vec3f *grid,
                                         uint32_t level,
                                         uint64_t *count_out);

/**
 * The smallest box holding every active voxel and active tile.
 * `*found_out` tells whether anything is active; `*bbox_out` is written only then.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_vec3f_active_bbox(const oxvdb_grid_vec3f *grid,
                                          oxvdb_bbox *bbox_out,
                                          bool *found_out);

/**
 * Bytes of memory the tree uses (nodes, tiles and the root table).
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_vec3f_mem_usage(const oxvdb_grid_vec3f *grid, uint64_t *bytes_out);

/**
 * The background: the value of every voxel not stored in a node or tile.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_vec3f_background(const oxvdb_grid_vec3f *grid, oxvdb_vec3f *background_out);

/**
 * Changes the background; inactive values equal to the old background (or its
 * negative) become the new one (or its negative), as in OpenVDB. Frees no
 * nodes: accessors keep their caches.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_vec3f_set_background(oxvdb_grid_vec3f *grid, oxvdb_vec3f background);

/**
 * The world-space size of a voxel along each index axis.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_vec3f_voxel_size(const oxvdb_grid_vec3f *grid, oxvdb_vec3d *voxel_size_out);

/**
 * The world position of the index-space origin.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_vec3f_translation(const oxvdb_grid_vec3f *grid,
                                          oxvdb_vec3d *translation_out);

/**
 * The index-to-world map as a 3x4 matrix.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_vec3f_affine(const oxvdb_grid_vec3f *grid, oxvdb_mat34 *affine_out);

/**
 * Replaces the transform by a general affine map. A map that is not invertible
 * or not finite fails with OXVDB_STATUS_SINGULAR_TRANSFORM (grid unchanged).
 *
 * Ownership: borrows `grid` and `affine` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_vec3f_set_affine(oxvdb_grid_vec3f *grid, const oxvdb_mat34 *affine);

/**
 * Replaces the transform by a per-axis voxel size followed by a translation of
 * the index-space origin. A zero or non-finite size fails with
 * OXVDB_STATUS_SINGULAR_TRANSFORM (grid unchanged).
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_vec3f_set_scale_translation(oxvdb_grid_vec3f *grid,
                                                    oxvdb_vec3d voxel_size,
                                                    oxvdb_vec3d translation);

/**
 * Maps a (fractional) index-space point to world space.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_vec3f_index_to_world(const oxvdb_grid_vec3f *grid,
                                             oxvdb_vec3d index,
                                             oxvdb_vec3d *world_out);

/**
 * Maps a world-space point to fractional index space (voxel centres are at
 * integer coordinates).
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_vec3f_world_to_index(const oxvdb_grid_vec3f *grid,
                                             oxvdb_vec3d world,
                                             oxvdb_vec3d *index_out);

/**
 * Copies the grid's name (UTF-8, "" by default) into `buf` (see "Strings out"
 * in the conventions: `*len_out` is its length in bytes; `capacity` 0 with a
 * NULL `buf` asks for the length only).
 *
 * Ownership: borrows everything for the call; `buf` stays the caller's.
 * Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_vec3f_name(const oxvdb_grid_vec3f *grid,
                                   char *buf,
                                   size_t capacity,
                                   size_t *len_out);

/**
 * Renames the grid; `name` must be UTF-8 (else OXVDB_STATUS_INVALID_ARGUMENT).
 *
 * Ownership: copies `name`; the caller keeps it. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_vec3f_set_name(oxvdb_grid_vec3f *grid, const char *name);

/**
 * The value at `xyz` (the background where nothing is stored; mask grids: the
 * active state).
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_vec3f_get(const oxvdb_grid_vec3f *grid,
                                  oxvdb_coord xyz,
                                  oxvdb_vec3f *value_out);

/**
 * Value and active state at `xyz`.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_vec3f_probe(const oxvdb_grid_vec3f *grid,
                                    oxvdb_coord xyz,
                                    oxvdb_vec3f *value_out,
                                    bool *active_out);

/**
 * Whether the voxel at `xyz` is active.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_vec3f_is_on(const oxvdb_grid_vec3f *grid,
                                    oxvdb_coord xyz,
                                    bool *active_out);

/**
 * Sets the value at `xyz` and marks the voxel active (mask grids: only
 * activates). A tile is split into nodes only where the write changes it.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_vec3f_set(oxvdb_grid_vec3f *grid, oxvdb_coord xyz, oxvdb_vec3f value);

/**
 * Sets the value at `xyz`, keeping its active state (mask grids: no effect).
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_vec3f_set_only(oxvdb_grid_vec3f *grid, oxvdb_coord xyz, oxvdb_vec3f value);

/**
 * Marks the voxel at `xyz` inactive, keeping its value.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_vec3f_set_off(oxvdb_grid_vec3f *grid, oxvdb_coord xyz);

/**
 * Sets the active state of the voxel at `xyz`, keeping its value.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_vec3f_set_active(oxvdb_grid_vec3f *grid, oxvdb_coord xyz, bool active);

/**
 * Sets every voxel of `bbox` to `value` and `active`, as tiles where the box
 * covers whole nodes (OpenVDB's `fill`). Fails with OXVDB_STATUS_BAD_BBOX for
 * min > max and OXVDB_STATUS_BBOX_TOO_LARGE past 2^24 root regions (4096^3
 * voxels each), leaving the grid unchanged. May free nodes.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_vec3f_fill(oxvdb_grid_vec3f *grid,
                                   oxvdb_bbox bbox,
                                   oxvdb_vec3f value,
                                   bool active);

/**
 * Writes a tile at `level` covering `xyz` (0 = one voxel, 1 = 8^3, 2 = 128^3,
 * 3 = a 4096^3 root tile), replacing whatever was there; other levels fail with
 * OXVDB_STATUS_BAD_LEVEL. May free nodes.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_vec3f_add_tile(oxvdb_grid_vec3f *grid,
                                       uint32_t level,
                                       oxvdb_coord xyz,
                                       oxvdb_vec3f value,
                                       bool active);

/**
 * Removes every node and tile; the background stays. Frees nodes.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_vec3f_clear(oxvdb_grid_vec3f *grid);

/**
 * Replaces nodes whose values are constant within `tolerance` (with one active
 * state) by tiles of their median value, and drops inactive background root
 * tiles (OpenVDB's `prune`). Frees nodes.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_vec3f_prune(oxvdb_grid_vec3f *grid, oxvdb_vec3f tolerance);

/**
 * Replaces every active tile by leaves of active voxels with the tile's value.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_vec3f_voxelize_active_tiles(oxvdb_grid_vec3f *grid);

/**
 * Reads the values at `n` coordinates into `values_out[0..n]` (mask grids: the
 * states), each from the root down as `_get` (OpenVDB's `tree.getValue`): for
 * scattered points a cache only costs; for coherent ones use an accessor's
 * `_get_batch`. `n == 0` allows NULL arrays; the arrays must not overlap.
 *
 * Ownership: borrows the arrays for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_vec3f_get_batch(const oxvdb_grid_vec3f *grid,
                                        const oxvdb_coord *coords,
                                        size_t n,
                                        oxvdb_vec3f *values_out);

/**
 * Sets the values at `n` coordinates (`values[i]` at `coords[i]`, in order) and
 * marks them active, with one accessor cache for the whole batch. `n == 0`
 * allows NULL arrays.
 *
 * Ownership: borrows the arrays for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_vec3f_set_batch(oxvdb_grid_vec3f *grid,
                                        const oxvdb_coord *coords,
                                        const oxvdb_vec3f *values,
                                        size_t n);

/**
 * Makes an empty grid: every voxel reads `background`, inactive; identity
 * transform, empty name, no metadata. (Mask grids ignore `background`.)
 *
 * Ownership: `*grid_out` is a new handle owned by the caller; free it with
 * `_free`. Threads: may run on any thread.
 */
oxvdb_status oxvdb_grid_mask_new(bool background, oxvdb_grid_mask **grid_out);

/**
 * Makes a deep copy of `grid` (tree, transform, name, metadata).
 *
 * Ownership: `*clone_out` is a new handle owned by the caller; free it with
 * `_free`. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_mask_clone(const oxvdb_grid_mask *grid, oxvdb_grid_mask **clone_out);

/**
 * Frees `grid` and everything it owns. NULL is a no-op. Accessors, iterators
 * and cursors of the grid stay allocated: calls on them then fail with
 * OXVDB_STATUS_FREED_HANDLE until they are freed with their own `_free`.
 *
 * Ownership: takes `grid`; the pointer is dead afterwards (a second `_free`
 * fails with OXVDB_STATUS_FREED_HANDLE). Threads: nothing else may use the grid
 * meanwhile or afterwards.
 */
oxvdb_status oxvdb_grid_mask_free(oxvdb_grid_mask *grid);

/**
 * Number of active voxels, each active tile counted by its extent.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_mask_active_voxel_count(const oxvdb_grid_mask *grid, uint64_t *count_out);

/**
 * Number of leaf nodes (8x8x8 voxel blocks).
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_mask_leaf_count(const oxvdb_grid_mask *grid, uint64_t *count_out);

/**
 * Number of nodes at `level`: 0 leaves, 1 lower internal nodes (16^3 leaves
 * each), 2 upper internal nodes (32^3 lower nodes each), 3 the root (always 1).
 * Other levels fail with OXVDB_STATUS_BAD_LEVEL.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_mask_node_count(const oxvdb_grid_mask *grid,
                                        uint32_t level,
                                        uint64_t *count_out);

/**
 * The smallest box holding every active voxel and active tile.
 * `*found_out` tells whether anything is active; `*bbox_out` is written only then.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_mask_active_bbox(const oxvdb_grid_mask *grid,
                                         oxvdb_bbox *bbox_out,
                                         bool *found_out);

/**
 * Bytes of memory the tree uses (nodes, tiles and the root table).
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_mask_mem_usage(const oxvdb_grid_mask *grid, uint64_t *bytes_out);

/**
 * The background: the value of every voxel not stored in a node or tile.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_mask_background(const oxvdb_grid_mask *grid, bool *background_out);

/**
 * Changes the background; inactive values equal to the old background (or its
 * negative) become the new one (or its negative), as in OpenVDB. Frees no
 * nodes: accessors keep their caches.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_mask_set_background(oxvdb_grid_mask *grid, bool background);

/**
 * The world-space size of a voxel along each index axis.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_mask_voxel_size(const oxvdb_grid_mask *grid, oxvdb_vec3d *voxel_size_out);

/**
 * The world position of the index-space origin.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_mask_translation(const oxvdb_grid_mask *grid, oxvdb_vec3d *translation_out);

/**
 * The index-to-world map as a 3x4 matrix.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_mask_affine(const oxvdb_grid_mask *grid, oxvdb_mat34 *affine_out);

/**
 * Replaces the transform by a general affine map. A map that is not invertible
 * or not finite fails with OXVDB_STATUS_SINGULAR_TRANSFORM (grid unchanged).
 *
 * Ownership: borrows `grid` and `affine` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_mask_set_affine(oxvdb_grid_mask *grid, const oxvdb_mat34 *affine);

/**
 * Replaces the transform by a per-axis voxel size followed by a translation of
 * the index-space origin. A zero or non-finite size fails with
 * OXVDB_STATUS_SINGULAR_TRANSFORM (grid unchanged).
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_mask_set_scale_translation(oxvdb_grid_mask *grid,
                                                   oxvdb_vec3d voxel_size,
                                                   oxvdb_vec3d translation);

/**
 * Maps a (fractional) index-space point to world space.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_mask_index_to_world(const oxvdb_grid_mask *grid,
                                            oxvdb_vec3d index,
                                            oxvdb_vec3d *world_out);

/**
 * Maps a world-space point to fractional index space (voxel centres are at
 * integer coordinates).
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_mask_world_to_index(const oxvdb_grid_mask *grid,
                                            oxvdb_vec3d world,
                                            oxvdb_vec3d *index_out);

/**
 * Copies the grid's name (UTF-8, "" by default) into `buf` (see "Strings out"
 * in the conventions: `*len_out` is its length in bytes; `capacity` 0 with a
 * NULL `buf` asks for the length only).
 *
 * Ownership: borrows everything for the call; `buf` stays the caller's.
 * Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_mask_name(const oxvdb_grid_mask *grid,
                                  char *buf,
                                  size_t capacity,
                                  size_t *len_out);

/**
 * Renames the grid; `name` must be UTF-8 (else OXVDB_STATUS_INVALID_ARGUMENT).
 *
 * Ownership: copies `name`; the caller keeps it. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_mask_set_name(oxvdb_grid_mask *grid, const char *name);

/**
 * The value at `xyz` (the background where nothing is stored; mask grids: the
 * active state).
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_mask_get(const oxvdb_grid_mask *grid, oxvdb_coord xyz, bool *value_out);

/**
 * Value and active state at `xyz`.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_mask_probe(const oxvdb_grid_mask *grid,
                                   oxvdb_coord xyz,
                                   bool *value_out,
                                   bool *active_out);

/**
 * Whether the voxel at `xyz` is active.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_mask_is_on(const oxvdb_grid_mask *grid, oxvdb_coord xyz, bool *active_out);

/**
 * Sets the value at `xyz` and marks the voxel active (mask grids: only
 * activates). A tile is split into nodes only where the write changes it.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_mask_set(oxvdb_grid_mask *grid, oxvdb_coord xyz, bool value);

/**
 * Sets the value at `xyz`, keeping its active state (mask grids: no effect).
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_mask_set_only(oxvdb_grid_mask *grid, oxvdb_coord xyz, bool value);

/**
 * Marks the voxel at `xyz` inactive, keeping its value.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_mask_set_off(oxvdb_grid_mask *grid, oxvdb_coord xyz);

/**
 * Sets the active state of the voxel at `xyz`, keeping its value.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_mask_set_active(oxvdb_grid_mask *grid, oxvdb_coord xyz, bool active);

/**
 * Sets every voxel of `bbox` to `value` and `active`, as tiles where the box
 * covers whole nodes (OpenVDB's `fill`). Fails with OXVDB_STATUS_BAD_BBOX for
 * min > max and OXVDB_STATUS_BBOX_TOO_LARGE past 2^24 root regions (4096^3
 * voxels each), leaving the grid unchanged. May free nodes.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_mask_fill(oxvdb_grid_mask *grid, oxvdb_bbox bbox, bool value, bool active);

/**
 * Writes a tile at `level` covering `xyz` (0 = one voxel, 1 = 8^3, 2 = 128^3,
 * 3 = a 4096^3 root tile), replacing whatever was there; other levels fail with
 * OXVDB_STATUS_BAD_LEVEL. May free nodes.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_mask_add_tile(oxvdb_grid_mask *grid,
                                      uint32_t level,
                                      oxvdb_coord xyz,
                                      bool value,
                                      bool active);

/**
 * Removes every node and tile; the background stays. Frees nodes.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_mask_clear(oxvdb_grid_mask *grid);

/**
 * Replaces nodes whose values are constant within `tolerance` (with one active
 * state) by tiles of their median value, and drops inactive background root
 * tiles (OpenVDB's `prune`). Frees nodes.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_mask_prune(oxvdb_grid_mask *grid, bool tolerance);

/**
 * Replaces every active tile by leaves of active voxels with the tile's value.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_mask_voxelize_active_tiles(oxvdb_grid_mask *grid);

/**
 * Reads the values at `n` coordinates into `values_out[0..n]` (mask grids: the
 * states), each from the root down as `_get` (OpenVDB's `tree.getValue`): for
 * scattered points a cache only costs; for coherent ones use an accessor's
 * `_get_batch`. `n == 0` allows NULL arrays; the arrays must not overlap.
 *
 * Ownership: borrows the arrays for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_mask_get_batch(const oxvdb_grid_mask *grid,
                                       const oxvdb_coord *coords,
                                       size_t n,
                                       bool *values_out);

/**
 * Sets the values at `n` coordinates (`values[i]` at `coords[i]`, in order) and
 * marks them active, with one accessor cache for the whole batch. `n == 0`
 * allows NULL arrays.
 *
 * Ownership: borrows the arrays for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_mask_set_batch(oxvdb_grid_mask *grid,
                                       const oxvdb_coord *coords,
                                       const bool *values,
                                       size_t n);

/**
 * Makes an iterator over the values of `grid` that `filter` (an
 * `oxvdb_value_filter`) selects; OXVDB_VALUE_FILTER_ON gives the active voxels
 * and tiles.
 *
 * Ownership: `*iter_out` is a new handle owned by the caller; free it with
 * `oxvdb_value_iter_*_free`. Threads: reads `grid`.
 */
oxvdb_status oxvdb_value_iter_f32_new(const oxvdb_grid_f32 *grid,
                                      uint32_t filter,
                                      oxvdb_value_iter_f32 **iter_out);

/**
 * Frees the iterator (not its grid). NULL is a no-op.
 *
 * Ownership: takes `iter`; the pointer is dead afterwards. Threads: the
 * iterator's thread.
 */
oxvdb_status oxvdb_value_iter_f32_free(oxvdb_value_iter_f32 *iter);

/**
 * The next value: `*found_out` is false at the end (then `*item_out` is left as
 * it is).
 *
 * Ownership: borrows `iter` for the call. Threads: the iterator's thread; reads
 * the grid.
 */
oxvdb_status oxvdb_value_iter_f32_next(oxvdb_value_iter_f32 *iter,
                                       oxvdb_value_item_f32 *item_out,
                                       bool *found_out);

/**
 * Exports up to `capacity` next values into caller arrays: coordinates into
 * `coords_out`, values into `values_out` and, unless `dims_out` is NULL, extents
 * into `dims_out` (1 for voxels; tiles have larger ones: call
 * `_voxelize_active_tiles` first to get voxels only). `*count_out` tells how many
 * were written; fewer than `capacity` means the end was reached.
 * `_next_chunk_full` also gives levels and active states.
 *
 * Ownership: borrows the arrays for the call. Threads: the iterator's thread;
 * reads the grid.
 */
oxvdb_status oxvdb_value_iter_f32_next_chunk(oxvdb_value_iter_f32 *iter,
                                             size_t capacity,
                                             oxvdb_coord *coords_out,
                                             float *values_out,
                                             uint32_t *dims_out,
                                             size_t *count_out);

/**
 * `_next_chunk` with every field of `oxvdb_value_item_*`: as there, plus, unless
 * NULL, node levels into `levels_out` (0 for voxels, as `item.level`) and active
 * states into `active_out`. Mixing `_next`, `_next_chunk` and
 * `_next_chunk_full` on one iterator continues where the last call stopped.
 *
 * Ownership: borrows the arrays for the call. Threads: the iterator's thread;
 * reads the grid.
 */
oxvdb_status oxvdb_value_iter_f32_next_chunk_full(oxvdb_value_iter_f32 *iter,
                                                  size_t capacity,
                                                  oxvdb_coord *coords_out,
                                                  float *values_out,
                                                  uint32_t *dims_out,
                                                  uint32_t *levels_out,
                                                  bool *active_out,
                                                  size_t *count_out);

/**
 * Makes an iterator over the values of `grid` that `filter` (an
 * `oxvdb_value_filter`) selects; OXVDB_VALUE_FILTER_ON gives the active voxels
 * and tiles.
 *
 * Ownership: `*iter_out` is a new handle owned by the caller; free it with
 * `oxvdb_value_iter_*_free`. Threads: reads `grid`.
 */
oxvdb_status oxvdb_value_iter_f64_new(const oxvdb_grid_f64 *grid,
                                      uint32_t filter,
                                      oxvdb_value_iter_f64 **iter_out);

/**
 * Frees the iterator (not its grid). NULL is a no-op.
 *
 * Ownership: takes `iter`; the pointer is dead afterwards. Threads: the
 * iterator's thread.
 */
oxvdb_status oxvdb_value_iter_f64_free(oxvdb_value_iter_f64 *iter);

/**
 * The next value: `*found_out` is false at the end (then `*item_out` is left as
 * it is).
 *
 * Ownership: borrows `iter` for the call. Threads: the iterator's thread; reads
 * the grid.
 */
oxvdb_status oxvdb_value_iter_f64_next(oxvdb_value_iter_f64 *iter,
                                       oxvdb_value_item_f64 *item_out,
                                       bool *found_out);

/**
 * Exports up to `capacity` next values into caller arrays: coordinates into
 * `coords_out`, values into `values_out` and, unless `dims_out` is NULL, extents
 * into `dims_out` (1 for voxels; tiles have larger ones: call
 * `_voxelize_active_tiles` first to get voxels only). `*count_out` tells how many
 * were written; fewer than `capacity` means the end was reached.
 * `_next_chunk_full` also gives levels and active states.
 *
 * Ownership: borrows the arrays for the call. Threads: the iterator's thread;
 * reads the grid.
 */
oxvdb_status oxvdb_value_iter_f64_next_chunk(oxvdb_value_iter_f64 *iter,
                                             size_t capacity,
                                             oxvdb_coord *coords_out,
                                             double *values_out,
                                             uint32_t *dims_out,
                                             size_t *count_out);

/**
 * `_next_chunk` with every field of `oxvdb_value_item_*`: as there, plus, unless
 * NULL, node levels into `levels_out` (0 for voxels, as `item.level`) and active
 * states into `active_out`. Mixing `_next`, `_next_chunk` and
 * `_next_chunk_full` on one iterator continues where the last call stopped.
 *
 * Ownership: borrows the arrays for the call. Threads: the iterator's thread;
 * reads the grid.
 */
oxvdb_status oxvdb_value_iter_f64_next_chunk_full(oxvdb_value_iter_f64 *iter,
                                                  size_t capacity,
                                                  oxvdb_coord *coords_out,
                                                  double *values_out,
                                                  uint32_t *dims_out,
                                                  uint32_t *levels_out,
                                                  bool *active_out,
                                                  size_t *count_out);

/**
 * Makes an iterator over the values of `grid` that `filter` (an
 * `oxvdb_value_filter`) selects; OXVDB_VALUE_FILTER_ON gives the active voxels
 * and tiles.
 *
 * Ownership: `*iter_out` is a new handle owned by the caller; free it with
 * `oxvdb_value_iter_*_free`. Threads: reads `grid`.
 */
oxvdb_status oxvdb_value_iter_i32_new(const oxvdb_grid_i32 *grid,
                                      uint32_t filter,
                                      oxvdb_value_iter_i32 **iter_out);

/**
 * Frees the iterator (not its grid). NULL is a no-op.
 *
 * Ownership: takes `iter`; the pointer is dead afterwards. Threads: the
 * iterator's thread.
 */
oxvdb_status oxvdb_value_iter_i32_free(oxvdb_value_iter_i32 *iter);

/**
 * The next value: `*found_out` is false at the end (then `*item_out` is left as
 * it is).
 *
 * Ownership: borrows `iter` for the call. Threads: the iterator's thread; reads
 * the grid.
 */
oxvdb_status oxvdb_value_iter_i32_next(oxvdb_value_iter_i32 *iter,
                                       oxvdb_value_item_i32 *item_out,
                                       bool *found_out);

/**
 * Exports up to `capacity` next values into caller arrays: coordinates into
 * `coords_out`, values into `values_out` and, unless `dims_out` is NULL, extents
 * into `dims_out` (1 for voxels; tiles have larger ones: call
 * `_voxelize_active_tiles` first to get voxels only). `*count_out` tells how many
 * were written; fewer than `capacity` means the end was reached.
 * `_next_chunk_full` also gives levels and active states.
 *
 * Ownership: borrows the arrays for the call. Threads: the iterator's thread;
 * reads the grid.
 */
oxvdb_status oxvdb_value_iter_i32_next_chunk(oxvdb_value_iter_i32 *iter,
                                             size_t capacity,
                                             oxvdb_coord *coords_out,
                                             int32_t *values_out,
                                             uint32_t *dims_out,
                                             size_t *count_out);

/**
 * `_next_chunk` with every field of `oxvdb_value_item_*`: as there, plus, unless
 * NULL, node levels into `levels_out` (0 for voxels, as `item.level`) and active
 * states into `active_out`. Mixing `_next`, `_next_chunk` and
 * `_next_chunk_full` on one iterator continues where the last call stopped.
 *
 * Ownership: borrows the arrays for the call. Threads: the iterator's thread;
 * reads the grid.
 */
oxvdb_status oxvdb_value_iter_i32_next_chunk_full(oxvdb_value_iter_i32 *iter,
                                                  size_t capacity,
                                                  oxvdb_coord *coords_out,
                                                  int32_t *values_out,
                                                  uint32_t *dims_out,
                                                  uint32_t *levels_out,
                                                  bool *active_out,
                                                  size_t *count_out);

/**
 * Makes an iterator over the values of `grid` that `filter` (an
 * `oxvdb_value_filter`) selects; OXVDB_VALUE_FILTER_ON gives the active voxels
 * and tiles.
 *
 * Ownership: `*iter_out` is a new handle owned by the caller; free it with
 * `oxvdb_value_iter_*_free`. Threads: reads `grid`.
 */
oxvdb_status oxvdb_value_iter_i64_new(const oxvdb_grid_i64 *grid,
                                      uint32_t filter,
                                      oxvdb_value_iter_i64 **iter_out);

/**
 * Frees the iterator (not its grid). NULL is a no-op.
 *
 * Ownership: takes `iter`; the pointer is dead afterwards. Threads: the
 * iterator's thread.
 */
oxvdb_status oxvdb_value_iter_i64_free(oxvdb_value_iter_i64 *iter);

/**
 * The next value: `*found_out` is false at the end (then `*item_out` is left as
 * it is).
 *
 * Ownership: borrows `iter` for the call. Threads: the iterator's thread; reads
 * the grid.
 */
oxvdb_status oxvdb_value_iter_i64_next(oxvdb_value_iter_i64 *iter,
                                       oxvdb_value_item_i64 *item_out,
                                       bool *found_out);

/**
 * Exports up to `capacity` next values into caller arrays: coordinates into
 * `coords_out`, values into `values_out` and, unless `dims_out` is NULL, extents
 * into `dims_out` (1 for voxels; tiles have larger ones: call
 * `_voxelize_active_tiles` first to get voxels only). `*count_out` tells how many
 * were written; fewer than `capacity` means the end was reached.
 * `_next_chunk_full` also gives levels and active states.
 *
 * Ownership: borrows the arrays for the call. Threads: the iterator's thread;
 * reads the grid.
 */
oxvdb_status oxvdb_value_iter_i64_next_chunk(oxvdb_value_iter_i64 *iter,
                                             size_t capacity,
                                             oxvdb_coord *coords_out,
                                             int64_t *values_out,
                                             uint32_t *dims_out,
                                             size_t *count_out);

/**
 * `_next_chunk` with every field of `oxvdb_value_item_*`: as there, plus, unless
 * NULL, node levels into `levels_out` (0 for voxels, as `item.level`) and active
 * states into `active_out`. Mixing `_next`, `_next_chunk` and
 * `_next_chunk_full` on one iterator continues where the last call stopped.
 *
 * Ownership: borrows the arrays for the call. Threads: the iterator's thread;
 * reads the grid.
 */
oxvdb_status oxvdb_value_iter_i64_next_chunk_full(oxvdb_value_iter_i64 *iter,
                                                  size_t capacity,
                                                  oxvdb_coord *coords_out,
                                                  int64_t *values_out,
                                                  uint32_t *dims_out,
                                                  uint32_t *levels_out,
                                                  bool *active_out,
                                                  size_t *count_out);

/**
 * Makes an iterator over the values of `grid` that `filter` (an
 * `oxvdb_value_filter`) selects; OXVDB_VALUE_FILTER_ON gives the active voxels
 * and tiles.
 *
 * Ownership: `*iter_out` is a new handle owned by the caller; free it with
 * `oxvdb_value_iter_*_free`. Threads: reads `grid`.
 */
oxvdb_status oxvdb_value_iter_bool_new(const oxvdb_grid_bool *grid,
                                       uint32_t filter,
                                       oxvdb_value_iter_bool **iter_out);

/**
 * Frees the iterator (not its grid). NULL is a no-op.
 *
 * Ownership: takes `iter`; the pointer is dead afterwards. Threads: the
 * iterator's thread.
 */
oxvdb_status oxvdb_value_iter_bool_free(oxvdb_value_iter_bool *iter);

/**
 * The next value: `*found_out` is false at the end (then `*item_out` is left as
 * it is).
 *
 * Ownership: borrows `iter` for the call. Threads: the iterator's thread; reads
 * the grid.
 */
oxvdb_status oxvdb_value_iter_bool_next(oxvdb_value_iter_bool *iter,
                                        oxvdb_value_item_bool *item_out,
                                        bool *found_out);

/**
 * Exports up to `capacity` next values into caller arrays: coordinates into
 * `coords_out`, values into `values_out` and, unless `dims_out` is NULL, extents
 * into `dims_out` (1 for voxels; tiles have larger ones: call
 * `_voxelize_active_tiles` first to get voxels only). `*count_out` tells how many
 * were written; fewer than `capacity` means the end was reached.
 * `_next_chunk_full` also gives levels and active states.
 *
 * Ownership: borrows the arrays for the call. Threads: the iterator's thread;
 * reads the grid.
 */
oxvdb_status oxvdb_value_iter_bool_next_chunk(oxvdb_value_iter_bool *iter,
                                              size_t capacity,
                                              oxvdb_coord *coords_out,
                                              bool *values_out,
                                              uint32_t *dims_out,
                                              size_t *count_out);

/**
 * `_next_chunk` with every field of `oxvdb_value_item_*`: as there, plus, unless
 * NULL, node levels into `levels_out` (0 for voxels, as `item.level`) and active
 * states into `active_out`. Mixing `_next`, `_next_chunk` and
 * `_next_chunk_full` on one iterator continues where the last call stopped.
 *
 * Ownership: borrows the arrays for the call. Threads: the iterator's thread;
 * reads the grid.
 */
oxvdb_status oxvdb_value_iter_bool_next_chunk_full(oxvdb_value_iter_bool *iter,
                                                   size_t capacity,
                                                   oxvdb_coord *coords_out,
                                                   bool *values_out,
                                                   uint32_t *dims_out,
                                                   uint32_t *levels_out,
                                                   bool *active_out,
                                                   size_t *count_out);

/**
 * Makes an iterator over the values of `grid` that `filter` (an
 * `oxvdb_value_filter`) selects; OXVDB_VALUE_FILTER_ON gives the active voxels
 * and tiles.
 *
 * Ownership: `*iter_out` is a new handle owned by the caller; free it with
 * `oxvdb_value_iter_*_free`. Threads: reads `grid`.
 */
oxvdb_status oxvdb_value_iter_vec3f_new(const oxvdb_grid_vec3f *grid,
                                        uint32_t filter,
                                        oxvdb_value_iter_vec3f **iter_out);

/**
 * Frees the iterator (not its grid). NULL is a no-op.
 *
 * Ownership: takes `iter`; the pointer is dead afterwards. Threads: the
 * iterator's thread.
 */
oxvdb_status oxvdb_value_iter_vec3f_free(oxvdb_value_iter_vec3f *iter);

/**
 * The next value: `*found_out` is false at the end (then `*item_out` is left as
 * it is).
 *
 * Ownership: borrows `iter` for the call. Threads: the iterator's thread; reads
 * the grid.
 */
oxvdb_status oxvdb_value_iter_vec3f_next(oxvdb_value_iter_vec3f *iter,
                                         oxvdb_value_item_vec3f *item_out,
                                         bool *found_out);

/**
 * Exports up to `capacity` next values into caller arrays: coordinates into
 * `coords_out`, values into `values_out` and, unless `dims_out` is NULL, extents
 * into `dims_out` (1 for voxels; tiles have larger ones: call
 * `_voxelize_active_tiles` first to get voxels only). `*count_out` tells how many
 * were written; fewer than `capacity` means the end was reached.
 * `_next_chunk_full` also gives levels and active states.
 *
 * Ownership: borrows the arrays for the call. Threads: the iterator's thread;
 * reads the grid.
 */
oxvdb_status oxvdb_value_iter_vec3f_next_chunk(oxvdb_value_iter_vec3f *iter,
                                               size_t capacity,
                                               oxvdb_coord *coords_out,
                                               oxvdb_vec3f *values_out,
                                               uint32_t *dims_out,
                                               size_t *count_out);

/**
 * `_next_chunk` with every field of `oxvdb_value_item_*`: as there, plus, unless
 * NULL, node levels into `levels_out` (0 for voxels, as `item.level`) and active
 * states into `active_out`. Mixing `_next`, `_next_chunk` and
 * `_next_chunk_full` on one iterator continues where the last call stopped.
 *
 * Ownership: borrows the arrays for the call. Threads: the iterator's thread;
 * reads the grid.
 */
oxvdb_status oxvdb_value_iter_vec3f_next_chunk_full(oxvdb_value_iter_vec3f *iter,
                                                    size_t capacity,
                                                    oxvdb_coord *coords_out,
                                                    oxvdb_vec3f *values_out,
                                                    uint32_t *dims_out,
                                                    uint32_t *levels_out,
                                                    bool *active_out,
                                                    size_t *count_out);

/**
 * Makes an iterator over the values of `grid` that `filter` (an
 * `oxvdb_value_filter`) selects; OXVDB_VALUE_FILTER_ON gives the active voxels
 * and tiles.
 *
 * Ownership: `*iter_out` is a new handle owned by the caller; free it with
 * `oxvdb_value_iter_*_free`. Threads: reads `grid`.
 */
oxvdb_status oxvdb_value_iter_mask_new(const oxvdb_grid_mask *grid,
                                       uint32_t filter,
                                       oxvdb_value_iter_mask **iter_out);

/**
 * Frees the iterator (not its grid). NULL is a no-op.
 *
 * Ownership: takes `iter`; the pointer is dead afterwards. Threads: the
 * iterator's thread.
 */
oxvdb_status oxvdb_value_iter_mask_free(oxvdb_value_iter_mask *iter);

/**
 * The next value: `*found_out` is false at the end (then `*item_out` is left as
 * it is).
 *
 * Ownership: borrows `iter` for the call. Threads: the iterator's thread; reads
 * the grid.
 */
oxvdb_status oxvdb_value_iter_mask_next(oxvdb_value_iter_mask *iter,
                                        oxvdb_value_item_mask *item_out,
                                        bool *found_out);

/**
 * Exports up to `capacity` next values into caller arrays: coordinates into
 * `coords_out`, values into `values_out` and, unless `dims_out` is NULL, extents
 * into `dims_out` (1 for voxels; tiles have larger ones: call
 * `_voxelize_active_tiles` first to get voxels only). `*count_out` tells how many
 * were written; fewer than `capacity` means the end was reached.
 * `_next_chunk_full` also gives levels and active states.
 *
 * Ownership: borrows the arrays for the call. Threads: the iterator's thread;
 * reads the grid.
 */
oxvdb_status oxvdb_value_iter_mask_next_chunk(oxvdb_value_iter_mask *iter,
                                              size_t capacity,
                                              oxvdb_coord *coords_out,
                                              bool *values_out,
                                              uint32_t *dims_out,
                                              size_t *count_out);

/**
 * `_next_chunk` with every field of `oxvdb_value_item_*`: as there, plus, unless
 * NULL, node levels into `levels_out` (0 for voxels, as `item.level`) and active
 * states into `active_out`. Mixing `_next`, `_next_chunk` and
 * `_next_chunk_full` on one iterator continues where the last call stopped.
 *
 * Ownership: borrows the arrays for the call. Threads: the iterator's thread;
 * reads the grid.
 */
oxvdb_status oxvdb_value_iter_mask_next_chunk_full(oxvdb_value_iter_mask *iter,
                                                   size_t capacity,
                                                   oxvdb_coord *coords_out,
                                                   bool *values_out,
                                                   uint32_t *dims_out,
                                                   uint32_t *levels_out,
                                                   bool *active_out,
                                                   size_t *count_out);

/**
 * Makes a cursor over the leaves `grid` has now (8 bytes of memory per leaf).
 *
 * Ownership: `*cursor_out` is a new handle owned by the caller; free it with
 * `oxvdb_leaf_cursor_*_free`. Threads: reads `grid`.
 */
oxvdb_status oxvdb_leaf_cursor_f32_new(const oxvdb_grid_f32 *grid,
                                       oxvdb_leaf_cursor_f32 **cursor_out);

/**
 * Frees the cursor (not its grid). NULL is a no-op.
 *
 * Ownership: takes `cursor`; the pointer is dead afterwards. Threads: nothing
 * else may use the cursor meanwhile.
 */
oxvdb_status oxvdb_leaf_cursor_f32_free(oxvdb_leaf_cursor_f32 *cursor);

/**
 * Number of leaves the cursor covers.
 *
 * Ownership: borrows `cursor` for the call. Threads: reads the cursor and its
 * grid: may run concurrently with other reads.
 */
oxvdb_status oxvdb_leaf_cursor_f32_count(const oxvdb_leaf_cursor_f32 *cursor, size_t *count_out);

/**
 * The next leaf: `*found_out` is false once every leaf was given (then
 * `*leaf_out` is left as it is).
 *
 * Ownership: the view points into the grid; do not free it. Valid: until the
 * grid is next changed or freed. Threads: the cursor's thread; reads the grid.
 */
oxvdb_status oxvdb_leaf_cursor_f32_next(oxvdb_leaf_cursor_f32 *cursor,
                                        oxvdb_leaf_f32 *leaf_out,
                                        bool *found_out);

/**
 * Leaf number `index` (0 .. count-1, in the tree's order); a larger index
 * fails with OXVDB_STATUS_OUT_OF_RANGE. Does not move the cursor, so threads
 * may share one cursor and split the leaves between them.
 *
 * Ownership: the view points into the grid; do not free it. Valid: until the
 * grid is next changed or freed. Threads: reads the cursor and its grid: may run
 * concurrently with other reads.
 */
oxvdb_status oxvdb_leaf_cursor_f32_at(const oxvdb_leaf_cursor_f32 *cursor,
                                      size_t index,
                                      oxvdb_leaf_f32 *leaf_out);

/**
 * Makes a cursor over the leaves `grid` has now (8 bytes of memory per leaf).
 *
 * Ownership: `*cursor_out` is a new handle owned by the caller; free it with
 * `oxvdb_leaf_cursor_*_free`. Threads: reads `grid`.
 */
oxvdb_status oxvdb_leaf_cursor_f64_new(const oxvdb_grid_f64 *grid,
                                       oxvdb_leaf_cursor_f64 **cursor_out);

/**
 * Frees the cursor (not its grid). NULL is a no-op.
 *
 * Ownership: takes `cursor`; the pointer is dead afterwards. Threads: nothing
 * else may use the cursor meanwhile.
 */
oxvdb_status oxvdb_leaf_cursor_f64_free(oxvdb_leaf_cursor_f64 *cursor);

/**
 * Number of leaves the cursor covers.
 *
 * Ownership: borrows `cursor` for the call. Threads: reads the cursor and its
 * grid: may run concurrently with other reads.
 */
oxvdb_status oxvdb_leaf_cursor_f64_count(const oxvdb_leaf_cursor_f64 *cursor, size_t *count_out);

/**
 * The next leaf: `*found_out` is false once every leaf was given (then
 * `*leaf_out` is left as it is).
 *
 * Ownership: the view points into the grid; do not free it. Valid: until the
 * grid is next changed or freed. Threads: the cursor's thread; reads the grid.
 */
oxvdb_status oxvdb_leaf_cursor_f64_next(oxvdb_leaf_cursor_f64 *cursor,
                                        oxvdb_leaf_f64 *leaf_out,
                                        bool *found_out);

/**
 * Leaf number `index` (0 .. count-1, in the tree's order); a larger index
 * fails with OXVDB_STATUS_OUT_OF_RANGE. Does not move the cursor, so threads
 * may share one cursor and split the leaves between them.
 *
 * Ownership: the view points into the grid; do not free it. Valid: until the
 * grid is next changed or freed. Threads: reads the cursor and its grid: may run
 * concurrently with other reads.
 */
oxvdb_status oxvdb_leaf_cursor_f64_at(const oxvdb_leaf_cursor_f64 *cursor,
                                      size_t index,
                                      oxvdb_leaf_f64 *leaf_out);

/**
 * Makes a cursor over the leaves `grid` has now (8 bytes of memory per leaf).
 *
 * Ownership: `*cursor_out` is a new handle owned by the caller; free it with
 * `oxvdb_leaf_cursor_*_free`. Threads: reads `grid`.
 */
oxvdb_status oxvdb_leaf_cursor_i32_new(const oxvdb_grid_i32 *grid,
                                       oxvdb_leaf_cursor_i32 **cursor_out);

/**
 * Frees the cursor (not its grid). NULL is a no-op.
 *
 * Ownership: takes `cursor`; the pointer is dead afterwards. Threads: nothing
 * else may use the cursor meanwhile.
 */
oxvdb_status oxvdb_leaf_cursor_i32_free(oxvdb_leaf_cursor_i32 *cursor);

/**
 * Number of leaves the cursor covers.
 *
 * Ownership: borrows `cursor` for the call. Threads: reads the cursor and its
 * grid: may run concurrently with other reads.
 */
oxvdb_status oxvdb_leaf_cursor_i32_count(const oxvdb_leaf_cursor_i32 *cursor, size_t *count_out);

/**
 * The next leaf: `*found_out` is false once every leaf was given (then
 * `*leaf_out` is left as it is).
 *
 * Ownership: the view points into the grid; do not free it. Valid: until the
 * grid is next changed or freed. Threads: the cursor's thread; reads the grid.
 */
oxvdb_status oxvdb_leaf_cursor_i32_next(oxvdb_leaf_cursor_i32 *cursor,
                                        oxvdb_leaf_i32 *leaf_out,
                                        bool *found_out);

/**
 * Leaf number `index` (0 .. count-1, in the tree's order); a larger index
 * fails with OXVDB_STATUS_OUT_OF_RANGE. Does not move the cursor, so threads
 * may share one cursor and split the leaves between them.
 *
 * Ownership: the view points into the grid; do not free it. Valid: until the
 * grid is next changed or freed. Threads: reads the cursor and its grid: may run
 * concurrently with other reads.
 */
oxvdb_status oxvdb_leaf_cursor_i32_at(const oxvdb_leaf_cursor_i32 *cursor,
                                      size_t index,
                                      oxvdb_leaf_i32 *leaf_out);

/**
 * Makes a cursor over the leaves `grid` has now (8 bytes of memory per leaf).
 *
 * Ownership: `*cursor_out` is a new handle owned by the caller; free it with
 * `oxvdb_leaf_cursor_*_free`. Threads: reads `grid`.
 */
oxvdb_status oxvdb_leaf_cursor_i64_new(const oxvdb_grid_i64 *grid,
                                       oxvdb_leaf_cursor_i64 **cursor_out);

/**
 * Frees the cursor (not its grid). NULL is a no-op.
 *
 * Ownership: takes `cursor`; the pointer is dead afterwards. Threads: nothing
 * else may use the cursor meanwhile.
 */
oxvdb_status oxvdb_leaf_cursor_i64_free(oxvdb_leaf_cursor_i64 *cursor);

/**
 * Number of leaves the cursor covers.
 *
 * Ownership: borrows `cursor` for the call. Threads: reads the cursor and its
 * grid: may run concurrently with other reads.
 */
oxvdb_status oxvdb_leaf_cursor_i64_count(const oxvdb_leaf_cursor_i64 *cursor, size_t *count_out);

/**
 * The next leaf: `*found_out` is false once every leaf was given (then
 * `*leaf_out` is left as it is).
 *
 * Ownership: the view points into the grid; do not free it. Valid: until the
 * grid is next changed or freed. Threads: the cursor's thread; reads the grid.
 */
oxvdb_status oxvdb_leaf_cursor_i64_next(oxvdb_leaf_cursor_i64 *cursor,
                                        oxvdb_leaf_i64 *leaf_out,
                                        bool *found_out);

/**
 * Leaf number `index` (0 .. count-1, in the tree's order); a larger index
 * fails with OXVDB_STATUS_OUT_OF_RANGE. Does not move the cursor, so threads
 * may share one cursor and split the leaves between them.
 *
 * Ownership: the view points into the grid; do not free it. Valid: until the
 * grid is next changed or freed. Threads: reads the cursor and its grid: may run
 * concurrently with other reads.
 */
oxvdb_status oxvdb_leaf_cursor_i64_at(const oxvdb_leaf_cursor_i64 *cursor,
                                      size_t index,
                                      oxvdb_leaf_i64 *leaf_out);

/**
 * Makes a cursor over the leaves `grid` has now (8 bytes of memory per leaf).
 *
 * Ownership: `*cursor_out` is a new handle owned by the caller; free it with
 * `oxvdb_leaf_cursor_*_free`. Threads: reads `grid`.
 */
oxvdb_status oxvdb_leaf_cursor_bool_new(const oxvdb_grid_bool *grid,
                                        oxvdb_leaf_cursor_bool **cursor_out);

/**
 * Frees the cursor (not its grid). NULL is a no-op.
 *
 * Ownership: takes `cursor`; the pointer is dead afterwards. Threads: nothing
 * else may use the cursor meanwhile.
 */
oxvdb_status oxvdb_leaf_cursor_bool_free(oxvdb_leaf_cursor_bool *cursor);

/**
 * Number of leaves the cursor covers.
 *
 * Ownership: borrows `cursor` for the call. Threads: reads the cursor and its
 * grid: may run concurrently with other reads.
 */
oxvdb_status oxvdb_leaf_cursor_bool_count(const oxvdb_leaf_cursor_bool *cursor, size_t *count_out);

/**
 * The next leaf: `*found_out` is false once every leaf was given (then
 * `*leaf_out` is left as it is).
 *
 * Ownership: the view points into the grid; do not free it. Valid: until the
 * grid is next changed or freed. Threads: the cursor's thread; reads the grid.
 */
oxvdb_status oxvdb_leaf_cursor_bool_next(oxvdb_leaf_cursor_bool *cursor,
                                         oxvdb_leaf_bool *leaf_out,
                                         bool *found_out);

/**
 * Leaf number `index` (0 .. count-1, in the tree's order); a larger index
 * fails with OXVDB_STATUS_OUT_OF_RANGE. Does not move the cursor, so threads
 * may share one cursor and split the leaves between them.
 *
 * Ownership: the view points into the grid; do not free it. Valid: until the
 * grid is next changed or freed. Threads: reads the cursor and its grid: may run
 * concurrently with other reads.
 */
oxvdb_status oxvdb_leaf_cursor_bool_at(const oxvdb_leaf_cursor_bool *cursor,
                                       size_t index,
                                       oxvdb_leaf_bool *leaf_out);

/**
 * Makes a cursor over the leaves `grid` has now (8 bytes of memory per leaf).
 *
 * Ownership: `*cursor_out` is a new handle owned by the caller; free it with
 * `oxvdb_leaf_cursor_*_free`. Threads: reads `grid`.
 */
oxvdb_status oxvdb_leaf_cursor_vec3f_new(const oxvdb_grid_vec3f *grid,
                                         oxvdb_leaf_cursor_vec3f **cursor_out);

/**
 * Frees the cursor (not its grid). NULL is a no-op.
 *
 * Ownership: takes `cursor`; the pointer is dead afterwards. Threads: nothing
 * else may use the cursor meanwhile.
 */
oxvdb_status oxvdb_leaf_cursor_vec3f_free(oxvdb_leaf_cursor_vec3f *cursor);

/**
 * Number of leaves the cursor covers.
 *
 * Ownership: borrows `cursor` for the call. Threads: reads the cursor and its
 * grid: may run concurrently with other reads.
 */
oxvdb_status oxvdb_leaf_cursor_vec3f_count(const oxvdb_leaf_cursor_vec3f *cursor,
                                           size_t *count_out);

/**
 * The next leaf: `*found_out` is false once every leaf was given (then
 * `*leaf_out` is left as it is).
 *
 * Ownership: the view points into the grid; do not free it. Valid: until the
 * grid is next changed or freed. Threads: the cursor's thread; reads the grid.
 */
oxvdb_status oxvdb_leaf_cursor_vec3f_next(oxvdb_leaf_cursor_vec3f *cursor,
                                          oxvdb_leaf_vec3f *leaf_out,
                                          bool *found_out);

/**
 * Leaf number `index` (0 .. count-1, in the tree's order); a larger index
 * fails with OXVDB_STATUS_OUT_OF_RANGE. Does not move the cursor, so threads
 * may share one cursor and split the leaves between them.
 *
 * Ownership: the view points into the grid; do not free it. Valid: until the
 * grid is next changed or freed. Threads: reads the cursor and its grid: may run
 * concurrently with other reads.
 */
oxvdb_status oxvdb_leaf_cursor_vec3f_at(const oxvdb_leaf_cursor_vec3f *cursor,
                                        size_t index,
                                        oxvdb_leaf_vec3f *leaf_out);

/**
 * Makes a cursor over the leaves `grid` has now (8 bytes of memory per leaf).
 *
 * Ownership: `*cursor_out` is a new handle owned by the caller; free it with
 * `oxvdb_leaf_cursor_*_free`. Threads: reads `grid`.
 */
oxvdb_status oxvdb_leaf_cursor_mask_new(const oxvdb_grid_mask *grid,
                                        oxvdb_leaf_cursor_mask **cursor_out);

/**
 * Frees the cursor (not its grid). NULL is a no-op.
 *
 * Ownership: takes `cursor`; the pointer is dead afterwards. Threads: nothing
 * else may use the cursor meanwhile.
 */
oxvdb_status oxvdb_leaf_cursor_mask_free(oxvdb_leaf_cursor_mask *cursor);

/**
 * Number of leaves the cursor covers.
 *
 * Ownership: borrows `cursor` for the call. Threads: reads the cursor and its
 * grid: may run concurrently with other reads.
 */
oxvdb_status oxvdb_leaf_cursor_mask_count(const oxvdb_leaf_cursor_mask *cursor, size_t *count_out);

/**
 * The next leaf: `*found_out` is false once every leaf was given (then
 * `*leaf_out` is left as it is).
 *
 * Ownership: the view points into the grid; do not free it. Valid: until the
 * grid is next changed or freed. Threads: the cursor's thread; reads the grid.
 */
oxvdb_status oxvdb_leaf_cursor_mask_next(oxvdb_leaf_cursor_mask *cursor,
                                         oxvdb_leaf_mask *leaf_out,
                                         bool *found_out);

/**
 * Leaf number `index` (0 .. count-1, in the tree's order); a larger index
 * fails with OXVDB_STATUS_OUT_OF_RANGE. Does not move the cursor, so threads
 * may share one cursor and split the leaves between them.
 *
 * Ownership: the view points into the grid; do not free it. Valid: until the
 * grid is next changed or freed. Threads: reads the cursor and its grid: may run
 * concurrently with other reads.
 */
oxvdb_status oxvdb_leaf_cursor_mask_at(const oxvdb_leaf_cursor_mask *cursor,
                                       size_t index,
                                       oxvdb_leaf_mask *leaf_out);

/**
 * Makes a `f32` narrow-band level set of the sphere of `radius` around
 * `center` (world units): active signed distances (world units) where
 * |distance| < `half_width` voxels, inactive -/+`half_width * voxel_size`
 * inside/outside (the background), transform a scale of `voxel_size`, class
 * "level set" (OpenVDB's `createLevelSetSphere`). A radius under 1.5 voxels
 * gives an empty grid. Fails with OXVDB_STATUS_INVALID_ARGUMENT unless radius
 * and voxel size are positive, half width above 1 and all finite.
 *
 * Ownership: `*grid_out` is a new handle owned by the caller; free it with
 * `_free`. Threads: may run on any thread; runs on the library's thread pool.
 */
oxvdb_status oxvdb_level_set_sphere_f32(float radius,
                                        oxvdb_vec3f center,
                                        float voxel_size,
                                        float half_width,
                                        oxvdb_grid_f32 **grid_out);

/**
 * Makes a `f32` narrow-band level set of the axis-aligned box `min..max`
 * (world units), as `_sphere` otherwise (OpenVDB's `createLevelSetBox` with a
 * linear transform). Fails with OXVDB_STATUS_INVALID_ARGUMENT unless `min < max`
 * on every axis, voxel size positive, half width above 1, all finite.
 *
 * Ownership: `*grid_out` is a new handle owned by the caller; free it with
 * `_free`. Threads: may run on any thread; runs on the library's thread pool.
 */
oxvdb_status oxvdb_level_set_box_f32(oxvdb_vec3d min,
                                     oxvdb_vec3d max,
                                     double voxel_size,
                                     double half_width,
                                     oxvdb_grid_f32 **grid_out);

/**
 * Makes a `f32` narrow-band level set of the platonic solid with `faces`
 * faces (4 tetrahedron, 6 cube, 8 octahedron, 12 dodecahedron, 20 icosahedron):
 * OpenVDB's unit solid scaled by `scale` and centred at `center` (world units),
 * as `_sphere` otherwise (OpenVDB's `createLevelSetPlatonic`). Other face counts
 * fail with OXVDB_STATUS_INVALID_ENUM; a bad scale, voxel size or half width
 * with OXVDB_STATUS_INVALID_ARGUMENT.
 *
 * Ownership: `*grid_out` is a new handle owned by the caller; free it with
 * `_free`. Threads: may run on any thread; runs on the library's thread pool.
 */
oxvdb_status oxvdb_level_set_platonic_f32(uint32_t faces,
                                          float scale,
                                          oxvdb_vec3f center,
                                          float voxel_size,
                                          float half_width,
                                          oxvdb_grid_f32 **grid_out);

/**
 * Propagates the signs of the active values into every inactive voxel and tile:
 * -|background| inside, +|background| outside; the background becomes
 * |background| (OpenVDB's `tools::signedFloodFill`). For closed narrow bands.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_f32_signed_flood_fill(oxvdb_grid_f32 *grid);

/**
 * As `_signed_flood_fill`, writing -|inside| inside and +|outside| outside; the
 * background becomes +|outside| (OpenVDB's `signedFloodFillWithValues`).
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_f32_signed_flood_fill_with_values(oxvdb_grid_f32 *grid,
                                                          float outside,
                                                          float inside);

/**
 * Replaces every node whose values are all inactive by an inactive tile of
 * -background if its first value is negative, +background otherwise, and drops
 * background root tiles (OpenVDB's `tools::pruneLevelSet`). Fails with
 * OXVDB_STATUS_INVALID_ARGUMENT if the background is negative. Frees nodes.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_f32_prune_level_set(oxvdb_grid_f32 *grid);

/**
 * Runs the first `checks` (1 to 9; more counts as 9) of OpenVDB's nine level-set
 * checks in order (`tools::checkLevelSet`): 1 floating point, 2 class "level
 * set", 3 uniform voxels, 4 background at least 3 voxels, 5 no active tiles,
 * 6 finite values, 7 active values within +-background, 8 inactive values of
 * magnitude background, 9 |grad|^2 in [0.5, 1.5] at zero crossings. Writes the
 * first failure (OXVDB_LEVEL_SET_OK if none) and, for checks 6 to 9, how many
 * values failed it (else 0).
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f32_check_level_set(const oxvdb_grid_f32 *grid,
                                            uint32_t checks,
                                            oxvdb_level_set_issue *issue_out,
                                            uint64_t *count_out);

/**
 * Makes a `f64` narrow-band level set of the sphere of `radius` around
 * `center` (world units): active signed distances (world units) where
 * |distance| < `half_width` voxels, inactive -/+`half_width * voxel_size`
 * inside/outside (the background), transform a scale of `voxel_size`, class
 * "level set" (OpenVDB's `createLevelSetSphere`). A radius under 1.5 voxels
 * gives an empty grid. Fails with OXVDB_STATUS_INVALID_ARGUMENT unless radius
 * and voxel size are positive, half width above 1 and all finite.
 *
 * Ownership: `*grid_out` is a new handle owned by the caller; free it with
 * `_free`. Threads: may run on any thread; runs on the library's thread pool.
 */
oxvdb_status oxvdb_level_set_sphere_f64(float radius,
                                        oxvdb_vec3f center,
                                        float voxel_size,
                                        float half_width,
                                        oxvdb_grid_f64 **grid_out);

/**
 * Makes a `f64` narrow-band level set of the axis-aligned box `min..max`
 * (world units), as `_sphere` otherwise (OpenVDB's `createLevelSetBox` with a
 * linear transform). Fails with OXVDB_STATUS_INVALID_ARGUMENT unless `min < max`
 * on every axis, voxel size positive, half width above 1, all finite.
 *
 * Ownership: `*grid_out` is a new handle owned by the caller; free it with
 * `_free`. Threads: may run on any thread; runs on the library's thread pool.
 */
oxvdb_status oxvdb_level_set_box_f64(oxvdb_vec3d min,
                                     oxvdb_vec3d max,
                                     double voxel_size,
                                     double half_width,
                                     oxvdb_grid_f64 **grid_out);

/**
 * Makes a `f64` narrow-band level set of the platonic solid with `faces`
 * faces (4 tetrahedron, 6 cube, 8 octahedron, 12 dodecahedron, 20 icosahedron):
 * OpenVDB's unit solid scaled by `scale` and centred at `center` (world units),
 * as `_sphere` otherwise (OpenVDB's `createLevelSetPlatonic`). Other face counts
 * fail with OXVDB_STATUS_INVALID_ENUM; a bad scale, voxel size or half width
 * with OXVDB_STATUS_INVALID_ARGUMENT.
 *
 * Ownership: `*grid_out` is a new handle owned by the caller; free it with
 * `_free`. Threads: may run on any thread; runs on the library's thread pool.
 */
oxvdb_status oxvdb_level_set_platonic_f64(uint32_t faces,
                                          float scale,
                                          oxvdb_vec3f center,
                                          float voxel_size,
                                          float half_width,
                                          oxvdb_grid_f64 **grid_out);

/**
 * Propagates the signs of the active values into every inactive voxel and tile:
 * -|background| inside, +|background| outside; the background becomes
 * |background| (OpenVDB's `tools::signedFloodFill`). For closed narrow bands.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_f64_signed_flood_fill(oxvdb_grid_f64 *grid);

/**
 * As `_signed_flood_fill`, writing -|inside| inside and +|outside| outside; the
 * background becomes +|outside| (OpenVDB's `signedFloodFillWithValues`).
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_f64_signed_flood_fill_with_values(oxvdb_grid_f64 *grid,
                                                          double outside,
                                                          double inside);

/**
 * Replaces every node whose values are all inactive by an inactive tile of
 * -background if its first value is negative, +background otherwise, and drops
 * background root tiles (OpenVDB's `tools::pruneLevelSet`). Fails with
 * OXVDB_STATUS_INVALID_ARGUMENT if the background is negative. Frees nodes.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_f64_prune_level_set(oxvdb_grid_f64 *grid);

/**
 * Runs the first `checks` (1 to 9; more counts as 9) of OpenVDB's nine level-set
 * checks in order (`tools::checkLevelSet`): 1 floating point, 2 class "level
 * set", 3 uniform voxels, 4 background at least 3 voxels, 5 no active tiles,
 * 6 finite values, 7 active values within +-background, 8 inactive values of
 * magnitude background, 9 |grad|^2 in [0.5, 1.5] at zero crossings. Writes the
 * first failure (OXVDB_LEVEL_SET_OK if none) and, for checks 6 to 9, how many
 * values failed it (else 0).
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f64_check_level_set(const oxvdb_grid_f64 *grid,
                                            uint32_t checks,
                                            oxvdb_level_set_issue *issue_out,
                                            uint64_t *count_out);

/**
 * Replaces every node whose values are all inactive by an inactive background
 * tile and drops background root tiles (OpenVDB's `tools::pruneInactive`).
 * Frees nodes.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_f32_prune_inactive(oxvdb_grid_f32 *grid);

/**
 * Replaces every node whose values are all inactive by an inactive tile of
 * `value` (OpenVDB's `tools::pruneInactiveWithValue`; mask grids ignore
 * `value`). Frees nodes.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_f32_prune_inactive_with_value(oxvdb_grid_f32 *grid, float value);

/**
 * Replaces every node whose values are all inactive by an inactive background
 * tile and drops background root tiles (OpenVDB's `tools::pruneInactive`).
 * Frees nodes.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_f64_prune_inactive(oxvdb_grid_f64 *grid);

/**
 * Replaces every node whose values are all inactive by an inactive tile of
 * `value` (OpenVDB's `tools::pruneInactiveWithValue`; mask grids ignore
 * `value`). Frees nodes.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_f64_prune_inactive_with_value(oxvdb_grid_f64 *grid, double value);

/**
 * Replaces every node whose values are all inactive by an inactive background
 * tile and drops background root tiles (OpenVDB's `tools::pruneInactive`).
 * Frees nodes.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_i32_prune_inactive(oxvdb_grid_i32 *grid);

/**
 * Replaces every node whose values are all inactive by an inactive tile of
 * `value` (OpenVDB's `tools::pruneInactiveWithValue`; mask grids ignore
 * `value`). Frees nodes.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_i32_prune_inactive_with_value(oxvdb_grid_i32 *grid, int32_t value);

/**
 * Replaces every node whose values are all inactive by an inactive background
 * tile and drops background root tiles (OpenVDB's `tools::pruneInactive`).
 * Frees nodes.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_i64_prune_inactive(oxvdb_grid_i64 *grid);

/**
 * Replaces every node whose values are all inactive by an inactive tile of
 * `value` (OpenVDB's `tools::pruneInactiveWithValue`; mask grids ignore
 * `value`). Frees nodes.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_i64_prune_inactive_with_value(oxvdb_grid_i64 *grid, int64_t value);

/**
 * Replaces every node whose values are all inactive by an inactive background
 * tile and drops background root tiles (OpenVDB's `tools::pruneInactive`).
 * Frees nodes.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_bool_prune_inactive(oxvdb_grid_bool *grid);

/**
 * Replaces every node whose values are all inactive by an inactive tile of
 * `value` (OpenVDB's `tools::pruneInactiveWithValue`; mask grids ignore
 * `value`). Frees nodes.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_bool_prune_inactive_with_value(oxvdb_grid_bool *grid, bool value);

/**
 * Replaces every node whose values are all inactive by an inactive background
 * tile and drops background root tiles (OpenVDB's `tools::pruneInactive`).
 * Frees nodes.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_vec3f_prune_inactive(oxvdb_grid_vec3f *grid);

/**
 * Replaces every node whose values are all inactive by an inactive tile of
 * `value` (OpenVDB's `tools::pruneInactiveWithValue`; mask grids ignore
 * `value`). Frees nodes.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_vec3f_prune_inactive_with_value(oxvdb_grid_vec3f *grid, oxvdb_vec3f value);

/**
 * Replaces every node whose values are all inactive by an inactive background
 * tile and drops background root tiles (OpenVDB's `tools::pruneInactive`).
 * Frees nodes.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_mask_prune_inactive(oxvdb_grid_mask *grid);

/**
 * Replaces every node whose values are all inactive by an inactive tile of
 * `value` (OpenVDB's `tools::pruneInactiveWithValue`; mask grids ignore
 * `value`). Frees nodes.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_mask_prune_inactive_with_value(oxvdb_grid_mask *grid, bool value);

/**
 * Count, min, max, mean and variance of the active values (vector grids: of
 * their lengths; active tiles count once per voxel) (OpenVDB's
 * `tools::statistics` over `beginValueOn()`). The same result at any thread
 * count.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f32_statistics(const oxvdb_grid_f32 *grid, oxvdb_stats *stats_out);

/**
 * Counts the active values (as `_statistics`) into `bins` equal bins over
 * `[min, max]`: `counts_out[floor(bins * (v - min) / (max - min))]`, values
 * outside left out (OpenVDB's `tools::histogram`). Fails with
 * OXVDB_STATUS_INVALID_ARGUMENT unless `min < max` (finite) and `bins > 0`.
 *
 * Ownership: borrows `counts_out[0..bins]` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f32_histogram(const oxvdb_grid_f32 *grid,
                                      double min,
                                      double max,
                                      size_t bins,
                                      uint64_t *counts_out);

/**
 * Count, min, max, mean and variance of the active values (vector grids: of
 * their lengths; active tiles count once per voxel) (OpenVDB's
 * `tools::statistics` over `beginValueOn()`). The same result at any thread
 * count.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f64_statistics(const oxvdb_grid_f64 *grid, oxvdb_stats *stats_out);

/**
 * Counts the active values (as `_statistics`) into `bins` equal bins over
 * `[min, max]`: `counts_out[floor(bins * (v - min) / (max - min))]`, values
 * outside left out (OpenVDB's `tools::histogram`). Fails with
 * OXVDB_STATUS_INVALID_ARGUMENT unless `min < max` (finite) and `bins > 0`.
 *
 * Ownership: borrows `counts_out[0..bins]` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f64_histogram(const oxvdb_grid_f64 *grid,
                                      double min,
                                      double max,
                                      size_t bins,
                                      uint64_t *counts_out);

/**
 * Count, min, max, mean and variance of the active values (vector grids: of
 * their lengths; active tiles count once per voxel) (OpenVDB's
 * `tools::statistics` over `beginValueOn()`). The same result at any thread
 * count.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_i32_statistics(const oxvdb_grid_i32 *grid, oxvdb_stats *stats_out);

/**
 * Counts the active values (as `_statistics`) into `bins` equal bins over
 * `[min, max]`: `counts_out[floor(bins * (v - min) / (max - min))]`, values
 * outside left out (OpenVDB's `tools::histogram`). Fails with
 * OXVDB_STATUS_INVALID_ARGUMENT unless `min < max` (finite) and `bins > 0`.
 *
 * Ownership: borrows `counts_out[0..bins]` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_i32_histogram(const oxvdb_grid_i32 *grid,
                                      double min,
                                      double max,
                                      size_t bins,
                                      uint64_t *counts_out);

/**
 * Count, min, max, mean and variance of the active values (vector grids: of
 * their lengths; active tiles count once per voxel) (OpenVDB's
 * `tools::statistics` over `beginValueOn()`). The same result at any thread
 * count.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_i64_statistics(const oxvdb_grid_i64 *grid, oxvdb_stats *stats_out);

/**
 * Counts the active values (as `_statistics`) into `bins` equal bins over
 * `[min, max]`: `counts_out[floor(bins * (v - min) / (max - min))]`, values
 * outside left out (OpenVDB's `tools::histogram`). Fails with
 * OXVDB_STATUS_INVALID_ARGUMENT unless `min < max` (finite) and `bins > 0`.
 *
 * Ownership: borrows `counts_out[0..bins]` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_i64_histogram(const oxvdb_grid_i64 *grid,
                                      double min,
                                      double max,
                                      size_t bins,
                                      uint64_t *counts_out);

/**
 * Count, min, max, mean and variance of the active values (vector grids: of
 * their lengths; active tiles count once per voxel) (OpenVDB's
 * `tools::statistics` over `beginValueOn()`). The same result at any thread
 * count.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_bool_statistics(const oxvdb_grid_bool *grid, oxvdb_stats *stats_out);

/**
 * Counts the active values (as `_statistics`) into `bins` equal bins over
 * `[min, max]`: `counts_out[floor(bins * (v - min) / (max - min))]`, values
 * outside left out (OpenVDB's `tools::histogram`). Fails with
 * OXVDB_STATUS_INVALID_ARGUMENT unless `min < max` (finite) and `bins > 0`.
 *
 * Ownership: borrows `counts_out[0..bins]` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_bool_histogram(const oxvdb_grid_bool *grid,
                                       double min,
                                       double max,
                                       size_t bins,
                                       uint64_t *counts_out);

/**
 * Count, min, max, mean and variance of the active values (vector grids: of
 * their lengths; active tiles count once per voxel) (OpenVDB's
 * `tools::statistics` over `beginValueOn()`). The same result at any thread
 * count.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_vec3f_statistics(const oxvdb_grid_vec3f *grid, oxvdb_stats *stats_out);

/**
 * Counts the active values (as `_statistics`) into `bins` equal bins over
 * `[min, max]`: `counts_out[floor(bins * (v - min) / (max - min))]`, values
 * outside left out (OpenVDB's `tools::histogram`). Fails with
 * OXVDB_STATUS_INVALID_ARGUMENT unless `min < max` (finite) and `bins > 0`.
 *
 * Ownership: borrows `counts_out[0..bins]` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_vec3f_histogram(const oxvdb_grid_vec3f *grid,
                                        double min,
                                        double max,
                                        size_t bins,
                                        uint64_t *counts_out);

/**
 * Writes OpenVDB's advection defaults (HJWENO5, TVD-RK2, the tracker's defaults) to
 * `*options_out`.
 *
 * Ownership: writes the caller's struct. Threads: any thread.
 */
oxvdb_status oxvdb_advection_options_default(oxvdb_advection_options *options_out);

/**
 * Advects the level set `grid` by the velocities of the vec3 grid `velocity`
 * from time `t0` to `t1` (`t1 < t0` runs backward: the velocities reversed):
 * `phi_t + V . grad(phi) = 0` in CFL sub-steps, each followed by the
 * tracker's `track` (OpenVDB's `LevelSetAdvection<Grid,
 * DiscreteField<Vec3SGrid>>::advect`). The velocity grid is sampled
 * trilinearly in world space (staggered, each component on its face, if its
 * class is "staggered"), or read at the voxels when its transform equals
 * `grid`'s; its values are world-space velocities, constant in time. Writes
 * the number of sub-steps to `*steps_out` (0 when `t0 == t1` or the field is
 * zero on the band). Times are rounded to the grid's value type. Fails with
 * OXVDB_STATUS_INVALID_ARGUMENT unless `grid` has class "level set", uniform
 * voxels and a non-negative background, or if a time is NaN or infinite;
 * unknown enum values fail with OXVDB_STATUS_INVALID_ENUM.
 *
 * Ownership: borrows `grid` and `velocity` for the call. Threads: writes
 * `grid`, reads `velocity`; runs on the library's thread pool; the result is
 * the same at any thread count.
 */
oxvdb_status oxvdb_grid_f32_level_set_advect(oxvdb_grid_f32 *grid,
                                             const oxvdb_grid_vec3f *velocity,
                                             const oxvdb_advection_options *options,
                                             double t0,
                                             double t1,
                                             size_t *steps_out);

/**
 * As `_level_set_advect`, by OpenVDB's Enright test field (the divergence-free
 * deformation of the unit cube that reverses with period 6, computed in the
 * grid's value type: OpenVDB's `EnrightField<ValueType>`).
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`; runs on the
 * library's thread pool; the result is the same at any thread count.
 */
oxvdb_status oxvdb_grid_f32_level_set_advect_enright(oxvdb_grid_f32 *grid,
                                                     const oxvdb_advection_options *options,
                                                     double t0,
                                                     double t1,
                                                     size_t *steps_out);

/**
 * As `_level_set_advect`, by the caller's field `velocity` (world-space
 * velocities in double at world positions and times; `user`, which may be
 * NULL, is passed to each call). The dot products are taken in double, as
 * OpenVDB does for a field whose vectors are `Vec3d`. `velocity` must not be
 * NULL (OXVDB_STATUS_NULL_POINTER).
 *
 * Ownership: borrows `grid` for the call; `user` is only passed on. Threads:
 * writes `grid`; CALLS `velocity` FROM SEVERAL THREADS AT ONCE (the library's
 * thread pool), see `oxvdb_velocity_fn`; the result is the same at any thread
 * count if the callback's is.
 */
oxvdb_status oxvdb_grid_f32_level_set_advect_fn(oxvdb_grid_f32 *grid,
                                                oxvdb_velocity_fn velocity,
                                                void *user,
                                                const oxvdb_advection_options *options,
                                                double t0,
                                                double t1,
                                                size_t *steps_out);

/**
 * Advects the level set `grid` by the velocities of the vec3 grid `velocity`
 * from time `t0` to `t1` (`t1 < t0` runs backward: the velocities reversed):
 * `phi_t + V . grad(phi) = 0` in CFL sub-steps, each followed by the
 * tracker's `track` (OpenVDB's `LevelSetAdvection<Grid,
 * DiscreteField<Vec3SGrid>>::advect`). The velocity grid is sampled
 * trilinearly in world space (staggered, each component on its face, if its
 * class is "staggered"), or read at the voxels when its transform equals
 * `grid`'s; its values are world-space velocities, constant in time. Writes
 * the number of sub-steps to `*steps_out` (0 when `t0 == t1` or the field is
 * zero on the band). Times are rounded to the grid's value type. Fails with
 * OXVDB_STATUS_INVALID_ARGUMENT unless `grid` has class "level set", uniform
 * voxels and a non-negative background, or if a time is NaN or infinite;
 * unknown enum values fail with OXVDB_STATUS_INVALID_ENUM.
 *
 * Ownership: borrows `grid` and `velocity` for the call. Threads: writes
 * `grid`, reads `velocity`; runs on the library's thread pool; the result is
 * the same at any thread count.
 */
oxvdb_status oxvdb_grid_f64_level_set_advect(oxvdb_grid_f64 *grid,
                                             const oxvdb_grid_vec3f *velocity,
                                             const oxvdb_advection_options *options,
                                             double t0,
                                             double t1,
                                             size_t *steps_out);

/**
 * As `_level_set_advect`, by OpenVDB's Enright test field (the divergence-free
 * deformation of the unit cube that reverses with period 6, computed in the
 * grid's value type: OpenVDB's `EnrightField<ValueType>`).
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`; runs on the
 * library's thread pool; the result is the same at any thread count.
 */
oxvdb_status oxvdb_grid_f64_level_set_advect_enright(oxvdb_grid_f64 *grid,
                                                     const oxvdb_advection_options *options,
                                                     double t0,
                                                     double t1,
                                                     size_t *steps_out);

/**
 * As `_level_set_advect`, by the caller's field `velocity` (world-space
 * velocities in double at world positions and times; `user`, which may be
 * NULL, is passed to each call). The dot products are taken in double, as
 * OpenVDB does for a field whose vectors are `Vec3d`. `velocity` must not be
 * NULL (OXVDB_STATUS_NULL_POINTER).
 *
 * Ownership: borrows `grid` for the call; `user` is only passed on. Threads:
 * writes `grid`; CALLS `velocity` FROM SEVERAL THREADS AT ONCE (the library's
 * thread pool), see `oxvdb_velocity_fn`; the result is the same at any thread
 * count if the callback's is.
 */
oxvdb_status oxvdb_grid_f64_level_set_advect_fn(oxvdb_grid_f64 *grid,
                                                oxvdb_velocity_fn velocity,
                                                void *user,
                                                const oxvdb_advection_options *options,
                                                double t0,
                                                double t1,
                                                size_t *steps_out);

/**
 *Mean-value flow: the mean of `2 width + 1` values along x, then z, then y (width 1 to 64 voxels), then one track (OpenVDB's `LevelSetFilter::mean`).
 *
 * `options` (NULL: OpenVDB's defaults, HJWENO5, TVD-RK1, 3 iterations, trim all)
 * say how the tracking after each step renormalizes and trims. Fails with
 * OXVDB_STATUS_INVALID_ARGUMENT, changing nothing, unless `grid` has class
 * "level set", uniform voxels and a non-negative background, or for a width
 * out of range; unknown enum values in `options` fail with
 * OXVDB_STATUS_INVALID_ENUM.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`; runs on the
 * library's thread pool; the result is the same at any thread count.
 */
oxvdb_status oxvdb_grid_f32_level_set_mean(oxvdb_grid_f32 *grid,
                                           const oxvdb_tracker_options *options,
                                           uint32_t width);

/**
 * As `_level_set_` without `_masked`, blended by the alpha mask `mask` (a
 * float grid, sampled at each voxel, trilinearly where its transform differs):
 * `a = smoothstep((m - mask_min) / (mask_max - mask_min))`, swapped with
 * `1 - a` if `invert_mask`; each voxel becomes `(1 - a) old + a filtered` (the
 * offset adds `a` times the step), as OpenVDB's `LevelSetFilter` with a mask
 * and `setMaskRange` / `invertMask`. Fails also unless `mask_min < mask_max`.
 *
 * Ownership: borrows `grid` and `mask` for the call (they may be one grid:
 * the mask is then read as it was before the call). Threads: writes `grid`,
 * reads `mask`.
 */
oxvdb_status oxvdb_grid_f32_level_set_mean_masked(oxvdb_grid_f32 *grid,
                                                  const oxvdb_tracker_options *options,
                                                  uint32_t width,
                                                  const oxvdb_grid_f32 *mask,
                                                  float mask_min,
                                                  float mask_max,
                                                  bool invert_mask);

/**
 *Median-value flow: the median of the `(2 width + 1)^3` values around each voxel (width 1 to 64), then one track (OpenVDB's `LevelSetFilter::median`).
 *
 * `options` (NULL: OpenVDB's defaults, HJWENO5, TVD-RK1, 3 iterations, trim all)
 * say how the tracking after each step renormalizes and trims. Fails with
 * OXVDB_STATUS_INVALID_ARGUMENT, changing nothing, unless `grid` has class
 * "level set", uniform voxels and a non-negative background, or for a width
 * out of range; unknown enum values in `options` fail with
 * OXVDB_STATUS_INVALID_ENUM.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`; runs on the
 * library's thread pool; the result is the same at any thread count.
 */
oxvdb_status oxvdb_grid_f32_level_set_median(oxvdb_grid_f32 *grid,
                                             const oxvdb_tracker_options *options,
                                             uint32_t width);

/**
 * As `_level_set_` without `_masked`, blended by the alpha mask `mask` (a
 * float grid, sampled at each voxel, trilinearly where its transform differs):
 * `a = smoothstep((m - mask_min) / (mask_max - mask_min))`, swapped with
 * `1 - a` if `invert_mask`; each voxel becomes `(1 - a) old + a filtered` (the
 * offset adds `a` times the step), as OpenVDB's `LevelSetFilter` with a mask
 * and `setMaskRange` / `invertMask`. Fails also unless `mask_min < mask_max`.
 *
 * Ownership: borrows `grid` and `mask` for the call (they may be one grid:
 * the mask is then read as it was before the call). Threads: writes `grid`,
 * reads `mask`.
 */
oxvdb_status oxvdb_grid_f32_level_set_median_masked(oxvdb_grid_f32 *grid,
                                                    const oxvdb_tracker_options *options,
                                                    uint32_t width,
                                                    const oxvdb_grid_f32 *mask,
                                                    float mask_min,
                                                    float mask_max,
                                                    bool invert_mask);

/**
 *Gaussian flow: four mean-value flows of `width` (1 to 64), each tracked (OpenVDB's `LevelSetFilter::gaussian`).
 *
 * `options` (NULL: OpenVDB's defaults, HJWENO5, TVD-RK1, 3 iterations, trim all)
 * say how the tracking after each step renormalizes and trims. Fails with
 * OXVDB_STATUS_INVALID_ARGUMENT, changing nothing, unless `grid` has class
 * "level set", uniform voxels and a non-negative background, or for a width
 * out of range; unknown enum values in `options` fail with
 * OXVDB_STATUS_INVALID_ENUM.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`; runs on the
 * library's thread pool; the result is the same at any thread count.
 */
oxvdb_status oxvdb_grid_f32_level_set_gaussian(oxvdb_grid_f32 *grid,
                                               const oxvdb_tracker_options *options,
                                               uint32_t width);

/**
 * As `_level_set_` without `_masked`, blended by the alpha mask `mask` (a
 * float grid, sampled at each voxel, trilinearly where its transform differs):
 * `a = smoothstep((m - mask_min) / (mask_max - mask_min))`, swapped with
 * `1 - a` if `invert_mask`; each voxel becomes `(1 - a) old + a filtered` (the
 * offset adds `a` times the step), as OpenVDB's `LevelSetFilter` with a mask
 * and `setMaskRange` / `invertMask`. Fails also unless `mask_min < mask_max`.
 *
 * Ownership: borrows `grid` and `mask` for the call (they may be one grid:
 * the mask is then read as it was before the call). Threads: writes `grid`,
 * reads `mask`.
 */
oxvdb_status oxvdb_grid_f32_level_set_gaussian_masked(oxvdb_grid_f32 *grid,
                                                      const oxvdb_tracker_options *options,
                                                      uint32_t width,
                                                      const oxvdb_grid_f32 *mask,
                                                      float mask_min,
                                                      float mask_max,
                                                      bool invert_mask);

/**
 *Laplacian flow: one step `phi + dt lap(phi)`, `dt = dx^2 / 6`, then one track (OpenVDB's `LevelSetFilter::laplacian`).
 *
 * `options` (NULL: OpenVDB's defaults, HJWENO5, TVD-RK1, 3 iterations, trim all)
 * say how the tracking after each step renormalizes and trims. Fails with
 * OXVDB_STATUS_INVALID_ARGUMENT, changing nothing, unless `grid` has class
 * "level set", uniform voxels and a non-negative background, or for a width
 * out of range; unknown enum values in `options` fail with
 * OXVDB_STATUS_INVALID_ENUM.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`; runs on the
 * library's thread pool; the result is the same at any thread count.
 */
oxvdb_status oxvdb_grid_f32_level_set_laplacian(oxvdb_grid_f32 *grid,
                                                const oxvdb_tracker_options *options);

/**
 * As `_level_set_` without `_masked`, blended by the alpha mask `mask` (a
 * float grid, sampled at each voxel, trilinearly where its transform differs):
 * `a = smoothstep((m - mask_min) / (mask_max - mask_min))`, swapped with
 * `1 - a` if `invert_mask`; each voxel becomes `(1 - a) old + a filtered` (the
 * offset adds `a` times the step), as OpenVDB's `LevelSetFilter` with a mask
 * and `setMaskRange` / `invertMask`. Fails also unless `mask_min < mask_max`.
 *
 * Ownership: borrows `grid` and `mask` for the call (they may be one grid:
 * the mask is then read as it was before the call). Threads: writes `grid`,
 * reads `mask`.
 */
oxvdb_status oxvdb_grid_f32_level_set_laplacian_masked(oxvdb_grid_f32 *grid,
                                                       const oxvdb_tracker_options *options,
                                                       const oxvdb_grid_f32 *mask,
                                                       float mask_min,
                                                       float mask_max,
                                                       bool invert_mask);

/**
 *Mean-curvature flow: one step `phi + dt H |grad phi|`, `dt = dx^2 / 3`, then one track (OpenVDB's `LevelSetFilter::meanCurvature`).
 *
 * `options` (NULL: OpenVDB's defaults, HJWENO5, TVD-RK1, 3 iterations, trim all)
 * say how the tracking after each step renormalizes and trims. Fails with
 * OXVDB_STATUS_INVALID_ARGUMENT, changing nothing, unless `grid` has class
 * "level set", uniform voxels and a non-negative background, or for a width
 * out of range; unknown enum values in `options` fail with
 * OXVDB_STATUS_INVALID_ENUM.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`; runs on the
 * library's thread pool; the result is the same at any thread count.
 */
oxvdb_status oxvdb_grid_f32_level_set_mean_curvature(oxvdb_grid_f32 *grid,
                                                     const oxvdb_tracker_options *options);

/**
 * As `_level_set_` without `_masked`, blended by the alpha mask `mask` (a
 * float grid, sampled at each voxel, trilinearly where its transform differs):
 * `a = smoothstep((m - mask_min) / (mask_max - mask_min))`, swapped with
 * `1 - a` if `invert_mask`; each voxel becomes `(1 - a) old + a filtered` (the
 * offset adds `a` times the step), as OpenVDB's `LevelSetFilter` with a mask
 * and `setMaskRange` / `invertMask`. Fails also unless `mask_min < mask_max`.
 *
 * Ownership: borrows `grid` and `mask` for the call (they may be one grid:
 * the mask is then read as it was before the call). Threads: writes `grid`,
 * reads `mask`.
 */
oxvdb_status oxvdb_grid_f32_level_set_mean_curvature_masked(oxvdb_grid_f32 *grid,
                                                            const oxvdb_tracker_options *options,
                                                            const oxvdb_grid_f32 *mask,
                                                            float mask_min,
                                                            float mask_max,
                                                            bool invert_mask);

/**
 *Offsets the surface by `distance` world units in OpenVDB's sign convention: `distance` is added to the distance field, so a POSITIVE distance moves the surface INWARD (the solid shrinks) and a negative one grows it. Steps of at most half a voxel, each tracked (OpenVDB's `LevelSetFilter::offset`). Fails with OXVDB_STATUS_INVALID_ARGUMENT if `distance` is not finite or more than 500000 voxels.
 *
 * `options` (NULL: OpenVDB's defaults, HJWENO5, TVD-RK1, 3 iterations, trim all)
 * say how the tracking after each step renormalizes and trims. Fails with
 * OXVDB_STATUS_INVALID_ARGUMENT, changing nothing, unless `grid` has class
 * "level set", uniform voxels and a non-negative background, or for a width
 * out of range; unknown enum values in `options` fail with
 * OXVDB_STATUS_INVALID_ENUM.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`; runs on the
 * library's thread pool; the result is the same at any thread count.
 */
oxvdb_status oxvdb_grid_f32_level_set_offset(oxvdb_grid_f32 *grid,
                                             const oxvdb_tracker_options *options,
                                             float distance);

/**
 * As `_level_set_` without `_masked`, blended by the alpha mask `mask` (a
 * float grid, sampled at each voxel, trilinearly where its transform differs):
 * `a = smoothstep((m - mask_min) / (mask_max - mask_min))`, swapped with
 * `1 - a` if `invert_mask`; each voxel becomes `(1 - a) old + a filtered` (the
 * offset adds `a` times the step), as OpenVDB's `LevelSetFilter` with a mask
 * and `setMaskRange` / `invertMask`. Fails also unless `mask_min < mask_max`.
 *
 * Ownership: borrows `grid` and `mask` for the call (they may be one grid:
 * the mask is then read as it was before the call). Threads: writes `grid`,
 * reads `mask`.
 */
oxvdb_status oxvdb_grid_f32_level_set_offset_masked(oxvdb_grid_f32 *grid,
                                                    const oxvdb_tracker_options *options,
                                                    float distance,
                                                    const oxvdb_grid_f32 *mask,
                                                    float mask_min,
                                                    float mask_max,
                                                    bool invert_mask);

/**
 *`iterations` (1 to 10000) box filters (the mean of `2 width + 1` values along x, then z, then y), OpenVDB's `Filter::mean`, of width `width` (1 to 64 voxels), over the active voxels of `grid`'s leaves; tiles are left alone, the stencils read inactive values, tiles and the background. Works on any float or double grid (no level-set class needed). Fails with OXVDB_STATUS_INVALID_ARGUMENT, changing nothing, for a width or iteration count out of range.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`; runs on the
 * library's thread pool; the result is the same at any thread count.
 */
oxvdb_status oxvdb_grid_f32_filter_mean(oxvdb_grid_f32 *grid,
                                        uint32_t width,
                                        uint32_t iterations);

/**
 * As `_filter_` without `_masked`, blended by the alpha mask `mask` as the
 * `_level_set_..._masked` calls are (OpenVDB's `Filter` with a mask,
 * `setMaskRange` and `invertMask`). Fails also unless `mask_min < mask_max`.
 *
 * Ownership: borrows `grid` and `mask` for the call (they may be one grid:
 * the mask is then read as it was before the call). Threads: writes `grid`,
 * reads `mask`.
 */
oxvdb_status oxvdb_grid_f32_filter_mean_masked(oxvdb_grid_f32 *grid,
                                               uint32_t width,
                                               uint32_t iterations,
                                               const oxvdb_grid_f32 *mask,
                                               float mask_min,
                                               float mask_max,
                                               bool invert_mask);

/**
 *`iterations` (1 to 10000) median filters (the median of the `(2 width + 1)^3` values around each voxel), OpenVDB's `Filter::median`, of width `width` (1 to 64 voxels), over the active voxels of `grid`'s leaves; tiles are left alone, the stencils read inactive values, tiles and the background. Works on any float or double grid (no level-set class needed). Fails with OXVDB_STATUS_INVALID_ARGUMENT, changing nothing, for a width or iteration count out of range.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`; runs on the
 * library's thread pool; the result is the same at any thread count.
 */
oxvdb_status oxvdb_grid_f32_filter_median(oxvdb_grid_f32 *grid,
                                          uint32_t width,
                                          uint32_t iterations);

/**
 * As `_filter_` without `_masked`, blended by the alpha mask `mask` as the
 * `_level_set_..._masked` calls are (OpenVDB's `Filter` with a mask,
 * `setMaskRange` and `invertMask`). Fails also unless `mask_min < mask_max`.
 *
 * Ownership: borrows `grid` and `mask` for the call (they may be one grid:
 * the mask is then read as it was before the call). Threads: writes `grid`,
 * reads `mask`.
 */
oxvdb_status oxvdb_grid_f32_filter_median_masked(oxvdb_grid_f32 *grid,
                                                 uint32_t width,
                                                 uint32_t iterations,
                                                 const oxvdb_grid_f32 *mask,
                                                 float mask_min,
                                                 float mask_max,
                                                 bool invert_mask);

/**
 *`iterations` (1 to 10000) Gaussian filters (each four box filters), OpenVDB's `Filter::gaussian`, of width `width` (1 to 64 voxels), over the active voxels of `grid`'s leaves; tiles are left alone, the stencils read inactive values, tiles and the background. Works on any float or double grid (no level-set class needed). Fails with OXVDB_STATUS_INVALID_ARGUMENT, changing nothing, for a width or iteration count out of range.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`; runs on the
 * library's thread pool; the result is the same at any thread count.
 */
oxvdb_status oxvdb_grid_f32_filter_gaussian(oxvdb_grid_f32 *grid,
                                            uint32_t width,
                                            uint32_t iterations);

/**
 * As `_filter_` without `_masked`, blended by the alpha mask `mask` as the
 * `_level_set_..._masked` calls are (OpenVDB's `Filter` with a mask,
 * `setMaskRange` and `invertMask`). Fails also unless `mask_min < mask_max`.
 *
 * Ownership: borrows `grid` and `mask` for the call (they may be one grid:
 * the mask is then read as it was before the call). Threads: writes `grid`,
 * reads `mask`.
 */
oxvdb_status oxvdb_grid_f32_filter_gaussian_masked(oxvdb_grid_f32 *grid,
                                                   uint32_t width,
                                                   uint32_t iterations,
                                                   const oxvdb_grid_f32 *mask,
                                                   float mask_min,
                                                   float mask_max,
                                                   bool invert_mask);

/**
 *Mean-value flow: the mean of `2 width + 1` values along x, then z, then y (width 1 to 64 voxels), then one track (OpenVDB's `LevelSetFilter::mean`).
 *
 * `options` (NULL: OpenVDB's defaults, HJWENO5, TVD-RK1, 3 iterations, trim all)
 * say how the tracking after each step renormalizes and trims. Fails with
 * OXVDB_STATUS_INVALID_ARGUMENT, changing nothing, unless `grid` has class
 * "level set", uniform voxels and a non-negative background, or for a width
 * out of range; unknown enum values in `options` fail with
 * OXVDB_STATUS_INVALID_ENUM.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`; runs on the
 * library's thread pool; the result is the same at any thread count.
 */
oxvdb_status oxvdb_grid_f64_level_set_mean(oxvdb_grid_f64 *grid,
                                           const oxvdb_tracker_options *options,
                                           uint32_t width);

/**
 * As `_level_set_` without `_masked`, blended by the alpha mask `mask` (a
 * float grid, sampled at each voxel, trilinearly where its transform differs):
 * `a = smoothstep((m - mask_min) / (mask_max - mask_min))`, swapped with
 * `1 - a` if `invert_mask`; each voxel becomes `(1 - a) old + a filtered` (the
 * offset adds `a` times the step), as OpenVDB's `LevelSetFilter` with a mask
 * and `setMaskRange` / `invertMask`. Fails also unless `mask_min < mask_max`.
 *
 * Ownership: borrows `grid` and `mask` for the call (they may be one grid:
 * the mask is then read as it was before the call). Threads: writes `grid`,
 * reads `mask`.
 */
oxvdb_status oxvdb_grid_f64_level_set_mean_masked(oxvdb_grid_f64 *grid,
                                                  const oxvdb_tracker_options *options,
                                                  uint32_t width,
                                                  const oxvdb_grid_f32 *mask,
                                                  float mask_min,
                                                  float mask_max,
                                                  bool invert_mask);

/**
 *Median-value flow: the median of the `(2 width + 1)^3` values around each voxel (width 1 to 64), then one track (OpenVDB's `LevelSetFilter::median`).
 *
 * `options` (NULL: OpenVDB's defaults, HJWENO5, TVD-RK1, 3 iterations, trim all)
 * say how the tracking after each step renormalizes and trims. Fails with
 * OXVDB_STATUS_INVALID_ARGUMENT, changing nothing, unless `grid` has class
 * "level set", uniform voxels and a non-negative background, or for a width
 * out of range; unknown enum values in `options` fail with
 * OXVDB_STATUS_INVALID_ENUM.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`; runs on the
 * library's thread pool; the result is the same at any thread count.
 */
oxvdb_status oxvdb_grid_f64_level_set_median(oxvdb_grid_f64 *grid,
                                             const oxvdb_tracker_options *options,
                                             uint32_t width);

/**
 * As `_level_set_` without `_masked`, blended by the alpha mask `mask` (a
 * float grid, sampled at each voxel, trilinearly where its transform differs):
 * `a = smoothstep((m - mask_min) / (mask_max - mask_min))`, swapped with
 * `1 - a` if `invert_mask`; each voxel becomes `(1 - a) old + a filtered` (the
 * offset adds `a` times the step), as OpenVDB's `LevelSetFilter` with a mask
 * and `setMaskRange` / `invertMask`. Fails also unless `mask_min < mask_max`.
 *
 * Ownership: borrows `grid` and `mask` for the call (they may be one grid:
 * the mask is then read as it was before the call). Threads: writes `grid`,
 * reads `mask`.
 */
oxvdb_status oxvdb_grid_f64_level_set_median_masked(oxvdb_grid_f64 *grid,
                                                    const oxvdb_tracker_options *options,
                                                    uint32_t width,
                                                    const oxvdb_grid_f32 *mask,
                                                    float mask_min,
                                                    float mask_max,
                                                    bool invert_mask);

/**
 *Gaussian flow: four mean-value flows of `width` (1 to 64), each tracked (OpenVDB's `LevelSetFilter::gaussian`).
 *
 * `options` (NULL: OpenVDB's defaults, HJWENO5, TVD-RK1, 3 iterations, trim all)
 * say how the tracking after each step renormalizes and trims. Fails with
 * OXVDB_STATUS_INVALID_ARGUMENT, changing nothing, unless `grid` has class
 * "level set", uniform voxels and a non-negative background, or for a width
 * out of range; unknown enum values in `options` fail with
 * OXVDB_STATUS_INVALID_ENUM.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`; runs on the
 * library's thread pool; the result is the same at any thread count.
 */
oxvdb_status oxvdb_grid_f64_level_set_gaussian(oxvdb_grid_f64 *grid,
                                               const oxvdb_tracker_options *options,
                                               uint32_t width);

/**
 * As `_level_set_` without `_masked`, blended by the alpha mask `mask` (a
 * float grid, sampled at each voxel, trilinearly where its transform differs):
 * `a = smoothstep((m - mask_min) / (mask_max - mask_min))`, swapped with
 * `1 - a` if `invert_mask`; each voxel becomes `(1 - a) old + a filtered` (the
 * offset adds `a` times the step), as OpenVDB's `LevelSetFilter` with a mask
 * and `setMaskRange` / `invertMask`. Fails also unless `mask_min < mask_max`.
 *
 * Ownership: borrows `grid` and `mask` for the call (they may be one grid:
 * the mask is then read as it was before the call). Threads: writes `grid`,
 * reads `mask`.
 */
oxvdb_status oxvdb_grid_f64_level_set_gaussian_masked(oxvdb_grid_f64 *grid,
                                                      const oxvdb_tracker_options *options,
                                                      uint32_t width,
                                                      const oxvdb_grid_f32 *mask,
                                                      float mask_min,
                                                      float mask_max,
                                                      bool invert_mask);

/**
 *Laplacian flow: one step `phi + dt lap(phi)`, `dt = dx^2 / 6`, then one track (OpenVDB's `LevelSetFilter::laplacian`).
 *
 * `options` (NULL: OpenVDB's defaults, HJWENO5, TVD-RK1, 3 iterations, trim all)
 * say how the tracking after each step renormalizes and trims. Fails with
 * OXVDB_STATUS_INVALID_ARGUMENT, changing nothing, unless `grid` has class
 * "level set", uniform voxels and a non-negative background, or for a width
 * out of range; unknown enum values in `options` fail with
 * OXVDB_STATUS_INVALID_ENUM.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`; runs on the
 * library's thread pool; the result is the same at any thread count.
 */
oxvdb_status oxvdb_grid_f64_level_set_laplacian(oxvdb_grid_f64 *grid,
                                                const oxvdb_tracker_options *options);

/**
 * As `_level_set_` without `_masked`, blended by the alpha mask `mask` (a
 * float grid, sampled at each voxel, trilinearly where its transform differs):
 * `a = smoothstep((m - mask_min) / (mask_max - mask_min))`, swapped with
 * `1 - a` if `invert_mask`; each voxel becomes `(1 - a) old + a filtered` (the
 * offset adds `a` times the step), as OpenVDB's `LevelSetFilter` with a mask
 * and `setMaskRange` / `invertMask`. Fails also unless `mask_min < mask_max`.
 *
 * Ownership: borrows `grid` and `mask` for the call (they may be one grid:
 * the mask is then read as it was before the call). Threads: writes `grid`,
 * reads `mask`.
 */
oxvdb_status oxvdb_grid_f64_level_set_laplacian_masked(oxvdb_grid_f64 *grid,
                                                       const oxvdb_tracker_options *options,
                                                       const oxvdb_grid_f32 *mask,
                                                       float mask_min,
                                                       float mask_max,
                                                       bool invert_mask);

/**
 *Mean-curvature flow: one step `phi + dt H |grad phi|`, `dt = dx^2 / 3`, then one track (OpenVDB's `LevelSetFilter::meanCurvature`).
 *
 * `options` (NULL: OpenVDB's defaults, HJWENO5, TVD-RK1, 3 iterations, trim all)
 * say how the tracking after each step renormalizes and trims. Fails with
 * OXVDB_STATUS_INVALID_ARGUMENT, changing nothing, unless `grid` has class
 * "level set", uniform voxels and a non-negative background, or for a width
 * out of range; unknown enum values in `options` fail with
 * OXVDB_STATUS_INVALID_ENUM.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`; runs on the
 * library's thread pool; the result is the same at any thread count.
 */
oxvdb_status oxvdb_grid_f64_level_set_mean_curvature(oxvdb_grid_f64 *grid,
                                                     const oxvdb_tracker_options *options);

/**
 * As `_level_set_` without `_masked`, blended by the alpha mask `mask` (a
 * float grid, sampled at each voxel, trilinearly where its transform differs):
 * `a = smoothstep((m - mask_min) / (mask_max - mask_min))`, swapped with
 * `1 - a` if `invert_mask`; each voxel becomes `(1 - a) old + a filtered` (the
 * offset adds `a` times the step), as OpenVDB's `LevelSetFilter` with a mask
 * and `setMaskRange` / `invertMask`. Fails also unless `mask_min < mask_max`.
 *
 * Ownership: borrows `grid` and `mask` for the call (they may be one grid:
 * the mask is then read as it was before the call). Threads: writes `grid`,
 * reads `mask`.
 */
oxvdb_status oxvdb_grid_f64_level_set_mean_curvature_masked(oxvdb_grid_f64 *grid,
                                                            const oxvdb_tracker_options *options,
                                                            const oxvdb_grid_f32 *mask,
                                                            float mask_min,
                                                            float mask_max,
                                                            bool invert_mask);

/**
 *Offsets the surface by `distance` world units in OpenVDB's sign convention: `distance` is added to the distance field, so a POSITIVE distance moves the surface INWARD (the solid shrinks) and a negative one grows it. Steps of at most half a voxel, each tracked (OpenVDB's `LevelSetFilter::offset`). Fails with OXVDB_STATUS_INVALID_ARGUMENT if `distance` is not finite or more than 500000 voxels.
 *
 * `options` (NULL: OpenVDB's defaults, HJWENO5, TVD-RK1, 3 iterations, trim all)
 * say how the tracking after each step renormalizes and trims. Fails with
 * OXVDB_STATUS_INVALID_ARGUMENT, changing nothing, unless `grid` has class
 * "level set", uniform voxels and a non-negative background, or for a width
 * out of range; unknown enum values in `options` fail with
 * OXVDB_STATUS_INVALID_ENUM.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`; runs on the
 * library's thread pool; the result is the same at any thread count.
 */
oxvdb_status oxvdb_grid_f64_level_set_offset(oxvdb_grid_f64 *grid,
                                             const oxvdb_tracker_options *options,
                                             double distance);

/**
 * As `_level_set_` without `_masked`, blended by the alpha mask `mask` (a
 * float grid, sampled at each voxel, trilinearly where its transform differs):
 * `a = smoothstep((m - mask_min) / (mask_max - mask_min))`, swapped with
 * `1 - a` if `invert_mask`; each voxel becomes `(1 - a) old + a filtered` (the
 * offset adds `a` times the step), as OpenVDB's `LevelSetFilter` with a mask
 * and `setMaskRange` / `invertMask`. Fails also unless `mask_min < mask_max`.
 *
 * Ownership: borrows `grid` and `mask` for the call (they may be one grid:
 * the mask is then read as it was before the call). Threads: writes `grid`,
 * reads `mask`.
 */
oxvdb_status oxvdb_grid_f64_level_set_offset_masked(oxvdb_grid_f64 *grid,
                                                    const oxvdb_tracker_options *options,
                                                    double distance,
                                                    const oxvdb_grid_f32 *mask,
                                                    float mask_min,
                                                    float mask_max,
                                                    bool invert_mask);

/**
 *`iterations` (1 to 10000) box filters (the mean of `2 width + 1` values along x, then z, then y), OpenVDB's `Filter::mean`, of width `width` (1 to 64 voxels), over the active voxels of `grid`'s leaves; tiles are left alone, the stencils read inactive values, tiles and the background. Works on any float or double grid (no level-set class needed). Fails with OXVDB_STATUS_INVALID_ARGUMENT, changing nothing, for a width or iteration count out of range.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`; runs on the
 * library's thread pool; the result is the same at any thread count.
 */
oxvdb_status oxvdb_grid_f64_filter_mean(oxvdb_grid_f64 *grid,
                                        uint32_t width,
                                        uint32_t iterations);

/**
 * As `_filter_` without `_masked`, blended by the alpha mask `mask` as the
 * `_level_set_..._masked` calls are (OpenVDB's `Filter` with a mask,
 * `setMaskRange` and `invertMask`). Fails also unless `mask_min < mask_max`.
 *
 * Ownership: borrows `grid` and `mask` for the call (they may be one grid:
 * the mask is then read as it was before the call). Threads: writes `grid`,
 * reads `mask`.
 */
oxvdb_status oxvdb_grid_f64_filter_mean_masked(oxvdb_grid_f64 *grid,
                                               uint32_t width,
                                               uint32_t iterations,
                                               const oxvdb_grid_f32 *mask,
                                               float mask_min,
                                               float mask_max,
                                               bool invert_mask);

/**
 *`iterations` (1 to 10000) median filters (the median of the `(2 width + 1)^3` values around each voxel), OpenVDB's `Filter::median`, of width `width` (1 to 64 voxels), over the active voxels of `grid`'s leaves; tiles are left alone, the stencils read inactive values, tiles and the background. Works on any float or double grid (no level-set class needed). Fails with OXVDB_STATUS_INVALID_ARGUMENT, changing nothing, for a width or iteration count out of range.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`; runs on the
 * library's thread pool; the result is the same at any thread count.
 */
oxvdb_status oxvdb_grid_f64_filter_median(oxvdb_grid_f64 *grid,
                                          uint32_t width,
                                          uint32_t iterations);

/**
 * As `_filter_` without `_masked`, blended by the alpha mask `mask` as the
 * `_level_set_..._masked` calls are (OpenVDB's `Filter` with a mask,
 * `setMaskRange` and `invertMask`). Fails also unless `mask_min < mask_max`.
 *
 * Ownership: borrows `grid` and `mask` for the call (they may be one grid:
 * the mask is then read as it was before the call). Threads: writes `grid`,
 * reads `mask`.
 */
oxvdb_status oxvdb_grid_f64_filter_median_masked(oxvdb_grid_f64 *grid,
                                                 uint32_t width,
                                                 uint32_t iterations,
                                                 const oxvdb_grid_f32 *mask,
                                                 float mask_min,
                                                 float mask_max,
                                                 bool invert_mask);

/**
 *`iterations` (1 to 10000) Gaussian filters (each four box filters), OpenVDB's `Filter::gaussian`, of width `width` (1 to 64 voxels), over the active voxels of `grid`'s leaves; tiles are left alone, the stencils read inactive values, tiles and the background. Works on any float or double grid (no level-set class needed). Fails with OXVDB_STATUS_INVALID_ARGUMENT, changing nothing, for a width or iteration count out of range.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`; runs on the
 * library's thread pool; the result is the same at any thread count.
 */
oxvdb_status oxvdb_grid_f64_filter_gaussian(oxvdb_grid_f64 *grid,
                                            uint32_t width,
                                            uint32_t iterations);

/**
 * As `_filter_` without `_masked`, blended by the alpha mask `mask` as the
 * `_level_set_..._masked` calls are (OpenVDB's `Filter` with a mask,
 * `setMaskRange` and `invertMask`). Fails also unless `mask_min < mask_max`.
 *
 * Ownership: borrows `grid` and `mask` for the call (they may be one grid:
 * the mask is then read as it was before the call). Threads: writes `grid`,
 * reads `mask`.
 */
oxvdb_status oxvdb_grid_f64_filter_gaussian_masked(oxvdb_grid_f64 *grid,
                                                   uint32_t width,
                                                   uint32_t iterations,
                                                   const oxvdb_grid_f32 *mask,
                                                   float mask_min,
                                                   float mask_max,
                                                   bool invert_mask);

/**
 * Measures the `f32` level set `grid` (OpenVDB's `tools::LevelSetMeasure`):
 * area, volume, mean and Gaussian curvatures, Euler characteristic and genus,
 * with OpenVDB's smeared Dirac delta of half width 1.5 voxels over the active
 * leaf voxels (active tiles are ignored). `world_space`: world units (area
 * times voxel size^2, volume times voxel size^3, total mean curvature times
 * voxel size), else index units. The same bits at any thread count. Fails with
 * OXVDB_STATUS_INVALID_ARGUMENT if the voxels are not uniform, the grid class is
 * not "level set" or the grid is empty.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`; runs on the
 * library's thread pool.
 */
oxvdb_status oxvdb_grid_f32_level_set_measure(const oxvdb_grid_f32 *grid,
                                              bool world_space,
                                              oxvdb_level_set_measures *measures_out);

/**
 * The area and volume of the `f32` level set `grid` alone, as
 * `_level_set_measure` computes them (OpenVDB's `levelSetArea` and
 * `levelSetVolume` in one pass), without its second pass over the leaves for the
 * curvatures. Fails as `_level_set_measure` does.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`; runs on the
 * library's thread pool.
 */
oxvdb_status oxvdb_grid_f32_level_set_area_volume(const oxvdb_grid_f32 *grid,
                                                  bool world_space,
                                                  double *area_out,
                                                  double *volume_out);

/**
 * Measures the `f64` level set `grid` (OpenVDB's `tools::LevelSetMeasure`):
 * area, volume, mean and Gaussian curvatures, Euler characteristic and genus,
 * with OpenVDB's smeared Dirac delta of half width 1.5 voxels over the active
 * leaf voxels (active tiles are ignored). `world_space`: world units (area
 * times voxel size^2, volume times voxel size^3, total mean curvature times
 * voxel size), else index units. The same bits at any thread count. Fails with
 * OXVDB_STATUS_INVALID_ARGUMENT if the voxels are not uniform, the grid class is
 * not "level set" or the grid is empty.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`; runs on the
 * library's thread pool.
 */
oxvdb_status oxvdb_grid_f64_level_set_measure(const oxvdb_grid_f64 *grid,
                                              bool world_space,
                                              oxvdb_level_set_measures *measures_out);

/**
 * The area and volume of the `f64` level set `grid` alone, as
 * `_level_set_measure` computes them (OpenVDB's `levelSetArea` and
 * `levelSetVolume` in one pass), without its second pass over the leaves for the
 * curvatures. Fails as `_level_set_measure` does.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`; runs on the
 * library's thread pool.
 */
oxvdb_status oxvdb_grid_f64_level_set_area_volume(const oxvdb_grid_f64 *grid,
                                                  bool world_space,
                                                  double *area_out,
                                                  double *volume_out);

/**
 * Writes OpenVDB's tracker defaults (HJWENO5, TVD-RK1, 3 iterations, trim all) to
 * `*options_out`.
 *
 * Ownership: writes the caller's struct. Threads: any thread.
 */
oxvdb_status oxvdb_tracker_options_default(oxvdb_tracker_options *options_out);

/**
 * Renormalizes the level set `grid` toward a signed distance field: `iterations`
 * pseudo-time steps of `phi_t + S(phi) (|grad phi| - 1) = 0` with the options'
 * schemes at every active voxel (OpenVDB's `LevelSetTracker::normalize`).
 * Nothing is trimmed. Fails with OXVDB_STATUS_INVALID_ARGUMENT unless `grid` has
 * class "level set", uniform voxels and a non-negative background; unknown enum
 * values fail with OXVDB_STATUS_INVALID_ENUM.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`; runs on the
 * library's thread pool; the result is the same at any thread count.
 */
oxvdb_status oxvdb_grid_f32_level_set_normalize(oxvdb_grid_f32 *grid,
                                                const oxvdb_tracker_options *options);

/**
 * As `_level_set_normalize`, but only at the active voxels of `mask`'s leaves
 * (whatever their state in `grid`; the mask's tiles count for nothing), as
 * OpenVDB's `LevelSetTracker::normalize(mask)`.
 *
 * Ownership: borrows `grid` and `mask` for the call. Threads: writes `grid`,
 * reads `mask`.
 */
oxvdb_status oxvdb_grid_f32_level_set_normalize_masked(oxvdb_grid_f32 *grid,
                                                       const oxvdb_tracker_options *options,
                                                       const oxvdb_grid_mask *mask);

/**
 * Turns off the active voxels outside the band as `options->trim` says (at or
 * below -background, at or above background, or both), setting them to
 * -+background, then prunes the level set (OpenVDB's `LevelSetTracker::prune`).
 * Fails as `_level_set_normalize`.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_f32_level_set_trim(oxvdb_grid_f32 *grid,
                                           const oxvdb_tracker_options *options);

/**
 * One step of interface tracking: dilates the active voxels by one face
 * neighbour, renormalizes and trims (OpenVDB's `LevelSetTracker::track`, what
 * level-set tools run after moving the surface). Fails as
 * `_level_set_normalize`.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`; runs on the
 * library's thread pool; the result is the same at any thread count.
 */
oxvdb_status oxvdb_grid_f32_level_set_track(oxvdb_grid_f32 *grid,
                                            const oxvdb_tracker_options *options);

/**
 * Widens the band by `voxels` (at most 1000): per voxel, one face-neighbour
 * dilation, the background raised by one voxel size (inactive values follow
 * by sign) and the new voxels renormalized with the options (not at all with 0
 * iterations: they keep their old inactive values), as OpenVDB's
 * `LevelSetTracker::dilate`. Fails as `_level_set_normalize`.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_f32_level_set_dilate(oxvdb_grid_f32 *grid,
                                             const oxvdb_tracker_options *options,
                                             uint32_t voxels);

/**
 * Narrows the band by `voxels` (at most 1000): face-neighbour erosion, level-set
 * pruning and the background lowered by `voxels` voxel sizes (OpenVDB's
 * `LevelSetTracker::erode`). Fails as `_level_set_normalize`, and with
 * OXVDB_STATUS_INVALID_ARGUMENT, changing nothing, if the band is not wider
 * than `voxels`.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_f32_level_set_erode(oxvdb_grid_f32 *grid,
                                            const oxvdb_tracker_options *options,
                                            uint32_t voxels);

/**
 * Dilates or erodes the band to `half_width` voxels (1 to 1000; the current
 * width `background / voxel size` rounded down), as OpenVDB's
 * `LevelSetTracker::resize`; `*changed_out` (may be NULL) says whether it
 * changed. Fails as `_level_set_normalize`.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_f32_level_set_resize(oxvdb_grid_f32 *grid,
                                             const oxvdb_tracker_options *options,
                                             uint32_t half_width,
                                             bool *changed_out);

/**
 * Renormalizes the level set `grid` toward a signed distance field: `iterations`
 * pseudo-time steps of `phi_t + S(phi) (|grad phi| - 1) = 0` with the options'
 * schemes at every active voxel (OpenVDB's `LevelSetTracker::normalize`).
 * Nothing is trimmed. Fails with OXVDB_STATUS_INVALID_ARGUMENT unless `grid` has
 * class "level set", uniform voxels and a non-negative background; unknown enum
 * values fail with OXVDB_STATUS_INVALID_ENUM.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`; runs on the
 * library's thread pool; the result is the same at any thread count.
 */
oxvdb_status oxvdb_grid_f64_level_set_normalize(oxvdb_grid_f64 *grid,
                                                const oxvdb_tracker_options *options);

/**
 * As `_level_set_normalize`, but only at the active voxels of `mask`'s leaves
 * (whatever their state in `grid`; the mask's tiles count for nothing), as
 * OpenVDB's `LevelSetTracker::normalize(mask)`.
 *
 * Ownership: borrows `grid` and `mask` for the call. Threads: writes `grid`,
 * reads `mask`.
 */
oxvdb_status oxvdb_grid_f64_level_set_normalize_masked(oxvdb_grid_f64 *grid,
                                                       const oxvdb_tracker_options *options,
                                                       const oxvdb_grid_mask *mask);

/**
 * Turns off the active voxels outside the band as `options->trim` says (at or
 * below -background, at or above background, or both), setting them to
 * -+background, then prunes the level set (OpenVDB's `LevelSetTracker::prune`).
 * Fails as `_level_set_normalize`.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_f64_level_set_trim(oxvdb_grid_f64 *grid,
                                           const oxvdb_tracker_options *options);

/**
 * One step of interface tracking: dilates the active voxels by one face
 * neighbour, renormalizes and trims (OpenVDB's `LevelSetTracker::track`, what
 * level-set tools run after moving the surface). Fails as
 * `_level_set_normalize`.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`; runs on the
 * library's thread pool; the result is the same at any thread count.
 */
oxvdb_status oxvdb_grid_f64_level_set_track(oxvdb_grid_f64 *grid,
                                            const oxvdb_tracker_options *options);

/**
 * Widens the band by `voxels` (at most 1000): per voxel, one face-neighbour
 * dilation, the background raised by one voxel size (inactive values follow
 * by sign) and the new voxels renormalized with the options (not at all with 0
 * iterations: they keep their old inactive values), as OpenVDB's
 * `LevelSetTracker::dilate`. Fails as `_level_set_normalize`.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_f64_level_set_dilate(oxvdb_grid_f64 *grid,
                                             const oxvdb_tracker_options *options,
                                             uint32_t voxels);

/**
 * Narrows the band by `voxels` (at most 1000): face-neighbour erosion, level-set
 * pruning and the background lowered by `voxels` voxel sizes (OpenVDB's
 * `LevelSetTracker::erode`). Fails as `_level_set_normalize`, and with
 * OXVDB_STATUS_INVALID_ARGUMENT, changing nothing, if the band is not wider
 * than `voxels`.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_f64_level_set_erode(oxvdb_grid_f64 *grid,
                                            const oxvdb_tracker_options *options,
                                            uint32_t voxels);

/**
 * Dilates or erodes the band to `half_width` voxels (1 to 1000; the current
 * width `background / voxel size` rounded down), as OpenVDB's
 * `LevelSetTracker::resize`; `*changed_out` (may be NULL) says whether it
 * changed. Fails as `_level_set_normalize`.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`.
 */
oxvdb_status oxvdb_grid_f64_level_set_resize(oxvdb_grid_f64 *grid,
                                             const oxvdb_tracker_options *options,
                                             uint32_t half_width,
                                             bool *changed_out);

/**
 * Writes the defaults to `*options_out`.
 *
 * Ownership: writes the caller's struct. Threads: any thread.
 */
oxvdb_status oxvdb_mesh_to_volume_options_default(oxvdb_mesh_to_volume_options *options_out);

/**
 * Converts a mesh into a `f32` narrow-band level set (or, with
 * `unsigned_distance`, an unsigned distance field) on a linear transform of
 * `voxel_size` (OpenVDB's `meshToLevelSet` / `meshToSignedDistanceField` /
 * `meshToUnsignedDistanceField`): `points` in world space, triangles `tris` and
 * quads `quads` (a quad (a, b, c, d) is the triangles (a, b, c), (a, d, c)) as
 * indices into `points`; any polygon orientation. Active signed distances
 * (world units, negative inside) within the band widths, inactive values and
 * tiles the background `exterior_width * voxel_size` outside and minus the
 * interior width inside, class "level set". Fails with
 * OXVDB_STATUS_INVALID_ARGUMENT for a mesh without faces, an index out of
 * range, a NaN or infinite coordinate, a voxel size that is not positive and
 * finite, or a bad width; OXVDB_STATUS_INVALID_ENUM for an unknown sign mode.
 * NULL `options`: the defaults; an array may be NULL when its count is 0.
 *
 * Ownership: borrows the arrays for the call; `*grid_out` is a new handle owned
 * by the caller (free it with `_free`). Threads: may run on any thread; runs on
 * the library's thread pool; the result does not depend on the thread count.
 */
oxvdb_status oxvdb_mesh_to_level_set_f32(const float (*points)[3],
                                         size_t n_points,
                                         const uint32_t (*tris)[3],
                                         size_t n_tris,
                                         const uint32_t (*quads)[4],
                                         size_t n_quads,
                                         double voxel_size,
                                         const oxvdb_mesh_to_volume_options *options,
                                         oxvdb_grid_f32 **grid_out);

/**
 * As `oxvdb_mesh_to_level_set_f32`, and also the closest-primitive grid
 * (OpenVDB's `polygonIndexGrid`): at each voxel of the band before trimming,
 * the index of the nearest primitive, triangles first (0 to n_tris - 1), then
 * quads; background -1, the same transform. On a tie the smaller index.
 *
 * Ownership: borrows the arrays for the call; `*grid_out` and `*index_out` are
 * new handles owned by the caller, both written on success only. Threads: as
 * `oxvdb_mesh_to_level_set_*`.
 */
oxvdb_status oxvdb_mesh_to_level_set_index_f32(const float (*points)[3],
                                               size_t n_points,
                                               const uint32_t (*tris)[3],
                                               size_t n_tris,
                                               const uint32_t (*quads)[4],
                                               size_t n_quads,
                                               double voxel_size,
                                               const oxvdb_mesh_to_volume_options *options,
                                               oxvdb_grid_f32 **grid_out,
                                               oxvdb_grid_i32 **index_out);

/**
 * Converts a mesh into a `f64` narrow-band level set (or, with
 * `unsigned_distance`, an unsigned distance field) on a linear transform of
 * `voxel_size` (OpenVDB's `meshToLevelSet` / `meshToSignedDistanceField` /
 * `meshToUnsignedDistanceField`): `points` in world space, triangles `tris` and
 * quads `quads` (a quad (a, b, c, d) is the triangles (a, b, c), (a, d, c)) as
 * indices into `points`; any polygon orientation. Active signed distances
 * (world units, negative inside) within the band widths, inactive values and
 * tiles the background `exterior_width * voxel_size` outside and minus the
 * interior width inside, class "level set". Fails with
 * OXVDB_STATUS_INVALID_ARGUMENT for a mesh without faces, an index out of
 * range, a NaN or infinite coordinate, a voxel size that is not positive and
 * finite, or a bad width; OXVDB_STATUS_INVALID_ENUM for an unknown sign mode.
 * NULL `options`: the defaults; an array may be NULL when its count is 0.
 *
 * Ownership: borrows the arrays for the call; `*grid_out` is a new handle owned
 * by the caller (free it with `_free`). Threads: may run on any thread; runs on
 * the library's thread pool; the result does not depend on the thread count.
 */
oxvdb_status oxvdb_mesh_to_level_set_f64(const float (*points)[3],
                                         size_t n_points,
                                         const uint32_t (*tris)[3],
                                         size_t n_tris,
                                         const uint32_t (*quads)[4],
                                         size_t n_quads,
                                         double voxel_size,
                                         const oxvdb_mesh_to_volume_options *options,
                                         oxvdb_grid_f64 **grid_out);

/**
 * As `oxvdb_mesh_to_level_set_f64`, and also the closest-primitive grid
 * (OpenVDB's `polygonIndexGrid`): at each voxel of the band before trimming,
 * the index of the nearest primitive, triangles first (0 to n_tris - 1), then
 * quads; background -1, the same transform. On a tie the smaller index.
 *
 * Ownership: borrows the arrays for the call; `*grid_out` and `*index_out` are
 * new handles owned by the caller, both written on success only. Threads: as
 * `oxvdb_mesh_to_level_set_*`.
 */
oxvdb_status oxvdb_mesh_to_level_set_index_f64(const float (*points)[3],
                                               size_t n_points,
                                               const uint32_t (*tris)[3],
                                               size_t n_tris,
                                               const uint32_t (*quads)[4],
                                               size_t n_quads,
                                               double voxel_size,
                                               const oxvdb_mesh_to_volume_options *options,
                                               oxvdb_grid_f64 **grid_out,
                                               oxvdb_grid_i32 **index_out);

/**
 * The int64 value of metadata `key`: OXVDB_STATUS_NOT_FOUND
 * if there is none, OXVDB_STATUS_TYPE_MISMATCH if it has another type (see
 * `oxvdb_meta_type` for the widening reads).
 *
 * Ownership: borrows `grid` and `key` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f32_meta_get_int64(const oxvdb_grid_f32 *grid,
                                           const char *key,
                                           int64_t *value_out);

/**
 * The double value of metadata `key`: OXVDB_STATUS_NOT_FOUND
 * if there is none, OXVDB_STATUS_TYPE_MISMATCH if it has another type (see
 * `oxvdb_meta_type` for the widening reads).
 *
 * Ownership: borrows `grid` and `key` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f32_meta_get_double(const oxvdb_grid_f32 *grid,
                                            const char *key,
                                            double *value_out);

/**
 * The bool value of metadata `key`: OXVDB_STATUS_NOT_FOUND
 * if there is none, OXVDB_STATUS_TYPE_MISMATCH if it has another type (see
 * `oxvdb_meta_type` for the widening reads).
 *
 * Ownership: borrows `grid` and `key` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f32_meta_get_bool(const oxvdb_grid_f32 *grid,
                                          const char *key,
                                          bool *value_out);

/**
 * The vec3d value of metadata `key`: OXVDB_STATUS_NOT_FOUND
 * if there is none, OXVDB_STATUS_TYPE_MISMATCH if it has another type (see
 * `oxvdb_meta_type` for the widening reads).
 *
 * Ownership: borrows `grid` and `key` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f32_meta_get_vec3d(const oxvdb_grid_f32 *grid,
                                           const char *key,
                                           oxvdb_vec3d *value_out);

/**
 * Copies the string value of metadata `key` into `buf` (see "Strings
 * out" in the conventions: `*len_out` is its length in bytes; `capacity` 0 with a
 * NULL `buf` asks for the length only). OXVDB_STATUS_NOT_FOUND if there is no such
 * key, OXVDB_STATUS_TYPE_MISMATCH if it is not a string.
 *
 * Ownership: borrows everything for the call; `buf` stays the caller's.
 * Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f32_meta_get_string(const oxvdb_grid_f32 *grid,
                                            const char *key,
                                            char *buf,
                                            size_t capacity,
                                            size_t *len_out);

/**
 * The type of metadata `key` (an `oxvdb_meta_type`), or
 * OXVDB_STATUS_NOT_FOUND.
 *
 * Ownership: borrows `grid` and `key` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f32_meta_type(const oxvdb_grid_f32 *grid,
                                      const char *key,
                                      uint32_t *type_out);

/**
 * Number of metadata entries.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f32_meta_count(const oxvdb_grid_f32 *grid, size_t *count_out);

/**
 * Copies the name of entry `meta_index` (0 .. count-1, in bytewise
 * name order) into `buf`, as `_meta_get_string` copies values; a larger index fails
 * with OXVDB_STATUS_OUT_OF_RANGE.
 *
 * Ownership: borrows everything for the call; `buf` stays the caller's.
 * Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f32_meta_key_at(const oxvdb_grid_f32 *grid,
                                        size_t meta_index,
                                        char *buf,
                                        size_t capacity,
                                        size_t *len_out);

/**
 * Sets metadata `key` (UTF-8) to a int64 value, replacing any value there.
 *
 * Ownership: copies `key` and the value; the caller keeps them.
 * Threads: writes `grid` (not its tree: iterators and cursors stay valid).
 */
oxvdb_status oxvdb_grid_f32_meta_set_int64(oxvdb_grid_f32 *grid, const char *key, int64_t value);

/**
 * Sets metadata `key` (UTF-8) to a double value, replacing any value there.
 *
 * Ownership: copies `key` and the value; the caller keeps them.
 * Threads: writes `grid` (not its tree: iterators and cursors stay valid).
 */
oxvdb_status oxvdb_grid_f32_meta_set_double(oxvdb_grid_f32 *grid, const char *key, double value);

/**
 * Sets metadata `key` (UTF-8) to a bool value, replacing any value there.
 *
 * Ownership: copies `key` and the value; the caller keeps them.
 * Threads: writes `grid` (not its tree: iterators and cursors stay valid).
 */
oxvdb_status oxvdb_grid_f32_meta_set_bool(oxvdb_grid_f32 *grid, const char *key, bool value);

/**
 * Sets metadata `key` (UTF-8) to a vec3d value, replacing any value there.
 *
 * Ownership: copies `key` and the value; the caller keeps them.
 * Threads: writes `grid` (not its tree: iterators and cursors stay valid).
 */
oxvdb_status oxvdb_grid_f32_meta_set_vec3d(oxvdb_grid_f32 *grid,
                                           const char *key,
                                           oxvdb_vec3d value);

/**
 * Sets metadata `key` (UTF-8) to a copy of the UTF-8 string `value`, replacing
 * any value there; invalid UTF-8 fails with OXVDB_STATUS_INVALID_ARGUMENT.
 *
 * Ownership: copies `key` and `value`; the caller keeps them.
 * Threads: writes `grid` (not its tree: iterators and cursors stay valid).
 */
oxvdb_status oxvdb_grid_f32_meta_set_string(oxvdb_grid_f32 *grid,
                                            const char *key,
                                            const char *value);

/**
 * Removes metadata `key`, or fails with OXVDB_STATUS_NOT_FOUND.
 *
 * Ownership: borrows `grid` and `key` for the call. Threads: writes `grid` (not its tree: iterators and cursors stay valid).
 */
oxvdb_status oxvdb_grid_f32_meta_remove(oxvdb_grid_f32 *grid,
                                        const char *key);

/**
 * The int64 value of metadata `key`: OXVDB_STATUS_NOT_FOUND
 * if there is none, OXVDB_STATUS_TYPE_MISMATCH if it has another type (see
 * `oxvdb_meta_type` for the widening reads).
 *
 * Ownership: borrows `grid` and `key` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f64_meta_get_int64(const oxvdb_grid_f64 *grid,
                                           const char *key,
                                           int64_t *value_out);

/**
 * The double value of metadata `key`: OXVDB_STATUS_NOT_FOUND
 * if there is none, OXVDB_STATUS_TYPE_MISMATCH if it has another type (see
 * `oxvdb_meta_type` for the widening reads).
 *
 * Ownership: borrows `grid` and `key` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f64_meta_get_double(const oxvdb_grid_f64 *grid,
                                            const char *key,
                                            double *value_out);

/**
 * The bool value of metadata `key`: OXVDB_STATUS_NOT_FOUND
 * if there is none, OXVDB_STATUS_TYPE_MISMATCH if it has another type (see
 * `oxvdb_meta_type` for the widening reads).
 *
 * Ownership: borrows `grid` and `key` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f64_meta_get_bool(const oxvdb_grid_f64 *grid,
                                          const char *key,
                                          bool *value_out);

/**
 * The vec3d value of metadata `key`: OXVDB_STATUS_NOT_FOUND
 * if there is none, OXVDB_STATUS_TYPE_MISMATCH if it has another type (see
 * `oxvdb_meta_type` for the widening reads).
 *
 * Ownership: borrows `grid` and `key` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f64_meta_get_vec3d(const oxvdb_grid_f64 *grid,
                                           const char *key,
                                           oxvdb_vec3d *value_out);

/**
 * Copies the string value of metadata `key` into `buf` (see "Strings
 * out" in the conventions: `*len_out` is its length in bytes; `capacity` 0 with a
 * NULL `buf` asks for the length only). OXVDB_STATUS_NOT_FOUND if there is no such
 * key, OXVDB_STATUS_TYPE_MISMATCH if it is not a string.
 *
 * Ownership: borrows everything for the call; `buf` stays the caller's.
 * Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f64_meta_get_string(const oxvdb_grid_f64 *grid,
                                            const char *key,
                                            char *buf,
                                            size_t capacity,
                                            size_t *len_out);

/**
 * The type of metadata `key` (an `oxvdb_meta_type`), or
 * OXVDB_STATUS_NOT_FOUND.
 *
 * Ownership: borrows `grid` and `key` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f64_meta_type(const oxvdb_grid_f64 *grid,
                                      const char *key,
                                      uint32_t *type_out);

/**
 * Number of metadata entries.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f64_meta_count(const oxvdb_grid_f64 *grid, size_t *count_out);

/**
 * Copies the name of entry `meta_index` (0 .. count-1, in bytewise
 * name order) into `buf`, as `_meta_get_string` copies values; a larger index fails
 * with OXVDB_STATUS_OUT_OF_RANGE.
 *
 * Ownership: borrows everything for the call; `buf` stays the caller's.
 * Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f64_meta_key_at(const oxvdb_grid_f64 *grid,
                                        size_t meta_index,
                                        char *buf,
                                        size_t capacity,
                                        size_t *len_out);

/**
 * Sets metadata `key` (UTF-8) to a int64 value, replacing any value there.
 *
 * Ownership: copies `key` and the value; the caller keeps them.
 * Threads: writes `grid` (not its tree: iterators and cursors stay valid).
 */
oxvdb_status oxvdb_grid_f64_meta_set_int64(oxvdb_grid_f64 *grid, const char *key, int64_t value);

/**
 * Sets metadata `key` (UTF-8) to a double value, replacing any value there.
 *
 * Ownership: copies `key` and the value; the caller keeps them.
 * Threads: writes `grid` (not its tree: iterators and cursors stay valid).
 */
oxvdb_status oxvdb_grid_f64_meta_set_double(oxvdb_grid_f64 *grid, const char *key, double value);

/**
 * Sets metadata `key` (UTF-8) to a bool value, replacing any value there.
 *
 * Ownership: copies `key` and the value; the caller keeps them.
 * Threads: writes `grid` (not its tree: iterators and cursors stay valid).
 */
oxvdb_status oxvdb_grid_f64_meta_set_bool(oxvdb_grid_f64 *grid, const char *key, bool value);

/**
 * Sets metadata `key` (UTF-8) to a vec3d value, replacing any value there.
 *
 * Ownership: copies `key` and the value; the caller keeps them.
 * Threads: writes `grid` (not its tree: iterators and cursors stay valid).
 */
oxvdb_status oxvdb_grid_f64_meta_set_vec3d(oxvdb_grid_f64 *grid,
                                           const char *key,
                                           oxvdb_vec3d value);

/**
 * Sets metadata `key` (UTF-8) to a copy of the UTF-8 string `value`, replacing
 * any value there; invalid UTF-8 fails with OXVDB_STATUS_INVALID_ARGUMENT.
 *
 * Ownership: copies `key` and `value`; the caller keeps them.
 * Threads: writes `grid` (not its tree: iterators and cursors stay valid).
 */
oxvdb_status oxvdb_grid_f64_meta_set_string(oxvdb_grid_f64 *grid,
                                            const char *key,
                                            const char *value);

/**
 * Removes metadata `key`, or fails with OXVDB_STATUS_NOT_FOUND.
 *
 * Ownership: borrows `grid` and `key` for the call. Threads: writes `grid` (not its tree: iterators and cursors stay valid).
 */
oxvdb_status oxvdb_grid_f64_meta_remove(oxvdb_grid_f64 *grid,
                                        const char *key);

/**
 * The int64 value of metadata `key`: OXVDB_STATUS_NOT_FOUND
 * if there is none, OXVDB_STATUS_TYPE_MISMATCH if it has another type (see
 * `oxvdb_meta_type` for the widening reads).
 *
 * Ownership: borrows `grid` and `key` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_i32_meta_get_int64(const oxvdb_grid_i32 *grid,
                                           const char *key,
                                           int64_t *value_out);

/**
 * The double value of metadata `key`: OXVDB_STATUS_NOT_FOUND
 * if there is none, OXVDB_STATUS_TYPE_MISMATCH if it has another type (see
 * `oxvdb_meta_type` for the widening reads).
 *
 * Ownership: borrows `grid` and `key` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_i32_meta_get_double(const oxvdb_grid_i32 *grid,
                                            const char *key,
                                            double *value_out);

/**
 * The bool value of metadata `key`: OXVDB_STATUS_NOT_FOUND
 * if there is none, OXVDB_STATUS_TYPE_MISMATCH if it has another type (see
 * `oxvdb_meta_type` for the widening reads).
 *
 * Ownership: borrows `grid` and `key` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_i32_meta_get_bool(const oxvdb_grid_i32 *grid,
                                          const char *key,
                                          bool *value_out);

/**
 * The vec3d value of metadata `key`: OXVDB_STATUS_NOT_FOUND
 * if there is none, OXVDB_STATUS_TYPE_MISMATCH if it has another type (see
 * `oxvdb_meta_type` for the widening reads).
 *
 * Ownership: borrows `grid` and `key` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_i32_meta_get_vec3d(const oxvdb_grid_i32 *grid,
                                           const char *key,
                                           oxvdb_vec3d *value_out);

/**
 * Copies the string value of metadata `key` into `buf` (see "Strings
 * out" in the conventions: `*len_out` is its length in bytes; `capacity` 0 with a
 * NULL `buf` asks for the length only). OXVDB_STATUS_NOT_FOUND if there is no such
 * key, OXVDB_STATUS_TYPE_MISMATCH if it is not a string.
 *
 * Ownership: borrows everything for the call; `buf` stays the caller's.
 * Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_i32_meta_get_string(const oxvdb_grid_i32 *grid,
                                            const char *key,
                                            char *buf,
                                            size_t capacity,
                                            size_t *len_out);

/**
 * The type of metadata `key` (an `oxvdb_meta_type`), or
 * OXVDB_STATUS_NOT_FOUND.
 *
 * Ownership: borrows `grid` and `key` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_i32_meta_type(const oxvdb_grid_i32 *grid,
                                      const char *key,
                                      uint32_t *type_out);

/**
 * Number of metadata entries.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_i32_meta_count(const oxvdb_grid_i32 *grid, size_t *count_out);

/**
 * Copies the name of entry `meta_index` (0 .. count-1, in bytewise
 * name order) into `buf`, as `_meta_get_string` copies values; a larger index fails
 * with OXVDB_STATUS_OUT_OF_RANGE.
 *
 * Ownership: borrows everything for the call; `buf` stays the caller's.
 * Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_i32_meta_key_at(const oxvdb_grid_i32 *grid,
                                        size_t meta_index,
                                        char *buf,
                                        size_t capacity,
                                        size_t *len_out);

/**
 * Sets metadata `key` (UTF-8) to a int64 value, replacing any value there.
 *
 * Ownership: copies `key` and the value; the caller keeps them.
 * Threads: writes `grid` (not its tree: iterators and cursors stay valid).
 */
oxvdb_status oxvdb_grid_i32_meta_set_int64(oxvdb_grid_i32 *grid, const char *key, int64_t value);

/**
 * Sets metadata `key` (UTF-8) to a double value, replacing any value there.
 *
 * Ownership: copies `key` and the value; the caller keeps them.
 * Threads: writes `grid` (not its tree: iterators and cursors stay valid).
 */
oxvdb_status oxvdb_grid_i32_meta_set_double(oxvdb_grid_i32 *grid, const char *key, double value);

/**
 * Sets metadata `key` (UTF-8) to a bool value, replacing any value there.
 *
 * Ownership: copies `key` and the value; the caller keeps them.
 * Threads: writes `grid` (not its tree: iterators and cursors stay valid).
 */
oxvdb_status oxvdb_grid_i32_meta_set_bool(oxvdb_grid_i32 *grid, const char *key, bool value);

/**
 * Sets metadata `key` (UTF-8) to a vec3d value, replacing any value there.
 *
 * Ownership: copies `key` and the value; the caller keeps them.
 * Threads: writes `grid` (not its tree: iterators and cursors stay valid).
 */
oxvdb_status oxvdb_grid_i32_meta_set_vec3d(oxvdb_grid_i32 *grid,
                                           const char *key,
                                           oxvdb_vec3d value);

/**
 * Sets metadata `key` (UTF-8) to a copy of the UTF-8 string `value`, replacing
 * any value there; invalid UTF-8 fails with OXVDB_STATUS_INVALID_ARGUMENT.
 *
 * Ownership: copies `key` and `value`; the caller keeps them.
 * Threads: writes `grid` (not its tree: iterators and cursors stay valid).
 */
oxvdb_status oxvdb_grid_i32_meta_set_string(oxvdb_grid_i32 *grid,
                                            const char *key,
                                            const char *value);

/**
 * Removes metadata `key`, or fails with OXVDB_STATUS_NOT_FOUND.
 *
 * Ownership: borrows `grid` and `key` for the call. Threads: writes `grid` (not its tree: iterators and cursors stay valid).
 */
oxvdb_status oxvdb_grid_i32_meta_remove(oxvdb_grid_i32 *grid,
                                        const char *key);

/**
 * The int64 value of metadata `key`: OXVDB_STATUS_NOT_FOUND
 * if there is none, OXVDB_STATUS_TYPE_MISMATCH if it has another type (see
 * `oxvdb_meta_type` for the widening reads).
 *
 * Ownership: borrows `grid` and `key` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_i64_meta_get_int64(const oxvdb_grid_i64 *grid,
                                           const char *key,
                                           int64_t *value_out);

/**
 * The double value of metadata `key`: OXVDB_STATUS_NOT_FOUND
 * if there is none, OXVDB_STATUS_TYPE_MISMATCH if it has another type (see
 * `oxvdb_meta_type` for the widening reads).
 *
 * Ownership: borrows `grid` and `key` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_i64_meta_get_double(const oxvdb_grid_i64 *grid,
                                            const char *key,
                                            double *value_out);

/**
 * The bool value of metadata `key`: OXVDB_STATUS_NOT_FOUND
 * if there is none, OXVDB_STATUS_TYPE_MISMATCH if it has another type (see
 * `oxvdb_meta_type` for the widening reads).
 *
 * Ownership: borrows `grid` and `key` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_i64_meta_get_bool(const oxvdb_grid_i64 *grid,
                                          const char *key,
                                          bool *value_out);

/**
 * The vec3d value of metadata `key`: OXVDB_STATUS_NOT_FOUND
 * if there is none, OXVDB_STATUS_TYPE_MISMATCH if it has another type (see
 * `oxvdb_meta_type` for the widening reads).
 *
 * Ownership: borrows `grid` and `key` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_i64_meta_get_vec3d(const oxvdb_grid_i64 *grid,
                                           const char *key,
                                           oxvdb_vec3d *value_out);

/**
 * Copies the string value of metadata `key` into `buf` (see "Strings
 * out" in the conventions: `*len_out` is its length in bytes; `capacity` 0 with a
 * NULL `buf` asks for the length only). OXVDB_STATUS_NOT_FOUND if there is no such
 * key, OXVDB_STATUS_TYPE_MISMATCH if it is not a string.
 *
 * Ownership: borrows everything for the call; `buf` stays the caller's.
 * Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_i64_meta_get_string(const oxvdb_grid_i64 *grid,
                                            const char *key,
                                            char *buf,
                                            size_t capacity,
                                            size_t *len_out);

/**
 * The type of metadata `key` (an `oxvdb_meta_type`), or
 * OXVDB_STATUS_NOT_FOUND.
 *
 * Ownership: borrows `grid` and `key` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_i64_meta_type(const oxvdb_grid_i64 *grid,
                                      const char *key,
                                      uint32_t *type_out);

/**
 * Number of metadata entries.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_i64_meta_count(const oxvdb_grid_i64 *grid, size_t *count_out);

/**
 * Copies the name of entry `meta_index` (0 .. count-1, in bytewise
 * name order) into `buf`, as `_meta_get_string` copies values; a larger index fails
 * with OXVDB_STATUS_OUT_OF_RANGE.
 *
 * Ownership: borrows everything for the call; `buf` stays the caller's.
 * Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_i64_meta_key_at(const oxvdb_grid_i64 *grid,
                                        size_t meta_index,
                                        char *buf,
                                        size_t capacity,
                                        size_t *len_out);

/**
 * Sets metadata `key` (UTF-8) to a int64 value, replacing any value there.
 *
 * Ownership: copies `key` and the value; the caller keeps them.
 * Threads: writes `grid` (not its tree: iterators and cursors stay valid).
 */
oxvdb_status oxvdb_grid_i64_meta_set_int64(oxvdb_grid_i64 *grid, const char *key, int64_t value);

/**
 * Sets metadata `key` (UTF-8) to a double value, replacing any value there.
 *
 * Ownership: copies `key` and the value; the caller keeps them.
 * Threads: writes `grid` (not its tree: iterators and cursors stay valid).
 */
oxvdb_status oxvdb_grid_i64_meta_set_double(oxvdb_grid_i64 *grid, const char *key, double value);

/**
 * Sets metadata `key` (UTF-8) to a bool value, replacing any value there.
 *
 * Ownership: copies `key` and the value; the caller keeps them.
 * Threads: writes `grid` (not its tree: iterators and cursors stay valid).
 */
oxvdb_status oxvdb_grid_i64_meta_set_bool(oxvdb_grid_i64 *grid, const char *key, bool value);

/**
 * Sets metadata `key` (UTF-8) to a vec3d value, replacing any value there.
 *
 * Ownership: copies `key` and the value; the caller keeps them.
 * Threads: writes `grid` (not its tree: iterators and cursors stay valid).
 */
oxvdb_status oxvdb_grid_i64_meta_set_vec3d(oxvdb_grid_i64 *grid,
                                           const char *key,
                                           oxvdb_vec3d value);

/**
 * Sets metadata `key` (UTF-8) to a copy of the UTF-8 string `value`, replacing
 * any value there; invalid UTF-8 fails with OXVDB_STATUS_INVALID_ARGUMENT.
 *
 * Ownership: copies `key` and `value`; the caller keeps them.
 * Threads: writes `grid` (not its tree: iterators and cursors stay valid).
 */
oxvdb_status oxvdb_grid_i64_meta_set_string(oxvdb_grid_i64 *grid,
                                            const char *key,
                                            const char *value);

/**
 * Removes metadata `key`, or fails with OXVDB_STATUS_NOT_FOUND.
 *
 * Ownership: borrows `grid` and `key` for the call. Threads: writes `grid` (not its tree: iterators and cursors stay valid).
 */
oxvdb_status oxvdb_grid_i64_meta_remove(oxvdb_grid_i64 *grid,
                                        const char *key);

/**
 * The int64 value of metadata `key`: OXVDB_STATUS_NOT_FOUND
 * if there is none, OXVDB_STATUS_TYPE_MISMATCH if it has another type (see
 * `oxvdb_meta_type` for the widening reads).
 *
 * Ownership: borrows `grid` and `key` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_bool_meta_get_int64(const oxvdb_grid_bool *grid,
                                            const char *key,
                                            int64_t *value_out);

/**
 * The double value of metadata `key`: OXVDB_STATUS_NOT_FOUND
 * if there is none, OXVDB_STATUS_TYPE_MISMATCH if it has another type (see
 * `oxvdb_meta_type` for the widening reads).
 *
 * Ownership: borrows `grid` and `key` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_bool_meta_get_double(const oxvdb_grid_bool *grid,
                                             const char *key,
                                             double *value_out);

/**
 * The bool value of metadata `key`: OXVDB_STATUS_NOT_FOUND
 * if there is none, OXVDB_STATUS_TYPE_MISMATCH if it has another type (see
 * `oxvdb_meta_type` for the widening reads).
 *
 * Ownership: borrows `grid` and `key` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_bool_meta_get_bool(const oxvdb_grid_bool *grid,
                                           const char *key,
                                           bool *value_out);

/**
 * The vec3d value of metadata `key`: OXVDB_STATUS_NOT_FOUND
 * if there is none, OXVDB_STATUS_TYPE_MISMATCH if it has another type (see
 * `oxvdb_meta_type` for the widening reads).
 *
 * Ownership: borrows `grid` and `key` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_bool_meta_get_vec3d(const oxvdb_grid_bool *grid,
                                            const char *key,
                                            oxvdb_vec3d *value_out);

/**
 * Copies the string value of metadata `key` into `buf` (see "Strings
 * out" in the conventions: `*len_out` is its length in bytes; `capacity` 0 with a
 * NULL `buf` asks for the length only). OXVDB_STATUS_NOT_FOUND if there is no such
 * key, OXVDB_STATUS_TYPE_MISMATCH if it is not a string.
 *
 * Ownership: borrows everything for the call; `buf` stays the caller's.
 * Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_bool_meta_get_string(const oxvdb_grid_bool *grid,
                                             const char *key,
                                             char *buf,
                                             size_t capacity,
                                             size_t *len_out);

/**
 * The type of metadata `key` (an `oxvdb_meta_type`), or
 * OXVDB_STATUS_NOT_FOUND.
 *
 * Ownership: borrows `grid` and `key` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_bool_meta_type(const oxvdb_grid_bool *grid,
                                       const char *key,
                                       uint32_t *type_out);

/**
 * Number of metadata entries.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_bool_meta_count(const oxvdb_grid_bool *grid, size_t *count_out);

/**
 * Copies the name of entry `meta_index` (0 .. count-1, in bytewise
 * name order) into `buf`, as `_meta_get_string` copies values; a larger index fails
 * with OXVDB_STATUS_OUT_OF_RANGE.
 *
 * Ownership: borrows everything for the call; `buf` stays the caller's.
 * Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_bool_meta_key_at(const oxvdb_grid_bool *grid,
                                         size_t meta_index,
                                         char *buf,
                                         size_t capacity,
                                         size_t *len_out);

/**
 * Sets metadata `key` (UTF-8) to a int64 value, replacing any value there.
 *
 * Ownership: copies `key` and the value; the caller keeps them.
 * Threads: writes `grid` (not its tree: iterators and cursors stay valid).
 */
oxvdb_status oxvdb_grid_bool_meta_set_int64(oxvdb_grid_bool *grid, const char *key, int64_t value);

/**
 * Sets metadata `key` (UTF-8) to a double value, replacing any value there.
 *
 * Ownership: copies `key` and the value; the caller keeps them.
 * Threads: writes `grid` (not its tree: iterators and cursors stay valid).
 */
oxvdb_status oxvdb_grid_bool_meta_set_double(oxvdb_grid_bool *grid, const char *key, double value);

/**
 * Sets metadata `key` (UTF-8) to a bool value, replacing any value there.
 *
 * Ownership: copies `key` and the value; the caller keeps them.
 * Threads: writes `grid` (not its tree: iterators and cursors stay valid).
 */
oxvdb_status oxvdb_grid_bool_meta_set_bool(oxvdb_grid_bool *grid, const char *key, bool value);

/**
 * Sets metadata `key` (UTF-8) to a vec3d value, replacing any value there.
 *
 * Ownership: copies `key` and the value; the caller keeps them.
 * Threads: writes `grid` (not its tree: iterators and cursors stay valid).
 */
oxvdb_status oxvdb_grid_bool_meta_set_vec3d(oxvdb_grid_bool *grid,
                                            const char *key,
                                            oxvdb_vec3d value);

/**
 * Sets metadata `key` (UTF-8) to a copy of the UTF-8 string `value`, replacing
 * any value there; invalid UTF-8 fails with OXVDB_STATUS_INVALID_ARGUMENT.
 *
 * Ownership: copies `key` and `value`; the caller keeps them.
 * Threads: writes `grid` (not its tree: iterators and cursors stay valid).
 */
oxvdb_status oxvdb_grid_bool_meta_set_string(oxvdb_grid_bool *grid,
                                             const char *key,
                                             const char *value);

/**
 * Removes metadata `key`, or fails with OXVDB_STATUS_NOT_FOUND.
 *
 * Ownership: borrows `grid` and `key` for the call. Threads: writes `grid` (not its tree: iterators and cursors stay valid).
 */
oxvdb_status oxvdb_grid_bool_meta_remove(oxvdb_grid_bool *grid,
                                         const char *key);

/**
 * The int64 value of metadata `key`: OXVDB_STATUS_NOT_FOUND
 * if there is none, OXVDB_STATUS_TYPE_MISMATCH if it has another type (see
 * `oxvdb_meta_type` for the widening reads).
 *
 * Ownership: borrows `grid` and `key` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_vec3f_meta_get_int64(const oxvdb_grid_vec3f *grid,
                                             const char *key,
                                             int64_t *value_out);

/**
 * The double value of metadata `key`: OXVDB_STATUS_NOT_FOUND
 * if there is none, OXVDB_STATUS_TYPE_MISMATCH if it has another type (see
 * `oxvdb_meta_type` for the widening reads).
 *
 * Ownership: borrows `grid` and `key` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_vec3f_meta_get_double(const oxvdb_grid_vec3f *grid,
                                              const char *key,
                                              double *value_out);

/**
 * The bool value of metadata `key`: OXVDB_STATUS_NOT_FOUND
 * if there is none, OXVDB_STATUS_TYPE_MISMATCH if it has another type (see
 * `oxvdb_meta_type` for the widening reads).
 *
 * Ownership: borrows `grid` and `key` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_vec3f_meta_get_bool(const oxvdb_grid_vec3f *grid,
                                            const char *key,
                                            bool *value_out);

/**
 * The vec3d value of metadata `key`: OXVDB_STATUS_NOT_FOUND
 * if there is none, OXVDB_STATUS_TYPE_MISMATCH if it has another type (see
 * `oxvdb_meta_type` for the widening reads).
 *
 * Ownership: borrows `grid` and `key` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_vec3f_meta_get_vec3d(const oxvdb_grid_vec3f *grid,
                                             const char *key,
                                             oxvdb_vec3d *value_out);

/**
 * Copies the string value of metadata `key` into `buf` (see "Strings
 * out" in the conventions: `*len_out` is its length in bytes; `capacity` 0 with a
 * NULL `buf` asks for the length only). OXVDB_STATUS_NOT_FOUND if there is no such
 * key, OXVDB_STATUS_TYPE_MISMATCH if it is not a string.
 *
 * Ownership: borrows everything for the call; `buf` stays the caller's.
 * Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_vec3f_meta_get_string(const oxvdb_grid_vec3f *grid,
                                              const char *key,
                                              char *buf,
                                              size_t capacity,
                                              size_t *len_out);

/**
 * The type of metadata `key` (an `oxvdb_meta_type`), or
 * OXVDB_STATUS_NOT_FOUND.
 *
 * Ownership: borrows `grid` and `key` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_vec3f_meta_type(const oxvdb_grid_vec3f *grid,
                                        const char *key,
                                        uint32_t *type_out);

/**
 * Number of metadata entries.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_vec3f_meta_count(const oxvdb_grid_vec3f *grid, size_t *count_out);

/**
 * Copies the name of entry `meta_index` (0 .. count-1, in bytewise
 * name order) into `buf`, as `_meta_get_string` copies values; a larger index fails
 * with OXVDB_STATUS_OUT_OF_RANGE.
 *
 * Ownership: borrows everything for the call; `buf` stays the caller's.
 * Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_vec3f_meta_key_at(const oxvdb_grid_vec3f *grid,
                                          size_t meta_index,
                                          char *buf,
                                          size_t capacity,
                                          size_t *len_out);

/**
 * Sets metadata `key` (UTF-8) to a int64 value, replacing any value there.
 *
 * Ownership: copies `key` and the value; the caller keeps them.
 * Threads: writes `grid` (not its tree: iterators and cursors stay valid).
 */
oxvdb_status oxvdb_grid_vec3f_meta_set_int64(oxvdb_grid_vec3f *grid,
                                             const char *key,
                                             int64_t value);

/**
 * Sets metadata `key` (UTF-8) to a double value, replacing any value there.
 *
 * Ownership: copies `key` and the value; the caller keeps them.
 * Threads: writes `grid` (not its tree: iterators and cursors stay valid).
 */
oxvdb_status oxvdb_grid_vec3f_meta_set_double(oxvdb_grid_vec3f *grid,
                                              const char *key,
                                              double value);

/**
 * Sets metadata `key` (UTF-8) to a bool value, replacing any value there.
 *
 * Ownership: copies `key` and the value; the caller keeps them.
 * Threads: writes `grid` (not its tree: iterators and cursors stay valid).
 */
oxvdb_status oxvdb_grid_vec3f_meta_set_bool(oxvdb_grid_vec3f *grid, const char *key, bool value);

/**
 * Sets metadata `key` (UTF-8) to a vec3d value, replacing any value there.
 *
 * Ownership: copies `key` and the value; the caller keeps them.
 * Threads: writes `grid` (not its tree: iterators and cursors stay valid).
 */
oxvdb_status oxvdb_grid_vec3f_meta_set_vec3d(oxvdb_grid_vec3f *grid,
                                             const char *key,
                                             oxvdb_vec3d value);

/**
 * Sets metadata `key` (UTF-8) to a copy of the UTF-8 string `value`, replacing
 * any value there; invalid UTF-8 fails with OXVDB_STATUS_INVALID_ARGUMENT.
 *
 * Ownership: copies `key` and `value`; the caller keeps them.
 * Threads: writes `grid` (not its tree: iterators and cursors stay valid).
 */
oxvdb_status oxvdb_grid_vec3f_meta_set_string(oxvdb_grid_vec3f *grid,
                                              const char *key,
                                              const char *value);

/**
 * Removes metadata `key`, or fails with OXVDB_STATUS_NOT_FOUND.
 *
 * Ownership: borrows `grid` and `key` for the call. Threads: writes `grid` (not its tree: iterators and cursors stay valid).
 */
oxvdb_status oxvdb_grid_vec3f_meta_remove(oxvdb_grid_vec3f *grid,
                                          const char *key);

/**
 * The int64 value of metadata `key`: OXVDB_STATUS_NOT_FOUND
 * if there is none, OXVDB_STATUS_TYPE_MISMATCH if it has another type (see
 * `oxvdb_meta_type` for the widening reads).
 *
 * Ownership: borrows `grid` and `key` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_mask_meta_get_int64(const oxvdb_grid_mask *grid,
                                            const char *key,
                                            int64_t *value_out);

/**
 * The double value of metadata `key`: OXVDB_STATUS_NOT_FOUND
 * if there is none, OXVDB_STATUS_TYPE_MISMATCH if it has another type (see
 * `oxvdb_meta_type` for the widening reads).
 *
 * Ownership: borrows `grid` and `key` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_mask_meta_get_double(const oxvdb_grid_mask *grid,
                                             const char *key,
                                             double *value_out);

/**
 * The bool value of metadata `key`: OXVDB_STATUS_NOT_FOUND
 * if there is none, OXVDB_STATUS_TYPE_MISMATCH if it has another type (see
 * `oxvdb_meta_type` for the widening reads).
 *
 * Ownership: borrows `grid` and `key` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_mask_meta_get_bool(const oxvdb_grid_mask *grid,
                                           const char *key,
                                           bool *value_out);

/**
 * The vec3d value of metadata `key`: OXVDB_STATUS_NOT_FOUND
 * if there is none, OXVDB_STATUS_TYPE_MISMATCH if it has another type (see
 * `oxvdb_meta_type` for the widening reads).
 *
 * Ownership: borrows `grid` and `key` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_mask_meta_get_vec3d(const oxvdb_grid_mask *grid,
                                            const char *key,
                                            oxvdb_vec3d *value_out);

/**
 * Copies the string value of metadata `key` into `buf` (see "Strings
 * out" in the conventions: `*len_out` is its length in bytes; `capacity` 0 with a
 * NULL `buf` asks for the length only). OXVDB_STATUS_NOT_FOUND if there is no such
 * key, OXVDB_STATUS_TYPE_MISMATCH if it is not a string.
 *
 * Ownership: borrows everything for the call; `buf` stays the caller's.
 * Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_mask_meta_get_string(const oxvdb_grid_mask *grid,
                                             const char *key,
                                             char *buf,
                                             size_t capacity,
                                             size_t *len_out);

/**
 * The type of metadata `key` (an `oxvdb_meta_type`), or
 * OXVDB_STATUS_NOT_FOUND.
 *
 * Ownership: borrows `grid` and `key` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_mask_meta_type(const oxvdb_grid_mask *grid,
                                       const char *key,
                                       uint32_t *type_out);

/**
 * Number of metadata entries.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_mask_meta_count(const oxvdb_grid_mask *grid, size_t *count_out);

/**
 * Copies the name of entry `meta_index` (0 .. count-1, in bytewise
 * name order) into `buf`, as `_meta_get_string` copies values; a larger index fails
 * with OXVDB_STATUS_OUT_OF_RANGE.
 *
 * Ownership: borrows everything for the call; `buf` stays the caller's.
 * Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_mask_meta_key_at(const oxvdb_grid_mask *grid,
                                         size_t meta_index,
                                         char *buf,
                                         size_t capacity,
                                         size_t *len_out);

/**
 * Sets metadata `key` (UTF-8) to a int64 value, replacing any value there.
 *
 * Ownership: copies `key` and the value; the caller keeps them.
 * Threads: writes `grid` (not its tree: iterators and cursors stay valid).
 */
oxvdb_status oxvdb_grid_mask_meta_set_int64(oxvdb_grid_mask *grid, const char *key, int64_t value);

/**
 * Sets metadata `key` (UTF-8) to a double value, replacing any value there.
 *
 * Ownership: copies `key` and the value; the caller keeps them.
 * Threads: writes `grid` (not its tree: iterators and cursors stay valid).
 */
oxvdb_status oxvdb_grid_mask_meta_set_double(oxvdb_grid_mask *grid, const char *key, double value);

/**
 * Sets metadata `key` (UTF-8) to a bool value, replacing any value there.
 *
 * Ownership: copies `key` and the value; the caller keeps them.
 * Threads: writes `grid` (not its tree: iterators and cursors stay valid).
 */
oxvdb_status oxvdb_grid_mask_meta_set_bool(oxvdb_grid_mask *grid, const char *key, bool value);

/**
 * Sets metadata `key` (UTF-8) to a vec3d value, replacing any value there.
 *
 * Ownership: copies `key` and the value; the caller keeps them.
 * Threads: writes `grid` (not its tree: iterators and cursors stay valid).
 */
oxvdb_status oxvdb_grid_mask_meta_set_vec3d(oxvdb_grid_mask *grid,
                                            const char *key,
                                            oxvdb_vec3d value);

/**
 * Sets metadata `key` (UTF-8) to a copy of the UTF-8 string `value`, replacing
 * any value there; invalid UTF-8 fails with OXVDB_STATUS_INVALID_ARGUMENT.
 *
 * Ownership: copies `key` and `value`; the caller keeps them.
 * Threads: writes `grid` (not its tree: iterators and cursors stay valid).
 */
oxvdb_status oxvdb_grid_mask_meta_set_string(oxvdb_grid_mask *grid,
                                             const char *key,
                                             const char *value);

/**
 * Removes metadata `key`, or fails with OXVDB_STATUS_NOT_FOUND.
 *
 * Ownership: borrows `grid` and `key` for the call. Threads: writes `grid` (not its tree: iterators and cursors stay valid).
 */
oxvdb_status oxvdb_grid_mask_meta_remove(oxvdb_grid_mask *grid,
                                         const char *key);

/**
 * Dilates the active voxels (and, by `tile_policy`, tiles) of `grid` by
 * `iterations` steps: each step activates every voxel within one `neighbors`
 * neighbour (an `oxvdb_neighbors`: 6, 18 or 26) of an active one. Values do not
 * change: new active voxels keep their inactive value (a new leaf takes the
 * value of the tile or background it replaces). `iterations` <= 0 changes nothing
 * (as in OpenVDB, which takes an `int`).
 * Results equal OpenVDB's `tools::dilateActiveValues`, at any thread count.
 * With OXVDB_TILE_POLICY_PRESERVE the grid is pruned afterwards (frees nodes).
 * Bad enums fail with OXVDB_STATUS_INVALID_ENUM and change nothing.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`; runs on the
 * library's worker threads.
 */
oxvdb_status oxvdb_grid_f32_dilate(oxvdb_grid_f32 *grid,
                                   int32_t iterations,
                                   uint32_t neighbors,
                                   uint32_t tile_policy);

/**
 * Erodes the active voxels of `grid` by `iterations` steps: each step keeps a
 * voxel active only if all its `neighbors` neighbours (an `oxvdb_neighbors`: 6,
 * 18 or 26) are active. Values do not change. By `tile_policy`: active tiles
 * count as active neighbours and stay (IGNORE), are voxelized first (EXPAND), or
 * are eroded only where the erosion reaches them, nodes left inactive becoming
 * background tiles (PRESERVE, frees nodes). `iterations` <= 0 changes nothing. Results
 * equal OpenVDB's `tools::erodeActiveValues`, at any thread count. Bad enums
 * fail with OXVDB_STATUS_INVALID_ENUM and change nothing.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`; runs on the
 * library's worker threads.
 */
oxvdb_status oxvdb_grid_f32_erode(oxvdb_grid_f32 *grid,
                                  int32_t iterations,
                                  uint32_t neighbors,
                                  uint32_t tile_policy);

/**
 * Dilates the active voxels (and, by `tile_policy`, tiles) of `grid` by
 * `iterations` steps: each step activates every voxel within one `neighbors`
 * neighbour (an `oxvdb_neighbors`: 6, 18 or 26) of an active one. Values do not
 * change: new active voxels keep their inactive value (a new leaf takes the
 * value of the tile or background it replaces). `iterations` <= 0 changes nothing
 * (as in OpenVDB, which takes an `int`).
 * Results equal OpenVDB's `tools::dilateActiveValues`, at any thread count.
 * With OXVDB_TILE_POLICY_PRESERVE the grid is pruned afterwards (frees nodes).
 * Bad enums fail with OXVDB_STATUS_INVALID_ENUM and change nothing.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`; runs on the
 * library's worker threads.
 */
oxvdb_status oxvdb_grid_f64_dilate(oxvdb_grid_f64 *grid,
                                   int32_t iterations,
                                   uint32_t neighbors,
                                   uint32_t tile_policy);

/**
 * Erodes the active voxels of `grid` by `iterations` steps: each step keeps a
 * voxel active only if all its `neighbors` neighbours (an `oxvdb_neighbors`: 6,
 * 18 or 26) are active. Values do not change. By `tile_policy`: active tiles
 * count as active neighbours and stay (IGNORE), are voxelized first (EXPAND), or
 * are eroded only where the erosion reaches them, nodes left inactive becoming
 * background tiles (PRESERVE, frees nodes). `iterations` <= 0 changes nothing. Results
 * equal OpenVDB's `tools::erodeActiveValues`, at any thread count. Bad enums
 * fail with OXVDB_STATUS_INVALID_ENUM and change nothing.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`; runs on the
 * library's worker threads.
 */
oxvdb_status oxvdb_grid_f64_erode(oxvdb_grid_f64 *grid,
                                  int32_t iterations,
                                  uint32_t neighbors,
                                  uint32_t tile_policy);

/**
 * Dilates the active voxels (and, by `tile_policy`, tiles) of `grid` by
 * `iterations` steps: each step activates every voxel within one `neighbors`
 * neighbour (an `oxvdb_neighbors`: 6, 18 or 26) of an active one. Values do not
 * change: new active voxels keep their inactive value (a new leaf takes the
 * value of the tile or background it replaces). `iterations` <= 0 changes nothing
 * (as in OpenVDB, which takes an `int`).
 * Results equal OpenVDB's `tools::dilateActiveValues`, at any thread count.
 * With OXVDB_TILE_POLICY_PRESERVE the grid is pruned afterwards (frees nodes).
 * Bad enums fail with OXVDB_STATUS_INVALID_ENUM and change nothing.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`; runs on the
 * library's worker threads.
 */
oxvdb_status oxvdb_grid_i32_dilate(oxvdb_grid_i32 *grid,
                                   int32_t iterations,
                                   uint32_t neighbors,
                                   uint32_t tile_policy);

/**
 * Erodes the active voxels of `grid` by `iterations` steps: each step keeps a
 * voxel active only if all its `neighbors` neighbours (an `oxvdb_neighbors`: 6,
 * 18 or 26) are active. Values do not change. By `tile_policy`: active tiles
 * count as active neighbours and stay (IGNORE), are voxelized first (EXPAND), or
 * are eroded only where the erosion reaches them, nodes left inactive becoming
 * background tiles (PRESERVE, frees nodes). `iterations` <= 0 changes nothing. Results
 * equal OpenVDB's `tools::erodeActiveValues`, at any thread count. Bad enums
 * fail with OXVDB_STATUS_INVALID_ENUM and change nothing.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`; runs on the
 * library's worker threads.
 */
oxvdb_status oxvdb_grid_i32_erode(oxvdb_grid_i32 *grid,
                                  int32_t iterations,
                                  uint32_t neighbors,
                                  uint32_t tile_policy);

/**
 * Dilates the active voxels (and, by `tile_policy`, tiles) of `grid` by
 * `iterations` steps: each step activates every voxel within one `neighbors`
 * neighbour (an `oxvdb_neighbors`: 6, 18 or 26) of an active one. Values do not
 * change: new active voxels keep their inactive value (a new leaf takes the
 * value of the tile or background it replaces). `iterations` <= 0 changes nothing
 * (as in OpenVDB, which takes an `int`).
 * Results equal OpenVDB's `tools::dilateActiveValues`, at any thread count.
 * With OXVDB_TILE_POLICY_PRESERVE the grid is pruned afterwards (frees nodes).
 * Bad enums fail with OXVDB_STATUS_INVALID_ENUM and change nothing.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`; runs on the
 * library's worker threads.
 */
oxvdb_status oxvdb_grid_i64_dilate(oxvdb_grid_i64 *grid,
                                   int32_t iterations,
                                   uint32_t neighbors,
                                   uint32_t tile_policy);

/**
 * Erodes the active voxels of `grid` by `iterations` steps: each step keeps a
 * voxel active only if all its `neighbors` neighbours (an `oxvdb_neighbors`: 6,
 * 18 or 26) are active. Values do not change. By `tile_policy`: active tiles
 * count as active neighbours and stay (IGNORE), are voxelized first (EXPAND), or
 * are eroded only where the erosion reaches them, nodes left inactive becoming
 * background tiles (PRESERVE, frees nodes). `iterations` <= 0 changes nothing. Results
 * equal OpenVDB's `tools::erodeActiveValues`, at any thread count. Bad enums
 * fail with OXVDB_STATUS_INVALID_ENUM and change nothing.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`; runs on the
 * library's worker threads.
 */
oxvdb_status oxvdb_grid_i64_erode(oxvdb_grid_i64 *grid,
                                  int32_t iterations,
                                  uint32_t neighbors,
                                  uint32_t tile_policy);

/**
 * Dilates the active voxels (and, by `tile_policy`, tiles) of `grid` by
 * `iterations` steps: each step activates every voxel within one `neighbors`
 * neighbour (an `oxvdb_neighbors`: 6, 18 or 26) of an active one. Values do not
 * change: new active voxels keep their inactive value (a new leaf takes the
 * value of the tile or background it replaces). `iterations` <= 0 changes nothing
 * (as in OpenVDB, which takes an `int`).
 * Results equal OpenVDB's `tools::dilateActiveValues`, at any thread count.
 * With OXVDB_TILE_POLICY_PRESERVE the grid is pruned afterwards (frees nodes).
 * Bad enums fail with OXVDB_STATUS_INVALID_ENUM and change nothing.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`; runs on the
 * library's worker threads.
 */
oxvdb_status oxvdb_grid_bool_dilate(oxvdb_grid_bool *grid,
                                    int32_t iterations,
                                    uint32_t neighbors,
                                    uint32_t tile_policy);

/**
 * Erodes the active voxels of `grid` by `iterations` steps: each step keeps a
 * voxel active only if all its `neighbors` neighbours (an `oxvdb_neighbors`: 6,
 * 18 or 26) are active. Values do not change. By `tile_policy`: active tiles
 * count as active neighbours and stay (IGNORE), are voxelized first (EXPAND), or
 * are eroded only where the erosion reaches them, nodes left inactive becoming
 * background tiles (PRESERVE, frees nodes). `iterations` <= 0 changes nothing. Results
 * equal OpenVDB's `tools::erodeActiveValues`, at any thread count. Bad enums
 * fail with OXVDB_STATUS_INVALID_ENUM and change nothing.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`; runs on the
 * library's worker threads.
 */
oxvdb_status oxvdb_grid_bool_erode(oxvdb_grid_bool *grid,
                                   int32_t iterations,
                                   uint32_t neighbors,
                                   uint32_t tile_policy);

/**
 * Dilates the active voxels (and, by `tile_policy`, tiles) of `grid` by
 * `iterations` steps: each step activates every voxel within one `neighbors`
 * neighbour (an `oxvdb_neighbors`: 6, 18 or 26) of an active one. Values do not
 * change: new active voxels keep their inactive value (a new leaf takes the
 * value of the tile or background it replaces). `iterations` <= 0 changes nothing
 * (as in OpenVDB, which takes an `int`).
 * Results equal OpenVDB's `tools::dilateActiveValues`, at any thread count.
 * With OXVDB_TILE_POLICY_PRESERVE the grid is pruned afterwards (frees nodes).
 * Bad enums fail with OXVDB_STATUS_INVALID_ENUM and change nothing.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`; runs on the
 * library's worker threads.
 */
oxvdb_status oxvdb_grid_vec3f_dilate(oxvdb_grid_vec3f *grid,
                                     int32_t iterations,
                                     uint32_t neighbors,
                                     uint32_t tile_policy);

/**
 * Erodes the active voxels of `grid` by `iterations` steps: each step keeps a
 * voxel active only if all its `neighbors` neighbours (an `oxvdb_neighbors`: 6,
 * 18 or 26) are active. Values do not change. By `tile_policy`: active tiles
 * count as active neighbours and stay (IGNORE), are voxelized first (EXPAND), or
 * are eroded only where the erosion reaches them, nodes left inactive becoming
 * background tiles (PRESERVE, frees nodes). `iterations` <= 0 changes nothing. Results
 * equal OpenVDB's `tools::erodeActiveValues`, at any thread count. Bad enums
 * fail with OXVDB_STATUS_INVALID_ENUM and change nothing.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`; runs on the
 * library's worker threads.
 */
oxvdb_status oxvdb_grid_vec3f_erode(oxvdb_grid_vec3f *grid,
                                    int32_t iterations,
                                    uint32_t neighbors,
                                    uint32_t tile_policy);

/**
 * Dilates the active voxels (and, by `tile_policy`, tiles) of `grid` by
 * `iterations` steps: each step activates every voxel within one `neighbors`
 * neighbour (an `oxvdb_neighbors`: 6, 18 or 26) of an active one. Values do not
 * change: new active voxels keep their inactive value (a new leaf takes the
 * value of the tile or background it replaces). `iterations` <= 0 changes nothing
 * (as in OpenVDB, which takes an `int`).
 * Results equal OpenVDB's `tools::dilateActiveValues`, at any thread count.
 * With OXVDB_TILE_POLICY_PRESERVE the grid is pruned afterwards (frees nodes).
 * Bad enums fail with OXVDB_STATUS_INVALID_ENUM and change nothing.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`; runs on the
 * library's worker threads.
 */
oxvdb_status oxvdb_grid_mask_dilate(oxvdb_grid_mask *grid,
                                    int32_t iterations,
                                    uint32_t neighbors,
                                    uint32_t tile_policy);

/**
 * Erodes the active voxels of `grid` by `iterations` steps: each step keeps a
 * voxel active only if all its `neighbors` neighbours (an `oxvdb_neighbors`: 6,
 * 18 or 26) are active. Values do not change. By `tile_policy`: active tiles
 * count as active neighbours and stay (IGNORE), are voxelized first (EXPAND), or
 * are eroded only where the erosion reaches them, nodes left inactive becoming
 * background tiles (PRESERVE, frees nodes). `iterations` <= 0 changes nothing. Results
 * equal OpenVDB's `tools::erodeActiveValues`, at any thread count. Bad enums
 * fail with OXVDB_STATUS_INVALID_ENUM and change nothing.
 *
 * Ownership: borrows `grid` for the call. Threads: writes `grid`; runs on the
 * library's worker threads.
 */
oxvdb_status oxvdb_grid_mask_erode(oxvdb_grid_mask *grid,
                                   int32_t iterations,
                                   uint32_t neighbors,
                                   uint32_t tile_policy);

/**
 * The gradient of `grid` by second-order central differences, in world space
 * through the grid's transform (OpenVDB's `tools::gradient`): a new vec3f grid
 * with the active topology of `grid` (active tiles voxelized), background
 * (0, 0, 0), the same transform, no name, and `vector_type` metadata
 * "covariant". Double grids give float components (rounded).
 *
 * Ownership: `*gradient_out` is a new handle owned by the caller; free it with
 * `oxvdb_grid_vec3f_free`. Threads: reads `grid`; runs in parallel inside.
 */
oxvdb_status oxvdb_grid_f32_gradient(const oxvdb_grid_f32 *grid, oxvdb_grid_vec3f **gradient_out);

/**
 * The fifth-order WENO upwind gradient of the level set `grid`: per axis the
 * one-sided WENO5 derivative that Godunov's scheme selects, upwinding away from
 * the iso-surface `iso` (its squared length is OpenVDB's
 * `WenoStencil::normSqGrad`). Output as for `_gradient`.
 *
 * Ownership: `*gradient_out` is a new handle owned by the caller; free it with
 * `oxvdb_grid_vec3f_free`. Threads: reads `grid`; runs in parallel inside.
 */
oxvdb_status oxvdb_grid_f32_gradient_weno5(const oxvdb_grid_f32 *grid,
                                           float iso,
                                           oxvdb_grid_vec3f **gradient_out);

/**
 * The Laplacian of `grid` by second-order central differences, in world space
 * (OpenVDB's `tools::laplacian`): a new grid of the same type with the active
 * topology of `grid`, background 0, the same transform and no name.
 *
 * Ownership: `*laplacian_out` is a new handle owned by the caller; free it with
 * `_free`. Threads: reads `grid`; runs in parallel inside.
 */
oxvdb_status oxvdb_grid_f32_laplacian(const oxvdb_grid_f32 *grid, oxvdb_grid_f32 **laplacian_out);

/**
 * The mean curvature (k1 + k2) / 2 of the level sets of `grid`, in world space,
 * 0 where the gradient vanishes (OpenVDB's `tools::meanCurvature`). Output as
 * for `_laplacian`.
 *
 * Ownership: `*curvature_out` is a new handle owned by the caller; free it with
 * `_free`. Threads: reads `grid`; runs in parallel inside.
 */
oxvdb_status oxvdb_grid_f32_mean_curvature(const oxvdb_grid_f32 *grid,
                                           oxvdb_grid_f32 **curvature_out);

/**
 * The gradient of `grid` by second-order central differences, in world space
 * through the grid's transform (OpenVDB's `tools::gradient`): a new vec3f grid
 * with the active topology of `grid` (active tiles voxelized), background
 * (0, 0, 0), the same transform, no name, and `vector_type` metadata
 * "covariant". Double grids give float components (rounded).
 *
 * Ownership: `*gradient_out` is a new handle owned by the caller; free it with
 * `oxvdb_grid_vec3f_free`. Threads: reads `grid`; runs in parallel inside.
 */
oxvdb_status oxvdb_grid_f64_gradient(const oxvdb_grid_f64 *grid, oxvdb_grid_vec3f **gradient_out);

/**
 * The fifth-order WENO upwind gradient of the level set `grid`: per axis the
 * one-sided WENO5 derivative that Godunov's scheme selects, upwinding away from
 * the iso-surface `iso` (its squared length is OpenVDB's
 * `WenoStencil::normSqGrad`). Output as for `_gradient`.
 *
 * Ownership: `*gradient_out` is a new handle owned by the caller; free it with
 * `oxvdb_grid_vec3f_free`. Threads: reads `grid`; runs in parallel inside.
 */
oxvdb_status oxvdb_grid_f64_gradient_weno5(const oxvdb_grid_f64 *grid,
                                           double iso,
                                           oxvdb_grid_vec3f **gradient_out);

/**
 * The Laplacian of `grid` by second-order central differences, in world space
 * (OpenVDB's `tools::laplacian`): a new grid of the same type with the active
 * topology of `grid`, background 0, the same transform and no name.
 *
 * Ownership: `*laplacian_out` is a new handle owned by the caller; free it with
 * `_free`. Threads: reads `grid`; runs in parallel inside.
 */
oxvdb_status oxvdb_grid_f64_laplacian(const oxvdb_grid_f64 *grid, oxvdb_grid_f64 **laplacian_out);

/**
 * The mean curvature (k1 + k2) / 2 of the level sets of `grid`, in world space,
 * 0 where the gradient vanishes (OpenVDB's `tools::meanCurvature`). Output as
 * for `_laplacian`.
 *
 * Ownership: `*curvature_out` is a new handle owned by the caller; free it with
 * `_free`. Threads: reads `grid`; runs in parallel inside.
 */
oxvdb_status oxvdb_grid_f64_mean_curvature(const oxvdb_grid_f64 *grid,
                                           oxvdb_grid_f64 **curvature_out);

/**
 * The divergence of the vector field `grid` by second-order central differences, in
 * world space (OpenVDB's `tools::divergence`): a new float grid with the active topology
 * of `grid`, background 0, the same transform and no name.
 *
 * Ownership: `*divergence_out` is a new handle owned by the caller; free it with
 * `oxvdb_grid_f32_free`. Threads: reads `grid`; runs in parallel inside.
 */
oxvdb_status oxvdb_grid_vec3f_divergence(const oxvdb_grid_vec3f *grid,
                                         oxvdb_grid_f32 **divergence_out);

/**
 * The curl of the vector field `grid` by second-order central differences, in world
 * space (OpenVDB's `tools::curl`): a new vec3f grid with the active topology of `grid`,
 * background (0, 0, 0), the same transform, no name, `vector_type` "covariant".
 *
 * Ownership: `*curl_out` is a new handle owned by the caller; free it with
 * `oxvdb_grid_vec3f_free`. Threads: reads `grid`; runs in parallel inside.
 */
oxvdb_status oxvdb_grid_vec3f_curl(const oxvdb_grid_vec3f *grid, oxvdb_grid_vec3f **curl_out);

/**
 * The length of every active vector of `grid` (OpenVDB's `tools::magnitude`): a new
 * float grid with the active topology of `grid`, whose active tiles stay tiles of their
 * value's length; the background is the length of `grid`'s background.
 *
 * Ownership: `*magnitude_out` is a new handle owned by the caller; free it with
 * `oxvdb_grid_f32_free`. Threads: reads `grid`; runs in parallel inside.
 */
oxvdb_status oxvdb_grid_vec3f_magnitude(const oxvdb_grid_vec3f *grid,
                                        oxvdb_grid_f32 **magnitude_out);

/**
 * Writes the defaults (OpenVDB's: half width 3, radius 1, radius scale 1, min radius
 * 1.5, max radius 100, no trails, trail delta 1, velocity scale 1) to `*options_out`.
 *
 * Ownership: writes the caller's struct. Threads: any thread.
 */
oxvdb_status oxvdb_particles_options_default(oxvdb_particles_options *options_out);

/**
 * Rasterizes `n` particles into a new `f32` narrow-band level set of
 * `voxel_size` (OpenVDB's `particlesToSdf`, or `particleTrailsToSdf` with
 * `options->trails`): the CSG union of a sphere per particle at
 * `positions[i]` with radius `radii[i]` (world units; NULL: every particle
 * has `options->radius`), times `options->radius_scale`. With trails, each
 * particle is a trail of shrinking spheres against `velocities[i]` (world
 * units; ignored without trails). Particles whose radius in voxels is under
 * `min_radius` or over `max_radius` are left out and counted. Active signed
 * distances within `half_width` voxels of the surface, inactive
 * -background inside the spheres and +background (`half_width *
 * voxel_size`) elsewhere, pruned; linear transform of `voxel_size`; class
 * "level set". `n == 0` gives an empty grid.
 *
 * Fails with OXVDB_STATUS_NULL_POINTER if `positions` is NULL with `n > 0`,
 * or `velocities` with trails; OXVDB_STATUS_INVALID_ARGUMENT for a voxel
 * size that is not positive and finite, options out of range, a NaN or
 * infinite position or velocity, a negative, NaN or infinite radius, or a
 * sphere reaching beyond 2^30 voxels.
 *
 * Ownership: borrows `positions[0..n]`, `radii[0..n]` and
 * `velocities[0..n]` (each unless NULL) and `*options` for the call;
 * `*grid_out` is a new handle owned by the caller (free it with `_free`);
 * writes `*report_out` unless NULL. Threads: runs on the library's thread
 * pool; the result is the same at any thread count.
 */
oxvdb_status oxvdb_particles_to_level_set_f32(const float (*positions)[3],
                                              const float *radii,
                                              const float (*velocities)[3],
                                              size_t n,
                                              double voxel_size,
                                              const oxvdb_particles_options *options,
                                              oxvdb_grid_f32 **grid_out,
                                              oxvdb_particles_report *report_out);

/**
 * Rasterizes `n` particles into a new `f64` narrow-band level set of
 * `voxel_size` (OpenVDB's `particlesToSdf`, or `particleTrailsToSdf` with
 * `options->trails`): the CSG union of a sphere per particle at
 * `positions[i]` with radius `radii[i]` (world units; NULL: every particle
 * has `options->radius`), times `options->radius_scale`. With trails, each
 * particle is a trail of shrinking spheres against `velocities[i]` (world
 * units; ignored without trails). Particles whose radius in voxels is under
 * `min_radius` or over `max_radius` are left out and counted. Active signed
 * distances within `half_width` voxels of the surface, inactive
 * -background inside the spheres and +background (`half_width *
 * voxel_size`) elsewhere, pruned; linear transform of `voxel_size`; class
 * "level set". `n == 0` gives an empty grid.
 *
 * Fails with OXVDB_STATUS_NULL_POINTER if `positions` is NULL with `n > 0`,
 * or `velocities` with trails; OXVDB_STATUS_INVALID_ARGUMENT for a voxel
 * size that is not positive and finite, options out of range, a NaN or
 * infinite position or velocity, a negative, NaN or infinite radius, or a
 * sphere reaching beyond 2^30 voxels.
 *
 * Ownership: borrows `positions[0..n]`, `radii[0..n]` and
 * `velocities[0..n]` (each unless NULL) and `*options` for the call;
 * `*grid_out` is a new handle owned by the caller (free it with `_free`);
 * writes `*report_out` unless NULL. Threads: runs on the library's thread
 * pool; the result is the same at any thread count.
 */
oxvdb_status oxvdb_particles_to_level_set_f64(const float (*positions)[3],
                                              const float *radii,
                                              const float (*velocities)[3],
                                              size_t n,
                                              double voxel_size,
                                              const oxvdb_particles_options *options,
                                              oxvdb_grid_f64 **grid_out,
                                              oxvdb_particles_report *report_out);

/**
 * Intersects `n` rays with the isosurface of level set `grid`: ray `i` is
 * `origins[i] + t * directions[i]` for t in [1e-9, DBL_MAX] (OpenVDB's default
 * ray), in the space `options->space` says. The search is OpenVDB's
 * `LevelSetRayIntersector` (hierarchical DDA to the leaves, trilinear samples
 * where the ray leaves each voxel near the surface, linear interpolation at the
 * first sign change, `options->iterations` refinements); `options->crossing`
 * picks the nearest crossing or the farthest. NULL `options`: world space, the
 * nearest crossing, isovalue 0, no refinement.
 *
 * Outputs, each NULL or an array of `n`: `hit_out[i]` 1 or 0; on a hit only,
 * `t_out[i]` (the ray's own parameter: in world space the parameter of
 * `origin + t * direction` as given, OpenVDB's world time when the direction has
 * unit length), `position_out[i]` (the crossing point) and `normal_out[i]` (unit
 * gradient of the trilinear field there, pointing to larger values; world space:
 * mapped through the transform; zero where the gradient vanishes). On a miss
 * `t_out`, `position_out` and `normal_out` are left untouched. Rays with a
 * zero, infinite or NaN origin or direction miss.
 *
 * Fails with OXVDB_STATUS_INVALID_ARGUMENT, writing nothing, unless `grid` has
 * class "level set", uniform voxels and active values, and the isovalue lies
 * strictly inside (-background, background); or if `options->iterations` is
 * over 64 or `n` rays do not fit in memory. Unknown enum values fail with
 * OXVDB_STATUS_INVALID_ENUM. `n == 0` allows NULL arrays.
 *
 * Ownership: borrows the arrays for the call. Threads: reads `grid` (any
 * number of threads may call on one grid at once); runs in parallel inside, in
 * chunks of rays with one query each, on the library's thread pool; every
 * result is the same at any thread count.
 */
oxvdb_status oxvdb_grid_f32_intersect_rays(const oxvdb_grid_f32 *grid,
                                           const oxvdb_ray_options *options,
                                           size_t n,
                                           const double (*origins)[3],
                                           const double (*directions)[3],
                                           uint8_t *hit_out,
                                           double *t_out,
                                           double (*position_out)[3],
                                           double (*normal_out)[3]);

/**
 * Every crossing of one ray with the isosurface of level set `grid`, in order
 * along the ray: the times (as `_intersect_rays` reports them, in the space
 * `options->space` says; `options->crossing` is checked but not used) into
 * `times_out[0 .. *count_out]`. `origin` and `direction` are 3 doubles each.
 * `*count_out` receives the number of crossings; when it is over `capacity` the
 * call fails with OXVDB_STATUS_BUFFER_TOO_SMALL, still writing `*count_out` (the
 * total) but nothing to `times_out`: call again with a larger buffer. `times_out`
 * may be NULL when `capacity` is 0. Other failures as `_intersect_rays`, writing
 * nothing.
 *
 * Ownership: borrows the arrays for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f32_ray_crossings(const oxvdb_grid_f32 *grid,
                                          const oxvdb_ray_options *options,
                                          const double *origin,
                                          const double *direction,
                                          double *times_out,
                                          size_t capacity,
                                          size_t *count_out);

/**
 * Intersects `n` rays with the isosurface of level set `grid`: ray `i` is
 * `origins[i] + t * directions[i]` for t in [1e-9, DBL_MAX] (OpenVDB's default
 * ray), in the space `options->space` says. The search is OpenVDB's
 * `LevelSetRayIntersector` (hierarchical DDA to the leaves, trilinear samples
 * where the ray leaves each voxel near the surface, linear interpolation at the
 * first sign change, `options->iterations` refinements); `options->crossing`
 * picks the nearest crossing or the farthest. NULL `options`: world space, the
 * nearest crossing, isovalue 0, no refinement.
 *
 * Outputs, each NULL or an array of `n`: `hit_out[i]` 1 or 0; on a hit only,
 * `t_out[i]` (the ray's own parameter: in world space the parameter of
 * `origin + t * direction` as given, OpenVDB's world time when the direction has
 * unit length), `position_out[i]` (the crossing point) and `normal_out[i]` (unit
 * gradient of the trilinear field there, pointing to larger values; world space:
 * mapped through the transform; zero where the gradient vanishes). On a miss
 * `t_out`, `position_out` and `normal_out` are left untouched. Rays with a
 * zero, infinite or NaN origin or direction miss.
 *
 * Fails with OXVDB_STATUS_INVALID_ARGUMENT, writing nothing, unless `grid` has
 * class "level set", uniform voxels and active values, and the isovalue lies
 * strictly inside (-background, background); or if `options->iterations` is
 * over 64 or `n` rays do not fit in memory. Unknown enum values fail with
 * OXVDB_STATUS_INVALID_ENUM. `n == 0` allows NULL arrays.
 *
 * Ownership: borrows the arrays for the call. Threads: reads `grid` (any
 * number of threads may call on one grid at once); runs in parallel inside, in
 * chunks of rays with one query each, on the library's thread pool; every
 * result is the same at any thread count.
 */
oxvdb_status oxvdb_grid_f64_intersect_rays(const oxvdb_grid_f64 *grid,
                                           const oxvdb_ray_options *options,
                                           size_t n,
                                           const double (*origins)[3],
                                           const double (*directions)[3],
                                           uint8_t *hit_out,
                                           double *t_out,
                                           double (*position_out)[3],
                                           double (*normal_out)[3]);

/**
 * Every crossing of one ray with the isosurface of level set `grid`, in order
 * along the ray: the times (as `_intersect_rays` reports them, in the space
 * `options->space` says; `options->crossing` is checked but not used) into
 * `times_out[0 .. *count_out]`. `origin` and `direction` are 3 doubles each.
 * `*count_out` receives the number of crossings; when it is over `capacity` the
 * call fails with OXVDB_STATUS_BUFFER_TOO_SMALL, still writing `*count_out` (the
 * total) but nothing to `times_out`: call again with a larger buffer. `times_out`
 * may be NULL when `capacity` is 0. Other failures as `_intersect_rays`, writing
 * nothing.
 *
 * Ownership: borrows the arrays for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f64_ray_crossings(const oxvdb_grid_f64 *grid,
                                          const oxvdb_ray_options *options,
                                          const double *origin,
                                          const double *direction,
                                          double *times_out,
                                          size_t capacity,
                                          size_t *count_out);

/**
 * The spans of `n` rays over the active regions of `grid` (OpenVDB's
 * `VolumeRayIntersector::hits`): ray `i` is `origins[i] + t * directions[i]`
 * for t in [1e-9, DBL_MAX], in `space` (an `oxvdb_ray_space`); a span is an
 * interval of times [t0, t1] where the ray crosses leaves and active tiles of
 * the grid's topology, its active voxels first dilated by `dilation` (at most
 * 64) face-neighbour steps (tiles left alone) to cover interpolation kernels.
 * Spans are resolved to leaves and tiles, not voxels, and come in order along
 * each ray. Times are the ray's own parameter in the space given: in world
 * space the parameter of `origin + t * direction` as given (OpenVDB's `hits`
 * report index-space times of the normalized index ray: those times over the
 * index length of `direction`), in index space the parameter of the index
 * ray as given, equal to OpenVDB's.
 *
 * The spans of ray `i` go to `spans_out[offsets_out[i] .. offsets_out[i + 1]]`,
 * each as {t0, t1}; `offsets_out` has `n + 1` entries (`offsets_out[0] == 0`,
 * `offsets_out[n]` the total). When the total is over `capacity` the call fails
 * with OXVDB_STATUS_BUFFER_TOO_SMALL, still filling `offsets_out` (so
 * `offsets_out[n]` is the capacity needed) but writing nothing to `spans_out`.
 * `spans_out` may be NULL when `capacity` is 0; origins and directions when `n` is
 * 0. Rays with a zero, infinite or NaN origin or direction have no spans.
 *
 * Fails with OXVDB_STATUS_INVALID_ARGUMENT, writing nothing, unless the grid has
 * uniform voxels and active values, or if `dilation` is over 64 or `n` rays do
 * not fit in memory; a bad `space` with OXVDB_STATUS_INVALID_ENUM. Each call
 * copies (and dilates) the grid's topology once: batch rays into few calls.
 *
 * Ownership: borrows the arrays for the call. Threads: reads `grid` (any
 * number of threads may call on one grid at once); runs in parallel inside, in
 * chunks of rays with one query each, on the library's thread pool.
 */
oxvdb_status oxvdb_grid_f32_volume_spans(const oxvdb_grid_f32 *grid,
                                         uint32_t space,
                                         uint32_t dilation,
                                         size_t n,
                                         const double (*origins)[3],
                                         const double (*directions)[3],
                                         double (*spans_out)[2],
                                         size_t capacity,
                                         size_t *offsets_out);

/**
 * The spans of `n` rays over the active regions of `grid` (OpenVDB's
 * `VolumeRayIntersector::hits`): ray `i` is `origins[i] + t * directions[i]`
 * for t in [1e-9, DBL_MAX], in `space` (an `oxvdb_ray_space`); a span is an
 * interval of times [t0, t1] where the ray crosses leaves and active tiles of
 * the grid's topology, its active voxels first dilated by `dilation` (at most
 * 64) face-neighbour steps (tiles left alone) to cover interpolation kernels.
 * Spans are resolved to leaves and tiles, not voxels, and come in order along
 * each ray. Times are the ray's own parameter in the space given: in world
 * space the parameter of `origin + t * direction` as given (OpenVDB's `hits`
 * report index-space times of the normalized index ray: those times over the
 * index length of `direction`), in index space the parameter of the index
 * ray as given, equal to OpenVDB's.
 *
 * The spans of ray `i` go to `spans_out[offsets_out[i] .. offsets_out[i + 1]]`,
 * each as {t0, t1}; `offsets_out` has `n + 1` entries (`offsets_out[0] == 0`,
 * `offsets_out[n]` the total). When the total is over `capacity` the call fails
 * with OXVDB_STATUS_BUFFER_TOO_SMALL, still filling `offsets_out` (so
 * `offsets_out[n]` is the capacity needed) but writing nothing to `spans_out`.
 * `spans_out` may be NULL when `capacity` is 0; origins and directions when `n` is
 * 0. Rays with a zero, infinite or NaN origin or direction have no spans.
 *
 * Fails with OXVDB_STATUS_INVALID_ARGUMENT, writing nothing, unless the grid has
 * uniform voxels and active values, or if `dilation` is over 64 or `n` rays do
 * not fit in memory; a bad `space` with OXVDB_STATUS_INVALID_ENUM. Each call
 * copies (and dilates) the grid's topology once: batch rays into few calls.
 *
 * Ownership: borrows the arrays for the call. Threads: reads `grid` (any
 * number of threads may call on one grid at once); runs in parallel inside, in
 * chunks of rays with one query each, on the library's thread pool.
 */
oxvdb_status oxvdb_grid_f64_volume_spans(const oxvdb_grid_f64 *grid,
                                         uint32_t space,
                                         uint32_t dilation,
                                         size_t n,
                                         const double (*origins)[3],
                                         const double (*directions)[3],
                                         double (*spans_out)[2],
                                         size_t capacity,
                                         size_t *offsets_out);

/**
 * The spans of `n` rays over the active regions of `grid` (OpenVDB's
 * `VolumeRayIntersector::hits`): ray `i` is `origins[i] + t * directions[i]`
 * for t in [1e-9, DBL_MAX], in `space` (an `oxvdb_ray_space`); a span is an
 * interval of times [t0, t1] where the ray crosses leaves and active tiles of
 * the grid's topology, its active voxels first dilated by `dilation` (at most
 * 64) face-neighbour steps (tiles left alone) to cover interpolation kernels.
 * Spans are resolved to leaves and tiles, not voxels, and come in order along
 * each ray. Times are the ray's own parameter in the space given: in world
 * space the parameter of `origin + t * direction` as given (OpenVDB's `hits`
 * report index-space times of the normalized index ray: those times over the
 * index length of `direction`), in index space the parameter of the index
 * ray as given, equal to OpenVDB's.
 *
 * The spans of ray `i` go to `spans_out[offsets_out[i] .. offsets_out[i + 1]]`,
 * each as {t0, t1}; `offsets_out` has `n + 1` entries (`offsets_out[0] == 0`,
 * `offsets_out[n]` the total). When the total is over `capacity` the call fails
 * with OXVDB_STATUS_BUFFER_TOO_SMALL, still filling `offsets_out` (so
 * `offsets_out[n]` is the capacity needed) but writing nothing to `spans_out`.
 * `spans_out` may be NULL when `capacity` is 0; origins and directions when `n` is
 * 0. Rays with a zero, infinite or NaN origin or direction have no spans.
 *
 * Fails with OXVDB_STATUS_INVALID_ARGUMENT, writing nothing, unless the grid has
 * uniform voxels and active values, or if `dilation` is over 64 or `n` rays do
 * not fit in memory; a bad `space` with OXVDB_STATUS_INVALID_ENUM. Each call
 * copies (and dilates) the grid's topology once: batch rays into few calls.
 *
 * Ownership: borrows the arrays for the call. Threads: reads `grid` (any
 * number of threads may call on one grid at once); runs in parallel inside, in
 * chunks of rays with one query each, on the library's thread pool.
 */
oxvdb_status oxvdb_grid_i32_volume_spans(const oxvdb_grid_i32 *grid,
                                         uint32_t space,
                                         uint32_t dilation,
                                         size_t n,
                                         const double (*origins)[3],
                                         const double (*directions)[3],
                                         double (*spans_out)[2],
                                         size_t capacity,
                                         size_t *offsets_out);

/**
 * The spans of `n` rays over the active regions of `grid` (OpenVDB's
 * `VolumeRayIntersector::hits`): ray `i` is `origins[i] + t * directions[i]`
 * for t in [1e-9, DBL_MAX], in `space` (an `oxvdb_ray_space`); a span is an
 * interval of times [t0, t1] where the ray crosses leaves and active tiles of
 * the grid's topology, its active voxels first dilated by `dilation` (at most
 * 64) face-neighbour steps (tiles left alone) to cover interpolation kernels.
 * Spans are resolved to leaves and tiles, not voxels, and come in order along
 * each ray. Times are the ray's own parameter in the space given: in world
 * space the parameter of `origin + t * direction` as given (OpenVDB's `hits`
 * report index-space times of the normalized index ray: those times over the
 * index length of `direction`), in index space the parameter of the index
 * ray as given, equal to OpenVDB's.
 *
 * The spans of ray `i` go to `spans_out[offsets_out[i] .. offsets_out[i + 1]]`,
 * each as {t0, t1}; `offsets_out` has `n + 1` entries (`offsets_out[0] == 0`,
 * `offsets_out[n]` the total). When the total is over `capacity` the call fails
 * with OXVDB_STATUS_BUFFER_TOO_SMALL, still filling `offsets_out` (so
 * `offsets_out[n]` is the capacity needed) but writing nothing to `spans_out`.
 * `spans_out` may be NULL when `capacity` is 0; origins and directions when `n` is
 * 0. Rays with a zero, infinite or NaN origin or direction have no spans.
 *
 * Fails with OXVDB_STATUS_INVALID_ARGUMENT, writing nothing, unless the grid has
 * uniform voxels and active values, or if `dilation` is over 64 or `n` rays do
 * not fit in memory; a bad `space` with OXVDB_STATUS_INVALID_ENUM. Each call
 * copies (and dilates) the grid's topology once: batch rays into few calls.
 *
 * Ownership: borrows the arrays for the call. Threads: reads `grid` (any
 * number of threads may call on one grid at once); runs in parallel inside, in
 * chunks of rays with one query each, on the library's thread pool.
 */
oxvdb_status oxvdb_grid_i64_volume_spans(const oxvdb_grid_i64 *grid,
                                         uint32_t space,
                                         uint32_t dilation,
                                         size_t n,
                                         const double (*origins)[3],
                                         const double (*directions)[3],
                                         double (*spans_out)[2],
                                         size_t capacity,
                                         size_t *offsets_out);

/**
 * The spans of `n` rays over the active regions of `grid` (OpenVDB's
 * `VolumeRayIntersector::hits`): ray `i` is `origins[i] + t * directions[i]`
 * for t in [1e-9, DBL_MAX], in `space` (an `oxvdb_ray_space`); a span is an
 * interval of times [t0, t1] where the ray crosses leaves and active tiles of
 * the grid's topology, its active voxels first dilated by `dilation` (at most
 * 64) face-neighbour steps (tiles left alone) to cover interpolation kernels.
 * Spans are resolved to leaves and tiles, not voxels, and come in order along
 * each ray. Times are the ray's own parameter in the space given: in world
 * space the parameter of `origin + t * direction` as given (OpenVDB's `hits`
 * report index-space times of the normalized index ray: those times over the
 * index length of `direction`), in index space the parameter of the index
 * ray as given, equal to OpenVDB's.
 *
 * The spans of ray `i` go to `spans_out[offsets_out[i] .. offsets_out[i + 1]]`,
 * each as {t0, t1}; `offsets_out` has `n + 1` entries (`offsets_out[0] == 0`,
 * `offsets_out[n]` the total). When the total is over `capacity` the call fails
 * with OXVDB_STATUS_BUFFER_TOO_SMALL, still filling `offsets_out` (so
 * `offsets_out[n]` is the capacity needed) but writing nothing to `spans_out`.
 * `spans_out` may be NULL when `capacity` is 0; origins and directions when `n` is
 * 0. Rays with a zero, infinite or NaN origin or direction have no spans.
 *
 * Fails with OXVDB_STATUS_INVALID_ARGUMENT, writing nothing, unless the grid has
 * uniform voxels and active values, or if `dilation` is over 64 or `n` rays do
 * not fit in memory; a bad `space` with OXVDB_STATUS_INVALID_ENUM. Each call
 * copies (and dilates) the grid's topology once: batch rays into few calls.
 *
 * Ownership: borrows the arrays for the call. Threads: reads `grid` (any
 * number of threads may call on one grid at once); runs in parallel inside, in
 * chunks of rays with one query each, on the library's thread pool.
 */
oxvdb_status oxvdb_grid_bool_volume_spans(const oxvdb_grid_bool *grid,
                                          uint32_t space,
                                          uint32_t dilation,
                                          size_t n,
                                          const double (*origins)[3],
                                          const double (*directions)[3],
                                          double (*spans_out)[2],
                                          size_t capacity,
                                          size_t *offsets_out);

/**
 * The spans of `n` rays over the active regions of `grid` (OpenVDB's
 * `VolumeRayIntersector::hits`): ray `i` is `origins[i] + t * directions[i]`
 * for t in [1e-9, DBL_MAX], in `space` (an `oxvdb_ray_space`); a span is an
 * interval of times [t0, t1] where the ray crosses leaves and active tiles of
 * the grid's topology, its active voxels first dilated by `dilation` (at most
 * 64) face-neighbour steps (tiles left alone) to cover interpolation kernels.
 * Spans are resolved to leaves and tiles, not voxels, and come in order along
 * each ray. Times are the ray's own parameter in the space given: in world
 * space the parameter of `origin + t * direction` as given (OpenVDB's `hits`
 * report index-space times of the normalized index ray: those times over the
 * index length of `direction`), in index space the parameter of the index
 * ray as given, equal to OpenVDB's.
 *
 * The spans of ray `i` go to `spans_out[offsets_out[i] .. offsets_out[i + 1]]`,
 * each as {t0, t1}; `offsets_out` has `n + 1` entries (`offsets_out[0] == 0`,
 * `offsets_out[n]` the total). When the total is over `capacity` the call fails
 * with OXVDB_STATUS_BUFFER_TOO_SMALL, still filling `offsets_out` (so
 * `offsets_out[n]` is the capacity needed) but writing nothing to `spans_out`.
 * `spans_out` may be NULL when `capacity` is 0; origins and directions when `n` is
 * 0. Rays with a zero, infinite or NaN origin or direction have no spans.
 *
 * Fails with OXVDB_STATUS_INVALID_ARGUMENT, writing nothing, unless the grid has
 * uniform voxels and active values, or if `dilation` is over 64 or `n` rays do
 * not fit in memory; a bad `space` with OXVDB_STATUS_INVALID_ENUM. Each call
 * copies (and dilates) the grid's topology once: batch rays into few calls.
 *
 * Ownership: borrows the arrays for the call. Threads: reads `grid` (any
 * number of threads may call on one grid at once); runs in parallel inside, in
 * chunks of rays with one query each, on the library's thread pool.
 */
oxvdb_status oxvdb_grid_vec3f_volume_spans(const oxvdb_grid_vec3f *grid,
                                           uint32_t space,
                                           uint32_t dilation,
                                           size_t n,
                                           const double (*origins)[3],
                                           const double (*directions)[3],
                                           double (*spans_out)[2],
                                           size_t capacity,
                                           size_t *offsets_out);

/**
 * The spans of `n` rays over the active regions of `grid` (OpenVDB's
 * `VolumeRayIntersector::hits`): ray `i` is `origins[i] + t * directions[i]`
 * for t in [1e-9, DBL_MAX], in `space` (an `oxvdb_ray_space`); a span is an
 * interval of times [t0, t1] where the ray crosses leaves and active tiles of
 * the grid's topology, its active voxels first dilated by `dilation` (at most
 * 64) face-neighbour steps (tiles left alone) to cover interpolation kernels.
 * Spans are resolved to leaves and tiles, not voxels, and come in order along
 * each ray. Times are the ray's own parameter in the space given: in world
 * space the parameter of `origin + t * direction` as given (OpenVDB's `hits`
 * report index-space times of the normalized index ray: those times over the
 * index length of `direction`), in index space the parameter of the index
 * ray as given, equal to OpenVDB's.
 *
 * The spans of ray `i` go to `spans_out[offsets_out[i] .. offsets_out[i + 1]]`,
 * each as {t0, t1}; `offsets_out` has `n + 1` entries (`offsets_out[0] == 0`,
 * `offsets_out[n]` the total). When the total is over `capacity` the call fails
 * with OXVDB_STATUS_BUFFER_TOO_SMALL, still filling `offsets_out` (so
 * `offsets_out[n]` is the capacity needed) but writing nothing to `spans_out`.
 * `spans_out` may be NULL when `capacity` is 0; origins and directions when `n` is
 * 0. Rays with a zero, infinite or NaN origin or direction have no spans.
 *
 * Fails with OXVDB_STATUS_INVALID_ARGUMENT, writing nothing, unless the grid has
 * uniform voxels and active values, or if `dilation` is over 64 or `n` rays do
 * not fit in memory; a bad `space` with OXVDB_STATUS_INVALID_ENUM. Each call
 * copies (and dilates) the grid's topology once: batch rays into few calls.
 *
 * Ownership: borrows the arrays for the call. Threads: reads `grid` (any
 * number of threads may call on one grid at once); runs in parallel inside, in
 * chunks of rays with one query each, on the library's thread pool.
 */
oxvdb_status oxvdb_grid_mask_volume_spans(const oxvdb_grid_mask *grid,
                                          uint32_t space,
                                          uint32_t dilation,
                                          size_t n,
                                          const double (*origins)[3],
                                          const double (*directions)[3],
                                          double (*spans_out)[2],
                                          size_t capacity,
                                          size_t *offsets_out);

/**
 * The value of `grid` at `point` interpolated by `sampler` (an `oxvdb_sampler`),
 * `point` in `space` (an `oxvdb_space`); bad enums fail with
 * OXVDB_STATUS_INVALID_ENUM. Inactive voxels and the background take part like
 * any value, as in OpenVDB.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f32_sample(const oxvdb_grid_f32 *grid,
                                   uint32_t sampler,
                                   uint32_t space,
                                   oxvdb_vec3d point,
                                   float *value_out);

/**
 * Samples `grid` at `n` points (`points[i]` into `values_out[i]`) as `_sample`
 * does, in parallel; each value equals the single-point call's. `n == 0` allows
 * NULL arrays; the arrays must not overlap.
 *
 * Ownership: borrows the arrays for the call. Threads: reads `grid`; runs in
 * parallel inside.
 */
oxvdb_status oxvdb_grid_f32_sample_batch(const oxvdb_grid_f32 *grid,
                                         uint32_t sampler,
                                         uint32_t space,
                                         const oxvdb_vec3d *points,
                                         size_t n,
                                         float *values_out);

/**
 * The value of `grid` at `point` interpolated by `sampler` (an `oxvdb_sampler`),
 * `point` in `space` (an `oxvdb_space`); bad enums fail with
 * OXVDB_STATUS_INVALID_ENUM. Inactive voxels and the background take part like
 * any value, as in OpenVDB.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_f64_sample(const oxvdb_grid_f64 *grid,
                                   uint32_t sampler,
                                   uint32_t space,
                                   oxvdb_vec3d point,
                                   double *value_out);

/**
 * Samples `grid` at `n` points (`points[i]` into `values_out[i]`) as `_sample`
 * does, in parallel; each value equals the single-point call's. `n == 0` allows
 * NULL arrays; the arrays must not overlap.
 *
 * Ownership: borrows the arrays for the call. Threads: reads `grid`; runs in
 * parallel inside.
 */
oxvdb_status oxvdb_grid_f64_sample_batch(const oxvdb_grid_f64 *grid,
                                         uint32_t sampler,
                                         uint32_t space,
                                         const oxvdb_vec3d *points,
                                         size_t n,
                                         double *values_out);

/**
 * The value of `grid` at `point` interpolated by `sampler` (an `oxvdb_sampler`),
 * `point` in `space` (an `oxvdb_space`); bad enums fail with
 * OXVDB_STATUS_INVALID_ENUM. Inactive voxels and the background take part like
 * any value, as in OpenVDB.
 *
 * Ownership: borrows `grid` for the call. Threads: reads `grid`.
 */
oxvdb_status oxvdb_grid_vec3f_sample(const oxvdb_grid_vec3f *grid,
                                     uint32_t sampler,
                                     uint32_t space,
                                     oxvdb_vec3d point,
                                     oxvdb_vec3f *value_out);

/**
 * Samples `grid` at `n` points (`points[i]` into `values_out[i]`) as `_sample`
 * does, in parallel; each value equals the single-point call's. `n == 0` allows
 * NULL arrays; the arrays must not overlap.
 *
 * Ownership: borrows the arrays for the call. Threads: reads `grid`; runs in
 * parallel inside.
 */
oxvdb_status oxvdb_grid_vec3f_sample_batch(const oxvdb_grid_vec3f *grid,
                                           uint32_t sampler,
                                           uint32_t space,
                                           const oxvdb_vec3d *points,
                                           size_t n,
                                           oxvdb_vec3f *values_out);

/**
 * Changes the active set of `a` by that of `b` (`op`, an `oxvdb_topology_op`; `b` a f32 grid), as OpenVDB's topologyUnion / 
 * topologyIntersection / topologyDifference: only active states change; where
 * a node or tile appears in `a` it takes `a`'s value there (a tile's value or
 * the background). Nothing is pruned. `b` is left unchanged and may be `a`
 * itself. Frees nodes of `a` (its accessors forget their caches; iterators and
 * cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_f32_topology_f32(oxvdb_grid_f32 *a,
                                         const oxvdb_grid_f32 *b,
                                         uint32_t op);

/**
 * Changes the active set of `a` by that of `b` (`op`, an `oxvdb_topology_op`; `b` a f64 grid), as OpenVDB's topologyUnion / 
 * topologyIntersection / topologyDifference: only active states change; where
 * a node or tile appears in `a` it takes `a`'s value there (a tile's value or
 * the background). Nothing is pruned. `b` is left unchanged and may be `a`
 * itself. Frees nodes of `a` (its accessors forget their caches; iterators and
 * cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_f32_topology_f64(oxvdb_grid_f32 *a,
                                         const oxvdb_grid_f64 *b,
                                         uint32_t op);

/**
 * Changes the active set of `a` by that of `b` (`op`, an `oxvdb_topology_op`; `b` a i32 grid), as OpenVDB's topologyUnion / 
 * topologyIntersection / topologyDifference: only active states change; where
 * a node or tile appears in `a` it takes `a`'s value there (a tile's value or
 * the background). Nothing is pruned. `b` is left unchanged and may be `a`
 * itself. Frees nodes of `a` (its accessors forget their caches; iterators and
 * cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_f32_topology_i32(oxvdb_grid_f32 *a,
                                         const oxvdb_grid_i32 *b,
                                         uint32_t op);

/**
 * Changes the active set of `a` by that of `b` (`op`, an `oxvdb_topology_op`; `b` a i64 grid), as OpenVDB's topologyUnion / 
 * topologyIntersection / topologyDifference: only active states change; where
 * a node or tile appears in `a` it takes `a`'s value there (a tile's value or
 * the background). Nothing is pruned. `b` is left unchanged and may be `a`
 * itself. Frees nodes of `a` (its accessors forget their caches; iterators and
 * cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_f32_topology_i64(oxvdb_grid_f32 *a,
                                         const oxvdb_grid_i64 *b,
                                         uint32_t op);

/**
 * Changes the active set of `a` by that of `b` (`op`, an `oxvdb_topology_op`; `b` a bool grid), as OpenVDB's topologyUnion / 
 * topologyIntersection / topologyDifference: only active states change; where
 * a node or tile appears in `a` it takes `a`'s value there (a tile's value or
 * the background). Nothing is pruned. `b` is left unchanged and may be `a`
 * itself. Frees nodes of `a` (its accessors forget their caches; iterators and
 * cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_f32_topology_bool(oxvdb_grid_f32 *a,
                                          const oxvdb_grid_bool *b,
                                          uint32_t op);

/**
 * Changes the active set of `a` by that of `b` (`op`, an `oxvdb_topology_op`; `b` a vec3f grid), as OpenVDB's topologyUnion / 
 * topologyIntersection / topologyDifference: only active states change; where
 * a node or tile appears in `a` it takes `a`'s value there (a tile's value or
 * the background). Nothing is pruned. `b` is left unchanged and may be `a`
 * itself. Frees nodes of `a` (its accessors forget their caches; iterators and
 * cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_f32_topology_vec3f(oxvdb_grid_f32 *a,
                                           const oxvdb_grid_vec3f *b,
                                           uint32_t op);

/**
 * Changes the active set of `a` by that of `b` (`op`, an `oxvdb_topology_op`; `b` a mask grid), as OpenVDB's topologyUnion / 
 * topologyIntersection / topologyDifference: only active states change; where
 * a node or tile appears in `a` it takes `a`'s value there (a tile's value or
 * the background). Nothing is pruned. `b` is left unchanged and may be `a`
 * itself. Frees nodes of `a` (its accessors forget their caches; iterators and
 * cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_f32_topology_mask(oxvdb_grid_f32 *a,
                                          const oxvdb_grid_mask *b,
                                          uint32_t op);

/**
 * Changes the active set of `a` by that of `b` (`op`, an `oxvdb_topology_op`; `b` a f32 grid), as OpenVDB's topologyUnion / 
 * topologyIntersection / topologyDifference: only active states change; where
 * a node or tile appears in `a` it takes `a`'s value there (a tile's value or
 * the background). Nothing is pruned. `b` is left unchanged and may be `a`
 * itself. Frees nodes of `a` (its accessors forget their caches; iterators and
 * cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_f64_topology_f32(oxvdb_grid_f64 *a,
                                         const oxvdb_grid_f32 *b,
                                         uint32_t op);

/**
 * Changes the active set of `a` by that of `b` (`op`, an `oxvdb_topology_op`; `b` a f64 grid), as OpenVDB's topologyUnion / 
 * topologyIntersection / topologyDifference: only active states change; where
 * a node or tile appears in `a` it takes `a`'s value there (a tile's value or
 * the background). Nothing is pruned. `b` is left unchanged and may be `a`
 * itself. Frees nodes of `a` (its accessors forget their caches; iterators and
 * cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_f64_topology_f64(oxvdb_grid_f64 *a,
                                         const oxvdb_grid_f64 *b,
                                         uint32_t op);

/**
 * Changes the active set of `a` by that of `b` (`op`, an `oxvdb_topology_op`; `b` a i32 grid), as OpenVDB's topologyUnion / 
 * topologyIntersection / topologyDifference: only active states change; where
 * a node or tile appears in `a` it takes `a`'s value there (a tile's value or
 * the background). Nothing is pruned. `b` is left unchanged and may be `a`
 * itself. Frees nodes of `a` (its accessors forget their caches; iterators and
 * cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_f64_topology_i32(oxvdb_grid_f64 *a,
                                         const oxvdb_grid_i32 *b,
                                         uint32_t op);

/**
 * Changes the active set of `a` by that of `b` (`op`, an `oxvdb_topology_op`; `b` a i64 grid), as OpenVDB's topologyUnion / 
 * topologyIntersection / topologyDifference: only active states change; where
 * a node or tile appears in `a` it takes `a`'s value there (a tile's value or
 * the background). Nothing is pruned. `b` is left unchanged and may be `a`
 * itself. Frees nodes of `a` (its accessors forget their caches; iterators and
 * cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_f64_topology_i64(oxvdb_grid_f64 *a,
                                         const oxvdb_grid_i64 *b,
                                         uint32_t op);

/**
 * Changes the active set of `a` by that of `b` (`op`, an `oxvdb_topology_op`; `b` a bool grid), as OpenVDB's topologyUnion / 
 * topologyIntersection / topologyDifference: only active states change; where
 * a node or tile appears in `a` it takes `a`'s value there (a tile's value or
 * the background). Nothing is pruned. `b` is left unchanged and may be `a`
 * itself. Frees nodes of `a` (its accessors forget their caches; iterators and
 * cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_f64_topology_bool(oxvdb_grid_f64 *a,
                                          const oxvdb_grid_bool *b,
                                          uint32_t op);

/**
 * Changes the active set of `a` by that of `b` (`op`, an `oxvdb_topology_op`; `b` a vec3f grid), as OpenVDB's topologyUnion / 
 * topologyIntersection / topologyDifference: only active states change; where
 * a node or tile appears in `a` it takes `a`'s value there (a tile's value or
 * the background). Nothing is pruned. `b` is left unchanged and may be `a`
 * itself. Frees nodes of `a` (its accessors forget their caches; iterators and
 * cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_f64_topology_vec3f(oxvdb_grid_f64 *a,
                                           const oxvdb_grid_vec3f *b,
                                           uint32_t op);

/**
 * Changes the active set of `a` by that of `b` (`op`, an `oxvdb_topology_op`; `b` a mask grid), as OpenVDB's topologyUnion / 
 * topologyIntersection / topologyDifference: only active states change; where
 * a node or tile appears in `a` it takes `a`'s value there (a tile's value or
 * the background). Nothing is pruned. `b` is left unchanged and may be `a`
 * itself. Frees nodes of `a` (its accessors forget their caches; iterators and
 * cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_f64_topology_mask(oxvdb_grid_f64 *a,
                                          const oxvdb_grid_mask *b,
                                          uint32_t op);

/**
 * Changes the active set of `a` by that of `b` (`op`, an `oxvdb_topology_op`; `b` a f32 grid), as OpenVDB's topologyUnion / 
 * topologyIntersection / topologyDifference: only active states change; where
 * a node or tile appears in `a` it takes `a`'s value there (a tile's value or
 * the background). Nothing is pruned. `b` is left unchanged and may be `a`
 * itself. Frees nodes of `a` (its accessors forget their caches; iterators and
 * cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_i32_topology_f32(oxvdb_grid_i32 *a,
                                         const oxvdb_grid_f32 *b,
                                         uint32_t op);

/**
 * Changes the active set of `a` by that of `b` (`op`, an `oxvdb_topology_op`; `b` a f64 grid), as OpenVDB's topologyUnion / 
 * topologyIntersection / topologyDifference: only active states change; where
 * a node or tile appears in `a` it takes `a`'s value there (a tile's value or
 * the background). Nothing is pruned. `b` is left unchanged and may be `a`
 * itself. Frees nodes of `a` (its accessors forget their caches; iterators and
 * cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_i32_topology_f64(oxvdb_grid_i32 *a,
                                         const oxvdb_grid_f64 *b,
                                         uint32_t op);

/**
 * Changes the active set of `a` by that of `b` (`op`, an `oxvdb_topology_op`; `b` a i32 grid), as OpenVDB's topologyUnion / 
 * topologyIntersection / topologyDifference: only active states change; where
 * a node or tile appears in `a` it takes `a`'s value there (a tile's value or
 * the background). Nothing is pruned. `b` is left unchanged and may be `a`
 * itself. Frees nodes of `a` (its accessors forget their caches; iterators and
 * cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_i32_topology_i32(oxvdb_grid_i32 *a,
                                         const oxvdb_grid_i32 *b,
                                         uint32_t op);

/**
 * Changes the active set of `a` by that of `b` (`op`, an `oxvdb_topology_op`; `b` a i64 grid), as OpenVDB's topologyUnion / 
 * topologyIntersection / topologyDifference: only active states change; where
 * a node or tile appears in `a` it takes `a`'s value there (a tile's value or
 * the background). Nothing is pruned. `b` is left unchanged and may be `a`
 * itself. Frees nodes of `a` (its accessors forget their caches; iterators and
 * cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_i32_topology_i64(oxvdb_grid_i32 *a,
                                         const oxvdb_grid_i64 *b,
                                         uint32_t op);

/**
 * Changes the active set of `a` by that of `b` (`op`, an `oxvdb_topology_op`; `b` a bool grid), as OpenVDB's topologyUnion / 
 * topologyIntersection / topologyDifference: only active states change; where
 * a node or tile appears in `a` it takes `a`'s value there (a tile's value or
 * the background). Nothing is pruned. `b` is left unchanged and may be `a`
 * itself. Frees nodes of `a` (its accessors forget their caches; iterators and
 * cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_i32_topology_bool(oxvdb_grid_i32 *a,
                                          const oxvdb_grid_bool *b,
                                          uint32_t op);

/**
 * Changes the active set of `a` by that of `b` (`op`, an `oxvdb_topology_op`; `b` a vec3f grid), as OpenVDB's topologyUnion / 
 * topologyIntersection / topologyDifference: only active states change; where
 * a node or tile appears in `a` it takes `a`'s value there (a tile's value or
 * the background). Nothing is pruned. `b` is left unchanged and may be `a`
 * itself. Frees nodes of `a` (its accessors forget their caches; iterators and
 * cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_i32_topology_vec3f(oxvdb_grid_i32 *a,
                                           const oxvdb_grid_vec3f *b,
                                           uint32_t op);

/**
 * Changes the active set of `a` by that of `b` (`op`, an `oxvdb_topology_op`; `b` a mask grid), as OpenVDB's topologyUnion / 
 * topologyIntersection / topologyDifference: only active states change; where
 * a node or tile appears in `a` it takes `a`'s value there (a tile's value or
 * the background). Nothing is pruned. `b` is left unchanged and may be `a`
 * itself. Frees nodes of `a` (its accessors forget their caches; iterators and
 * cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_i32_topology_mask(oxvdb_grid_i32 *a,
                                          const oxvdb_grid_mask *b,
                                          uint32_t op);

/**
 * Changes the active set of `a` by that of `b` (`op`, an `oxvdb_topology_op`; `b` a f32 grid), as OpenVDB's topologyUnion / 
 * topologyIntersection / topologyDifference: only active states change; where
 * a node or tile appears in `a` it takes `a`'s value there (a tile's value or
 * the background). Nothing is pruned. `b` is left unchanged and may be `a`
 * itself. Frees nodes of `a` (its accessors forget their caches; iterators and
 * cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_i64_topology_f32(oxvdb_grid_i64 *a,
                                         const oxvdb_grid_f32 *b,
                                         uint32_t op);

/**
 * Changes the active set of `a` by that of `b` (`op`, an `oxvdb_topology_op`; `b` a f64 grid), as OpenVDB's topologyUnion / 
 * topologyIntersection / topologyDifference: only active states change; where
 * a node or tile appears in `a` it takes `a`'s value there (a tile's value or
 * the background). Nothing is pruned. `b` is left unchanged and may be `a`
 * itself. Frees nodes of `a` (its accessors forget their caches; iterators and
 * cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_i64_topology_f64(oxvdb_grid_i64 *a,
                                         const oxvdb_grid_f64 *b,
                                         uint32_t op);

/**
 * Changes the active set of `a` by that of `b` (`op`, an `oxvdb_topology_op`; `b` a i32 grid), as OpenVDB's topologyUnion / 
 * topologyIntersection / topologyDifference: only active states change; where
 * a node or tile appears in `a` it takes `a`'s value there (a tile's value or
 * the background). Nothing is pruned. `b` is left unchanged and may be `a`
 * itself. Frees nodes of `a` (its accessors forget their caches; iterators and
 * cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_i64_topology_i32(oxvdb_grid_i64 *a,
                                         const oxvdb_grid_i32 *b,
                                         uint32_t op);

/**
 * Changes the active set of `a` by that of `b` (`op`, an `oxvdb_topology_op`; `b` a i64 grid), as OpenVDB's topologyUnion / 
 * topologyIntersection / topologyDifference: only active states change; where
 * a node or tile appears in `a` it takes `a`'s value there (a tile's value or
 * the background). Nothing is pruned. `b` is left unchanged and may be `a`
 * itself. Frees nodes of `a` (its accessors forget their caches; iterators and
 * cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_i64_topology_i64(oxvdb_grid_i64 *a,
                                         const oxvdb_grid_i64 *b,
                                         uint32_t op);

/**
 * Changes the active set of `a` by that of `b` (`op`, an `oxvdb_topology_op`; `b` a bool grid), as OpenVDB's topologyUnion / 
 * topologyIntersection / topologyDifference: only active states change; where
 * a node or tile appears in `a` it takes `a`'s value there (a tile's value or
 * the background). Nothing is pruned. `b` is left unchanged and may be `a`
 * itself. Frees nodes of `a` (its accessors forget their caches; iterators and
 * cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_i64_topology_bool(oxvdb_grid_i64 *a,
                                          const oxvdb_grid_bool *b,
                                          uint32_t op);

/**
 * Changes the active set of `a` by that of `b` (`op`, an `oxvdb_topology_op`; `b` a vec3f grid), as OpenVDB's topologyUnion / 
 * topologyIntersection / topologyDifference: only active states change; where
 * a node or tile appears in `a` it takes `a`'s value there (a tile's value or
 * the background). Nothing is pruned. `b` is left unchanged and may be `a`
 * itself. Frees nodes of `a` (its accessors forget their caches; iterators and
 * cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_i64_topology_vec3f(oxvdb_grid_i64 *a,
                                           const oxvdb_grid_vec3f *b,
                                           uint32_t op);

/**
 * Changes the active set of `a` by that of `b` (`op`, an `oxvdb_topology_op`; `b` a mask grid), as OpenVDB's topologyUnion / 
 * topologyIntersection / topologyDifference: only active states change; where
 * a node or tile appears in `a` it takes `a`'s value there (a tile's value or
 * the background). Nothing is pruned. `b` is left unchanged and may be `a`
 * itself. Frees nodes of `a` (its accessors forget their caches; iterators and
 * cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_i64_topology_mask(oxvdb_grid_i64 *a,
                                          const oxvdb_grid_mask *b,
                                          uint32_t op);

/**
 * Changes the active set of `a` by that of `b` (`op`, an `oxvdb_topology_op`; `b` a f32 grid), as OpenVDB's topologyUnion / 
 * topologyIntersection / topologyDifference: only active states change; where
 * a node or tile appears in `a` it takes `a`'s value there (a tile's value or
 * the background). Nothing is pruned. `b` is left unchanged and may be `a`
 * itself. Frees nodes of `a` (its accessors forget their caches; iterators and
 * cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_bool_topology_f32(oxvdb_grid_bool *a,
                                          const oxvdb_grid_f32 *b,
                                          uint32_t op);

/**
 * Changes the active set of `a` by that of `b` (`op`, an `oxvdb_topology_op`; `b` a f64 grid), as OpenVDB's topologyUnion / 
 * topologyIntersection / topologyDifference: only active states change; where
 * a node or tile appears in `a` it takes `a`'s value there (a tile's value or
 * the background). Nothing is pruned. `b` is left unchanged and may be `a`
 * itself. Frees nodes of `a` (its accessors forget their caches; iterators and
 * cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_bool_topology_f64(oxvdb_grid_bool *a,
                                          const oxvdb_grid_f64 *b,
                                          uint32_t op);

/**
 * Changes the active set of `a` by that of `b` (`op`, an `oxvdb_topology_op`; `b` a i32 grid), as OpenVDB's topologyUnion / 
 * topologyIntersection / topologyDifference: only active states change; where
 * a node or tile appears in `a` it takes `a`'s value there (a tile's value or
 * the background). Nothing is pruned. `b` is left unchanged and may be `a`
 * itself. Frees nodes of `a` (its accessors forget their caches; iterators and
 * cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_bool_topology_i32(oxvdb_grid_bool *a,
                                          const oxvdb_grid_i32 *b,
                                          uint32_t op);

/**
 * Changes the active set of `a` by that of `b` (`op`, an `oxvdb_topology_op`; `b` a i64 grid), as OpenVDB's topologyUnion / 
 * topologyIntersection / topologyDifference: only active states change; where
 * a node or tile appears in `a` it takes `a`'s value there (a tile's value or
 * the background). Nothing is pruned. `b` is left unchanged and may be `a`
 * itself. Frees nodes of `a` (its accessors forget their caches; iterators and
 * cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_bool_topology_i64(oxvdb_grid_bool *a,
                                          const oxvdb_grid_i64 *b,
                                          uint32_t op);

/**
 * Changes the active set of `a` by that of `b` (`op`, an `oxvdb_topology_op`; `b` a bool grid), as OpenVDB's topologyUnion / 
 * topologyIntersection / topologyDifference: only active states change; where
 * a node or tile appears in `a` it takes `a`'s value there (a tile's value or
 * the background). Nothing is pruned. `b` is left unchanged and may be `a`
 * itself. Frees nodes of `a` (its accessors forget their caches; iterators and
 * cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_bool_topology_bool(oxvdb_grid_bool *a,
                                           const oxvdb_grid_bool *b,
                                           uint32_t op);

/**
 * Changes the active set of `a` by that of `b` (`op`, an `oxvdb_topology_op`; `b` a vec3f grid), as OpenVDB's topologyUnion / 
 * topologyIntersection / topologyDifference: only active states change; where
 * a node or tile appears in `a` it takes `a`'s value there (a tile's value or
 * the background). Nothing is pruned. `b` is left unchanged and may be `a`
 * itself. Frees nodes of `a` (its accessors forget their caches; iterators and
 * cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_bool_topology_vec3f(oxvdb_grid_bool *a,
                                            const oxvdb_grid_vec3f *b,
                                            uint32_t op);

/**
 * Changes the active set of `a` by that of `b` (`op`, an `oxvdb_topology_op`; `b` a mask grid), as OpenVDB's topologyUnion / 
 * topologyIntersection / topologyDifference: only active states change; where
 * a node or tile appears in `a` it takes `a`'s value there (a tile's value or
 * the background). Nothing is pruned. `b` is left unchanged and may be `a`
 * itself. Frees nodes of `a` (its accessors forget their caches; iterators and
 * cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_bool_topology_mask(oxvdb_grid_bool *a,
                                           const oxvdb_grid_mask *b,
                                           uint32_t op);

/**
 * Changes the active set of `a` by that of `b` (`op`, an `oxvdb_topology_op`; `b` a f32 grid), as OpenVDB's topologyUnion / 
 * topologyIntersection / topologyDifference: only active states change; where
 * a node or tile appears in `a` it takes `a`'s value there (a tile's value or
 * the background). Nothing is pruned. `b` is left unchanged and may be `a`
 * itself. Frees nodes of `a` (its accessors forget their caches; iterators and
 * cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_vec3f_topology_f32(oxvdb_grid_vec3f *a,
                                           const oxvdb_grid_f32 *b,
                                           uint32_t op);

/**
 * Changes the active set of `a` by that of `b` (`op`, an `oxvdb_topology_op`; `b` a f64 grid), as OpenVDB's topologyUnion / 
 * topologyIntersection / topologyDifference: only active states change; where
 * a node or tile appears in `a` it takes `a`'s value there (a tile's value or
 * the background). Nothing is pruned. `b` is left unchanged and may be `a`
 * itself. Frees nodes of `a` (its accessors forget their caches; iterators and
 * cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_vec3f_topology_f64(oxvdb_grid_vec3f *a,
                                           const oxvdb_grid_f64 *b,
                                           uint32_t op);

/**
 * Changes the active set of `a` by that of `b` (`op`, an `oxvdb_topology_op`; `b` a i32 grid), as OpenVDB's topologyUnion / 
 * topologyIntersection / topologyDifference: only active states change; where
 * a node or tile appears in `a` it takes `a`'s value there (a tile's value or
 * the background). Nothing is pruned. `b` is left unchanged and may be `a`
 * itself. Frees nodes of `a` (its accessors forget their caches; iterators and
 * cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_vec3f_topology_i32(oxvdb_grid_vec3f *a,
                                           const oxvdb_grid_i32 *b,
                                           uint32_t op);

/**
 * Changes the active set of `a` by that of `b` (`op`, an `oxvdb_topology_op`; `b` a i64 grid), as OpenVDB's topologyUnion / 
 * topologyIntersection / topologyDifference: only active states change; where
 * a node or tile appears in `a` it takes `a`'s value there (a tile's value or
 * the background). Nothing is pruned. `b` is left unchanged and may be `a`
 * itself. Frees nodes of `a` (its accessors forget their caches; iterators and
 * cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_vec3f_topology_i64(oxvdb_grid_vec3f *a,
                                           const oxvdb_grid_i64 *b,
                                           uint32_t op);

/**
 * Changes the active set of `a` by that of `b` (`op`, an `oxvdb_topology_op`; `b` a bool grid), as OpenVDB's topologyUnion / 
 * topologyIntersection / topologyDifference: only active states change; where
 * a node or tile appears in `a` it takes `a`'s value there (a tile's value or
 * the background). Nothing is pruned. `b` is left unchanged and may be `a`
 * itself. Frees nodes of `a` (its accessors forget their caches; iterators and
 * cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_vec3f_topology_bool(oxvdb_grid_vec3f *a,
                                            const oxvdb_grid_bool *b,
                                            uint32_t op);

/**
 * Changes the active set of `a` by that of `b` (`op`, an `oxvdb_topology_op`; `b` a vec3f grid), as OpenVDB's topologyUnion / 
 * topologyIntersection / topologyDifference: only active states change; where
 * a node or tile appears in `a` it takes `a`'s value there (a tile's value or
 * the background). Nothing is pruned. `b` is left unchanged and may be `a`
 * itself. Frees nodes of `a` (its accessors forget their caches; iterators and
 * cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_vec3f_topology_vec3f(oxvdb_grid_vec3f *a,
                                             const oxvdb_grid_vec3f *b,
                                             uint32_t op);

/**
 * Changes the active set of `a` by that of `b` (`op`, an `oxvdb_topology_op`; `b` a mask grid), as OpenVDB's topologyUnion / 
 * topologyIntersection / topologyDifference: only active states change; where
 * a node or tile appears in `a` it takes `a`'s value there (a tile's value or
 * the background). Nothing is pruned. `b` is left unchanged and may be `a`
 * itself. Frees nodes of `a` (its accessors forget their caches; iterators and
 * cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_vec3f_topology_mask(oxvdb_grid_vec3f *a,
                                            const oxvdb_grid_mask *b,
                                            uint32_t op);

/**
 * Changes the active set of `a` by that of `b` (`op`, an `oxvdb_topology_op`; `b` a f32 grid), as OpenVDB's topologyUnion / 
 * topologyIntersection / topologyDifference: only active states change; where
 * a node or tile appears in `a` it takes `a`'s value there (a tile's value or
 * the background). Nothing is pruned. `b` is left unchanged and may be `a`
 * itself. Frees nodes of `a` (its accessors forget their caches; iterators and
 * cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_mask_topology_f32(oxvdb_grid_mask *a,
                                          const oxvdb_grid_f32 *b,
                                          uint32_t op);

/**
 * Changes the active set of `a` by that of `b` (`op`, an `oxvdb_topology_op`; `b` a f64 grid), as OpenVDB's topologyUnion / 
 * topologyIntersection / topologyDifference: only active states change; where
 * a node or tile appears in `a` it takes `a`'s value there (a tile's value or
 * the background). Nothing is pruned. `b` is left unchanged and may be `a`
 * itself. Frees nodes of `a` (its accessors forget their caches; iterators and
 * cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_mask_topology_f64(oxvdb_grid_mask *a,
                                          const oxvdb_grid_f64 *b,
                                          uint32_t op);

/**
 * Changes the active set of `a` by that of `b` (`op`, an `oxvdb_topology_op`; `b` a i32 grid), as OpenVDB's topologyUnion / 
 * topologyIntersection / topologyDifference: only active states change; where
 * a node or tile appears in `a` it takes `a`'s value there (a tile's value or
 * the background). Nothing is pruned. `b` is left unchanged and may be `a`
 * itself. Frees nodes of `a` (its accessors forget their caches; iterators and
 * cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_mask_topology_i32(oxvdb_grid_mask *a,
                                          const oxvdb_grid_i32 *b,
                                          uint32_t op);

/**
 * Changes the active set of `a` by that of `b` (`op`, an `oxvdb_topology_op`; `b` a i64 grid), as OpenVDB's topologyUnion / 
 * topologyIntersection / topologyDifference: only active states change; where
 * a node or tile appears in `a` it takes `a`'s value there (a tile's value or
 * the background). Nothing is pruned. `b` is left unchanged and may be `a`
 * itself. Frees nodes of `a` (its accessors forget their caches; iterators and
 * cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_mask_topology_i64(oxvdb_grid_mask *a,
                                          const oxvdb_grid_i64 *b,
                                          uint32_t op);

/**
 * Changes the active set of `a` by that of `b` (`op`, an `oxvdb_topology_op`; `b` a bool grid), as OpenVDB's topologyUnion / 
 * topologyIntersection / topologyDifference: only active states change; where
 * a node or tile appears in `a` it takes `a`'s value there (a tile's value or
 * the background). Nothing is pruned. `b` is left unchanged and may be `a`
 * itself. Frees nodes of `a` (its accessors forget their caches; iterators and
 * cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_mask_topology_bool(oxvdb_grid_mask *a,
                                           const oxvdb_grid_bool *b,
                                           uint32_t op);

/**
 * Changes the active set of `a` by that of `b` (`op`, an `oxvdb_topology_op`; `b` a vec3f grid), as OpenVDB's topologyUnion / 
 * topologyIntersection / topologyDifference: only active states change; where
 * a node or tile appears in `a` it takes `a`'s value there (a tile's value or
 * the background). Nothing is pruned. `b` is left unchanged and may be `a`
 * itself. Frees nodes of `a` (its accessors forget their caches; iterators and
 * cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_mask_topology_vec3f(oxvdb_grid_mask *a,
                                            const oxvdb_grid_vec3f *b,
                                            uint32_t op);

/**
 * Changes the active set of `a` by that of `b` (`op`, an `oxvdb_topology_op`; `b` a mask grid), as OpenVDB's topologyUnion / 
 * topologyIntersection / topologyDifference: only active states change; where
 * a node or tile appears in `a` it takes `a`'s value there (a tile's value or
 * the background). Nothing is pruned. `b` is left unchanged and may be `a`
 * itself. Frees nodes of `a` (its accessors forget their caches; iterators and
 * cursors go stale).
 *
 * Ownership: borrows both grids for the call. Threads: writes `a`, reads `b`.
 */
oxvdb_status oxvdb_grid_mask_topology_mask(oxvdb_grid_mask *a,
                                           const oxvdb_grid_mask *b,
                                           uint32_t op);

/**
 * Writes the defaults (isovalue 0, adaptivity 0, relaxation on, quads kept) to
 * `*options_out`.
 *
 * Ownership: writes the caller's struct. Threads: any thread.
 */
oxvdb_status oxvdb_volume_to_mesh_options_default(oxvdb_volume_to_mesh_options *options_out);

/**
 * The isosurface of `grid` at `options->isovalue` as a polygon mesh in world
 * space (OpenVDB's `tools::volumeToMesh` with triangles and quads): at
 * adaptivity 0 one point per surface cell and quads only; above 0 flat
 * regions merge into larger polygons, some of them triangles. Faces are
 * counter-clockwise seen from outside (toward positive values for a level
 * set): the reverse of OpenVDB's order. A grid whose class is not "level
 * set" is meshed as a density, facing toward lower values, as OpenVDB. An
 * empty surface gives an empty mesh. Fails with
 * OXVDB_STATUS_INVALID_ARGUMENT for a NaN isovalue, an adaptivity that is
 * NaN or outside 0..1, or NaN or infinite values at the surface.
 *
 * Ownership: borrows `grid` for the call; `*mesh_out` is a new handle owned by
 * the caller (free it with `oxvdb_mesh_free`). Threads: reads `grid`; runs on
 * the library's thread pool; the result is the same at any thread count.
 */
oxvdb_status oxvdb_grid_f32_volume_to_mesh(const oxvdb_grid_f32 *grid,
                                           const oxvdb_volume_to_mesh_options *options,
                                           oxvdb_mesh **mesh_out);

/**
 * The isosurface of `grid` at `options->isovalue` as a polygon mesh in world
 * space (OpenVDB's `tools::volumeToMesh` with triangles and quads): at
 * adaptivity 0 one point per surface cell and quads only; above 0 flat
 * regions merge into larger polygons, some of them triangles. Faces are
 * counter-clockwise seen from outside (toward positive values for a level
 * set): the reverse of OpenVDB's order. A grid whose class is not "level
 * set" is meshed as a density, facing toward lower values, as OpenVDB. An
 * empty surface gives an empty mesh. Fails with
 * OXVDB_STATUS_INVALID_ARGUMENT for a NaN isovalue, an adaptivity that is
 * NaN or outside 0..1, or NaN or infinite values at the surface.
 *
 * Ownership: borrows `grid` for the call; `*mesh_out` is a new handle owned by
 * the caller (free it with `oxvdb_mesh_free`). Threads: reads `grid`; runs on
 * the library's thread pool; the result is the same at any thread count.
 */
oxvdb_status oxvdb_grid_f64_volume_to_mesh(const oxvdb_grid_f64 *grid,
                                           const oxvdb_volume_to_mesh_options *options,
                                           oxvdb_mesh **mesh_out);

/**
 * Frees the mesh. NULL is a no-op. The arrays `oxvdb_mesh_points`, `_triangles` and
 * `_quads` returned die with it.
 *
 * Ownership: takes `mesh`; the pointer is dead afterwards. Threads: nothing else may use
 * the mesh (or its arrays) meanwhile or afterwards.
 */
oxvdb_status oxvdb_mesh_free(oxvdb_mesh *mesh);

/**
 * The number of points of the mesh.
 *
 * Ownership: borrows `mesh` for the call. Threads: reads `mesh`.
 */
oxvdb_status oxvdb_mesh_point_count(const oxvdb_mesh *mesh, size_t *count_out);

/**
 * The number of triangles of the mesh.
 *
 * Ownership: borrows `mesh` for the call. Threads: reads `mesh`.
 */
oxvdb_status oxvdb_mesh_triangle_count(const oxvdb_mesh *mesh, size_t *count_out);

/**
 * The number of quads of the mesh.
 *
 * Ownership: borrows `mesh` for the call. Threads: reads `mesh`.
 */
oxvdb_status oxvdb_mesh_quad_count(const oxvdb_mesh *mesh, size_t *count_out);

/**
 * The mesh's points, `oxvdb_mesh_point_count` rows of x, y, z (world space), without a
 * copy: `*points_out` points into the mesh and stays valid until `oxvdb_mesh_free`;
 * do not write through it. With no points it is a non-NULL pointer not to be read.
 *
 * Ownership: the array belongs to the mesh. Threads: reads `mesh`.
 */
oxvdb_status oxvdb_mesh_points(const oxvdb_mesh *mesh, const float (**points_out)[3]);

/**
 * The mesh's triangles, `oxvdb_mesh_triangle_count` rows of three point indices, without
 * a copy: valid until `oxvdb_mesh_free`, as `oxvdb_mesh_points`.
 *
 * Ownership: the array belongs to the mesh. Threads: reads `mesh`.
 */
oxvdb_status oxvdb_mesh_triangles(const oxvdb_mesh *mesh, const uint32_t (**triangles_out)[3]);

/**
 * The mesh's quads, `oxvdb_mesh_quad_count` rows of four point indices (the polygon
 * a-b-c-d), without a copy: valid until `oxvdb_mesh_free`, as `oxvdb_mesh_points`.
 *
 * Ownership: the array belongs to the mesh. Threads: reads `mesh`.
 */
oxvdb_status oxvdb_mesh_quads(const oxvdb_mesh *mesh, const uint32_t (**quads_out)[4]);

#ifdef __cplusplus
}  // extern "C"
#endif  // __cplusplus

#endif  /* OXVDB_H */

#ifndef OXVDB_INLINE_H
#define OXVDB_INLINE_H
/*
 * HEADER-INLINE ACCESSOR CALLS
 *
 * oxvdb_accessor_<T>_get_inline, _set_inline and _set_off_inline (T = f32 ... mask)
 * take the arguments of oxvdb_accessor_<T>_get, _set and _set_off and behave exactly
 * as they do (values, statuses, epochs, the thread rules), but serve a voxel of the
 * accessor's cached leaf (and _get_inline also a tile of the cached lower internal
 * node, and the tile or background region the accessor's last _get found above it:
 * one value throughout) without calling
 * into the library: they read the accessor's public prefix (oxvdb_accessor_prefix) and
 * call the exported function whenever the prefix cannot answer: another leaf or
 * region, a grid changed since the accessor's last call
 * (through the grid or another accessor), a freed or poisoned grid or accessor, a
 * handle of another type, a NULL argument, and, for the setters, a leaf the accessor
 * found for reading. Every status comes from the exported function.
 *
 * Layout. A handle value is the address of its slot (oxvdb_handle_slot) in its low
 * OXVDB_HANDLE_ADDRESS_BITS bits and the slot's generation above them. The slot of a
 * live, unpoisoned accessor of value type t (an oxvdb_value_type) holds the state
 * OXVDB_ACCESSOR_PREFIX_VERSION << 48 | generation << 32 | OXVDB_ACCESSOR_TAG | t and
 * points to the accessor, which starts with its prefix. The layout version is part of
 * that state, set when the accessor is made, so functions compiled against a header of
 * another layout version never match and always call the library.
 */
#define OXVDB_ACCESSOR_PREFIX_VERSION 2
/** What oxvdb_accessor_prefix_voxel returns for a voxel of the prefix's tile region. */
#define OXVDB_PREFIX_TILE 512
/** oxvdb_accessor_prefix_voxel returns OXVDB_PREFIX_NODE + s for a voxel of tile slot s
 * of the prefix's lower node. */
#define OXVDB_PREFIX_NODE 1024
#define OXVDB_HANDLE_ADDRESS_BITS 48
#define OXVDB_ACCESSOR_TAG 0x4F580200u

/** Casts in the inline functions: C++'s named casts in C++ (clean under -Wold-style-cast). */
#ifdef __cplusplus
#define OXVDB_PTR_CAST(T, e) reinterpret_cast<T>(e)
#define OXVDB_INT_CAST(T, e) static_cast<T>(e)
#else
#define OXVDB_PTR_CAST(T, e) ((T)(e))
#define OXVDB_INT_CAST(T, e) ((T)(e))
#endif

/**
 * The prefix of `accessor` if it is a live, unpoisoned accessor of value type `type`
 * (an oxvdb_value_type) made by a library of this layout version; NULL otherwise.
 */
static inline oxvdb_accessor_prefix *oxvdb_accessor_prefix_of(const void *accessor, uint32_t type) {
  uintptr_t h = OXVDB_PTR_CAST(uintptr_t, accessor);
  const oxvdb_handle_slot *slot = OXVDB_PTR_CAST(
      const oxvdb_handle_slot *, h & ((OXVDB_INT_CAST(uintptr_t, 1) << OXVDB_HANDLE_ADDRESS_BITS) - 1));
  uint64_t live = OXVDB_INT_CAST(uint64_t, OXVDB_ACCESSOR_PREFIX_VERSION) << 48 |
                  OXVDB_INT_CAST(uint64_t, h >> OXVDB_HANDLE_ADDRESS_BITS) << 32 | OXVDB_ACCESSOR_TAG |
                  type;
  if (slot == NULL || (h & 7) != 0 || slot->state != live) {
    return NULL;
  }
  return OXVDB_PTR_CAST(oxvdb_accessor_prefix *, slot->body);
}

/** Nonzero while the grid of `p` is live, unpoisoned and unchanged since its last call. */
static inline int oxvdb_accessor_prefix_fresh(const oxvdb_accessor_prefix *p) {
  return *p->grid_state == p->grid_live && *p->grid_epoch == p->epoch;
}

/**
 * Where the prefix `p` answers voxel `xyz` from: its offset in the cached leaf (0-511),
 * OXVDB_PREFIX_NODE + its slot in the cached lower node if that slot is a tile,
 * OXVDB_PREFIX_TILE in the prefix's tile region; -1 if none of them holds it or the grid
 * is freed, poisoned or changed since the accessor's last call.
 */
static inline int oxvdb_accessor_prefix_voxel(const oxvdb_accessor_prefix *p, oxvdb_coord xyz) {
  int s;
  if ((((xyz.x & ~7) ^ p->leaf_origin.x) | ((xyz.y & ~7) ^ p->leaf_origin.y) |
       ((xyz.z & ~7) ^ p->leaf_origin.z)) == 0) {
    return oxvdb_accessor_prefix_fresh(p) ? (xyz.x & 7) << 6 | (xyz.y & 7) << 3 | (xyz.z & 7) : -1;
  }
  if ((((xyz.x & ~127) ^ p->node_origin.x) | ((xyz.y & ~127) ^ p->node_origin.y) |
       ((xyz.z & ~127) ^ p->node_origin.z)) == 0) {
    if (!oxvdb_accessor_prefix_fresh(p)) {
      return -1;
    }
    s = (xyz.x & 127) >> 3 << 8 | (xyz.y & 127) >> 3 << 4 | (xyz.z & 127) >> 3;
    return (p->node_child_mask[s >> 6] >> (s & 63) & 1) != 0 ? -1 : OXVDB_PREFIX_NODE + s;
  }
  if ((((xyz.x & p->tile_mask) ^ p->tile_origin.x) | ((xyz.y & p->tile_mask) ^ p->tile_origin.y) |
       ((xyz.z & p->tile_mask) ^ p->tile_origin.z)) == 0) {
    return oxvdb_accessor_prefix_fresh(p) ? OXVDB_PREFIX_TILE : -1;
  }
  return -1;
}

/** oxvdb_accessor_f32_get, served from the cached leaf where it can be. */
static inline oxvdb_status oxvdb_accessor_f32_get_inline(oxvdb_accessor_f32 *accessor, oxvdb_coord xyz,
                                                      float *value_out) {
  oxvdb_accessor_prefix *p = oxvdb_accessor_prefix_of(accessor, OXVDB_VALUE_TYPE_F32);
  int i;
  if (p != NULL && value_out != NULL && (i = oxvdb_accessor_prefix_voxel(p, xyz)) >= 0) {
    if (i >= OXVDB_PREFIX_NODE) {
      *value_out = OXVDB_PTR_CAST(const float *, p->node_tiles)[i - OXVDB_PREFIX_NODE];
    } else if (i == OXVDB_PREFIX_TILE) {
      *value_out = p->tile_value.as_f32;
    } else {
      *value_out = OXVDB_PTR_CAST(const float *, p->values)[i];
    }
    return OXVDB_STATUS_OK;
  }
  return oxvdb_accessor_f32_get(accessor, xyz, value_out);
}

/** oxvdb_accessor_f32_set, in place where the cached leaf was found for writing. */
static inline oxvdb_status oxvdb_accessor_f32_set_inline(oxvdb_accessor_f32 *accessor, oxvdb_coord xyz,
                                                      float value) {
  oxvdb_accessor_prefix *p = oxvdb_accessor_prefix_of(accessor, OXVDB_VALUE_TYPE_F32);
  int i;
  if (p != NULL && p->writable != 0 &&
      (i = oxvdb_accessor_prefix_voxel(p, xyz)) >= 0 && i < OXVDB_PREFIX_TILE) {
    OXVDB_PTR_CAST(float *, p->values)[i] = value;
    p->value_mask[i >> 6] |= OXVDB_INT_CAST(uint64_t, 1) << (i & 63);
    p->epoch = ++*p->grid_epoch;
    return OXVDB_STATUS_OK;
  }
  return oxvdb_accessor_f32_set(accessor, xyz, value);
}

/** oxvdb_accessor_f32_set_off, in place where the cached leaf was found for writing. */
static inline oxvdb_status oxvdb_accessor_f32_set_off_inline(oxvdb_accessor_f32 *accessor, oxvdb_coord xyz) {
  oxvdb_accessor_prefix *p = oxvdb_accessor_prefix_of(accessor, OXVDB_VALUE_TYPE_F32);
  int i;
  if (p != NULL && p->writable != 0 &&
      (i = oxvdb_accessor_prefix_voxel(p, xyz)) >= 0 && i < OXVDB_PREFIX_TILE) {
    p->value_mask[i >> 6] &= ~(OXVDB_INT_CAST(uint64_t, 1) << (i & 63));
    p->epoch = ++*p->grid_epoch;
    return OXVDB_STATUS_OK;
  }
  return oxvdb_accessor_f32_set_off(accessor, xyz);
}

/** oxvdb_accessor_f64_get, served from the cached leaf where it can be. */
static inline oxvdb_status oxvdb_accessor_f64_get_inline(oxvdb_accessor_f64 *accessor, oxvdb_coord xyz,
                                                      double *value_out) {
  oxvdb_accessor_prefix *p = oxvdb_accessor_prefix_of(accessor, OXVDB_VALUE_TYPE_F64);
  int i;
  if (p != NULL && value_out != NULL && (i = oxvdb_accessor_prefix_voxel(p, xyz)) >= 0) {
    if (i >= OXVDB_PREFIX_NODE) {
      *value_out = OXVDB_PTR_CAST(const double *, p->node_tiles)[i - OXVDB_PREFIX_NODE];
    } else if (i == OXVDB_PREFIX_TILE) {
      *value_out = p->tile_value.as_f64;
    } else {
      *value_out = OXVDB_PTR_CAST(const double *, p->values)[i];
    }
    return OXVDB_STATUS_OK;
  }
  return oxvdb_accessor_f64_get(accessor, xyz, value_out);
}

/** oxvdb_accessor_f64_set, in place where the cached leaf was found for writing. */
static inline oxvdb_status oxvdb_accessor_f64_set_inline(oxvdb_accessor_f64 *accessor, oxvdb_coord xyz,
                                                      double value) {
  oxvdb_accessor_prefix *p = oxvdb_accessor_prefix_of(accessor, OXVDB_VALUE_TYPE_F64);
  int i;
  if (p != NULL && p->writable != 0 &&
      (i = oxvdb_accessor_prefix_voxel(p, xyz)) >= 0 && i < OXVDB_PREFIX_TILE) {
    OXVDB_PTR_CAST(double *, p->values)[i] = value;
    p->value_mask[i >> 6] |= OXVDB_INT_CAST(uint64_t, 1) << (i & 63);
    p->epoch = ++*p->grid_epoch;
    return OXVDB_STATUS_OK;
  }
  return oxvdb_accessor_f64_set(accessor, xyz, value);
}

/** oxvdb_accessor_f64_set_off, in place where the cached leaf was found for writing. */
static inline oxvdb_status oxvdb_accessor_f64_set_off_inline(oxvdb_accessor_f64 *accessor, oxvdb_coord xyz) {
  oxvdb_accessor_prefix *p = oxvdb_accessor_prefix_of(accessor, OXVDB_VALUE_TYPE_F64);
  int i;
  if (p != NULL && p->writable != 0 &&
      (i = oxvdb_accessor_prefix_voxel(p, xyz)) >= 0 && i < OXVDB_PREFIX_TILE) {
    p->value_mask[i >> 6] &= ~(OXVDB_INT_CAST(uint64_t, 1) << (i & 63));
    p->epoch = ++*p->grid_epoch;
    return OXVDB_STATUS_OK;
  }
  return oxvdb_accessor_f64_set_off(accessor, xyz);
}

/** oxvdb_accessor_i32_get, served from the cached leaf where it can be. */
static inline oxvdb_status oxvdb_accessor_i32_get_inline(oxvdb_accessor_i32 *accessor, oxvdb_coord xyz,
                                                      int32_t *value_out) {
  oxvdb_accessor_prefix *p = oxvdb_accessor_prefix_of(accessor, OXVDB_VALUE_TYPE_I32);
  int i;
  if (p != NULL && value_out != NULL && (i = oxvdb_accessor_prefix_voxel(p, xyz)) >= 0) {
    if (i >= OXVDB_PREFIX_NODE) {
      *value_out = OXVDB_PTR_CAST(const int32_t *, p->node_tiles)[i - OXVDB_PREFIX_NODE];
    } else if (i == OXVDB_PREFIX_TILE) {
      *value_out = p->tile_value.as_i32;
    } else {
      *value_out = OXVDB_PTR_CAST(const int32_t *, p->values)[i];
    }
    return OXVDB_STATUS_OK;
  }
  return oxvdb_accessor_i32_get(accessor, xyz, value_out);
}

/** oxvdb_accessor_i32_set, in place where the cached leaf was found for writing. */
static inline oxvdb_status oxvdb_accessor_i32_set_inline(oxvdb_accessor_i32 *accessor, oxvdb_coord xyz,
                                                      int32_t value) {
  oxvdb_accessor_prefix *p = oxvdb_accessor_prefix_of(accessor, OXVDB_VALUE_TYPE_I32);
  int i;
  if (p != NULL && p->writable != 0 &&
      (i = oxvdb_accessor_prefix_voxel(p, xyz)) >= 0 && i < OXVDB_PREFIX_TILE) {
    OXVDB_PTR_CAST(int32_t *, p->values)[i] = value;
    p->value_mask[i >> 6] |= OXVDB_INT_CAST(uint64_t, 1) << (i & 63);
    p->epoch = ++*p->grid_epoch;
    return OXVDB_STATUS_OK;
  }
  return oxvdb_accessor_i32_set(accessor, xyz, value);
}

/** oxvdb_accessor_i32_set_off, in place where the cached leaf was found for writing. */
static inline oxvdb_status oxvdb_accessor_i32_set_off_inline(oxvdb_accessor_i32 *accessor, oxvdb_coord xyz) {
  oxvdb_accessor_prefix *p = oxvdb_accessor_prefix_of(accessor, OXVDB_VALUE_TYPE_I32);
  int i;
  if (p != NULL && p->writable != 0 &&
      (i = oxvdb_accessor_prefix_voxel(p, xyz)) >= 0 && i < OXVDB_PREFIX_TILE) {
    p->value_mask[i >> 6] &= ~(OXVDB_INT_CAST(uint64_t, 1) << (i & 63));
    p->epoch = ++*p->grid_epoch;
    return OXVDB_STATUS_OK;
  }
  return oxvdb_accessor_i32_set_off(accessor, xyz);
}

/** oxvdb_accessor_i64_get, served from the cached leaf where it can be. */
static inline oxvdb_status oxvdb_accessor_i64_get_inline(oxvdb_accessor_i64 *accessor, oxvdb_coord xyz,
                                                      int64_t *value_out) {
  oxvdb_accessor_prefix *p = oxvdb_accessor_prefix_of(accessor, OXVDB_VALUE_TYPE_I64);
  int i;
  if (p != NULL && value_out != NULL && (i = oxvdb_accessor_prefix_voxel(p, xyz)) >= 0) {
    if (i >= OXVDB_PREFIX_NODE) {
      *value_out = OXVDB_PTR_CAST(const int64_t *, p->node_tiles)[i - OXVDB_PREFIX_NODE];
    } else if (i == OXVDB_PREFIX_TILE) {
      *value_out = p->tile_value.as_i64;
    } else {
      *value_out = OXVDB_PTR_CAST(const int64_t *, p->values)[i];
    }
    return OXVDB_STATUS_OK;
  }
  return oxvdb_accessor_i64_get(accessor, xyz, value_out);
}

/** oxvdb_accessor_i64_set, in place where the cached leaf was found for writing. */
static inline oxvdb_status oxvdb_accessor_i64_set_inline(oxvdb_accessor_i64 *accessor, oxvdb_coord xyz,
                                                      int64_t value) {
  oxvdb_accessor_prefix *p = oxvdb_accessor_prefix_of(accessor, OXVDB_VALUE_TYPE_I64);
  int i;
  if (p != NULL && p->writable != 0 &&
      (i = oxvdb_accessor_prefix_voxel(p, xyz)) >= 0 && i < OXVDB_PREFIX_TILE) {
    OXVDB_PTR_CAST(int64_t *, p->values)[i] = value;
    p->value_mask[i >> 6] |= OXVDB_INT_CAST(uint64_t, 1) << (i & 63);
    p->epoch = ++*p->grid_epoch;
    return OXVDB_STATUS_OK;
  }
  return oxvdb_accessor_i64_set(accessor, xyz, value);
}

/** oxvdb_accessor_i64_set_off, in place where the cached leaf was found for writing. */
static inline oxvdb_status oxvdb_accessor_i64_set_off_inline(oxvdb_accessor_i64 *accessor, oxvdb_coord xyz) {
  oxvdb_accessor_prefix *p = oxvdb_accessor_prefix_of(accessor, OXVDB_VALUE_TYPE_I64);
  int i;
  if (p != NULL && p->writable != 0 &&
      (i = oxvdb_accessor_prefix_voxel(p, xyz)) >= 0 && i < OXVDB_PREFIX_TILE) {
    p->value_mask[i >> 6] &= ~(OXVDB_INT_CAST(uint64_t, 1) << (i & 63));
    p->epoch = ++*p->grid_epoch;
    return OXVDB_STATUS_OK;
  }
  return oxvdb_accessor_i64_set_off(accessor, xyz);
}

/** oxvdb_accessor_bool_get, served from the cached leaf where it can be. */
static inline oxvdb_status oxvdb_accessor_bool_get_inline(oxvdb_accessor_bool *accessor, oxvdb_coord xyz,
                                                      bool *value_out) {
  oxvdb_accessor_prefix *p = oxvdb_accessor_prefix_of(accessor, OXVDB_VALUE_TYPE_BOOL);
  int i;
  if (p != NULL && value_out != NULL && (i = oxvdb_accessor_prefix_voxel(p, xyz)) >= 0) {
    if (i >= OXVDB_PREFIX_NODE) {
      *value_out = OXVDB_PTR_CAST(const bool *, p->node_tiles)[i - OXVDB_PREFIX_NODE];
    } else if (i == OXVDB_PREFIX_TILE) {
      *value_out = p->tile_value.as_bool;
    } else {
      *value_out = (OXVDB_PTR_CAST(const uint64_t *, p->values)[i >> 6] >> (i & 63) & 1) != 0;
    }
    return OXVDB_STATUS_OK;
  }
  return oxvdb_accessor_bool_get(accessor, xyz, value_out);
}

/** oxvdb_accessor_bool_set, in place where the cached leaf was found for writing. */
static inline oxvdb_status oxvdb_accessor_bool_set_inline(oxvdb_accessor_bool *accessor, oxvdb_coord xyz,
                                                      bool value) {
  oxvdb_accessor_prefix *p = oxvdb_accessor_prefix_of(accessor, OXVDB_VALUE_TYPE_BOOL);
  int i;
  if (p != NULL && p->writable != 0 &&
      (i = oxvdb_accessor_prefix_voxel(p, xyz)) >= 0 && i < OXVDB_PREFIX_TILE) {
    if (value) {
      OXVDB_PTR_CAST(uint64_t *, p->values)[i >> 6] |= OXVDB_INT_CAST(uint64_t, 1) << (i & 63);
    } else {
      OXVDB_PTR_CAST(uint64_t *, p->values)[i >> 6] &= ~(OXVDB_INT_CAST(uint64_t, 1) << (i & 63));
    }
    p->value_mask[i >> 6] |= OXVDB_INT_CAST(uint64_t, 1) << (i & 63);
    p->epoch = ++*p->grid_epoch;
    return OXVDB_STATUS_OK;
  }
  return oxvdb_accessor_bool_set(accessor, xyz, value);
}

/** oxvdb_accessor_bool_set_off, in place where the cached leaf was found for writing. */
static inline oxvdb_status oxvdb_accessor_bool_set_off_inline(oxvdb_accessor_bool *accessor, oxvdb_coord xyz) {
  oxvdb_accessor_prefix *p = oxvdb_accessor_prefix_of(accessor, OXVDB_VALUE_TYPE_BOOL);
  int i;
  if (p != NULL && p->writable != 0 &&
      (i = oxvdb_accessor_prefix_voxel(p, xyz)) >= 0 && i < OXVDB_PREFIX_TILE) {
    p->value_mask[i >> 6] &= ~(OXVDB_INT_CAST(uint64_t, 1) << (i & 63));
    p->epoch = ++*p->grid_epoch;
    return OXVDB_STATUS_OK;
  }
  return oxvdb_accessor_bool_set_off(accessor, xyz);
}

/** oxvdb_accessor_vec3f_get, served from the cached leaf where it can be. */
static inline oxvdb_status oxvdb_accessor_vec3f_get_inline(oxvdb_accessor_vec3f *accessor, oxvdb_coord xyz,
                                                      oxvdb_vec3f *value_out) {
  oxvdb_accessor_prefix *p = oxvdb_accessor_prefix_of(accessor, OXVDB_VALUE_TYPE_VEC3F);
  int i;
  if (p != NULL && value_out != NULL && (i = oxvdb_accessor_prefix_voxel(p, xyz)) >= 0) {
    if (i >= OXVDB_PREFIX_NODE) {
      *value_out = OXVDB_PTR_CAST(const oxvdb_vec3f *, p->node_tiles)[i - OXVDB_PREFIX_NODE];
    } else if (i == OXVDB_PREFIX_TILE) {
      *value_out = p->tile_value.as_vec3f;
    } else {
      *value_out = OXVDB_PTR_CAST(const oxvdb_vec3f *, p->values)[i];
    }
    return OXVDB_STATUS_OK;
  }
  return oxvdb_accessor_vec3f_get(accessor, xyz, value_out);
}

/** oxvdb_accessor_vec3f_set, in place where the cached leaf was found for writing. */
static inline oxvdb_status oxvdb_accessor_vec3f_set_inline(oxvdb_accessor_vec3f *accessor, oxvdb_coord xyz,
                                                      oxvdb_vec3f value) {
  oxvdb_accessor_prefix *p = oxvdb_accessor_prefix_of(accessor, OXVDB_VALUE_TYPE_VEC3F);
  int i;
  if (p != NULL && p->writable != 0 &&
      (i = oxvdb_accessor_prefix_voxel(p, xyz)) >= 0 && i < OXVDB_PREFIX_TILE) {
    OXVDB_PTR_CAST(oxvdb_vec3f *, p->values)[i] = value;
    p->value_mask[i >> 6] |= OXVDB_INT_CAST(uint64_t, 1) << (i & 63);
    p->epoch = ++*p->grid_epoch;
    return OXVDB_STATUS_OK;
  }
  return oxvdb_accessor_vec3f_set(accessor, xyz, value);
}

/** oxvdb_accessor_vec3f_set_off, in place where the cached leaf was found for writing. */
static inline oxvdb_status oxvdb_accessor_vec3f_set_off_inline(oxvdb_accessor_vec3f *accessor, oxvdb_coord xyz) {
  oxvdb_accessor_prefix *p = oxvdb_accessor_prefix_of(accessor, OXVDB_VALUE_TYPE_VEC3F);
  int i;
  if (p != NULL && p->writable != 0 &&
      (i = oxvdb_accessor_prefix_voxel(p, xyz)) >= 0 && i < OXVDB_PREFIX_TILE) {
    p->value_mask[i >> 6] &= ~(OXVDB_INT_CAST(uint64_t, 1) << (i & 63));
    p->epoch = ++*p->grid_epoch;
    return OXVDB_STATUS_OK;
  }
  return oxvdb_accessor_vec3f_set_off(accessor, xyz);
}

/** oxvdb_accessor_mask_get (the active state), served from the cached leaf where it can be. */
static inline oxvdb_status oxvdb_accessor_mask_get_inline(oxvdb_accessor_mask *accessor, oxvdb_coord xyz,
                                                      bool *value_out) {
  oxvdb_accessor_prefix *p = oxvdb_accessor_prefix_of(accessor, OXVDB_VALUE_TYPE_MASK);
  int i;
  if (p != NULL && value_out != NULL && (i = oxvdb_accessor_prefix_voxel(p, xyz)) >= 0) {
    if (i >= OXVDB_PREFIX_NODE) {
      *value_out = (p->node_value_mask[(i - OXVDB_PREFIX_NODE) >> 6] >> ((i - OXVDB_PREFIX_NODE) & 63) & 1) != 0;
    } else if (i == OXVDB_PREFIX_TILE) {
      *value_out = p->tile_value.as_bool;
    } else {
      *value_out = (OXVDB_PTR_CAST(const uint64_t *, p->values)[i >> 6] >> (i & 63) & 1) != 0;
    }
    return OXVDB_STATUS_OK;
  }
  return oxvdb_accessor_mask_get(accessor, xyz, value_out);
}

/** oxvdb_accessor_mask_set, in place where the cached leaf was found for writing. */
static inline oxvdb_status oxvdb_accessor_mask_set_inline(oxvdb_accessor_mask *accessor, oxvdb_coord xyz,
                                                      bool value) {
  oxvdb_accessor_prefix *p = oxvdb_accessor_prefix_of(accessor, OXVDB_VALUE_TYPE_MASK);
  int i;
  if (p != NULL && p->writable != 0 &&
      (i = oxvdb_accessor_prefix_voxel(p, xyz)) >= 0 && i < OXVDB_PREFIX_TILE) {
    (void)value;
    p->value_mask[i >> 6] |= OXVDB_INT_CAST(uint64_t, 1) << (i & 63);
    p->epoch = ++*p->grid_epoch;
    return OXVDB_STATUS_OK;
  }
  return oxvdb_accessor_mask_set(accessor, xyz, value);
}

/** oxvdb_accessor_mask_set_off, in place where the cached leaf was found for writing. */
static inline oxvdb_status oxvdb_accessor_mask_set_off_inline(oxvdb_accessor_mask *accessor, oxvdb_coord xyz) {
  oxvdb_accessor_prefix *p = oxvdb_accessor_prefix_of(accessor, OXVDB_VALUE_TYPE_MASK);
  int i;
  if (p != NULL && p->writable != 0 &&
      (i = oxvdb_accessor_prefix_voxel(p, xyz)) >= 0 && i < OXVDB_PREFIX_TILE) {
    p->value_mask[i >> 6] &= ~(OXVDB_INT_CAST(uint64_t, 1) << (i & 63));
    p->epoch = ++*p->grid_epoch;
    return OXVDB_STATUS_OK;
  }
  return oxvdb_accessor_mask_set_off(accessor, xyz);
}
#endif /* OXVDB_INLINE_H */
