// mcoa_benchmark: the metaheuristic planners of this library against OMPL's planners, through
// ompl::tools::Benchmark, so that the .log files, the SQLite database (ompl_benchmark_statistics)
// and Planner Arena are the standard ones. See docs/benchmark.md.
//
//   mcoa_benchmark --scenario grid20 --planners MCOA,COA,GWO,RRTstar,PRMstar --runs 30 --time 5
//       --budget paper --seed 1 --out results/grid20   (one line)
//
// Planners are specs NAME[/param=value...] (programs/PlannerSpec.h, the syntax of every
// program); the log names them NAME(param=value,...).
// Per run, after OMPL's own properties, the post-run event adds (raw = the planner's path as
// returned; simplified = a copy simplified by a fresh ompl::geometric::PathSimplifier, the path
// itself is left alone because Request::simplify is off; kept = the simplified copy when
// simplifyMax() calls it valid, it is correct and its cost is not higher, else the raw path: what
// a user keeps who checks simplify()'s answer and the cost), measured by programs::PathMeter:
//   run index, seed, raw/simplified cost (programs::pathCost: the whole-path cost the planners
//   minimise; on the UAV world J1..J4), raw/simplified additive cost (OMPL's sum of motion
//   costs, PathGeometric::cost: what RRT* minimises; on the UAV world J1..J3), length, min clearance (the validity
//   checker's clearance()), turning angle (summed, degrees), waypoints, correct (re-checked by point validity tests
//   every 1e-4 of the space's extent, independent of the planner's motion validator), optimum ratio (worlds that know
//   their optimum: length / exact optimum), evaluations and iterations (metaheuristics), time to
//   first solution.
// Seeding: run r uses seed base + r (ompl::RNG::setSeed and the metaheuristic's own seed), so
// --run-range shards merge into exactly the single-process result for metaheuristics under an
// iteration or evaluation budget. OMPL planners are seeded too, but under a time limit their
// result depends on the machine's speed.
// SIGINT or SIGTERM (Slurm's scancel and time limit): at once, the log (and paths) of the runs
// finished are written, the run in progress is abandoned and not recorded, no database is built,
// exit code 130 (SIGINT) or 143 (SIGTERM); a shard resumed from the log runs only the rest
// (benchmark/cluster/study.py).
#include <boost/program_options.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "ompl_mcoa/planners/PlannerFactory.h"
#include "ompl_mcoa/planners/objectives/PathObjective.h"
#include "ompl_mcoa/programs/BenchmarkLog.h"
#include "ompl_mcoa/programs/Cli.h"
#include "ompl_mcoa/programs/CommandLine.h"
#include "ompl_mcoa/programs/Interrupt.h"
#include "ompl_mcoa/programs/Output.h"
#include "ompl_mcoa/programs/PathMetrics.h"
#include "ompl_mcoa/programs/PlannerBuilder.h"
#include "ompl_mcoa/programs/PlannerSpec.h"
#include "ompl_mcoa/programs/RunRecord.h"
#include "ompl_mcoa/worlds/Scenario.h"

namespace po = boost::program_options;
namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace fs = std::filesystem;
namespace pr = ompl_mcoa::programs;
using pr::PathQuality;

namespace
{
    using Benchmark = ompl::tools::Benchmark;
    using pr::logNumber;

    /// Thrown from the pre-run event on SIGINT. Not a std::runtime_error, which
    /// ompl::tools::Benchmark would catch and log, so it ends Benchmark::benchmark().
    struct Interrupted
    {
    };

