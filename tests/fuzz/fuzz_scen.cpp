// libFuzzer target: the MovingAI .scen reader. A refusal is std::runtime_error; a query that is
// read must lie inside the map size it states.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>

#include "ompl_mcoa/programs/Scen.h"  // the .scen reader lives with the programs

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    std::istringstream in(std::string(reinterpret_cast<const char *>(data), size));
    try
    {
        const auto scen = ompl_mcoa::programs::parseScen(in, "fuzz.scen");
        for (const auto &q : scen.queries)
            if (q.startCol < 0 || q.startCol >= q.mapWidth || q.goalRow < 0 || q.goalRow >= q.mapHeight ||
                !(q.octileOptimum >= 0))
                __builtin_trap();
    }
    catch (const std::runtime_error &)
    {
    }
    return 0;
}
