#pragma once
/// \file SerialPRMstar.h
/// \brief OMPL's PRM and PRM* grown in the calling thread only, so that a run under a
/// termination condition that counts (not a clock) is the same run every time for the same seed:
/// SerialPRM (PRM's connection rule, k = 10 nearest: a feasibility roadmap) and its preset
/// SerialPRMstar (PRM*'s rule, k growing with the roadmap: an asymptotically optimal one).
///
/// Why: OMPL's PRM::solve() looks for solutions in a second thread and shares its time between
/// growing and expanding the roadmap by the clock, so two runs with the same seed differ. The
/// metaheuristic planners need a roadmap whose result depends on the seed only (their warm start
/// and co-planner run in count-bounded rounds, docs/planner.md): a roadmap's shortest path picks
/// the route through the obstacles from all the samples at once, where a tree commits to the
/// first route it grows (measured on random block maps, benchmark/RESULTS.md).
///
/// Everything else is OMPL's PRM with its connection rule: sampling, connection, connected
/// components, A* on the roadmap, planner data.
/// Departures from PRMstar's solve(), all for determinism:
/// - one thread: the roadmap grows by sampling (PRM::growRoadmap) and the best start-goal path
///   is searched after every growth by a quarter of the roadmap (at least kSearchEvery
///   milestones) and once before solve() returns;
/// - PRM's expansion step (random bounces from poorly connected milestones, timed) is not run;
/// - parameter `first_solution` (default false): return as soon as a path exists.
/// Like PRM, a second solve() without clear() grows the same roadmap further. routes() gives
/// several distinct start-goal paths through the roadmap (the route classes a waypoint search
/// chooses among).

#include <cstddef>
#include <vector>

#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/prm/PRM.h>

namespace ompl_mcoa
{
    class SerialPRM : public ompl::geometric::PRM
    {
    public:
        /// Milestones added, at least, between two searches of the roadmap.
        static constexpr std::size_t kSearchEvery = 16;

        /// \p star: PRM*'s connection rule (SerialPRMstar); else PRM's, k nearest (parameter
        /// max_nearest_neighbors, default 10). The name is "SerialPRM" or "SerialPRMstar".
        explicit SerialPRM(const ompl::base::SpaceInformationPtr &si, bool star = false);

        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;

        bool getFirstSolution() const
        {
            return firstSolution_;
        }
        /// Return at the first start-goal path instead of growing the roadmap until ptc.
        void setFirstSolution(bool on)
        {
            firstSolution_ = on;
        }

        /// Milestones in the roadmap (starts and goals included).
        std::size_t milestoneCount() const
        {
            return boost::num_vertices(g_);
        }

        /// Up to \p count start-goal paths through the roadmap, each the shortest (in the sum of
        /// the edges' motion-cost values) once the edges at the interior milestones of the paths
        /// before it cost 1 + \p penalty times as much (the penalty method of alternative routes):
        /// distinct milestone sequences, cheapest first, each searched at most 2 x count times.
        /// Empty before a path exists. The costs are summed as values whatever the objective, so
        /// the order is a heuristic one for objectives that are not additive; the caller judges
        /// the paths by its own cost.
        std::vector<ompl::geometric::PathGeometric> routes(std::size_t count, double penalty = 1.0) const;

        /// The shortest start-goal path through the roadmap when a path may go straight from any
        /// milestone of the search to a later one it sees (Lazy Theta*, Nash, Koenig and Tovey,
        /// AAAI 2010, over the roadmap's milestones, distances as costs, each line of sight
        /// checked with the motion validator): nearly taut, so the route class it takes is
        /// chosen by nearly taut lengths, where the roadmap's own edges zigzag. Empty before a
        /// path exists.
        ompl::geometric::PathGeometric anyAngleRoute() const;

    private:
        bool firstSolution_{false};
    };

    /// OMPL's PRM* grown in the calling thread: SerialPRM with PRM*'s connection rule.
    class SerialPRMstar : public SerialPRM
    {
    public:
        explicit SerialPRMstar(const ompl::base::SpaceInformationPtr &si) : SerialPRM(si, true)
        {
        }
    };
}  // namespace ompl_mcoa
