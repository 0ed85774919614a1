// mcoa_plan: plan a path in a world with MCOA (or any optimizer of the core, or an OMPL
// planner) and report it as text, JSON (--json) or a picture (--plot). See docs/uav.md.
//
// Exit codes: 0 solved, 1 no solution found (or the plot failed), 2 bad input (unknown
// planner, bad option value, malformed world file), 130 interrupted by SIGINT (the best path
// found so far is reported). With --json, stdout carries exactly one JSON object or nothing;
// every message goes to stderr.
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

#include <boost/program_options.hpp>
#include <nlohmann/json.hpp>
#include <ompl/base/Planner.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "ompl_mcoa/planners/MetaheuristicPlanner.h"
#include "ompl_mcoa/planners/PlannerFactory.h"
#include "ompl_mcoa/programs/Cli.h"
#include "ompl_mcoa/programs/Interrupt.h"
#include "ompl_mcoa/programs/PathMetrics.h"
#include "ompl_mcoa/programs/PlannerBuilder.h"
#include "ompl_mcoa/programs/PlannerSpec.h"
#include "ompl_mcoa/programs/Plot.h"
#include "ompl_mcoa/programs/Revision.h"
#include "ompl_mcoa/programs/Scen.h"
#include "ompl_mcoa/worlds/Scenario.h"

namespace po = boost::program_options;
namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace pr = ompl_mcoa::programs;
using nlohmann::json;

namespace
{
    std::vector<double> parseCoordinates(const std::string &option, const std::string &text)
    {
        std::vector<double> v;
        std::stringstream ss(text);
        for (std::string item; std::getline(ss, item, ',');)
        {
            char *end = nullptr;
            const double x = std::strtod(item.c_str(), &end);
            if (item.empty() || end != item.c_str() + item.size() || !std::isfinite(x))
                throw pr::BadInput("--" + option + ": '" + item + "' is not a finite number (expected x,y[,z])");
            v.push_back(x);
        }
        if (v.size() < 2 || v.size() > 3)
            throw pr::BadInput("--" + option + ": expected 2 or 3 comma-separated numbers, got '" + text + "'");
        return v;
    }

    std::string plannerList()
    {
        std::string s;
        for (const auto &p : ompl_mcoa::listPlanners())
            s += "  " + p.name + std::string(p.name.size() < 16 ? 16 - p.name.size() : 1, ' ') + p.description +
                 (p.metaheuristic ? "" : " [OMPL]") + "\n";
        return s;
    }

    /// The command line, checked.
    struct Request
    {
        pr::PlannerSpec spec;
        pr::PlannerSettings settings;
        std::string scenario, plotFile, scenFile;
        ompl_mcoa::worlds::ScenarioOptions options;
        std::uint64_t seed{1};
        double seconds{10};
        double optimumSeconds{pr::kDefaultOptimumSeconds};
        std::size_t scenCount{0};
        bool json{false};
    };

    /// Evaluations and iterations a planner spent: the metaheuristics count them; for OMPL
    /// planners the motion checks stand for evaluations, and the iterations come from the
    /// planner's progress property when it has one.
    std::pair<std::size_t, std::size_t> effort(const ob::Planner &planner, const ob::SpaceInformation &si)
    {
        if (const auto *mh = dynamic_cast<const ompl_mcoa::MetaheuristicPlanner *>(&planner))
            return {mh->evaluationCount(), mh->iterationCount()};
        const auto mv = si.getMotionValidator();
        std::size_t iterations = 0;
        const auto &props = planner.getPlannerProgressProperties();
        const auto it = props.find("iterations INTEGER");
        if (it != props.end())
            iterations = std::strtoull(it->second().c_str(), nullptr, 10);
        return {mv->getValidMotionCount() + mv->getInvalidMotionCount(), iterations};
    }

