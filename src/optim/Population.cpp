#include "ompl_mcoa/optim/Population.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace ompl_mcoa::optim
{
    std::size_t Population::bestIndex() const
    {
        std::size_t b = 0;
        for (std::size_t i = 1; i < f.size(); ++i)
            if (f[i] < f[b])
                b = i;
        return b;
    }

    void Population::copyRow(std::size_t i, double *out) const
    {
        std::copy_n(row(i), dim, out);
    }

    void Population::setRow(std::size_t i, const double *src, double fitness)
    {
        std::copy_n(src, dim, row(i));
        f[i] = fitness;
    }

    void clamp(double *x, const std::vector<double> &lo, const std::vector<double> &hi)
    {
        const std::size_t d = lo.size();
        for (std::size_t j = 0; j < d; ++j)
            x[j] = std::max(lo[j], std::min(hi[j], x[j]));
    }

    bool inBounds(const double *x, const std::vector<double> &lo, const std::vector<double> &hi)
    {
        for (std::size_t j = 0; j < lo.size(); ++j)
            if (!(x[j] >= lo[j] && x[j] <= hi[j]))
                return false;
        return true;
    }

    bool greedyReplace(Population &pop, std::size_t i, const double *xnew, double fnew)
    {
        if (!(fnew < pop.f[i]))
            return false;
        pop.setRow(i, xnew, fnew);
        return true;
    }

    std::vector<std::size_t> rankByFitness(const std::vector<double> &f)
    {
        std::vector<std::size_t> idx(f.size());
        std::iota(idx.begin(), idx.end(), std::size_t{0});
        std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return f[a] < f[b]; });
        return idx;
    }

    void centroid(const Population &pop, double *out)
    {
        std::fill_n(out, pop.dim, 0.0);
        const std::size_t n = pop.size();
        for (std::size_t i = 0; i < n; ++i)
        {
            const double *r = pop.row(i);
            for (std::size_t j = 0; j < pop.dim; ++j)
                out[j] += r[j];
        }
        for (std::size_t j = 0; j < pop.dim; ++j)
            out[j] /= static_cast<double>(n);
    }

    void centroid(const Population &pop, const std::vector<std::size_t> &rows, double *out)
    {
        std::fill_n(out, pop.dim, 0.0);
        for (std::size_t i : rows)
        {
            const double *r = pop.row(i);
            for (std::size_t j = 0; j < pop.dim; ++j)
                out[j] += r[j];
        }
        for (std::size_t j = 0; j < pop.dim; ++j)
            out[j] /= static_cast<double>(rows.size());
    }

    void uniformPoint(Rng &rng, const std::vector<double> &lo, const std::vector<double> &hi, double *out)
    {
        for (std::size_t j = 0; j < lo.size(); ++j)
            out[j] = lo[j] + rng.uniform() * (hi[j] - lo[j]);
    }

    void uniformFill(Population &pop, Rng &rng, const std::vector<double> &lo, const std::vector<double> &hi)
    {
        for (std::size_t i = 0; i < pop.size(); ++i)
            uniformPoint(rng, lo, hi, pop.row(i));
    }

    void levyFlight(Rng &rng, double beta, double *out, std::size_t d)
    {
        const double pi = 3.14159265358979323846;
        const double sigma = std::pow(std::tgamma(1.0 + beta) * std::sin(pi * beta / 2.0) /
                                          (std::tgamma((1.0 + beta) / 2.0) * beta * std::pow(2.0, (beta - 1.0) / 2.0)),
                                      1.0 / beta);
        for (std::size_t j = 0; j < d; ++j)
        {
            const double u = rng.normal() * sigma;
            const double v = rng.normal();
            out[j] = u / std::pow(std::fabs(v), 1.0 / beta);
        }
    }

    void resampleOutOfBounds(double *x, const std::vector<double> &lo, const std::vector<double> &hi, Rng &rng)
    {
        for (std::size_t j = 0; j < lo.size(); ++j)
            if (!(x[j] >= lo[j] && x[j] <= hi[j]))
                x[j] = lo[j] + rng.uniform() * (hi[j] - lo[j]);
    }

    double cauchy(Rng &rng)
    {
        const double pi = 3.14159265358979323846;
        return std::tan(pi * (rng.uniform() - 0.5));
    }

    std::size_t worstIndex(const Population &pop)
    {
        std::size_t w = 0;
        for (std::size_t i = 1; i < pop.size(); ++i)
            if (pop.f[i] > pop.f[w])
                w = i;
        return w;
    }

    void sortByFitness(Population &pop)
    {
        const auto order = rankByFitness(pop.f);
        Population sorted(pop.size(), pop.dim);
        for (std::size_t k = 0; k < order.size(); ++k)
            sorted.setRow(k, pop.row(order[k]), pop.f[order[k]]);
        pop = std::move(sorted);
    }
}  // namespace ompl_mcoa::optim
