// libFuzzer target: the UAV world-file reader (YAML/JSON through yaml-cpp, then World::validate).
// A refusal is WorldFileError; anything else is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "ompl_mcoa/worlds/uav/WorldFile.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char *>(data), size);
    try
    {
        // No folder: an image terrain names a file that does not exist (the image reader has
        // its own target, fuzz_map).
        const auto w = ompl_mcoa::worlds::uav::parseWorld(text, "fuzz.yaml", "/nonexistent-fuzz-dir");
        (void)w.terrain->height(w.start[0], w.start[1]);
    }
    catch (const ompl_mcoa::worlds::uav::WorldFileError &)
    {
    }
    return 0;
}