    int runScen(const Request &rq)
    {
        const pr::ScenFile scen = pr::readScen(rq.scenFile);
        auto make = [&](const ompl_mcoa::worlds::Scenario &sc, const ob::SpaceInformationPtr &si)
        { return pr::buildPlanner(rq.spec, sc, si, rq.settings); };
        auto print = [&](const pr::ScenResult &r)
        {
            if (rq.json)
                return;
            std::cout << rq.scenFile << ":" << r.query.line << " (" << r.query.startCol << "," << r.query.startRow
                      << ")->(" << r.query.goalCol << "," << r.query.goalRow << "): ";
            if (!r.optimumNote.empty())
                std::cerr << "mcoa_plan: " << rq.scenFile << ":" << r.query.line << ": " << r.optimumNote
                          << " (--optimum-time)\n";
            if (!r.exact)
                std::cout << "no solution\n";
            else
                std::cout << "length " << r.length << ", ratio " << r.length / r.query.octileOptimum
                          << " to the stored octile optimum " << r.query.octileOptimum
                          << " (8-connected, no corner cutting), ratio " << r.length / r.optimum
                          << " to the exact any-angle optimum " << r.optimum << "\n";
        };
        const auto results =
            pr::runScen(scen, make, rq.seconds, rq.scenCount, "", print, pr::interrupted, rq.optimumSeconds);
        auto report = pr::scenReport(scen, results);
        if (pr::interrupted())
            report["interrupted"] = true;
        if (rq.json)
            std::cout << report.dump() << std::endl;
        else
            std::cout << "solved " << report["solved"] << " of " << report["count"]
                      << "; mean ratio to the stored octile optimum (8-connected, no corner cutting) "
                      << report["mean_ratio_octile"] << ", to the exact any-angle optimum " << report["mean_ratio"]
                      << "\n";
        if (pr::interrupted())
            return pr::kExitInterrupted;
        return report["solved"].get<std::size_t>() == results.size() ? pr::kExitOk : pr::kExitNoSolution;
    }
}  // namespace

