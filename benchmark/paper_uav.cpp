// The paper's UAV table (arXiv 2503.02700, Exp1): every optimizer of the registry on the paper's
// 5-UAV cost (PaperCost, dimension 120), seeded runs, J1..J4, total, evaluations and wall time
// (wall and CPU) per run, one CSV row per run. benchmark/paper_uav_table.py turns the CSV into the Markdown
// table (beside the paper's numbers) and the Wilcoxon rank-sum test of MCOA against the others.
// --history adds the convergence (total and per UAV), --paths the decoded paths of each run's
// best point and --world the world's description: scripts/plot/plot_paper_uav.py draws the
// paper's figures from them.
//
//   paper_uav --algorithms all --runs 30 --budget paper --out results/paper-uav-paper.csv
//   paper_uav --algorithms all --runs 30 --budget evals=50000 --out results/paper-uav-evals.csv
//   paper_uav --algorithms MCOA,MCOA/opposition=off,COA --runs 30 --out results/ablation.csv
//
// Budgets:
// - paper: population 50, 1000 iterations (the reference's "50 x 1000"); each optimizer spends
//   as many evaluations as its update rules make (about 109 per iteration for MCOA, 50 for GWO).
// - evals=N: every optimizer gets N function evaluations. Its schedule length T (the t/T of
//   MCOA's C = 2 - t/T, GWO's a = 2 - 2t/T, ...) is set so that the schedule ends when the
//   budget does: a pilot run of the paper schedule (seed 0, at most 200,000 evaluations, not
//   reported) measures the initial evaluations e0 and the mean evaluations per iteration e,
//   and T = (N - e0) / e.
//   The evaluation limit is never exceeded; the CSV reports what each run actually spent.
//
// Optimizer specs: NAME or NAME/param=value/param=value (any parameter of the optimizer, as
// listed by --list); the spec is the row's label, so ablation variants are plain specs.
// Seeds: run r of every optimizer uses seed base + r, so --run-range shards concatenate into
// exactly the single-process result (the optimizers' streams do not depend on time).
#include <boost/program_options.hpp>

#include <chrono>
#include <cmath>
#include <ctime>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "ompl_mcoa/optim/Registry.h"
#include "ompl_mcoa/worlds/uav/PaperCost.h"
#include "ompl_mcoa/worlds/uav/UavScenario.h"
#include "ompl_mcoa/worlds/uav/World.h"

namespace po = boost::program_options;
using namespace ompl_mcoa;

namespace
{
    struct Spec
    {
        std::string label, name;
        std::vector<std::pair<std::string, std::string>> params;
    };

    std::vector<std::string> split(const std::string &s, char sep)
    {
        std::vector<std::string> out;
        std::stringstream ss(s);
        for (std::string item; std::getline(ss, item, sep);)
            if (!item.empty())
                out.push_back(item);
        return out;
    }

    Spec parseSpec(const std::string &text)
    {
        auto parts = split(text, '/');
        if (parts.empty())
            throw std::invalid_argument("empty optimizer spec");
        Spec s;
        s.label = text;
        s.name = optim::canonicalAlgorithmName(parts[0]);
        if (s.name.empty())
            optim::createAlgorithm(parts[0]);  // throws with the list of valid names
        for (std::size_t i = 1; i < parts.size(); ++i)
        {
            auto eq = parts[i].find('=');
            if (eq == std::string::npos || eq == 0)
                throw std::invalid_argument("optimizer spec '" + text + "': '" + parts[i] +
                                            "' is not param=value");
            s.params.emplace_back(parts[i].substr(0, eq), parts[i].substr(eq + 1));
        }
        return s;
    }

    optim::AlgorithmPtr make(const Spec &s, std::size_t population, std::uint64_t seed)
    {
        auto a = optim::createAlgorithm(s.name);
        a->setPopulationSize(population);
        for (const auto &[k, v] : s.params)
            a->params().set(k, v);  // throws naming the parameter
        a->setSeed(seed);
        a->setThreads(1);
        return a;
    }

    /// Schedule length T that spends `evals` evaluations (see the file comment): a pilot run
    /// of the paper's schedule (T = paperIterations, seed 0, at most 200,000 evaluations) gives
    /// the initial evaluations e0 and the mean evaluations per iteration e over the iterations
    /// it completed; T = (evals - e0) / e.
    std::size_t scheduleFor(const Spec &s, const optim::Problem &problem, std::size_t population,
                            std::size_t paperIterations, std::size_t evals)
    {
        auto a = make(s, population, 0);
        optim::Budget b;
        b.iterations = paperIterations;
        b.evaluations = 200000;
        const auto res = a->run(problem, b);
        if (res.history.size() < 2 || res.history.back().iteration == 0)
            return 1;
        const double e0 = static_cast<double>(res.history.front().evaluations);
        const double perIteration = (static_cast<double>(res.history.back().evaluations) - e0) /
                                    static_cast<double>(res.history.back().iteration);
        if (static_cast<double>(evals) <= e0 || perIteration <= 0)
            return 1;
        return std::max<std::size_t>(1, static_cast<std::size_t>((static_cast<double>(evals) - e0) / perIteration));
    }

