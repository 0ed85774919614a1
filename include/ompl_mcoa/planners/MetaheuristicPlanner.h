#pragma once
/// \file MetaheuristicPlanner.h
/// \brief An OMPL planner that optimises a fixed number of waypoints with any optimizer of the
/// core (MCOA, COA, GWO, PSO, ...): the optimizer's own search, with around it only what a
/// waypoint optimiser uses (a first feasible path, refinement, restarts). See docs/planner.md.
///
/// \code
/// ss.setPlanner(std::make_shared<ompl_mcoa::MetaheuristicPlanner>(ss.getSpaceInformation(), "GWO"));
/// ss.solve(1.0);
/// \endcode
///
/// solve() is a chain of stages (planners/pipeline/):
/// 1. endpoints (Endpoints.h): the (start, goal) pair whose straight line ranks best;
/// 2. first path (FirstPath.h): the straight line, and when it is blocked OMPL feasibility
///    planners raced to a first path (PlannerRunner.h); every path found is refined and reported;
/// 3. search (Search.h): the optimizer in runs restarted on stagnation (optim::Restarts), each in
///    a box around the best path; the rescue (Rescue.h) while no valid path exists;
/// 4. polish (Refinement.h): the best path refined before it is reported;
/// 5. report: the exact solution, or the longest valid prefix of the best candidate.
/// PortfolioPlanner.h adds OMPL's optimising planners beside the optimizer (a stage of its own).
///
/// A second solve() without clear() continues the same search; the reported cost never gets
/// worse. A path that satisfies the objective ends the run wherever it is found.

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include <ompl/base/Planner.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/geometric/PathGeometric.h>

#include "ompl_mcoa/optim/Algorithm.h"
#include "ompl_mcoa/planners/BestPath.h"
#include "ompl_mcoa/planners/StateEncoder.h"
#include "ompl_mcoa/planners/WaypointProblem.h"
#include "ompl_mcoa/planners/pipeline/CoPlannerStage.h"
#include "ompl_mcoa/planners/pipeline/FirstPath.h"
#include "ompl_mcoa/planners/pipeline/Refinement.h"
#include "ompl_mcoa/planners/pipeline/Rescue.h"
#include "ompl_mcoa/planners/pipeline/Routes.h"
#include "ompl_mcoa/planners/pipeline/Search.h"

namespace ompl_mcoa
{
    /// The largest search a MetaheuristicPlanner accepts: population x waypoints x state
    /// dimension reals of 8 bytes (the population's decision vectors) must not exceed this
    /// (1 MiB, 131,072 reals; e.g. population 1000 x 65 waypoints in 2-D, 50 x 436 in SE3). A
    /// larger search is refused before anything is allocated (ABORT, OMPL_ERROR with the figure).
    /// Why this size and not more: what runs after a deadline without asking the termination
    /// condition (drawing the initial population, encoding the seeds) grows with the size; at
    /// this limit it costs about 1 ms each (bench_planner_deadline, docs/planner.md, "Deadlines
    /// and sizes").
    constexpr std::size_t kMaxSearchMemoryBytes = std::size_t(1) << 20;

    class MetaheuristicPlanner : public ompl::base::Planner
    {
    public:
        using Source = BestPath::Source;
        static constexpr std::size_t kSources = BestPath::kSources;
        static const char *sourceName(Source s)
        {
            return BestPath::sourceName(s);
        }
        using PathRefiner = Refinement::PathRefiner;

        /// `optimizerName` is any name of optim::listAlgorithms() (case-insensitive); the
        /// planner's name is its canonical spelling. Throws std::invalid_argument listing the
        /// valid names for an unknown one.
        explicit MetaheuristicPlanner(const ompl::base::SpaceInformationPtr &si,
                                      const std::string &optimizerName = "MCOA");
        ~MetaheuristicPlanner() override;

        void setup() override;
        void clear() override;
        void setProblemDefinition(const ompl::base::ProblemDefinitionPtr &pdef) override;
        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
        void getPlannerData(ompl::base::PlannerData &data) const override;

