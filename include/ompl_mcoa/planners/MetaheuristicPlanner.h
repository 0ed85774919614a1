#pragma once
/// \file MetaheuristicPlanner.h
/// \brief An OMPL planner that optimises a fixed number of waypoints with any optimizer of
/// the core (MCOA, COA, GWO, PSO, ...). See docs/planner.md.
///
/// \code
/// ss.setPlanner(std::make_shared<ompl_mcoa::MetaheuristicPlanner>(ss.getSpaceInformation(), "GWO"));
/// ss.solve(1.0);
/// \endcode
///
/// Behaviour in short (docs/planner.md has the details and the reasons):
/// - The decision vector is `waypoints` states between a start and a goal (WaypointProblem);
///   the fitness ranks feasible paths by the objective and infeasible ones by their invalid
///   length fraction.
/// - Several starts or goals: every valid start and up to 10 goal samples are collected on the
///   first solve(); the (start, goal) pair whose straight line ranks best (feasible first, then
///   by cost, else by invalid fraction) is optimised. The pair is kept until clear().
/// - solve(ptc) runs Algorithm::resume() with Budget{iterations, max_evaluations left (0: no
///   limit), ptc || satisfied}; the stop predicate is checked before every evaluation. A second solve() without clear()
///   continues the same population. The reported cost never gets worse.
/// - Start equal to the goal (the goal is satisfied by the start state): the exact solution
///   start -> goal at once, without a search.
/// - Exact solution when a valid path was found; otherwise an approximate one: the longest
///   valid prefix of the best candidate, cut where it comes nearest the goal.
/// - Parameter frame: `line` (default) poses the waypoints as offsets from the straight line,
///   `absolute` as plain coordinates (WaypointProblem::Frame explains why it matters).
/// - Warm start (parameter warm_start, WarmStartMode; WarmStart.h runs the planner): `off`,
///   `line` (seed the straight line), `auto` (default: the line, and when the line is invalid a
///   path from warm_start_planner, default RRTConnect, run warm_start_runs = 1 time within
///   warm_start_time seconds, and one SerialPRMstar path, warm_start_roadmap, raced; a
///   feasibility planner joins when both find nothing soon, warm_start_explorer), `planner` (the
///   line and always the planners' paths). A path given with setWarmStartPath() is seeded in
///   every mode.
/// - Co-planners (co_planner, default `auto`: InformedRRTstar and SerialPRMstar) alternate with
///   the optimizer in rounds bounded by counts; see setCoPlanner().
/// - Adaptive waypoint count (parameter max_waypoints, default 32): when a warm-start path,
///   after OMPL's vertex reduction and shortcutting, still has more interior states than
///   `waypoints`, the search uses as many waypoints as it has (at most max_waypoints), so the
///   seed is represented exactly; resampling it onto fewer waypoints would cut its corners and
///   usually make it invalid (measured on the grid maps, docs/planner.md).
/// - Polish (parameter polish, default off, like SimpleSetup::simplifySolution which a user
///   calls explicitly): before a solution is reported, the best path is shortcut greedily
///   (deterministic); then a PathRefiner set by the user runs (setPathRefiner; the grid
///   worlds offer one). Either result is kept only when it is valid and better under the
///   objective. Warm-start seeds get the same treatment before they enter the population.
/// - Parameters population_size, iterations, waypoints, seed, threads and the warm-start ones
///   take effect at the next fresh search (after clear() or on the first solve()), except
///   iterations, which applies to each solve(). The optimizer's own parameters are forwarded
///   under their names (as strings).

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/RandomNumbers.h>

#include "ompl_mcoa/optim/Algorithm.h"
#include "ompl_mcoa/planners/CoPlanners.h"
#include "ompl_mcoa/planners/StateEncoder.h"
#include "ompl_mcoa/planners/WarmStart.h"
#include "ompl_mcoa/planners/WaypointProblem.h"

