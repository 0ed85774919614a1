// The segment cache (SegmentCache.h) and WaypointProblem's evaluation through it: a cached
// evaluation is the uncached one bit for bit (fitness and evaluate, valid and invalid segments,
// additive, descending and whole-path objectives, any thread count, after evictions and after
// interrupted evaluations). About 1 s in all.
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/objectives/MaximizeMinClearanceObjective.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>

#include "TestWorlds.h"
#include "ompl_mcoa/optim/Evaluator.h"
#include "ompl_mcoa/optim/Registry.h"
#include "ompl_mcoa/planners/SegmentCache.h"
#include "ompl_mcoa/planners/WaypointProblem.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using ompl_mcoa::SegmentCache;
using ompl_mcoa::WaypointProblem;

namespace
{
    const testworlds::LogLevel quiet(ompl::msg::LOG_ERROR);

    bool sameBits(double a, double b)
    {
        return std::memcmp(&a, &b, sizeof a) == 0;
    }

    /// Discs and a box between start (1, 5) and goal (9, 5): most random segments are invalid.
    og::SimpleSetupPtr clutter()
    {
        testworlds::Obstacles o;
        o.discs = {{5.0, 5.0, 1.5}, {2.5, 2.0, 1.0}, {7.5, 8.0, 1.2}};
        o.boxes = {{3.0, 6.5, 4.0, 9.5}, {6.0, 0.5, 7.0, 3.5}};
        return testworlds::plane(o, {1.0, 5.0}, {9.0, 5.0});
    }

    /// Turning angles plus length, over the whole path: a PathCostObjective (not per segment).
    class TurnsAndLength : public ob::PathLengthOptimizationObjective, public ompl_mcoa::PathCostObjective
    {
    public:
        using ob::PathLengthOptimizationObjective::PathLengthOptimizationObjective;
        ob::Cost pathCost(const std::vector<const ob::State *> &states) const override
        {
            double c = 0.0;
            for (std::size_t i = 0; i + 1 < states.size(); ++i)
                c += si_->distance(states[i], states[i + 1]);
            for (std::size_t i = 1; i + 1 < states.size(); ++i)
            {
                const double *a = states[i - 1]->as<ob::RealVectorStateSpace::StateType>()->values;
                const double *b = states[i]->as<ob::RealVectorStateSpace::StateType>()->values;
                const double *d = states[i + 1]->as<ob::RealVectorStateSpace::StateType>()->values;
                c += std::fabs(std::atan2(d[1] - b[1], d[0] - b[0]) - std::atan2(b[1] - a[1], b[0] - a[0]));
            }
            return ob::Cost(c);
        }
    };

    /// A valid path of clutter() with 6 waypoints, over the top.
    const std::vector<double> kOverTheTop = {1.5, 7.5, 2.0, 9.8, 4.5, 9.8, 7.0, 9.8, 9.0, 9.8, 9.0, 7.5};

    /// Candidates as an optimizer makes them: parents at random or near a valid path (when the
    /// problem has its 6 waypoints), then children that move one or two waypoints (a little,
    /// onto the box's edge, to 0.0 or -0.0, or onto a neighbour: zero-length segments, also at
    /// invalid points) and keep the rest bit for bit.
    std::vector<std::vector<double>> candidates(const WaypointProblem &p, std::size_t count, unsigned seed)
    {
        std::mt19937_64 gen(seed);
        const std::size_t d = p.encoder().dimension(), k = p.waypoints();
        auto uniform = [&](std::size_t j)
        { return std::uniform_real_distribution<double>(p.lowerBounds()[j], p.upperBounds()[j])(gen); };
        std::vector<std::vector<double>> out;
        while (out.size() < count)
        {
            std::vector<double> x(p.dimension());
            const bool nearValid = x.size() == kOverTheTop.size() && gen() % 2;
            for (std::size_t j = 0; j < x.size(); ++j)
                x[j] = nearValid ? std::min(10.0, kOverTheTop[j] + 0.1 * static_cast<double>(gen() % 3)) : uniform(j);
            out.push_back(x);
            for (int child = 0; child < 12 && out.size() < count; ++child)
            {
                const std::size_t moves = 1 + gen() % 2;
                for (std::size_t m = 0; m < moves; ++m)
                {
                    const std::size_t w = gen() % k;
                    for (std::size_t c = 0; c < d; ++c)
                    {
                        const std::size_t j = w * d + c;
                        switch (gen() % 6)
                        {
                            case 5:
                                x[j] = std::min(10.0, x[j] + 0.05);
                                break;
                            case 0:
                                x[j] = p.upperBounds()[j];
                                break;
                            case 1:
                                x[j] = (gen() % 2) ? 0.0 : -0.0;
                                break;
                            case 2:
                                x[j] = w > 0 ? x[j - d] : x[j];
                                break;
                            default:
                                x[j] = uniform(j);
                        }
                    }
                }
                out.push_back(x);
            }
        }
        return out;
    }

