// makeScenario(): the one place that maps a scenario name or file to a world.
#include "ompl_mcoa/worlds/Scenario.h"

#include <algorithm>
#include <stdexcept>

#include "ompl_mcoa/worlds/uav/UavScenario.h"
#include "ompl_mcoa/worlds/grid/GridScenario.h"

namespace ompl_mcoa::worlds
{
    namespace
    {
        std::string lower(std::string s)
        {
            std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
            return s;
        }
        bool endsWith(const std::string &s, const std::string &tail)
        {
            return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
        }
    }  // namespace

    std::vector<std::string> builtinScenarios()
    {
        std::vector<std::string> names{"uav"};
        for (const auto &g : grid::builtinGridScenarios())
            names.push_back(g);
        return names;
    }

    ScenarioPtr makeScenario(const std::string &spec, const ScenarioOptions &options)
    {
        const std::string s = lower(spec);
        // --- UAV world: the paper's default and UAV world files -----------------------------
        if (s.empty() || s == "uav")
            return uav::makeUavScenario("uav", options);
        if (endsWith(s, ".yaml") || endsWith(s, ".yml") || endsWith(s, ".json"))
            return uav::makeUavScenario(spec, options);

        // --- Grid worlds: "grid20|grid40|grid60", MovingAI .map, .ppm/.pgm images -------------
        for (const auto &g : grid::builtinGridScenarios())
            if (s == g)
                return grid::makeGridScenario(g, options);
        if (endsWith(s, ".map") || endsWith(s, ".ppm") || endsWith(s, ".pgm"))
            return grid::makeGridScenario(spec, options);

        std::string known;
        for (const auto &n : builtinScenarios())
            known += (known.empty() ? "" : ", ") + n;
        throw std::invalid_argument("unknown scenario '" + spec + "' (known: " + known +
                                    ", a UAV world file .yaml/.yml/.json, or a grid map .map/.ppm/.pgm)");
    }
}  // namespace ompl_mcoa::worlds