        /// The search's size and budget. Every parameter is also in params() (validated there;
        /// the setters here throw std::invalid_argument for a value out of range).
        unsigned int getPopulationSize() const
        {
            return populationSize_;
        }
        void setPopulationSize(unsigned int n);
        unsigned int getIterations() const
        {
            return search_.settings().iterations;
        }
        void setIterations(unsigned int t);
        /// Evaluations the whole search may use, across resumed solve() calls (0 = no limit):
        /// the equal-evaluation budget of a fair comparison. Never exceeded.
        unsigned long getMaxEvaluations() const
        {
            return search_.settings().maxEvaluations;
        }
        void setMaxEvaluations(unsigned long n)
        {
            search_.settings().maxEvaluations = n;
        }
        unsigned int getWaypoints() const
        {
            return waypoints_;
        }
        void setWaypoints(unsigned int k);
        /// 0: draw the optimizer's seed from ompl::RNG (reproducible under ompl::RNG::setSeed).
        unsigned long getSeed() const
        {
            return seed_;
        }
        void setSeed(unsigned long s)
        {
            seed_ = s;
        }
        unsigned int getThreads() const
        {
            return threads_;
        }
        void setThreads(unsigned int n)
        {
            threads_ = n == 0 ? 1 : n;
        }
        /// off | line | auto | planner (case-insensitive): which seeds the first path stage gives.
        std::string getWarmStart() const
        {
            return toString(firstPath_.settings().mode);
        }
        void setWarmStart(const std::string &mode);
        WarmStartMode getWarmStartMode() const
        {
            return firstPath_.settings().mode;
        }
        void setWarmStartMode(WarmStartMode mode)
        {
            firstPath_.settings().mode = mode;
        }
        /// Sets a parameter by name as params().setParam() does, but throws std::invalid_argument
        /// with the reason when the value is refused.
        void set(const std::string &param, const std::string &value);

        /// A path from the start to the goal to seed the initial population with; used by the
        /// next fresh search.
        void setWarmStartPath(const ompl::geometric::PathGeometric &path);
        void clearWarmStartPath()
        {
            userPath_.reset();
        }

        /// A refinement applied to every found path and to the best path before it is reported
        /// (after the generic polish): it may change the path in place and returns whether it
        /// did. The result is used only when it is valid and better under the objective, so a
        /// refiner can never make a reported solution worse or invalid. A world that knows its
        /// geometry can offer one (the grid worlds: refinement through wall corners). It is given
        /// the planner's termination condition and should stop soon once it is true.
        void setPathRefiner(PathRefiner refiner)
        {
            refinement_.setRefiner(std::move(refiner));
        }
        /// A refiner that cannot be interrupted: it is started only while the termination
        /// condition is false, and runs to its end (which can overshoot a deadline).
        void setPathRefiner(std::function<bool(ompl::geometric::PathGeometric &)> refiner);

        /// The stages' settings (read; set them through params() or set()).
        const FirstPathStage::Settings &firstPathSettings() const
        {
            return firstPath_.settings();
        }
        const PlannerRunner::Settings &plannerRunSettings() const
        {
            return runner_.settings();
        }
        const SearchStage::Settings &searchSettings() const
        {
            return search_.settings();
        }
        const Refinement::Settings &refinementSettings() const
        {
            return refinement_.settings();
        }
        const RouteStage::Settings &routeSettings() const
        {
            return routes_.settings();
        }
        /// Why the last solve() ended ("" before one): the termination condition, the objective
        /// satisfied, the evaluation budget, the schedules, no valid path, a failure.
        std::string stopReason() const
        {
            return ctx_ ? ctx_->stopReason : std::string();
        }
        /// Route classes the current search holds (0 without routes: the portfolio).
        std::size_t routeCount() const
        {
            return ctx_ ? ctx_->routes.size() : 0;
        }
        /// Wall time the pipeline's OMPL feasibility planners spent in the current search (the
        /// first path, the rescue, the restarts' new routes, the route stage's roadmap), seconds.
        double firstPathSeconds() const
        {
            return ctx_ ? ctx_->plannerSeconds + ctx_->routeSeconds : 0.0;
        }
        /// Validity and motion checks the OMPL planners inside made (through the counted copy of
        /// the world: the first-path race and the portfolio's co-planners).
        std::uint64_t innerPlannerChecks() const
        {
            if (!ctx_ || !ctx_->hasCounted())
                return 0;
            const SearchContext &c = *ctx_;
            return c.counted()->counter->load();
        }
        /// Paths the pipeline checked and costed itself (refinement candidates, routes): part of
        /// evaluationCount() and of the evaluation budget.
        std::size_t pathEvaluations() const
        {
            return ctx_ && ctx_->search ? ctx_->search->pathEvaluations() : 0;
        }