    /// Every field of two evaluations, bit for bit.
    void expectSame(const WaypointProblem::Evaluation &a, const WaypointProblem::Evaluation &b, std::size_t i)
    {
        EXPECT_EQ(a.valid, b.valid) << "candidate " << i;
        EXPECT_TRUE(sameBits(a.cost.value(), b.cost.value())) << "candidate " << i;
        EXPECT_TRUE(sameBits(a.invalidFraction, b.invalidFraction)) << "candidate " << i;
        EXPECT_TRUE(sameBits(a.fitness, b.fitness)) << "candidate " << i;
    }

    /// A cached and an uncached problem on the same world and objective.
    struct Pair
    {
        Pair(const og::SimpleSetupPtr &ss, const ob::OptimizationObjectivePtr &opt, std::size_t k)
          : cached(ss->getSpaceInformation(), opt, ss->getProblemDefinition()->getStartState(0),
                   ss->getProblemDefinition()->getGoal()->as<ob::GoalState>()->getState(), k)
          , plain(ss->getSpaceInformation(), opt, ss->getProblemDefinition()->getStartState(0),
                  ss->getProblemDefinition()->getGoal()->as<ob::GoalState>()->getState(), k)
        {
            plain.setSegmentCache(false);
        }
        WaypointProblem cached, plain;
    };

    void expectCachedEqualsUncached(const ob::OptimizationObjectivePtr &opt, const og::SimpleSetupPtr &ss)
    {
        Pair p(ss, opt, 6);
        const auto xs = candidates(p.cached, 3000, 7);  // 21000 segments: the 4096-entry cache evicts
        std::size_t valid = 0, invalid = 0;
        for (std::size_t i = 0; i < xs.size(); ++i)
        {
            const double *x = xs[i].data();
            const auto e = p.plain.evaluate(x);
            (e.valid ? valid : invalid)++;
            if (i % 2)
                EXPECT_TRUE(sameBits(p.cached.fitness(x), e.fitness)) << "candidate " << i;
            else
                expectSame(p.cached.evaluate(x), e, i);
        }
        EXPECT_GT(valid, 100u);  // both kinds are exercised
        EXPECT_GT(invalid, 1000u);
        const auto stats = p.cached.segmentCacheStats();
        EXPECT_GT(stats.hits, stats.misses);  // the cache answered most look-ups
        EXPECT_EQ(p.plain.segmentCacheStats().hits + p.plain.segmentCacheStats().misses, 0u);
    }
}  // namespace

TEST(SegmentCache, FindsWhatWasStoredUnderTheSameBitsOnly)
{
    SegmentCache cache(2, 64);
    std::vector<std::uint64_t> k1(cache.keyWords()), k2(cache.keyWords()), k3(cache.keyWords()), k4(cache.keyWords());
    const double a[2] = {1.0, 2.0}, b[2] = {3.0, 0.0}, bNeg[2] = {3.0, -0.0}, zero[2] = {0.0, 0.0};
    cache.makeKey(a, b, k1.data());
    cache.makeKey(a, bNeg, k2.data());     // -0.0 is another key
    cache.makeKey(nullptr, b, k3.data());  // the start is not the point (0, 0)
    cache.makeKey(zero, b, k4.data());
    EXPECT_NE(k3, k4);
    SegmentCache::Facts f;
    f.valid = true;
    f.length = 2.5;
    cache.store(k1.data(), cache.hash(k1.data()), f);
    const SegmentCache::Facts *got = cache.find(k1.data(), cache.hash(k1.data()));
    ASSERT_NE(got, nullptr);
    EXPECT_TRUE(got->valid);
    EXPECT_EQ(got->length, 2.5);
    EXPECT_FALSE(got->hasCost);
    EXPECT_EQ(cache.find(k2.data(), cache.hash(k2.data())), nullptr);
    EXPECT_EQ(cache.find(k3.data(), cache.hash(k3.data())), nullptr);
    EXPECT_EQ(cache.find(k4.data(), cache.hash(k4.data())), nullptr);
    cache.storeCost(k1.data(), cache.hash(k1.data()), 7.0);
    got = cache.find(k1.data(), cache.hash(k1.data()));
    ASSERT_NE(got, nullptr);
    EXPECT_TRUE(got->hasCost);
    EXPECT_EQ(got->cost, 7.0);
    EXPECT_EQ(cache.stats().hits, 2u);
    EXPECT_EQ(cache.stats().misses, 3u);
}

