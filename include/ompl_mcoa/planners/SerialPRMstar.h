#pragma once
/// \file SerialPRMstar.h
/// \brief OMPL's PRM* grown in the calling thread only, so that a run under a termination
/// condition that counts (not a clock) is the same run every time for the same seed.
///
/// Why: OMPL's PRM::solve() looks for solutions in a second thread and shares its time between
/// growing and expanding the roadmap by the clock, so two runs with the same seed differ. The
/// metaheuristic planners need a roadmap whose result depends on the seed only (their warm start
/// and co-planner run in count-bounded rounds, docs/planner.md): a roadmap's shortest path picks
/// the route through the obstacles from all the samples at once, where a tree commits to the
/// first route it grows (measured on random block maps, benchmark/RESULTS.md).
///
/// Everything else is OMPL's PRM with the PRM* connection rule (k-nearest, k growing with the
/// roadmap): sampling, connection, connected components, A* on the roadmap, planner data.
/// Departures from PRMstar's solve(), all for determinism:
/// - one thread: the roadmap grows by sampling (PRM::growRoadmap) and the best start-goal path
///   is searched after every growth by a quarter of the roadmap (at least kSearchEvery
///   milestones) and once before solve() returns;
/// - PRM's expansion step (random bounces from poorly connected milestones, timed) is not run;
/// - parameter `first_solution` (default false): return as soon as a path exists.
/// Like PRM*, a second solve() without clear() grows the same roadmap further.

#include <cstddef>

#include <ompl/geometric/planners/prm/PRM.h>

namespace ompl_mcoa
{
    class SerialPRMstar : public ompl::geometric::PRM
    {
    public:
        /// Milestones added, at least, between two searches of the roadmap.
        static constexpr std::size_t kSearchEvery = 16;

        explicit SerialPRMstar(const ompl::base::SpaceInformationPtr &si);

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

    private:
        bool firstSolution_{false};
    };
}  // namespace ompl_mcoa
