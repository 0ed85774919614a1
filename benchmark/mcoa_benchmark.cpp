// mcoa_benchmark: the metaheuristic planners of this library against OMPL's planners, through
// ompl::tools::Benchmark, so that the .log files, the SQLite database (ompl_benchmark_statistics)
// and Planner Arena are the standard ones. See docs/benchmark.md.
//
//   mcoa_benchmark --scenario grid20 --planners MCOA,COA,GWO,RRTstar,PRMstar --runs 30 --time 5
//       --budget paper --seed 1 --out results/grid20   (one line)
//
// Per run, after OMPL's own properties, the post-run event adds (raw = the planner's path as
// returned; simplified = a copy simplified by a fresh ompl::geometric::PathSimplifier, the path
// itself is left alone because Request::simplify is off):
//   run index, seed, raw/simplified cost, length, min clearance, turning angle (summed, degrees),
//   waypoints, correct (re-checked by point validity tests every 1e-4 of the space's extent,
//   independent of the planner's motion validator), optimum ratio (grids: length / exact
//   optimum), evaluations and iterations (metaheuristics), time to first solution.
// Seeding: run r uses seed base + r (ompl::RNG::setSeed and the metaheuristic's own seed), so
// --run-range shards merge into exactly the single-process result for metaheuristics under an
// iteration or evaluation budget. OMPL planners are seeded too, but under a time limit their
// result depends on the machine's speed.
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
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "ompl_mcoa/optim/Problem.h"
#include "ompl_mcoa/optim/Registry.h"
#include "ompl_mcoa/planners/MetaheuristicPlanner.h"
#include "ompl_mcoa/planners/PlannerFactory.h"
#include "ompl_mcoa/planners/StateEncoder.h"
#include "ompl_mcoa/worlds/Scenario.h"

namespace po = boost::program_options;
namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace fs = std::filesystem;
using ompl_mcoa::worlds::ScenarioPtr;

namespace
{
    constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

    std::vector<std::string> split(const std::string &s, char sep)
    {
        std::vector<std::string> out;
        std::stringstream ss(s);
        for (std::string item; std::getline(ss, item, sep);)
            if (!item.empty())
                out.push_back(item);
        return out;
    }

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

    /// A planner of the command line: NAME or NAME/param=value/... (parameters set with
    /// params().setParam after the budget's, so they override it).
    struct PlannerSpec
    {
        std::string label, name;
        std::vector<std::pair<std::string, std::string>> params;
        bool metaheuristic{false};
    };

    PlannerSpec parseSpec(const std::string &text)
    {
        auto parts = split(text, '/');
        if (parts.empty())
            throw std::invalid_argument("empty planner spec");
        PlannerSpec s;
        s.name = ompl_mcoa::canonicalPlannerName(parts[0]);
        if (s.name.empty())
        {
            std::string valid;
            for (const auto &p : ompl_mcoa::listPlanners())
                valid += (valid.empty() ? "" : ", ") + p.name;
            throw std::invalid_argument("unknown planner '" + parts[0] + "'; valid names: " + valid);
        }
        for (const auto &p : ompl_mcoa::listPlanners())
            if (p.name == s.name)
                s.metaheuristic = p.metaheuristic;
        s.label = s.name;
        for (std::size_t i = 1; i < parts.size(); ++i)
        {
            const auto eq = parts[i].find('=');
            if (eq == std::string::npos || eq == 0)
                throw std::invalid_argument("planner spec '" + text + "': '" + parts[i] + "' is not param=value");
            s.params.emplace_back(parts[i].substr(0, eq), parts[i].substr(eq + 1));
            s.label += (i == 1 ? "(" : ",") + parts[i];
        }
        if (parts.size() > 1)
            s.label += ")";
        return s;
    }

