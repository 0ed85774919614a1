#include "ompl_mcoa/optim/TestFunctions.h"

#include <cmath>
#include <stdexcept>

#include "ompl_mcoa/optim/Rng.h"

namespace ompl_mcoa::optim
{
    namespace
    {
        constexpr double kPi = 3.14159265358979323846;
        const char *label(TestFunction fn)
        {
            switch (fn)
            {
                case TestFunction::Sphere:
                    return "sphere";
                case TestFunction::Rosenbrock:
                    return "rosenbrock";
                case TestFunction::Rastrigin:
                    return "rastrigin";
                case TestFunction::Ackley:
                    return "ackley";
                case TestFunction::Griewank:
                    return "griewank";
                case TestFunction::Schwefel226:
                    return "schwefel2.26";
            }
            return "?";
        }
    }  // namespace

    double evaluateTestFunction(TestFunction fn, const double *z, std::size_t d)
    {
        double s = 0.0;
        switch (fn)
        {
            case TestFunction::Sphere:
                for (std::size_t j = 0; j < d; ++j)
                    s += z[j] * z[j];
                return s;
            case TestFunction::Rosenbrock:
                // Optimum at z = 0 (the classical form shifted by one).
                for (std::size_t j = 0; j + 1 < d; ++j)
                {
                    const double a = z[j] + 1.0, b = z[j + 1] + 1.0;
                    s += 100.0 * (b - a * a) * (b - a * a) + (a - 1.0) * (a - 1.0);
                }
                return s;
            case TestFunction::Rastrigin:
                for (std::size_t j = 0; j < d; ++j)
                    s += z[j] * z[j] - 10.0 * std::cos(2.0 * kPi * z[j]) + 10.0;
                return s;
            case TestFunction::Ackley:
            {
                double c = 0.0;
                for (std::size_t j = 0; j < d; ++j)
                {
                    s += z[j] * z[j];
                    c += std::cos(2.0 * kPi * z[j]);
                }
                const double n = static_cast<double>(d);
                return -20.0 * std::exp(-0.2 * std::sqrt(s / n)) - std::exp(c / n) + 20.0 + std::exp(1.0);
            }
            case TestFunction::Griewank:
            {
                double prod = 1.0;
                for (std::size_t j = 0; j < d; ++j)
                {
                    s += z[j] * z[j] / 4000.0;
                    prod *= std::cos(z[j] / std::sqrt(static_cast<double>(j + 1)));
                }
                return 1.0 + s - prod;
            }
            case TestFunction::Schwefel226:
                for (std::size_t j = 0; j < d; ++j)
                    s -= z[j] * std::sin(std::sqrt(std::fabs(z[j])));
                return s;
        }
        return s;
    }

    std::unique_ptr<FunctionProblem> makeTestProblem(TestFunction fn, std::size_t dim, double lo, double hi,
                                                     std::vector<double> shift)
    {
        if (!shift.empty() && shift.size() != dim)
            throw std::invalid_argument("makeTestProblem: shift has the wrong size");
        std::string name = std::string(shift.empty() ? "" : "shifted ") + label(fn) + " D=" + std::to_string(dim);
        return std::make_unique<FunctionProblem>(
            dim, lo, hi,
            [fn, shift](const double *x, std::size_t d)
            {
                if (shift.empty())
                    return evaluateTestFunction(fn, x, d);
                double z[512];
                std::vector<double> big;
                double *zp = z;
                if (d > 512)
                {
                    big.resize(d);
                    zp = big.data();
                }
                for (std::size_t j = 0; j < d; ++j)
                    zp[j] = x[j] - shift[j];
                return evaluateTestFunction(fn, zp, d);
            },
            name);
    }

    std::vector<double> testShift(std::size_t dim, double a, std::uint64_t seed)
    {
        Rng rng(seed);
        std::vector<double> s(dim);
        for (auto &v : s)
            v = rng.uniform(-a, a);
        return s;
    }
}  // namespace ompl_mcoa::optim