    void addQuality(Benchmark::RunProperties &run, const std::string &prefix, const PathQuality &q, bool knowsOptimum)
    {
        run[prefix + " cost REAL"] = logNumber(q.cost);
        run[prefix + " additive cost REAL"] = logNumber(q.additiveCost);
        run[prefix + " length REAL"] = logNumber(q.length);
        run[prefix + " min clearance REAL"] = logNumber(q.clearance);
        run[prefix + " turning angle REAL"] = logNumber(q.turning);
        run[prefix + " waypoints INTEGER"] = std::to_string(q.states);
        run[prefix + " correct BOOLEAN"] = q.correct ? "1" : "0";
        if (knowsOptimum)
            run[prefix + " optimum ratio REAL"] = logNumber(q.ratio);
        run[prefix + " max curvature REAL"] = logNumber(q.maxCurvature);
        run[prefix + " aol REAL"] = logNumber(q.aol);
        if (!q.terms.empty())
        {
            run[prefix + " base cost REAL"] = logNumber(q.baseCost);
            run[prefix + " within limits BOOLEAN"] = q.withinLimits ? "1" : "0";
            for (const auto &[name, value] : q.terms)
                run[prefix + " term " + name + " REAL"] = logNumber(value);
        }
    }

    /// The options as written (converted by readRequest()).
    struct OptionText
    {
        std::string scenarioSpec = "uav", plannersText = "MCOA,COA,RRTstar,PRMstar", budgetText = "paper", out = ".",
                    name, range, warmStart, runsText, timeText, optimumTimeText, populationText, iterationsText,
                    waypointsText, seedText, memoryText, updatesText, objective;
        bool quiet = false, noDb = false, worldRefiner = false;
    };

    /// The command line, checked.
    struct Request
    {
        std::string scenarioSpec, budgetText, out, name;
        std::optional<std::string> objective;
        unsigned runs = 0, first = 0, last = 0;
        double maxTime = 0, memory = 0, updates = 0, optimumSeconds = pr::kDefaultOptimumSeconds;
        std::uint64_t seed = 1;
        std::size_t evalBudget = 0;
        std::vector<pr::PlannerSpec> specs;
        pr::PlannerSettings settings;
        bool shard = false, quiet = false, noDb = false, plot = true;
    };

    po::options_description describeOptions(OptionText &o)
    {
        po::options_description desc("mcoa_benchmark: metaheuristic planners against OMPL's, through "
                                     "ompl::tools::Benchmark\nOptions");
        desc.add_options()("help,h", "this help")("list", "list the planners")(
            "scenario", po::value(&o.scenarioSpec)->default_value("uav"), "uav | grid20 | grid40 | grid60 | FILE")(
            "objective", po::value(&o.objective),
            "whole-path terms added to the world's objective, TERM[/key=value...] joined by '+' (docs/objectives.md), "
            "e.g. turn/limit=45/leg=1/share=0.3; replaces a UAV world file's path_objective")(
            "planners", po::value(&o.plannersText)->default_value("MCOA,COA,RRTstar,PRMstar"),
            "comma-separated planner specs NAME[/param=value...] (docs/planner.md)")(
            "runs", po::value(&o.runsText)->default_value("30"), "runs per planner, 1..100000")(
            "run-range", po::value(&o.range),
            "a:b: only runs a..b-1 (a shard; merge with benchmark/analysis/merge_logs.py)")(
            "time", po::value(&o.timeText)->default_value("5"),
            "time limit per run, seconds, (0, 86400] (every planner)")(
            "optimum-time", po::value(&o.optimumTimeText),
            "grids: seconds, [0, 86400], the world's exact optimum may take (computed once, before the runs, for the "
            "optimum ratio; not part of --time); 0: do not compute it. Default 1")(
            "budget", po::value(&o.budgetText)->default_value("paper"),
            "metaheuristics: paper (population x iterations), evals=N (N evaluations each), or time "
            "(the time limit alone)")("population", po::value(&o.populationText)->default_value("50"),
                                      "metaheuristics: population size")(
            "iterations", po::value(&o.iterationsText)->default_value("1000"),
            "metaheuristics: iterations of the paper budget")("waypoints",
                                                              po::value(&o.waypointsText)->default_value("0"),
                                                              "metaheuristics: waypoints (0: the planner's default)")(
            "warm-start", po::value(&o.warmStart),
            "metaheuristics: off | line | auto | planner (default: the planner's)")(
            "world-refiner", po::bool_switch(&o.worldRefiner),
            "metaheuristics: install the world's path refiner, as mcoa_plan does (default: the planner alone)")(
            "seed", po::value(&o.seedText)->default_value("1"),
            "base seed: run r uses seed + r; seed + runs - 1 must not exceed 4294967295")(
            "memory", po::value(&o.memoryText)->default_value("4096"), "memory limit per run, MB, (0, 1048576]")(
            "progress-interval", po::value(&o.updatesText)->default_value("0.05"),
            "seconds between progress samples, [0.001, 3600]")("name", po::value(&o.name),
                                                               "experiment name (default: SCENARIO-BUDGET)")(
            "out", po::value(&o.out)->default_value("."), "output directory")("no-db", po::bool_switch(&o.noDb),
                                                                              "do not call ompl_benchmark_statistics")(
            "no-plot", "do not ask ompl_benchmark_statistics for its PDF plots")("quiet,q", po::bool_switch(&o.quiet),
                                                                                 "no progress display");
        return desc;
    }

