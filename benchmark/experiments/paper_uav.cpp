// The paper's UAV table (arXiv 2503.02700, Exp1): every optimizer of the registry on the paper's
// 5-UAV cost (PaperCost, dimension 120), seeded runs, J1..J4, total, evaluations and wall time
// (wall and CPU) per run, one CSV row per run. benchmark/analysis/paper_uav_table.py turns the CSV into the Markdown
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
//   budget does (programs::scheduleFor, the rule every program uses): a pilot run of the paper
//   schedule (its own seed, at most 200,000 evaluations, not reported) measures the initial
//   evaluations e0 and the mean evaluations per iteration e, and T = (N - e0) / e.
//   The evaluation limit is never exceeded; the CSV reports what each run actually spent.
//
// Optimizer specs: NAME or NAME/param=value/param=value (any parameter of the optimizer, as
// listed by --list; the syntax of every program, programs/PlannerSpec.h); the spec as written
// is the row's label, so ablation variants are plain specs.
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
#include "ompl_mcoa/programs/Cli.h"
#include "ompl_mcoa/programs/CommandLine.h"
#include "ompl_mcoa/programs/Output.h"
#include "ompl_mcoa/programs/PlannerSpec.h"
#include "ompl_mcoa/programs/Schedule.h"
#include "ompl_mcoa/worlds/uav/PaperCost.h"
#include "ompl_mcoa/worlds/uav/UavScenario.h"
#include "ompl_mcoa/worlds/uav/World.h"

namespace po = boost::program_options;
using namespace ompl_mcoa;
namespace pr = ompl_mcoa::programs;

namespace
{
    /// The optimizer of a spec, configured: population, the spec's parameters, seed, one thread.
    optim::AlgorithmPtr make(const pr::PlannerSpec &s, std::size_t population, std::uint64_t seed)
    {
        auto a = optim::createAlgorithm(s.name);
        a->setPopulationSize(population);
        pr::applyParams(*a, s);  // throws naming the parameter and its range
        a->setSeed(seed);
        a->setThreads(1);
        return a;
    }

    /// CPU time of the calling thread, seconds: unlike wall time, it hardly changes when other
    /// processes share the machine.
    double threadCpuSeconds()
    {
        timespec ts{};
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
        return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
    }
}  // namespace

