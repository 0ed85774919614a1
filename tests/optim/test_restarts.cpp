// The frame view (SubBox) and the restart meta-algorithm (Restarts), without OMPL: the view is a
// translation with a narrower box, Restarts with no box and no stagnation is the inner algorithm
// itself, and with them a run searches a box around its seeds that moves with the restarts.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "ompl_mcoa/optim/Registry.h"
#include "ompl_mcoa/optim/Restarts.h"
#include "ompl_mcoa/optim/SubBox.h"
#include "ompl_mcoa/optim/TestFunctions.h"

using namespace ompl_mcoa::optim;

namespace
{
    std::unique_ptr<FunctionProblem> shiftedSphere(std::size_t dim)
    {
        return makeTestProblem(TestFunction::Sphere, dim, -10.0, 10.0, testShift(dim, 5.0));
    }

    Budget evaluations(std::size_t n)
    {
        Budget b;
        b.iterations = 100000;
        b.evaluations = n;
        return b;
    }
}  // namespace

TEST(SubBox, IsATranslationWithTheBoxIntersectedWithTheBases)
{
    auto p = shiftedSphere(3);
    SubBox view(*p);
    EXPECT_EQ(view.lowerBounds(), p->lowerBounds());
    view.set({1.0, 2.0, 3.0}, {0.0, -20.0, 2.5}, {4.0, 1.0, 20.0});
    EXPECT_EQ(view.lowerBounds(), (std::vector<double>{-1.0, -12.0, -0.5}));
    EXPECT_EQ(view.upperBounds(), (std::vector<double>{3.0, -1.0, 7.0}));
    EXPECT_EQ(view.baseLower(), (std::vector<double>{0.0, -10.0, 2.5}));
    const std::vector<double> y{0.5, -3.0, 1.25};
    const std::vector<double> x{1.5, -1.0, 4.25};
    EXPECT_EQ(view.toBase(y.data()), x);
    EXPECT_EQ(view.fromBase(x), y);
    EXPECT_EQ(view.fitness(y.data()), p->fitness(x.data()));
    double out[2];
    const std::vector<double> rows{0.5, -3.0, 1.25, 0.0, 0.0, 0.0};
    view.batchFitness(rows.data(), 2, out);
    EXPECT_EQ(out[0], p->fitness(x.data()));
    EXPECT_EQ(out[1], p->fitness(view.origin().data()));
}

TEST(SubBox, RefusesABadBoxAndChangesNothing)
{
    auto p = shiftedSphere(2);
    SubBox view(*p);
    view.set({1.0, 1.0}, {0.0, 0.0}, {2.0, 2.0});
    const auto lower = view.lowerBounds();
    EXPECT_THROW(view.set({1.0}, {0.0}, {2.0}), std::invalid_argument);                   // size
    EXPECT_THROW(view.set({1.0, 1.0}, {11.0, 0.0}, {12.0, 2.0}), std::invalid_argument);  // outside
    EXPECT_THROW(view.set({NAN, 1.0}, {0.0, 0.0}, {2.0, 2.0}), std::invalid_argument);    // origin
    EXPECT_THROW(view.set({1.0, 1.0}, {3.0, 0.0}, {2.0, 2.0}), std::invalid_argument);    // empty
    EXPECT_EQ(view.lowerBounds(), lower);
    EXPECT_EQ(view.origin(), (std::vector<double>{1.0, 1.0}));
}

TEST(Restarts, WithoutABoxOrStagnationItIsTheInnerAlgorithmItself)
{
    auto p = shiftedSphere(6);
    for (const char *name : {"MCOA", "PSO", "GWO"})
    {
        auto alone = createAlgorithm(name);
        alone->setPopulationSize(20);
        alone->setSeed(9);
        const Result a = alone->run(*p, evaluations(3000));

        auto inner = createAlgorithm(name);
        inner->setPopulationSize(20);
        inner->setSeed(9);
        Restarts restarts(*inner, {0, 0.0, 0, 1});
        const Result r = restarts.run(*p, evaluations(3000));
        EXPECT_EQ(r.bestValue, a.bestValue) << name;
        EXPECT_EQ(r.bestPoint, a.bestPoint) << name;
        EXPECT_EQ(r.evaluations, a.evaluations) << name;
        EXPECT_EQ(r.iterations, a.iterations) << name;
        EXPECT_EQ(restarts.restarts(), 0u) << name;
    }
}