    /// The metaheuristics' settings: population, waypoints, warm start, the budget.
    void readSettings(const OptionText &o, Request &rq)
    {
        pr::PlannerSettings &settings = rq.settings;
        settings.population =
            static_cast<unsigned>(pr::parsePlannerCount("--population", o.populationText, "population_size"));
        const auto paperIterations = pr::parsePlannerCount("--iterations", o.iterationsText, "iterations");
        if (o.waypointsText != "0")
            settings.waypoints =
                static_cast<unsigned>(pr::parsePlannerCount("--waypoints", o.waypointsText, "waypoints"));
        settings.warmStart = o.warmStart;
        settings.worldRefiner = o.worldRefiner;
        settings.paperIterations = paperIterations;
        const auto [a, b] = pr::parseRunRange(o.range, rq.runs);
        rq.first = static_cast<unsigned>(a);
        rq.last = static_cast<unsigned>(b);
        rq.shard = !o.range.empty();  // an explicit range is always a shard (merge_logs.py)

        if (o.budgetText.rfind("evals=", 0) == 0)
            rq.evalBudget = pr::parseInteger("--budget evals", o.budgetText.substr(6), 1, 1000000000000ULL);
        else if (o.budgetText != "paper" && o.budgetText != "time")
            throw pr::BadInput("--budget '" + o.budgetText + "': expected paper, evals=N or time");
        if (o.budgetText == "paper")
        {
            settings.iterations = static_cast<unsigned>(paperIterations);
            settings.schedules = 1;  // the paper's budget: one schedule of T iterations
        }
        settings.evaluationBudget = rq.evalBudget;
    }

    /// Converts the options' text (Cli.h's strict parsers). Throws BadInput.
    Request readRequest(const OptionText &o)
    {
        Request rq;
        rq.scenarioSpec = o.scenarioSpec;
        if (!o.objective.empty())
            rq.objective = o.objective;
        rq.budgetText = o.budgetText;
        rq.out = o.out;
        rq.name = o.name;
        if (rq.name.find('/') != std::string::npos)
            throw pr::BadInput("--name: '" + rq.name + "' is not a file name (no '/'; the files go to --out)");
        rq.quiet = o.quiet;
        rq.noDb = o.noDb;
        rq.runs = static_cast<unsigned>(pr::parseInteger("--runs", o.runsText, 1, 100000));
        rq.maxTime = pr::parseReal("--time", o.timeText, 0.0, pr::kMaxSeconds, true);
        if (!o.optimumTimeText.empty())
            rq.optimumSeconds = pr::parseReal("--optimum-time", o.optimumTimeText, 0.0, pr::kMaxSeconds, false);
        rq.memory = pr::parseReal("--memory", o.memoryText, 0.0, 1048576.0, true);
        rq.updates = pr::parseReal("--progress-interval", o.updatesText, 0.001, 3600.0, false);
        rq.seed = pr::parseInteger("--seed", o.seedText, pr::kMinSeed, pr::kMaxSeed - (rq.runs - 1));
        readSettings(o, rq);
        rq.specs = pr::parsePlannerSpecs(o.plannersText, "--planners");
        return rq;
    }