    /// A MetaheuristicPlanner that also stops after a number of fitness evaluations (the
    /// equal-evaluation budget): the planner checks its termination condition before every
    /// evaluation and updates evaluationCount() just before, so the limit is exact.
    class BudgetedPlanner : public ompl_mcoa::MetaheuristicPlanner
    {
    public:
        BudgetedPlanner(const ob::SpaceInformationPtr &si, const std::string &name, std::size_t maxEvaluations)
          : MetaheuristicPlanner(si, name), maxEvaluations_(maxEvaluations)
        {
        }
        ob::PlannerStatus solve(const ob::PlannerTerminationCondition &ptc) override
        {
            if (maxEvaluations_ == 0)
                return MetaheuristicPlanner::solve(ptc);
            const ob::PlannerTerminationCondition evals([this] { return evaluationCount() >= maxEvaluations_; });
            return MetaheuristicPlanner::solve(ob::plannerOrTerminationCondition(ptc, evals));
        }

    private:
        std::size_t maxEvaluations_;
    };

    /// Schedule length T for an equal-evaluation budget: a pilot run of the optimizer on a
    /// sphere function over the planner's search box (same dimension and bounds, so the same
    /// evaluations per iteration for all but the most problem-dependent rules) measures the
    /// initial evaluations e0 and the evaluations per iteration e; T = (N - e0) / e.
    std::size_t scheduleFor(const PlannerSpec &spec, const ob::SpaceInformationPtr &si, unsigned waypoints,
                            std::size_t population, std::size_t paperIterations, std::size_t evals)
    {
        ompl_mcoa::StateEncoder enc(si->getStateSpace());
        std::vector<double> lo, hi;
        for (unsigned k = 0; k < waypoints; ++k)
        {
            lo.insert(lo.end(), enc.lowerBounds().begin(), enc.lowerBounds().end());
            hi.insert(hi.end(), enc.upperBounds().begin(), enc.upperBounds().end());
        }
        std::vector<double> mid(lo.size());
        for (std::size_t j = 0; j < lo.size(); ++j)
            mid[j] = 0.5 * (lo[j] + hi[j]) + 0.1 * (hi[j] - lo[j]);
        ompl_mcoa::optim::FunctionProblem sphere(lo, hi, [mid](const double *x, std::size_t d) {
            double s = 0;
            for (std::size_t j = 0; j < d; ++j)
                s += (x[j] - mid[j]) * (x[j] - mid[j]);
            return s;
        });
        auto a = ompl_mcoa::optim::createAlgorithm(spec.name);
        a->setPopulationSize(population);
        for (const auto &[k, v] : spec.params)
            if (a->params().has(k))
                a->params().set(k, v);
        a->setSeed(1);
        ompl_mcoa::optim::Budget b;
        b.iterations = paperIterations;
        b.evaluations = 200000;
        const auto res = a->run(sphere, b);
        if (res.history.size() < 2 || res.history.back().iteration == 0)
            return 1;
        const double e0 = static_cast<double>(res.history.front().evaluations);
        const double per = (static_cast<double>(res.history.back().evaluations) - e0) /
                           static_cast<double>(res.history.back().iteration);
        if (static_cast<double>(evals) <= e0 || per <= 0)
            return 1;
        return std::max<std::size_t>(1, static_cast<std::size_t>((static_cast<double>(evals) - e0) / per));
    }

