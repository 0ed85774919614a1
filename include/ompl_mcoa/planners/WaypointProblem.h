#pragma once
/// \file WaypointProblem.h
/// \brief A path between two fixed states through `waypoints` free states, posed as a
/// box-bounded minimisation problem for any optimizer of the core.
///
/// Decision vector: the StateEncoder coordinates of waypoints w1..wk, concatenated, in the
/// encoder's own (absolute) coordinates; the path is start -> w1 -> ... -> wk -> goal. A search
/// usually sees it through a frame whose zero is the straight line (WaypointSearch.h,
/// optim::SubBox): that is a translation, made where the optimizer's box is made. fitness() is
/// pure and thread-safe (each evaluation in progress has its own states and segment cache; the
/// objective, the validity checker and the motion validator must be const-safe, which OMPL's own
/// are, except for DiscreteMotionValidator's check counters).
///
/// Fitness (a single double, smaller is better, compared with `<` by the core):
/// - feasible path (MotionValidator accepts every segment): the objective's cost c, mapped by a
///   strictly monotone scalarisation s(c) = +c.value() when the objective prefers smaller
///   values, -c.value() when it prefers larger ones (MaximizeMinClearanceObjective). The
///   direction is read from the objective itself (isCostBetterThan on probe costs, then
///   identityCost vs infiniteCost). s is clamped to [-L, L], L = feasibleLimit() = 1e12.
/// - infeasible path: 2L + L * m, with m in [0, 1] the invalid-length fraction (see
///   invalidFraction()). So every feasible candidate ranks above every infeasible one, and
///   infeasible candidates are ordered by how much of their path is invalid.
/// The cost of a path is the objective's own: initialCost(start), combineCosts over
/// motionCost(si, si+1), terminalCost(goal) (as PathGeometric::cost does), or
/// PathCostObjective::pathCost() on the whole path when the objective implements it.
///
/// Segments are remembered (SegmentCache.h): fitness() and evaluate() look each segment up by
/// its end points' decision values before they check it, and record what they learn (validity,
/// length, a rejected segment's invalid length, the motion cost of an additive objective; a
/// PathCostObjective's whole-path cost is computed at every call). The values are those of an
/// evaluation without the cache, bit for bit, whatever the threads (each evaluation in progress
/// has a cache of its own, no lock per segment): the world (validity checker, motion validator,
/// objective) must therefore be a fixed function of the states while the problem lives, as
/// thread-safe evaluation already requires.

#include <atomic>
#include <cstddef>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include "ompl_mcoa/optim/Problem.h"
#include "ompl_mcoa/planners/PathCostObjective.h"
#include "ompl_mcoa/planners/SegmentCache.h"
#include "ompl_mcoa/planners/SegmentSampler.h"
#include "ompl_mcoa/planners/StateEncoder.h"

namespace ompl_mcoa
{
    class WaypointProblem : public optim::Problem
    {
    public:
        /// Everything known about one candidate.
        struct Evaluation
        {
            bool valid{false};            ///< every segment passes the MotionValidator
            ompl::base::Cost cost;        ///< objective cost (computed for valid paths only)
            double invalidFraction{1.0};  ///< m in [0, 1]; 0 for a valid path
            double fitness{0.0};          ///< what fitness() returns
        };

        /// `start` and `goal` are copied. Throws std::invalid_argument when the space is not
        /// supported (see StateEncoder) or waypoints == 0. The space information must be set up.
        WaypointProblem(ompl::base::SpaceInformationPtr si, ompl::base::OptimizationObjectivePtr objective,
                        const ompl::base::State *start, const ompl::base::State *goal, std::size_t waypoints);
        /// Same, reusing an existing encoder (the planner builds it once in setup()).
        WaypointProblem(ompl::base::SpaceInformationPtr si, ompl::base::OptimizationObjectivePtr objective,
                        std::shared_ptr<const StateEncoder> encoder, const ompl::base::State *start,
                        const ompl::base::State *goal, std::size_t waypoints);
        ~WaypointProblem() override;
        WaypointProblem(const WaypointProblem &) = delete;
        WaypointProblem &operator=(const WaypointProblem &) = delete;