    /// Reads the command line into \p rq; an exit code when the program is done (--help,
    /// --version, --list, bad input).
    std::optional<int> parseCommandLine(int argc, char **argv, Request &rq)
    {
        OptionText o;
        const po::options_description desc = describeOptions(o);
        try
        {
            po::variables_map vm;
            if (!pr::readCommandLine(
                    argc, argv, desc, vm,
                    "Exit codes: 0 done, 1 failure, 2 bad input, 130 interrupted (SIGINT), 143 terminated (SIGTERM)."))
                return pr::kExitOk;
            if (vm.count("list"))
            {
                for (const auto &p : ompl_mcoa::listPlanners())
                    std::cout << p.name << (p.metaheuristic ? " [metaheuristic]" : "") << ": " << p.description << "\n";
                return pr::kExitOk;
            }
            rq = readRequest(o);
            rq.plot = vm.count("no-plot") == 0;
        }
        catch (const std::exception &e)
        {
            std::cerr << "mcoa_benchmark: " << e.what() << "\n";
            return pr::kExitBadInput;
        }
        return std::nullopt;
    }

    /// The world, its setup and the Benchmark with its planners; stem: the output files' path
    /// without extension.
    struct Experiment
    {
        ompl_mcoa::worlds::ScenarioPtr scenario;
        og::SimpleSetupPtr ss;
        std::unique_ptr<Benchmark> bench;
        std::string name, stem;
    };

    void addExperimentParameters(Benchmark &b, const Request &rq, const ompl_mcoa::worlds::Scenario &scenario,
                                 const std::string &objective)
    {
        b.addExperimentParameter("scenario", "VARCHAR(256)", scenario.name());
        b.addExperimentParameter("scenario_kind", "VARCHAR(16)", scenario.kind());
        b.addExperimentParameter("budget", "VARCHAR(64)", rq.budgetText);
        b.addExperimentParameter("base_seed", "INTEGER", std::to_string(rq.seed));
        b.addExperimentParameter("run_range", "VARCHAR(32)", std::to_string(rq.first) + ":" + std::to_string(rq.last));
        b.addExperimentParameter("runs_total", "INTEGER", std::to_string(rq.runs));
        b.addExperimentParameter("population", "INTEGER", std::to_string(*rq.settings.population));
        b.addExperimentParameter("iterations", "INTEGER", std::to_string(rq.settings.paperIterations));
        b.addExperimentParameter("evaluation_budget", "INTEGER", std::to_string(rq.evalBudget));
        b.addExperimentParameter("optimum", "REAL", logNumber(scenario.optimum()));
        b.addExperimentParameter("cost_shown", "VARCHAR(64)", "raw and simplified (see run properties)");
        // ompl_benchmark_statistics cannot read an empty value: "none" when no term is added.
        b.addExperimentParameter("objective", "VARCHAR(1024)", objective.empty() ? "none" : objective);
    }

