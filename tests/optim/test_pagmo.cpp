// The pagmo adapter (optim/algorithms/Pagmo.h) against pagmo alone: the same problem, the same
// initial population, the same settings and pagmo seed give the same populations, champion and
// evaluation count after the same generations, for CMA-ES, xNES and SaDE, including across
// resume() calls; then what the adapter adds (restarts instead of pagmo's early exit, the
// budget inside a generation, warm starts, parameters). About 1 s in all.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/sade.hpp>
#include <pagmo/algorithms/xnes.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>

#include "ompl_mcoa/optim/Registry.h"
#include "ompl_mcoa/optim/TestFunctions.h"
#include "ompl_mcoa/optim/algorithms/Pagmo.h"
#include "support/CountingProblem.h"

using namespace ompl_mcoa::optim;
using ompl_mcoa::test::CountingProblem;

namespace
{
    /// The core's problem as a pagmo problem, evaluated directly (pagmo alone).
    struct Direct
    {
        std::shared_ptr<Problem> p;
        pagmo::vector_double fitness(const pagmo::vector_double &x) const
        {
            return {p->fitness(x.data())};
        }
        std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const
        {
            return {p->lowerBounds(), p->upperBounds()};
        }
    };

    Budget budget(std::size_t iterations, std::size_t evaluations = Budget::unlimited)
    {
        Budget b;
        b.iterations = iterations;
        b.evaluations = evaluations;
        return b;
    }

    /// pagmo's algorithm with pagmo's defaults and the adapter's fixed choices (gen, memory,
    /// force_bounds), as a user of pagmo would write it.
    pagmo::algorithm pagmoAlone(const std::string &name, unsigned gen, bool memory, unsigned seed)
    {
        if (name == "CMAES")
            return pagmo::algorithm(pagmo::cmaes(gen, -1, -1, -1, -1, 0.5, 1e-6, 1e-6, memory, true, seed));
        if (name == "xNES")
            return pagmo::algorithm(pagmo::xnes(gen, -1, -1, -1, -1, 1e-6, 1e-6, memory, true, seed));
        return pagmo::algorithm(pagmo::sade(gen, 2u, 1u, 1e-6, 1e-6, memory, seed));
    }

    struct AdapterRun
    {
        pagmo::population initial;  ///< the adapter's initial population, as a pagmo population
        unsigned seed;
        Result result;
        Population final;
        std::size_t restarts;
    };

    /// The adapter: the initial population (resume with 0 iterations), then `splits` resume()
    /// calls of `gens` generations in all.
    AdapterRun throughAdapter(const std::string &name, const std::shared_ptr<Problem> &p, std::size_t n,
                              std::size_t gens, std::size_t splits, std::uint64_t seed)
    {
        auto a = createAlgorithm(name);
        a->setPopulationSize(n);
        a->setSeed(seed);
        a->start(*p);
        a->resume(budget(0));
        const auto &pa = dynamic_cast<const PagmoAlgorithm &>(*a);
        AdapterRun r{pagmo::population(pagmo::problem(Direct{p}), 0u, 0u), pa.pagmoSeed(), {}, {}, 0};
        for (std::size_t i = 0; i < n; ++i)
        {
            const double *x = a->population().row(i);
            r.initial.push_back(pagmo::vector_double(x, x + p->dimension()), {a->population().f[i]});
        }
        for (std::size_t s = 0; s < splits; ++s)
            r.result = a->resume(budget(gens / splits));
        r.final = a->population();
        r.restarts = pa.restarts();
        return r;
    }

    void expectSame(const pagmo::population &alone, const AdapterRun &adapter, const std::string &what)
    {
        ASSERT_EQ(alone.size(), adapter.final.size()) << what;
        for (std::size_t i = 0; i < alone.size(); ++i)
        {
            const double *x = adapter.final.row(i);
            EXPECT_EQ(alone.get_x()[i], std::vector<double>(x, x + adapter.final.dim)) << what << " row " << i;
            EXPECT_EQ(alone.get_f()[i][0], adapter.final.f[i]) << what << " row " << i;  // bit-identical
        }
        EXPECT_EQ(alone.champion_f()[0], adapter.result.bestValue) << what;
        EXPECT_EQ(alone.champion_x(), adapter.result.bestPoint) << what;
        EXPECT_EQ(alone.get_problem().get_fevals(), adapter.result.evaluations - alone.size()) << what;
        EXPECT_EQ(adapter.restarts, 0u) << what << ": the comparison needs a run without restarts";
    }

