#pragma once
/// \file WaypointSearch.h
/// \brief The optimizer's side of a metaheuristic planner's search: the waypoint problem, the
/// frame the optimizer sees it in, and the restarts that move that frame (optim::Restarts).
///
/// The problem is in the encoder's absolute coordinates; the optimizer searches it through an
/// optim::SubBox whose zero is the straight line (the line frame, default) or the origin
/// (absolute), and whose box the restarts move onto the best path. Paths go in through encode()
/// (absolute) and come out through decode() (the frame's coordinates), so that a path written
/// back into the population is exactly one the optimizer can represent (represent()).

#include <atomic>
#include <cstddef>
#include <memory>
#include <vector>

#include <ompl/geometric/PathGeometric.h>

#include "ompl_mcoa/optim/Algorithm.h"
#include "ompl_mcoa/optim/Restarts.h"
#include "ompl_mcoa/planners/WaypointProblem.h"

namespace ompl_mcoa
{
    /// The coordinates of the decision vector the optimizer sees.
    enum class Frame
    {
        Absolute,  ///< the encoder's coordinates as they are
        Line       ///< offsets from the straight line's evenly spaced points (default)
    };

    class WaypointSearch
    {
    public:
        WaypointSearch(optim::Algorithm &algorithm, const optim::Restarts::Settings &restarts, Frame frame);

        /// The problem of the search from now on (a first one, or one with more waypoints): the
        /// frame is reset to its line (or the origin); the evaluations of the one it replaces are
        /// kept in evaluations().
        void setProblem(std::unique_ptr<WaypointProblem> problem);
        WaypointProblem &problem()
        {
            return *problem_;
        }
        const WaypointProblem &problem() const
        {
            return *problem_;
        }
        bool hasProblem() const
        {
            return problem_ != nullptr;
        }
        optim::Restarts &restarts()
        {
            return restarts_;
        }
        const optim::Restarts &restarts() const
        {
            return restarts_;
        }
        optim::Algorithm &algorithm()
        {
            return restarts_.inner();
        }
        const optim::Algorithm &algorithm() const
        {
            return restarts_.inner();
        }
        Frame frameKind() const
        {
            return frame_;
        }
        /// The frame the optimizer searches.
        const optim::SubBox &frame() const
        {
            return *restarts_.frame();
        }

        /// The path of a decision vector in the frame's coordinates.
        ompl::geometric::PathGeometric decode(const double *y) const;
        /// A path as absolute coordinates (WaypointProblem::encode).
        std::vector<double> encode(const ompl::geometric::PathGeometric &path) const
        {
            return problem_->encode(path);
        }
        /// A path as the frame's coordinates.
        std::vector<double> encodeInFrame(const ompl::geometric::PathGeometric &path) const
        {
            return frame().fromBase(encode(path));
        }
        /// The path the search's waypoints make of \p path, through the frame (its longest
        /// segments split when it has fewer states: the same geometry).
        ompl::geometric::PathGeometric represent(const ompl::geometric::PathGeometric &path) const;
        /// The straight line in the frame's coordinates.
        std::vector<double> straightLine() const
        {
            return frame().fromBase(problem_->straightLine());
        }

        /// Evaluations of the search so far: the optimizer's fitness evaluations on every problem
        /// of the search, and every path the pipeline checked and costed itself (takePath()).
        std::size_t evaluations() const
        {
            return optimizerEvaluations() + paths_.load(std::memory_order_relaxed);
        }
        /// The optimizer's fitness evaluations alone.
        std::size_t optimizerEvaluations() const
        {
            return earlier_ + (problem_ ? problem_->fitnessCalls() : 0);
        }
        /// Counts a path the pipeline is about to check and cost (a refinement's candidate): an
        /// evaluation under the evaluation budget like the optimizer's. False, counting nothing,
        /// when the budget is spent: the caller does not evaluate it.
        bool takePath() const
        {
            if (budget_ > 0 && evaluations() >= budget_)
                return false;
            paths_.fetch_add(1, std::memory_order_relaxed);
            return true;
        }
        /// The evaluation budget of the whole search (max_evaluations; 0: none).
        void setBudget(std::size_t evaluations)
        {
            budget_ = evaluations;
        }
        std::size_t budget() const
        {
            return budget_;
        }
        std::size_t pathEvaluations() const
        {
            return paths_.load(std::memory_order_relaxed);
        }
        std::size_t waypoints() const
        {
            return problem_->waypoints();
        }

    private:
        optim::Restarts restarts_;
        Frame frame_;
        std::unique_ptr<WaypointProblem> problem_;
        std::size_t earlier_{0};
        mutable std::atomic<std::size_t> paths_{0};
        std::size_t budget_{0};
    };
}  // namespace ompl_mcoa
