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
// itself is left alone because Request::simplify is off), measured by programs::PathMeter:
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
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include <nlohmann/json.hpp>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "ompl_mcoa/planners/MetaheuristicPlanner.h"
#include "ompl_mcoa/planners/OmplCompat.h"
#include "ompl_mcoa/planners/PlannerFactory.h"
#include "ompl_mcoa/programs/BenchmarkLog.h"
#include "ompl_mcoa/programs/Cli.h"
#include "ompl_mcoa/programs/CommandLine.h"
#include "ompl_mcoa/programs/Interrupt.h"
#include "ompl_mcoa/programs/Output.h"
#include "ompl_mcoa/programs/PathMetrics.h"
#include "ompl_mcoa/programs/PlannerBuilder.h"
#include "ompl_mcoa/programs/PlannerSpec.h"
#include "ompl_mcoa/worlds/Scenario.h"

namespace po = boost::program_options;
namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace fs = std::filesystem;
namespace pr = ompl_mcoa::programs;
using pr::PathQuality;

namespace
{
    constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

    /// Thrown from the pre-run event on SIGINT. Not a std::runtime_error, which
    /// ompl::tools::Benchmark would catch and log, so it ends Benchmark::benchmark().
    struct Interrupted
    {
    };

    std::string num(double v)
    {
        if (std::isnan(v))
            return "nan";
        if (std::isinf(v))
            return v > 0 ? "inf" : "-inf";
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.10g", v);
        return buf;
    }

    void addQuality(ompl::tools::Benchmark::RunProperties &run, const std::string &prefix, const PathQuality &q,
                    bool knowsOptimum)
    {
        run[prefix + " cost REAL"] = num(q.cost);
        run[prefix + " additive cost REAL"] = num(q.additiveCost);
        run[prefix + " length REAL"] = num(q.length);
        run[prefix + " min clearance REAL"] = num(q.clearance);
        run[prefix + " turning angle REAL"] = num(q.turning);
        run[prefix + " waypoints INTEGER"] = std::to_string(q.states);
        run[prefix + " correct BOOLEAN"] = q.correct ? "1" : "0";
        if (knowsOptimum)
            run[prefix + " optimum ratio REAL"] = num(q.ratio);
    }

}  // namespace

