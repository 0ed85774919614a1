#pragma once
/// \file RunRecord.h
/// \brief What the programs record of a planner's run: the seeding of a benchmark run, the time
/// of its first solution, the counters it reports (Benchmark run properties for mcoa_benchmark,
/// evaluations and iterations for mcoa_plan).
///
/// Why one file: these are the only places where a program reads MetaheuristicPlanner's own
/// counters (evaluationCount, coPlannerRounds, improvementBy, sourceName, ...), so a change of
/// that API is adapted here, once, and every program records the same.

#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include <ompl/base/Planner.h>
#include <ompl/tools/benchmark/Benchmark.h>

namespace ompl_mcoa::programs
{
    /// A REAL value of a Benchmark log: "%.10g", "nan", "inf" or "-inf".
    std::string logNumber(double v);

    /// Seeds one run: ompl::RNG's global seed (OMPL's "random number generation already
    /// started" warning silenced) and, for a MetaheuristicPlanner, its optimizer's seed.
    void seedRun(ompl::base::Planner &planner, std::uint64_t seed);

    /// Fills a Benchmark run's properties with what the planner counts. A MetaheuristicPlanner:
    /// "evaluations" (the optimizer's and the pipeline's own "path evaluations"), "iterations"
    /// (all its optimizer's runs), "optimizer seed", the inner OMPL planners' share ("first_path
    /// time", "co_planner rounds", "co_planner time", "inner planner checks"), "routes", "stop
    /// reason" (why solve() returned), and one "gain SOURCE" per improvement source (who made the
    /// best path better after the first one). Another planner: "iterations" from its progress
    /// property, unless OMPL's Benchmark already recorded one.
    void recordPlannerRun(const ompl::base::Planner &planner, ompl::tools::Benchmark::RunProperties &run);

    /// Evaluations and iterations a planner spent: the metaheuristics count them; for OMPL
    /// planners the motion checks stand for evaluations, and the iterations come from the
    /// planner's progress property when it has one.
    struct PlannerEffort
    {
        std::size_t evaluations{0}, iterations{0};
    };
    PlannerEffort plannerEffort(const ompl::base::Planner &planner, const ompl::base::SpaceInformation &si);

    /// The evaluations a MetaheuristicPlanner has spent so far (safe while solve() runs);
    /// nothing for another planner.
    std::optional<std::size_t> evaluationsSoFar(const ompl::base::Planner &planner);

    /// The time from start() to the first report() of a run (an intermediate solution), seconds;
    /// NaN until then. report() may be called from the planner's threads.
    class FirstSolutionClock
    {
    public:
        void start();
        void report();
        /// NaN when nothing was reported since start().
        double seconds() const
        {
            return first_.load();
        }

    private:
        std::chrono::steady_clock::time_point t0_{std::chrono::steady_clock::now()};
        std::atomic<double> first_{std::numeric_limits<double>::quiet_NaN()};
        std::atomic<bool> reported_{false};
    };
}  // namespace ompl_mcoa::programs
