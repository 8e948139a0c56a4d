// Writes .vdb files with OpenVDB for oxvdb's reader tests: every value type oxvdb
// reads, every compression (with and without active-mask compression), every mask
// compression code, half floats, instancing, repeated and empty names, every linear map,
// a level set, a stream (no grid offsets), empty files.
//
//   io_gen OUTDIR
#include <openvdb/openvdb.h>
#include <openvdb/io/Stream.h>
#include <openvdb/tools/LevelSetSphere.h>

#include <cstdio>
#include <fstream>
#include <string>

using namespace openvdb;

namespace {

// The k-th test value of each type, and a background.
template <typename T> T val(int k);
template <> float val<float>(int k) { return float(k) * 0.37f - 3.0f; }
template <> double val<double>(int k) { return double(k) * 0.123456789 - 7.0; }
template <> int32_t val<int32_t>(int k) { return k * 7 - 100; }
template <> int64_t val<int64_t>(int k) { return int64_t(k) * 1000000007LL - 5; }
template <> bool val<bool>(int k) { return k % 2 == 1; }
template <> Vec3s val<Vec3s>(int k) { return Vec3s(float(k), -0.5f * float(k), 0.25f * float(k) + 1.0f); }

template <typename T> T bg();
template <> float bg<float>() { return 2.5f; }
template <> double bg<double>() { return -1.25; }
template <> int32_t bg<int32_t>() { return 42; }
template <> int64_t bg<int64_t>() { return -(int64_t(1) << 40); }
template <> bool bg<bool>() { return false; }
template <> Vec3s bg<Vec3s>() { return Vec3s(1.0f, 2.0f, 3.0f); }

template <typename T> T neg(const T& v) { return math::negative(v); }

// Fills one 8^3 leaf at `o`: voxels with (x+y+z)%3 != 0 active with distinct values;
// inactive voxels take inactive(i), i their index in the leaf.
template <typename GridT, typename F>
void leaf(GridT& grid, Coord o, int seed, F inactive)
{
    using T = typename GridT::ValueType;
    auto acc = grid.getAccessor();
    for (int i = 0; i < 512; ++i) {
        Coord c = o.offsetBy(i >> 6, (i >> 3) & 7, i & 7);
        if ((c.x() + c.y() + c.z()) % 3 != 0) acc.setValueOn(c, val<T>(seed + i));
        else acc.setValueOff(c, inactive(i));
    }
}

template <typename GridT>
typename GridT::Ptr makeGrid(const std::string& name)
{
    using T = typename GridT::ValueType;
    const T b = bg<T>();
    typename GridT::Ptr g = GridT::create(b);
    g->setName(name);
    // One leaf per active-mask compression code.
    leaf(*g, Coord(0, 0, 0), 1, [&](int) { return b; });                          // 0
    leaf(*g, Coord(64, 0, 0), 2, [&](int) { return neg(b); });                    // 1
    leaf(*g, Coord(128, 0, 0), 3, [&](int) { return val<T>(3); });                // 2
    leaf(*g, Coord(192, 0, 0), 4, [&](int i) { return i % 2 ? b : neg(b); });     // 3
    leaf(*g, Coord(256, 8, 0), 5, [&](int i) { return i % 2 ? b : val<T>(5); });  // 4
    leaf(*g, Coord(320, 0, 8), 6, [&](int i) { return i % 2 ? val<T>(6) : val<T>(7); }); // 5
    leaf(*g, Coord(384, 0, 0), 7, [&](int i) { return val<T>(i); });              // 6
    leaf(*g, Coord(-1000, -8, -80), 8, [&](int) { return b; });
    leaf(*g, Coord(1 << 20, -(1 << 20), 123456), 9, [&](int i) { return i % 3 ? b : neg(b); });
    // A fully active leaf, and a leaf of inactive voxels only.
    auto acc = g->getAccessor();
    for (int i = 0; i < 512; ++i) acc.setValueOn(Coord(16 + (i >> 6), (i >> 3) & 7, i & 7), val<T>(i + 11));
    for (int i = 0; i < 512; ++i) acc.setValueOff(Coord(32 + (i >> 6), (i >> 3) & 7, i & 7), val<T>(i % 2 + 12));
    // Tiles: leaf-sized and lower-node-sized, active and inactive; root tiles.
    g->tree().addTile(1, Coord(512, 0, 0), val<T>(9), true);
    g->tree().addTile(1, Coord(520, 0, 0), val<T>(10), false);
    g->tree().addTile(2, Coord(1024, 0, 0), val<T>(11), true);
    g->tree().addTile(2, Coord(1152, 0, 0), val<T>(12), false);
    g->tree().addTile(3, Coord(8192, 0, 0), val<T>(13), true);
    g->tree().addTile(3, Coord(-8192, 4096, 0), val<T>(14), false);
    return g;
}

// Mask grids: topology only; tiles carry their state as value.
MaskGrid::Ptr makeMask(const std::string& name)
{
    MaskGrid::Ptr g = MaskGrid::create(false);
    g->setName(name);
    auto acc = g->getAccessor();
    for (int i = 0; i < 2000; ++i) acc.setValueOn(Coord(i % 37, (i * 7) % 53, (i * 13) % 71 - 30));
    for (int i = 0; i < 512; ++i) acc.setValueOn(Coord(200 + (i >> 6), (i >> 3) & 7, i & 7));
    acc.setValueOn(Coord(-5000, 7, 1 << 22));
    g->tree().addTile(1, Coord(512, 0, 0), true, true);
    g->tree().addTile(2, Coord(1024, 0, 0), true, true);
    g->tree().addTile(3, Coord(8192, 0, 0), true, true);
    return g;
}

void addMeta(GridBase& g, int k)
{
    g.insertMeta("m_string", StringMetadata("value " + std::to_string(k)));
    g.insertMeta("m_bool", BoolMetadata(k % 2 == 0));
    g.insertMeta("m_int32", Int32Metadata(-k));
    g.insertMeta("m_int64", Int64Metadata(int64_t(k) << 35));
    g.insertMeta("m_float", FloatMetadata(0.1f * float(k)));
    g.insertMeta("m_double", DoubleMetadata(0.01 * k));
    g.insertMeta("m_vec3i", Vec3IMetadata(Vec3i(k, -k, 2 * k)));
    g.insertMeta("m_vec3s", Vec3SMetadata(Vec3s(0.5f, float(k), -2.0f)));
    g.insertMeta("m_vec3d", Vec3DMetadata(Vec3d(1.0 / 3.0, k, -1e300)));
    g.insertMeta("m_mat4d", Mat4DMetadata(Mat4d::identity() * double(k + 1)));
    g.insertMeta("m_vec2s", Vec2SMetadata(Vec2s(1.5f, float(k))));
}

math::Transform::Ptr xform(int k)
{
    using namespace math;
    switch (k % 7) {
    case 0: return Transform::createLinearTransform(0.5);
    case 1: return Transform::Ptr(new Transform(MapBase::Ptr(new ScaleMap(Vec3d(0.5, 1.0, 2.0)))));
    case 2: return Transform::Ptr(new Transform(MapBase::Ptr(new TranslationMap(Vec3d(1.5, -2.0, 1e6)))));
    case 3: return Transform::Ptr(new Transform(MapBase::Ptr(
        new ScaleTranslateMap(Vec3d(0.25, 0.5, 4.0), Vec3d(-3.0, 2.0, 0.125)))));
    case 4: return Transform::Ptr(new Transform(MapBase::Ptr(
        new UniformScaleTranslateMap(0.1, Vec3d(10.0, 20.0, 30.0)))));
    case 5: {
        Mat4d m = Mat4d::identity();
        m.setToRotation(Vec3d(1, 2, 3).unit(), 0.7);
        m.preScale(Vec3d(0.3, 0.3, 0.3));
        m.setTranslation(Vec3d(4.0, 5.0, 6.0));
        return Transform::Ptr(new Transform(MapBase::Ptr(new AffineMap(m))));
    }
    default: return Transform::createLinearTransform(1.0);
    }
}

GridPtrVec allTypes()
{
    GridPtrVec grids;
    grids.push_back(makeGrid<FloatGrid>("float"));
    grids.push_back(makeGrid<DoubleGrid>("double"));
    grids.push_back(makeGrid<Int32Grid>("int32"));
    grids.push_back(makeGrid<Int64Grid>("int64"));
    grids.push_back(makeGrid<BoolGrid>("bool"));
    grids.push_back(makeGrid<Vec3SGrid>("vec3s"));
    grids.push_back(makeMask("mask"));
    for (size_t i = 0; i < grids.size(); ++i) {
        addMeta(*grids[i], int(i));
        grids[i]->setTransform(xform(int(i)));
    }
    grids[0]->setGridClass(GRID_FOG_VOLUME);
    grids[5]->setVectorType(VEC_CONTRAVARIANT_RELATIVE);
    return grids;
}

MetaMap fileMeta()
{
    MetaMap m;
    m.insertMeta("creator", StringMetadata("oxvdb io_gen"));
    m.insertMeta("frame", Int32Metadata(12));
    m.insertMeta("scale", DoubleMetadata(2.5));
    return m;
}

void write(const std::string& path, const GridPtrVec& grids, uint32_t flags)
{
    io::File f(path);
    f.setCompression(flags);
    f.write(grids, fileMeta());
    f.close();
}

}  // namespace

