// Reads .vdb files with OpenVDB for oxvdb's round-trip tests.
//
//   io_check dump FILE         every grid in the canonical form `oxvdb dump` prints
//                              (grids by name, then in file order)
//   io_check json FILE         what `oxvdb print --json FILE` must print (as JSON)
//   io_check halfref IN OUT    IN rewritten by OpenVDB with float, vec3s grids as half
//                              floats and no added metadata: what a --half copy must hold
//   io_check list FILE         what `io_capi list FILE` must print through the C API
//                              (grids by name, then in file order)
//   io_check tree FILE NAME    the tree of grid NAME as `dump` prints it, read alone
//                              with io::File::readGrid (an instance: its parent's tree)
#include <openvdb/openvdb.h>

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <sstream>
#include <string>
#include <vector>

using namespace openvdb;

namespace {

struct Fnv {
    uint64_t h = 0xcbf29ce484222325ULL;
    void bytes(const void* p, size_t n)
    {
        const unsigned char* b = static_cast<const unsigned char*>(p);
        for (size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 0x100000001b3ULL;
    }
};

std::string hex(const std::string& b)
{
    static const char* d = "0123456789abcdef";
    std::string s;
    for (unsigned char c : b) {
        s += d[c >> 4];
        s += d[c & 15];
    }
    return s;
}

// A value in its stored form (bool: one byte; Vec3s: three floats).
template <typename T> std::string bytesOf(const T& v)
{
    return std::string(reinterpret_cast<const char*>(&v), sizeof(T));
}

template <typename MaskT> std::string maskBytes(const MaskT& m)
{
    std::ostringstream os;
    m.save(os);
    return os.str();
}

void dumpMeta(const MetaMap& m)
{
    for (auto it = m.beginMeta(); it != m.endMeta(); ++it) {
        std::ostringstream os;
        it->second->write(os);
        std::printf("meta %s %s %s\n", it->first.c_str(), it->second->typeName().c_str(),
            hex(os.str().substr(4)).c_str());
    }
}

template <typename T, bool IsMask> struct LeafValues {
    template <typename LeafT> static void hash(const LeafT& leaf, Fnv& h)
    {
        for (Index i = 0; i < LeafT::SIZE; ++i) {
            const T v = leaf.getValue(i);
            h.bytes(&v, sizeof(T));
        }
    }
};

template <typename LeafT> void dumpNode(const LeafT& leaf, std::integral_constant<int, 0>)
{
    Fnv vm;
    const std::string m = maskBytes(leaf.getValueMask());
    vm.bytes(m.data(), m.size());
    const Coord o = leaf.origin();
    std::printf("leaf %d %d %d vm=%016" PRIx64 " values=", o.x(), o.y(), o.z(), vm.h);
    if (std::is_same<typename LeafT::BuildType, ValueMask>::value) {
        std::printf("-\n");
    } else {
        Fnv h;
        LeafValues<typename LeafT::ValueType, false>::hash(leaf, h);
        std::printf("%016" PRIx64 "\n", h.h);
    }
}

template <typename NodeT, int L> void dumpNode(const NodeT& node, std::integral_constant<int, L>)
{
    Fnv cm, vm, tiles;
    const std::string c = maskBytes(node.getChildMask()), v = maskBytes(node.getValueMask());
    cm.bytes(c.data(), c.size());
    vm.bytes(v.data(), v.size());
    for (auto it = node.cbeginValueAll(); it; ++it) {
        const auto value = *it;
        tiles.bytes(&value, sizeof(value));
    }
    const Coord o = node.origin();
    std::printf("node %d %d %d %d cm=%016" PRIx64 " vm=%016" PRIx64 " tiles=%016" PRIx64 "\n",
        L, o.x(), o.y(), o.z(), cm.h, vm.h, tiles.h);
    using ChildT = typename NodeT::ChildNodeType;
    for (auto it = node.cbeginChildOn(); it; ++it) {
        dumpNode(*it, std::integral_constant<int, int(ChildT::LEVEL)>());
    }
}

// OpenVDB's value type name, except "mask" (not "bool") for mask grids.
std::string typeName(const GridBase& g)
{
    return g.isType<MaskGrid>() ? std::string("mask") : g.valueType();
}

double clean(double v) { return v == 0.0 ? 0.0 : v; }

// %.17g, as io_capi prints doubles (negative zero as zero).
std::string fmt17(double v)
{
    char b[64];
    std::snprintf(b, sizeof b, "%.17g", clean(v));
    return b;
}

template <typename GridT> void dumpTree(const GridT& g)
{
    using T = typename GridT::ValueType;
    const auto& tree = g.tree();
    std::printf("background %s\n", hex(bytesOf<T>(tree.background())).c_str());
    const CoordBBox b = g.evalActiveVoxelBoundingBox();
    std::printf("counts active=%" PRIu64 " leaves=%u bbox=", uint64_t(tree.activeVoxelCount()),
        unsigned(tree.leafCount()));
    if (b.empty()) std::printf("empty\n");
    else std::printf("%d %d %d %d %d %d\n", b.min().x(), b.min().y(), b.min().z(),
        b.max().x(), b.max().y(), b.max().z());
    const auto& root = tree.root();
    using UpperT = typename GridT::TreeType::RootNodeType::ChildNodeType;
    for (auto it = root.cbeginChildAll(); it; ++it) {
        T value;
        if (const UpperT* child = it.probeChild(value)) {
            dumpNode(*child, std::integral_constant<int, int(UpperT::LEVEL)>());
        } else {
            const Coord k = it.getCoord();
            std::printf("rtile %d %d %d %s %d\n", k.x(), k.y(), k.z(), hex(bytesOf<T>(value)).c_str(),
                int(it.isValueOn()));
        }
    }
}

template <typename GridT> bool tryDump(const GridBase::Ptr& base)
{
    typename GridT::Ptr g = gridPtrCast<GridT>(base);
    if (!g) return false;
    dumpTree(*g);
    return true;
}

int dump(const char* path)
{
    io::File f(path);
    f.open(false);
    GridPtrVecPtr grids = f.getGrids();
    // By name, then file order (getGrids' order for files with grid offsets).
    std::stable_sort(grids->begin(), grids->end(),
        [](const GridBase::Ptr& a, const GridBase::Ptr& b) { return a->getName() < b->getName(); });
    MetaMap::Ptr fileMeta = f.getMetadata();
    std::printf("file grids=%zu\n", grids->size());
    dumpMeta(*fileMeta);
    for (size_t i = 0; i < grids->size(); ++i) {
        const GridBase::Ptr& g = (*grids)[i];
        size_t tree = i;  // the first grid that holds the same tree
        for (size_t j = 0; j < i; ++j) {
            if (&(*grids)[j]->baseTree() == &g->baseTree()) { tree = j; break; }
        }
        std::printf("grid %zu %s %s half=%d tree=%zu\n", i, g->getName().c_str(),
            typeName(*g).c_str(), int(g->saveFloatAsHalf()), tree);
        const Mat4d m = g->transform().baseMap()->getAffineMap()->getMat4();
        std::printf("transform %s", g->transform().mapType().c_str());
        for (int r = 0; r < 4; ++r) for (int c = 0; c < 4; ++c) {
            double v = clean(m(r, c));
            uint64_t bits;
            std::memcpy(&bits, &v, 8);
            std::printf(" %016" PRIx64, bits);
        }
        std::printf("\n");
        dumpMeta(*g);
        if (!(tryDump<FloatGrid>(g) || tryDump<DoubleGrid>(g) || tryDump<Int32Grid>(g)
            || tryDump<Int64Grid>(g) || tryDump<BoolGrid>(g) || tryDump<Vec3SGrid>(g)
            || tryDump<MaskGrid>(g))) {
            std::printf("unsupported %s\n", g->type().c_str());
        }
    }
    return 0;
}

template <typename T> std::string jsonValue(const T& v) { std::ostringstream s; s.precision(17); s << v; return s.str(); }
std::string jsonValue(float v) { return jsonValue(double(v)); }
std::string jsonValue(bool v) { return v ? "true" : "false"; }
std::string jsonValue(const Vec3s& v)
{
    return "[" + jsonValue(v[0]) + "," + jsonValue(v[1]) + "," + jsonValue(v[2]) + "]";
}

std::string quote(const std::string& s)
{
    std::string q = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') { q += '\\'; q += c; }
        else if (static_cast<unsigned char>(c) < 0x20) {
            char b[8];
            std::snprintf(b, sizeof b, "\\u%04x", unsigned(c));
            q += b;
        } else q += c;
    }
    return q + "\"";
}

template <typename GridT> bool tryBackground(const GridBase::Ptr& base, std::string& out)
{
    typename GridT::Ptr g = gridPtrCast<GridT>(base);
    if (!g) return false;
    out = jsonValue(g->background());
    return true;
}

int json(const char* path)
{
    io::File f(path);
    f.open(false);
    GridPtrVecPtr grids = f.getGrids();
    std::printf("{\"grids\":[");
    for (size_t i = 0; i < grids->size(); ++i) {
        const GridBase::Ptr& g = (*grids)[i];
        std::string bgs = "null";
        tryBackground<FloatGrid>(g, bgs) || tryBackground<DoubleGrid>(g, bgs)
            || tryBackground<Int32Grid>(g, bgs) || tryBackground<Int64Grid>(g, bgs)
            || tryBackground<BoolGrid>(g, bgs) || tryBackground<Vec3SGrid>(g, bgs)
            || tryBackground<MaskGrid>(g, bgs);
        const CoordBBox b = g->evalActiveVoxelBoundingBox();
        std::string box = "null";
        if (!b.empty()) {
            char s[256];
            std::snprintf(s, sizeof s, "[[%d,%d,%d],[%d,%d,%d]]", b.min().x(), b.min().y(),
                b.min().z(), b.max().x(), b.max().y(), b.max().z());
            box = s;
        }
        const Vec3d vs = g->voxelSize();
        std::printf("%s{\"name\":%s,\"value_type\":%s,\"active_voxel_count\":%" PRIu64
                    ",\"leaf_count\":%u,\"active_bbox\":%s,\"background\":%s,\"voxel_size\":[%s,%s,%s]}",
            i ? "," : "", quote(g->getName()).c_str(), quote(typeName(*g)).c_str(),
            uint64_t(g->activeVoxelCount()), unsigned(g->baseTree().leafCount()), box.c_str(),
            bgs.c_str(), jsonValue(vs[0]).c_str(), jsonValue(vs[1]).c_str(), jsonValue(vs[2]).c_str());
    }
    std::printf("]}\n");
    return 0;
}

// A metadata value as io_capi prints it: the C API's widened types (int64, double,
// three doubles), %.17g.
std::string listValue(const Metadata& m)
{
    const std::string t = m.typeName();
    auto num = [](double v) { return fmt17(v); };
    if (t == "string") return " " + static_cast<const StringMetadata&>(m).value();
    if (t == "bool") return static_cast<const BoolMetadata&>(m).value() ? " 1" : " 0";
    if (t == "int32") return " " + std::to_string(static_cast<const Int32Metadata&>(m).value());
    if (t == "int64") return " " + std::to_string(static_cast<const Int64Metadata&>(m).value());
    if (t == "float") return " " + num(static_cast<const FloatMetadata&>(m).value());
    if (t == "double") return " " + num(static_cast<const DoubleMetadata&>(m).value());
    if (t == "vec3i") {
        const Vec3i v = static_cast<const Vec3IMetadata&>(m).value();
        return " " + num(v[0]) + " " + num(v[1]) + " " + num(v[2]);
    }
    if (t == "vec3s") {
        const Vec3s v = static_cast<const Vec3SMetadata&>(m).value();
        return " " + num(v[0]) + " " + num(v[1]) + " " + num(v[2]);
    }
    if (t == "vec3d") {
        const Vec3d v = static_cast<const Vec3DMetadata&>(m).value();
        return " " + num(v[0]) + " " + num(v[1]) + " " + num(v[2]);
    }
    return "";
}

void listMeta(const char* prefix, const MetaMap& m)
{
    static const char* known[] = {"string", "int64", "double", "bool", "vec3d", "int32", "float", "vec3i", "vec3s"};
    for (auto it = m.beginMeta(); it != m.endMeta(); ++it) {
        const std::string t = it->second->typeName();
        const bool isKnown = std::find(std::begin(known), std::end(known), t) != std::end(known);
        std::printf("%s %s %s%s\n", prefix, it->first.c_str(), isKnown ? t.c_str() : "other",
            listValue(*it->second).c_str());
    }
}

std::string listBg(float v) { return fmt17(v); }
std::string listBg(double v) { return fmt17(v); }
std::string listBg(int32_t v) { return std::to_string(v); }
std::string listBg(int64_t v) { return std::to_string(v); }
std::string listBg(bool v) { return v ? "1" : "0"; }
std::string listBg(const Vec3s& v) { return fmt17(v[0]) + " " + fmt17(v[1]) + " " + fmt17(v[2]); }

template <typename GridT> bool tryList(const GridBase::Ptr& base)
{
    typename GridT::Ptr g = gridPtrCast<GridT>(base);
    if (!g) return false;
    std::printf("counts active=%" PRIu64 " leaves=%u background=%s\n", uint64_t(g->activeVoxelCount()),
        unsigned(g->tree().leafCount()), listBg(g->background()).c_str());
    return true;
}

int list(const char* path)
{
    io::File f(path);
    f.open(false);
    GridPtrVecPtr grids = f.getGrids();
    // By name, then file order, as dump.
    std::stable_sort(grids->begin(), grids->end(),
        [](const GridBase::Ptr& a, const GridBase::Ptr& b) { return a->getName() < b->getName(); });
    std::printf("file grids=%zu\n", grids->size());
    listMeta("meta", *f.getMetadata());
    for (size_t i = 0; i < grids->size(); ++i) {
        const GridBase::Ptr& g = (*grids)[i];
        std::printf("grid %s %s\n", g->getName().c_str(), typeName(*g).c_str());
        listMeta("gmeta", *g);
        const CoordBBox b = g->evalActiveVoxelBoundingBox();
        if (b.empty()) std::printf("bbox empty\n");
        else std::printf("bbox %d %d %d %d %d %d\n", b.min().x(), b.min().y(), b.min().z(),
            b.max().x(), b.max().y(), b.max().z());
        tryList<FloatGrid>(g) || tryList<DoubleGrid>(g) || tryList<Int32Grid>(g) || tryList<Int64Grid>(g)
            || tryList<BoolGrid>(g) || tryList<Vec3SGrid>(g) || tryList<MaskGrid>(g);
        const Mat4d m = g->transform().baseMap()->getAffineMap()->getMat4();
        std::printf("transform");
        for (int r = 0; r < 4; ++r) for (int c = 0; c < 4; ++c) {
            double v = clean(m(r, c));
            uint64_t bits;
            std::memcpy(&bits, &v, 8);
            std::printf(" %016" PRIx64, bits);
        }
        std::printf("\n");
    }
    return 0;
}

int halfref(const char* in, const char* out)
{
    io::File f(in);
    f.open(false);
    GridPtrVecPtr grids = f.getGrids();
    MetaMap::Ptr meta = f.getMetadata();
    f.close();
    for (auto& g : *grids) {
        if (g->isType<FloatGrid>() || g->isType<Vec3SGrid>()) g->setSaveFloatAsHalf(true);
    }
    io::File o(out);
    o.setCompression(io::COMPRESS_ACTIVE_MASK);
    o.setGridStatsMetadataEnabled(false);
    o.write(*grids, *meta);
    o.close();
    return 0;
}

}  // namespace

