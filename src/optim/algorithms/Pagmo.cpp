#include "ompl_mcoa/optim/algorithms/Pagmo.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/sade.hpp>
#include <pagmo/algorithms/xnes.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/types.hpp>

namespace ompl_mcoa::optim
{
    namespace
    {
        /// Where pagmo's fitness calls go: the core's Evaluator. Also remembers the points of
        /// the current generation in order (SaDE's partial generation, see iterate()).
        struct Bridge
        {
            Evaluator *eval{nullptr};
            const std::vector<double> *lower{nullptr}, *upper{nullptr};
            bool record{false};
            std::vector<double> x;
            std::vector<std::pair<std::vector<double>, double>> evaluated;

            double evaluate(const pagmo::vector_double &v)
            {
                x.assign(v.begin(), v.end());
                clamp(x.data(), *lower, *upper);  // pagmo keeps to the box; a NaN would not be
                const double f = eval->evaluate(x.data());
                if (record)
                    evaluated.emplace_back(x, f);
                return f;
            }
        };

        /// The core's problem as a pagmo user-defined problem.
        struct CoreProblem
        {
            Bridge *bridge{nullptr};
            std::vector<double> lower, upper;

            pagmo::vector_double fitness(const pagmo::vector_double &x) const
            {
                return {bridge->evaluate(x)};
            }
            std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const
            {
                return {lower, upper};
            }
            std::string get_name() const
            {
                return "ompl_mcoa core problem";
            }
        };

        /// The 2-D problem that primes xNES on 1-D problems (see Pagmo.h).
        struct PrimingProblem
        {
            pagmo::vector_double fitness(const pagmo::vector_double &) const
            {
                return {0.0};
            }
            std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const
            {
                return {{0.0, 0.0}, {1.0, 1.0}};
            }
        };

        /// pagmo's "-1 (automatic) or a value in [lo, hi]" (lo excluded when openLow).
        Param autoOrRange(const std::string &name, const std::string &description, double lo, bool openLow, double hi,
                          double &ref)
        {
            const std::string accepted = "accepted range [-1, " + formatReal(hi) + "]: -1 (automatic) or a value in " +
                                         (openLow ? "(" : "[") + formatReal(lo) + ", " + formatReal(hi) + "]";
            double *r = &ref;
            auto set = [name, accepted, lo, openLow, hi, r](const std::string &text)
            {
                const std::string what = "parameter '" + name + "'";
                double v = 0.0;
                try
                {
                    v = parseDouble(what, text);
                }
                catch (const std::invalid_argument &e)
                {
                    throw std::invalid_argument(std::string(e.what()) + "; " + accepted);
                }
                const bool inside = openLow ? (v > lo && v <= hi) : (v >= lo && v <= hi);
                if (v != -1.0 && !inside)
                    throw std::invalid_argument(what + ": '" + formatReal(v) + "' is outside the " + accepted);
                *r = v;
            };
            return Param{name, description + " (-1: pagmo's automatic value)", realRange(-1.0, hi), set,
                         [r] { return formatReal(*r); }};
        }

        const char *kindName(PagmoAlgorithm::Kind kind)
        {
            switch (kind)
            {
                case PagmoAlgorithm::Kind::CMAES:
                    return "CMAES";
                case PagmoAlgorithm::Kind::XNES:
                    return "xNES";
                case PagmoAlgorithm::Kind::SADE:
                    return "SaDE";
            }
            return "?";
        }

        const char *kindDescription(PagmoAlgorithm::Kind kind)
        {
            switch (kind)
            {
                case PagmoAlgorithm::Kind::CMAES:
                    return "CMA-ES of pagmo2 (Hansen 2006), one generation per iteration";
                case PagmoAlgorithm::Kind::XNES:
                    return "xNES of pagmo2 (Glasmachers et al. 2010), one generation per iteration";
                case PagmoAlgorithm::Kind::SADE:
                    return "self-adaptive DE of pagmo2 (jDE, Brest et al. 2006), one generation per iteration";
            }
            return "?";
        }

        /// Largest value ftol and xtol accept (any finite tolerance is meaningful; this bounds the text).
        constexpr double kMaxTolerance = 1e12;
    }  // namespace

    struct PagmoAlgorithm::State
    {
        Bridge bridge;
        pagmo::problem problem;
        pagmo::population pop;
        pagmo::algorithm algorithm;
        unsigned seed{0};
        std::size_t restarts{0};
        bool restartPending{false};
    };

    PagmoAlgorithm::PagmoAlgorithm(Kind kind)
      : Algorithm(kindName(kind), kindDescription(kind)), kind_(kind), sigma0_(kind == Kind::XNES ? -1.0 : 0.5)
    {
        declareParameters();
    }

