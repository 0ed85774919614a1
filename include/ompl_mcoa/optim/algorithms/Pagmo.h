#pragma once
/// \file Pagmo.h
/// \brief CMA-ES, xNES and SaDE of pagmo2 (Debian's libpagmo-dev, 2.18) as optimizers of the
/// core, through one adapter: pagmo's own code does the update rules, the core does the rest.
///
/// Papers (pagmo implements them; the code here only adapts):
/// - CMA-ES: N. Hansen, "The CMA evolution strategy: a comparing review", in Towards a New
///   Evolutionary Computation, Springer 2006 (pagmo::cmaes, the "classic" version).
/// - xNES: T. Glasmachers, T. Schaul, Y. Sun, D. Wierstra, J. Schmidhuber, "Exponential natural
///   evolution strategies", GECCO 2010 (pagmo::xnes).
/// - SaDE (pagmo::sade; pagmo's name for self-adaptive DE, not the SaDE of Qin & Suganthan):
///   J. Brest, S. Greiner, B. Boskovic, M. Mernik, V. Zumer, "Self-adapting control parameters
///   in differential evolution", IEEE TEC 10(6), 2006 (jDE, variant_adptv 1, the default), and
///   S. M. Elsayed, R. A. Sarker, D. L. Essam, "Differential evolution with multiple strategies
///   for solving CEC2011 real-world numerical optimization problems", CEC 2011 (iDE,
///   variant_adptv 2).
///
/// How the core's contract is kept (docs/algorithms.md, "CMAES, xNES, SaDE"):
/// - One iteration is one pagmo generation: evolve() of a pagmo algorithm built with gen = 1 and
///   memory = true, so that its adapted state (CMA-ES's mean, step size, covariance and paths;
///   xNES's mean and A; SaDE's F and CR per individual) carries over to the next iteration and
///   to resume(). The pagmo population persists between calls.
/// - pagmo's fitness calls go to the core's Evaluator one point at a time: it counts them,
///   asks the stop predicate before each, enforces the evaluation budget and keeps the best
///   point ever evaluated (what a run returns). When the budget ends inside a generation,
///   pagmo's evolve() is abandoned (an exception through pagmo): CMA-ES and xNES keep the
///   state of the last complete generation, SaDE keeps the individuals it already replaced.
/// - The initial population is the core's (initial points, then uniform ones), evaluated by
///   the core and handed to pagmo with its values. pagmo's engine (std::mt19937) is seeded
///   with pagmoSeed(), a 32-bit draw of the core's engine after the initial population.
/// - force_bounds = true for CMA-ES and xNES (pagmo's default is false): the core evaluates
///   only points inside the bounds. SaDE redraws out-of-bounds coordinates itself.
///
/// Departures from pagmo (each one a consequence of the core's contract):
/// - gen, memory, force_bounds and seed are not parameters (above).
/// - pagmo's stopping tests (ftol, xtol) end pagmo's run; here the budget ends a run, so when
///   they fire the adapter restarts: the best point ever evaluated takes the place of the
///   population's best, the others are redrawn uniformly and evaluated, and a fresh pagmo algorithm (seeded from the
///   core's engine) starts from that population (restarts()). The tests: CMA-ES, pagmo's own (its generation returns
///   without evaluating); SaDE, pagmo's own on the returned population (sum over coordinates of |x_worst - x_best| <
///   xtol, or |f_worst - f_best| < ftol); xNES, ftol as pagmo, and for xtol (pagmo tests its internal first sample,
///   which is not visible) every member within xtol (Euclidean) of the best.
/// - pagmo draws with std::normal_distribution, which keeps a spare value that a new evolve()
///   call drops: when N D is odd, T iterations are pagmo's T calls of evolve(gen = 1) with
///   memory, not one evolve(gen = T) (equal when N D is even; tested both ways). SaDE with
///   variant_adptv = 2 also differs from one evolve(gen = T): pagmo resets the generation-best
///   F and CR at each call.
/// - xNES on a 1-D problem: pagmo 2.18's memory test (mean.size() != dim) misses the first
///   call when dim = 1 and would start from mean 0 and A = 1 instead of the population's best
///   and the box width; the adapter primes the instance with one generation on a 2-D dummy
///   problem, then reseeds it, so the run equals pagmo's with memory = false.
/// - A seed gives the same run with the same standard library (pagmo's draws use the std::
///   distributions, whose output is implementation-defined; the core's own are not).
/// - Evaluation threads only serve the initial population and restarts (pagmo 2.18's CMA-ES,
///   xNES and SaDE evaluate one point at a time); the result does not depend on them.

#include <cstddef>
#include <memory>

#include "ompl_mcoa/optim/Algorithm.h"

namespace ompl_mcoa::optim
{
    /// The adapter: one class for the three pagmo algorithms (CMAES, XNES, SADE below).
    class PagmoAlgorithm : public Algorithm
    {
    public:
        enum class Kind
        {
            CMAES,
            XNES,
            SADE
        };

        ~PagmoAlgorithm() override;

        /// pagmo's own minimum: CMA-ES 5, xNES 4, SaDE 7.
        std::size_t minPopulationSize() const override;

        Kind kind() const
        {
            return kind_;
        }

        /// The seed of the current pagmo instance (0 before the initial population).
        unsigned pagmoSeed() const;

        /// Restarts in this run so far (pagmo's ftol or xtol fired).
        std::size_t restarts() const;

    protected:
        explicit PagmoAlgorithm(Kind kind);
        void reset() override;
        void initialise(Context &ctx) override;
        void iterate(Context &ctx) override;

    private:
        struct State;

        void declareParameters();
        void newInstance(Context &ctx);
        bool stalled(std::size_t evaluationsInGeneration) const;
        void restart(Context &ctx);
        void copyPopulation();

        Kind kind_;
        // pagmo's parameters, pagmo's defaults (-1: pagmo's automatic value).
        double cc_{-1.0}, cs_{-1.0}, c1_{-1.0}, cmu_{-1.0};
        double etaMu_{-1.0}, etaSigma_{-1.0}, etaB_{-1.0};
        double sigma0_;
        std::size_t variant_{2}, variantAdptv_{1};
        double ftol_{1e-6}, xtol_{1e-6};
        std::unique_ptr<State> state_;
    };

    /// CMA-ES (pagmo::cmaes).
    class CMAES : public PagmoAlgorithm
    {
    public:
        CMAES() : PagmoAlgorithm(Kind::CMAES)
        {
        }
    };

    /// xNES (pagmo::xnes).
    class XNES : public PagmoAlgorithm
    {
    public:
        XNES() : PagmoAlgorithm(Kind::XNES)
        {
        }
    };

    /// SaDE (pagmo::sade).
    class SADE : public PagmoAlgorithm
    {
    public:
        SADE() : PagmoAlgorithm(Kind::SADE)
        {
        }
    };
}  // namespace ompl_mcoa::optim
