// mcoa_plan: plan a path in a world with MCOA (or any optimizer of the core, or an OMPL
// planner) and report it as text, JSON (--json) or a picture (--plot). See docs/uav.md.
//
// Exit codes: 0 solved exactly, 1 no solution or an approximate one (or the plot failed), 2
// bad input (unknown planner, bad option value, malformed world file), 130 interrupted by
// SIGINT (the best path found so far is reported). With --json, stdout carries exactly one
// JSON object or nothing; every message goes to stderr.
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <boost/program_options.hpp>
#include <nlohmann/json.hpp>
#include <ompl/base/Planner.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "ompl_mcoa/planners/PlannerFactory.h"
#include "ompl_mcoa/planners/objectives/PathObjective.h"
#include "ompl_mcoa/programs/Cli.h"
#include "ompl_mcoa/programs/Interrupt.h"
#include "ompl_mcoa/programs/PathMetrics.h"
#include "ompl_mcoa/programs/PlannerBuilder.h"
#include "ompl_mcoa/programs/PlannerSpec.h"
#include "ompl_mcoa/programs/Plot.h"
#include "ompl_mcoa/programs/Revision.h"
#include "ompl_mcoa/programs/RunRecord.h"
#include "ompl_mcoa/programs/Scen.h"
#include "ompl_mcoa/worlds/Scenario.h"

namespace po = boost::program_options;
namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace pr = ompl_mcoa::programs;
using nlohmann::json;

namespace
{
    /// What an infinite optimum means: the world knows that no path exists.
    constexpr const char *kNoPath = "no path exists: the goal cannot be reached from the start";

    /// A length over an optimum, or "-" for an optimum of 0 (the start is the goal) or an
    /// infinite one (no path exists): no ratio.
    std::string ratioOf(double length, double optimum)
    {
        const double ratio = pr::lengthRatio(length, optimum);
        std::ostringstream s;
        if (!std::isnan(ratio))
            s << ratio;
        else
            s << "-";
        return s.str();
    }

    /// ", ratio R" of a found path's length (nothing without a path).
    std::string ratioText(double length, double optimum)
    {
        if (!std::isfinite(length))
            return "";
        return ", ratio " + ratioOf(length, optimum) +
               (!(optimum > 0)          ? " (the optimum is 0: the start is the goal)" :
                !std::isfinite(optimum) ? " (" + std::string(kNoPath) + ")" :
                                          "");
    }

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

    int runScenQueries(const Request &rq)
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
                std::cout << "length " << r.length << ", ratio " << ratioOf(r.length, r.query.octileOptimum)
                          << " to the stored octile optimum " << r.query.octileOptimum
                          << " (8-connected, no corner cutting), ratio " << ratioOf(r.length, r.optimum)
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

    /// --scen: every query of a MovingAI .scen file; a file that cannot be read (or another
    /// failure) is bad input, exit code 2.
    int runScen(const Request &rq)
    {
        try
        {
            return runScenQueries(rq);
        }
        catch (const std::exception &e)
        {
            std::cerr << "mcoa_plan: " << e.what() << "\n";
            return pr::kExitBadInput;
        }
    }

    /// The options as written (converted by readRequest()).
    struct OptionText
    {
        std::string optimumTimeText = "1";
        std::string plannerText, seedText, timeText, iterationsText, populationText, waypointsText, startText, goalText,
            scenCountText, objectiveText;
        std::vector<std::string> removedParam;
        bool noRefiner = false;
    };

