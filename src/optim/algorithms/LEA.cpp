#include "ompl_mcoa/optim/algorithms/LEA.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <utility>

namespace ompl_mcoa::optim
{
    namespace
    {
        constexpr double kEps = DBL_EPSILON;  // MATLAB's eps

        /// MATLAB's mod(a, m) = a - floor(a / m) m (mod(a, 0) = a).
        double matlabMod(double a, double m)
        {
            return m == 0.0 ? a : a - std::floor(a / m) * m;
        }

        /// The reference's Update_*_mod: a coordinate above ub (below lb) is mapped to
        /// lb + (ub - lb) mod(x, ub + eps) / (ub + eps) (likewise with lb + eps), then clamped.
        void wrapIntoBounds(double *x, const std::vector<double> &lo, const std::vector<double> &hi)
        {
            for (std::size_t j = 0; j < lo.size(); ++j)
            {
                if (x[j] > hi[j])
                    x[j] = matlabMod(x[j], hi[j] + kEps) / (hi[j] + kEps) * (hi[j] - lo[j]) + lo[j];
                else if (x[j] < lo[j])
                    x[j] = matlabMod(x[j], lo[j] + kEps) / (lo[j] + kEps) * (hi[j] - lo[j]) + lo[j];
            }
            clamp(x, lo, hi);
        }
    }  // namespace

    LEA::LEA() : Algorithm("LEA", "Love Evolution Algorithm (Gao et al. 2024); T = evaluation budget by default")
    {
        declare().add("h_max", "largest role-phase offset h (start of the schedule)", hMax_, 0.0, 10.0);
        declare().add("h_min", "smallest role-phase offset h (end of the schedule)", hMin_, 0.0, 10.0);
        declare().add("lambda_c", "threshold lambda_c on the stimulus gap c (value phase below it)", lambdaC_, 0.0,
                      10.0);
        declare().add("lambda_p", "threshold lambda_p on p (role phase below it)", lambdaP_, 0.0, 10.0);
        declare().addChoice(
            "budget_mode", "what T means: reference = LEA's evaluation budget MaxFEs, iterations = passes",
            {"reference", "iterations"}, [this](std::size_t i) { mode_ = static_cast<BudgetMode>(i); },
            [this] { return static_cast<std::size_t>(mode_); });
    }

    void LEA::reset()
    {
        g_.clear();
        scheduleStart_ = 0;
        firstSchedule_ = true;
    }

    void LEA::initialise(Context &ctx)
    {
        Algorithm::initialise(ctx);
        const std::size_t b = pop_.bestIndex();
        g_.assign(pop_.row(b), pop_.row(b) + ctx.dim);
        gF_ = pop_.f[b];
    }

    bool LEA::mayEvaluate(const Context &ctx) const
    {
        return mode_ == BudgetMode::Iterations || ctx.eval.evaluations() - scheduleStart_ < ctx.T;
    }

    bool LEA::evaluateCouple(Context &ctx, std::size_t ra, std::size_t rb)
    {
        // One at a time: in reference mode the schedule may end between A and B, and G takes A
        // before B (the same order as the reference).
        for (const auto &[row, pt] : {std::make_pair(ra, a_.data()), std::make_pair(rb, b_.data())})
        {
            if (!mayEvaluate(ctx))
                return false;
            const double f = ctx.eval.evaluate(pt);
            pop_.setRow(row, pt, f);
            if (f < gF_)
            {
                gF_ = f;
                g_.assign(pt, pt + ctx.dim);
            }
        }
        return true;
    }

    void LEA::reflect(Context &ctx, double *a, double *b, double mu) const
    {
        const std::size_t d = ctx.dim;
        auto scaled = [&](const double *x, std::size_t j)
        {
            const double range = ctx.upper[j] - ctx.lower[j];
            return range > 0.0 ? x[j] / range : 0.0;
        };
        for (std::size_t j = 0; j < d; ++j)
        {
            const double sA = (3.0 * ctx.rng.uniform() - 1.5) * (a[j] / (b[j] + kEps));
            const double sB = (3.0 * ctx.rng.uniform() - 1.5) * (b[j] / (a[j] + kEps));
            const std::size_t z = ctx.rng.index(d), k = ctx.rng.index(d);
            const double delta = 0.5 * (scaled(a, z) + scaled(b, k));
            a[j] = g_[j] + sA * mu * delta;
            b[j] = g_[j] + sB * mu * delta;
        }
    }

    void LEA::stimulusGaps(Context &ctx, const std::vector<std::size_t> &perm, std::size_t m)
    {
        c_.resize(m);
        double cmax = -HUGE_VAL, cmin = HUGE_VAL;
        for (std::size_t i = 0; i < m; ++i)
        {
            const double diff = pop_.f[perm[i]] - pop_.f[perm[m + i]];
            c_[i] = (0.5 + ctx.rng.uniform()) * diff * diff;
            cmax = std::max(cmax, c_[i]);
            cmin = std::min(cmin, c_[i]);
        }
        for (auto &c : c_)
            c /= cmax + cmin + kEps;
    }

