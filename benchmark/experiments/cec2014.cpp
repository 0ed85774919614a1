// MCOA against COA (or any optimizers of the core) on the CEC2014 suite shipped by pagmo2
// (Debian libpagmo-dev 2.18). Writes one CSV row per run: algorithm, function, run, seed,
// error (f - f*), evaluations. benchmark/analysis/cec2014_stats.py turns the CSV into the per-function
// mean-error table and the Wilcoxon rank-sum win/tie/loss count.
//
//   ./build/benchmark/mcoa_cec2014 --dim 10 --runs 51 --out results/cec2014-d10.csv
//
// Budget: 10,000 * D evaluations per run (the CEC2014 rule), population 50. The iteration
// count T that sets the algorithms' schedules (MCOA's C = 2 - t/T, ...) is chosen so that the
// schedule ends when the evaluation budget does: T = budget / (evaluations per iteration),
// with MCOA's 108.3 / 50 * N and COA's 83.3 / 50 * N per iteration (measured, see
// tests/optim/test_crayfish.cpp); other optimizers use --evals-per-iteration or N.
#include <boost/program_options.hpp>
#include <cstdio>
#include <iostream>
#include <optional>
#include <pagmo/problems/cec2014.hpp>
#include <sstream>

#include "ompl_mcoa/optim/Registry.h"
#include "ompl_mcoa/programs/Cli.h"
#include "ompl_mcoa/programs/CommandLine.h"
#include "ompl_mcoa/programs/Output.h"
#include "ompl_mcoa/programs/PlannerSpec.h"

namespace po = boost::program_options;
namespace pr = ompl_mcoa::programs;
using namespace ompl_mcoa::optim;

namespace
{
    class Cec2014Problem : public Problem
    {
    public:
        Cec2014Problem(unsigned id, unsigned dim) : udp_(id, dim), lo_(dim, -100.0), hi_(dim, 100.0), id_(id), x_(dim)
        {
        }
        std::size_t dimension() const override
        {
            return lo_.size();
        }
        const std::vector<double> &lowerBounds() const override
        {
            return lo_;
        }
        const std::vector<double> &upperBounds() const override
        {
            return hi_;
        }
        double fitness(const double *x) const override
        {
            std::copy(x, x + lo_.size(), x_.begin());
            return udp_.fitness(x_)[0] - 100.0 * id_;
        }
        std::string name() const override
        {
            return "CEC2014 F" + std::to_string(id_);
        }

    private:
        pagmo::cec2014 udp_;
        std::vector<double> lo_, hi_;
        unsigned id_;
        mutable std::vector<double> x_;  // single-threaded use only (threads = 1)
    };

    /// The command line, checked.
    struct Request
    {
        unsigned dim = 0, runs = 0, first = 0, last = 0;
        std::size_t pop = 0;
        std::vector<pr::PlannerSpec> specs;
        std::string out;
    };

    /// Reads the command line into \p rq; an exit code when the program is done (--help,
    /// --version, bad input).
    std::optional<int> parseCommandLine(int argc, char **argv, Request &rq)
    {
        std::string algorithms = "MCOA,COA", dimText, runsText, firstText, lastText, popText;
        po::options_description desc("mcoa_cec2014 options");
        desc.add_options()("help,h", "this help")("dim", po::value(&dimText)->default_value("10"),
                                                  "dimension (2, 10, 20, 30, 50, 100)")(
            "runs", po::value(&runsText)->default_value("51"),
            "runs per function, 1..1000")("first", po::value(&firstText)->default_value("1"), "first function, 1..30")(
            "last", po::value(&lastText)->default_value("30"),
            "last function, first..30")("population", po::value(&popText)->default_value("50"), "population size")(
            "algorithms", po::value(&algorithms)->default_value("MCOA,COA"),
            "comma-separated optimizer specs NAME[/param=value...]")("out", po::value(&rq.out),
                                                                     "CSV file (default: stdout)");
        try
        {
            po::variables_map vm;
            if (!pr::readCommandLine(argc, argv, desc, vm))
                return pr::kExitOk;
            rq.dim = static_cast<unsigned>(pr::parseInteger("--dim", dimText, 2, 100));
            if (rq.dim != 2 && rq.dim != 10 && rq.dim != 20 && rq.dim != 30 && rq.dim != 50 && rq.dim != 100)
                throw pr::BadInput("--dim: " + dimText +
                                   " is not one of 2, 10, 20, 30, 50, 100 (the dimensions of "
                                   "CEC2014's data)");
            rq.runs = static_cast<unsigned>(pr::parseInteger("--runs", runsText, 1, 1000));
            rq.first = static_cast<unsigned>(pr::parseInteger("--first", firstText, 1, 30));
            rq.last = static_cast<unsigned>(pr::parseInteger("--last", lastText, rq.first, 30));
            rq.pop = pr::parseOptimizerCount("--population", popText, "population_size");
            pr::checkPopulationMemory(rq.pop, rq.dim);
            if (rq.pop >= 10000u * rq.dim)
                throw pr::BadInput("--population: " + popText + " is not below the budget of 10000 x " + dimText +
                                   " evaluations");
            rq.specs = pr::parseOptimizerSpecs(algorithms, "--algorithms");
            for (const auto &spec : rq.specs)
            {
                // A bad parameter or a population below the optimizer's minimum is refused before
                // anything runs.
                auto a = createAlgorithm(spec.name);
                pr::applyParams(*a, spec);
                pr::checkMinimumPopulation(*a, spec, rq.pop);
            }
        }
        catch (const std::exception &e)
        {
            std::cerr << "mcoa_cec2014: " << e.what() << "\n";
            return pr::kExitBadInput;
        }
        return std::nullopt;
    }

    /// The runs of one optimizer on function f, one CSV row each.
    void runFunction(const Request &rq, unsigned f, const Cec2014Problem &p, const pr::PlannerSpec &spec,
                     std::ostream &os)
    {
        const std::size_t budget = 10000u * rq.dim;
        // The row's label: the canonical name, with the parameters as written.
        const std::string label = spec.params.empty() ? spec.name : spec.name + spec.text.substr(spec.text.find('/'));
        const double perIter = spec.name == "MCOA" ? 108.3 / 50.0 * double(rq.pop) :
                               spec.name == "COA"  ? 83.3 / 50.0 * double(rq.pop) :
                                                     double(rq.pop);
        for (unsigned r = 0; r < rq.runs; ++r)
        {
            auto a = createAlgorithm(spec.name);
            a->setPopulationSize(rq.pop);
            pr::applyParams(*a, spec);
            const std::uint64_t seed = 100000u * f + r + 1;
            a->setSeed(seed);
            Budget b;
            b.evaluations = budget;
            b.iterations = static_cast<std::size_t>(double(budget - rq.pop) / perIter) + 1;
            const Result res = a->run(p, b);
            char line[256];
            std::snprintf(line, sizeof line, "%s,%u,%u,%llu,%.10e,%zu\n", label.c_str(), f, r,
                          static_cast<unsigned long long>(seed), res.bestValue, res.evaluations);
            os << line;
        }
        std::fprintf(stderr, "F%u %s done\n", f, label.c_str());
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
        for (unsigned f = rq.first; f <= rq.last; ++f)
        {
            Cec2014Problem p(f, rq.dim);
            for (const auto &spec : rq.specs)
                runFunction(rq, f, p, spec, os);
        }
        table.finish();
    }
    catch (const std::exception &e)
    {
        std::cerr << "mcoa_cec2014: " << e.what() << "\n";
        return pr::kExitNoSolution;  // a failure after the input was accepted (Cli.h)
    }
    return pr::kExitOk;
}
