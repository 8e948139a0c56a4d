// tools_compare's driver: runs the registered tests (see bridge.h).
#include "bridge.h"

int main(int argc, char** argv)
{
    openvdb::initialize();
    const std::string filter = argc > 1 ? argv[1] : "";
    int ran = 0;
    for (const auto& t : tools::registry()) {
        if (!filter.empty() && std::string(t.name).find(filter) == std::string::npos) continue;
        const long before = tools::g_fail;
        t.run();
        ++ran;
        std::printf("%s %s\n", tools::g_fail == before ? "ok  " : "FAIL", t.name);
    }
    std::printf("tools-test: %ld passed, %ld failed (%d tests)\n", tools::g_pass, tools::g_fail,
                ran);
    return tools::g_fail == 0 && ran > 0 ? 0 : 1;
}