    double LEA::meanDistanceToG(const Context &ctx) const
    {
        const std::size_t n = pop_.size(), d = ctx.dim;
        double mu = 0.0;
        for (std::size_t j = 0; j < d; ++j)
        {
            double s = 0.0;
            for (std::size_t i = 0; i < n; ++i)
                s += (pop_.row(i)[j] - g_[j]) * (pop_.row(i)[j] - g_[j]);
            mu += std::sqrt(s / static_cast<double>(n));
        }
        return mu / static_cast<double>(d) + kEps;
    }

    bool LEA::valueAndRolePhase(Context &ctx, std::size_t i, std::size_t ra, std::size_t rb, double mu, double h)
    {
        const std::size_t d = ctx.dim;
        // Value phase (Eqs. 11-14), then the modulo-wrapped evaluation (Eq. 19).
        for (std::size_t j = 0; j < d; ++j)
        {
            const double phi1 = g_[j] * a_[j], phi2 = g_[j] * g_[j] + a_[j] * b_[j], phi3 = g_[j] * b_[j];
            const double rhoA = std::fabs(phi2 - phi1), rhoB = std::fabs(phi2 - phi3);
            const double ua = ctx.rng.uniform(), na = ctx.rng.normal();
            a_[j] = ua * a_[j] + na * rhoA;
            const double ub = ctx.rng.uniform(), nb = ctx.rng.normal();
            b_[j] = ub * b_[j] + nb * rhoB;
        }
        wrapIntoBounds(a_.data(), ctx.lower, ctx.upper);
        wrapIntoBounds(b_.data(), ctx.lower, ctx.upper);
        if (!evaluateCouple(ctx, ra, rb))
            return false;

        double gap = 0.0;
        for (std::size_t j = 0; j < d; ++j)
            gap += std::fabs(a_[j] - b_[j]);
        const double p = (ctx.rng.uniform() + 0.5) * c_[i] * gap / (static_cast<double>(d) * mu);
        if (p < lambdaP_)
        {
            // Role phase (Eqs. 16-18).
            for (std::size_t j = 0; j < d; ++j)
                xi_[j] = a_[j] * b_[j];
            const auto [lo, hi] = std::minmax_element(xi_.begin(), xi_.end());
            const double xmin = *lo, span = *hi - *lo + kEps;
            for (auto &v : xi_)
                v = (v - xmin) / span + h;
            for (std::size_t j = 0; j < d; ++j)
            {
                a_[j] = g_[j] + ctx.rng.normal() * mu * xi_[j];
                b_[j] = g_[j] + ctx.rng.normal() * mu * xi_[j];
            }
        }
        else
            reflect(ctx, a_.data(), b_.data(), mu);
        return true;
    }

    void LEA::iterate(Context &ctx)
    {
        const std::size_t n = pop_.size(), d = ctx.dim, m = n / 2;
        if (ctx.t == 1)
        {
            // A new schedule: the reference's FE counter starts with the initial population.
            if (!firstSchedule_)
                scheduleStart_ = ctx.eval.evaluations();
            firstSchedule_ = false;
        }
        if (!mayEvaluate(ctx))
            return;
        const double T = static_cast<double>(ctx.T);
        const double progress = mode_ == BudgetMode::Reference ?
                                    static_cast<double>(ctx.eval.evaluations() - scheduleStart_) / T :
                                    static_cast<double>(ctx.t - 1) / T;
        const double h = (1.0 - progress) * (hMax_ - hMin_) + hMin_;

        const auto perm = ctx.rng.subset(n, n);
        stimulusGaps(ctx, perm, m);
        const double mu = meanDistanceToG(ctx);

        a_.resize(d);
        b_.resize(d);
        xi_.resize(d);
        for (std::size_t i = 0; i < m; ++i)
        {
            const std::size_t ra = perm[i], rb = perm[m + i];
            pop_.copyRow(ra, a_.data());
            pop_.copyRow(rb, b_.data());
            if (c_[i] < lambdaC_)
            {
                if (!valueAndRolePhase(ctx, i, ra, rb, mu, h))
                    return;
            }
            else
                reflect(ctx, a_.data(), b_.data(), mu);

            // Eq. (20): clamp and evaluate.
            clamp(a_.data(), ctx.lower, ctx.upper);
            clamp(b_.data(), ctx.lower, ctx.upper);
            if (!evaluateCouple(ctx, ra, rb))
                return;
        }
    }
}  // namespace ompl_mcoa::optim
