// buildPlanner() (PlannerBuilder.h).
#include "ompl_mcoa/programs/PlannerBuilder.h"

#include <algorithm>
#include <cstdio>

#include "ompl_mcoa/planners/MetaheuristicPlanner.h"
#include "ompl_mcoa/planners/PlannerFactory.h"
#include "ompl_mcoa/programs/Schedule.h"

namespace ob = ompl::base;

namespace ompl_mcoa::programs
{
    ob::PlannerPtr buildPlanner(const PlannerSpec &spec, const worlds::Scenario &scenario,
                                const ob::SpaceInformationPtr &si, const PlannerSettings &settings)
    {
        ob::PlannerPtr planner;
        try
        {
            planner = makePlanner(spec.name, si);
        }
        catch (const std::invalid_argument &e)
        {
            throw BadInput(e.what());
        }
        auto *mh = dynamic_cast<MetaheuristicPlanner *>(planner.get());
        if (mh)
        {
            const std::string name = planner->getName();
            auto setCount = [&](const char *param, const std::optional<unsigned> &v)
            {
                if (v)
                    applyParam(*planner, param, std::to_string(*v));
            };
            setCount("population_size", settings.population);
            setCount("iterations", settings.iterations);
            setCount("schedules", settings.schedules);
            setCount("waypoints", settings.waypoints);
            if (settings.seed)
                mh->setSeed(static_cast<unsigned long>(*settings.seed));
            if (!settings.warmStart.empty())
                applyParam(*planner, "warm_start", settings.warmStart, settings.warmStartOption);
            if (settings.worldRefiner)
                if (auto refiner = scenario.pathRefiner())
                    mh->setPathRefiner(std::move(refiner));
        }
        applyParams(*planner, spec);
        if (mh)
        {
            if (settings.evaluationBudget > 0)
            {
                mh->setMaxEvaluations(static_cast<unsigned long>(settings.evaluationBudget));
                if (!spec.find("iterations"))
                    mh->setIterations(static_cast<unsigned>(std::min<std::size_t>(
                        scheduleFor(*mh, settings.paperIterations, settings.evaluationBudget), 4294967295u)));
            }
            checkSearchMemory(mh->getPopulationSize(), mh->getWaypoints(), si->getStateSpace()->getDimension());
        }
        return planner;
    }

    void refuseForOmplPlanner(const PlannerSpec &spec, const std::string &option, const std::string &budget)
    {
        if (!spec.metaheuristic)
            throw BadInput(option + " applies to the metaheuristics only; " + spec.name +
                           " is an OMPL planner (its budget is " + budget + ")");
    }

    void checkSearchMemory(std::uint64_t population, std::uint64_t waypoints, std::uint64_t dimension)
    {
        const double bytes =
            8.0 * static_cast<double>(population) * static_cast<double>(waypoints) * static_cast<double>(dimension);
        if (bytes <= static_cast<double>(kMaxSearchMemoryBytes))
            return;
        char buf[256];
        std::snprintf(buf, sizeof buf,
                      "population %llu x %llu waypoints x %llu reals per state x 8 bytes = %.0f bytes (%.1f MiB) "
                      "exceeds the planner's limit of %zu bytes (%zu MiB)",
                      static_cast<unsigned long long>(population), static_cast<unsigned long long>(waypoints),
                      static_cast<unsigned long long>(dimension), bytes, bytes / 1048576.0, kMaxSearchMemoryBytes,
                      kMaxSearchMemoryBytes >> 20);
        throw BadInput(buf);
    }
}  // namespace ompl_mcoa::programs
