// The i64, bool, vec3f and mask runs of vdb_compare (see compare.h), in a translation
// unit of their own so that the two halves compile in parallel.
#include "compare.h"

using namespace vdbcmp;

int vdbcmp::runGroupB(const Options& o, bool& plantPending, int& runs, bool& any)
{
    int failed = 0;
    if (wanted(o, "i64", any)) failed += runType<TI64>(o, plantPending), runs += o.seeds;
    if (wanted(o, "bool", any)) failed += runType<TBool>(o, plantPending), runs += o.seeds;
    if (wanted(o, "vec3f", any)) failed += runType<TVec3>(o, plantPending), runs += o.seeds;
    if (wanted(o, "mask", any)) failed += runType<TMask>(o, plantPending), runs += o.seeds;
    return failed;
}