    /// Distance from (x, y) to the nearest blocked cell of a grid (outside the map counts as
    /// blocked), searching rings of cells outward from the point's cell.
    class GridClearance
    {
    public:
        explicit GridClearance(const nlohmann::json &world)
        {
            w_ = world.at("width").get<long>();
            h_ = world.at("height").get<long>();
            for (const auto &row : world.at("rows"))
            {
                const auto s = row.get<std::string>();
                for (char c : s)
                    blocked_.push_back(c != '.');
            }
        }
        double operator()(double x, double y) const
        {
            double best = std::min({x, y, static_cast<double>(w_) - x, static_cast<double>(h_) - y});
            if (best <= 0)
                return std::max(best, 0.0);
            const long cx = static_cast<long>(std::floor(x)), cy = static_cast<long>(std::floor(y));
            for (long k = 0; k < std::max(w_, h_); ++k)
            {
                if (k >= 1 && static_cast<double>(k - 1) >= best)
                    break;
                for (long r = cy - k; r <= cy + k; ++r)
                    for (long c = cx - k; c <= cx + k; ++c)
                    {
                        if (std::max(std::labs(r - cy), std::labs(c - cx)) != k)
                            continue;
                        if (c < 0 || r < 0 || c >= w_ || r >= h_ || !blocked_[static_cast<std::size_t>(r * w_ + c)])
                            continue;
                        const double dx = std::max({static_cast<double>(c) - x, 0.0, x - static_cast<double>(c + 1)});
                        const double dy = std::max({static_cast<double>(r) - y, 0.0, y - static_cast<double>(r + 1)});
                        best = std::min(best, std::hypot(dx, dy));
                    }
            }
            return best;
        }

    private:
        long w_{0}, h_{0};
        std::vector<bool> blocked_;
    };

    /// Quality of one path.
    struct PathQuality
    {
        double cost{kNaN}, length{kNaN}, clearance{kNaN}, turning{kNaN};
        std::size_t waypoints{0};
        bool correct{false};
        double ratio{kNaN};
        nlohmann::json world = nlohmann::json::array();
    };

    class Quality
    {
    public:
        Quality(ScenarioPtr scenario, const og::SimpleSetupPtr &ss) : scenario_(std::move(scenario)), ss_(ss)
        {
            const auto si = ss_->getSpaceInformation();
            step_ = si->getStateSpace()->getMaximumExtent() * 1e-4;
            // Grids: distance to the nearest blocked cell, computed here from the map (the grid
            // checker reports no clearance). Other worlds: the validity checker's clearance()
            // (the UAV checker's: height above terrain, gap to the nearest threat, map edge).
            if (scenario_->kind() == "grid")
                grid_ = std::make_unique<GridClearance>(scenario_->describe());
        }

        PathQuality measure(const og::PathGeometric &path) const
        {
            PathQuality q;
            const auto si = ss_->getSpaceInformation();
            const auto &opt = ss_->getProblemDefinition()->getOptimizationObjective();
            q.waypoints = path.getStateCount();
            if (path.getStateCount() == 0)
                return q;
            q.cost = opt ? path.cost(opt).value() : path.length();
            q.length = scenario_->pathLength(path);
            const double optimum = scenario_->optimum();
            if (std::isfinite(optimum) && optimum > 0)
                q.ratio = q.length / optimum;

            std::vector<std::vector<double>> pts;
            for (std::size_t i = 0; i < path.getStateCount(); ++i)
            {
                pts.push_back(scenario_->toWorld(path.getState(static_cast<unsigned>(i))));
                q.world.push_back(pts.back());
            }
            q.turning = turning(pts);

            // Independent fine-resolution re-check: point validity (not the motion validator)
            // every step_ along every segment; the minimum clearance on the same samples.
            const auto checker = si->getStateValidityChecker();
            ob::State *s = si->allocState();
            bool ok = true;
            double clearance = std::numeric_limits<double>::infinity();
            auto visit = [&](const ob::State *st) {
                if (!si->satisfiesBounds(st) || !checker->isValid(st))
                    ok = false;
                clearance = std::min(clearance, clearanceOf(st));
            };
            visit(path.getState(0));
            for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
            {
                const auto *a = path.getState(static_cast<unsigned>(i));
                const auto *b = path.getState(static_cast<unsigned>(i + 1));
                const double d = si->distance(a, b);
                const auto n = static_cast<std::size_t>(std::ceil(d / step_));
                for (std::size_t k = 1; k <= n; ++k)
                {
                    si->getStateSpace()->interpolate(a, b, static_cast<double>(k) / static_cast<double>(n), s);
                    visit(s);
                }
                if (n == 0)
                    visit(b);
            }
            si->freeState(s);
            q.correct = ok;
            q.clearance = std::isfinite(clearance) ? clearance : kNaN;
            return q;
        }