    /// Builds the experiment. Throws (bad input: a world, a planner or an output folder).
    Experiment buildExperiment(const Request &rq)
    {
        Experiment ex;
        ompl_mcoa::worlds::ScenarioOptions options;
        options.objective = rq.objective;
        ex.scenario = ompl_mcoa::worlds::makeScenario(rq.scenarioSpec, options);
        ex.scenario->setOptimumTimeLimit(rq.optimumSeconds);
        if (!std::isfinite(ex.scenario->optimum()) && !ex.scenario->optimumNote().empty())
            std::cerr << "mcoa_benchmark: " << ex.scenario->optimumNote()
                      << " (--optimum-time); the runs have no optimum ratio\n";
        ex.ss = ex.scenario->makeSetup();
        ex.ss->getSpaceInformation()->setup();  // Benchmark runs ss->setup() itself
        ex.name = rq.name;
        if (ex.name.empty())
        {
            ex.name = fs::path(ex.scenario->name()).stem().string() + "-" + rq.budgetText;
            ex.name.erase(std::remove(ex.name.begin(), ex.name.end(), '='), ex.name.end());
        }
        ex.bench = std::make_unique<Benchmark>(*ex.ss, ex.name);
        const auto *terms =
            dynamic_cast<const ompl_mcoa::objectives::PathObjective *>(ex.ss->getOptimizationObjective().get());
        addExperimentParameters(*ex.bench, rq, *ex.scenario,
                                terms ? ompl_mcoa::objectives::describeTerms(terms->terms()) : std::string());
        std::vector<std::string> labels;
        for (const auto &spec : rq.specs)
        {
            auto planner = pr::buildPlanner(spec, *ex.scenario, ex.ss->getSpaceInformation(), rq.settings);
            planner->setName(spec.label());
            if (std::find(labels.begin(), labels.end(), spec.label()) != labels.end())
                throw pr::BadInput("planner '" + spec.label() + "' is listed twice");
            labels.push_back(spec.label());
            ex.bench->addPlanner(planner);
        }
        fs::create_directories(rq.out);
        ex.stem = (fs::path(rq.out) / ex.name).string() +
                  (rq.shard ? ".runs" + std::to_string(rq.first) + "-" + std::to_string(rq.last) : "");
        return ex;
    }

    /// The Benchmark's events: seed each run, time its first solution, and record per run the
    /// planner's counters, the raw and simplified path's quality and the path itself (paths).
    class RunRecorder
    {
    public:
        RunRecorder(const Request &rq, const Experiment &ex)
          : rq_(rq), ss_(ex.ss), meter_(ex.scenario, ex.ss), knowsOptimum_(std::isfinite(ex.scenario->optimum()))
        {
            ss_->getProblemDefinition()->setIntermediateSolutionCallback(
                [this](const ob::Planner *, const std::vector<const ob::State *> &, const ob::Cost)
                { firstSolution_.report(); });
            Benchmark &b = *ex.bench;
            b.setPlannerSwitchEvent([this](const ob::PlannerPtr &) { runIndex_ = rq_.first; });
            b.setPreRunEvent([this](const ob::PlannerPtr &p) { preRun(*p); });
            b.setPostRunEvent([this](const ob::PlannerPtr &p, Benchmark::RunProperties &run) { postRun(*p, run); });
        }

        /// One record per finished run: planner, run, exact, and the raw and simplified paths.
        const std::vector<nlohmann::json> &paths() const
        {
            return paths_;
        }
        /// Each run is a unit of \p saver: a stop request during it saves the runs finished.
        void setSaver(pr::SaveOnInterrupt *saver)
        {
            saver_ = saver;
        }

    private:
        void preRun(ob::Planner &p)
        {
            if (pr::interrupted())
                throw Interrupted{};
            pr::seedRun(p, rq_.seed + runIndex_);
            firstSolution_.start();
            if (saver_)
                saver_->beginUnit();
        }

