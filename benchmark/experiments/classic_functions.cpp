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
#include <boost/program_options.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "ompl_mcoa/optim/Registry.h"
#include "ompl_mcoa/optim/TestFunctions.h"

namespace po = boost::program_options;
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

    std::vector<std::string> split(const std::string &s, char c)
    {
        std::vector<std::string> out;
        std::stringstream ss(s);
        for (std::string part; std::getline(ss, part, c);)
            if (!part.empty())
                out.push_back(part);
        return out;
    }

    AlgorithmPtr make(const std::string &spec)
    {
        const auto parts = split(spec, '/');
        if (parts.empty())
            throw std::invalid_argument("empty optimizer spec");
        auto a = createAlgorithm(parts[0]);
        for (std::size_t i = 1; i < parts.size(); ++i)
        {
            const auto eq = parts[i].find('=');
            if (eq == std::string::npos || eq == 0)
                throw std::invalid_argument("optimizer '" + spec + "': '" + parts[i] + "' is not param=value");
            a->params().set(parts[i].substr(0, eq), parts[i].substr(eq + 1));
        }
        return a;
    }
}  // namespace

int main(int argc, char **argv)
{
    std::size_t dim = 30, pop = 30, iterations = 500;
    unsigned runs = 25;
    std::string functions = "all", algorithms = "MCOA,COA", out;
    po::options_description desc("mcoa_classic options");
    desc.add_options()("help,h", "this help")(
        "functions", po::value(&functions)->default_value("all"),
        "comma-separated: sphere, rosenbrock, rastrigin, ackley, griewank, schwefel (2.26, negative form), or all")(
        "dim", po::value(&dim)->default_value(30),
        "dimension D (1..1000)")("population", po::value(&pop)->default_value(30), "population size N")(
        "iterations", po::value(&iterations)->default_value(500), "iterations T (1..100000)")(
        "runs", po::value(&runs)->default_value(25), "runs per function and optimizer; run r has seed r + 1")(
        "algorithms", po::value(&algorithms)->default_value("MCOA,COA"),
        "comma-separated optimizers, NAME or NAME/param=value/...")("out", po::value(&out),
                                                                    "CSV file (default: stdout)");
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
        if (dim < 1 || dim > 1000)
            throw std::invalid_argument("--dim " + std::to_string(dim) + " is outside [1, 1000]");
        if (iterations < 1 || iterations > 100000)
            throw std::invalid_argument("--iterations " + std::to_string(iterations) + " is outside [1, 100000]");
        if (runs < 1)
            throw std::invalid_argument("--runs must be at least 1");
        std::vector<std::size_t> chosen;
        for (const auto &name : split(functions, ','))
        {
            bool found = false;
            for (std::size_t k = 0; k < std::size(kFunctions); ++k)
                if (name == "all" || name == kFunctions[k].name)
                {
                    chosen.push_back(k);
                    found = true;
                }
            if (!found)
                throw std::invalid_argument("--functions: unknown '" + name +
                                            "' (sphere, rosenbrock, rastrigin, ackley, griewank, schwefel, all)");
        }
        const auto specs = split(algorithms, ',');
        if (specs.empty())
            throw std::invalid_argument("--algorithms names no optimizer");
        for (const auto &s : specs)
        {
            auto a = make(s);  // refuses a bad name or parameter before anything is written
            a->setPopulationSize(pop);
            if (pop < a->minPopulationSize())
                throw std::invalid_argument(s + ": --population " + std::to_string(pop) + " is below its minimum " +
                                            std::to_string(a->minPopulationSize()));
        }

        std::ofstream file;
        if (!out.empty())
        {
            file.open(out);
            if (!file)
                throw std::runtime_error("cannot write " + out);
        }
        std::ostream &os = out.empty() ? std::cout : file;
        os << "algorithm,function,run,seed,error,evaluations\n";
        for (const std::size_t k : chosen)
        {
            const Function &f = kFunctions[k];
            const auto problem = makeTestProblem(f.fn, dim, -f.bound, f.bound);
            const double fstar = f.fstarPerDim * static_cast<double>(dim);
            for (const auto &spec : specs)
            {
                for (unsigned r = 0; r < runs; ++r)
                {
                    auto a = make(spec);
                    a->setPopulationSize(pop);
                    a->setSeed(r + 1);
                    Budget b;
                    b.iterations = iterations;
                    const Result res = a->run(*problem, b);
                    char line[512];
                    std::snprintf(line, sizeof line, "%s,%zu,%u,%u,%.10e,%zu\n", spec.c_str(), k + 1, r, r + 1,
                                  res.bestValue - fstar, res.evaluations);
                    os << line;
                }
                std::fprintf(stderr, "%s %s done\n", f.name, spec.c_str());
            }
        }
    }
    catch (const std::exception &e)
    {
        std::cerr << "error: " << e.what() << "\n";
        return 2;
    }
    return 0;
}
