#include "ompl_mcoa/planners/MetaheuristicPlanner.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/util/Console.h>

#include "ompl_mcoa/optim/Registry.h"
#include "ompl_mcoa/optim/Strings.h"
#include "ompl_mcoa/planners/CountedChecks.h"
#include "ompl_mcoa/planners/OmplPlanners.h"
#include "ompl_mcoa/planners/PathPolish.h"
#include "ompl_mcoa/planners/ValidatedParam.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ompl_mcoa
{
    namespace
    {
        /// Goal samples collected on a fresh search (several goals: see the header).
        constexpr unsigned kGoalSamples = 10;
        constexpr unsigned kGoalSampleAttempts = 100;
        /// Seconds the final polish may take once the termination condition is already true.
        constexpr double kPolishGrace = 0.005;
        /// Rounds of fallback planners at most (each planner's time doubles every round).
        constexpr unsigned kRescueRounds = 10;
        /// Rounds of fallback planners right after a warm start that found no path (0.25, 1
        /// and 4 s with the default warm_start_time), before the optimizer's first schedule.
        constexpr unsigned kFirstRescueRounds = 3;
        /// The fallback planners of `persist`, tried before the explorer (warm_start_explorer) and
        /// the warm-start planner: PRM solves OMPL's HypercubeBenchmark corridor in 6-D in about
        /// 0.12 s whatever the seed, and needs no projection.
        const char *const kFallbackPlanners[] = {"PRM"};
        /// How often an evaluation in progress asks the termination condition at most (see solve()).
        constexpr std::chrono::microseconds kInterruptInterval{1000};
        /// Sweeps of slideVertices per refinement.
        constexpr unsigned kSlideSweeps = 30;
        /// Seconds of the fallback planners' first round at least (each round four times the
        /// last): OMPL's PRM needs about 0.15 s for the HypercubeBenchmark corridor in 6-D, so a
        /// short warm_start_time must not cut the fallback's first try short too.
        constexpr double kFirstFallbackTime = 0.25;
        /// seed_window at most (the waypoint count's own bound, max_waypoints, is 1000 too).
        constexpr unsigned kMaxSeedWindow = 1000;
        /// range at most (any finite motion length is accepted; this bounds the string parameter).
        constexpr double kMaxRange = 1e12;

        std::vector<const og::PathGeometric *> pointersTo(const std::vector<og::PathGeometric> &paths)
        {
            std::vector<const og::PathGeometric *> out;
            for (const auto &p : paths)
                out.push_back(&p);
            return out;
        }

        std::string canonicalOrThrow(const std::string &name)
        {
            const std::string c = optim::canonicalAlgorithmName(name);
            if (c.empty())
                optim::createAlgorithm(name);  // throws std::invalid_argument listing the names
            return c;
        }

        /// The value of a parameter that names an OMPL planner of the factory or one of
        /// `keywords` (case-insensitive): the keyword in lower case or the planner's canonical
        /// name; otherwise std::invalid_argument naming the parameter and the valid values.
        std::string plannerChoice(const std::string &planner, const char *param, const std::string &name,
                                  const std::vector<std::string> &keywords)
        {
            const std::string lower = optim::toLower(name);
            if (std::find(keywords.begin(), keywords.end(), lower) != keywords.end())
                return lower;
            const std::string c = canonicalOmplPlannerName(name);
            if (!c.empty())
                return c;
            std::string what = "is not";
            if (!keywords.empty())
            {
                what = "is neither ";
                for (std::size_t i = 0; i < keywords.size(); ++i)
                    what += (i ? ", " : "") + keywords[i];
                what += " nor";
            }
            throw std::invalid_argument(planner + ": parameter '" + param + "': '" + name + "' " + what +
                                        " an OMPL planner of the factory (" + omplPlannerNames() + ")");
        }
    }  // namespace

    MetaheuristicPlanner::MetaheuristicPlanner(const ob::SpaceInformationPtr &si, const std::string &optimizerName)
      : ob::Planner(si, canonicalOrThrow(optimizerName))
      , algorithm_(optim::createAlgorithm(optimizerName))
      , bestCostValue_(std::numeric_limits<double>::quiet_NaN())
    {
        specs_.approximateSolutions = true;
        specs_.optimizingPaths = true;
        specs_.canReportIntermediateSolutions = true;
        specs_.multithreaded = false;
        specs_.directed = true;

        // Strict parsing and range checks (ValidatedParam); the suggestion shown by Planner
        // Arena is the accepted range. Limits: see docs/bad-input.md.
        using P = MetaheuristicPlanner;
        const auto minPopulation = std::max<std::uint64_t>(2, algorithm_->minPopulationSize());
        params().add(makeValidatedParam("population_size", this, &P::setPopulationSize, &P::getPopulationSize,
                                        minPopulation, 100000));
        params().add(makeValidatedParam("iterations", this, &P::setIterations, &P::getIterations, 1, 100000000));
        params().add(makeValidatedParam("max_evaluations", this, &P::setMaxEvaluations, &P::getMaxEvaluations, 0,
                                        1000000000000ULL));
        params().add(makeValidatedParam("waypoints", this, &P::setWaypoints, &P::getWaypoints, 1, 1000));
        params().add(
            makeValidatedParam("seed", this, &P::setSeed, &P::getSeed, 0, std::numeric_limits<unsigned long>::max()));
        params().add(makeValidatedParam("threads", this, &P::setThreads, &P::getThreads, 1, 256));
        params().add(makeValidatedParam("frame", this, &P::setFrame, &P::getFrame, {"line", "absolute"}));
        params().add(makeValidatedParam("warm_start", this, &P::setWarmStart, &P::getWarmStart,
                                        {"off", "line", "auto", "planner"}));
        std::vector<std::string> omplPlanners;
        for (const auto &p : listOmplPlanners())
            omplPlanners.push_back(p.name);
        params().add(makeValidatedParam("warm_start_planner", this, &P::setWarmStartPlanner, &P::getWarmStartPlanner,
                                        omplPlanners));
        params().add(
            makeValidatedParam("warm_start_time", this, &P::setWarmStartTime, &P::getWarmStartTime, 0.0, 3600.0));
        params().add(makeValidatedParam("warm_start_runs", this, &P::setWarmStartRuns, &P::getWarmStartRuns, 1, 1000));
        params().add(makeValidatedParam("polish", this, &P::setPolish, &P::getPolish));
        params().add(makeValidatedParam("max_waypoints", this, &P::setMaxWaypoints, &P::getMaxWaypoints, 0, 1000));
        params().add(makeValidatedParam("local_refinement", this, &P::setLocalRefinement, &P::getLocalRefinement));
        params().add(makeValidatedParam("restart_stagnation", this, &P::setRestartStagnation, &P::getRestartStagnation,
                                        0, 1000000));
        params().add(makeValidatedParam("persist", this, &P::setPersist, &P::getPersist));
        params().add(makeValidatedParam("restart_planner", this, &P::setRestartPlanner, &P::getRestartPlanner));
        params().add(makeValidatedParam("seed_box", this, &P::setSeedBox, &P::getSeedBox, 0.0, 1.0));
        params().add(makeValidatedParam("seed_window", this, &P::setSeedWindow, &P::getSeedWindow, 0, kMaxSeedWindow));
        params().add(makeValidatedParam("warm_start_roadmap", this, &P::setWarmStartRoadmap, &P::getWarmStartRoadmap));
        std::vector<std::string> explorers{"off"};
        explorers.insert(explorers.end(), omplPlanners.begin(), omplPlanners.end());
        params().add(makeValidatedParam("warm_start_explorer", this, &P::setWarmStartExplorer, &P::getWarmStartExplorer,
                                        explorers));
        params().add(makeValidatedParam("range", this, &P::setRange, &P::getRange, 0.0, kMaxRange));
        std::vector<std::string> coPlanners{"auto", "off"};
        coPlanners.insert(coPlanners.end(), omplPlanners.begin(), omplPlanners.end());
        params().add(makeValidatedParam("co_planner", this, &P::setCoPlanner, &P::getCoPlanner, coPlanners));
        params().add(makeValidatedParam("co_planner_share", this, &P::setCoPlannerShare, &P::getCoPlannerShare,
                                        CoPlanners::kMinWeight, CoPlanners::kMaxWeight));
        params().add(
            makeValidatedParam("co_planner_slice", this, &P::setCoPlannerSlice, &P::getCoPlannerSlice, 1, 100000000));
        params().add(makeValidatedParam("co_planner_costs", this, &P::setCoPlannerCosts, &P::getCoPlannerCosts));
        params().add(makeValidatedParam("optimizer_credit", this, &P::setOptimizerCredit, &P::getOptimizerCredit));
        declareOptimizerParams();

        addPlannerProgressProperty("best cost REAL", [this] { return optim::exactString(bestCostValue_.load()); });
        addPlannerProgressProperty("iterations INTEGER", [this] { return std::to_string(iterationCount_.load()); });
        addPlannerProgressProperty("evaluations INTEGER", [this] { return std::to_string(evaluations_.load()); });
    }

    MetaheuristicPlanner::~MetaheuristicPlanner() = default;

    void MetaheuristicPlanner::declareOptimizerParams()
    {
        for (const auto &p : algorithm_->params().all())
        {
            // The planner declares these itself (seed 0 means "from ompl::RNG").
            if (p.name == "population_size" || p.name == "seed" || p.name == "threads")
                continue;
            const std::string key = params().hasParam(p.name) ? "optimizer_" + p.name : p.name;
            optim::Algorithm *alg = algorithm_.get();
            const std::string name = p.name;
            // The optimizer's own strict parser and range check (optim::ParamSet) decide.
            auto param = std::make_shared<ValidatedParam>(optim::Param{
                name, p.description, p.range, [alg, name](const std::string &v) { alg->params().set(name, v); },
                [alg, name] { return alg->params().get(name); }});
            param->setName(key);
            params().add(param);
        }
    }

    void MetaheuristicPlanner::setPopulationSize(unsigned int n)
    {
        if (n == 0)
            throw std::invalid_argument(getName() + ": parameter 'population_size' must be at least 1");
        populationSize_ = n;
    }

    void MetaheuristicPlanner::setIterations(unsigned int t)
    {
        if (t == 0)
            throw std::invalid_argument(getName() + ": parameter 'iterations' must be at least 1");
        iterations_ = t;
    }

    void MetaheuristicPlanner::setWaypoints(unsigned int k)
    {
        if (k == 0)
            throw std::invalid_argument(getName() + ": parameter 'waypoints' must be at least 1");
        waypoints_ = k;
    }

    void MetaheuristicPlanner::setThreads(unsigned int n)
    {
        threads_ = std::max(1u, n);
    }

    void MetaheuristicPlanner::setWarmStart(const std::string &mode)
    {
        try
        {
            warmStart_ = warmStartModeFromString(mode);
        }
        catch (const std::invalid_argument &e)
        {
            throw std::invalid_argument(getName() + ": parameter 'warm_start': " + e.what());
        }
    }

    void MetaheuristicPlanner::setFrame(const std::string &frame)
    {
        std::string f = frame;
        std::transform(f.begin(), f.end(), f.begin(), [](unsigned char c) { return std::tolower(c); });
        if (f == "line")
            frame_ = WaypointProblem::Frame::Line;
        else if (f == "absolute")
            frame_ = WaypointProblem::Frame::Absolute;
        else
            throw std::invalid_argument(getName() + ": parameter 'frame': '" + frame +
                                        "' is not one of line, absolute");
    }

    void MetaheuristicPlanner::setWarmStartPlanner(const std::string &name)
    {
        warmStartPlanner_ = plannerChoice(getName(), "warm_start_planner", name, {});
    }

    void MetaheuristicPlanner::setCoPlanner(const std::string &name)
    {
        coPlanner_ = plannerChoice(getName(), "co_planner", name, {"auto", "off"});
    }

    void MetaheuristicPlanner::setWarmStartExplorer(const std::string &name)
    {
        warmStartExplorer_ = plannerChoice(getName(), "warm_start_explorer", name, {"off"});
    }

    void MetaheuristicPlanner::setRange(double r)
    {
        if (!(r >= 0.0 && r <= kMaxRange))
            throw std::invalid_argument(getName() +
                                        ": parameter 'range' must lie in [0, 1e12] (0: each planner's default)");
        range_ = r;
    }

    void MetaheuristicPlanner::setCoPlannerShare(double w)
    {
        if (!(w >= CoPlanners::kMinWeight && w <= CoPlanners::kMaxWeight))
            throw std::invalid_argument(getName() + ": parameter 'co_planner_share' must lie in [0.0625, 4]");
        coStartWeight_ = w;
    }

    void MetaheuristicPlanner::setCoPlannerSlice(unsigned int n)
    {
        if (n == 0)
            throw std::invalid_argument(getName() + ": parameter 'co_planner_slice' must be at least 1");
        coPlannerSlice_ = n;
    }

    void MetaheuristicPlanner::setWarmStartTime(double seconds)
    {
        if (!(seconds >= 0.0) || !std::isfinite(seconds))
            throw std::invalid_argument(getName() + ": parameter 'warm_start_time' must be a finite number >= 0");
        warmStartTime_ = seconds;
    }

    void MetaheuristicPlanner::setSeedBox(double r)
    {
        if (!(r >= 0.0 && r <= 1.0))
            throw std::invalid_argument(getName() + ": parameter 'seed_box' must lie in [0, 1]");
        seedBox_ = r;
    }

    void MetaheuristicPlanner::setSeedWindow(unsigned int w)
    {
        if (w > kMaxSeedWindow)
            throw std::invalid_argument(getName() + ": parameter 'seed_window' must lie in [0, " +
                                        std::to_string(kMaxSeedWindow) + "]");
        seedWindow_ = w;
    }

    void MetaheuristicPlanner::setWarmStartPath(const og::PathGeometric &path)
    {
        userPath_ = std::make_shared<og::PathGeometric>(path);
    }

    void MetaheuristicPlanner::setProblemDefinition(const ob::ProblemDefinitionPtr &pdef)
    {
        Planner::setProblemDefinition(pdef);
        clear();
    }

    void MetaheuristicPlanner::setup()
    {
        Planner::setup();
        encoder_.reset();
        unsupported_.clear();
        try
        {
            encoder_ = std::make_shared<const StateEncoder>(si_->getStateSpace());
        }
        catch (const std::invalid_argument &e)
        {
            unsupported_ = e.what();
            OMPL_ERROR("%s: %s", getName().c_str(), unsupported_.c_str());
        }
        if (pdef_)
        {
            if (pdef_->hasOptimizationObjective())
                opt_ = pdef_->getOptimizationObjective();
            else
            {
                OMPL_INFORM("%s: No optimization objective specified. Defaulting to optimizing path length.",
                            getName().c_str());
                opt_ = std::make_shared<ob::PathLengthOptimizationObjective>(si_);
                pdef_->setOptimizationObjective(opt_);
            }
        }
        else
            OMPL_INFORM("%s: problem definition is not set, deferring setup completion...", getName().c_str());
        if (opt_ && !best_)
            bestCostValue_.store(opt_->infiniteCost().value());  // "no solution yet", as RRT* reports it
    }

    void MetaheuristicPlanner::clear()
    {
        Planner::clear();
        problem_.reset();
        {
            std::lock_guard<std::mutex> lk(bestMutex_);
            best_.reset();
            improvements_.fill(0.0);
            firstSource_ = Source::Planner;
        }
        lastApproximate_.reset();
        bestCostValue_.store(opt_ ? opt_->infiniteCost().value() : std::numeric_limits<double>::quiet_NaN());
        evaluations_.store(0);
        iterationCount_.store(0);
        satisfied_.store(false);
        usedSeed_ = 0;
        restarts_ = 0;
        rescueRounds_ = 0;
        restartRequested_.store(false);
        runIteration_.store(0);
        lastImprovementIteration_ = 0;
        co_.reset();
        coPending_.reset();
        optimizerWeight_ = 1.0;
    }

    ob::PlannerStatus MetaheuristicPlanner::solve(const ob::PlannerTerminationCondition &callerPtc)
    {
        checkValidity();
        // A path that satisfies the objective ends the run wherever it is found, as RRT* and
        // PRM stop there: the warm start's race, the co-planners and the fallback planners
        // included, not only the optimizer (on OMPL's HypercubeBenchmark, whose objective any
        // exact path satisfies, MCOA went on for about twice its first path's time).
        const ob::PlannerTerminationCondition ptc = ob::plannerOrTerminationCondition(
            callerPtc, ob::PlannerTerminationCondition([this] { return satisfied_.load(); }));
        if (!encoder_)
        {
            OMPL_ERROR("%s: cannot plan in this state space: %s", getName().c_str(), unsupported_.c_str());
            return ob::PlannerStatus::ABORT;
        }
        if (!pdef_->hasOptimizationObjective())
        {
            if (!opt_)
                opt_ = std::make_shared<ob::PathLengthOptimizationObjective>(si_);
            pdef_->setOptimizationObjective(opt_);
        }
        else if (pdef_->getOptimizationObjective() != opt_)
        {
            if (problem_)
            {
                OMPL_INFORM("%s: the optimization objective changed; starting a new search", getName().c_str());
                clear();
            }
            opt_ = pdef_->getOptimizationObjective();
        }
        const auto *goal = dynamic_cast<const ob::GoalSampleableRegion *>(pdef_->getGoal().get());
        if (!goal)
        {
            OMPL_ERROR("%s: Unknown type of goal (a GoalSampleableRegion is needed)", getName().c_str());
            return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
        }
        if (!problem_)
        {
            const auto status = startSearch(ptc, *goal);
            if (status != ob::PlannerStatus::UNKNOWN)
                return status;
        }

        // One schedule of `iterations`, cut into runs by stagnation restarts; then, while no
        // exact solution exists and time remains, the fallback planners (persist).
        std::size_t iterationsLeft = iterations_;
        runSchedule_ = 0;
        // The optimizer asks ptc before every evaluation (Budget::stop); inside an evaluation
        // the problem polls between path segments (WaypointProblem::setInterrupt), from every
        // evaluation thread, and passes the question on to ptc once kInterruptInterval has
        // passed since ptc was last asked: a long evaluation is cut within about that, and a
        // condition that is costly or counts its calls is not asked once per segment. ptc is
        // asked under a mutex, since OMPL's condition caches its answer in a plain bool. The
        // guard clears the problem's reference to ptc when solve() returns.
        std::mutex ptcMutex;
        using Clock = std::chrono::steady_clock;
        std::atomic<Clock::rep> lastAsked{Clock::now().time_since_epoch().count()};
        const auto ask = [&ptc, &ptcMutex, &lastAsked]
        {
            std::lock_guard<std::mutex> lk(ptcMutex);
            lastAsked.store(Clock::now().time_since_epoch().count(), std::memory_order_relaxed);
            return ptc();
        };
        const auto interrupt = [&ask, &lastAsked]
        {
            const auto now = Clock::now().time_since_epoch();
            if (now - Clock::duration(lastAsked.load(std::memory_order_relaxed)) < kInterruptInterval)
                return false;
            return ask();
        };
        struct InterruptGuard
        {
            std::unique_ptr<WaypointProblem> &problem;
            ~InterruptGuard()
            {
                if (problem)
                    problem->setInterrupt({});
            }
        } interruptGuard{problem_};
        for (;;)
        {
            WaypointProblem *problem = problem_.get();
            problem->setInterrupt(interrupt);
            optim::Budget budget;
            // A run keeps the schedule length it began with (MCOA's rules read t / T), when a
            // co-planner round or a deadline cut it into several calls of resume().
            if (runSchedule_ == 0)
                runSchedule_ = std::max<std::size_t>(1, iterationsLeft);
            budget.iterations = runSchedule_;
            if (maxEvaluations_ > 0)
                budget.evaluations =
                    maxEvaluations_ > problem->fitnessCalls() ? maxEvaluations_ - problem->fitnessCalls() : 0;
            // With a co-planner, the optimizer's share of a round: n evaluations, n growing by
            // half each round (each co-planner then gets its weight x n of its iterations).
            const bool co = coPlannerActive();
            const std::size_t slice = static_cast<std::size_t>(static_cast<double>(coPlannerSlice_) *
                                                               std::pow(1.5, std::min(coPlannerRounds(), 60u)));
            if (co && coPlannerRounds() == 0)
            {
                // The co-planners' first round comes before the optimizer's, at the largest share:
                // at short time limits their paths decide (measured, docs/planner.md
                // "Co-planner"). A better path found then, before the optimizer has evaluated
                // anything, becomes the population's seed in place of the warm-start seeds.
                bool injected = false;
                if (ptc() || !coPlannerRound(ptc, slice, injected, CoPlanners::kMaxWeight))
                    break;
                if (ptc())
                    break;
                continue;
            }
            // The optimizer's own share of the round: its weight (optimizer_credit) x the slice.
            const std::size_t sliceEnd =
                co ? problem->fitnessCalls() +
                         std::max<std::size_t>(
                             1, static_cast<std::size_t>(optimizerWeight_ * static_cast<double>(slice))) :
                     std::numeric_limits<std::size_t>::max();
            const double gainBefore = improvementBy(Source::Optimizer);
            double bestBefore = std::numeric_limits<double>::quiet_NaN();
            {
                std::lock_guard<std::mutex> lk(bestMutex_);
                if (best_)
                    bestBefore = problem->scalarise(bestCost_);
            }
            budget.stop = [this, &ask, problem, sliceEnd]
            {
                const std::size_t calls = problem->fitnessCalls();
                evaluations_.store(calls);
                return restartRequested_.load() || calls >= sliceEnd || ask();  // ask(): ptc includes 'satisfied'
            };
            restartRequested_.store(false);
            OMPL_INFORM("%s: %s search (%u individuals, %u waypoints, %u iterations per schedule)", getName().c_str(),
                        algorithm_->result().evaluations == 0 ? "starting" : "resuming", populationSize_,
                        static_cast<unsigned>(problem->waypoints()), static_cast<unsigned>(budget.iterations));
            const std::size_t before = algorithm_->result().iterations;
            try
            {
                algorithm_->resume(budget);
            }
            catch (const std::exception &e)
            {
                OMPL_ERROR("%s: the optimizer failed: %s", getName().c_str(), e.what());
                return ob::PlannerStatus::CRASH;
            }
            evaluations_.store(problem->fitnessCalls());
            const std::size_t done = algorithm_->result().iterations - before;
            iterationsLeft = done >= iterationsLeft ? 0 : iterationsLeft - done;
            if (ptc())
                break;
            if (maxEvaluations_ > 0 && problem->fitnessCalls() >= maxEvaluations_)
                break;
            // Credit for the optimizer's turn (its slice ended, or it stagnated), by the rule
            // of the co-planners' credit: its weight doubles (up to 1, the whole slice) when what
            // it found shortened the best path by CoPlanners::kCreditGain, and halves otherwise.
            if (co && optimizerCredit_ && !std::isnan(bestBefore))
                optimizerWeight_ = CoPlanners::settle(
                    optimizerWeight_,
                    CoPlanners::earnsCredit(bestBefore, improvementBy(Source::Optimizer) - gainBefore) ? 1 : -1, 1.0);
            if (co && problem->fitnessCalls() >= sliceEnd && iterationsLeft > 0)
            {
                bool injected = false;
                if (!coPlannerRound(ptc, slice, injected))
                    break;
                if (injected || !restartRequested_.load())
                    continue;
            }
            bool haveExact;
            {
                std::lock_guard<std::mutex> lk(bestMutex_);
                haveExact = best_ != nullptr;
            }
            if (restartRequested_.load() && iterationsLeft > 0)
            {
                if (!restartFromPopulation(ptc))
                    break;
                continue;
            }
            if (haveExact || !persist_ || warmStart_ == WarmStartMode::Off || rescueRounds_ >= kRescueRounds)
                break;
            // No exact solution and time left: never give up before the deadline.
            const auto paths = fallbackPaths(ptc, rescueRounds_++);
            if (!paths.empty() && !restartFromPaths(paths))
                break;
            iterationsLeft = iterations_;
        }
        // The polish runs after the search: under the caller's ptc while it is still false, else
        // within a short grace period, so that solve() keeps its deadline; not at all once the
        // objective is satisfied.
        if (!satisfied_.load())
            polishBest(ptc() ? ob::timedPlannerTerminationCondition(kPolishGrace) : ptc);
        if (coPlannerRounds() > 0)
            OMPL_INFORM("%s: co-planner %s: %u rounds, %.3f s", getName().c_str(), coPlannerUsed().c_str(),
                        coPlannerRounds(), coPlannerSeconds());
        return report(*goal);
    }

    bool MetaheuristicPlanner::fitsMemoryLimit(std::size_t waypoints, bool report) const
    {
        const std::size_t dim = encoder_->dimension();
        const double reals =
            static_cast<double>(populationSize_) * static_cast<double>(waypoints) * static_cast<double>(dim);
        const double bytes = 8.0 * reals;
        if (bytes <= static_cast<double>(kMaxSearchMemoryBytes))
            return true;
        if (!report)
            return false;
        OMPL_ERROR("%s: population %u x %zu waypoints x %zu reals per state x 8 bytes = %.0f bytes (%.1f MiB) exceeds "
                   "the limit of %zu bytes (%zu MiB, kMaxSearchMemoryBytes); use a smaller population_size or "
                   "waypoints",
                   getName().c_str(), populationSize_, waypoints, dim, bytes, bytes / 1048576.0, kMaxSearchMemoryBytes,
                   kMaxSearchMemoryBytes >> 20);
        return false;
    }

    ob::PlannerStatus MetaheuristicPlanner::collectEndpoints(const ob::PlannerTerminationCondition &ptc,
                                                             const ob::GoalSampleableRegion &goal,
                                                             std::vector<const ob::State *> &starts,
                                                             std::vector<ob::ScopedState<>> &goals)
    {
        while (const ob::State *s = pis_.nextStart())
            starts.push_back(s);
        if (starts.empty())
        {
            OMPL_ERROR("%s: There are no valid initial states!", getName().c_str());
            return ob::PlannerStatus::INVALID_START;
        }
        // Goal samples available now (a GoalState or GoalStates is exhausted after its states;
        // a region is sampled up to kGoalSampleAttempts times). Only a goal that cannot sample
        // yet but could later (GoalLazySamples) is waited for, under ptc.
        for (unsigned attempt = 0; attempt < kGoalSampleAttempts && goals.size() < kGoalSamples; ++attempt)
        {
            if (const ob::State *g = pis_.nextGoal())
                goals.emplace_back(si_->getStateSpace(), g);
            else if (!(pis_.getSampledGoalsCount() < goal.maxSampleCount() && goal.canSample()))
                break;
        }
        if (goals.empty() && !goal.canSample() && goal.couldSample())
            if (const ob::State *g = pis_.nextGoal(ptc))
                goals.emplace_back(si_->getStateSpace(), g);
        if (goals.empty())
        {
            OMPL_ERROR("%s: Unable to sample any valid states for goal tree", getName().c_str());
            return ob::PlannerStatus::INVALID_GOAL;
        }
        return ob::PlannerStatus::UNKNOWN;
    }

    std::unique_ptr<WaypointProblem> MetaheuristicPlanner::chooseEndpoints(
        const std::vector<const ob::State *> &starts, const std::vector<ob::ScopedState<>> &goals) const
    {
        std::unique_ptr<WaypointProblem> chosen;
        double chosenFitness = std::numeric_limits<double>::infinity();
        for (const auto *s : starts)
            for (const auto &g : goals)
            {
                auto p = std::make_unique<WaypointProblem>(si_, opt_, encoder_, s, g.get(), waypoints_, frame_);
                const double f = p->evaluate(p->straightLine().data()).fitness;
                if (!chosen || f < chosenFitness)
                {
                    chosen = std::move(p);
                    chosenFitness = f;
                }
            }
        if (starts.size() > 1 || goals.size() > 1)
            OMPL_INFORM("%s: %zu starts and %zu goal samples; optimising the pair whose straight line ranks best",
                        getName().c_str(), starts.size(), goals.size());
        return chosen;
    }

    std::uint64_t MetaheuristicPlanner::drawSeed() const
    {
        if (seed_ != 0)
            return seed_;
        // Seed 0: draw from an ompl::RNG created now, so that ompl::RNG::setSeed() before a run
        // (as Benchmark's pre-run events do) fixes this search's seed whatever ran before.
        ompl::RNG rng;
        return (static_cast<std::uint64_t>(rng.uniformInt(0, std::numeric_limits<int>::max())) << 31) ^
               static_cast<std::uint64_t>(rng.uniformInt(1, std::numeric_limits<int>::max()));
    }

    ob::PlannerStatus MetaheuristicPlanner::startSearch(const ob::PlannerTerminationCondition &ptc,
                                                        const ob::GoalSampleableRegion &goal)
    {
        std::vector<const ob::State *> starts;
        std::vector<ob::ScopedState<>> goals;
        const auto status = collectEndpoints(ptc, goal, starts, goals);
        if (status != ob::PlannerStatus::UNKNOWN)
            return status;
        for (const auto *s : starts)
            if (goal.isSatisfied(s))
            {
                // Nothing to search: the start is already in the goal region.
                OMPL_INFORM("%s: the start state satisfies the goal; the solution is start -> goal", getName().c_str());
                auto path = std::make_shared<og::PathGeometric>(si_, s, s);
                acceptBest(path, WaypointProblem(si_, opt_, encoder_, s, s, 1, frame_).pathCost(*path),
                           Source::Planner);
                return report(goal);
            }
        if (!fitsMemoryLimit(waypoints_))
            return ob::PlannerStatus::ABORT;
        try
        {
            problem_ = chooseEndpoints(starts, goals);
        }
        catch (const std::exception &e)
        {
            OMPL_ERROR("%s: %s", getName().c_str(), e.what());
            return ob::PlannerStatus::ABORT;
        }

        usedSeed_ = drawSeed();
        algorithm_->setPopulationSize(populationSize_);
        algorithm_->setThreads(threads_);
        algorithm_->setSeed(usedSeed_);

        // The seeds are encoded once the waypoint count is settled: the adaptive count
        // represents every seed exactly instead of cutting its corners.
        const auto paths = warmStartPaths(ptc);
        // Each valid seed is an exact solution already (runPlanner reported it).
        std::vector<const og::PathGeometric *> seedPaths = pointersTo(paths);
        if (userPath_)
            seedPaths.push_back(userPath_.get());
        std::size_t k = adaptiveWaypointCount(problem_->waypoints(), maxWaypoints_, seedPaths);
        while (k > problem_->waypoints() && !fitsMemoryLimit(k, false))
            --k;  // the seeds are then resampled (corners may be cut) rather than refused
        if (k > problem_->waypoints())
        {
            problem_ =
                std::make_unique<WaypointProblem>(si_, opt_, encoder_, problem_->start(), problem_->goal(), k, frame_);
            OMPL_INFORM("%s: %zu waypoints, so that the warm-start path is represented exactly", getName().c_str(), k);
        }
        boxAroundSeeds(seedPaths);
        algorithm_->setInitialPoints(encodeSeeds(paths));
        algorithm_->setImprovementCallback([this](const double *x, double v) { onImprovement(x, v); });
        algorithm_->setIterationCallback([this](const optim::HistoryEntry &h) { onIteration(h); });
        try
        {
            algorithm_->start(*problem_);
        }
        catch (const std::exception &e)
        {
            OMPL_ERROR("%s: %s", getName().c_str(), e.what());
            problem_.reset();
            return ob::PlannerStatus::ABORT;
        }
        OMPL_INFORM("%s: searching %zu reals (%s x %zu waypoints), seed %llu", getName().c_str(), problem_->dimension(),
                    encoder_->description().c_str(), problem_->waypoints(), static_cast<unsigned long long>(usedSeed_));
        return ob::PlannerStatus::UNKNOWN;
    }

    std::vector<og::PathGeometric> MetaheuristicPlanner::warmStartPaths(const ob::PlannerTerminationCondition &ptc)
    {
        const bool lineValid = problem_->evaluate(problem_->straightLine().data()).valid;
        lineValid_ = lineValid;
        if (!runsPlanner(warmStart_, lineValid))
            return {};
        // Several runs give routes on different sides of the obstacles; the optimizer then
        // chooses among them (one run often commits to a poor route).
        // with persist, the fallback planners take over at once after a first run that found nothing
        // A roadmap to its first path, raced against the tree planner's first run: the roadmap's
        // shortest path chooses the route among all its samples, a tree's the first it grew.
        PlannerRuns runs = runPlanner(warmStartPlanner_, warmStartRuns_, warmStartTime_, persist_, ptc, true);
        auto paths = std::move(runs.paths);
        coPlanners().prepare(runs.roadmap, runs.roadmapPdef, searchCost());
        // A narrow passage the warm-start planner missed: the fallback planners now, rather than
        // after a schedule of the optimizer over infeasible paths.
        for (unsigned round = 0; paths.empty() && persist_ && round < kFirstRescueRounds && !ptc(); ++round)
            paths = fallbackPaths(ptc, rescueRounds_++);
        return paths;
    }

    std::vector<std::vector<double>>
    MetaheuristicPlanner::encodeSeeds(const std::vector<og::PathGeometric> &paths) const
    {
        std::vector<std::vector<double>> seeds;
        if (userPath_)
            seeds.push_back(problem_->encode(*userPath_));
        if (warmStart_ == WarmStartMode::Off)
            return seeds;
        seeds.push_back(problem_->straightLine());
        for (const auto &p : paths)
            seeds.push_back(problem_->encode(p));
        return seeds;
    }

    bool MetaheuristicPlanner::improvePath(og::PathGeometric &path, ob::Cost &cost,
                                           const ob::PlannerTerminationCondition &ptc, bool seed) const
    {
        auto better = [&](const og::PathGeometric &p, ob::Cost &c)
        {
            if (!p.check())
                return false;
            c = problem_->pathCost(p);
            return opt_->isCostBetterThan(c, cost);
        };
        bool changed = false;
        ob::Cost c;
        if (polish_)
        {
            // Deterministic greedy shortcut (PathPolish.h): OMPL's PathSimplifier draws from a
            // fresh RNG, which would make the result depend on what ran before.
            og::PathGeometric candidate = greedyShortcut(path, ptc);
            if (better(candidate, c))
            {
                path = candidate;
                cost = c;
                changed = true;
            }
        }
        if (localRefinement_ && refinePath(path, cost, ptc, seed))
            changed = true;
        if (refiner_ && !ptc())
        {
            og::PathGeometric refined(path);
            if (refiner_(refined, ptc) && better(refined, c))
            {
                path = refined;
                cost = c;
                changed = true;
            }
        }
        return changed;
    }

    void MetaheuristicPlanner::polishBest(const ob::PlannerTerminationCondition &ptc)
    {
        if (ptc())
            return;
        std::shared_ptr<og::PathGeometric> best;
        ob::Cost cost;
        {
            std::lock_guard<std::mutex> lk(bestMutex_);
            best = best_;
            cost = bestCost_;
        }
        if (!best)
            return;
        og::PathGeometric candidate(*best);
        if (improvePath(candidate, cost, ptc))
            acceptBest(std::make_shared<og::PathGeometric>(candidate), cost, Source::Refinement);
    }

    void MetaheuristicPlanner::acceptBest(std::shared_ptr<og::PathGeometric> path, const ob::Cost &cost, Source source)
    {
        {
            std::lock_guard<std::mutex> lk(bestMutex_);
            // Never report a worse cost: a polished or refined best can be better than anything
            // the population holds.
            if (best_ && opt_->isCostBetterThan(bestCost_, cost))
                return;
            if (!best_)
                firstSource_ = source;
            else if (problem_ && opt_->isCostBetterThan(cost, bestCost_))
                improvements_[static_cast<std::size_t>(source)] +=
                    problem_->scalarise(bestCost_) - problem_->scalarise(cost);
            best_ = path;
            bestCost_ = cost;
        }
        bestCostValue_.store(cost.value());
        if (const auto &cb = pdef_->getIntermediateSolutionCallback())
        {
            std::vector<const ob::State *> states;
            for (std::size_t i = 0; i < path->getStateCount(); ++i)
                states.push_back(path->getState(static_cast<unsigned int>(i)));
            cb(this, states, cost);
        }
        if (opt_->isSatisfied(cost))
            satisfied_.store(true);
    }

    void MetaheuristicPlanner::onIteration(const optim::HistoryEntry &h)
    {
        iterationCount_.fetch_add(h.iteration == 0 ? 0 : 1);
        runIteration_.store(h.iteration);
        if (restartStagnation_ > 0 && h.iteration >= lastImprovementIteration_ + restartStagnation_)
        {
            std::lock_guard<std::mutex> lk(bestMutex_);
            if (best_)
                restartRequested_.store(true);
        }
    }

    std::uint64_t MetaheuristicPlanner::restartSeed(unsigned int n) const
    {
        // splitmix64 of (seed, n): a fresh, reproducible stream per restart.
        std::uint64_t z = usedSeed_ + 0x9E3779B97F4A7C15ULL * (static_cast<std::uint64_t>(n) + 1);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
        return z ^ (z >> 31);
    }

    bool MetaheuristicPlanner::refinePath(og::PathGeometric &path, ob::Cost &cost,
                                          const ob::PlannerTerminationCondition &ptc, bool seed) const
    {
        const std::size_t fits = problem_->waypoints() + 2;
        const std::size_t most = seed ? std::max<std::size_t>(fits, maxWaypoints_ + 2) : fits;
        bool changed = false;
        for (int round = 0; round < 2 && !ptc(); ++round)
        {
            og::PathGeometric candidate(path);
            subdivide(candidate);
            slideVertices(candidate, kSlideSweeps, ptc);
            candidate = greedyShortcut(candidate, ptc);
            if (ptc())
                break;  // interrupted: the rest (encoding, checking) is not worth the overshoot
            // Represented on the search's waypoints (longest segments split: same geometry), so
            // that a refined path can be written back exactly and a reported path keeps the
            // waypoint count a user asked for. A seed with more states keeps them: the search's
            // count adapts to it when it is seeded.
            if (candidate.getStateCount() > most)
                break;
            if (candidate.getStateCount() <= fits)
                candidate = problem_->decode(problem_->encode(candidate).data());
            if (!candidate.check())
                break;
            const ob::Cost c = problem_->pathCost(candidate);
            if (!opt_->isCostBetterThan(c, cost))
                break;
            path = candidate;
            cost = c;
            changed = true;
        }
        return changed;
    }

    std::vector<og::PathGeometric> MetaheuristicPlanner::fallbackPaths(const ob::PlannerTerminationCondition &ptc,
                                                                       unsigned int round)
    {
        // PRM first, then the explorer, then the warm-start planner. PRM before the explorer:
        // a projection planner's speed in a corridor depends on the random projection it gets,
        // PRM's does not (docs/planner.md, "Warm start").
        std::vector<std::string> names;
        const auto add = [&names](const std::string &n)
        {
            if (n != "off" && std::find(names.begin(), names.end(), n) == names.end())
                names.push_back(n);
        };
        for (const char *n : kFallbackPlanners)
            add(n);
        add(warmStartExplorer_);
        add(warmStartPlanner_);
        const double runTime =
            std::max(warmStartTime_, kFirstFallbackTime) * std::ldexp(1.0, 2 * static_cast<int>(round));
        for (const auto &name : names)
        {
            if (ptc())
                break;
            OMPL_INFORM("%s: no exact solution yet; fallback planner %s for up to %g s", getName().c_str(),
                        name.c_str(), runTime);
            // A path found is reported at once (runPlanner).
            auto paths = runPlanner(name, 1, runTime, false, ptc).paths;
            if (!paths.empty())
                return paths;
        }
        return {};
    }

    void MetaheuristicPlanner::fitWaypoints(const std::vector<og::PathGeometric> &paths)
    {
        std::size_t k = adaptiveWaypointCount(problem_->waypoints(), maxWaypoints_, pointersTo(paths));
        while (k > problem_->waypoints() && !fitsMemoryLimit(k, false))
            --k;
        if (k > problem_->waypoints())
            problem_ =
                std::make_unique<WaypointProblem>(si_, opt_, encoder_, problem_->start(), problem_->goal(), k, frame_);
    }

    bool MetaheuristicPlanner::startRun(std::vector<std::vector<double>> points)
    {
        algorithm_->setInitialPoints(std::move(points));
        algorithm_->setSeed(restartSeed(++restarts_));
        lastImprovementIteration_ = 0;
        runSchedule_ = 0;
        try
        {
            algorithm_->start(*problem_);
        }
        catch (const std::exception &e)
        {
            OMPL_ERROR("%s: %s", getName().c_str(), e.what());
            return false;
        }
        return true;
    }

    bool MetaheuristicPlanner::restartFromPaths(const std::vector<og::PathGeometric> &paths)
    {
        fitWaypoints(paths);
        boxAroundSeeds(pointersTo(paths));
        return startRun(encodeSeeds(paths));
    }

    bool MetaheuristicPlanner::restartFromPopulation(const ob::PlannerTerminationCondition &ptc)
    {
        std::vector<og::PathGeometric> paths;
        // The best valid path, refined and encoded on the problem's waypoints (Lamarckian).
        std::shared_ptr<og::PathGeometric> best;
        ob::Cost cost;
        {
            std::lock_guard<std::mutex> lk(bestMutex_);
            best = best_;
            cost = bestCost_;
        }
        if (best)
        {
            og::PathGeometric refined(*best);
            if (localRefinement_ && refinePath(refined, cost, ptc))
                acceptBest(std::make_shared<og::PathGeometric>(refined), cost, Source::Refinement);
            paths.push_back(std::move(refined));
        }
        // A new route from the warm-start planner (when the mode uses one), so that a restart
        // can also change the route class, not only tighten the current one.
        if (restartPlanner_ && runsPlanner(warmStart_, lineValid_) && !ptc())
        {
            for (auto &p : runPlanner(warmStartPlanner_, 1, warmStartTime_, false, ptc).paths)
                if (p.getStateCount() <= problem_->waypoints() + 2)
                    paths.push_back(std::move(p));
        }
        if (coPending_)
        {
            paths.push_back(*coPending_);
            coPending_.reset();
        }
        OMPL_INFORM("%s: no improvement in %u iterations; restart %u from the refined best and the best fifth",
                    getName().c_str(), restartStagnation_, restarts_ + 1);
        return restartWith(paths);
    }

    bool MetaheuristicPlanner::restartWith(const std::vector<og::PathGeometric> &paths)
    {
        fitWaypoints(paths);
        std::vector<std::vector<double>> rows;
        const optim::Population &pop = algorithm_->population();
        if (pop.dim == problem_->dimension())
        {
            // The same waypoint count: the best fifth of the population carries on.
            std::vector<std::size_t> order(pop.size());
            for (std::size_t i = 0; i < order.size(); ++i)
                order[i] = i;
            std::stable_sort(order.begin(), order.end(),
                             [&](std::size_t a, std::size_t b) { return pop.f[a] < pop.f[b]; });
            const std::size_t keep = std::max<std::size_t>(1, pop.size() / 5);
            for (std::size_t r = 0; r < keep && r < order.size(); ++r)
                rows.emplace_back(pop.row(order[r]), pop.row(order[r]) + pop.dim);
        }
        boxAroundSeeds(pointersTo(paths), &rows);
        std::vector<std::vector<double>> points;
        for (const auto &p : paths)
            points.push_back(problem_->encode(p));
        points.insert(points.end(), rows.begin(), rows.end());
        return startRun(std::move(points));
    }

    void MetaheuristicPlanner::boxAroundSeeds(const std::vector<const og::PathGeometric *> &paths,
                                              std::vector<std::vector<double>> *rows)
    {
        if (seedBox_ <= 0.0 || frame_ != WaypointProblem::Frame::Line || !runsPlanner(warmStart_, lineValid_))
            return;
        std::shared_ptr<og::PathGeometric> best;
        {
            std::lock_guard<std::mutex> lk(bestMutex_);
            best = best_;
        }
        if (!best)
            return;
        const std::vector<double> origin = problem_->encodeInSpace(*best);
        std::vector<double> lower(origin), upper(origin);
        const auto include = [&](const std::vector<double> &a)
        {
            for (std::size_t j = 0; j < a.size(); ++j)
            {
                lower[j] = std::min(lower[j], a[j]);
                upper[j] = std::max(upper[j], a[j]);
            }
        };
        for (const auto *p : paths)
            include(problem_->encodeInSpace(*p));
        std::vector<std::vector<double>> none;
        std::vector<std::vector<double>> &carried = rows ? *rows : none;
        for (auto &row : carried)
        {
            row = problem_->toAbsolute(row.data());
            include(row);
        }
        const std::vector<double> &lo = problem_->spaceLower(), &hi = problem_->spaceUpper();
        for (std::size_t j = 0; j < origin.size(); ++j)
        {
            const double margin = seedBox_ * (hi[j] - lo[j]);
            lower[j] -= margin;
            upper[j] += margin;
        }
        const std::size_t k = problem_->waypoints(), d = origin.size() / k;
        if (seedWindow_ > 0 && seedWindow_ < k)
        {
            std::size_t first = (static_cast<std::size_t>(restarts_) * seedWindow_) % k;
            first = std::min(first, k - seedWindow_);
            for (std::size_t i = 0; i < k; ++i)
                if (i < first || i >= first + seedWindow_)
                    for (std::size_t j = i * d; j < (i + 1) * d; ++j)
                        lower[j] = upper[j] = origin[j];
        }
        problem_->setSearchBox(origin, lower, upper);
        for (auto &row : carried)
            for (std::size_t j = 0; j < row.size(); ++j)
                row[j] -= origin[j];
    }

    MetaheuristicPlanner::PlannerRuns MetaheuristicPlanner::runPlanner(const std::string &name, unsigned int runs,
                                                                       double runTime, bool giveUpAtOnce,
                                                                       const ob::PlannerTerminationCondition &ptc,
                                                                       bool race)
    {
        const bool roadmapRival = race && warmStartRoadmap_ && name != CoPlanners::kRoadmapPlanner;
        const bool explorer = race && warmStartExplorer_ != "off" && warmStartExplorer_ != name &&
                              !(roadmapRival && warmStartExplorer_ == CoPlanners::kRoadmapPlanner);
        // The roadmap runs on the counted space information, since a co-planner may go on with
        // it; a race bounds its turns by that count too.
        const bool counted = roadmapRival || explorer || name == CoPlanners::kRoadmapPlanner;
        const double range = range_;
        const auto allocator = [range](const std::string &planner)
        { return [planner, range](const ob::SpaceInformationPtr &si) { return makeOmplPlanner(planner, si, range); }; };
        WarmStart ws(counted ? coPlanners().space() : si_, counted ? coPlanners().objective() : opt_, allocator(name),
                     getName() + ": " + name);
        ws.setRuns(runs);
        ws.setRunTime(runTime);
        if (giveUpAtOnce)
            ws.setGiveUpAfter(1);
        if (roadmapRival)
            ws.setRival(allocator(CoPlanners::kRoadmapPlanner), getName() + ": " + CoPlanners::kRoadmapPlanner,
                        coPlanners().counter());
        // With persist the race's roadmap is the first fallback (WarmStart::setRivalPatience).
        if (roadmapRival && giveUpAtOnce)
            ws.setRivalPatience(kFirstFallbackTime);
        if (explorer)
            ws.setExplorer(allocator(warmStartExplorer_), getName() + ": " + warmStartExplorer_,
                           coPlanners().counter());
        // Each path is reported as found, then again once reduced and improved (when better).
        ws.setOnFound(
            [this](const og::PathGeometric &q)
            {
                if (q.check())
                    acceptBest(std::make_shared<og::PathGeometric>(onSpaceInformation(q, si_)), problem_->pathCost(q),
                               Source::Planner);
            });
        PlannerRuns out;
        for (const auto &p :
             ws.paths(problem_->start(), problem_->goal(), problem_->waypoints() + 2, ptc,
                      [this, &ptc](og::PathGeometric &q)
                      {
                          ob::Cost c = opt_->infiniteCost();
                          // A path improvePath changed is checked and costed already (c).
                          const bool changed = improvePath(q, c, ptc, true);
                          // Reported at once: an exact solution exists from here on,
                          // whatever the deadline leaves of the rest.
                          if (changed || q.check())
                              acceptBest(std::make_shared<og::PathGeometric>(onSpaceInformation(q, si_)),
                                         changed ? c : problem_->pathCost(q), Source::Planner);
                      }))
            out.paths.push_back(onSpaceInformation(p, si_));
        if (roadmapRival)
            out.roadmap = ws.rivalPlanner(), out.roadmapPdef = ws.rivalProblem();
        else if (name == CoPlanners::kRoadmapPlanner)
            out.roadmap = ws.lastPlanner(), out.roadmapPdef = ws.lastProblem();
        return out;
    }

    CoPlanners::PathCost MetaheuristicPlanner::searchCost() const
    {
        // problem_ is read at each call: it can be replaced during a search (more waypoints).
        return [this](const og::PathGeometric &p) { return problem_->pathCost(p); };
    }

    CoPlanners &MetaheuristicPlanner::coPlanners()
    {
        if (!co_)
            co_ = std::make_unique<CoPlanners>(si_, opt_, coPlanner_, coStartWeight_, coPlannerCosts_, range_);
        return *co_;
    }

    unsigned int MetaheuristicPlanner::coPlannerRounds() const
    {
        return co_ ? co_->rounds() : 0;
    }

    const char *MetaheuristicPlanner::sourceName(Source s)
    {
        switch (s)
        {
            case Source::Planner:
                return "planner";
            case Source::Optimizer:
                return "optimizer";
            case Source::CoPlanner:
                return "co_planner";
            case Source::Refinement:
                return "refinement";
        }
        return "?";
    }

    double MetaheuristicPlanner::improvementBy(Source s) const
    {
        std::lock_guard<std::mutex> lk(bestMutex_);
        return improvements_[static_cast<std::size_t>(s)];
    }

    MetaheuristicPlanner::Source MetaheuristicPlanner::firstSource() const
    {
        std::lock_guard<std::mutex> lk(bestMutex_);
        return firstSource_;
    }

    double MetaheuristicPlanner::coPlannerSeconds() const
    {
        return co_ ? co_->seconds() : 0.0;
    }

    std::string MetaheuristicPlanner::coPlannerUsed() const
    {
        return co_ ? co_->used() : "";
    }

    bool MetaheuristicPlanner::coPlannerActive() const
    {
        return coPlanner_ != "off" && runsPlanner(warmStart_, lineValid_);
    }

    bool MetaheuristicPlanner::coPlannerRound(const ob::PlannerTerminationCondition &ptc, std::size_t slice,
                                              bool &injected, double weight)
    {
        // problem_ is read at each turn: an offer can replace it (restartWith, more waypoints).
        CoPlanners::Search search;
        search.start = [this] { return problem_->start(); };
        search.goal = [this] { return problem_->goal(); };
        search.segments = [this] { return problem_->waypoints() + 1; };
        search.cost = searchCost();
        search.offer = [this, &ptc](og::PathGeometric &path, const ob::Cost &raw, const ob::ProblemDefinitionPtr &pdef)
        { return offerCoPath(ptc, path, raw, pdef); };
        return coPlanners().round(ptc, slice, weight, search, injected);
    }

    CoPlanners::Outcome MetaheuristicPlanner::offerCoPath(const ob::PlannerTerminationCondition &ptc,
                                                          og::PathGeometric &path, const ob::Cost &raw,
                                                          const ob::ProblemDefinitionPtr &pdef)
    {
        CoPlanners::Outcome out;
        if (ptc())
        {
            // The deadline cut the round: the path as it is (the final polish refines the best
            // within its grace period).
            acceptBest(std::make_shared<og::PathGeometric>(path), raw, Source::CoPlanner);
            out.credit = 0;
            return out;
        }
        const og::PathGeometric rawPath(path);
        reduceSeedPath(path, pdef->getGoal(), opt_, problem_->waypoints() + 2);
        ob::Cost cost = opt_->infiniteCost();
        improvePath(path, cost, ptc);
        cost = path.check() ? problem_->pathCost(path) : opt_->infiniteCost();
        // The reduction serves the objective's additive cost (PathSimplifier); under a whole-path
        // cost (PathCostObjective: turns, J4) it can make the path worse: then the raw path.
        if (opt_->isCostBetterThan(raw, cost) && rawPath.check())
        {
            path = rawPath;
            cost = raw;
        }
        if (!opt_->isFinite(cost))
            return out;
        bool better, gain;
        {
            std::lock_guard<std::mutex> lk(bestMutex_);
            better = !best_ || opt_->isCostBetterThan(cost, bestCost_);
            // Credit only for a gain that matters (CoPlanners::kCreditGain of the best).
            const double b = best_ ? problem_->scalarise(bestCost_) : 0.0;
            gain = better && (!best_ || CoPlanners::earnsCredit(b, b - problem_->scalarise(cost)));
        }
        if (!better)
        {
            // Not better than the optimizer's best: kept for the next stagnation restart rather
            // than interrupting a search that leads.
            coPending_ = std::make_shared<og::PathGeometric>(path);
            return out;
        }
        out.credit = gain ? 1 : -1;
        acceptBest(std::make_shared<og::PathGeometric>(path), cost, Source::CoPlanner);
        // The path is the answer at once; it enters the population at the optimizer's next
        // stagnation restart, so that the optimizer's run (and the schedule its rules follow) is
        // not cut short each time a co-planner improves (docs/planner.md "Co-planner"). Only an
        // optimizer without a valid candidate is restarted from it at once.
        if (WaypointProblem::isFeasibleFitness(algorithm_->result().bestValue))
        {
            coPending_ = std::make_shared<og::PathGeometric>(path);
            return out;
        }
        coPending_.reset();
        out.injected = true;
        out.ok = restartWith({path});
        return out;
    }

    void MetaheuristicPlanner::onImprovement(const double *x, double value)
    {
        if (!WaypointProblem::isFeasibleFitness(value))
            return;
        lastImprovementIteration_ = runIteration_.load();
        auto path = std::make_shared<og::PathGeometric>(problem_->decode(x));
        const ob::Cost cost = problem_->pathCost(*path);
        acceptBest(std::move(path), cost, Source::Optimizer);
    }

    ob::PlannerStatus MetaheuristicPlanner::report(const ob::GoalSampleableRegion &goal)
    {
        std::shared_ptr<og::PathGeometric> best;
        ob::Cost cost;
        {
            std::lock_guard<std::mutex> lk(bestMutex_);
            best = best_;
            cost = bestCost_;
        }
        const auto &r = algorithm_->result();
        if (best)
        {
            ob::PlannerSolution sol(std::make_shared<og::PathGeometric>(*best));
            sol.setPlannerName(getName());
            sol.setOptimized(opt_, cost, opt_->isSatisfied(cost));
            pdef_->addSolutionPath(sol);
            OMPL_INFORM("%s: best cost %.6g after %zu evaluations, %zu iterations (%s)", getName().c_str(),
                        cost.value(), r.evaluations, r.iterations, optim::toString(r.reason));
            return ob::PlannerStatus(true, false);
        }
        // When the warm-start planners or the fallback planners (persist) took the whole time,
        // the straight line (evaluated before they ran) stands in for the candidate the
        // optimizer did not get to evaluate.
        const bool plannersRan = rescueRounds_ > 0 || runsPlanner(warmStart_, lineValid_);
        const std::vector<double> candidate = !r.bestPoint.empty() ? r.bestPoint :
                                              plannersRan          ? problem_->straightLine() :
                                                                     std::vector<double>();
        if (candidate.empty())
        {
            OMPL_INFORM("%s: stopped before the first evaluation", getName().c_str());
            return ob::PlannerStatus::TIMEOUT;
        }
        double distance = 0.0;
        auto path = std::make_shared<og::PathGeometric>(approximatePath(candidate.data(), goal, distance));
        lastApproximate_ = path;
        pdef_->addSolutionPath(std::make_shared<og::PathGeometric>(*path), true, distance, getName());
        OMPL_INFORM("%s: no valid path in %zu evaluations; approximate solution %.6g from the goal", getName().c_str(),
                    r.evaluations, distance);
        return ob::PlannerStatus(true, true);
    }

    og::PathGeometric MetaheuristicPlanner::approximatePath(const double *x, const ob::GoalSampleableRegion &goal,
                                                            double &distance) const
    {
        const og::PathGeometric cand = problem_->decode(x);
        const auto space = si_->getStateSpace();
        const double step = std::max(space->getLongestValidSegmentLength(), 1e-12);
        ob::ScopedState<> last(si_), probe(si_), cut(si_);
        si_->copyState(cut.get(), cand.getState(0));
        std::size_t cutSegment = 0;  // the path is states[0..cutSegment] then `cut`
        double cutT = 0.0;
        distance = goal.distanceGoal(cand.getState(0));
        for (std::size_t i = 0; i + 1 < cand.getStateCount(); ++i)
        {
            const ob::State *a = cand.getState(static_cast<unsigned int>(i));
            const ob::State *b = cand.getState(static_cast<unsigned int>(i + 1));
            std::pair<ob::State *, double> lastValid(last.get(), 0.0);
            const bool ok = si_->checkMotion(a, b, lastValid);
            const double tEnd = ok ? 1.0 : std::min(1.0, std::max(0.0, lastValid.second));
            const double len = si_->distance(a, b) * tEnd;
            const std::size_t n = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(len / step)));
            // The probe nearest the goal whose motion from a is valid (the first on ties): the
            // probes closer than the best so far are checked nearest first, so usually one
            // motion check per segment instead of one per probe (n checks of up to n states each
            // made the report, which runs after the deadline, cost milliseconds).
            std::vector<std::pair<double, std::size_t>> closer;
            for (std::size_t j = 1; j <= n; ++j)
            {
                space->interpolate(a, b, tEnd * static_cast<double>(j) / static_cast<double>(n), probe.get());
                const double d = goal.distanceGoal(probe.get());
                if (d < distance)
                    closer.emplace_back(d, j);
            }
            std::sort(closer.begin(), closer.end());
            for (const auto &[d, j] : closer)
            {
                const double t = tEnd * static_cast<double>(j) / static_cast<double>(n);
                space->interpolate(a, b, t, probe.get());
                if (si_->checkMotion(a, probe.get()))
                {
                    distance = d;
                    cutSegment = i;
                    cutT = t;
                    si_->copyState(cut.get(), probe.get());
                    break;
                }
            }
            if (!ok)
                break;
        }
        og::PathGeometric path(si_);
        for (std::size_t i = 0; i <= cutSegment; ++i)
            path.append(cand.getState(static_cast<unsigned int>(i)));
        if (cutT > 0.0)
            path.append(cut.get());
        return path;
    }

    void MetaheuristicPlanner::getPlannerData(ob::PlannerData &data) const
    {
        Planner::getPlannerData(data);
        std::shared_ptr<og::PathGeometric> path;
        {
            std::lock_guard<std::mutex> lk(bestMutex_);
            path = best_;
        }
        const bool exact = path != nullptr;
        if (!path)
            path = lastApproximate_;
        if (!path || path->getStateCount() == 0)
            return;
        data.addStartVertex(ob::PlannerDataVertex(path->getState(0)));
        for (std::size_t i = 1; i < path->getStateCount(); ++i)
        {
            const ob::PlannerDataVertex v(path->getState(static_cast<unsigned int>(i)));
            if (exact && i + 1 == path->getStateCount())
                data.addGoalVertex(v);
            else
                data.addVertex(v);
            data.addEdge(ob::PlannerDataVertex(path->getState(static_cast<unsigned int>(i - 1))), v);
        }
    }
}  // namespace ompl_mcoa
