#pragma once
/// \file FirstPath.h
/// \brief The pipeline's first stage: the seeds of the search. The straight line is evaluated;
/// when it is invalid (or always, in mode `planner`) the first-path planner races the roadmap
/// and, late, the explorer (PlannerRunner); when nothing is found, the first rescue rounds run.
/// Every path found is refined and reported as the best at once.

#include <functional>
#include <string>
#include <vector>

#include <ompl/base/GenericParam.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>

#include "ompl_mcoa/planners/pipeline/PlannerRunner.h"
#include "ompl_mcoa/planners/pipeline/Rescue.h"

namespace ompl_mcoa
{
    class FirstPathStage
    {
    public:
        struct Settings
        {
            /// Which seeds (warm_start): off, line, auto (default), planner.
            WarmStartMode mode{WarmStartMode::Auto};
            /// The first-path planner (warm_start_planner).
            std::string planner{"RRTConnect"};
            /// Seconds each of its runs may take (warm_start_time).
            double time{0.05};
            /// Its runs, each seeding one path (warm_start_runs).
            unsigned int runs{1};
            /// Rescue rounds when nothing is found, and no second run after a first that found
            /// nothing (persist).
            bool persist{true};
        };
        /// Called with the race's runs once it is over (the portfolio's roadmap co-planner goes
        /// on with the race's roadmap).
        using AfterRace = std::function<void(const PlannerRunner::Runs &)>;

        Settings &settings()
        {
            return settings_;
        }
        const Settings &settings() const
        {
            return settings_;
        }
        void setAfterRace(AfterRace after)
        {
            afterRace_ = std::move(after);
        }
        /// Declares the stage's parameters on a planner's ParamSet (messages name \p planner,
        /// which must outlive the parameters, as a planner's name does).
        void declareParams(ompl::base::ParamSet &params, const std::string &planner);

        /// The planners' paths (none when the mode does not run planners or nothing was found);
        /// sets ctx.lineValid.
        std::vector<ompl::geometric::PathGeometric> run(SearchContext &ctx, const PlannerRunner &runner,
                                                        RescueStage &rescue,
                                                        const ompl::base::PlannerTerminationCondition &ptc) const;

        /// The initial points of a run seeded with \p paths, in base coordinates: the user's path,
        /// the straight line (unless the mode is off), then \p paths.
        std::vector<std::vector<double>> points(const SearchContext &ctx,
                                                const std::vector<ompl::geometric::PathGeometric> &paths) const;

    private:
        Settings settings_;
        AfterRace afterRace_;
    };
}  // namespace ompl_mcoa