int main(int argc, char **argv)
{
    std::string algorithms = "all", budgetText = "paper", out, history, range, pathsFile, worldFile, runsText,
                populationText, iterationsText, uavsText, seedText, historyPointsText;
    po::options_description desc("paper_uav: the paper's 5-UAV cost, every optimizer, seeded runs -> CSV\nOptions");
    desc.add_options()("help,h", "this help")("list", "list the optimizers and their parameters")(
        "algorithms", po::value(&algorithms)->default_value("all"),
        "comma-separated optimizer specs NAME[/param=value...], or 'all'")(
        "runs", po::value(&runsText)->default_value("30"), "runs per optimizer, 1..100000")(
        "run-range", po::value(&range), "a:b: only runs a..b-1 (shards; seeds stay base + run)")(
        "seed", po::value(&seedText)->default_value("1"),
        "base seed: run r uses seed + r; seed + runs - 1 must not exceed 4294967295")(
        "budget", po::value(&budgetText)->default_value("paper"),
        "paper (population x iterations) or evals=N (N evaluations each)")(
        "population", po::value(&populationText)->default_value("50"), "population size")(
        "iterations", po::value(&iterationsText)->default_value("1000"), "iterations of the paper budget, 1..1000000")(
        "uavs", po::value(&uavsText)->default_value("5"),
        "UAVs optimised jointly (paper: 5), 1..50")("out", po::value(&out), "CSV of the runs (default: stdout)")(
        "history", po::value(&history), "CSV of the convergence (evaluations, best, best's cost per UAV) of each run")(
        "paths", po::value(&pathsFile), "CSV of the decoded paths (start, waypoints, goal) of each run's best point")(
        "world", po::value(&worldFile), "JSON description of the world (terrain grid, threats, start, goal) for plots")(
        "history-points", po::value(&historyPointsText)->default_value("100"),
        "history entries kept per run, 1..1000000");
    try
    {
        po::variables_map vm;
        if (!pr::readCommandLine(argc, argv, desc, vm))
            return pr::kExitOk;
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
        const std::size_t runs = pr::parseInteger("--runs", runsText, 1, 100000);
        const std::uint64_t seed = pr::parseInteger("--seed", seedText, pr::kMinSeed, pr::kMaxSeed - (runs - 1));
        const std::size_t population = pr::parseOptimizerCount("--population", populationText, "population_size");
        const std::size_t iterations = pr::parseInteger("--iterations", iterationsText, 1, 1000000);
        const auto uavs = static_cast<unsigned>(pr::parseInteger("--uavs", uavsText, 1, 50));
        const std::size_t historyPoints = pr::parseInteger("--history-points", historyPointsText, 1, 1000000);
        const auto [first, last] = pr::parseRunRange(range, runs);

        std::vector<pr::PlannerSpec> specs;
        if (algorithms == "all")
            for (const auto &info : optim::listAlgorithms())
                specs.push_back(pr::parseOptimizerSpec(info.name));
        else
            specs = pr::parseOptimizerSpecs(algorithms, "--algorithms");

        std::size_t evalBudget = optim::Budget::unlimited;
        std::string budgetName = "paper";
        if (budgetText.rfind("evals=", 0) == 0)
        {
            evalBudget = pr::parseInteger("--budget evals", budgetText.substr(6), 1, 1000000000000ULL);
            budgetName = budgetText;
        }
        else if (budgetText != "paper")
            throw pr::BadInput("--budget '" + budgetText + "': expected paper or evals=N");

        const auto world = worlds::uav::World::paper();
        const worlds::uav::PaperCost problem(world, uavs);
        for (const auto &spec : specs)
        {
            // Refuses a bad parameter or a population too large before anything is written.
            pr::checkPopulationMemory(make(spec, population, seed)->populationSize(), problem.dimension());
        }

        pr::TableOutput table(out);
        std::ostream &csv = table.stream();
        std::ofstream hout, pout;
        if (!history.empty())
        {
            hout = pr::openOutput(history);
            hout << "algorithm,budget,run,iteration,evaluations,best";
            for (unsigned u = 1; u <= problem.uavs(); ++u)
                hout << ",uav" << u;
            hout << '\n';
        }
        if (!pathsFile.empty())
        {
            pout = pr::openOutput(pathsFile);
            pout << "algorithm,budget,run,uav,point,x,y,z_rel,z_abs\n";
            pout.precision(10);
        }
        if (!worldFile.empty())
        {
            std::ofstream wout = pr::openOutput(worldFile);
            wout << worlds::uav::UavScenario(world, "paper-uav").describe().dump() << '\n';
            pr::checkWritten(wout, worldFile);
        }
        csv << "algorithm,optimizer,budget,run,seed,population,schedule_T,iterations,evaluations,stop,"
               "J1,J2,J3,J4,total,collisions,time_s,cpu_s\n";
        csv.precision(10);
        hout.precision(10);

        for (const auto &spec : specs)
        {
            const std::size_t T = evalBudget == optim::Budget::unlimited ?
                                      iterations :
                                      pr::scheduleFor(*make(spec, population, seed), problem, iterations, evalBudget);
            std::cerr << spec.text << " (" << budgetName << ", T = " << T << "): runs " << first << ".." << last - 1
                      << std::flush;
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
                    alg->setImprovementCallback(
                        [&](const double *x, double)
                        {
                            best.assign(x, x + problem.dimension());
                            changed = true;
                        });
                    alg->setIterationCallback(
                        [&](const optim::HistoryEntry &)
                        {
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
                const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                const auto terms =
                    res.bestPoint.empty() ? worlds::uav::PaperCostTerms{} : problem.evaluate(res.bestPoint.data());
                csv << spec.text << ',' << spec.name << ',' << budgetName << ',' << r << ',' << seed + r << ','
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
                            hout << spec.text << ',' << budgetName << ',' << r << ',' << h.iteration << ','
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
                            pout << spec.text << ',' << budgetName << ',' << r << ',' << u + 1 << ',' << k << ','
                                 << pts[k].x << ',' << pts[k].y << ',' << pts[k].zrel << ',' << pts[k].zabs << '\n';
                    }
                std::cerr << '.' << std::flush;
            }
            std::cerr << '\n';
            csv.flush();
        }
        table.finish();
        if (hout.is_open())
            pr::checkWritten(hout, history);
        if (pout.is_open())
            pr::checkWritten(pout, pathsFile);
        return 0;
    }
    catch (const pr::BadInput &e)
    {
        std::cerr << "paper_uav: " << e.what() << "\n";
        return pr::kExitBadInput;
    }
    catch (const std::exception &e)
    {
        std::cerr << "paper_uav: " << e.what() << "\n";
        return pr::kExitNoSolution;
    }
}