    po::options_description describeOptions(OptionText &o, Request &rq)
    {
        po::options_description opts("mcoa_plan: plan a path with MCOA or another planner.\nOptions");
        opts.add_options()("help,h", "this help")("version", pr::kVersionOptionHelp)(
            "scenario", po::value(&rq.scenario)->default_value("uav"),
            "uav (the paper's world, default), a UAV world file (.yaml/.yml/.json) or another built-in scenario")(
            "objective", po::value(&o.objectiveText),
            "whole-path terms added to the world's objective, TERM[/key=value...] joined by '+' (docs/objectives.md), "
            "e.g. turn/limit=45/leg=1/share=0.3+curvature/radius=2/hard; a path that breaks a hard limit is no "
            "solution (exit code 1)")(
            "planner", po::value(&o.plannerText)->default_value("MCOA"),
            "NAME[/param=value...]: an optimizer of the core (MCOA, COA, GWO, ...) or an OMPL planner (RRTstar, "
            "PRMstar, InformedRRTstar, BITstar, RRTConnect, ...), with planner parameters by their OMPL names, e.g. "
            "MCOA/opposition=init/warm_start=off or RRTstar/range=5; see --list-planners and docs/planner.md")(
            "seed", po::value(&o.seedText)->default_value("1"), "random seed (optimizer and OMPL), 1..4294967295")(
            "time", po::value(&o.timeText)->default_value("1"),
            "time limit in seconds, (0, 86400]: every planner's budget (the optimizers run schedule after "
            "schedule until it, unless --iterations is given)")(
            "optimum-time", po::value(&o.optimumTimeText),
            "grids: seconds, [0, 86400], the exact optimum may take (computed after planning, reported beside the "
            "path; not part of --time); 0: do not compute it. Default 1")(
            "iterations", po::value(&o.iterationsText)->default_value("1000"),
            "optimizer iterations T of a schedule; given, a budget: one schedule, then the run ends (within --time)")(
            "population", po::value(&o.populationText)->default_value("50"), "optimizer population N")(
            "waypoints", po::value(&o.waypointsText)->default_value("8"), "free waypoints of the optimizers' paths")(
            "start", po::value(&o.startText), "start x,y[,z] (UAV: z above the terrain; grid: cell c,r)")(
            "goal", po::value(&o.goalText), "goal x,y[,z]")("json", po::bool_switch(&rq.json),
                                                            "print exactly one JSON object on stdout")(
            "plot", po::value(&rq.plotFile),
            "write a picture (.png, .pdf or .svg) of the world, the path and the convergence")(
            "no-world-refiner", po::bool_switch(&o.noRefiner),
            "do not give the optimizers the world's path refiner (grids: refinement through wall corners)")(
            "list-planners", "list the planners and exit")(
            "scen", po::value(&rq.scenFile),
            "grid: run the planner on every query of a MovingAI .scen file and report per query the length and "
            "its ratio to the file's stored optimum (an 8-connected, no-corner-cutting length) and to the exact "
            "any-angle optimum")("scen-count", po::value(&o.scenCountText)->default_value("0"),
                                 "with --scen: at most this many queries (0: all)");
        return opts;
    }

    /// Converts the options' text (Cli.h's strict parsers) into \p rq. Throws BadInput.
    void readRequest(const OptionText &o, const po::variables_map &vm, Request &rq)
    {
        if (!o.removedParam.empty())
            throw pr::BadInput("--param is replaced by the planner spec: write --planner NAME/" +
                               o.removedParam.front() + " (docs/planner.md)");
        rq.seed = pr::parseSeed("--seed", o.seedText);
        rq.seconds = pr::parseReal("--time", o.timeText, 0.0, pr::kMaxSeconds, true);
        if (vm.count("optimum-time"))
            rq.optimumSeconds = pr::parseReal("--optimum-time", o.optimumTimeText, 0.0, pr::kMaxSeconds, false);
        if (!vm["iterations"].defaulted())
        {
            // Given, the iterations are a budget: one schedule, then the run ends.
            rq.settings.iterations =
                static_cast<unsigned>(pr::parsePlannerCount("--iterations", o.iterationsText, "iterations"));
            rq.settings.schedules = 1;
        }
        rq.settings.population =
            static_cast<unsigned>(pr::parsePlannerCount("--population", o.populationText, "population_size"));
        rq.settings.waypoints =
            static_cast<unsigned>(pr::parsePlannerCount("--waypoints", o.waypointsText, "waypoints"));
        rq.settings.seed = rq.seed;
        rq.settings.worldRefiner = !o.noRefiner;
        rq.scenCount = pr::parseInteger("--scen-count", o.scenCountText, 0, 10000000);
        rq.spec = pr::parsePlannerSpec(o.plannerText);
        if (rq.settings.iterations)
            pr::refuseForOmplPlanner(rq.spec, "--iterations", "--time");
        if (vm.count("objective"))
            rq.options.objective = o.objectiveText;
        if (vm.count("start"))
            rq.options.start = parseCoordinates("start", o.startText);
        if (vm.count("goal"))
            rq.options.goal = parseCoordinates("goal", o.goalText);
        if (!rq.plotFile.empty())
        {
            if (const std::string problem = pr::pictureNameProblem(rq.plotFile); !problem.empty())
                throw pr::BadInput("--plot: " + problem);
            std::ofstream probe(rq.plotFile, std::ios::app);
            if (!probe)
                throw pr::BadInput("--plot: cannot write '" + rq.plotFile + "'");
        }
    }

    /// Reads the command line into \p rq; an exit code when the program is done (--help,
    /// --version, --list-planners, bad input).
    std::optional<int> parseCommandLine(int argc, char **argv, Request &rq)
    {
        OptionText o;
        const po::options_description opts = describeOptions(o, rq);
        po::options_description hidden;
        hidden.add_options()("param", po::value(&o.removedParam)->composing());
        po::options_description all;
        all.add(opts).add(hidden);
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
            readRequest(o, vm, rq);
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
        return std::nullopt;
    }