        std::size_t dimension() const override
        {
            return lower_.size();
        }
        const std::vector<double> &lowerBounds() const override
        {
            return lower_;
        }
        const std::vector<double> &upperBounds() const override
        {
            return upper_;
        }
        double fitness(const double *x) const override;
        std::string name() const override
        {
            return "waypoints(" + std::to_string(waypoints_) + ")";
        }

        /// Full evaluation of a candidate (does not count as an evaluation).
        Evaluation evaluate(const double *x) const;

        /// The candidate's path start -> waypoints -> goal.
        ompl::geometric::PathGeometric decode(const double *x) const;

        /// Encodes a path from start to goal as a decision vector: the path is resampled to
        /// `waypoints` interior states. When it has at most waypoints + 2 states, its longest
        /// segments are split (the geometry, hence validity, is unchanged); otherwise states are
        /// placed at equal arc-length fractions (corners may be cut). Clamped to the box.
        std::vector<double> encode(const ompl::geometric::PathGeometric &path) const;

        /// The straight line start -> goal with the waypoints evenly spaced on it (the zero of
        /// the line frame).
        std::vector<double> straightLine() const;

        /// The objective's cost of a path (PathCostObjective when implemented).
        ompl::base::Cost pathCost(const std::vector<const ompl::base::State *> &states) const;
        ompl::base::Cost pathCost(const ompl::geometric::PathGeometric &path) const;

        /// The scalarisation s(c) (before clamping): monotone in the objective's order.
        double scalarise(ompl::base::Cost c) const
        {
            return ascending_ ? c.value() : -c.value();
        }

        /// Invalid-length fraction of a path: segments the MotionValidator rejects are sampled
        /// at the space's longest-valid-segment length; each sample stands for 1/n of its
        /// segment's length (at least one sample counts per rejected segment); m = invalid
        /// length / total length (the fraction of rejected segments if the path has length 0).
        double invalidFraction(const std::vector<const ompl::base::State *> &states,
                               std::vector<bool> *segmentValid = nullptr) const;

        static constexpr double feasibleLimit()
        {
            return 1e12;
        }
        /// True when a fitness value belongs to a feasible candidate.
        static bool isFeasibleFitness(double f)
        {
            return f <= feasibleLimit();
        }

        std::size_t waypoints() const
        {
            return waypoints_;
        }
        const StateEncoder &encoder() const
        {
            return *encoder_;
        }
        const ompl::base::State *start() const
        {
            return start_;
        }
        const ompl::base::State *goal() const
        {
            return goal_;
        }
        const ompl::base::OptimizationObjectivePtr &objective() const
        {
            return opt_;
        }
        const ompl::base::SpaceInformationPtr &spaceInformation() const
        {
            return si_;
        }
        /// Whether the objective prefers smaller values (path length) or larger (clearance).
        bool ascending() const
        {
            return ascending_;
        }
        /// A predicate fitness() polls before each path segment it checks (not one the segment
        /// cache knows) and after every kSamplesPerPoll samples of a rejected segment (a poll costs
        /// a clock read, 25 ns on a VM, about what a sample costs); when it returns true, fitness() throws
        /// optim::EvaluationInterrupted, so a deadline falls inside one evaluation rather than
        /// after it (one evaluation of a 1000-waypoint path through clutter takes 100 ms and
        /// more). It is called from the evaluation threads: it must be thread-safe. Empty (the
        /// default): never interrupted. evaluate() is never interrupted.
        void setInterrupt(std::function<bool()> interrupt)
        {
            interrupt_ = std::move(interrupt);
        }

        /// Completed calls of fitness() so far (atomic; readable from any thread).
        std::size_t fitnessCalls() const
        {
            return calls_.load(std::memory_order_relaxed);
        }

