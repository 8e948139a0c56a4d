// vdb_compare: oxvdb against OpenVDB, operation by operation (issue 4, correctness).
// What it does, its options and its known-difference handling: compare.h. This file has
// main and the f32, f64 and i32 runs; types_b.cpp the others.
#include "compare.h"

using namespace vdbcmp;

int vdbcmp::runGroupA(const Options& o, bool& plantPending, int& runs, bool& any)
{
    int failed = 0;
    if (wanted(o, "f32", any)) failed += runType<TF32>(o, plantPending), runs += o.seeds;
    if (wanted(o, "f64", any)) failed += runType<TF64>(o, plantPending), runs += o.seeds;
    if (wanted(o, "i32", any)) failed += runType<TI32>(o, plantPending), runs += o.seeds;
    return failed;
}


int main(int argc, char** argv)
{
    std::setvbuf(stdout, nullptr, _IOLBF, 0);
    Options o;
    o.seed = uint64_t(envLong("OXVDB_SEED", 1));
    o.seeds = int(envLong("OXVDB_SEEDS", 2));
    o.batches = int(envLong("OXVDB_BATCHES", 24));
    o.ops = int(envLong("OXVDB_OPS", 40));
    o.plant = envLong("OXVDB_PLANT", 0) != 0;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto val = [&]() -> const char* {
            if (i + 1 >= argc) {
                std::fprintf(stderr, "vdb_compare: %s needs a value\n", a.c_str());
                std::exit(2);
            }
            return argv[++i];
        };
        if (a == "--seed") o.seed = std::strtoull(val(), nullptr, 10);
        else if (a == "--seeds") o.seeds = std::atoi(val());
        else if (a == "--batches") o.batches = std::atoi(val());
        else if (a == "--ops") o.ops = std::atoi(val());
        else if (a == "--type") o.type = val();
        else if (a == "--plant") o.plant = true;
        else if (a == "--no-shrink") o.shrink = false;
        else if (a == "--show-ops") o.showOps = true;
        else if (a == "--strict") g_strict = true;
        else {
            std::fprintf(stderr,
                         "usage: vdb_compare [--type f32|f64|i32|i64|bool|vec3f|mask|all] "
                         "[--seed S] [--seeds N] [--batches B] [--ops K] [--plant] "
                         "[--strict] [--no-shrink] [--show-ops]\n");
            return 2;
        }
    }
    openvdb::initialize();
    std::printf("vdb_compare: oxvdb %s vs OpenVDB %s; seeds %" PRIu64 "..%" PRIu64
                ", %d batches of %d ops per run%s\n",
                oxvdb_version(), openvdb::getLibraryVersionString(), o.seed,
                o.seed + uint64_t(o.seeds) - 1, o.batches, o.ops,
                o.plant ? ", PLANTED MISMATCH (this run must fail)" : "");
    const auto t0 = std::chrono::steady_clock::now();
    bool plantPending = o.plant;
    int failedRuns = 0, runs = 0;
    bool any = false;
    failedRuns += runGroupA(o, plantPending, runs, any);
    failedRuns += runGroupB(o, plantPending, runs, any);
    if (!any) {
        std::fprintf(stderr, "vdb_compare: unknown --type %s\n", o.type.c_str());
        return 2;
    }
    const double secs =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("vdb_compare: %d of %d runs failed (%.1f s)\n", failedRuns, runs, secs);
    for (const Known& k : g_known) {
        if (g_strict || k.hits == 0) continue;
        std::printf("known difference steered around %ld times (--strict to see it fail):\n"
                    "    %s;\n    here: %s\n",
                    k.hits, k.what, k.workaround);
    }
    std::printf("openvdb-test: %ld passed, %ld failed\n", g_passed, g_failed);
    return g_failed == 0 && failedRuns == 0 ? 0 : 1;
}