    /// CPU time of the calling thread, seconds: unlike wall time, it hardly changes when other
    /// processes share the machine.
    double threadCpuSeconds()
    {
        timespec ts{};
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
        return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
    }

    std::pair<std::size_t, std::size_t> parseRange(const std::string &text, std::size_t runs)
    {
        if (text.empty())
            return {0, runs};
        auto colon = text.find(':');
        if (colon == std::string::npos)
            throw std::invalid_argument("--run-range '" + text + "': expected a:b (runs a..b-1)");
        const auto a = optim::parseUnsigned("--run-range start", text.substr(0, colon));
        const auto b = optim::parseUnsigned("--run-range end", text.substr(colon + 1));
        if (a >= b || b > runs)
            throw std::invalid_argument("--run-range '" + text + "': need 0 <= a < b <= --runs (" +
                                        std::to_string(runs) + ")");
        return {a, b};
    }
}  // namespace

int main(int argc, char **argv)
{
    std::size_t runs = 30, population = 50, iterations = 1000, historyPoints = 100;
    unsigned uavs = 5;
    std::uint64_t seed = 1;
    std::string algorithms = "all", budgetText = "paper", out, history, range, pathsFile, worldFile;
    po::options_description desc(
        "paper_uav: the paper's 5-UAV cost, every optimizer, seeded runs -> CSV\nOptions");
    desc.add_options()("help,h", "this help")("list", "list the optimizers and their parameters")(
        "algorithms", po::value(&algorithms)->default_value("all"),
        "comma-separated optimizer specs NAME[/param=value...], or 'all'")(
        "runs", po::value(&runs)->default_value(30), "runs per optimizer")(
        "run-range", po::value(&range), "a:b: only runs a..b-1 (shards; seeds stay base + run)")(
        "seed", po::value(&seed)->default_value(1), "base seed: run r uses seed + r")(
        "budget", po::value(&budgetText)->default_value("paper"),
        "paper (population x iterations) or evals=N (N evaluations each)")(
        "population", po::value(&population)->default_value(50), "population size")(
        "iterations", po::value(&iterations)->default_value(1000), "iterations of the paper budget")(
        "uavs", po::value(&uavs)->default_value(5), "UAVs optimised jointly (paper: 5)")(
        "out", po::value(&out), "CSV of the runs (default: stdout)")(
        "history", po::value(&history), "CSV of the convergence (evaluations, best, best's cost per UAV) of each run")(
        "paths", po::value(&pathsFile), "CSV of the decoded paths (start, waypoints, goal) of each run's best point")(
        "world", po::value(&worldFile), "JSON description of the world (terrain grid, threats, start, goal) for plots")(
        "history-points", po::value(&historyPoints)->default_value(100), "history entries kept per run");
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
        if (vm.count("list"))
        {
            for (const auto &info : optim::listAlgorithms())
            {
                std::cout << info.name << ": " << info.description << "\n";
                auto a = optim::createAlgorithm(info.name);
                for (const auto &p : a->params().all())
                    std::cout << "    " << p.name << " = " << p.get() << "  (" << p.description << ")\n";
            }
            return 0;
        }
        if (runs == 0)
            throw std::invalid_argument("--runs must be at least 1");
        const auto [first, last] = parseRange(range, runs);

        std::vector<Spec> specs;
        if (algorithms == "all")
            for (const auto &info : optim::listAlgorithms())
                specs.push_back(parseSpec(info.name));
        else
            for (const auto &s : split(algorithms, ','))
                specs.push_back(parseSpec(s));
        if (specs.empty())
            throw std::invalid_argument("--algorithms names no optimizer");
        for (const auto &spec : specs)
            make(spec, population, seed);  // refuses a bad parameter before anything is written

        std::size_t evalBudget = optim::Budget::unlimited;
        std::string budgetName = "paper";
        if (budgetText.rfind("evals=", 0) == 0)
        {
            evalBudget = optim::parseUnsigned("--budget evals", budgetText.substr(6));
            if (evalBudget == 0)
                throw std::invalid_argument("--budget evals=N needs N >= 1");
            budgetName = budgetText;
        }
        else if (budgetText != "paper")
            throw std::invalid_argument("--budget '" + budgetText + "': expected paper or evals=N");

        const auto world = worlds::uav::World::paper();
        const worlds::uav::PaperCost problem(world, uavs);

        std::ofstream fout, hout, pout;
        if (!out.empty())
        {
            fout.open(out);
            if (!fout)
                throw std::runtime_error("cannot write '" + out + "'");
        }
        std::ostream &csv = out.empty() ? std::cout : fout;
        if (!history.empty())
        {
            hout.open(history);
            if (!hout)
                throw std::runtime_error("cannot write '" + history + "'");
            hout << "algorithm,budget,run,iteration,evaluations,best";
            for (unsigned u = 1; u <= problem.uavs(); ++u)
                hout << ",uav" << u;
            hout << '\n';
        }
        if (!pathsFile.empty())
        {
            pout.open(pathsFile);
            if (!pout)
                throw std::runtime_error("cannot write '" + pathsFile + "'");
            pout << "algorithm,budget,run,uav,point,x,y,z_rel,z_abs\n";
            pout.precision(10);
        }
        if (!worldFile.empty())
        {
            std::ofstream wout(worldFile);
            wout << worlds::uav::UavScenario(world, "paper-uav").describe().dump() << '\n';
            if (!wout)
                throw std::runtime_error("cannot write '" + worldFile + "'");
        }
        csv << "algorithm,optimizer,budget,run,seed,population,schedule_T,iterations,evaluations,stop,"
               "J1,J2,J3,J4,total,collisions,time_s,cpu_s\n";
        csv.precision(10);
        hout.precision(10);

        for (const auto &spec : specs)
        {
            const std::size_t T =
                evalBudget == optim::Budget::unlimited ? iterations : scheduleFor(spec, problem, population, iterations, evalBudget);
            std::cerr << spec.label << " (" << budgetName << ", T = " << T << "): runs " << first << ".."
                      << last - 1 << std::flush;
            for (std::size_t r = first; r < last; ++r)
            {
                auto alg = make(spec, population, seed + r);
                // Per-UAV cost of the best point after each history entry: the improvement
                // callback keeps the best point, the iteration callback (one call per entry)
                // scores it when it changed. Only observes: the run is the same without it.
                std::vector<double> best;
                bool changed = false;
                std::vector<std::vector<double>> uavCosts;
                if (hout.is_open())
                {
                    alg->setImprovementCallback([&](const double *x, double) {
                        best.assign(x, x + problem.dimension());
                        changed = true;
                    });
                    alg->setIterationCallback([&](const optim::HistoryEntry &) {
                        if (changed || uavCosts.empty())
                        {
                            std::vector<double> c(problem.uavs(), std::numeric_limits<double>::quiet_NaN());
                            if (!best.empty())
                            {
                                const auto terms = problem.evaluateAll(best.data());
                                for (std::size_t u = 0; u < c.size(); ++u)
                                    c[u] = terms[u].cost;
                            }
                            uavCosts.push_back(std::move(c));
                            changed = false;
                        }
                        else
                            uavCosts.push_back(uavCosts.back());
                    });
                }
                optim::Budget b;
                b.iterations = T;
                b.evaluations = evalBudget;
                const auto t0 = std::chrono::steady_clock::now();
                const double c0 = threadCpuSeconds();
                const auto res = alg->run(problem, b);
                const double cpu = threadCpuSeconds() - c0;
                const double secs =
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                const auto terms = res.bestPoint.empty() ? worlds::uav::PaperCostTerms{}
                                                         : problem.evaluate(res.bestPoint.data());
                csv << spec.label << ',' << spec.name << ',' << budgetName << ',' << r << ',' << seed + r << ','
                    << population << ',' << T << ',' << res.iterations << ',' << res.evaluations << ','
                    << optim::toString(res.reason) << ',' << terms.J1 << ',' << terms.J2 << ',' << terms.J3 << ','
                    << terms.J4 << ',' << res.bestValue << ',' << terms.collisions << ',' << secs << ',' << cpu << '\n';
                if (hout.is_open() && !res.history.empty())
                {
                    const std::size_t n = res.history.size();
                    const std::size_t stride = std::max<std::size_t>(1, n / std::max<std::size_t>(1, historyPoints));
                    for (std::size_t k = 0; k < n; ++k)
                        if (k % stride == 0 || k + 1 == n)
                        {
                            const auto &h = res.history[k];
                            hout << spec.label << ',' << budgetName << ',' << r << ',' << h.iteration << ','
                                 << h.evaluations << ',' << h.best;
                            for (std::size_t u = 0; u < problem.uavs(); ++u)
                                hout << ',' << (k < uavCosts.size() ? uavCosts[k][u] : std::nan(""));
                            hout << '\n';
                        }
                }
                if (pout.is_open() && !res.bestPoint.empty())
                    for (unsigned u = 0; u < problem.uavs(); ++u)
                    {
                        const auto pts = problem.decode(res.bestPoint.data() + u * problem.blockSize());
                        for (std::size_t k = 0; k < pts.size(); ++k)
                            pout << spec.label << ',' << budgetName << ',' << r << ',' << u + 1 << ',' << k << ','
                                 << pts[k].x << ',' << pts[k].y << ',' << pts[k].zrel << ',' << pts[k].zabs << '\n';
                    }
                std::cerr << '.' << std::flush;
            }
            std::cerr << '\n';
            csv.flush();
        }
        return 0;
    }
    catch (const std::exception &e)
    {
        std::cerr << "paper_uav: " << e.what() << "\n";
        return 1;
    }
}