        /// Whether fitness() and evaluate() use the segment cache (default: on). The values are
        /// the same either way; off, every segment is checked and costed anew. Set it before
        /// evaluating, not while evaluations run.
        void setSegmentCache(bool on)
        {
            cacheOn_ = on;
        }
        bool segmentCacheEnabled() const
        {
            return cacheOn_;
        }
        /// Whether a rejected segment's samples are counted by the state validity checker's
        /// SegmentSampler when it implements one (default: on), else by one isValid() each. The
        /// values are the same either way. Set it before evaluating, not while evaluations run.
        void setSegmentSampler(bool on)
        {
            samplerOn_ = on;
        }
        bool usesSegmentSampler() const
        {
            return samplerOn_ && sampler_ != nullptr;
        }
        /// The segment caches' look-ups so far, over every thread (none before the first
        /// evaluation with a cache).
        SegmentCache::Stats segmentCacheStats() const;

    private:
        struct Workspace;
        struct WorkspaceDeleter  // defined where Workspace is (WaypointProblemCache.cpp)
        {
            void operator()(Workspace *w) const;
        };
        class LazyPath;
        /// \p interrupt (may be empty) as in setInterrupt().
        Evaluation evaluateStates(const std::vector<const ompl::base::State *> &states,
                                  const std::function<bool()> &interrupt) const;
        /// The evaluation of a path of invalid-length fraction m and (when m == 0) cost c.
        Evaluation score(double m, ompl::base::Cost c) const;
        /// Throws optim::EvaluationInterrupted when the (possibly empty) interrupt says so.
        static void poll(const std::function<bool()> &interrupt);
        /// The invalid-length fraction m of a path from its sums (invalidFraction()).
        static double fractionOf(double total, double invalid, std::size_t rejected, std::size_t segments);
        double invalidFraction(const std::vector<const ompl::base::State *> &states, std::vector<bool> *segmentValid,
                               const std::function<bool()> &interrupt) const;
        Evaluation evaluate(const double *x, const std::function<bool()> &interrupt) const;
        /// evaluate() through the segment cache.
        Evaluation evaluateCached(const double *x, const std::function<bool()> &interrupt) const;
        /// The facts of one segment, computed (invalidFraction()'s measure of it).
        SegmentCache::Facts measureSegment(const ompl::base::State *a, const ompl::base::State *b,
                                           ompl::base::State *&probe, const std::function<bool()> &interrupt) const;
        /// The additive objective's cost of the path, each segment's motion cost from the
        /// workspace's facts when known there (and recorded in its cache when computed).
        ompl::base::Cost additiveCost(Workspace &ws, LazyPath &path) const;
        class Borrowed;
        /// A free workspace (a segment cache and scratch), marked busy; made when none is free.
        Workspace &takeWorkspace() const;
        void fill(const double *x, std::vector<ompl::base::State *> &wps) const;
        std::vector<double> encodeAbsolute(const ompl::geometric::PathGeometric &path) const;
        /// encodeAbsolute() of a path of at most waypoints + 2 states: its longest segments split.
        std::vector<double> encodeBySplitting(ompl::geometric::PathGeometric &path) const;
        /// encodeAbsolute() of a longer path: states at equal arc-length fractions.
        std::vector<double> encodeByArcLength(ompl::geometric::PathGeometric &path) const;

        ompl::base::SpaceInformationPtr si_;
        ompl::base::OptimizationObjectivePtr opt_;
        const PathCostObjective *pathObjective_{nullptr};
        /// The state validity checker as a SegmentSampler (null when it is none).
        std::shared_ptr<const SegmentSampler> sampler_;
        bool samplerOn_{true};
        std::shared_ptr<const StateEncoder> encoder_;
        ompl::base::State *start_{nullptr};
        ompl::base::State *goal_{nullptr};
        std::size_t waypoints_;
        std::vector<double> lower_, upper_;  ///< the space's box, one entry per decision value
        bool ascending_{true};
        mutable std::atomic<std::size_t> calls_{0};
        std::function<bool()> interrupt_;
        bool cacheOn_{true};
        mutable std::mutex workspacesMutex_;
        /// One per concurrent evaluation.
        mutable std::vector<std::unique_ptr<Workspace, WorkspaceDeleter>> workspaces_;
    };
}  // namespace ompl_mcoa
