#include "ompl_mcoa/optim/algorithms/STOMP.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ompl_mcoa::optim
{
    StompSmoothing::StompSmoothing(std::size_t n) : n_(std::max<std::size_t>(n, 1))
    {
        // Banded Cholesky factor of R = A^T A: R(i,i) = 6, R(i,i-1) = -4, R(i,i-2) = 1.
        l0_.assign(n_, 0.0);
        l1_.assign(n_, 0.0);
        l2_.assign(n_, 0.0);
        for (std::size_t i = 0; i < n_; ++i)
        {
            const double a = i >= 2 ? 1.0 / l0_[i - 2] : 0.0;
            const double b = i >= 1 ? (-4.0 - a * l1_[i - 1]) / l0_[i - 1] : 0.0;
            l2_[i] = a;
            l1_[i] = b;
            l0_[i] = std::sqrt(6.0 - a * a - b * b);
        }
        // Column j of R^-1 (R is symmetric): its largest element sets M's column scale, its
        // diagonal the normalisation of the noise.
        scale_.assign(n_, 0.0);
        maxVariance_ = 0.0;
        std::vector<double> e(n_);
        for (std::size_t j = 0; j < n_; ++j)
        {
            std::fill(e.begin(), e.end(), 0.0);
            e[j] = 1.0;
            solve(e.data());
            scale_[j] = 1.0 / (static_cast<double>(n_) * *std::max_element(e.begin(), e.end()));
            maxVariance_ = std::max(maxVariance_, e[j]);
        }
    }

    void StompSmoothing::solve(double *v) const
    {
        for (std::size_t i = 0; i < n_; ++i)  // L w = v
        {
            double s = v[i];
            if (i >= 1)
                s -= l1_[i] * v[i - 1];
            if (i >= 2)
                s -= l2_[i] * v[i - 2];
            v[i] = s / l0_[i];
        }
        for (std::size_t i = n_; i-- > 0;)  // L^T y = w
        {
            double s = v[i];
            if (i + 1 < n_)
                s -= l1_[i + 1] * v[i + 1];
            if (i + 2 < n_)
                s -= l2_[i + 2] * v[i + 2];
            v[i] = s / l0_[i];
        }
    }

    void StompSmoothing::sample(Rng &rng, double *out) const
    {
        // y = L^-T z has covariance (L L^T)^-1 = R^-1.
        for (std::size_t i = 0; i < n_; ++i)
            out[i] = rng.normal();
        const double norm = 1.0 / std::sqrt(maxVariance_);
        for (std::size_t i = n_; i-- > 0;)
        {
            double s = out[i];
            if (i + 1 < n_)
                s -= l1_[i + 1] * out[i + 1];
            if (i + 2 < n_)
                s -= l2_[i + 2] * out[i + 2];
            out[i] = s / l0_[i];
        }
        for (std::size_t i = 0; i < n_; ++i)
            out[i] *= norm;
    }

    void StompSmoothing::smooth(double *v) const
    {
        for (std::size_t j = 0; j < n_; ++j)
            v[j] *= scale_[j];
        solve(v);
    }

    std::vector<double> StompSmoothing::smoothingMatrix() const
    {
        std::vector<double> m(n_ * n_), e(n_);
        for (std::size_t j = 0; j < n_; ++j)
        {
            std::fill(e.begin(), e.end(), 0.0);
            e[j] = 1.0;
            smooth(e.data());
            for (std::size_t i = 0; i < n_; ++i)
                m[i * n_ + j] = e[i];
        }
        return m;
    }

    STOMP::STOMP()
      : Algorithm("STOMP", "Stochastic Trajectory Optimization for Motion Planning (Kalakrishnan et al. 2011)")
    {
        declare().add("h", "cost sensitivity of the rollout probabilities exp(-h (S - min)/(max - min))", h_, 0.0,
                      1000.0);
        declare().add("noise_stddev",
                      "initial noise: largest standard deviation, a fraction of each coordinate's range", noiseStddev_,
                      1e-6, 1.0);
        declare().add("noise_decay", "factor applied to the noise after every iteration", noiseDecay_, 0.5, 1.0);
        declare().add("noise_min", "floor of the noise, a fraction of each coordinate's range", noiseMin_, 0.0, 1.0);
    }

    std::vector<double> STOMP::weights(const std::vector<double> &costs, double h)
    {
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        for (double s : costs)
            if (std::isfinite(s))
            {
                lo = std::min(lo, s);
                hi = std::max(hi, s);
            }
        std::vector<double> p(costs.size(), 1.0);
        if (lo <= hi)  // at least one finite cost
            for (std::size_t k = 0; k < costs.size(); ++k)
                p[k] = !std::isfinite(costs[k]) ? 0.0 : hi > lo ? std::exp(-h * (costs[k] - lo) / (hi - lo)) : 1.0;
        double sum = 0.0;
        for (double w : p)
            sum += w;
        for (double &w : p)
            w /= sum;
        return p;
    }

    void STOMP::reset()
    {
        theta_.clear();
        sigma_ = 0.0;
    }

    void STOMP::initialise(Context &ctx)
    {
        Algorithm::initialise(ctx);
        // Unstructured (0): one timestep of D coordinates, each its own trajectory of length 1.
        const std::size_t p = ctx.eval.problem().pointDimension();
        p_ = p == 0 ? ctx.dim : p;
        n_ = ctx.dim / p_;
        smoothing_ = StompSmoothing(n_);
        const std::size_t best = pop_.bestIndex();
        theta_.assign(pop_.row(best), pop_.row(best) + ctx.dim);
        sigma_ = noiseStddev_;
    }

    void STOMP::iterate(Context &ctx)
    {
        const std::size_t K = pop_.size(), D = ctx.dim;
        Population rollouts(K, D);
        eps_.resize(K * D);
        column_.resize(n_);
        for (std::size_t k = 0; k < K; ++k)  // step 1: theta + eps_k, eps_k ~ N(0, R^-1) per coordinate
            for (std::size_t c = 0; c < p_; ++c)
            {
                smoothing_.sample(ctx.rng, column_.data());
                for (std::size_t i = 0; i < n_; ++i)
                {
                    const std::size_t j = i * p_ + c;
                    const double x = theta_[j] + sigma_ * (ctx.upper[j] - ctx.lower[j]) * column_[i];
                    rollouts.x[k * D + j] = std::max(ctx.lower[j], std::min(ctx.upper[j], x));
                    eps_[k * D + j] = rollouts.x[k * D + j] - theta_[j];
                }
            }
        ctx.eval.evaluate(rollouts);
        pop_ = rollouts;
        const std::vector<double> P = weights(pop_.f, h_);  // step 2
        delta_.assign(D, 0.0);
        for (std::size_t k = 0; k < K; ++k)  // step 3: delta~ = sum_k P_k eps_k
            for (std::size_t j = 0; j < D; ++j)
                delta_[j] += P[k] * eps_[k * D + j];
        for (std::size_t c = 0; c < p_; ++c)  // step 4: delta = M delta~, per coordinate
        {
            for (std::size_t i = 0; i < n_; ++i)
                column_[i] = delta_[i * p_ + c];
            smoothing_.smooth(column_.data());
            for (std::size_t i = 0; i < n_; ++i)
                delta_[i * p_ + c] = column_[i];
        }
        for (std::size_t j = 0; j < D; ++j)  // step 5
            theta_[j] += delta_[j];
        clamp(theta_.data(), ctx.lower, ctx.upper);
        sigma_ = std::max(noiseMin_, noiseDecay_ * sigma_);
        ctx.eval.evaluate(theta_.data());  // step 6: Q(theta)
    }
}  // namespace ompl_mcoa::optim