int main(int argc, char **argv)
{
    std::string scenarioSpec = "uav", plannersText = "MCOA,COA,RRTstar,PRMstar", budgetText = "paper", out = ".", name,
                range, warmStart, runsText, timeText, optimumTimeText, populationText, iterationsText, waypointsText,
                seedText, memoryText, updatesText;
    bool quiet = false, noDb = false, plot = true, worldRefiner = false;

    po::options_description desc("mcoa_benchmark: metaheuristic planners against OMPL's, through "
                                 "ompl::tools::Benchmark\nOptions");
    desc.add_options()("help,h", "this help")("list", "list the planners")(
        "scenario", po::value(&scenarioSpec)->default_value("uav"), "uav | grid20 | grid40 | grid60 | FILE")(
        "planners", po::value(&plannersText)->default_value("MCOA,COA,RRTstar,PRMstar"),
        "comma-separated planner specs NAME[/param=value...] (docs/planner.md)")(
        "runs", po::value(&runsText)->default_value("30"), "runs per planner, 1..100000")(
        "run-range", po::value(&range), "a:b: only runs a..b-1 (a shard; merge with benchmark/analysis/merge_logs.py)")(
        "time", po::value(&timeText)->default_value("5"), "time limit per run, seconds, (0, 86400] (every planner)")(
        "optimum-time", po::value(&optimumTimeText),
        "grids: seconds, [0, 86400], the world's exact optimum may take (computed once, before the runs, for the "
        "optimum ratio; not part of --time); 0: do not compute it. Default 1")(
        "budget", po::value(&budgetText)->default_value("paper"),
        "metaheuristics: paper (population x iterations), evals=N (N evaluations each), or time "
        "(the time limit alone)")("population", po::value(&populationText)->default_value("50"),
                                  "metaheuristics: population size")(
        "iterations", po::value(&iterationsText)->default_value("1000"),
        "metaheuristics: iterations of the paper budget")("waypoints", po::value(&waypointsText)->default_value("0"),
                                                          "metaheuristics: waypoints (0: the planner's default)")(
        "warm-start", po::value(&warmStart), "metaheuristics: off | line | auto | planner (default: the planner's)")(
        "world-refiner", po::bool_switch(&worldRefiner),
        "metaheuristics: install the world's path refiner, as mcoa_plan does (default: the planner alone)")(
        "seed", po::value(&seedText)->default_value("1"),
        "base seed: run r uses seed + r; seed + runs - 1 must not exceed 4294967295")(
        "memory", po::value(&memoryText)->default_value("4096"), "memory limit per run, MB, (0, 1048576]")(
        "progress-interval", po::value(&updatesText)->default_value("0.05"),
        "seconds between progress samples, [0.001, 3600]")("name", po::value(&name),
                                                           "experiment name (default: SCENARIO-BUDGET)")(
        "out", po::value(&out)->default_value("."), "output directory")("no-db", po::bool_switch(&noDb),
                                                                        "do not call ompl_benchmark_statistics")(
        "no-plot", "do not ask ompl_benchmark_statistics for its PDF plots")("quiet,q", po::bool_switch(&quiet),
                                                                             "no progress display");

    // --- parse -------------------------------------------------------------------------------
    unsigned runs = 0, first = 0, last = 0;
    double maxTime = 0, memory = 0, updates = 0, optimumSeconds = pr::kDefaultOptimumSeconds;
    std::uint64_t seed = 1;
    std::size_t evalBudget = 0;
    std::vector<pr::PlannerSpec> specs;
    pr::PlannerSettings settings;
    bool shard = false;
    try
    {
        po::variables_map vm;
        if (!pr::readCommandLine(
                argc, argv, desc, vm,
                "Exit codes: 0 done, 1 failure, 2 bad input, 130 interrupted (SIGINT), 143 terminated (SIGTERM)."))
            return pr::kExitOk;
        plot = vm.count("no-plot") == 0;
        if (vm.count("list"))
        {
            for (const auto &p : ompl_mcoa::listPlanners())
                std::cout << p.name << (p.metaheuristic ? " [metaheuristic]" : "") << ": " << p.description << "\n";
            return pr::kExitOk;
        }
        runs = static_cast<unsigned>(pr::parseInteger("--runs", runsText, 1, 100000));
        maxTime = pr::parseReal("--time", timeText, 0.0, pr::kMaxSeconds, true);
        if (!optimumTimeText.empty())
            optimumSeconds = pr::parseReal("--optimum-time", optimumTimeText, 0.0, pr::kMaxSeconds, false);
        memory = pr::parseReal("--memory", memoryText, 0.0, 1048576.0, true);
        updates = pr::parseReal("--progress-interval", updatesText, 0.001, 3600.0, false);
        seed = pr::parseInteger("--seed", seedText, pr::kMinSeed, pr::kMaxSeed - (runs - 1));
        settings.population =
            static_cast<unsigned>(pr::parsePlannerCount("--population", populationText, "population_size"));
        const auto paperIterations = pr::parsePlannerCount("--iterations", iterationsText, "iterations");
        if (waypointsText != "0")
            settings.waypoints =
                static_cast<unsigned>(pr::parsePlannerCount("--waypoints", waypointsText, "waypoints"));
        settings.warmStart = warmStart;
        settings.worldRefiner = worldRefiner;
        settings.paperIterations = paperIterations;
        const auto [a, b] = pr::parseRunRange(range, runs);
        first = static_cast<unsigned>(a);
        last = static_cast<unsigned>(b);
        shard = !range.empty();  // an explicit range is always a shard (merge_logs.py)

        if (budgetText.rfind("evals=", 0) == 0)
            evalBudget = pr::parseInteger("--budget evals", budgetText.substr(6), 1, 1000000000000ULL);
        else if (budgetText != "paper" && budgetText != "time")
            throw pr::BadInput("--budget '" + budgetText + "': expected paper, evals=N or time");
        if (budgetText == "paper")
            settings.iterations = static_cast<unsigned>(paperIterations);
        settings.evaluationBudget = evalBudget;
        specs = pr::parsePlannerSpecs(plannersText, "--planners");
    }
    catch (const std::exception &e)
    {
        std::cerr << "mcoa_benchmark: " << e.what() << "\n";
        return pr::kExitBadInput;
    }

    // --- build -------------------------------------------------------------------------------
    // The global seed first, before any OMPL random generator exists: the log's "random
    // seed" line then shows it, and everything created from here on is reproducible.
    ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed));
    ompl_mcoa::worlds::ScenarioPtr scenario;
    og::SimpleSetupPtr ss;
    std::unique_ptr<ompl::tools::Benchmark> bench;
    std::string stem;
    try
    {
        scenario = ompl_mcoa::worlds::makeScenario(scenarioSpec);
        scenario->setOptimumTimeLimit(optimumSeconds);
        if (!std::isfinite(scenario->optimum()) && !scenario->optimumNote().empty())
            std::cerr << "mcoa_benchmark: " << scenario->optimumNote()
                      << " (--optimum-time); the runs have no optimum ratio\n";
        ss = scenario->makeSetup();
        ss->getSpaceInformation()->setup();  // Benchmark runs ss->setup() itself
        if (name.empty())
        {
            name = fs::path(scenario->name()).stem().string() + "-" + budgetText;
            name.erase(std::remove(name.begin(), name.end(), '='), name.end());
        }
        bench = std::make_unique<ompl::tools::Benchmark>(*ss, name);
        ompl::tools::Benchmark &b = *bench;
        b.addExperimentParameter("scenario", "VARCHAR(256)", scenario->name());
        b.addExperimentParameter("scenario_kind", "VARCHAR(16)", scenario->kind());
        b.addExperimentParameter("budget", "VARCHAR(64)", budgetText);
        b.addExperimentParameter("base_seed", "INTEGER", std::to_string(seed));
        b.addExperimentParameter("run_range", "VARCHAR(32)", std::to_string(first) + ":" + std::to_string(last));
        b.addExperimentParameter("runs_total", "INTEGER", std::to_string(runs));
        b.addExperimentParameter("population", "INTEGER", std::to_string(*settings.population));
        b.addExperimentParameter("iterations", "INTEGER", std::to_string(settings.paperIterations));
        b.addExperimentParameter("evaluation_budget", "INTEGER", std::to_string(evalBudget));
        b.addExperimentParameter("optimum", "REAL", num(scenario->optimum()));
        b.addExperimentParameter("cost_shown", "VARCHAR(64)", "raw and simplified (see run properties)");

        std::vector<std::string> labels;
        for (const auto &spec : specs)
        {
            auto planner = pr::buildPlanner(spec, *scenario, ss->getSpaceInformation(), settings);
            planner->setName(spec.label());
            if (std::find(labels.begin(), labels.end(), spec.label()) != labels.end())
                throw pr::BadInput("planner '" + spec.label() + "' is listed twice");
            labels.push_back(spec.label());
            b.addPlanner(planner);
        }
        fs::create_directories(out);
        stem = (fs::path(out) / name).string() +
               (shard ? ".runs" + std::to_string(first) + "-" + std::to_string(last) : "");
    }
    catch (const std::exception &e)
    {
        std::cerr << "mcoa_benchmark: " << e.what() << "\n";
        return pr::kExitBadInput;
    }

    // --- solve -------------------------------------------------------------------------------
    try
    {
        ompl::tools::Benchmark &b = *bench;
        const auto si = ss->getSpaceInformation();
        const bool knowsOptimum = std::isfinite(scenario->optimum());
        // Per-run state shared by the events.
        const pr::PathMeter meter(scenario, ss);
        unsigned runIndex = first;
        auto t0 = std::chrono::steady_clock::now();
        std::atomic<double> firstSolution{kNaN};
        std::atomic<bool> reported{false};
        std::vector<nlohmann::json> paths;

        ss->getProblemDefinition()->setIntermediateSolutionCallback(
            [&](const ob::Planner *, const std::vector<const ob::State *> &, const ob::Cost)
            {
                const double now = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                if (!reported.exchange(true))  // only the first report of a run counts
                    firstSolution.store(now);
            });

        b.setPlannerSwitchEvent([&](const ob::PlannerPtr &) { runIndex = first; });
        // A stop request saves the runs finished, at once (a run cannot be stopped from here:
        // Benchmark gives the planner its own termination condition).
        const std::string logFile = stem + ".log";
        const auto saveRuns = [&]
        {
            pr::saveBenchmarkLog(b, logFile + ".tmp");
            fs::rename(logFile + ".tmp", logFile);  // a log is whole or absent, also on SIGKILL
            const std::string pathsFile = stem + ".paths.jsonl";
            std::ofstream pj = pr::openOutput(pathsFile);
            for (const auto &rec : paths)
                pj << rec.dump() << "\n";
            pr::checkWritten(pj, pathsFile);
            std::cout << "log: " << logFile << std::endl;
        };
        const auto reportStop = [&]
        {
            std::cerr << "mcoa_benchmark: interrupted (" << pr::interruptSignalName() << "): the log holds the "
                      << paths.size() << " runs finished; a run in progress is not recorded; no database was built"
                      << std::endl;
        };
        pr::SaveOnInterrupt stopSaver(
            [&]
            {
                saveRuns();
                reportStop();
            });
        b.setPreRunEvent(
            [&](const ob::PlannerPtr &p)
            {
                if (pr::interrupted())
                    throw Interrupted{};
                const auto s = seed + runIndex;
                const auto level = ompl::msg::getLogLevel();
                ompl::msg::setLogLevel(ompl::msg::LOG_NONE);  // "Random number generation already started..."
                ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(s));
                ompl::msg::setLogLevel(level);
                if (auto *mp = dynamic_cast<ompl_mcoa::MetaheuristicPlanner *>(p.get()))
                    mp->setSeed(s);
                firstSolution.store(kNaN);
                reported.store(false);
                t0 = std::chrono::steady_clock::now();
                stopSaver.beginUnit();
            });
        b.setPostRunEvent(
            [&](const ob::PlannerPtr &p, ompl::tools::Benchmark::RunProperties &run)
            {
                stopSaver.endUnit();
                run["run index INTEGER"] = std::to_string(runIndex);
                run["seed INTEGER"] = std::to_string(seed + runIndex);
                const auto &progress = p->getPlannerProgressProperties();
                if (auto *mp = dynamic_cast<ompl_mcoa::MetaheuristicPlanner *>(p.get()))
                {
                    run["evaluations INTEGER"] = std::to_string(mp->evaluationCount());
                    run["iterations INTEGER"] = std::to_string(mp->optimizer().result().iterations);
                    run["optimizer seed INTEGER"] = std::to_string(mp->usedSeed());
                    run["co_planner rounds INTEGER"] = std::to_string(mp->coPlannerRounds());
                    run["co_planner time REAL"] = num(mp->coPlannerSeconds());
                    // Who made the best path better after the first one (the ablation's parts).
                    for (std::size_t i = 0; i < ompl_mcoa::MetaheuristicPlanner::kSources; ++i)
                    {
                        const auto src = static_cast<ompl_mcoa::MetaheuristicPlanner::Source>(i);
                        run[std::string("gain ") + ompl_mcoa::MetaheuristicPlanner::sourceName(src) + " REAL"] =
                            num(mp->improvementBy(src));
                    }
                }
                else if (run.find("iterations INTEGER") == run.end())
                {
                    const auto it = progress.find("iterations INTEGER");
                    if (it != progress.end())
                        run["iterations INTEGER"] = it->second();
                }
                const auto pdef = ss->getProblemDefinition();
                const bool exact = pdef->hasExactSolution();
                nlohmann::json rec{{"planner", p->getName()}, {"run", runIndex}, {"exact", exact}};
                if (pdef->hasSolution())
                {
                    const auto path = std::dynamic_pointer_cast<og::PathGeometric>(pdef->getSolutionPath());
                    if (path)
                    {
                        const auto raw = meter.measure(*path);
                        addQuality(run, "raw", raw, knowsOptimum);
                        og::PathGeometric copy(*path);
                        og::PathSimplifier simplifier(si, pdef->getGoal(), pdef->getOptimizationObjective());
                        const auto s0 = std::chrono::steady_clock::now();
                        if (exact)
                            simplifier.simplifyMax(copy);
                        run["simplify time REAL"] =
                            num(std::chrono::duration<double>(std::chrono::steady_clock::now() - s0).count());
                        const auto simp = meter.measure(copy);
                        addQuality(run, "simplified", simp, knowsOptimum);
                        rec["raw_cost"] = raw.cost;
                        rec["raw_length"] = raw.length;
                        rec["simplified_cost"] = simp.cost;
                        rec["raw"] = raw.world;
                        rec["simplified"] = simp.world;
                    }
                }
                const double tf = firstSolution.load();
                double timeToFirst = tf;
                if (std::isnan(tf) && exact)
                    // Planners that report no intermediate solutions (PRM*, RRTConnect, ...): the
                    // run's time is an upper bound (RRTConnect stops at its first solution).
                    timeToFirst = std::stod(run["time REAL"]);
                run["first solution time REAL"] = exact ? num(timeToFirst) : "nan";
                run["first solution reported BOOLEAN"] = std::isnan(tf) ? "0" : "1";
                paths.push_back(std::move(rec));
                ++runIndex;
            });

        {
            const std::string worldFile = (fs::path(out) / (name + ".world.json")).string();
            std::ofstream wj = pr::openOutput(worldFile);
            wj << scenario->describe().dump() << "\n";
            pr::checkWritten(wj, worldFile);
        }
        ompl::tools::Benchmark::Request req(maxTime, memory, last - first, updates, !quiet, false, false);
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
        stopSaver.finish();
        interrupted = interrupted || pr::interrupted();

        // --- report ------------------------------------------------------------------------
        saveRuns();
        if (interrupted)
        {
            reportStop();
            return pr::interruptExitCode();
        }

        if (shard || noDb)
        {
            if (shard)
                std::cout << "shard " << first << ":" << last
                          << " written; merge the shards with benchmark/analysis/merge_logs.py to build the database\n";
            return pr::kExitOk;
        }
        const std::string db = stem + ".db";
        switch (pr::buildDatabase(logFile, db, stem + ".statistics.txt", plot))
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
                std::cout << "database: " << db << (plot ? " (plots: " + stem + ".pdf)" : "") << "\n";
                break;
        }
        return pr::kExitOk;
    }
    catch (const std::exception &e)
    {
        std::cerr << "mcoa_benchmark: " << e.what() << "\n";
        return pr::kExitNoSolution;
    }
}
