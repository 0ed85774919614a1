#include "ompl_mcoa/planners/pipeline/Rescue.h"

#include <algorithm>
#include <cmath>

#include <ompl/util/Console.h>

namespace og = ompl::geometric;

namespace ompl_mcoa
{
    namespace
    {
        /// The fallback planners tried before the explorer and the first-path planner: PRM solves
        /// OMPL's HypercubeBenchmark corridor in 6-D in about 0.12 s whatever the seed, and needs
        /// no projection.
        const char *const kFallbackPlanners[] = {"PRM"};
    }  // namespace

    std::vector<og::PathGeometric> RescueStage::round(SearchContext &ctx, const PlannerRunner &runner,
                                                      const ompl::base::PlannerTerminationCondition &ptc,
                                                      const std::string &planner, double time)
    {
        const unsigned round = rounds_++;
        // PRM first, then the explorer, then the first-path planner. PRM before the explorer: a
        // projection planner's speed in a corridor depends on the random projection it gets,
        // PRM's does not (docs/planner.md, "First path").
        std::vector<std::string> names;
        const auto add = [&names](const std::string &n)
        {
            if (n != "off" && std::find(names.begin(), names.end(), n) == names.end())
                names.push_back(n);
        };
        for (const char *n : kFallbackPlanners)
            add(n);
        add(runner.settings().explorer);
        add(planner);
        const double runTime =
            std::max(time, PlannerRunner::kFirstFallbackTime) * std::ldexp(1.0, 2 * static_cast<int>(round));
        for (const auto &name : names)
        {
            if (ptc())
                break;
            OMPL_INFORM("%s: no exact solution yet; fallback planner %s for up to %g s", ctx.name.c_str(), name.c_str(),
                        runTime);
            auto paths = runner.run(ctx, name, 1, runTime, false, ptc).paths;
            if (!paths.empty())
                return paths;
        }
        return {};
    }
}  // namespace ompl_mcoa