int main(int argc, char** argv)
{
    if (argc != 2) {
        std::fprintf(stderr, "usage: io_gen OUTDIR\n");
        return 2;
    }
    const std::string dir = argv[1];
    initialize();

    const struct { const char* name; uint32_t flags; } comps[] = {
        {"none", io::COMPRESS_NONE}, {"zip", io::COMPRESS_ZIP}, {"blosc", io::COMPRESS_BLOSC}};
    for (const auto& c : comps) {
        write(dir + "/types_" + c.name + ".vdb", allTypes(), c.flags | io::COMPRESS_ACTIVE_MASK);
        write(dir + "/types_" + c.name + "_nomask.vdb", allTypes(), c.flags);

        GridPtrVec half;
        half.push_back(makeGrid<FloatGrid>("hf"));
        half.push_back(makeGrid<DoubleGrid>("hd"));
        half.push_back(makeGrid<Vec3SGrid>("hv"));
        half.push_back(makeGrid<Int32Grid>("hi"));
        half.push_back(makeGrid<FloatGrid>("full"));
        for (size_t i = 0; i + 1 < half.size(); ++i) half[i]->setSaveFloatAsHalf(true);
        write(dir + "/half_" + c.name + ".vdb", half, c.flags | io::COMPRESS_ACTIVE_MASK);
    }

    {   // Instancing, repeated names, an empty name.
        FloatGrid::Ptr a = makeGrid<FloatGrid>("density");
        addMeta(*a, 3);
        GridBase::Ptr b = a->copyGrid();  // shares a's tree
        b->setName("density_instance");
        b->setTransform(xform(3));
        b->insertMeta("note", StringMetadata("instance"));
        Int32Grid::Ptr d1 = makeGrid<Int32Grid>("dup");
        Int32Grid::Ptr d2 = makeGrid<Int32Grid>("dup");
        d2->tree().setValueOn(Coord(3, 3, 3), 999);
        BoolGrid::Ptr unnamed = makeGrid<BoolGrid>("");
        GridBase::Ptr c = d2->copyGrid();
        c->setName("dup");
        GridPtrVec grids{a, b, d1, d2, unnamed, c};
        write(dir + "/instance.vdb", grids, io::COMPRESS_BLOSC | io::COMPRESS_ACTIVE_MASK);
    }

    {   // A level set (OpenVDB writes level sets without zip).
        FloatGrid::Ptr ls = tools::createLevelSetSphere<FloatGrid>(20.0f, Vec3f(1.5f, -2.0f, 3.0f), 0.5f);
        ls->setName("sphere");
        GridPtrVec grids{ls};
        write(dir + "/levelset_blosc.vdb", grids, io::COMPRESS_BLOSC | io::COMPRESS_ACTIVE_MASK);
        write(dir + "/levelset_zip.vdb", grids, io::COMPRESS_ZIP | io::COMPRESS_ACTIVE_MASK);
    }

    {   // A stream: no grid offsets.
        std::ofstream os(dir + "/stream.vdb", std::ios::binary);
        io::Stream s(os);
        GridPtrVec grids = allTypes();
        s.write(grids, fileMeta());
    }

    {   // Tiny files for the fuzzer's seed corpus.
        auto tiny = [](auto grid, const char* name) {
            auto acc = grid->getAccessor();
            using T = typename std::decay_t<decltype(*grid)>::ValueType;
            for (int i = 0; i < 40; ++i) acc.setValueOn(Coord(i % 9, i % 5, i), val<T>(i));
            for (int i = 0; i < 9; ++i) acc.setValueOff(Coord(i, 7, 3), i % 2 ? bg<T>() : val<T>(99));
            grid->tree().addTile(1, Coord(64, 0, 0), val<T>(1), true);
            grid->tree().addTile(3, Coord(-4096, 0, 0), val<T>(2), false);
            grid->setName(name);
            return grid;
        };
        write(dir + "/tiny_float_blosc.vdb", GridPtrVec{tiny(FloatGrid::create(1.5f), "f")},
            io::COMPRESS_BLOSC | io::COMPRESS_ACTIVE_MASK);
        write(dir + "/tiny_int64_zip.vdb", GridPtrVec{tiny(Int64Grid::create(-3), "i")},
            io::COMPRESS_ZIP | io::COMPRESS_ACTIVE_MASK);
        auto v = tiny(Vec3SGrid::create(Vec3s(1, 2, 3)), "v");
        v->setSaveFloatAsHalf(true);
        write(dir + "/tiny_vec3s_half_zip.vdb", GridPtrVec{v}, io::COMPRESS_ZIP | io::COMPRESS_ACTIVE_MASK);
        auto b = tiny(BoolGrid::create(false), "b");
        GridBase::Ptr bi = b->copyGrid();
        bi->setName("bi");
        write(dir + "/tiny_bool_instance.vdb", GridPtrVec{b, bi}, io::COMPRESS_ACTIVE_MASK);
        std::ofstream os(dir + "/tiny_double_stream.vdb", std::ios::binary);
        io::Stream(os).write(GridPtrVec{tiny(DoubleGrid::create(0.5), "d")});
    }

    {   // An empty grid, and a file without grids.
        GridPtrVec one{FloatGrid::create(1.0f)};
        one[0]->setName("empty");
        write(dir + "/empty.vdb", one, io::COMPRESS_BLOSC | io::COMPRESS_ACTIVE_MASK);
        write(dir + "/nogrids.vdb", GridPtrVec(), io::COMPRESS_BLOSC | io::COMPRESS_ACTIVE_MASK);
    }
    return 0;
}