int readTree(const char* path, const char* name)
{
    io::File f(path);
    f.open(false);
    GridBase::Ptr g = f.readGrid(name);
    if (!(tryDump<FloatGrid>(g) || tryDump<DoubleGrid>(g) || tryDump<Int32Grid>(g)
        || tryDump<Int64Grid>(g) || tryDump<BoolGrid>(g) || tryDump<Vec3SGrid>(g)
        || tryDump<MaskGrid>(g))) {
        std::printf("unsupported %s\n", g->type().c_str());
        return 1;
    }
    return 0;
}

int main(int argc, char** argv)
{
    initialize();
    try {
        if (argc == 3 && !std::strcmp(argv[1], "dump")) return dump(argv[2]);
        if (argc == 3 && !std::strcmp(argv[1], "json")) return json(argv[2]);
        if (argc == 4 && !std::strcmp(argv[1], "halfref")) return halfref(argv[2], argv[3]);
        if (argc == 3 && !std::strcmp(argv[1], "list")) return list(argv[2]);
        if (argc == 4 && !std::strcmp(argv[1], "tree")) return readTree(argv[2], argv[3]);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "io_check: %s: %s\n", argv[2], e.what());
        return 1;
    }
    std::fprintf(stderr, "usage: io_check dump FILE | json FILE | halfref IN OUT | list FILE | tree FILE NAME\n");
    return 2;
}