    std::shared_ptr<Problem> rastrigin(std::size_t d)
    {
        return makeTestProblem(TestFunction::Rastrigin, d, -5.12, 5.12, testShift(d, 2));
    }
}  // namespace

TEST(PagmoReference, OneEvolveOfTGenerationsEqualsTheAdaptersTIterationsAcrossResumes)
{
    // N D even (10 x 6): pagmo's std::normal_distribution has no spare left at a call's end,
    // so the adapter's one-generation calls equal pagmo's single evolve(gen = 40).
    for (const char *name : {"CMAES", "xNES", "SaDE"})
    {
        const auto p = rastrigin(6);
        const AdapterRun adapter = throughAdapter(name, p, 10, 40, 2, 7);
        const pagmo::population alone = pagmoAlone(name, 40, false, adapter.seed).evolve(adapter.initial);
        expectSame(alone, adapter, name);
        EXPECT_EQ(adapter.result.evaluations, 10u + 40u * 10u) << name;
    }
}

TEST(PagmoReference, OddPopulationTimesDimensionEqualsPagmosGenerationByGenerationCalls)
{
    for (const char *name : {"CMAES", "xNES"})
    {
        const auto p = rastrigin(5);
        const AdapterRun adapter = throughAdapter(name, p, 9, 30, 3, 3);  // 45 normals per generation
        pagmo::algorithm stepwise = pagmoAlone(name, 1, true, adapter.seed);
        pagmo::population pop = adapter.initial;
        for (int g = 0; g < 30; ++g)
            pop = stepwise.evolve(pop);
        expectSame(pop, adapter, name);
        // ... and, as Pagmo.h says, not pagmo's single call (the spare normal is dropped).
        const pagmo::population once = pagmoAlone(name, 30, false, adapter.seed).evolve(adapter.initial);
        EXPECT_NE(once.champion_f()[0], adapter.result.bestValue) << name;
    }
}

TEST(PagmoReference, XnesOnAOneDimensionalProblemEqualsPagmoWithoutMemory)
{
    // pagmo 2.18's xNES misses its first memory reset when dim = 1; the adapter primes it.
    // A box away from 0 (where pagmo's unprimed mean would start), the optimum inside it.
    const std::shared_ptr<Problem> p = std::make_shared<FunctionProblem>(
        1, 3.0, 9.0, [](const double *x, std::size_t) { return (x[0] - 5.5) * (x[0] - 5.5); });
    const AdapterRun adapter = throughAdapter("xNES", p, 8, 20, 1, 5);
    const pagmo::population alone = pagmoAlone("xNES", 20, false, adapter.seed).evolve(adapter.initial);
    expectSame(alone, adapter, "xNES 1-D");
}

TEST(PagmoAdapter, ConvergenceRestartsInsteadOfSpinningAndSpendsTheWholeBudget)
{
    // A 2-D sphere: CMA-ES reaches ftol = 1e-6 within a few hundred evaluations; pagmo would
    // return without evaluating from then on. The adapter restarts and spends the budget.
    auto p = makeTestProblem(TestFunction::Sphere, 2, -10, 10, testShift(2, 3));
    for (const char *name : {"CMAES", "xNES", "SaDE"})
    {
        CountingProblem rec(*p);
        auto a = createAlgorithm(name);
        a->setPopulationSize(8);
        a->setSeed(2);
        const Result r = a->run(rec, budget(1000000, 20000));
        EXPECT_EQ(r.reason, StopReason::Evaluations) << name;
        EXPECT_EQ(r.evaluations, 20000u) << name;
        EXPECT_EQ(rec.calls, 20000u) << name;
        EXPECT_GT(dynamic_cast<const PagmoAlgorithm &>(*a).restarts(), 0u) << name;
        EXPECT_LT(r.bestValue, 1e-6) << name;
        for (std::size_t i = 0; i < a->population().size(); ++i)
            EXPECT_EQ(a->population().f[i], p->fitness(a->population().row(i))) << name << " row " << i;
    }
}