    PagmoAlgorithm::~PagmoAlgorithm() = default;

    void PagmoAlgorithm::declareParameters()
    {
        switch (kind_)
        {
            case Kind::CMAES:
                declare().add(autoOrRange("cc", "backward time horizon of the evolution path", 0.0, false, 1.0, cc_));
                declare().add(autoOrRange("cs", "step-size cumulation rate", 0.0, false, 1.0, cs_));
                declare().add(autoOrRange("c1", "learning rate of the rank-one update", 0.0, false, 1.0, c1_));
                declare().add(autoOrRange("cmu", "learning rate of the rank-mu update", 0.0, false, 1.0, cmu_));
                declare().add("sigma0", "initial step size, a fraction of each coordinate's range", sigma0_, 1e-9, 1.0);
                break;
            case Kind::XNES:
                declare().add(
                    autoOrRange("eta_mu", "learning rate of the mean (automatic: 1)", 0.0, true, 1.0, etaMu_));
                declare().add(autoOrRange("eta_sigma", "learning rate of the step size", 0.0, true, 1.0, etaSigma_));
                declare().add(autoOrRange("eta_b", "learning rate of the covariance shape", 0.0, true, 1.0, etaB_));
                declare().add(autoOrRange("sigma0",
                                          "initial step size, a fraction of each coordinate's range "
                                          "(automatic: 0.5)",
                                          0.0, true, 1.0, sigma0_));
                break;
            case Kind::SADE:
                declare().add("variant", "mutation variant 1..18 (2: rand/1/exp; pagmo's table)", variant_, 1, 18);
                declare().add("variant_adptv", "F and CR adaptation: 1 jDE, 2 iDE", variantAdptv_, 1, 2);
                break;
        }
        const char *xtest = kind_ == Kind::CMAES ? "pagmo's test: a sampled step shorter than this" :
                            kind_ == Kind::XNES  ? "every member within this distance of the best" :
                                                   "pagmo's test: sum over coordinates of |x_worst - x_best| below this";
        declare().add("ftol", "restart when the population's |f_worst - f_best| is below this (pagmo's test)", ftol_,
                      0.0, kMaxTolerance);
        declare().add("xtol", std::string("restart when the population has contracted: ") + xtest, xtol_, 0.0,
                      kMaxTolerance);
    }

    std::size_t PagmoAlgorithm::minPopulationSize() const
    {
        switch (kind_)
        {
            case Kind::CMAES:
                return 5;
            case Kind::XNES:
                return 4;
            case Kind::SADE:
                return 7;
        }
        return 1;
    }

    unsigned PagmoAlgorithm::pagmoSeed() const
    {
        return state_ ? state_->seed : 0u;
    }

    std::size_t PagmoAlgorithm::restarts() const
    {
        return state_ ? state_->restarts : 0u;
    }

    void PagmoAlgorithm::reset()
    {
        state_.reset();
    }

    void PagmoAlgorithm::newInstance(Context &ctx)
    {
        State &s = *state_;
        s.seed = static_cast<unsigned>(ctx.rng.next() >> 32);
        const unsigned gen = 1;
        switch (kind_)
        {
            case Kind::CMAES:
                s.algorithm =
                    pagmo::algorithm(pagmo::cmaes(gen, cc_, cs_, c1_, cmu_, sigma0_, ftol_, xtol_, true, true, s.seed));
                break;
            case Kind::XNES:
                s.algorithm = pagmo::algorithm(
                    pagmo::xnes(gen, etaMu_, etaSigma_, etaB_, sigma0_, ftol_, xtol_, true, true, s.seed));
                if (ctx.dim == 1)
                {
                    pagmo::population dummy(pagmo::problem(PrimingProblem{}), populationSize(), 0u);
                    s.algorithm.evolve(dummy);
                    s.algorithm.set_seed(s.seed);
                }
                break;
            case Kind::SADE:
                s.algorithm =
                    pagmo::algorithm(pagmo::sade(gen, static_cast<unsigned>(variant_),
                                                 static_cast<unsigned>(variantAdptv_), ftol_, xtol_, true, s.seed));
                break;
        }
    }

