#include "ompl_mcoa/planners/MetaheuristicPlanner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "ompl_mcoa/optim/Registry.h"
#include "ompl_mcoa/optim/Strings.h"
#include "ompl_mcoa/planners/ValidatedParam.h"
#include "ompl_mcoa/planners/objectives/PathObjective.h"
#include "ompl_mcoa/planners/pipeline/Endpoints.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ompl_mcoa
{
    namespace
    {
        /// Seconds the final polish may take once the termination condition is already true.
        constexpr double kPolishGrace = 0.005;

        std::string canonicalOrThrow(const std::string &name)
        {
            const std::string c = optim::canonicalAlgorithmName(name);
            if (c.empty())
                optim::createAlgorithm(name);  // throws std::invalid_argument listing the names
            return c;
        }
    }  // namespace

    MetaheuristicPlanner::MetaheuristicPlanner(const ob::SpaceInformationPtr &si, const std::string &optimizerName)
      : ob::Planner(si, canonicalOrThrow(optimizerName)), algorithm_(optim::createAlgorithm(optimizerName))
    {
        specs_.approximateSolutions = true;
        specs_.optimizingPaths = true;
        specs_.canReportIntermediateSolutions = true;
        specs_.multithreaded = false;
        specs_.directed = true;
        best_.setCostValue(std::numeric_limits<double>::quiet_NaN());
        declareParams();
        declareOptimizerParams();
        addPlannerProgressProperty("best cost REAL", [this] { return optim::exactString(best_.costValue()); });
        addPlannerProgressProperty("iterations INTEGER", [this] { return std::to_string(iterationCount_.load()); });
        addPlannerProgressProperty("evaluations INTEGER", [this] { return std::to_string(evaluations_.load()); });
    }

    MetaheuristicPlanner::~MetaheuristicPlanner() = default;

    void MetaheuristicPlanner::declareParams()
    {
        // Strict parsing and range checks (ValidatedParam); the suggestion shown by Planner
        // Arena is the accepted range. Limits: see docs/bad-input.md.
        using P = MetaheuristicPlanner;
        const auto minPopulation = std::max<std::uint64_t>(2, algorithm_->minPopulationSize());
        params().add(makeValidatedParam("population_size", this, &P::setPopulationSize, &P::getPopulationSize,
                                        minPopulation, 100000));
        params().add(makeValidatedParam("waypoints", this, &P::setWaypoints, &P::getWaypoints, 1, 1000));
        params().add(
            makeValidatedParam("seed", this, &P::setSeed, &P::getSeed, 0, std::numeric_limits<unsigned long>::max()));
        params().add(makeValidatedParam("threads", this, &P::setThreads, &P::getThreads, 1, 256));
        firstPath_.declareParams(params(), getName());
        runner_.declareParams(params(), getName());
        search_.declareParams(params(), getName());
        refinement_.declareParams(params(), getName());
        routes_.declareParams(params(), getName());
    }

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

    CoPlannerStage &MetaheuristicPlanner::installCoPlanners()
    {
        co_ = std::make_unique<CoPlannerStage>();
        co_->declareParams(params(), getName());
        useRoutes_ = false;
        params().remove("routes");
        params().remove("route_gain");
        params().remove("route_share");
        runner_.settings().roadmapPlanner = "SerialPRMstar";
        refinement_.settings().simplify = false;
        refinement_.settings().tauten = false;
        search_.settings().restartPlanner = true;
        return *co_;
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
        search_.settings().iterations = t;
    }

    void MetaheuristicPlanner::setWaypoints(unsigned int k)
    {
        if (k == 0)
            throw std::invalid_argument(getName() + ": parameter 'waypoints' must be at least 1");
        waypoints_ = k;
    }

    void MetaheuristicPlanner::setWarmStart(const std::string &mode)
    {
        set("warm_start", mode);
    }

    void MetaheuristicPlanner::set(const std::string &param, const std::string &value)
    {
        const auto &all = params().getParams();
        const auto it = all.find(param);
        if (it == all.end())
            throw std::invalid_argument(getName() + ": no parameter '" + param + "'");
        if (it->second->setValue(value))
            return;
        const auto *v = dynamic_cast<const ValidatedParam *>(it->second.get());
        throw std::invalid_argument(v && !v->lastError().empty() ?
                                        v->lastError() :
                                        getName() + ": parameter '" + param + "' refused '" + value + "'");
    }

    void MetaheuristicPlanner::setPathRefiner(std::function<bool(og::PathGeometric &)> refiner)
    {
        if (!refiner)
            refinement_.setRefiner(nullptr);
        else
            refinement_.setRefiner([r = std::move(refiner)](og::PathGeometric &p,
                                                            const ob::PlannerTerminationCondition &) { return r(p); });
    }

    void MetaheuristicPlanner::setWarmStartPath(const og::PathGeometric &path)
    {
        userPath_ = std::make_shared<const og::PathGeometric>(path);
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
        if (opt_ && !best_.has())
            best_.setCostValue(opt_->infiniteCost().value());  // "no solution yet", as RRT* reports it
    }

    void MetaheuristicPlanner::clear()
    {
        Planner::clear();
        ctx_.reset();
        best_.clear();
        best_.setScalarise(nullptr);
        lastApproximate_.reset();
        best_.setCostValue(opt_ ? opt_->infiniteCost().value() : std::numeric_limits<double>::quiet_NaN());
        evaluations_.store(0);
        iterationCount_.store(0);
        usedSeed_ = 0;
        rescue_.clear();
        if (co_)
            co_->clear();
    }

    SearchStage::Stages MetaheuristicPlanner::stages()
    {
        return SearchStage::Stages{firstPath_,
                                   runner_,
                                   rescue_,
                                   co_.get(),
                                   useRoutes_ ? &ctx_->routes : nullptr,
                                   useRoutes_ ? &routes_ : nullptr,
                                   evaluations_};
    }

    ob::PlannerStatus MetaheuristicPlanner::solve(const ob::PlannerTerminationCondition &callerPtc)
    {
        checkValidity();
        // A path that satisfies the objective ends the run wherever it is found, as RRT* and
        // PRM stop there: every stage runs under the caller's ptc joined with "satisfied".
        const ob::PlannerTerminationCondition ptc = ob::plannerOrTerminationCondition(
            callerPtc, ob::PlannerTerminationCondition([this] { return best_.satisfied(); }));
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
            if (ctx_)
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
        best_.bind(this, pdef_, opt_);
        if (!ctx_)
        {
            const auto status = startSearch(ptc, *goal);
            if (status != ob::PlannerStatus::UNKNOWN)
                return status;
        }
        const auto fits = [this](std::size_t k) { return fitsMemoryLimit(k, false); };
        // The final rounding's evaluations are kept back from the search, so that a spent
        // evaluation budget does not leave unrounded a path the rounding would make a solution.
        const std::size_t budget = search_.settings().maxEvaluations;
        const std::size_t reserve = budget > 0 ? refinement_.reserve(*opt_) : 0;
        ctx_->search->setBudget(budget > reserve ? budget - reserve : budget);
        if (search_.run(*ctx_, stages(), ptc, fits) == ob::PlannerStatus::CRASH)
            return ob::PlannerStatus::CRASH;
        ctx_->search->setBudget(budget);
        // The polish runs after the search: under the caller's ptc while it is still false, else
        // within a short grace period, so that solve() keeps its deadline; not at all once the
        // objective is satisfied.
        if (!best_.satisfied())
            polishBest(ptc() ? ob::timedPlannerTerminationCondition(kPolishGrace) : ptc);
        if (coPlannerRounds() > 0)
            OMPL_INFORM("%s: co-planner %s: %u rounds, %.3f s", getName().c_str(), coPlannerUsed().c_str(),
                        coPlannerRounds(), coPlannerSeconds());
        return report(*goal);
    }

    void MetaheuristicPlanner::makeSearch(std::unique_ptr<WaypointProblem> problem)
    {
        ctx_ = std::make_unique<SearchContext>();
        SearchContext &ctx = *ctx_;
        ctx.name = getName();
        ctx.si = si_;
        ctx.opt = opt_;
        ctx.encoder = encoder_;
        ctx.best = &best_;
        ctx.refinement = &refinement_;
        ctx.mode = firstPath_.settings().mode;
        ctx.userPath = userPath_;
        const SearchStage::Settings &s = search_.settings();
        optim::Restarts::Settings rs;
        rs.stagnation = s.restartStagnation;
        rs.margin = s.seedBox;
        rs.window = s.seedWindow;
        rs.block = encoder_->dimension();
        rs.counts = WaypointProblem::feasibleLimit();
        ctx.search =
            std::make_unique<WaypointSearch>(*algorithm_, rs, s.frame == "absolute" ? Frame::Absolute : Frame::Line);
        auto &restarts = ctx.search->restarts();
        restarts.setImprovementCallback(
            [this](const double *x, double value)
            {
                if (!WaypointProblem::isFeasibleFitness(value))
                    return;
                const og::PathGeometric path = ctx_->search->decode(x);
                ctx_->offer(path, ctx_->pathCost(path), Source::Optimizer);
            });
        restarts.setIterationCallback([this](const optim::HistoryEntry &h)
                                      { iterationCount_.fetch_add(h.iteration == 0 ? 0 : 1); });
        restarts.setRestartAllowed([this] { return best_.has(); });
        const bool ascending = problem->ascending();
        ctx.search->setProblem(std::move(problem));
        best_.setScalarise([ascending](const ob::Cost &c) { return ascending ? c.value() : -c.value(); });
        // A co-planner setting: the counted first-path runs plan on the counted objective too.
        runner_.settings().countCosts = co_ && co_->settings().costs;
        // The race's roadmap: the portfolio's roadmap co-planner and the route stage go on with it.
        firstPath_.setAfterRace(
            [this](const PlannerRunner::Runs &runs)
            {
                ctx_->raceRoadmap = runs.roadmap;
                ctx_->raceRoadmapPdef = runs.roadmapPdef;
                if (co_)
                    co_->prepare(*ctx_, runs, runner_.settings().range);
            });
    }

    ob::PlannerStatus MetaheuristicPlanner::startSearch(const ob::PlannerTerminationCondition &ptc,
                                                        const ob::GoalSampleableRegion &goal)
    {
        Endpoints ends;
        const auto status = ends.collect(pis_, si_, goal, ptc, getName());
        if (status != ob::PlannerStatus::UNKNOWN)
            return status;
        for (const auto *s : ends.starts)
            if (goal.isSatisfied(s))
            {
                // Nothing to search: the start is already in the goal region.
                OMPL_INFORM("%s: the start state satisfies the goal; the solution is start -> goal", getName().c_str());
                auto path = std::make_shared<og::PathGeometric>(si_, s, s);
                best_.offer(path, WaypointProblem(si_, opt_, encoder_, s, s, 1).pathCost(*path), Source::Planner);
                return report(goal);
            }
        if (!fitsMemoryLimit(waypoints_))
            return ob::PlannerStatus::ABORT;
        std::unique_ptr<WaypointProblem> problem;
        try
        {
            problem = ends.choose(si_, opt_, encoder_, waypoints_, getName());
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
        makeSearch(std::move(problem));
        ctx_->search->setBudget(search_.settings().maxEvaluations);
        const auto paths = firstPath_.run(*ctx_, runner_, rescue_, ptc);
        if (useRoutes_)
            routes_.run(*ctx_, paths, ctx_->routes, ptc);
        try
        {
            search_.begin(*ctx_, stages(), paths, [this](std::size_t k) { return fitsMemoryLimit(k, false); });
        }
        catch (const std::exception &e)
        {
            OMPL_ERROR("%s: %s", getName().c_str(), e.what());
            ctx_.reset();
            return ob::PlannerStatus::ABORT;
        }
        OMPL_INFORM("%s: searching %zu reals (%s x %zu waypoints), seed %llu", getName().c_str(),
                    ctx_->search->problem().dimension(), encoder_->description().c_str(), ctx_->search->waypoints(),
                    static_cast<unsigned long long>(usedSeed_));
        return ob::PlannerStatus::UNKNOWN;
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

    void MetaheuristicPlanner::polishBest(const ob::PlannerTerminationCondition &ptc)
    {
        if (ptc())
            return;
        ob::Cost cost;
        const auto best = best_.path(&cost);
        if (!best || !ctx_)
            return;
        og::PathGeometric candidate(*best);
        const bool changed = refinement_.finish(*ctx_->search, opt_, candidate, cost, ptc);
        if (changed)
            best_.offer(std::make_shared<og::PathGeometric>(candidate), cost, Source::Refinement);
    }

    ob::PlannerStatus MetaheuristicPlanner::report(const ob::GoalSampleableRegion &goal)
    {
        ob::Cost cost;
        const auto best = best_.path(&cost);
        if (best)
        {
            ob::PlannerSolution sol(std::make_shared<og::PathGeometric>(*best));
            sol.setPlannerName(getName());
            sol.setOptimized(opt_, cost, opt_->isSatisfied(cost));
            // A valid path that breaks a hard limit of the objective is no solution: it is
            // reported as the closest approximation, its difference how far it is from the limits.
            const double broken = objectives::PathObjective::limitViolation(*opt_, *best);
            if (broken > 0)
                sol.setApproximate(broken);
            pdef_->addSolutionPath(sol);
            const auto &r = algorithm_->result();
            OMPL_INFORM("%s: best cost %.6g after %zu evaluations, %zu iterations (%s)", getName().c_str(),
                        cost.value(), evaluations_.load(), r.iterations, optim::toString(r.reason));
            if (broken > 0)
                OMPL_WARN("%s: the best valid path breaks a hard limit of the objective (violation %.3g): an "
                          "approximate solution",
                          getName().c_str(), broken);
            return ob::PlannerStatus(true, broken > 0);
        }
        // When the first-path planners or the rescue took the whole time, the straight line
        // (evaluated before they ran) stands in for the candidate the optimizer did not get to
        // evaluate.
        const auto &r = algorithm_->result();
        const bool plannersRan = rescue_.rounds() > 0 || ctx_->runsPlanners();
        const std::vector<double> candidate = !r.bestPoint.empty() ? r.bestPoint :
                                              plannersRan          ? ctx_->search->straightLine() :
                                                                     std::vector<double>();
        if (candidate.empty())
        {
            OMPL_INFORM("%s: stopped before the first evaluation", getName().c_str());
            return ob::PlannerStatus::TIMEOUT;
        }
        double distance = 0.0;
        auto path = std::make_shared<og::PathGeometric>(
            approximatePath(si_, ctx_->search->decode(candidate.data()), goal, distance));
        lastApproximate_ = path;
        pdef_->addSolutionPath(std::make_shared<og::PathGeometric>(*path), true, distance, getName());
        OMPL_INFORM("%s: no valid path in %zu evaluations; approximate solution %.6g from the goal", getName().c_str(),
                    r.evaluations, distance);
        return ob::PlannerStatus(true, true);
    }

    void MetaheuristicPlanner::getPlannerData(ob::PlannerData &data) const
    {
        Planner::getPlannerData(data);
        std::shared_ptr<og::PathGeometric> path = best_.path();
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