        void postRun(const ob::Planner &p, Benchmark::RunProperties &run)
        {
            if (saver_)
                saver_->endUnit();
            run["run index INTEGER"] = std::to_string(runIndex_);
            run["seed INTEGER"] = std::to_string(rq_.seed + runIndex_);
            pr::recordPlannerRun(p, run);
            const auto pdef = ss_->getProblemDefinition();
            const bool exact = pdef->hasExactSolution();
            nlohmann::json rec{{"planner", p.getName()}, {"run", runIndex_}, {"exact", exact}};
            if (pdef->hasSolution())
                if (const auto path = std::dynamic_pointer_cast<og::PathGeometric>(pdef->getSolutionPath()))
                    recordPath(*path, exact, run, rec);
            const double tf = firstSolution_.seconds();
            double timeToFirst = tf;
            if (std::isnan(tf) && exact)
                // Planners that report no intermediate solutions (PRM*, RRTConnect, ...): the
                // run's time is an upper bound (RRTConnect stops at its first solution).
                timeToFirst = std::stod(run["time REAL"]);
            run["first solution time REAL"] = exact ? logNumber(timeToFirst) : "nan";
            run["first solution reported BOOLEAN"] = std::isnan(tf) ? "0" : "1";
            paths_.push_back(std::move(rec));
            ++runIndex_;
        }

        /// The raw path's quality, and that of a simplified copy (the path is left alone).
        void recordPath(const og::PathGeometric &path, bool exact, Benchmark::RunProperties &run,
                        nlohmann::json &rec) const
        {
            const auto pdef = ss_->getProblemDefinition();
            const auto raw = meter_.measure(path);
            addQuality(run, "raw", raw, knowsOptimum_);
            og::PathGeometric copy(path);
            og::PathSimplifier simplifier(ss_->getSpaceInformation(), pdef->getGoal(),
                                          pdef->getOptimizationObjective());
            const auto s0 = std::chrono::steady_clock::now();
            // simplifyMax says whether the result is valid; OMPL's B-spline smoothing and repair
            // can break a taut path that touches an obstacle's corner, whatever planner made it.
            const bool valid = !exact || simplifier.simplifyMax(copy);
            run["simplify time REAL"] =
                logNumber(std::chrono::duration<double>(std::chrono::steady_clock::now() - s0).count());
            const auto simp = meter_.measure(copy);
            addQuality(run, "simplified", simp, knowsOptimum_);
            // What a user keeps who simplifies, checks simplify()'s answer and compares the costs:
            // the simplified path when it is valid, correct and not worse under the objective the
            // planners are scored on, else the path as the planner returned it.
            run["simplified valid BOOLEAN"] = valid ? "1" : "0";
            addQuality(run, "kept", valid && simp.correct && !(simp.cost > raw.cost) ? simp : raw, knowsOptimum_);
            rec["raw_cost"] = raw.cost;
            rec["raw_length"] = raw.length;
            rec["simplified_cost"] = simp.cost;
            rec["raw"] = raw.world;
            rec["simplified"] = simp.world;
        }

        const Request &rq_;
        og::SimpleSetupPtr ss_;
        const pr::PathMeter meter_;
        const bool knowsOptimum_;
        unsigned runIndex_{0};
        pr::FirstSolutionClock firstSolution_;
        std::vector<nlohmann::json> paths_;
        pr::SaveOnInterrupt *saver_{nullptr};
    };

    /// Runs the benchmark; true when a stop request (SIGINT, SIGTERM) ended it.
    bool runBenchmark(Benchmark &b, const Request &rq)
    {
        Benchmark::Request req(rq.maxTime, rq.memory, rq.last - rq.first, rq.updates, !rq.quiet, false, false);
        bool interrupted = false;
        try
        {
            b.benchmark(req);
        }
        catch (const Interrupted &)
        {
            interrupted = true;
            ompl::msg::restorePreviousOutputHandler();  // Benchmark silenced OMPL's output for the runs
        }
        return interrupted || pr::interrupted();
    }

    /// Writes the world (.world.json), before the runs.
    void writeWorld(const Request &rq, const Experiment &ex)
    {
        const std::string worldFile = (fs::path(rq.out) / (ex.name + ".world.json")).string();
        std::ofstream wj = pr::openOutput(worldFile);
        wj << ex.scenario->describe().dump() << "\n";
        pr::checkWritten(wj, worldFile);
    }

