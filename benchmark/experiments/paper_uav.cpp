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

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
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

    /// The options as written (converted by readRequest()).
    struct OptionText
    {
        std::string algorithms = "all", budgetText = "paper", out, history, range, pathsFile, worldFile, runsText,
                    populationText, iterationsText, uavsText, seedText, historyPointsText;
    };

    /// The command line, checked.
    struct Request
    {
        std::vector<pr::PlannerSpec> specs;
        std::size_t runs = 0, population = 0, iterations = 0, historyPoints = 0, first = 0, last = 0;
        std::uint64_t seed = 1;
        unsigned uavs = 0;
        std::size_t evalBudget = optim::Budget::unlimited;
        std::string budgetName = "paper", out, history, pathsFile, worldFile;
    };

    po::options_description describeOptions(OptionText &o)
    {
        po::options_description desc("paper_uav: the paper's 5-UAV cost, every optimizer, seeded runs -> CSV\nOptions");
        desc.add_options()("help,h", "this help")("list", "list the optimizers and their parameters")(
            "algorithms", po::value(&o.algorithms)->default_value("all"),
            "comma-separated optimizer specs NAME[/param=value...], or 'all'")(
            "runs", po::value(&o.runsText)->default_value("30"), "runs per optimizer, 1..100000")(
            "run-range", po::value(&o.range), "a:b: only runs a..b-1 (shards; seeds stay base + run)")(
            "seed", po::value(&o.seedText)->default_value("1"),
            "base seed: run r uses seed + r; seed + runs - 1 must not exceed 4294967295")(
            "budget", po::value(&o.budgetText)->default_value("paper"),
            "paper (population x iterations) or evals=N (N evaluations each)")(
            "population", po::value(&o.populationText)->default_value("50"),
            "population size")("iterations", po::value(&o.iterationsText)->default_value("1000"),
                               "iterations of the paper budget, 1..1000000")(
            "uavs", po::value(&o.uavsText)->default_value("5"),
            "UAVs optimised jointly (paper: 5), 1..50")("out", po::value(&o.out), "CSV of the runs (default: stdout)")(
            "history", po::value(&o.history),
            "CSV of the convergence (evaluations, best, best's cost per UAV) of each run")(
            "paths", po::value(&o.pathsFile),
            "CSV of the decoded paths (start, waypoints, goal) of each run's best point")(
            "world", po::value(&o.worldFile),
            "JSON description of the world (terrain grid, threats, start, goal) for plots")(
            "history-points", po::value(&o.historyPointsText)->default_value("100"),
            "history entries kept per run, 1..1000000");
        return desc;
    }

    void printOptimizerList()
    {
        for (const auto &info : optim::listAlgorithms())
        {
            std::cout << info.name << ": " << info.description << "\n";
            auto a = optim::createAlgorithm(info.name);
            for (const auto &p : a->params().all())
                std::cout << "    " << p.name << " = " << p.get() << "  (" << p.description << ")\n";
        }
    }

    /// Converts the options' text (Cli.h's strict parsers). Throws BadInput.
    Request readRequest(const OptionText &o)
    {
        Request rq;
        rq.runs = pr::parseInteger("--runs", o.runsText, 1, 100000);
        rq.seed = pr::parseInteger("--seed", o.seedText, pr::kMinSeed, pr::kMaxSeed - (rq.runs - 1));
        rq.population = pr::parseOptimizerCount("--population", o.populationText, "population_size");
        rq.iterations = pr::parseInteger("--iterations", o.iterationsText, 1, 1000000);
        rq.uavs = static_cast<unsigned>(pr::parseInteger("--uavs", o.uavsText, 1, 50));
        rq.historyPoints = pr::parseInteger("--history-points", o.historyPointsText, 1, 1000000);
        std::tie(rq.first, rq.last) = pr::parseRunRange(o.range, rq.runs);
        if (o.algorithms == "all")
            for (const auto &info : optim::listAlgorithms())
                rq.specs.push_back(pr::parseOptimizerSpec(info.name));
        else
            rq.specs = pr::parseOptimizerSpecs(o.algorithms, "--algorithms");
        if (o.budgetText.rfind("evals=", 0) == 0)
        {
            rq.evalBudget = pr::parseInteger("--budget evals", o.budgetText.substr(6), 1, 1000000000000ULL);
            rq.budgetName = o.budgetText;
        }
        else if (o.budgetText != "paper")
            throw pr::BadInput("--budget '" + o.budgetText + "': expected paper or evals=N");
        rq.out = o.out;
        rq.history = o.history;
        rq.pathsFile = o.pathsFile;
        rq.worldFile = o.worldFile;
        return rq;
    }

    /// Reads the command line into \p rq; an exit code when the program is done (--help,
    /// --version, --list). Throws BadInput.
    std::optional<int> parseCommandLine(int argc, char **argv, Request &rq)
    {
        OptionText o;
        const po::options_description desc = describeOptions(o);
        po::variables_map vm;
        if (!pr::readCommandLine(argc, argv, desc, vm))
            return pr::kExitOk;
        if (vm.count("list"))
        {
            printOptimizerList();
            return 0;
        }
        rq = readRequest(o);
        return std::nullopt;
    }

    /// The CSV files: the runs (a file or stdout), and the history and paths when asked for;
    /// the world's description is written at once.
    struct Outputs
    {
        Outputs(const Request &rq, const worlds::uav::World &world, const worlds::uav::PaperCost &problem)
          : table(rq.out), csv(table.stream())
        {
            if (!rq.history.empty())
            {
                hout = pr::openOutput(rq.history);
                hout << "algorithm,budget,run,iteration,evaluations,best";
                for (unsigned u = 1; u <= problem.uavs(); ++u)
                    hout << ",uav" << u;
                hout << '\n';
            }
            if (!rq.pathsFile.empty())
            {
                pout = pr::openOutput(rq.pathsFile);
                pout << "algorithm,budget,run,uav,point,x,y,z_rel,z_abs\n";
                pout.precision(10);
            }
            if (!rq.worldFile.empty())
            {
                std::ofstream wout = pr::openOutput(rq.worldFile);
                wout << worlds::uav::UavScenario(world, "paper-uav").describe().dump() << '\n';
                pr::checkWritten(wout, rq.worldFile);
            }
            csv << "algorithm,optimizer,budget,run,seed,population,schedule_T,iterations,evaluations,stop,"
                   "J1,J2,J3,J4,total,collisions,time_s,cpu_s\n";
            csv.precision(10);
            hout.precision(10);
        }

        /// Checks every file was written (after the last row).
        void finish(const Request &rq)
        {
            table.finish();
            if (hout.is_open())
                pr::checkWritten(hout, rq.history);
            if (pout.is_open())
                pr::checkWritten(pout, rq.pathsFile);
        }

        pr::TableOutput table;
        std::ostream &csv;
        std::ofstream hout, pout;
    };

    /// Per-UAV cost of the best point after each history entry: the improvement callback keeps
    /// the best point, the iteration callback (one call per entry) scores it when it changed.
    /// Only observes: the run is the same without it.
    class UavCostHistory
    {
    public:
        UavCostHistory(optim::Algorithm &alg, const worlds::uav::PaperCost &problem) : problem_(problem)
        {
            alg.setImprovementCallback(
                [this](const double *x, double)
                {
                    best_.assign(x, x + problem_.dimension());
                    changed_ = true;
                });
            alg.setIterationCallback([this](const optim::HistoryEntry &) { onIteration(); });
        }

        /// One entry per history entry: the cost of each UAV's path.
        const std::vector<std::vector<double>> &costs() const
        {
            return uavCosts_;
        }

    private:
        void onIteration()
        {
            if (changed_ || uavCosts_.empty())
            {
                std::vector<double> c(problem_.uavs(), std::numeric_limits<double>::quiet_NaN());
                if (!best_.empty())
                {
                    const auto terms = problem_.evaluateAll(best_.data());
                    for (std::size_t u = 0; u < c.size(); ++u)
                        c[u] = terms[u].cost;
                }
                uavCosts_.push_back(std::move(c));
                changed_ = false;
            }
            else
                uavCosts_.push_back(uavCosts_.back());
        }

        const worlds::uav::PaperCost &problem_;
        std::vector<double> best_;
        bool changed_{false};
        std::vector<std::vector<double>> uavCosts_;
    };

    /// The history rows of one run: at most about --history-points entries, the last one always.
    void writeHistory(std::ostream &hout, const Request &rq, const pr::PlannerSpec &spec, std::size_t r,
                      const optim::Result &res, const std::vector<std::vector<double>> &uavCosts, unsigned uavs)
    {
        const std::size_t n = res.history.size();
        const std::size_t stride = std::max<std::size_t>(1, n / std::max<std::size_t>(1, rq.historyPoints));
        for (std::size_t k = 0; k < n; ++k)
            if (k % stride == 0 || k + 1 == n)
            {
                const auto &h = res.history[k];
                hout << spec.text << ',' << rq.budgetName << ',' << r << ',' << h.iteration << ',' << h.evaluations
                     << ',' << h.best;
                for (std::size_t u = 0; u < uavs; ++u)
                    hout << ',' << (k < uavCosts.size() ? uavCosts[k][u] : std::nan(""));
                hout << '\n';
            }
    }

    /// The decoded path of every UAV of the run's best point.
    void writePaths(std::ostream &pout, const Request &rq, const pr::PlannerSpec &spec, std::size_t r,
                    const optim::Result &res, const worlds::uav::PaperCost &problem)
    {
        for (unsigned u = 0; u < problem.uavs(); ++u)
        {
            const auto pts = problem.decode(res.bestPoint.data() + u * problem.blockSize());
            for (std::size_t k = 0; k < pts.size(); ++k)
                pout << spec.text << ',' << rq.budgetName << ',' << r << ',' << u + 1 << ',' << k << ',' << pts[k].x
                     << ',' << pts[k].y << ',' << pts[k].zrel << ',' << pts[k].zabs << '\n';
        }
    }

    /// Run r of one optimizer with schedule T: its CSV row, and its history and paths rows.
    void runOnce(const Request &rq, const pr::PlannerSpec &spec, std::size_t r, std::size_t T,
                 const worlds::uav::PaperCost &problem, Outputs &files)
    {
        auto alg = make(spec, rq.population, rq.seed + r);
        std::optional<UavCostHistory> uavCosts;
        if (files.hout.is_open())
            uavCosts.emplace(*alg, problem);
        optim::Budget b;
        b.iterations = T;
        b.evaluations = rq.evalBudget;
        const auto t0 = std::chrono::steady_clock::now();
        const double c0 = threadCpuSeconds();
        const auto res = alg->run(problem, b);
        const double cpu = threadCpuSeconds() - c0;
        const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const auto terms =
            res.bestPoint.empty() ? worlds::uav::PaperCostTerms{} : problem.evaluate(res.bestPoint.data());
        files.csv << spec.text << ',' << spec.name << ',' << rq.budgetName << ',' << r << ',' << rq.seed + r << ','
                  << rq.population << ',' << T << ',' << res.iterations << ',' << res.evaluations << ','
                  << optim::toString(res.reason) << ',' << terms.J1 << ',' << terms.J2 << ',' << terms.J3 << ','
                  << terms.J4 << ',' << res.bestValue << ',' << terms.collisions << ',' << secs << ',' << cpu << '\n';
        if (files.hout.is_open() && !res.history.empty())
            writeHistory(files.hout, rq, spec, r, res, uavCosts->costs(), problem.uavs());
        if (files.pout.is_open() && !res.bestPoint.empty())
            writePaths(files.pout, rq, spec, r, res, problem);
    }

    /// Every run of every optimizer, in order.
    void runAll(const Request &rq, const worlds::uav::PaperCost &problem, Outputs &files)
    {
        for (const auto &spec : rq.specs)
        {
            const std::size_t T =
                rq.evalBudget == optim::Budget::unlimited ?
                    rq.iterations :
                    pr::scheduleFor(*make(spec, rq.population, rq.seed), problem, rq.iterations, rq.evalBudget);
            std::cerr << spec.text << " (" << rq.budgetName << ", T = " << T << "): runs " << rq.first << ".."
                      << rq.last - 1 << std::flush;
            for (std::size_t r = rq.first; r < rq.last; ++r)
            {
                runOnce(rq, spec, r, T, problem, files);
                std::cerr << '.' << std::flush;
            }
            std::cerr << '\n';
            files.csv.flush();
        }
    }
}  // namespace

int main(int argc, char **argv)
{
    try
    {
        Request rq;
        if (const auto done = parseCommandLine(argc, argv, rq))
            return *done;
        const auto world = worlds::uav::World::paper();
        const worlds::uav::PaperCost problem(world, rq.uavs);
        for (const auto &spec : rq.specs)
        {
            // Refuses a bad parameter or a population too small or too large before anything is
            // written.
            const auto a = make(spec, rq.population, rq.seed);
            pr::checkMinimumPopulation(*a, spec, a->populationSize());
            pr::checkPopulationMemory(a->populationSize(), problem.dimension());
        }
        Outputs files(rq, world, problem);
        runAll(rq, problem, files);
        files.finish(rq);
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
