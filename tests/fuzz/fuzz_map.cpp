// libFuzzer target: the map readers. Input starting with 'P' goes to the PNM reader (grid maps and
// height maps), anything else to the MovingAI .map reader. A refusal is std::runtime_error or
// std::invalid_argument; anything else (a crash, another exception, a sanitizer report) is a bug.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>

#include "ompl_mcoa/worlds/Image.h"
#include "ompl_mcoa/worlds/grid/GridMap.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char *>(data), size);
    std::istringstream in(text, std::ios::binary);
    try
    {
        if (!text.empty() && text[0] == 'P')
        {
            const auto img = ompl_mcoa::worlds::parsePnm(in, "fuzz.pgm");
            if (img.grey.size() != img.width * img.height || img.grey.size() > ompl_mcoa::worlds::kMaxImagePixels)
                __builtin_trap();
            for (auto v : img.grey)
                if (v > img.maxval)
                    __builtin_trap();
        }
        else
        {
            const auto map = ompl_mcoa::worlds::grid::parseMovingAIMap(in, "fuzz.map");
            if (static_cast<std::size_t>(map.width()) * static_cast<std::size_t>(map.height()) >
                ompl_mcoa::worlds::grid::kMaxMapCells)
                __builtin_trap();
            (void)map.freeCount();
        }
    }
    catch (const std::runtime_error &)
    {
    }
    catch (const std::invalid_argument &)
    {
    }
    return 0;
}