    void PagmoAlgorithm::initialise(Context &ctx)
    {
        Algorithm::initialise(ctx);  // the core's initial population, evaluated by the core
        state_ = std::make_unique<State>();
        State &s = *state_;
        s.bridge.eval = &ctx.eval;
        s.bridge.lower = &ctx.lower;
        s.bridge.upper = &ctx.upper;
        s.bridge.record = kind_ == Kind::SADE;
        s.problem = pagmo::problem(CoreProblem{&s.bridge, ctx.lower, ctx.upper});
        s.pop = pagmo::population(s.problem, 0u, 0u);
        for (std::size_t i = 0; i < pop_.size(); ++i)
            s.pop.push_back(pagmo::vector_double(pop_.row(i), pop_.row(i) + ctx.dim), {pop_.f[i]});
        newInstance(ctx);
    }

    void PagmoAlgorithm::copyPopulation()
    {
        const auto &x = state_->pop.get_x();
        const auto &f = state_->pop.get_f();
        for (std::size_t i = 0; i < pop_.size(); ++i)
        {
            // pagmo keeps what it proposed; the value is the clamped point's (Bridge), which is
            // what the population shows (they differ only for a NaN coordinate).
            pop_.setRow(i, x[i].data(), f[i][0]);
            clamp(pop_.row(i), *state_->bridge.lower, *state_->bridge.upper);
        }
    }

    bool PagmoAlgorithm::stalled(std::size_t evaluationsInGeneration) const
    {
        const pagmo::population &p = state_->pop;
        if (kind_ == Kind::CMAES)
            return evaluationsInGeneration == 0;  // pagmo's tests fire before the generation's evaluations
        const auto best = p.best_idx(), worst = p.worst_idx();
        const auto &x = p.get_x();
        if (std::abs(p.get_f()[worst][0] - p.get_f()[best][0]) < ftol_)
            return true;
        if (kind_ == Kind::SADE)
        {
            double dx = 0.0;
            for (std::size_t j = 0; j < x[best].size(); ++j)
                dx += std::abs(x[worst][j] - x[best][j]);
            return dx < xtol_;
        }
        for (const auto &xi : x)  // xNES: every member within xtol of the best
        {
            double d2 = 0.0;
            for (std::size_t j = 0; j < xi.size(); ++j)
                d2 += (xi[j] - x[best][j]) * (xi[j] - x[best][j]);
            if (std::sqrt(d2) >= xtol_)
                return false;
        }
        return true;
    }

    void PagmoAlgorithm::restart(Context &ctx)
    {
        State &s = *state_;
        s.restartPending = true;  // stays set when the budget ends during the restart
        const std::size_t best = s.pop.best_idx(), n = pop_.size();
        // The best point ever evaluated takes the place of the population's best (CMA-ES and
        // xNES are not elitist: the two can differ).
        const pagmo::vector_double keptX = ctx.eval.bestPoint();
        const double keptF = ctx.eval.bestValue();
        std::vector<double> X((n - 1) * ctx.dim), f(n - 1);
        for (std::size_t k = 0; k + 1 < n; ++k)
            uniformPoint(ctx.rng, ctx.lower, ctx.upper, X.data() + k * ctx.dim);
        ctx.eval.evaluate(X.data(), n - 1, f.data());
        pagmo::population fresh(s.problem, 0u, 0u);
        for (std::size_t i = 0, k = 0; i < n; ++i)
        {
            if (i == best)
                fresh.push_back(keptX, {keptF});
            else
            {
                const double *xk = X.data() + k * ctx.dim;
                fresh.push_back(pagmo::vector_double(xk, xk + ctx.dim), {f[k]});
                ++k;
            }
        }
        s.pop = std::move(fresh);
        copyPopulation();
        newInstance(ctx);
        ++s.restarts;
        s.restartPending = false;
    }

    void PagmoAlgorithm::iterate(Context &ctx)
    {
        State &s = *state_;
        if (s.restartPending)
        {
            restart(ctx);
            return;
        }
        s.bridge.evaluated.clear();
        const std::size_t before = ctx.eval.evaluations();
        try
        {
            s.pop = s.algorithm.evolve(s.pop);
        }
        catch (const BudgetExhausted &)
        {
            // SaDE replaces individual i right after its trial (when not worse): what pagmo's
            // abandoned generation did is redone on the kept population, so that the F and CR
            // it already adapted match their individuals. CMA-ES and xNES update only after the
            // whole generation: their state is the last complete generation's.
            for (std::size_t i = 0; i < s.bridge.evaluated.size(); ++i)
                if (s.bridge.evaluated[i].second <= s.pop.get_f()[i][0])
                    s.pop.set_xf(i, s.bridge.evaluated[i].first, {s.bridge.evaluated[i].second});
            copyPopulation();
            throw;
        }
        copyPopulation();
        if (stalled(ctx.eval.evaluations() - before))
            restart(ctx);
    }
}  // namespace ompl_mcoa::optim