TEST(SegmentCache, AFullTableEvictsButNeverAnswersWrongly)
{
    // 64 slots, 5000 keys: whatever is found is what was stored under that key.
    SegmentCache cache(1, 64);
    EXPECT_EQ(cache.capacity(), 64u);
    std::vector<std::uint64_t> key(cache.keyWords());
    std::size_t found = 0;
    for (int round = 0; round < 2; ++round)
        for (int i = 0; i < 5000; ++i)
        {
            const double a = i, b = i % 7;
            cache.makeKey(&a, &b, key.data());
            const std::uint64_t h = cache.hash(key.data());
            if (const SegmentCache::Facts *f = cache.find(key.data(), h))
            {
                ++found;
                EXPECT_EQ(f->length, a + 0.5 * b);
            }
            else
            {
                SegmentCache::Facts g;
                g.length = a + 0.5 * b;
                cache.store(key.data(), h, g);
            }
        }
    EXPECT_LT(found, 200u);               // the second round finds only what survived
    const double a = 4999, b = 4999 % 7;  // the last key stored is still there
    cache.makeKey(&a, &b, key.data());
    EXPECT_NE(cache.find(key.data(), cache.hash(key.data())), nullptr);
}

TEST(SegmentCache, CachedEvaluationIsTheUncachedOneForAnAdditiveObjective)
{
    auto ss = clutter();
    expectCachedEqualsUncached(std::make_shared<ob::PathLengthOptimizationObjective>(ss->getSpaceInformation()), ss);
}

TEST(SegmentCache, CachedEvaluationIsTheUncachedOneForADescendingObjective)
{
    auto ss = clutter();
    expectCachedEqualsUncached(std::make_shared<ob::MaximizeMinClearanceObjective>(ss->getSpaceInformation()), ss);
}

TEST(SegmentCache, CachedEvaluationIsTheUncachedOneForAWholePathCost)
{
    auto ss = clutter();
    expectCachedEqualsUncached(std::make_shared<TurnsAndLength>(ss->getSpaceInformation()), ss);
}

TEST(SegmentCache, BatchesOnAnyThreadCountGiveTheUncachedValues)
{
    auto ss = clutter();
    const auto opt = std::make_shared<ob::PathLengthOptimizationObjective>(ss->getSpaceInformation());
    for (unsigned threads : {1u, 2u, 4u})
    {
        Pair p(ss, opt, 5);
        const auto xs = candidates(p.cached, 1200, 11);
        std::vector<double> X;
        for (const auto &x : xs)
            X.insert(X.end(), x.begin(), x.end());
        std::vector<double> out(xs.size());
        ompl_mcoa::optim::Evaluator ev(p.cached, threads);
        ev.beginCall(ompl_mcoa::optim::Budget{});
        ev.evaluate(X.data(), xs.size(), out.data());
        for (std::size_t i = 0; i < xs.size(); ++i)
            EXPECT_TRUE(sameBits(out[i], p.plain.fitness(xs[i].data()))) << threads << " threads, row " << i;
        EXPECT_GT(p.cached.segmentCacheStats().hits, 0u);
    }
}

TEST(SegmentCache, AnOptimizerRunIsTheSameCachedOrNotOnAnyThreadCount)
{
    auto ss = clutter();
    const auto opt = std::make_shared<ob::PathLengthOptimizationObjective>(ss->getSpaceInformation());
    std::vector<double> reference;
    double referenceValue = 0.0;
    for (bool cached : {false, true})
        for (unsigned threads : {1u, 3u})
        {
            Pair p(ss, opt, 4);
            const WaypointProblem &problem = cached ? p.cached : p.plain;
            auto mcoa = ompl_mcoa::optim::createAlgorithm("MCOA");
            mcoa->setPopulationSize(20);
            mcoa->setSeed(5);
            mcoa->setThreads(threads);
            ompl_mcoa::optim::Budget budget;
            budget.evaluations = 3000;
            const auto r = mcoa->run(problem, budget);
            if (reference.empty())
            {
                reference = r.bestPoint;
                referenceValue = r.bestValue;
                continue;
            }
            EXPECT_EQ(r.bestPoint, reference) << (cached ? "cached, " : "uncached, ") << threads << " threads";
            EXPECT_TRUE(sameBits(r.bestValue, referenceValue));
        }
}

TEST(SegmentCache, AnInterruptedEvaluationLeavesTheCacheExact)
{
    auto ss = clutter();
    const auto opt = std::make_shared<ob::PathLengthOptimizationObjective>(ss->getSpaceInformation());
    Pair p(ss, opt, 40);
    const auto xs = candidates(p.cached, 300, 13);
    std::size_t polls = 0, interrupted = 0;
    p.cached.setInterrupt([&] { return ++polls % 17 == 0; });
    for (const auto &x : xs)
        try
        {
            p.cached.fitness(x.data());
        }
        catch (const ompl_mcoa::optim::EvaluationInterrupted &)
        {
            ++interrupted;
        }
    EXPECT_GT(interrupted, 10u);
    p.cached.setInterrupt({});
    for (std::size_t i = 0; i < xs.size(); ++i)
        EXPECT_TRUE(sameBits(p.cached.fitness(xs[i].data()), p.plain.fitness(xs[i].data()))) << "candidate " << i;
}