TEST(Restarts, KeepsTheBudgetIsDeterministicAndItsBestNeverGetsWorse)
{
    auto p = makeTestProblem(TestFunction::Rastrigin, 8, -5.12, 5.12, testShift(8, 2.0));
    Result runs[2];
    for (auto &r : runs)
    {
        auto inner = createAlgorithm("MCOA");
        inner->setPopulationSize(20);
        inner->setSeed(3);
        Restarts restarts(*inner, {3, 0.05, 0, 1});
        r = restarts.run(*p, evaluations(12345));
        EXPECT_GT(restarts.restarts(), 3u);
    }
    EXPECT_LE(runs[0].evaluations, 12345u);
    EXPECT_EQ(runs[0].bestPoint, runs[1].bestPoint);
    EXPECT_EQ(runs[0].bestValue, p->fitness(runs[0].bestPoint.data()));
    for (std::size_t i = 1; i < runs[0].history.size(); ++i)
        EXPECT_LE(runs[0].history[i].best, runs[0].history[i - 1].best);
}

TEST(Restarts, ARunSearchesTheBoxAroundItsSeedsWithOnlyItsWindowFree)
{
    // Six values in three blocks of two; window 1: each run frees one block, the others are
    // pinned to the anchor, and the window moves on at every restart.
    auto p = shiftedSphere(6);
    auto inner = createAlgorithm("PSO");
    inner->setPopulationSize(10);
    Restarts restarts(*inner, {2, 0.1, 1, 2});
    restarts.setProblem(*p);
    const std::vector<double> anchor{1, 1, 2, 2, 3, 3};
    Restarts::Seeds seeds;
    seeds.anchor = anchor;
    seeds.boxed = {{1, 1, 4, 2, 3, 3}};
    seeds.points = {anchor};
    std::vector<std::size_t> freeBlocks;
    for (int run = 0; run < 4; ++run)
    {
        restarts.startRun(seeds);
        const SubBox &f = *restarts.frame();
        EXPECT_EQ(f.origin(), anchor);
        std::size_t free = 3;
        for (std::size_t b = 0; b < 3; ++b)
        {
            const bool pinned = f.baseLower()[2 * b] == anchor[2 * b] && f.baseUpper()[2 * b] == anchor[2 * b];
            if (!pinned)
            {
                free = b;
                EXPECT_DOUBLE_EQ(f.baseLower()[2 * b], anchor[2 * b] - 2.0);  // margin 0.1 of a range of 20
                const double seedMax = std::max(anchor[2 * b], seeds.boxed[0][2 * b]);
                EXPECT_DOUBLE_EQ(f.baseUpper()[2 * b], seedMax + 2.0);
            }
        }
        freeBlocks.push_back(free);
        restarts.beginSchedule(50);
        restarts.resume(Budget::unlimited, {});
    }
    // The first run and the first restart share the window (it moves after each restart).
    EXPECT_EQ(freeBlocks, (std::vector<std::size_t>{0, 0, 1, 2}));
}

TEST(Restarts, OnlyImprovementsUpToCountsPostponeARestart)
{
    // Every value is above `counts`: no improvement counts, so a restart is due after exactly
    // `stagnation` iterations; with counts at infinity the improvements of a sphere postpone it.
    auto p = shiftedSphere(4);
    for (const double counts : {-1.0, std::numeric_limits<double>::infinity()})
    {
        auto inner = createAlgorithm("Random");
        inner->setPopulationSize(10);
        Restarts::Settings s{4, 0.0, 0, 1};
        s.counts = counts;
        Restarts restarts(*inner, s);
        restarts.setProblem(*p);
        restarts.startRun({});
        restarts.beginSchedule(1000);
        const Result r = restarts.resume(Budget::unlimited, {});
        if (counts < 0)
        {
            EXPECT_TRUE(restarts.restartDue());
            EXPECT_EQ(r.iterations, 4u);
        }
        else
            EXPECT_GT(r.iterations, 4u);
    }
}

TEST(Restarts, RefusesSettingsOutOfRange)
{
    auto inner = createAlgorithm("PSO");
    Restarts::Settings s;
    s.margin = 1.5;
    EXPECT_THROW(Restarts(*inner, s), std::invalid_argument);
    s.margin = 0.05;
    s.block = 0;
    EXPECT_THROW(Restarts(*inner, s), std::invalid_argument);
    s.block = 1;
    s.carry = 0.0;
    try
    {
        Restarts r(*inner, s);
        FAIL() << "carry 0 accepted";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_NE(std::string(e.what()).find("(0, 1]"), std::string::npos) << e.what();
    }
}