        /// The optimizer (its parameters, result and population).
        optim::Algorithm &optimizer()
        {
            return *algorithm_;
        }
        const optim::Algorithm &optimizer() const
        {
            return *algorithm_;
        }
        /// The problem of the current search (null before the first solve() and after clear()).
        const WaypointProblem *waypointProblem() const
        {
            return ctx_ && ctx_->search && ctx_->search->hasProblem() ? &ctx_->search->problem() : nullptr;
        }
        /// The optimizer seed the current search uses (after the first solve()).
        std::uint64_t usedSeed() const
        {
            return usedSeed_;
        }

        /// Progress, safe to read from any thread while solve() runs. evaluationCount() is
        /// refreshed just before every check of the termination condition, so a condition on it
        /// is exact (with threads > 1: to within one chunk of `threads` evaluations).
        double bestCostValue() const
        {
            return best_.costValue();
        }
        std::size_t evaluationCount() const
        {
            return evaluations_.load();
        }
        std::size_t iterationCount() const
        {
            return iterationCount_.load();
        }

        /// Who made the best path better, and by how much (the scalarised cost; the first path is
        /// not an improvement); who found the first path.
        double improvementBy(Source s) const
        {
            return best_.gain(s);
        }
        Source firstSource() const
        {
            return best_.first();
        }
        /// The co-planners' rounds, time and names in the current search (0, 0, "" without them).
        unsigned int coPlannerRounds() const
        {
            return co_ ? co_->rounds() : 0;
        }
        double coPlannerSeconds() const
        {
            return co_ ? co_->seconds() : 0.0;
        }
        std::string coPlannerUsed() const
        {
            return co_ ? co_->used() : "";
        }

        /// Why setup() refused the state space ("" when it is supported).
        const std::string &unsupportedReason() const
        {
            return unsupported_;
        }

    protected:
        /// For presets: installs the co-planner stage (PortfolioPlanner) and declares its
        /// parameters; the search then holds no routes (the co-planners find them), the race's
        /// roadmap is SerialPRMstar, which the roadmap co-planner goes on growing, and the
        /// refinement neither cuts corners nor smooths (the portfolio's defaults).
        CoPlannerStage &installCoPlanners();

    private:
        ompl::base::PlannerStatus startSearch(const ompl::base::PlannerTerminationCondition &ptc,
                                              const ompl::base::GoalSampleableRegion &goal);
        /// A new search's context on the chosen endpoints: the optimizer's frame and restarts.
        void makeSearch(std::unique_ptr<WaypointProblem> problem);
        ompl::base::PlannerStatus report(const ompl::base::GoalSampleableRegion &goal);
        /// The refinement on the best path; reported like any improvement. Runs only while
        /// `ptc` is false.
        void polishBest(const ompl::base::PlannerTerminationCondition &ptc);
        /// The seed of a fresh search: `seed`, or one drawn from an ompl::RNG created now.
        std::uint64_t drawSeed() const;
        /// Whether a search of `waypoints` waypoints fits kMaxSearchMemoryBytes (OMPL_ERROR when
        /// not and `report`; the adaptive waypoint count tries smaller counts quietly).
        bool fitsMemoryLimit(std::size_t waypoints, bool report = true) const;
        SearchStage::Stages stages();
        void declareParams();
        void declareOptimizerParams();

        optim::AlgorithmPtr algorithm_;
        std::shared_ptr<const StateEncoder> encoder_;
        std::string unsupported_;
        ompl::base::OptimizationObjectivePtr opt_;

        unsigned int populationSize_{50};
        unsigned int waypoints_{8};
        unsigned long seed_{0};
        unsigned int threads_{1};
        std::shared_ptr<const ompl::geometric::PathGeometric> userPath_;
        std::uint64_t usedSeed_{0};

        FirstPathStage firstPath_;
        PlannerRunner runner_;
        RescueStage rescue_;
        SearchStage search_;
        Refinement refinement_;
        RouteStage routes_;
        bool useRoutes_{true};
        std::unique_ptr<CoPlannerStage> co_;

        /// The current search (null before the first solve() and after clear()).
        std::unique_ptr<SearchContext> ctx_;
        BestPath best_;
        std::atomic<std::size_t> evaluations_{0};
        std::atomic<std::size_t> iterationCount_{0};
        std::shared_ptr<ompl::geometric::PathGeometric> lastApproximate_;
    };
}  // namespace ompl_mcoa