    /// One planning run: the world, its setup, the planner, and what the run gave.
    struct Planning
    {
        ompl_mcoa::worlds::ScenarioPtr scenario;
        og::SimpleSetupPtr ss;
        ob::PlannerPtr planner;
        ob::PlannerStatus status;
        double elapsed{0};
        bool interrupted{false};
        json curve = json::array();  ///< every improved solution: time, cost, evaluations
    };

    /// Builds the world and the planner; exit code 2 (bad input) when either is refused.
    std::optional<int> build(const Request &rq, Planning &run)
    {
        try
        {
            run.scenario = ompl_mcoa::worlds::makeScenario(rq.scenario, rq.options);
            run.ss = run.scenario->makeSetup();
            run.planner = pr::buildPlanner(rq.spec, *run.scenario, run.ss->getSpaceInformation(), rq.settings);
            run.ss->setPlanner(run.planner);
            run.ss->setup();
        }
        catch (const std::exception &e)
        {
            std::cerr << "mcoa_plan: " << e.what() << "\n";
            return pr::kExitBadInput;
        }
        return std::nullopt;
    }

    /// Solves, recording every improved solution the planner reports (time, cost, evaluations);
    /// exit code 1 when the planner throws.
    std::optional<int> solve(const Request &rq, Planning &run)
    {
        std::mutex curveMutex;
        const auto t0 = std::chrono::steady_clock::now();
        const ob::Planner &planner = *run.planner;
        run.ss->getProblemDefinition()->setIntermediateSolutionCallback(
            [&](const ob::Planner *, const std::vector<const ob::State *> &, const ob::Cost cost)
            {
                const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                std::lock_guard<std::mutex> lk(curveMutex);
                json e = {{"time_s", t}, {"cost", cost.value()}};
                if (const auto evaluations = pr::evaluationsSoFar(planner))
                    e["evaluations"] = *evaluations;
                run.curve.push_back(e);
            });
        try
        {
            run.status = run.ss->solve(ob::plannerOrTerminationCondition(
                ob::timedPlannerTerminationCondition(rq.seconds), pr::interruptCondition()));
        }
        catch (const std::exception &e)
        {
            std::cerr << "mcoa_plan: planner failed: " << e.what() << "\n";
            return pr::kExitNoSolution;
        }
        run.elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        run.interrupted = pr::interrupted();
        return std::nullopt;
    }

    /// What the report shows of a run: the JSON object, and the figures the text shows.
    struct Result
    {
        bool solved{false}, exact{false}, withinLimits{true};
        double cost{std::numeric_limits<double>::quiet_NaN()}, length{cost}, optimum{cost};
        std::size_t states{0};
        pr::PlannerEffort effort;
        json out;
    };

    /// A PathObjective's terms, base cost and hard limits (docs/objectives.md); a path that
    /// breaks a hard limit is no solution.
    void addTerms(const Planning &run, const og::PathGeometric &path, Result &r)
    {
        const auto *po =
            dynamic_cast<const ompl_mcoa::objectives::PathObjective *>(run.ss->getOptimizationObjective().get());
        if (!po)
            return;
        const auto e = po->evaluate(path);
        json terms = json::object();
        for (std::size_t k = 0; k < po->terms().size(); ++k)
            terms[ompl_mcoa::objectives::termName(po->terms()[k].kind)] = e.values[k];
        r.out["objective"] = ompl_mcoa::objectives::describeTerms(po->terms());
        r.out["base_cost"] = e.base;
        r.out["terms"] = terms;
        r.out["within_limits"] = e.withinLimits;
        r.withinLimits = e.withinLimits;
    }

    Result describe(const Request &rq, const Planning &run)
    {
        Result r;
        r.solved =
            run.status == ob::PlannerStatus::EXACT_SOLUTION || run.status == ob::PlannerStatus::APPROXIMATE_SOLUTION;
        r.exact = run.status == ob::PlannerStatus::EXACT_SOLUTION;
        json &out = r.out;
        out["planner"] = rq.spec.name;
        out["scenario"] = run.scenario->name();
        out["seed"] = rq.seed;
        out["solved"] = r.solved;
        out["exact"] = r.exact;
        if (run.interrupted)
            out["interrupted"] = true;
        json wps = json::array();
        if (r.solved && run.ss->haveSolutionPath())
        {
            const og::PathGeometric &path = run.ss->getSolutionPath();
            for (std::size_t i = 0; i < path.getStateCount(); ++i)
                wps.push_back(run.scenario->toWorld(path.getState(static_cast<unsigned>(i))));
            r.cost = pr::pathCost(run.ss->getOptimizationObjective(), path);
            r.length = run.scenario->pathLength(path);
            addTerms(run, path, r);
        }
        r.states = wps.size();
        out["cost"] = std::isfinite(r.cost) ? json(r.cost) : json(nullptr);
        out["length"] = std::isfinite(r.length) ? json(r.length) : json(nullptr);
        out["time_s"] = run.elapsed;
        r.effort = pr::plannerEffort(*run.planner, *run.ss->getSpaceInformation());
        out["evaluations"] = r.effort.evaluations;
        out["iterations"] = r.effort.iterations;
        out["waypoints"] = wps;
        return r;
    }

