// MCOA against COA (or any optimizers of the core) on the CEC2014 suite shipped by pagmo2
// (Debian libpagmo-dev 2.18). Writes one CSV row per run: algorithm, function, run, seed,
// error (f - f*), evaluations. benchmark/cec2014_stats.py turns the CSV into the per-function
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
#include <fstream>
#include <iostream>
#include <pagmo/problems/cec2014.hpp>
#include <sstream>

#include "ompl_mcoa/optim/Registry.h"

namespace po = boost::program_options;
using namespace ompl_mcoa::optim;

namespace
{
    class Cec2014Problem : public Problem
    {
    public:
        Cec2014Problem(unsigned id, unsigned dim)
          : udp_(id, dim), lo_(dim, -100.0), hi_(dim, 100.0), id_(id), x_(dim)
        {
        }
        std::size_t dimension() const override { return lo_.size(); }
        const std::vector<double> &lowerBounds() const override { return lo_; }
        const std::vector<double> &upperBounds() const override { return hi_; }
        double fitness(const double *x) const override
        {
            std::copy(x, x + lo_.size(), x_.begin());
            return udp_.fitness(x_)[0] - 100.0 * id_;
        }
        std::string name() const override { return "CEC2014 F" + std::to_string(id_); }

    private:
        pagmo::cec2014 udp_;
        std::vector<double> lo_, hi_;
        unsigned id_;
        mutable std::vector<double> x_;  // single-threaded use only (threads = 1)
    };
}  // namespace

int main(int argc, char **argv)
{
    unsigned dim = 10, runs = 51, first = 1, last = 30;
    std::size_t pop = 50;
    std::string algorithms = "MCOA,COA", out;
    po::options_description desc("mcoa_cec2014 options");
    desc.add_options()("help,h", "this help")("dim", po::value(&dim)->default_value(10), "dimension (10, 20, 30, 50, 100)")(
        "runs", po::value(&runs)->default_value(51), "runs per function")(
        "first", po::value(&first)->default_value(1), "first function")("last", po::value(&last)->default_value(30),
                                                                          "last function")(
        "population", po::value(&pop)->default_value(50), "population size")(
        "algorithms", po::value(&algorithms)->default_value("MCOA,COA"), "comma-separated optimizer names")(
        "out", po::value(&out), "CSV file (default: stdout)");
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
        if (first < 1 || last > 30 || first > last)
            throw std::invalid_argument("functions must satisfy 1 <= first <= last <= 30");
        std::vector<std::string> names;
        std::stringstream ss(algorithms);
        for (std::string n; std::getline(ss, n, ',');)
            names.push_back(createAlgorithm(n)->name());

        std::ofstream file;
        if (!out.empty())
        {
            file.open(out);
            if (!file)
                throw std::runtime_error("cannot write " + out);
        }
        std::ostream &os = out.empty() ? std::cout : file;
        os << "algorithm,function,run,seed,error,evaluations\n";
        const std::size_t budget = 10000u * dim;
        for (unsigned f = first; f <= last; ++f)
        {
            Cec2014Problem p(f, dim);
            for (const auto &name : names)
            {
                const double perIter = name == "MCOA"  ? 108.3 / 50.0 * double(pop)
                                       : name == "COA" ? 83.3 / 50.0 * double(pop)
                                                       : double(pop);
                for (unsigned r = 0; r < runs; ++r)
                {
                    auto a = createAlgorithm(name);
                    a->setPopulationSize(pop);
                    const std::uint64_t seed = 100000u * f + r + 1;
                    a->setSeed(seed);
                    Budget b;
                    b.evaluations = budget;
                    b.iterations = static_cast<std::size_t>(double(budget - pop) / perIter) + 1;
                    const Result res = a->run(p, b);
                    char line[256];
                    std::snprintf(line, sizeof line, "%s,%u,%u,%llu,%.10e,%zu\n", name.c_str(), f, r,
                                  static_cast<unsigned long long>(seed), res.bestValue, res.evaluations);
                    os << line;
                }
                std::fprintf(stderr, "F%u %s done\n", f, name.c_str());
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