namespace ompl_mcoa
{
    /// The largest search a MetaheuristicPlanner accepts: population x waypoints x state
    /// dimension reals of 8 bytes (the population's decision vectors) must not exceed this
    /// (1 MiB, 131,072 reals; e.g. population 1000 x 65 waypoints in 2-D, 50 x 436 in SE3). A
    /// larger search is refused before anything is allocated (ABORT, OMPL_ERROR with the figure).
    /// Why this size and not more: what runs after a deadline without asking the termination
    /// condition (drawing the initial population, encoding the warm-start seeds) grows with the
    /// size; at this limit it costs about 1 ms each (bench_planner_deadline, docs/planner.md,
    /// "Deadlines and sizes").
    constexpr std::size_t kMaxSearchMemoryBytes = std::size_t(1) << 20;

    class MetaheuristicPlanner : public ompl::base::Planner
    {
    public:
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

        unsigned int getPopulationSize() const
        {
            return populationSize_;
        }
        void setPopulationSize(unsigned int n);
        unsigned int getIterations() const
        {
            return iterations_;
        }
        void setIterations(unsigned int t);
        /// Evaluations the whole search may use, across resumed solve() calls (0 = no limit):
        /// the equal-evaluation budget of a fair comparison. Never exceeded.
        unsigned long getMaxEvaluations() const
        {
            return maxEvaluations_;
        }
        void setMaxEvaluations(unsigned long n)
        {
            maxEvaluations_ = n;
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
        void setThreads(unsigned int n);
        std::string getWarmStart() const
        {
            return toString(warmStart_);
        }
        /// off | line | auto | planner (case-insensitive)
        void setWarmStart(const std::string &mode);
        WarmStartMode getWarmStartMode() const
        {
            return warmStart_;
        }
        void setWarmStartMode(WarmStartMode mode)
        {
            warmStart_ = mode;
        }
        std::string getWarmStartPlanner() const
        {
            return warmStartPlanner_;
        }
        /// An OMPL planner name of OmplPlanners.h (RRTConnect, RRTstar, ...).
        void setWarmStartPlanner(const std::string &name);
        std::string getFrame() const
        {
            return frame_ == WaypointProblem::Frame::Line ? "line" : "absolute";
        }
        /// line (default: decision vector = offsets from the straight line) | absolute
        void setFrame(const std::string &frame);
        double getWarmStartTime() const
        {
            return warmStartTime_;
        }
        void setWarmStartTime(double seconds);

        /// A path from the start to the goal to seed the initial population with (resampled to
        /// the waypoint count); used by the next fresh search.
        void setWarmStartPath(const ompl::geometric::PathGeometric &path);
        void clearWarmStartPath()
        {
            userPath_.reset();
        }

        /// A refinement applied to the best valid path before it is reported (after the generic
        /// polish, see parameter `polish`): it may change the path in place and returns whether it
        /// did. The result is used only when it is valid and better under the objective, so a
        /// refiner can never make a reported solution worse or invalid. A world that knows its
        /// geometry can offer one (the grid worlds: refinement through wall corners). It is given
        /// the planner's termination condition and should stop soon once it is true (leaving the
        /// path as it was or better), since it may run just before solve() returns.
        using PathRefiner =
            std::function<bool(ompl::geometric::PathGeometric &, const ompl::base::PlannerTerminationCondition &)>;
        void setPathRefiner(PathRefiner refiner)
        {
            refiner_ = std::move(refiner);
        }
        /// A refiner that cannot be interrupted: it is started only while the termination
        /// condition is false, and runs to its end (which can overshoot a deadline).
        void setPathRefiner(std::function<bool(ompl::geometric::PathGeometric &)> refiner)
        {
            if (!refiner)
                refiner_ = nullptr;
            else
                refiner_ = [r = std::move(refiner)](ompl::geometric::PathGeometric &p,
                                                    const ompl::base::PlannerTerminationCondition &) { return r(p); };
        }

        unsigned int getWarmStartRuns() const
        {
            return warmStartRuns_;
        }
        /// Runs of the warm-start planner (each up to warm_start_time), each seeding one path.
        void setWarmStartRuns(unsigned int n)
        {
            warmStartRuns_ = n == 0 ? 1 : n;
        }
        bool getPolish() const
        {
            return polish_;
        }
        void setPolish(bool on)
        {
            polish_ = on;
        }
        /// Local refinement (PathPolish.h: slideVertices, greedyShortcut), default on: applied to
        /// every warm-start seed, to the best candidate at each restart (written back into the
        /// population, Lamarckian) and to the best path before it is reported.
        bool getLocalRefinement() const
        {
            return localRefinement_;
        }
        void setLocalRefinement(bool on)
        {
            localRefinement_ = on;
        }
        /// Iterations without an improvement of the best valid path after which the optimizer is
        /// restarted from the refined best and the best fifth of its population, the rest drawn
        /// anew (default 3; it was 40, then 10: each restart refines the best path and, with the
        /// seed box, moves the optimizer's window on; benchmark/RESULTS.md "Who shortens the
        /// path" and "The seed box"; 0: never).
        unsigned int getRestartStagnation() const
        {
            return restartStagnation_;
        }
        void setRestartStagnation(unsigned int n)
        {
            restartStagnation_ = n;
        }
        /// Default on: each stagnation restart also seeds one new path of the warm-start planner
        /// (when the warm-start mode runs it), so that a restart can change the route class.
        bool getRestartPlanner() const
        {
            return restartPlanner_;
        }
        void setRestartPlanner(bool on)
        {
            restartPlanner_ = on;
        }
        /// Default 0.05; 0: the optimizer searches the space's whole box (the rule before this).
        /// A fraction r in (0, 1], in the line frame, whenever the warm-start mode runs its
        /// planner (as for the co-planners): at the start of every run that has a best valid
        /// path (the first run after the warm start, each restart) the frame's zero moves onto
        /// the best path and the search box shrinks to the bounding box of the run's seeds (the
        /// best, the new routes, the best fifth carried on), widened by r of each coordinate's
        /// range; seed_window then leaves only a few waypoints free. Beside the co-planners the
        /// optimizer's search of the whole box shortened nothing (its candidates fell in the
        /// obstacles); in the box it takes out the kinks that the refinement leaves
        /// (benchmark/RESULTS.md, "The seed box").
        double getSeedBox() const
        {
            return seedBox_;
        }
        void setSeedBox(double r);
        /// Default 2; 0: all. With seed_box, the number of consecutive waypoints the box leaves
        /// free at each run; the others are pinned to the best path (a box of zero width), and
        /// the window moves on by its width at every restart, so that a short run of the
        /// optimizer searches a few dimensions at a time.
        unsigned int getSeedWindow() const
        {
            return seedWindow_;
        }
        void setSeedWindow(unsigned int w);
        /// The co-planners (default `auto`: InformedRRTstar and SerialPRMstar, the latter going
        /// on with the warm start's roadmap; "off" disables them; or any one OMPL planner name
        /// of the factory): OMPL planners that run beside the optimizer whenever the warm-start
        /// mode runs its planner (the straight line is invalid, or the mode is `planner`). The
        /// search alternates rounds, the co-planners' first: the optimizer n evaluations, then
        /// each co-planner its share of n (credit changes it), bounded by counted checks and by
        /// iterations of its own loop, so a run is reproducible per seed; n starts at
        /// co_planner_slice and grows by half each round. A co-planner keeps its tree or roadmap
        /// across rounds; a better path it finds is reduced, refined, becomes the best when it beats it
        /// and enters the population at the next stagnation restart (CoPlanners.h, offerCoPath;
        /// docs/planner.md "Co-planner").
        std::string getCoPlanner() const
        {
            return coPlanner_;
        }
        void setCoPlanner(const std::string &name);
        /// Default on (when the warm start runs its planner): besides the warm-start planner's
        /// runs, one run of SerialPRMstar (OMPL's PRM*, reproducible per seed) to its first path,
        /// refined like the others. A roadmap's shortest path chooses the route among all its
        /// samples; a tree's path is the route it happened to grow first.
        bool getWarmStartRoadmap() const
        {
            return warmStartRoadmap_;
        }
        void setWarmStartRoadmap(bool on)
        {
            warmStartRoadmap_ = on;
        }
        /// Default BKPIECE1: a feasibility planner that joins the warm start's race once
        /// warm_start_planner and the roadmap have spent a quarter of warm_start_time without a
        /// path, and leaves it at the first path; also a fallback planner of persist, after PRM;
        /// "off": none. For narrow passages: on OMPL's HypercubeBenchmark corridor RRTConnect and
        /// the roadmap find nothing in the race where BKPIECE1 often needs milliseconds
        /// (docs/planner.md, "The explorer and the patient roadmap"). An OMPL planner name of
        /// OmplPlanners.h (case-insensitive) or off.
        std::string getWarmStartExplorer() const
        {
            return warmStartExplorer_;
        }
        void setWarmStartExplorer(const std::string &name);
        /// OMPL's "range" (the longest motion a tree adds at once) for every OMPL planner this
        /// planner runs that has one (warm start, explorer, fallback, restart, co-planners); 0
        /// (default): each planner's own default. As OMPL's benchmarks set it on every planner
        /// that has the parameter, so that MCOA's inner planners take the problem's scale too.
        double getRange() const
        {
            return range_;
        }
        void setRange(double r);
        /// Default off: a co-planner's turn is bounded by its validity and motion checks. On:
        /// its motion-cost computations count too (CountedChecks.h, countedObjective), and an
        /// evaluation counts a check and a cost per segment. On suits a world whose objective is
        /// costly per motion when the run is bounded by iterations rather than time (the UAV
        /// world: a 1000-iteration run takes 1.8 s instead of 9-10 s); at equal time it was
        /// worse on both worlds (docs/planner.md, "Co-planner").
        bool getCoPlannerCosts() const
        {
            return coPlannerCosts_;
        }
        void setCoPlannerCosts(bool on)
        {
            coPlannerCosts_ = on;
        }
        /// Default on: with co-planners, the optimizer's share of a round is earned like theirs.
        /// It starts at the whole slice, halves (down to 1/16) after a turn in which what it
        /// found did not shorten the best path by CoPlanners::kCreditGain, and doubles back
        /// (up to the whole slice) after one in which it did, so that the time goes to the part
        /// that shortens the path (docs/planner.md, "Who shortens the path"). Off: the whole
        /// slice always (the previous rule).
        bool getOptimizerCredit() const
        {
            return optimizerCredit_;
        }
        void setOptimizerCredit(bool on)
        {
            optimizerCredit_ = on;
        }
        /// The co-planners of the current search, "A+B"; "" before they are set up.
        std::string coPlannerUsed() const;
        /// Each co-planner's share after the first round (its iterations per optimizer evaluation;
        /// 1/16 to 4, default 1; the first round gives each 4); credit changes it from there.
        double getCoPlannerShare() const
        {
            return coStartWeight_;
        }
        void setCoPlannerShare(double w);
        unsigned int getCoPlannerSlice() const
        {
            return coPlannerSlice_;
        }
        void setCoPlannerSlice(unsigned int n);
        /// Rounds the co-planner has run in the current search (0 when it did not run).
        unsigned int coPlannerRounds() const;
        /// Who made the best path better (for reports: the ablation's "who did it").
        /// `Planner`: an OMPL planner run by this planner (warm start, fallback, a restart's new
        /// route); `Optimizer`: an evaluation of the optimizer; `CoPlanner`: a co-planner's path
        /// (with its reduction and refinement); `Refinement`: local refinement or the polish of
        /// the best path itself (at a restart, at the end).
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
        /// The sum of the improvements of the best path `s` made in the current search, in the
        /// search's scalarised cost (the cost value for objectives that minimise; 0 before the
        /// first path); the first path is not an improvement (firstSource()).
        double improvementBy(Source s) const;
        /// Who found the first valid path of the current search (Planner before any).
        Source firstSource() const;
        /// Wall time the co-planners spent in their solve() in the current search (seconds; for
        /// reports: how the time was shared with the optimizer).
        double coPlannerSeconds() const;
        /// Default on (with a warm start other than off): while no exact solution exists and
        /// the termination condition allows, solve() does not return; it runs the fallback
        /// planners (PRM, then the warm-start planner, each round four times as long
        /// as the last) and restarts the search from the first path found.
        bool getPersist() const
        {
            return persist_;
        }
        void setPersist(bool on)
        {
            persist_ = on;
        }
        unsigned int getMaxWaypoints() const
        {
            return maxWaypoints_;
        }
        /// Upper bound of the adaptive waypoint count (see class comment); 0 keeps `waypoints`.
        void setMaxWaypoints(unsigned int k)
        {
            maxWaypoints_ = k;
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
            return problem_.get();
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
            return bestCostValue_.load();
        }
        std::size_t evaluationCount() const
        {
            return evaluations_.load();
        }
        std::size_t iterationCount() const
        {
            return iterationCount_.load();
        }

        /// Why setup() refused the state space ("" when it is supported).
        const std::string &unsupportedReason() const
        {
            return unsupported_;
        }

    private:
        ompl::base::PlannerStatus startSearch(const ompl::base::PlannerTerminationCondition &ptc,
                                              const ompl::base::GoalSampleableRegion &goal);
        /// Every valid start and the goal samples available now (see the class comment); the
        /// status to return when there is none of either, else UNKNOWN.
        ompl::base::PlannerStatus collectEndpoints(const ompl::base::PlannerTerminationCondition &ptc,
                                                   const ompl::base::GoalSampleableRegion &goal,
                                                   std::vector<const ompl::base::State *> &starts,
                                                   std::vector<ompl::base::ScopedState<>> &goals);
        /// The problem of the (start, goal) pair whose straight line ranks best, with `waypoints`
        /// waypoints. Throws what WaypointProblem throws.
        std::unique_ptr<WaypointProblem> chooseEndpoints(const std::vector<const ompl::base::State *> &starts,
                                                         const std::vector<ompl::base::ScopedState<>> &goals) const;
        /// The seed of a fresh search: `seed`, or one drawn from an ompl::RNG created now.
        std::uint64_t drawSeed() const;
        /// The warm-start planner's paths between the problem's endpoints when the mode asks
        /// for them (WarmStart), each polished like a final solution.
        std::vector<ompl::geometric::PathGeometric> warmStartPaths(const ompl::base::PlannerTerminationCondition &ptc);
        /// The decision vectors of the user path, the line and the warm-start paths, as the mode says.
        std::vector<std::vector<double>> encodeSeeds(const std::vector<ompl::geometric::PathGeometric> &paths) const;
        void onImprovement(const double *x, double value);
        /// Progress and the stagnation test (restart_stagnation).
        void onIteration(const optim::HistoryEntry &h);
        ompl::base::PlannerStatus report(const ompl::base::GoalSampleableRegion &goal);
        /// The fallback planners' first path (see setPersist), refined; empty when none was found.
        std::vector<ompl::geometric::PathGeometric> fallbackPaths(const ompl::base::PlannerTerminationCondition &ptc,
                                                                  unsigned int round);
        /// Paths of an OMPL planner between the problem's endpoints (WarmStart: `runs` runs of at
        /// most `runTime` each, stopping after a first run that found nothing when `giveUpAtOnce`;
        /// with `roadmapRival` the first run raced against SerialPRMstar), each polished like a
        /// final solution and reported as the best path at once (acceptBest), on si_; with the
        /// roadmap that ran (the rival, or the planner itself when it is SerialPRMstar) and its
        /// problem, so that the roadmap co-planner can go on with it. The warm start, the roadmap
        /// seed, the fallback planners and the restarts' new routes all come from here.
        struct PlannerRuns
        {
            std::vector<ompl::geometric::PathGeometric> paths;
            ompl::base::PlannerPtr roadmap;
            ompl::base::ProblemDefinitionPtr roadmapPdef;
        };
        /// `race`: the first run races the roadmap (warm_start_roadmap) and the explorer
        /// (warm_start_explorer) too.
        PlannerRuns runPlanner(const std::string &name, unsigned int runs, double runTime, bool giveUpAtOnce,
                               const ompl::base::PlannerTerminationCondition &ptc, bool race = false);
        /// The cost the search minimises (problem_'s pathCost), for the co-planners.
        CoPlanners::PathCost searchCost() const;
        /// The co-planners of the current search, created on first use (the roadmap warm start
        /// runs on their space information).
        CoPlanners &coPlanners();
        /// Whether the co-planner runs in the current search (see setCoPlanner).
        bool coPlannerActive() const;
        /// One round of the co-planners: each runs its weight (or `weight` when it is positive: the
        /// first round) x `slice` iterations (under ptc), in order. False when the optimizer could
        /// not be restarted.
        bool coPlannerRound(const ompl::base::PlannerTerminationCondition &ptc, std::size_t slice, bool &injected,
                            double weight = 0.0);
        /// A co-planner's better path: reduced and refined like a warm-start seed (the raw path
        /// when that made it worse), then the best path at once when it is better than the best,
        /// and the population's at the next stagnation restart (at once when the optimizer has no
        /// valid candidate). Credit when it became the best by CoPlanners::kCreditGain.
        CoPlanners::Outcome offerCoPath(const ompl::base::PlannerTerminationCondition &ptc,
                                        ompl::geometric::PathGeometric &path, const ompl::base::Cost &raw,
                                        const ompl::base::ProblemDefinitionPtr &pdef);
        /// A new run of the optimizer seeded with `paths` (the waypoint count grows when one needs
        /// more, up to max_waypoints) and, when the count stays, the best fifth of the population.
        bool restartWith(const std::vector<ompl::geometric::PathGeometric> &paths);
        /// seed_box: moves the problem's frame onto the best path and its search box around the
        /// best, \p paths and \p rows (decision vectors of the current frame, rewritten in the
        /// new one). Nothing changes when seed_box is 0, the frame is absolute or no valid path
        /// exists yet.
        void boxAroundSeeds(const std::vector<const ompl::geometric::PathGeometric *> &paths,
                            std::vector<std::vector<double>> *rows = nullptr);
        /// Grows the problem's waypoint count when one of `paths` needs more (adaptive count, at
        /// most max_waypoints and within kMaxSearchMemoryBytes); a new problem then.
        void fitWaypoints(const std::vector<ompl::geometric::PathGeometric> &paths);
        /// A new run of the optimizer from `points` with the next restart seed; false when the
        /// optimizer refuses to start.
        bool startRun(std::vector<std::vector<double>> points);
        /// A fresh search from seed paths (waypoint count adapted, a new optimizer seed).
        bool restartFromPaths(const std::vector<ompl::geometric::PathGeometric> &paths);
        /// The stagnation restart: the refined best and the best fifth of the population seed a
        /// new run of the optimizer on the same problem.
        bool restartFromPopulation(const ompl::base::PlannerTerminationCondition &ptc);
        /// Local refinement of a path (slideVertices with its states, then greedyShortcut); keeps
        /// the result only when valid and better under the objective. A refined path must fit the
        /// search's waypoints, or with `seed` (a planner's path before it seeds the search, whose
        /// waypoint count then adapts to it: adaptiveWaypointCount) max_waypoints: a winding route
        /// needs more corners than the default count, and was left unrefined.
        bool refinePath(ompl::geometric::PathGeometric &path, ompl::base::Cost &cost,
                        const ompl::base::PlannerTerminationCondition &ptc, bool seed = false) const;
        /// The optimizer's seed for the n-th restart.
        std::uint64_t restartSeed(unsigned int n) const;
        /// Whether a search of `waypoints` waypoints fits kMaxSearchMemoryBytes (OMPL_ERROR when
        /// not and `report`; the adaptive waypoint count tries smaller counts quietly).
        bool fitsMemoryLimit(std::size_t waypoints, bool report = true) const;
        /// The longest valid prefix of the candidate x, cut nearest the goal; its distance.
        ompl::geometric::PathGeometric approximatePath(const double *x, const ompl::base::GoalSampleableRegion &goal,
                                                       double &distance) const;
        void declareOptimizerParams();
        /// Generic polish and the user's refiner on a path of cost `cost`: keeps what is valid
        /// and better under the objective (updating path and cost); returns whether it changed.
        bool improvePath(ompl::geometric::PathGeometric &path, ompl::base::Cost &cost,
                         const ompl::base::PlannerTerminationCondition &ptc, bool seed = false) const;
        /// improvePath() on the best path; reports an improvement like any other. Runs only while
        /// `ptc` is false.
        void polishBest(const ompl::base::PlannerTerminationCondition &ptc);
        /// Makes `path`, found by `source`, the best unless the current best is better; reports it
        /// (progress value, intermediate-solution callback, satisfied flag) and credits `source`
        /// with the improvement (improvementBy).
        void acceptBest(std::shared_ptr<ompl::geometric::PathGeometric> path, const ompl::base::Cost &cost,
                        Source source);

        optim::AlgorithmPtr algorithm_;
        std::shared_ptr<const StateEncoder> encoder_;
        std::string unsupported_;
        ompl::base::OptimizationObjectivePtr opt_;
        std::unique_ptr<WaypointProblem> problem_;

        unsigned int populationSize_{50};
        unsigned int iterations_{1000};
        unsigned int waypoints_{8};
        unsigned long maxEvaluations_{0};
        unsigned long seed_{0};
        unsigned int threads_{1};
        WaypointProblem::Frame frame_{WaypointProblem::Frame::Line};
        WarmStartMode warmStart_{WarmStartMode::Auto};
        std::string warmStartPlanner_{"RRTConnect"};
        double warmStartTime_{0.05};
        std::shared_ptr<ompl::geometric::PathGeometric> userPath_;
        std::uint64_t usedSeed_{0};
        unsigned int warmStartRuns_{1};
        bool polish_{false};
        unsigned int maxWaypoints_{32};
        bool localRefinement_{true};
        unsigned int restartStagnation_{3};
        bool persist_{true};
        bool restartPlanner_{true};
        double seedBox_{0.05};
        unsigned int seedWindow_{2};
        bool lineValid_{false};  ///< whether the straight line of the current search is valid
        std::string coPlanner_{"auto"};
        bool warmStartRoadmap_{true};
        std::string warmStartExplorer_{"BKPIECE1"};
        double range_{0.0};
        bool coPlannerCosts_{false};
        unsigned int coPlannerSlice_{500};
        /// The co-planners of the current search (null before first use).
        std::unique_ptr<CoPlanners> co_;
        /// A co-planner's last path that was not better than the best (for the next restart).
        std::shared_ptr<ompl::geometric::PathGeometric> coPending_;
        double coStartWeight_{1.0};
        unsigned int restarts_{0};
        unsigned int rescueRounds_{0};  ///< rounds of fallback planners so far (persist)
        std::atomic<bool> restartRequested_{false};
        std::atomic<std::size_t> runIteration_{0};  ///< iteration of the current optimizer run
        std::size_t lastImprovementIteration_{0};   ///< run iteration of the last improvement
        std::size_t runSchedule_{0};                ///< schedule length T of the current optimizer run (0: not begun)
        PathRefiner refiner_;

        mutable std::mutex bestMutex_;  ///< guards best_, bestCost_, improvements_, firstSource_
        std::shared_ptr<ompl::geometric::PathGeometric> best_;
        ompl::base::Cost bestCost_;
        std::array<double, kSources> improvements_{};
        Source firstSource_{Source::Planner};
        bool optimizerCredit_{true};
        double optimizerWeight_{1.0};  ///< the optimizer's share of a round (optimizer_credit)
        std::atomic<double> bestCostValue_;
        std::atomic<std::size_t> evaluations_{0};
        std::atomic<std::size_t> iterationCount_{0};
        std::atomic<bool> satisfied_{false};
        std::shared_ptr<ompl::geometric::PathGeometric> lastApproximate_;
    };
}  // namespace ompl_mcoa