    /// The world's optimum, computed now, after planning, within its own limit (--optimum-time).
    void addOptimum(const Request &rq, ompl_mcoa::worlds::Scenario &scenario, Result &r)
    {
        scenario.setOptimumTimeLimit(rq.optimumSeconds);
        r.optimum = scenario.optimum();
        const std::string optimumNote = scenario.optimumNote();
        if (!std::isnan(r.optimum))
        {
            r.out["optimum"] = r.optimum;
            const double ratio = pr::lengthRatio(r.length, r.optimum);
            r.out["ratio"] = std::isfinite(ratio) ? json(ratio) : json(nullptr);
            if (std::isinf(r.optimum))
                r.out["optimum_note"] = kNoPath;
        }
        else if (!optimumNote.empty())
        {
            r.out["optimum"] = nullptr;
            r.out["ratio"] = nullptr;
            r.out["optimum_note"] = optimumNote;
            std::cerr << "mcoa_plan: " << optimumNote << " (--optimum-time)\n";
        }
    }

    /// --plot: the picture of the world, the path and the convergence; a failure turns exit
    /// code 0 into 1.
    int plot(const Request &rq, const Planning &run, const Result &r, int rc)
    {
        json picture = r.out;
        picture["convergence"] = run.curve;
        const std::string failure = pr::plotResult(*run.scenario, picture, rq.plotFile);
        if (!failure.empty())
        {
            std::cerr << "mcoa_plan: plotting failed (" << failure << ")\n";
            if (rc == pr::kExitOk)
                rc = pr::kExitNoSolution;
        }
        else if (!rq.json)
            std::cerr << "mcoa_plan: wrote " << rq.plotFile << "\n";
        return rc;
    }

    void printText(const Request &rq, const Planning &run, const Result &r)
    {
        std::cout << rq.spec.name << " on " << run.scenario->name() << " (seed " << rq.seed << "): "
                  << (r.exact  ? "exact solution" :
                      r.solved ? "approximate solution" :
                                 "no solution")
                  << (run.interrupted ? " (interrupted: the best path found so far)" : "") << "\n";
        if (r.solved)
            std::cout << "  cost " << r.cost << ", length " << r.length << ", " << r.states << " states\n";
        if (r.out.contains("terms"))
        {
            std::cout << "  objective " << r.out["objective"].get<std::string>() << ": base cost "
                      << r.out["base_cost"];
            for (const auto &[name, value] : r.out["terms"].items())
                std::cout << ", " << name << " " << value;
            std::cout << (r.withinLimits ? "" : "; breaks a hard limit: no solution") << "\n";
        }
        std::cout << "  time " << run.elapsed << " s, evaluations " << r.effort.evaluations << ", iterations "
                  << r.effort.iterations << "\n";
        if (!std::isnan(r.optimum))
            std::cout << "  optimum " << r.optimum << ratioText(r.length, r.optimum) << "\n";
    }

    /// Reports the run (JSON or text, and the picture); returns the exit code.
    int report(const Request &rq, const Planning &run)
    {
        Result r = describe(rq, run);
        addOptimum(rq, *run.scenario, r);
        // An approximate solution does not reach the goal (or breaks a hard limit): no solution,
        // as a .scen query counts it; its path is reported all the same.
        int rc = run.interrupted ? pr::kExitInterrupted : r.exact && r.withinLimits ? pr::kExitOk : pr::kExitNoSolution;
        if (!rq.plotFile.empty())
            rc = plot(rq, run, r, rc);
        if (rq.json)
            std::cout << r.out.dump() << std::endl;
        else
            printText(rq, run, r);
        return rc;
    }
}  // namespace

int main(int argc, char **argv)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);  // OMPL's info messages would go to stdout
    Request rq;
    if (const auto done = parseCommandLine(argc, argv, rq))
        return *done;
    ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(rq.seed));
    pr::installInterruptHandler();
    if (!rq.scenFile.empty())
        return runScen(rq);
    Planning run;
    if (const auto refused = build(rq, run))
        return *refused;
    if (const auto failed = solve(rq, run))
        return *failed;
    return report(rq, run);
}
