#pragma once
/// \file Restarts.h
/// \brief A meta-algorithm: any Algorithm of the core run in short runs, each searching a box
/// around its seeds, restarted when its best stops improving (pagmo2's `mbh` wraps an algorithm
/// the same way; here the inner algorithm is restarted in a new box rather than its champion
/// perturbed).
///
/// A run starts the inner algorithm on a SubBox of the base problem: the frame's zero at the
/// run's anchor (the best point so far), the box the bounding box of the anchor, the run's seeds
/// and the rows carried from the last run, widened by `margin` of the base's range per value;
/// with `window`, only `window` consecutive blocks of values (a path's waypoints) are free and
/// the others are pinned to the anchor, and the window moves on by its width at every restart,
/// so a short run searches a few dimensions at a time. A restart is due after `stagnation`
/// iterations of a run without an improvement (only improvements to values up to `counts`
/// count: the planner's feasible paths; an improvement by a run's first population counts at the
/// previous run's last iteration, so such a run lasts at least as long as the previous one plus
/// `stagnation`). Each run draws from its own stream: the first from the
/// inner algorithm's seed, restart n from seedFor(n).
///
/// Two ways to use it. Alone, run() restarts from the best point and the carried rows until the
/// budget is spent (tested without OMPL). Inside a planner, the owner drives it: beginSchedule(),
/// startRun() with its own seeds (a refined best path, new routes), resume() until a restart is
/// due or its own stop, and startRun() again when it decides to restart.
///
/// \code
/// optim::Restarts restarts(*optim::createAlgorithm("MCOA"), {3, 0.05, 0, 1});
/// optim::Result r = restarts.run(problem, budget);
/// \endcode

#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <vector>

#include "ompl_mcoa/optim/Algorithm.h"
#include "ompl_mcoa/optim/SubBox.h"

namespace ompl_mcoa::optim
{
    class Restarts
    {
    public:
        struct Settings
        {
            /// Iterations of a run without a counted improvement after which a restart is due
            /// (0: never).
            std::size_t stagnation{3};
            /// The box: the seeds' bounding box widened by this fraction of the base's range in
            /// each value, in [0, 1]; 0: a run keeps the frame and box it has (the base's whole
            /// box unless setProblem() moved the frame).
            double margin{0.05};
            /// With margin > 0: the blocks left free in a run (0: all).
            std::size_t window{0};
            /// Values per block (a waypoint's state dimension), at least 1.
            std::size_t block{1};
            /// Only improvements to a value of at most this count for the stagnation test.
            double counts{std::numeric_limits<double>::infinity()};
            /// The share of the population carried into a restart that asks for it, best first,
            /// in (0, 1]; at least one row.
            double carry{0.2};
        };

        /// What a run starts from; every point in base coordinates.
        struct Seeds
        {
            /// The frame's zero and the centre of the box; empty: the run keeps the frame and box
            /// it has (and the margin is not applied).
            std::vector<double> anchor;
            /// Points the box must hold besides the anchor (they need not be initial points).
            std::vector<std::vector<double>> boxed;
            /// The run's initial points, in this order (clamped into the box by the algorithm).
            std::vector<std::vector<double>> points;
            /// Carry the best rows of the current run's population (after the points), when the
            /// dimension is the same.
            bool carry{false};
        };

        /// The default Settings.
        explicit Restarts(Algorithm &inner);
        /// Throws std::invalid_argument naming a setting out of its range.
        Restarts(Algorithm &inner, Settings settings);

        const Settings &settings() const
        {
            return settings_;
        }
        /// Throws std::invalid_argument naming a setting out of its range (and changes nothing).
        void setSettings(const Settings &settings);

        /// The base problem and the frame of the next run (origin in base coordinates; empty: the
        /// base's own). Forgets the current run's population (a new dimension cannot carry it).
        void setProblem(const Problem &base, const std::vector<double> &origin = {});
        /// The view the inner algorithm searches (null before setProblem()).
        const SubBox *frame() const
        {
            return frame_.get();
        }
        Algorithm &inner()
        {
            return inner_;
        }
        const Algorithm &inner() const
        {
            return inner_;
        }

        /// The inner algorithm's improvement and iteration callbacks (it keeps its own for the
        /// stagnation test; these are called after it). Points are in the frame's coordinates.
        void setImprovementCallback(Evaluator::ImprovementCallback cb)
        {
            improved_ = std::move(cb);
        }
        void setIterationCallback(Algorithm::IterationCallback cb)
        {
            iterated_ = std::move(cb);
        }
        /// Whether a stagnant run may be restarted now (default: always); asked at each iteration.
        void setRestartAllowed(std::function<bool()> allowed)
        {
            allowed_ = std::move(allowed);
        }

        /// Starts a run from \p seeds: recentres the box (see Seeds), sets the initial points and
        /// starts the inner algorithm (its seed: its own for the first run, seedFor(n) for the
        /// n-th restart). Throws what Algorithm::start throws.
        void startRun(const Seeds &seeds);

        /// A schedule of \p iterations (the inner algorithm's T), cut into runs by restarts: each
        /// run gets the schedule's iterations left when it begins as its T. With \p keepRun the
        /// current run keeps the T it has (the schedule is refilled, the run goes on as it was).
        void beginSchedule(std::size_t iterations, bool keepRun = false);
        std::size_t iterationsLeft() const
        {
            return iterationsLeft_;
        }

        /// Resumes the current run with at most \p evaluations (Budget::unlimited: no limit)
        /// until its T is done, \p stop is true (asked before every evaluation, after the
        /// restart test), or a restart is due. Returns the run's result.
        Result resume(std::size_t evaluations, const std::function<bool()> &stop);
        /// Whether the last resume() ended because a restart is due.
        bool restartDue() const
        {
            return due_;
        }

        /// Alone: runs from \p points (base coordinates) and restarts from the best point and
        /// the carried rows until the budget is spent (its iterations are one schedule; its
        /// evaluations, never exceeded, and its stop predicate hold across the runs). Returns the
        /// best point ever evaluated (base coordinates) and the counts over all runs.
        Result run(const Problem &problem, const Budget &budget, std::vector<std::vector<double>> points = {});

        /// The inner algorithm's seed for the n-th restart: a splitmix64 stream of the first
        /// run's seed and n.
        std::uint64_t seedFor(unsigned n) const;
        /// Restarts so far (runs started after the first).
        unsigned restarts() const
        {
            return restarts_;
        }
        /// Runs started so far.
        unsigned runs() const
        {
            return runs_;
        }

    private:
        /// The box of a run around \p seeds (and the carried rows, base coordinates), or false
        /// when the frame stays.
        void recentre(const Seeds &seeds, std::vector<std::vector<double>> &carried);
        /// The best rows of the current population (the run's frame), best first.
        std::vector<std::vector<double>> carriedRows() const;
        void onIteration(const HistoryEntry &h);
        void onImprovement(const double *x, double value);

        Algorithm &inner_;
        Settings settings_;
        const Problem *base_{nullptr};
        std::unique_ptr<SubBox> frame_;
        Evaluator::ImprovementCallback improved_;
        Algorithm::IterationCallback iterated_;
        std::function<bool()> allowed_;
        std::uint64_t firstSeed_{0};
        unsigned runs_{0};
        unsigned restarts_{0};
        std::size_t iterationsLeft_{0};
        std::size_t runSchedule_{0};  ///< T of the current run (0: not begun)
        std::size_t runIteration_{0};
        std::size_t lastImprovement_{0};
        bool due_{false};
    };
}  // namespace ompl_mcoa::optim