    /// Writes the log (whole or absent, also on SIGKILL: written aside, then renamed) and the
    /// paths (.paths.jsonl); returns the log's name.
    std::string writeRuns(const Experiment &ex, const std::vector<nlohmann::json> &paths)
    {
        const std::string logFile = ex.stem + ".log";
        pr::saveBenchmarkLog(*ex.bench, logFile + ".tmp");
        fs::rename(logFile + ".tmp", logFile);
        const std::string pathsFile = ex.stem + ".paths.jsonl";
        std::ofstream pj = pr::openOutput(pathsFile);
        for (const auto &rec : paths)
            pj << rec.dump() << "\n";
        pr::checkWritten(pj, pathsFile);
        std::cout << "log: " << logFile << std::endl;
        return logFile;
    }

    void reportStop(std::size_t runs)
    {
        std::cerr << "mcoa_benchmark: interrupted (" << pr::interruptSignalName() << "): the log holds the " << runs
                  << " runs finished; a run in progress is not recorded; no database was built" << std::endl;
    }

    /// The Planner Arena database of a whole experiment (not of a shard): exit code 0 either way.
    int buildArenaDatabase(const Request &rq, const Experiment &ex, const std::string &logFile)
    {
        if (rq.shard || rq.noDb)
        {
            if (rq.shard)
                std::cout << "shard " << rq.first << ":" << rq.last
                          << " written; merge the shards with benchmark/analysis/merge_logs.py to build the database\n";
            return pr::kExitOk;
        }
        const std::string &stem = ex.stem;
        const std::string db = stem + ".db";
        switch (pr::buildDatabase(logFile, db, stem + ".statistics.txt", rq.plot))
        {
            case pr::DatabaseResult::kNoTool:
                std::cout << "ompl_benchmark_statistics is not on PATH (Debian package ompl-demos): the database was "
                             "not built; the log is kept: "
                          << logFile << "\n";
                break;
            case pr::DatabaseResult::kToolFailed:
                std::cerr << "mcoa_benchmark: ompl_benchmark_statistics failed (see " << stem
                          << ".statistics.txt); the log is kept\n";
                break;
            case pr::DatabaseResult::kBuilt:
                std::cout << "database: " << db << (rq.plot ? " (plots: " + stem + ".pdf)" : "") << "\n";
                break;
        }
        return pr::kExitOk;
    }
}  // namespace

int main(int argc, char **argv)
{
    // --- parse -------------------------------------------------------------------------------
    Request rq;
    if (const auto done = parseCommandLine(argc, argv, rq))
        return *done;

    // --- build -------------------------------------------------------------------------------
    // The global seed first, before any OMPL random generator exists: the log's "random
    // seed" line then shows it, and everything created from here on is reproducible.
    ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(rq.seed));
    Experiment ex;
    try
    {
        ex = buildExperiment(rq);
    }
    catch (const std::exception &e)
    {
        std::cerr << "mcoa_benchmark: " << e.what() << "\n";
        return pr::kExitBadInput;
    }

    // --- solve, report -----------------------------------------------------------------------
    try
    {
        RunRecorder recorder(rq, ex);
        writeWorld(rq, ex);
        // A stop request saves the runs finished, at once (a run cannot be stopped from here:
        // Benchmark gives the planner its own termination condition).
        pr::SaveOnInterrupt saver(
            [&]
            {
                writeRuns(ex, recorder.paths());
                reportStop(recorder.paths().size());
            });
        recorder.setSaver(&saver);
        const bool interrupted = runBenchmark(*ex.bench, rq);
        saver.finish();
        const std::string logFile = writeRuns(ex, recorder.paths());
        if (interrupted)
        {
            reportStop(recorder.paths().size());
            return pr::interruptExitCode();
        }
        return buildArenaDatabase(rq, ex, logFile);
    }
    catch (const std::exception &e)
    {
        std::cerr << "mcoa_benchmark: " << e.what() << "\n";
        return pr::kExitNoSolution;
    }
}