    private:
        double clearanceOf(const ob::State *s) const
        {
            if (grid_)
            {
                const auto w = scenario_->toWorld(s);
                return (*grid_)(w[0], w[1]);
            }
            return ss_->getSpaceInformation()->getStateValidityChecker()->clearance(s);
        }

        /// Sum of the angles between consecutive non-zero segments, in degrees.
        static double turning(const std::vector<std::vector<double>> &pts)
        {
            double total = 0;
            std::vector<double> prev;
            for (std::size_t i = 0; i + 1 < pts.size(); ++i)
            {
                std::vector<double> d(pts[i].size());
                double n = 0;
                for (std::size_t j = 0; j < d.size(); ++j)
                {
                    d[j] = pts[i + 1][j] - pts[i][j];
                    n += d[j] * d[j];
                }
                if (n < 1e-24)
                    continue;
                n = std::sqrt(n);
                for (auto &v : d)
                    v /= n;
                if (!prev.empty())
                {
                    double dot = 0;
                    for (std::size_t j = 0; j < d.size(); ++j)
                        dot += d[j] * prev[j];
                    total += std::acos(std::clamp(dot, -1.0, 1.0)) * 180.0 / M_PI;
                }
                prev = d;
            }
            return total;
        }

        ScenarioPtr scenario_;
        og::SimpleSetupPtr ss_;
        double step_;
        std::unique_ptr<GridClearance> grid_;
    };

    void addQuality(ompl::tools::Benchmark::RunProperties &run, const std::string &prefix, const PathQuality &q,
                    bool grid)
    {
        run[prefix + " cost REAL"] = num(q.cost);
        run[prefix + " length REAL"] = num(q.length);
        run[prefix + " min clearance REAL"] = num(q.clearance);
        run[prefix + " turning angle REAL"] = num(q.turning);
        run[prefix + " waypoints INTEGER"] = std::to_string(q.waypoints);
        run[prefix + " correct BOOLEAN"] = q.correct ? "1" : "0";
        if (grid)
            run[prefix + " optimum ratio REAL"] = num(q.ratio);
    }

    std::pair<unsigned, unsigned> parseRange(const std::string &text, unsigned runs)
    {
        if (text.empty())
            return {0, runs};
        const auto colon = text.find(':');
        if (colon == std::string::npos)
            throw std::invalid_argument("--run-range '" + text + "': expected a:b (runs a..b-1)");
        const auto a = ompl_mcoa::optim::parseUnsigned("--run-range start", text.substr(0, colon));
        const auto b = ompl_mcoa::optim::parseUnsigned("--run-range end", text.substr(colon + 1));
        if (a >= b || b > runs)
            throw std::invalid_argument("--run-range '" + text + "': need 0 <= a < b <= --runs (" +
                                        std::to_string(runs) + ")");
        return {static_cast<unsigned>(a), static_cast<unsigned>(b)};
    }

    /// OMPL_VERSION is empty in Debian's build, so the log's first line reads "OMPL version ":
    /// write the version the headers declare.
    void fixVersionLine(const std::string &file)
    {
        std::ifstream in(file);
        std::stringstream all;
        all << in.rdbuf();
        in.close();
        std::string text = all.str();
        const std::string version = std::to_string(OMPL_MAJOR_VERSION) + "." + std::to_string(OMPL_MINOR_VERSION) +
                                    "." + std::to_string(OMPL_PATCH_VERSION);
        const auto eol = text.find('\n');
        const std::string first = text.substr(0, eol);
        if (first.rfind("OMPL version", 0) == 0)
            text = "OMPL version " + version + text.substr(eol);
        std::ofstream out(file);
        out << text;
    }

    bool onPath(const std::string &program)
    {
        const char *path = std::getenv("PATH");
        if (!path)
            return false;
        for (const auto &dir : split(path, ':'))
        {
            std::error_code ec;
            const fs::path p = fs::path(dir) / program;
            if (fs::exists(p, ec) && !fs::is_directory(p, ec))
                return true;
        }
        return false;
    }

