// The random block maps of the route study (benchmark/experiments/route-study.sh): COUNT maps of the grid
// layer's randomBlockMap (the paper's kind of map: 1..4 x 1..4 blocks dropped at random), with
// width, height and density drawn from one seeded engine, written as MovingAI .map files, with
// an index CSV (file, width, height, density, map seed, blocked fraction, exact optimum).
//
//   ./build/benchmark/mcoa_route_maps --count 20 --seed 1 --out results/route-study/maps
//
// Map k: width and height uniform in [min-size, max-size], density uniform in [min-density,
// max-density], map seed = 100000 * seed + 1000 * k; when the bottom-left and top-right cells
// are not connected, or the straight line between them is free (a trivial map), the map seed is
// increased (at most 999 times) until they are. Deterministic for a seed (std::mt19937_64).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <random>

#include "ompl_mcoa/programs/Cli.h"
#include "ompl_mcoa/programs/CommandLine.h"
#include "ompl_mcoa/programs/Output.h"
#include "ompl_mcoa/worlds/grid/GridMap.h"
#include "ompl_mcoa/worlds/grid/GridScenario.h"

namespace po = boost::program_options;
namespace fs = std::filesystem;
namespace pr = ompl_mcoa::programs;
using namespace ompl_mcoa::worlds::grid;

namespace
{
    /// The command line, checked.
    struct Request
    {
        unsigned count = 0;
        std::uint64_t seed = 1;
        int minSize = 0, maxSize = 0;
        double minDensity = 0.0, maxDensity = 0.0;
        std::string out;
    };

    /// Reads the command line into \p rq; an exit code when the program is done (--help,
    /// --version, bad input).
    std::optional<int> parseCommandLine(int argc, char **argv, Request &rq)
    {
        std::string countText, seedText, minSizeText, maxSizeText, minDensityText, maxDensityText;
        po::options_description desc("mcoa_route_maps: seeded random block maps for the route study\nOptions");
        desc.add_options()("help,h", "this help")("count", po::value(&countText)->default_value("20"),
                                                  "maps to write, 1..1000")(
            "seed", po::value(&seedText)->default_value("1"),
            "seed of the size/density draws and of the map seeds, 1..4294967295")(
            "min-size", po::value(&minSizeText)->default_value("32"), "smallest width/height, cells, 8..1024")(
            "max-size", po::value(&maxSizeText)->default_value("128"), "largest width/height, cells, min-size..1024")(
            "min-density", po::value(&minDensityText)->default_value("0.15"), "smallest blocked fraction, 0..0.6")(
            "max-density", po::value(&maxDensityText)->default_value("0.35"),
            "largest blocked fraction, min-density..0.6")("out", po::value(&rq.out)->required(),
                                                          "output directory (created); index.csv and the .map files");
        try
        {
            po::variables_map vm;
            if (!pr::readCommandLine(argc, argv, desc, vm))
                return pr::kExitOk;
            rq.count = static_cast<unsigned>(pr::parseInteger("--count", countText, 1, 1000));
            rq.seed = pr::parseSeed("--seed", seedText);
            rq.minSize = static_cast<int>(pr::parseInteger("--min-size", minSizeText, 8, 1024));
            rq.maxSize = static_cast<int>(
                pr::parseInteger("--max-size", maxSizeText, static_cast<std::uint64_t>(rq.minSize), 1024));
            rq.minDensity = pr::parseReal("--min-density", minDensityText, 0.0, 0.6, false);
            rq.maxDensity = pr::parseReal("--max-density", maxDensityText, rq.minDensity, 0.6, false);
        }
        catch (const std::exception &e)
        {
            std::cerr << "mcoa_route_maps: " << e.what() << "\n";
            return pr::kExitBadInput;
        }
        return std::nullopt;
    }

    /// Map k of size w x h: the first map seed from 100000 * seed + 1000 * k whose corners are
    /// connected and not joined by the straight line; writes the map and its index row.
    void writeMap(const Request &rq, unsigned k, int w, int h, double density, std::ostream &index)
    {
        const std::uint64_t first = 100000ull * rq.seed + 1000ull * k;
        for (std::uint64_t ms = first;; ++ms)
        {
            if (ms == first + 999)
                throw std::runtime_error("map " + std::to_string(k + 1) +
                                         ": no connected, non-trivial map in 999 seeds");
            auto map = std::make_shared<GridMap>(randomBlockMap(w, h, density, ms));
            const Point start{0.5, h - 0.5}, goal{w - 0.5, 0.5};
            const GridScenario scenario(map, map->source(), start, goal);
            const double line = std::hypot(goal[0] - start[0], goal[1] - start[1]);
            if (!scenario.optimalPath().found() || scenario.optimum() <= line * (1.0 + 1e-9))
                continue;
            char name[128];
            std::snprintf(name, sizeof name, "random-%02u-%dx%d.map", k + 1, w, h);
            const std::string mapFile = (fs::path(rq.out) / name).string();
            std::ofstream f = pr::openOutput(mapFile);
            f << "type octile\nheight " << h << "\nwidth " << w << "\nmap\n";
            for (const auto &row : map->rows())
                f << row << "\n";
            pr::checkWritten(f, mapFile);
            const double blocked = 1.0 - static_cast<double>(map->freeCount()) / (static_cast<double>(w) * h);
            char line_[256];
            std::snprintf(line_, sizeof line_, "%s,%d,%d,%.4f,%llu,%.4f,%.6f\n", name, w, h, density,
                          static_cast<unsigned long long>(ms), blocked, scenario.optimum());
            index << line_;
            return;
        }
    }
}  // namespace

int main(int argc, char **argv)
{
    Request rq;
    if (const auto done = parseCommandLine(argc, argv, rq))
        return *done;
    try
    {
        fs::create_directories(rq.out);
        const std::string indexFile = (fs::path(rq.out) / "index.csv").string();
        std::ofstream index = pr::openOutput(indexFile);
        index << "file,width,height,density,map_seed,blocked,optimum\n";
        std::mt19937_64 rng(rq.seed);
        const auto uniform01 = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
        for (unsigned k = 0; k < rq.count; ++k)
        {
            const auto span = static_cast<std::uint64_t>(rq.maxSize - rq.minSize + 1);
            const int w = rq.minSize + static_cast<int>(rng() % span), h = rq.minSize + static_cast<int>(rng() % span);
            const double density = rq.minDensity + (rq.maxDensity - rq.minDensity) * uniform01();
            writeMap(rq, k, w, h, density, index);
        }
        pr::checkWritten(index, indexFile);
    }
    catch (const std::exception &e)
    {
        std::cerr << "mcoa_route_maps: " << e.what() << "\n";
        return pr::kExitNoSolution;  // a failure after the input was accepted (Cli.h)
    }
    return pr::kExitOk;
}