int main(int argc, char **argv)
{
    std::string optimumTimeText = "1";
    std::string plannerText, seedText, timeText, iterationsText, populationText, waypointsText, startText, goalText,
        scenCountText;
    std::vector<std::string> removedParam;
    bool noRefiner = false;
    Request rq;

    po::options_description opts("mcoa_plan: plan a path with MCOA or another planner.\nOptions");
    opts.add_options()("help,h", "this help")("version", pr::kVersionOptionHelp)(
        "scenario", po::value(&rq.scenario)->default_value("uav"),
        "uav (the paper's world, default), a UAV world file (.yaml/.yml/.json) or another built-in scenario")(
        "planner", po::value(&plannerText)->default_value("MCOA"),
        "NAME[/param=value...]: an optimizer of the core (MCOA, COA, GWO, ...) or an OMPL planner (RRTstar, "
        "PRMstar, InformedRRTstar, BITstar, RRTConnect, ...), with planner parameters by their OMPL names, e.g. "
        "MCOA/opposition=init/warm_start=off or RRTstar/range=5; see --list-planners and docs/planner.md")(
        "seed", po::value(&seedText)->default_value("1"), "random seed (optimizer and OMPL), 1..4294967295")(
        "time", po::value(&timeText)->default_value("1"),
        "time limit in seconds, (0, 86400]: every planner's budget (the optimizers run schedule after schedule "
        "until it, unless --iterations is given)")(
        "optimum-time", po::value(&optimumTimeText),
        "grids: seconds, [0, 86400], the exact optimum may take (computed after planning, reported beside the "
        "path; not part of --time); 0: do not compute it. Default 1")(
        "iterations", po::value(&iterationsText)->default_value("1000"),
        "optimizer iterations T of a schedule; given, a budget: one schedule, then the run ends (within --time)")(
        "population", po::value(&populationText)->default_value("50"), "optimizer population N")(
        "waypoints", po::value(&waypointsText)->default_value("8"), "free waypoints of the optimizers' paths")(
        "start", po::value(&startText), "start x,y[,z] (UAV: z above the terrain; grid: cell c,r)")(
        "goal", po::value(&goalText), "goal x,y[,z]")("json", po::bool_switch(&rq.json),
                                                      "print exactly one JSON object on stdout")(
        "plot", po::value(&rq.plotFile), "write a picture (PNG) of the world, the path and the convergence")(
        "no-world-refiner", po::bool_switch(&noRefiner),
        "do not give the optimizers the world's path refiner (grids: refinement through wall corners)")(
        "list-planners", "list the planners and exit")(
        "scen", po::value(&rq.scenFile),
        "grid: run the planner on every query of a MovingAI .scen file and report per query the length and "
        "its ratio to the file's stored optimum (an 8-connected, no-corner-cutting length) and to the exact "
        "any-angle optimum")("scen-count", po::value(&scenCountText)->default_value("0"),
                             "with --scen: at most this many queries (0: all)");
    po::options_description hidden;
    hidden.add_options()("param", po::value(&removedParam)->composing());
    po::options_description all;
    all.add(opts).add(hidden);

    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);  // OMPL's info messages would go to stdout
    ompl_mcoa::worlds::ScenarioPtr scenario;
    try
    {
        po::variables_map vm;
        po::store(po::parse_command_line(argc, argv, all), vm);
        po::notify(vm);
        if (vm.count("version"))
        {
            std::cout << pr::versionLine("mcoa_plan") << "\n";
            return pr::kExitOk;
        }
        if (vm.count("help"))
        {
            std::cout << opts << "\nExit codes: 0 solved, 1 no solution, 2 bad input, 130 interrupted (SIGINT).\n";
            return pr::kExitOk;
        }
        if (vm.count("list-planners"))
        {
            std::cout << plannerList();
            return pr::kExitOk;
        }
        if (!removedParam.empty())
            throw pr::BadInput("--param is replaced by the planner spec: write --planner NAME/" + removedParam.front() +
                               " (docs/planner.md)");
        rq.seed = pr::parseSeed("--seed", seedText);
        rq.seconds = pr::parseReal("--time", timeText, 0.0, pr::kMaxSeconds, true);
        if (vm.count("optimum-time"))
            rq.optimumSeconds = pr::parseReal("--optimum-time", optimumTimeText, 0.0, pr::kMaxSeconds, false);
        if (!vm["iterations"].defaulted())
        {
            // Given, the iterations are a budget: one schedule, then the run ends.
            rq.settings.iterations =
                static_cast<unsigned>(pr::parsePlannerCount("--iterations", iterationsText, "iterations"));
            rq.settings.schedules = 1;
        }
        rq.settings.population =
            static_cast<unsigned>(pr::parsePlannerCount("--population", populationText, "population_size"));
        rq.settings.waypoints = static_cast<unsigned>(pr::parsePlannerCount("--waypoints", waypointsText, "waypoints"));
        rq.settings.seed = rq.seed;
        rq.settings.worldRefiner = !noRefiner;
        rq.scenCount = pr::parseInteger("--scen-count", scenCountText, 0, 10000000);
        rq.spec = pr::parsePlannerSpec(plannerText);
        if (vm.count("start"))
            rq.options.start = parseCoordinates("start", startText);
        if (vm.count("goal"))
            rq.options.goal = parseCoordinates("goal", goalText);
        if (!rq.plotFile.empty())
        {
            std::ofstream probe(rq.plotFile, std::ios::app);
            if (!probe)
                throw pr::BadInput("--plot: cannot write '" + rq.plotFile + "'");
        }
        ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(rq.seed));
        pr::installInterruptHandler();
        if (!rq.scenFile.empty())
            return runScen(rq);
        scenario = ompl_mcoa::worlds::makeScenario(rq.scenario, rq.options);
    }
    catch (const po::error &e)
    {
        std::cerr << "mcoa_plan: " << e.what() << "\n" << opts;
        return pr::kExitBadInput;
    }
    catch (const std::exception &e)
    {
        std::cerr << "mcoa_plan: " << e.what() << "\n";
        return pr::kExitBadInput;
    }

    // Build.
    og::SimpleSetupPtr ss;
    ob::PlannerPtr planner;
    try
    {
        ss = scenario->makeSetup();
        planner = pr::buildPlanner(rq.spec, *scenario, ss->getSpaceInformation(), rq.settings);
        ss->setPlanner(planner);
        ss->setup();
    }
    catch (const std::exception &e)
    {
        std::cerr << "mcoa_plan: " << e.what() << "\n";
        return pr::kExitBadInput;
    }

    // Solve, recording every improved solution the planner reports (time, cost, evaluations).
    json curve = json::array();
    std::mutex curveMutex;
    const auto t0 = std::chrono::steady_clock::now();
    auto *mh = dynamic_cast<ompl_mcoa::MetaheuristicPlanner *>(planner.get());
    ss->getProblemDefinition()->setIntermediateSolutionCallback(
        [&](const ob::Planner *, const std::vector<const ob::State *> &, const ob::Cost cost)
        {
            const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            std::lock_guard<std::mutex> lk(curveMutex);
            json e = {{"time_s", t}, {"cost", cost.value()}};
            if (mh)
                e["evaluations"] = mh->evaluationCount();
            curve.push_back(e);
        });
    ob::PlannerStatus status;
    try
    {
        status = ss->solve(ob::plannerOrTerminationCondition(ob::timedPlannerTerminationCondition(rq.seconds),
                                                             pr::interruptCondition()));
    }
    catch (const std::exception &e)
    {
        std::cerr << "mcoa_plan: planner failed: " << e.what() << "\n";
        return pr::kExitNoSolution;
    }
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const bool interrupted = pr::interrupted();

    // Report.
    const bool solved =
        status == ob::PlannerStatus::EXACT_SOLUTION || status == ob::PlannerStatus::APPROXIMATE_SOLUTION;
    const bool exact = status == ob::PlannerStatus::EXACT_SOLUTION;
    json out;
    out["planner"] = rq.spec.name;
    out["scenario"] = scenario->name();
    out["seed"] = rq.seed;
    out["solved"] = solved;
    out["exact"] = exact;
    if (interrupted)
        out["interrupted"] = true;
    json wps = json::array();
    double cost = std::numeric_limits<double>::quiet_NaN(), length = cost;
    if (solved && ss->haveSolutionPath())
    {
        const og::PathGeometric &path = ss->getSolutionPath();
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
            wps.push_back(scenario->toWorld(path.getState(static_cast<unsigned>(i))));
        cost = pr::pathCost(ss->getOptimizationObjective(), path);
        length = scenario->pathLength(path);
    }
    out["cost"] = std::isfinite(cost) ? json(cost) : json(nullptr);
    out["length"] = std::isfinite(length) ? json(length) : json(nullptr);
    out["time_s"] = elapsed;
    const auto [evaluations, iterations] = effort(*planner, *ss->getSpaceInformation());
    out["evaluations"] = evaluations;
    out["iterations"] = iterations;
    out["waypoints"] = wps;
    // The optimum is computed now, after planning, within its own limit (--optimum-time).
    scenario->setOptimumTimeLimit(rq.optimumSeconds);
    const double opt = scenario->optimum();
    const std::string optimumNote = scenario->optimumNote();
    if (!std::isnan(opt))
    {
        out["optimum"] = opt;
        out["ratio"] = std::isfinite(length) ? json(length / opt) : json(nullptr);
    }
    else if (!optimumNote.empty())
    {
        out["optimum"] = nullptr;
        out["ratio"] = nullptr;
        out["optimum_note"] = optimumNote;
        std::cerr << "mcoa_plan: " << optimumNote << " (--optimum-time)\n";
    }

    int rc = interrupted ? pr::kExitInterrupted : solved ? pr::kExitOk : pr::kExitNoSolution;
    if (!rq.plotFile.empty())
    {
        json plot = out;
        plot["convergence"] = curve;
        const std::string failure = pr::plotResult(*scenario, plot, rq.plotFile);
        if (!failure.empty())
        {
            std::cerr << "mcoa_plan: plotting failed (" << failure << ")\n";
            if (rc == pr::kExitOk)
                rc = pr::kExitNoSolution;
        }
        else if (!rq.json)
            std::cerr << "mcoa_plan: wrote " << rq.plotFile << "\n";
    }

    if (rq.json)
        std::cout << out.dump() << std::endl;
    else
    {
        std::cout << rq.spec.name << " on " << scenario->name() << " (seed " << rq.seed << "): "
                  << (exact  ? "exact solution" :
                      solved ? "approximate solution" :
                               "no solution")
                  << (interrupted ? " (interrupted: the best path found so far)" : "") << "\n";
        if (solved)
            std::cout << "  cost " << cost << ", length " << length << ", " << wps.size() << " states\n";
        std::cout << "  time " << elapsed << " s, evaluations " << evaluations << ", iterations " << iterations << "\n";
        if (!std::isnan(opt))
            std::cout << "  optimum " << opt << (std::isfinite(length) ? ", ratio " + std::to_string(length / opt) : "")
                      << "\n";
    }
    return rc;
}
