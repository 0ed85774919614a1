#pragma once
/// \file BestPath.h
/// \brief The best valid path of a metaheuristic planner's search: who found it, who made it
/// better and by how much, and the reports every improvement owes the user.
///
/// Why a class: every stage of the pipeline (the first-path planners, the optimizer, the
/// co-planners, the refinement) offers paths, from the planner's thread and from the
/// optimizer's callbacks, and each accepted path must be reported the same way (OMPL's
/// intermediate-solution callback, the progress property, the objective's threshold). offer()
/// is that one way; the cost it reports never gets worse.

#include <array>
#include <atomic>
#include <cstddef>
#include <functional>
#include <memory>
#include <mutex>

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/Planner.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/geometric/PathGeometric.h>

namespace ompl_mcoa
{
    class BestPath
    {
    public:
        /// Who made the best path better (for reports: the ablation's "who did it").
        /// `Planner`: an OMPL planner the pipeline ran (first path, rescue, a restart's new
        /// route); `Optimizer`: an evaluation of the optimizer; `CoPlanner`: a co-planner's path
        /// (with its reduction and refinement); `Refinement`: local refinement or the polish of
        /// the best path itself.
        enum class Source
        {
            Planner,
            Optimizer,
            CoPlanner,
            Refinement
        };
        static constexpr std::size_t kSources = 4;
        /// Lower-case name of a source ("planner", "optimizer", "co_planner", "refinement").
        static const char *sourceName(Source s);

        /// The scalarised cost of the search (WaypointProblem::scalarise), for the gains.
        using Scalarise = std::function<double(const ompl::base::Cost &)>;

        /// Forgets the path, the gains and the satisfied flag.
        void clear();
        /// Where offers are reported: the planner (for the callback), its problem definition
        /// (its intermediate-solution callback), the objective that orders the costs.
        void bind(const ompl::base::Planner *planner, ompl::base::ProblemDefinitionPtr pdef,
                  ompl::base::OptimizationObjectivePtr opt);
        /// The scalarisation of the gains (unset: no gain is recorded).
        void setScalarise(Scalarise s)
        {
            scalarise_ = std::move(s);
        }

        /// Makes \p path, found by \p source, the best unless the current best is better; reports
        /// it (progress value, intermediate-solution callback, satisfied flag) and credits
        /// \p source with the improvement. Thread-safe. Returns whether it became the best.
        bool offer(std::shared_ptr<ompl::geometric::PathGeometric> path, const ompl::base::Cost &cost, Source source);

        /// The best path (null before one) and its cost, read together.
        std::shared_ptr<ompl::geometric::PathGeometric> path(ompl::base::Cost *cost = nullptr) const;
        bool has() const;
        /// The best cost's scalarised value (NaN before one); 0 without a scalarisation.
        double scalarised() const;
        /// Whether \p cost is better than the best (true before one).
        bool improves(const ompl::base::Cost &cost) const;

        /// The sum of the improvements \p s made, in the scalarised cost; the first path is not one.
        double gain(Source s) const;
        /// Who found the first path (Planner before any).
        Source first() const;
        /// Whether the best meets the objective's threshold.
        bool satisfied() const
        {
            return satisfied_.load();
        }
        /// The best cost's value, safe from any thread (the objective's infinite cost before one).
        double costValue() const
        {
            return costValue_.load();
        }
        /// The value the progress property shows before a path exists.
        void setCostValue(double v)
        {
            costValue_.store(v);
        }

    private:
        void report(const ompl::geometric::PathGeometric &path, const ompl::base::Cost &cost);

        mutable std::mutex mutex_;
        std::shared_ptr<ompl::geometric::PathGeometric> path_;
        ompl::base::Cost cost_;
        std::array<double, kSources> gains_{};
        Source first_{Source::Planner};
        const ompl::base::Planner *planner_{nullptr};
        ompl::base::ProblemDefinitionPtr pdef_;
        ompl::base::OptimizationObjectivePtr opt_;
        Scalarise scalarise_;
        std::atomic<bool> satisfied_{false};
        std::atomic<double> costValue_{0.0};
    };
}  // namespace ompl_mcoa
