// mcoa_plan: plan a path in a world with MCOA (or any optimizer of the core, or an OMPL
// planner) and report it as text, JSON (--json) or a picture (--plot). See docs/uav.md.
//
// Exit codes: 0 solved, 1 no solution found (or the plot failed), 2 bad input (unknown
// planner, bad option value, malformed world file). With --json, stdout carries exactly one
// JSON object or nothing; every message goes to stderr.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include <boost/program_options.hpp>
#include <nlohmann/json.hpp>
#include <ompl/base/Planner.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "ompl_mcoa/planners/MetaheuristicPlanner.h"
#include "ompl_mcoa/planners/PathCostObjective.h"
#include "ompl_mcoa/planners/PlannerFactory.h"
#include "ompl_mcoa/worlds/Scenario.h"
#include "ompl_mcoa/worlds/grid/Scen.h"

#ifndef OMPL_MCOA_PLOT_DIR
#define OMPL_MCOA_PLOT_DIR "scripts/plot"
#endif

namespace po = boost::program_options;
namespace ob = ompl::base;
namespace og = ompl::geometric;
using nlohmann::json;

namespace
{
    struct BadInput : std::runtime_error
    {
        using std::runtime_error::runtime_error;
    };

    std::vector<double> parseCoordinates(const std::string &option, const std::string &text)
    {
        std::vector<double> v;
        std::stringstream ss(text);
        std::string item;
        while (std::getline(ss, item, ','))
        {
            std::size_t used = 0;
            double x;
            try
            {
                x = std::stod(item, &used);
            }
            catch (const std::exception &)
            {
                throw BadInput("--" + option + ": '" + item + "' is not a number (expected x,y[,z])");
            }
            if (used != item.size() || !std::isfinite(x))
                throw BadInput("--" + option + ": '" + item + "' is not a finite number (expected x,y[,z])");
            v.push_back(x);
        }
        if (v.size() < 2 || v.size() > 3)
            throw BadInput("--" + option + ": expected 2 or 3 comma-separated numbers, got '" + text + "'");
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

    /// Runs /usr/bin/python3 script in out; returns its exit status.
    int runPlotScript(const std::string &script, const std::string &in, const std::string &out)
    {
        const pid_t pid = fork();
        if (pid < 0)
            return -1;
        if (pid == 0)
        {
            // The child must not write to our stdout (the JSON): send its output to stderr.
            dup2(2, 1);
            execl("/usr/bin/python3", "python3", script.c_str(), in.c_str(), out.c_str(), static_cast<char *>(nullptr));
            _exit(127);
        }
        int status = 0;
        if (waitpid(pid, &status, 0) < 0)
            return -1;
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }
}  // namespace

int main(int argc, char **argv)
{
    std::string scenarioSpec, plannerName, plotFile, startText, goalText;
    unsigned long long seed = 1;
    double timeLimit = 10;
    unsigned iterations = 1000, population = 50, waypoints = 8;
    bool jsonOut = false;
    std::string scenFile;      // grid: MovingAI .scen mode
    std::vector<std::string> plannerParams;  // --param name=value
    bool noRefiner = false;
    unsigned scenCount = 0;

    po::options_description opts("mcoa_plan: plan a path with MCOA or another planner.\nOptions");
    opts.add_options()("help,h", "this help")
        ("scenario", po::value(&scenarioSpec)->default_value("uav"),
         "uav (the paper's world, default), a UAV world file (.yaml/.yml/.json) or another built-in scenario")
        ("planner", po::value(&plannerName)->default_value("MCOA"),
         "an optimizer of the core (MCOA, COA, GWO, ...) or an OMPL planner (RRTstar, PRMstar, InformedRRTstar, "
         "BITstar, RRTConnect, ...); see --list-planners")
        ("seed", po::value(&seed)->default_value(1), "random seed (optimizer and OMPL)")
        ("time", po::value(&timeLimit)->default_value(10.0),
         "time limit in seconds (the budget of OMPL planners; a cap for the optimizers)")
        ("iterations", po::value(&iterations)->default_value(1000), "optimizer iterations T")
        ("population", po::value(&population)->default_value(50), "optimizer population N")
        ("waypoints", po::value(&waypoints)->default_value(8), "free waypoints of the optimizers' paths")
        ("start", po::value(&startText), "start x,y[,z] (UAV: z above the terrain; grid: cell c,r)")
        ("goal", po::value(&goalText), "goal x,y[,z]")
        ("json", po::bool_switch(&jsonOut), "print exactly one JSON object on stdout")
        ("plot", po::value(&plotFile), "write a picture (PNG) of the world, the path and the convergence")
        ("param", po::value(&plannerParams)->composing(),
         "NAME=VALUE: set a planner parameter by its OMPL name (repeatable), e.g. warm_start=off, "
         "range=5 for RRT*, opposition=init for MCOA")
        ("no-world-refiner", po::bool_switch(&noRefiner),
         "do not give the optimizers the world's path refiner (grids: refinement through wall corners)")
        ("list-planners", "list the planners and exit")
        ("scen", po::value(&scenFile),
         "grid: run the planner on every query of a MovingAI .scen file and report per query the length and "
         "its ratio to the file's stored optimum (an 8-connected, no-corner-cutting length) and to the exact "
         "any-angle optimum")
        ("scen-count", po::value(&scenCount)->default_value(0), "with --scen: at most this many queries (0: all)");

    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);  // OMPL's info messages would go to stdout
    ompl_mcoa::worlds::ScenarioPtr scenario;
    ob::PlannerPtr planner;
    std::string canonical;
    po::variables_map vm;
    try
    {
        po::store(po::parse_command_line(argc, argv, opts), vm);
        po::notify(vm);
        if (vm.count("help"))
        {
            std::cout << opts << "\nExit codes: 0 solved, 1 no solution, 2 bad input.\n";
            return 0;
        }
        if (vm.count("list-planners"))
        {
            std::cout << plannerList();
            return 0;
        }
        if (!(timeLimit > 0) || !std::isfinite(timeLimit))
            throw BadInput("--time must be a positive number of seconds");
        if (population < 1)
            throw BadInput("--population must be at least 1");
        if (waypoints < 1)
            throw BadInput("--waypoints must be at least 1");
        canonical = ompl_mcoa::canonicalPlannerName(plannerName);
        if (canonical.empty())
            throw BadInput("unknown planner '" + plannerName + "'; valid planners:\n" + plannerList());
        ompl_mcoa::worlds::ScenarioOptions so;
        if (vm.count("start"))
            so.start = parseCoordinates("start", startText);
        if (vm.count("goal"))
            so.goal = parseCoordinates("goal", goalText);
        if (!plotFile.empty())
        {
            std::ofstream probe(plotFile, std::ios::app);
            if (!probe)
                throw BadInput("--plot: cannot write '" + plotFile + "'");
        }
        ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed));
        if (!scenFile.empty())
        {
            // MovingAI .scen mode (grid world, docs/grid.md): each query with a fresh planner.
            namespace grid = ompl_mcoa::worlds::grid;
            const grid::ScenFile scen = grid::readScen(scenFile);
            auto make = [&](const ob::SpaceInformationPtr &si) {
                auto p = ompl_mcoa::makePlanner(canonical, si);
                if (auto *m = dynamic_cast<ompl_mcoa::MetaheuristicPlanner *>(p.get()))
                {
                    m->setPopulationSize(population);
                    m->setIterations(iterations);
                    m->setWaypoints(waypoints);
                    m->setSeed(static_cast<unsigned long>(seed));
                }
                return p;
            };
            auto print = [&](const grid::ScenResult &r) {
                if (jsonOut)
                    return;
                std::cout << scenFile << ":" << r.query.line << " (" << r.query.startCol << "," << r.query.startRow
                          << ")->(" << r.query.goalCol << "," << r.query.goalRow << "): ";
                if (!r.exact)
                    std::cout << "no solution\n";
                else
                    std::cout << "length " << r.length << ", ratio " << r.length / r.query.octileOptimum
                              << " to the stored octile optimum " << r.query.octileOptimum
                              << " (8-connected, no corner cutting), ratio " << r.length / r.optimum
                              << " to the exact any-angle optimum " << r.optimum << "\n";
            };
            const auto results = grid::runScen(scen, make, timeLimit, scenCount, "", print);
            const auto report = grid::scenReport(scen, results);
            if (jsonOut)
                std::cout << report.dump() << std::endl;
            else
                std::cout << "solved " << report["solved"] << " of " << report["count"]
                          << "; mean ratio to the stored octile optimum (8-connected, no corner cutting) "
                          << report["mean_ratio_octile"] << ", to the exact any-angle optimum "
                          << report["mean_ratio"] << "\n";
            return report["solved"].get<std::size_t>() == results.size() ? 0 : 1;
        }
        scenario = ompl_mcoa::worlds::makeScenario(scenarioSpec, so);
    }
    catch (const po::error &e)
    {
        std::cerr << "mcoa_plan: " << e.what() << "\n" << opts;
        return 2;
    }
    catch (const std::exception &e)
    {
        std::cerr << "mcoa_plan: " << e.what() << "\n";
        return 2;
    }

    og::SimpleSetupPtr ss;
    try
    {
        ss = scenario->makeSetup();
        planner = ompl_mcoa::makePlanner(canonical, ss->getSpaceInformation());
        if (auto *mh = dynamic_cast<ompl_mcoa::MetaheuristicPlanner *>(planner.get()))
        {
            mh->setPopulationSize(population);
            mh->setIterations(iterations);
            mh->setWaypoints(waypoints);
            mh->setSeed(static_cast<unsigned long>(seed));
            if (auto refiner = noRefiner ? nullptr : scenario->pathRefiner())
                mh->setPathRefiner(std::move(refiner));
        }
        for (const auto &kv : plannerParams)
        {
            const auto eq = kv.find('=');
            if (eq == std::string::npos || eq == 0)
                throw std::invalid_argument("--param '" + kv + "': expected NAME=VALUE");
            const std::string name = kv.substr(0, eq), value = kv.substr(eq + 1);
            if (!planner->params().hasParam(name))
            {
                std::string known;
                for (const auto &p : planner->params().getParams())
                    known += (known.empty() ? "" : ", ") + p.first;
                throw std::invalid_argument("--param: " + planner->getName() + " has no parameter '" + name +
                                            "' (it has: " + known + ")");
            }
            bool ok = false;
            try
            {
                ok = planner->params().setParam(name, value);
            }
            catch (const std::exception &e)
            {
                throw std::invalid_argument("--param " + name + ": " + e.what());
            }
            if (!ok)
                throw std::invalid_argument("--param " + name + ": invalid value '" + value + "'");
        }
        ss->setPlanner(planner);
        ss->setup();
    }
    catch (const std::exception &e)
    {
        std::cerr << "mcoa_plan: " << e.what() << "\n";
        return 2;
    }

    // Convergence: every improved solution the planner reports (time, cost, evaluations).
    json curve = json::array();
    std::mutex curveMutex;
    const auto t0 = std::chrono::steady_clock::now();
    auto *mh = dynamic_cast<ompl_mcoa::MetaheuristicPlanner *>(planner.get());
    ss->getProblemDefinition()->setIntermediateSolutionCallback(
        [&](const ob::Planner *, const std::vector<const ob::State *> &, const ob::Cost cost) {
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
        status = ss->solve(timeLimit);
    }
    catch (const std::exception &e)
    {
        std::cerr << "mcoa_plan: planner failed: " << e.what() << "\n";
        return 1;
    }
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    const bool solved = status == ob::PlannerStatus::EXACT_SOLUTION || status == ob::PlannerStatus::APPROXIMATE_SOLUTION;
    const bool exact = status == ob::PlannerStatus::EXACT_SOLUTION;
    json out;
    out["planner"] = canonical;
    out["scenario"] = scenario->name();
    out["seed"] = seed;
    out["solved"] = solved;
    out["exact"] = exact;
    json wps = json::array();
    double cost = std::numeric_limits<double>::quiet_NaN(), length = cost;
    if (solved && ss->haveSolutionPath())
    {
        const og::PathGeometric &path = ss->getSolutionPath();
        std::vector<const ob::State *> states;
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
        {
            states.push_back(path.getState(static_cast<unsigned>(i)));
            wps.push_back(scenario->toWorld(states.back()));
        }
        const auto obj = ss->getOptimizationObjective();
        if (const auto *pc = dynamic_cast<const ompl_mcoa::PathCostObjective *>(obj.get()))
            cost = pc->pathCost(states).value();
        else
            cost = path.cost(obj).value();
        length = scenario->pathLength(path);
    }
    out["cost"] = std::isfinite(cost) ? json(cost) : json(nullptr);
    out["length"] = std::isfinite(length) ? json(length) : json(nullptr);
    out["time_s"] = elapsed;
    std::size_t evaluations = 0, iters = 0;
    if (mh)
    {
        evaluations = mh->evaluationCount();
        iters = mh->iterationCount();
    }
    else
    {
        // OMPL planners: motion checks stand for evaluations; iterations from the planner's
        // progress property when it has one.
        const auto mv = ss->getSpaceInformation()->getMotionValidator();
        evaluations = mv->getValidMotionCount() + mv->getInvalidMotionCount();
        const auto &props = planner->getPlannerProgressProperties();
        auto it = props.find("iterations INTEGER");
        if (it != props.end())
            iters = std::strtoull(it->second().c_str(), nullptr, 10);
    }
    out["evaluations"] = evaluations;
    out["iterations"] = iters;
    out["waypoints"] = wps;
    const double opt = scenario->optimum();
    if (!std::isnan(opt))
    {
        out["optimum"] = opt;
        out["ratio"] = std::isfinite(length) ? json(length / opt) : json(nullptr);
    }

    int rc = solved ? 0 : 1;
    if (!plotFile.empty())
    {
        json plot = out;
        plot["world"] = scenario->describe();
        plot["convergence"] = curve;
        char tmpl[] = "/tmp/mcoa_plan_XXXXXX.json";
        const int fd = mkstemps(tmpl, 5);
        bool ok = fd >= 0;
        if (ok)
        {
            const std::string text = plot.dump();
            ok = write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size());
            close(fd);
        }
        const std::string script = std::string(OMPL_MCOA_PLOT_DIR) + "/plot_" + scenario->kind() + ".py";
        const int st = ok ? runPlotScript(script, tmpl, plotFile) : -1;
        std::remove(tmpl);
        if (st != 0)
        {
            std::cerr << "mcoa_plan: plotting failed (" << script << " exited with " << st << ")\n";
            rc = 1;
        }
        else if (!jsonOut)
            std::cerr << "mcoa_plan: wrote " << plotFile << "\n";
    }

    if (jsonOut)
        std::cout << out.dump() << std::endl;
    else
    {
        std::cout << canonical << " on " << scenario->name() << " (seed " << seed << "): "
                  << (exact ? "exact solution" : solved ? "approximate solution" : "no solution") << "\n";
        if (solved)
            std::cout << "  cost " << cost << ", length " << length << ", " << wps.size() << " states\n";
        std::cout << "  time " << elapsed << " s, evaluations " << evaluations << ", iterations " << iters << "\n";
        if (!std::isnan(opt))
            std::cout << "  optimum " << opt << (std::isfinite(length) ? ", ratio " + std::to_string(length / opt) : "")
                      << "\n";
    }
    return rc;
}