    std::string shellQuote(const std::string &s)
    {
        std::string out = "'";
        for (char c : s)
            out += c == '\'' ? std::string("'\\''") : std::string(1, c);
        return out + "'";
    }
}  // namespace

int main(int argc, char **argv)
{
    std::string scenarioSpec = "uav", plannersText = "MCOA,COA,RRTstar,PRMstar", budgetText = "paper", out = ".",
                name, range, warmStart;
    unsigned runs = 30, population = 50, iterations = 1000, waypoints = 0;
    double maxTime = 5.0, memory = 4096.0, updates = 0.05;
    std::uint64_t seed = 1;
    bool quiet = false, noDb = false, plot = true;

    po::options_description desc("mcoa_benchmark: metaheuristic planners against OMPL's, through "
                                 "ompl::tools::Benchmark\nOptions");
    desc.add_options()("help,h", "this help")("list", "list the planners")(
        "scenario", po::value(&scenarioSpec)->default_value("uav"), "uav | grid20 | grid40 | grid60 | FILE")(
        "planners", po::value(&plannersText)->default_value("MCOA,COA,RRTstar,PRMstar"),
        "comma-separated planner specs NAME[/param=value...]")(
        "runs", po::value(&runs)->default_value(30), "runs per planner")(
        "run-range", po::value(&range), "a:b: only runs a..b-1 (a shard; merge with benchmark/merge_logs.py)")(
        "time", po::value(&maxTime)->default_value(5.0), "time limit per run, seconds (every planner)")(
        "budget", po::value(&budgetText)->default_value("paper"),
        "metaheuristics: paper (population x iterations), evals=N (N evaluations each), or time "
        "(the time limit alone)")("population", po::value(&population)->default_value(50),
                                  "metaheuristics: population size")(
        "iterations", po::value(&iterations)->default_value(1000), "metaheuristics: iterations of the paper budget")(
        "waypoints", po::value(&waypoints)->default_value(0), "metaheuristics: waypoints (0: the planner's default)")(
        "warm-start", po::value(&warmStart), "metaheuristics: off | line | auto | planner (default: the planner's)")(
        "seed", po::value(&seed)->default_value(1), "base seed (>= 1): run r uses seed + r")(
        "memory", po::value(&memory)->default_value(4096.0), "memory limit per run, MB")(
        "progress-interval", po::value(&updates)->default_value(0.05), "seconds between progress samples")(
        "name", po::value(&name), "experiment name (default: SCENARIO-BUDGET)")(
        "out", po::value(&out)->default_value("."), "output directory")(
        "no-db", po::bool_switch(&noDb), "do not call ompl_benchmark_statistics")(
        "no-plot", "do not ask ompl_benchmark_statistics for its PDF plots")(
        "quiet,q", po::bool_switch(&quiet), "no progress display");
    try
    {
        po::variables_map vm;
        po::store(po::parse_command_line(argc, argv, desc), vm);
        if (vm.count("help"))
        {
            std::cout << desc << "\n";
            return 0;
        }
        po::notify(vm);
        plot = vm.count("no-plot") == 0;
        if (vm.count("list"))
        {
            for (const auto &p : ompl_mcoa::listPlanners())
                std::cout << p.name << (p.metaheuristic ? " [metaheuristic]" : "") << ": " << p.description << "\n";
            return 0;
        }
        if (runs == 0)
            throw std::invalid_argument("--runs must be at least 1");
        if (seed == 0)
            throw std::invalid_argument("--seed must be at least 1 (0 means 'unseeded' to the planners)");
        if (!(maxTime > 0))
            throw std::invalid_argument("--time must be positive");
        const auto [first, last] = parseRange(range, runs);
        const bool shard = !range.empty();  // an explicit range is always a shard (merge_logs.py)

        std::size_t evalBudget = 0;
        std::string budgetName = budgetText;
        if (budgetText.rfind("evals=", 0) == 0)
        {
            evalBudget = ompl_mcoa::optim::parseUnsigned("--budget evals", budgetText.substr(6));
            if (evalBudget == 0)
                throw std::invalid_argument("--budget evals=N needs N >= 1");
        }
        else if (budgetText != "paper" && budgetText != "time")
            throw std::invalid_argument("--budget '" + budgetText + "': expected paper, evals=N or time");

        // The global seed first, before any OMPL random generator exists: the log's "random
        // seed" line then shows it, and everything created from here on is reproducible.
        ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed));

        const auto scenario = ompl_mcoa::worlds::makeScenario(scenarioSpec);
        auto ss = scenario->makeSetup();
        ss->getSpaceInformation()->setup();  // Benchmark runs ss->setup() itself
        const auto si = ss->getSpaceInformation();
        const bool grid = scenario->kind() == "grid";

        std::vector<PlannerSpec> specs;
        for (const auto &s : split(plannersText, ','))
            specs.push_back(parseSpec(s));
        if (specs.empty())
            throw std::invalid_argument("--planners names no planner");

        if (name.empty())
        {
            name = fs::path(scenario->name()).stem().string() + "-" + budgetName;
            name.erase(std::remove(name.begin(), name.end(), '='), name.end());
        }
        fs::create_directories(out);
        const std::string stem = (fs::path(out) / name).string() +
                                 (shard ? ".runs" + std::to_string(first) + "-" + std::to_string(last) : "");

        ompl::tools::Benchmark b(*ss, name);
        b.addExperimentParameter("scenario", "VARCHAR(256)", scenario->name());
        b.addExperimentParameter("scenario_kind", "VARCHAR(16)", scenario->kind());
        b.addExperimentParameter("budget", "VARCHAR(64)", budgetName);
        b.addExperimentParameter("base_seed", "INTEGER", std::to_string(seed));
        b.addExperimentParameter("run_range", "VARCHAR(32)", std::to_string(first) + ":" + std::to_string(last));
        b.addExperimentParameter("runs_total", "INTEGER", std::to_string(runs));
        b.addExperimentParameter("population", "INTEGER", std::to_string(population));
        b.addExperimentParameter("iterations", "INTEGER", std::to_string(iterations));
        b.addExperimentParameter("evaluation_budget", "INTEGER", std::to_string(evalBudget));
        b.addExperimentParameter("optimum", "REAL", num(scenario->optimum()));
        b.addExperimentParameter("cost_shown", "VARCHAR(64)", "raw and simplified (see run properties)");

        std::vector<std::string> labels;
        for (const auto &spec : specs)
        {
            ob::PlannerPtr planner;
            if (spec.metaheuristic)
            {
                auto mp = std::make_shared<BudgetedPlanner>(si, spec.name, evalBudget);
                if (waypoints > 0)
                    mp->setWaypoints(waypoints);
                mp->setPopulationSize(population);
                if (budgetText == "paper")
                    mp->setIterations(iterations);
                else if (evalBudget > 0)
                    mp->setIterations(static_cast<unsigned>(
                        scheduleFor(spec, si, mp->getWaypoints(), population, iterations, evalBudget)));
                if (!warmStart.empty())
                    mp->setWarmStart(warmStart);
                planner = mp;
            }
            else
                planner = ompl_mcoa::makePlanner(spec.name, si);
            for (const auto &[k, v] : spec.params)
                if (!planner->params().setParam(k, v))
                    throw std::invalid_argument("planner " + spec.name + ": cannot set parameter '" + k + "' to '" +
                                                v + "' (unknown name or bad value)");
            planner->setName(spec.label);
            if (std::find(labels.begin(), labels.end(), spec.label) != labels.end())
                throw std::invalid_argument("planner '" + spec.label + "' is listed twice");
            labels.push_back(spec.label);
            b.addPlanner(planner);
        }

        // Per-run state shared by the events.
        const Quality quality(scenario, ss);
        unsigned runIndex = first;
        std::string activePlanner;
        auto t0 = std::chrono::steady_clock::now();
        std::atomic<double> firstSolution{kNaN};
        std::atomic<bool> reported{false};
        std::vector<nlohmann::json> paths;

        ss->getProblemDefinition()->setIntermediateSolutionCallback(
            [&](const ob::Planner *, const std::vector<const ob::State *> &, const ob::Cost) {
                const double now = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                if (!reported.exchange(true))  // only the first report of a run counts
                    firstSolution.store(now);
            });

        b.setPlannerSwitchEvent([&](const ob::PlannerPtr &p) {
            activePlanner = p->getName();
            runIndex = first;
        });
        b.setPreRunEvent([&](const ob::PlannerPtr &p) {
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
        });
        b.setPostRunEvent([&](const ob::PlannerPtr &p, ompl::tools::Benchmark::RunProperties &run) {
            run["run index INTEGER"] = std::to_string(runIndex);
            run["seed INTEGER"] = std::to_string(seed + runIndex);
            const auto &progress = p->getPlannerProgressProperties();
            if (auto *mp = dynamic_cast<ompl_mcoa::MetaheuristicPlanner *>(p.get()))
            {
                run["evaluations INTEGER"] = std::to_string(mp->evaluationCount());
                run["iterations INTEGER"] = std::to_string(mp->optimizer().result().iterations);
                run["optimizer seed INTEGER"] = std::to_string(mp->usedSeed());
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
                    const auto raw = quality.measure(*path);
                    addQuality(run, "raw", raw, grid);
                    og::PathGeometric copy(*path);
                    og::PathSimplifier simplifier(si, pdef->getGoal(), pdef->getOptimizationObjective());
                    const auto s0 = std::chrono::steady_clock::now();
                    if (exact)
                        simplifier.simplifyMax(copy);
                    run["simplify time REAL"] =
                        num(std::chrono::duration<double>(std::chrono::steady_clock::now() - s0).count());
                    const auto simp = quality.measure(copy);
                    addQuality(run, "simplified", simp, grid);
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

        ompl::tools::Benchmark::Request req(maxTime, memory, last - first, updates, !quiet, false, false);
        b.benchmark(req);

        const std::string logFile = stem + ".log";
        if (!b.saveResultsToFile(logFile.c_str()))
            throw std::runtime_error("cannot write '" + logFile + "'");
        fixVersionLine(logFile);
        {
            std::ofstream pj(stem + ".paths.jsonl");
            for (const auto &rec : paths)
                pj << rec.dump() << "\n";
            std::ofstream wj((fs::path(out) / (name + ".world.json")).string());
            wj << scenario->describe().dump() << "\n";
        }
        std::cout << "log: " << logFile << "\n";

        if (shard || noDb)
        {
            if (shard)
                std::cout << "shard " << first << ":" << last
                          << " written; merge the shards with benchmark/merge_logs.py to build the database\n";
            return 0;
        }
        if (!onPath("ompl_benchmark_statistics"))
        {
            std::cout << "ompl_benchmark_statistics is not on PATH (Debian package ompl-demos): the database was "
                         "not built; the log is kept: "
                      << logFile << "\n";
            return 0;
        }
        const std::string db = stem + ".db";
        const std::string cmd = "ompl_benchmark_statistics " + shellQuote(logFile) + " -d " + shellQuote(db) +
                                (plot ? " -p" : "") + " > " + shellQuote(stem + ".statistics.txt") + " 2>&1";
        const int rc = std::system(cmd.c_str());
        if (rc != 0)
            std::cerr << "mcoa_benchmark: ompl_benchmark_statistics failed (see " << stem
                      << ".statistics.txt); the log is kept\n";
        else
            std::cout << "database: " << db << (plot ? " (plots: " + stem + ".pdf)" : "") << "\n";
        return 0;
    }
    catch (const std::exception &e)
    {
        std::cerr << "mcoa_benchmark: " << e.what() << "\n";
        return 1;
    }
}
