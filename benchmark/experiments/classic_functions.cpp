// Optimizers of the core on the classical test functions (TestFunctions.h), with the
// population and iteration count fixed as the reference's own benchmark runs them (not an
// evaluation budget). Writes the CSV of mcoa_cec2014 (algorithm, function, run, seed, error,
// evaluations; error = best - f*, function = the index below), so benchmark/analysis/cec2014_stats.py
// gives the per-function table and the rank-sum verdicts; the raw best is f* + error.
//
//   ./build/benchmark/mcoa_classic --functions schwefel --dim 30 --population 30
//       --iterations 500 --runs 25 --algorithms MCOA,MCOA/food_ratio=sign_safe
//
// An optimizer is NAME or NAME/param=value/... (parameters of Algorithm::params()).
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>

#include "ompl_mcoa/optim/Registry.h"
#include "ompl_mcoa/optim/TestFunctions.h"
#include "ompl_mcoa/programs/Cli.h"
#include "ompl_mcoa/programs/CommandLine.h"
#include "ompl_mcoa/programs/Output.h"
#include "ompl_mcoa/programs/PlannerSpec.h"

namespace po = boost::program_options;
namespace pr = ompl_mcoa::programs;
using namespace ompl_mcoa::optim;

namespace
{
    struct Function
    {
        const char *name;
        TestFunction fn;
        double bound;        ///< the box is [-bound, bound]^D
        double fstarPerDim;  ///< f* / D (0 except Schwefel 2.26)
    };
    // Index = position + 1 (the CSV's function column). Unshifted, as the reference runs them.
    const Function kFunctions[] = {
        {"sphere", TestFunction::Sphere, 100.0, 0.0},
        {"rosenbrock", TestFunction::Rosenbrock, 30.0, 0.0},
        {"rastrigin", TestFunction::Rastrigin, 5.12, 0.0},
        {"ackley", TestFunction::Ackley, 32.0, 0.0},
        {"griewank", TestFunction::Griewank, 600.0, 0.0},
        {"schwefel", TestFunction::Schwefel226, 500.0, -418.9828872724338},
    };

    /// The command line, checked.
    struct Request
    {
        std::size_t dim = 0, pop = 0, iterations = 0;
        unsigned runs = 0;
        std::vector<std::size_t> chosen;  ///< indices into kFunctions
        std::vector<pr::PlannerSpec> specs;
        std::string out;
    };

    /// --functions: indices into kFunctions. Throws BadInput.
    std::vector<std::size_t> chooseFunctions(const std::string &functions)
    {
        std::vector<std::size_t> chosen;
        for (const auto &name : pr::splitList(functions, ','))
        {
            bool found = false;
            for (std::size_t k = 0; k < std::size(kFunctions); ++k)
                if (name == "all" || name == kFunctions[k].name)
                {
                    chosen.push_back(k);
                    found = true;
                }
            if (!found)
                throw pr::BadInput("--functions: unknown '" + name +
                                   "' (sphere, rosenbrock, rastrigin, ackley, griewank, schwefel, all)");
        }
        if (chosen.empty())
            throw pr::BadInput("--functions names no function");
        return chosen;
    }

    /// Reads the command line into \p rq; an exit code when the program is done (--help,
    /// --version, bad input).
    std::optional<int> parseCommandLine(int argc, char **argv, Request &rq)
    {
        std::string functions = "all", algorithms = "MCOA,COA", dimText, popText, iterationsText, runsText;
        po::options_description desc("mcoa_classic options");
        desc.add_options()("help,h", "this help")(
            "functions", po::value(&functions)->default_value("all"),
            "comma-separated: sphere, rosenbrock, rastrigin, ackley, griewank, schwefel (2.26, negative form), or all")(
            "dim", po::value(&dimText)->default_value("30"),
            "dimension D, 1..1000")("population", po::value(&popText)->default_value("30"), "population size N")(
            "iterations", po::value(&iterationsText)->default_value("500"),
            "iterations T, 1..100000")("runs", po::value(&runsText)->default_value("25"),
                                       "runs per function and optimizer, 1..100000; run r has seed r + 1")(
            "algorithms", po::value(&algorithms)->default_value("MCOA,COA"),
            "comma-separated optimizer specs NAME[/param=value...]")("out", po::value(&rq.out),
                                                                     "CSV file (default: stdout)");
        try
        {
            po::variables_map vm;
            if (!pr::readCommandLine(argc, argv, desc, vm))
                return pr::kExitOk;
            rq.dim = pr::parseInteger("--dim", dimText, 1, 1000);
            rq.pop = pr::parseOptimizerCount("--population", popText, "population_size");
            pr::checkPopulationMemory(rq.pop, rq.dim);
            rq.iterations = pr::parseInteger("--iterations", iterationsText, 1, 100000);
            rq.runs = static_cast<unsigned>(pr::parseInteger("--runs", runsText, 1, 100000));
            rq.chosen = chooseFunctions(functions);
            rq.specs = pr::parseOptimizerSpecs(algorithms, "--algorithms");
            for (const auto &spec : rq.specs)
            {
                // A bad parameter or a population below the optimizer's minimum is refused before
                // anything is written.
                auto a = createAlgorithm(spec.name);
                pr::applyParams(*a, spec);
                pr::checkMinimumPopulation(*a, spec, rq.pop);
            }
        }
        catch (const std::exception &e)
        {
            std::cerr << "mcoa_classic: " << e.what() << "\n";
            return pr::kExitBadInput;
        }
        return std::nullopt;
    }

    /// The runs of one optimizer on function k, one CSV row each.
    void runFunction(const Request &rq, std::size_t k, const Problem &problem, const pr::PlannerSpec &spec,
                     std::ostream &os)
    {
        const Function &f = kFunctions[k];
        const double fstar = f.fstarPerDim * static_cast<double>(rq.dim);
        for (unsigned r = 0; r < rq.runs; ++r)
        {
            auto a = createAlgorithm(spec.name);
            pr::applyParams(*a, spec);
            a->setPopulationSize(rq.pop);
            a->setSeed(r + 1);
            Budget b;
            b.iterations = rq.iterations;
            const Result res = a->run(problem, b);
            char line[512];
            std::snprintf(line, sizeof line, "%s,%zu,%u,%u,%.10e,%zu\n", spec.text.c_str(), k + 1, r, r + 1,
                          res.bestValue - fstar, res.evaluations);
            os << line;
        }
        std::fprintf(stderr, "%s %s done\n", f.name, spec.text.c_str());
    }
}  // namespace

int main(int argc, char **argv)
{
    Request rq;
    if (const auto done = parseCommandLine(argc, argv, rq))
        return *done;
    try
    {
        pr::TableOutput table(rq.out);
        std::ostream &os = table.stream();
        os << "algorithm,function,run,seed,error,evaluations\n";
        for (const std::size_t k : rq.chosen)
        {
            const Function &f = kFunctions[k];
            const auto problem = makeTestProblem(f.fn, rq.dim, -f.bound, f.bound);
            for (const auto &spec : rq.specs)
                runFunction(rq, k, *problem, spec, os);
        }
        table.finish();
    }
    catch (const std::exception &e)
    {
        std::cerr << "mcoa_classic: " << e.what() << "\n";
        return pr::kExitNoSolution;  // a failure after the input was accepted (Cli.h)
    }
    return pr::kExitOk;
}
