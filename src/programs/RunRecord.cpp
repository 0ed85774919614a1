// What the programs record of a planner's run (RunRecord.h).
#include "ompl_mcoa/programs/RunRecord.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "ompl_mcoa/planners/MetaheuristicPlanner.h"

namespace ob = ompl::base;

namespace ompl_mcoa::programs
{
    std::string logNumber(double v)
    {
        if (std::isnan(v))
            return "nan";
        if (std::isinf(v))
            return v > 0 ? "inf" : "-inf";
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.10g", v);
        return buf;
    }

    void seedRun(ob::Planner &planner, std::uint64_t seed)
    {
        const auto level = ompl::msg::getLogLevel();
        ompl::msg::setLogLevel(ompl::msg::LOG_NONE);  // "Random number generation already started..."
        ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed));
        ompl::msg::setLogLevel(level);
        if (auto *mp = dynamic_cast<MetaheuristicPlanner *>(&planner))
            mp->setSeed(seed);
    }

    void recordPlannerRun(const ob::Planner &planner, ompl::tools::Benchmark::RunProperties &run)
    {
        if (const auto *mp = dynamic_cast<const MetaheuristicPlanner *>(&planner))
        {
            run["evaluations INTEGER"] = std::to_string(mp->evaluationCount());
            run["path evaluations INTEGER"] = std::to_string(mp->pathEvaluations());
            run["iterations INTEGER"] = std::to_string(mp->iterationCount());
            run["optimizer seed INTEGER"] = std::to_string(mp->usedSeed());
            // The inner OMPL planners' share of the run: the first-path planners (race, rescue,
            // restarts' new routes) and the portfolio's co-planners; their checks (counted).
            run["first_path time REAL"] = logNumber(mp->firstPathSeconds());
            run["co_planner rounds INTEGER"] = std::to_string(mp->coPlannerRounds());
            run["co_planner time REAL"] = logNumber(mp->coPlannerSeconds());
            run["inner planner checks INTEGER"] = std::to_string(mp->innerPlannerChecks());
            run["routes INTEGER"] = std::to_string(mp->routeCount());
            run["stop reason VARCHAR(64)"] = mp->stopReason();
            // Who made the best path better after the first one (the ablation's parts).
            for (std::size_t i = 0; i < MetaheuristicPlanner::kSources; ++i)
            {
                const auto src = static_cast<MetaheuristicPlanner::Source>(i);
                run[std::string("gain ") + MetaheuristicPlanner::sourceName(src) + " REAL"] =
                    logNumber(mp->improvementBy(src));
            }
        }
        else if (run.find("iterations INTEGER") == run.end())
        {
            const auto &progress = planner.getPlannerProgressProperties();
            const auto it = progress.find("iterations INTEGER");
            if (it != progress.end())
                run["iterations INTEGER"] = it->second();
        }
    }

    PlannerEffort plannerEffort(const ob::Planner &planner, const ob::SpaceInformation &si)
    {
        if (const auto *mh = dynamic_cast<const MetaheuristicPlanner *>(&planner))
            return {mh->evaluationCount(), mh->iterationCount()};
        const auto mv = si.getMotionValidator();
        std::size_t iterations = 0;
        const auto &props = planner.getPlannerProgressProperties();
        const auto it = props.find("iterations INTEGER");
        if (it != props.end())
            iterations = std::strtoull(it->second().c_str(), nullptr, 10);
        return {mv->getValidMotionCount() + mv->getInvalidMotionCount(), iterations};
    }

    std::optional<std::size_t> evaluationsSoFar(const ob::Planner &planner)
    {
        if (const auto *mh = dynamic_cast<const MetaheuristicPlanner *>(&planner))
            return mh->evaluationCount();
        return std::nullopt;
    }

    void FirstSolutionClock::start()
    {
        first_.store(std::numeric_limits<double>::quiet_NaN());
        reported_.store(false);
        t0_ = std::chrono::steady_clock::now();
    }

    void FirstSolutionClock::report()
    {
        const double now = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
        if (!reported_.exchange(true))  // only the first report of a run counts
            first_.store(now);
    }
}  // namespace ompl_mcoa::programs