TEST(PagmoAdapter, ABudgetEndingInsideAGenerationKeepsAConsistentPopulation)
{
    // SaDE replaces an individual right after its trial: the replaced rows are kept, with
    // their values; CMA-ES and xNES keep the last complete generation.
    auto p = rastrigin(6);
    for (const char *name : {"CMAES", "xNES", "SaDE"})
    {
        auto a = createAlgorithm(name);
        a->setPopulationSize(10);
        a->start(*p);
        a->resume(budget(5));
        const Population before = a->population();
        const Result r = a->resume(budget(5, 7));  // 7 of the next generation's 10
        EXPECT_EQ(r.reason, StopReason::Evaluations) << name;
        const Population &after = a->population();
        const std::size_t changeable = std::string(name) == "SaDE" ? 7 : 0;
        std::size_t changed = 0;
        for (std::size_t i = 0; i < after.size(); ++i)
        {
            EXPECT_EQ(after.f[i], p->fitness(after.row(i))) << name << " row " << i;
            EXPECT_LE(after.f[i], before.f[i]) << name << " row " << i;
            const bool same = std::equal(after.row(i), after.row(i) + after.dim, before.row(i));
            if (i >= changeable)
            {
                EXPECT_TRUE(same) << name << " row " << i;
            }
            changed += same ? 0 : 1;
        }
        if (changeable)
        {
            EXPECT_GT(changed, 0u) << "no trial of the 7 was kept: the replay is not exercised";
        }
        const Result more = a->resume(budget(3));  // and the run goes on
        EXPECT_EQ(more.evaluations, r.evaluations + 30u) << name;
    }
}

TEST(PagmoAdapter, InitialPointsEnterThePopulationAndCmaesStartsAtTheBest)
{
    auto p = makeTestProblem(TestFunction::Sphere, 4, -10, 10, testShift(4, 2));
    const std::vector<double> optimum = testShift(4, 2);
    for (const char *name : {"CMAES", "xNES", "SaDE"})
    {
        auto a = createAlgorithm(name);
        a->setPopulationSize(10);
        a->setInitialPoints({optimum, std::vector<double>(4, 50.0)});  // the second is clamped
        const Result r = a->run(*p, budget(0));
        EXPECT_EQ(std::vector<double>(a->population().row(0), a->population().row(0) + 4), optimum) << name;
        EXPECT_EQ(std::vector<double>(a->population().row(1), a->population().row(1) + 4), std::vector<double>(4, 10.0))
            << name;
        EXPECT_EQ(r.bestValue, 0.0) << name;
    }
}

TEST(PagmoAdapter, ParametersArePagmosWithTheirRangesAndBadValuesAreRefused)
{
    auto message = [](Algorithm &a, const std::string &k, const std::string &v)
    {
        try
        {
            a.params().set(k, v);
        }
        catch (const std::invalid_argument &e)
        {
            return std::string(e.what());
        }
        return std::string();
    };
    auto cma = createAlgorithm("CMAES");
    EXPECT_EQ(cma->params().get("cc"), "-1");
    EXPECT_EQ(cma->params().get("sigma0"), "0.5");
    EXPECT_EQ(message(*cma, "cc", "0.3"), "");
    EXPECT_EQ(message(*cma, "cc", "-1"), "");
    EXPECT_NE(message(*cma, "cc", "1.5").find("accepted range [-1, 1]: -1 (automatic) or a value in [0, 1]"),
              std::string::npos);
    EXPECT_NE(message(*cma, "cmu", "-0.5").find("parameter 'cmu'"), std::string::npos);
    EXPECT_NE(message(*cma, "sigma0", "0").find("accepted range"), std::string::npos);
    auto xnes = createAlgorithm("xNES");
    EXPECT_EQ(xnes->params().get("sigma0"), "-1");
    EXPECT_NE(message(*xnes, "eta_mu", "0").find("accepted range [-1, 1]: -1 (automatic) or a value in (0, 1]"),
              std::string::npos);
    EXPECT_EQ(message(*xnes, "eta_b", "1"), "");
    auto sade = createAlgorithm("SaDE");
    EXPECT_EQ(sade->params().get("variant"), "2");
    EXPECT_EQ(sade->params().get("variant_adptv"), "1");
    EXPECT_NE(message(*sade, "variant", "19").find("accepted range [1, 18]"), std::string::npos);
    EXPECT_NE(message(*sade, "variant_adptv", "0").find("accepted range [1, 2]"), std::string::npos);
    EXPECT_NE(message(*sade, "ftol", "-1").find("accepted range [0, "), std::string::npos);
    // A setting reaches pagmo: SaDE's variant 7 (rand/1/bin) gives another run than variant 2.
    auto p = rastrigin(6);
    auto other = createAlgorithm("SaDE");
    other->params().set("variant", "7");
    EXPECT_NE(createAlgorithm("SaDE")->run(*p, budget(10)).bestValue, other->run(*p, budget(10)).bestValue);
}
