#include "ompl_mcoa/worlds/uav/UavProblem.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <typeinfo>

#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "ompl_mcoa/worlds/uav/Geometry.h"

namespace ob = ompl::base;

namespace ompl_mcoa::worlds::uav
{
    namespace
    {
        constexpr double inf = std::numeric_limits<double>::infinity();
    }

    UavModel::UavModel(World w, double resolution) : world(std::move(w))
    {
        world.validate();
        zlo = std::min(0.0, world.terrain->minHeight());
        zhi = world.zCeiling();
        terrainResolution = resolution > 0 ? resolution : 0.5 * std::min(world.terrain->dx(), world.terrain->dy());
        threats = std::make_shared<const ThreatField>(world.threats, world.droneRadius, zlo, zhi);
    }

    bool UavModel::pointValid(const Point3 &p) const
    {
        if (!inBounds(p))
            return false;
        return aboveTerrain(p[0], p[1], p[2]) && threats->pointClear(p);
    }

    namespace
    {
        /// Number of pieces of a-b of x-y length <= res (at least one: a vertical motion).
        std::size_t terrainPieces(const Point3 &a, const Point3 &b, double res)
        {
            const double len = std::hypot(b[0] - a[0], b[1] - a[1]);
            return std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(len / res)));
        }
    }  // namespace

    namespace
    {
        using Run = ompl_mcoa::SampleRun;
        constexpr std::size_t kFirstRun = 16;     ///< samples in the first run (a block's at 2 a cell)
        constexpr std::size_t kFirstSamples = 8;  ///< the same for invalidSamples (7 map units apart)
        constexpr std::size_t kMaxRun = 1024;     ///< runs grow to at most this many samples
        constexpr std::size_t kLeafRun = 4;       ///< an undecided run this short is tested sample by sample

        /// The terrain's verdict on every point whose coordinates lie between p's and q's: all
        /// at least `clearance` above the terrain, all below that, or not known. Exact: the
        /// bounds contain height()'s rounding, and a + c rounds monotonically in a.
        Run terrainVerdict(const Terrain &T, double clearance, const Point3 &p, const Point3 &q)
        {
            for (int i = 0; i < 3; ++i)
                if (std::isnan(p[i]) || std::isnan(q[i]))
                    return Run::Unknown;
            double lo, hi;
            T.boundsOver(std::min(p[0], q[0]), std::max(p[0], q[0]), std::min(p[1], q[1]), std::max(p[1], q[1]), lo,
                         hi);
            if (std::max(p[2], q[2]) < lo + clearance)
                return Run::Fail;
            if (std::min(p[2], q[2]) >= hi + clearance)
                return Run::Pass;
            return Run::Unknown;
        }
    }  // namespace

    std::size_t UavModel::firstTerrainFailure(const Point3 &a, const Point3 &b, std::size_t &n) const
    {
        // The pieces [t_k, t_k+1], t_k = k / n, of x-y length <= terrainResolution, each tested
        // exactly (Terrain::segmentAbove). A point's coordinates grow monotonically with t
        // (a + t (b - a) rounds monotonically in t), so the pieces of a run lie in the box of
        // its first and last points: where the terrain's bounds over that box decide, they
        // decide every point of the run.
        n = terrainPieces(a, b, terrainResolution);
        const Terrain &T = *world.terrain;
        const double c = world.terrainClearance, last = static_cast<double>(n);
        auto point = [&](std::size_t k)
        {
            const double t = static_cast<double>(k) / last;
            return Point3{a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])};
        };
        std::size_t first = n;
        ompl_mcoa::sampleRuns(
            n, kFirstRun, kLeafRun, kMaxRun,
            [&](std::size_t k0, std::size_t k1) { return terrainVerdict(T, c, point(k0), point(k1)); },
            // Point k > 0 ended the piece before or a run found above: known to pass.
            [&](std::size_t k) { return T.segmentAbove(point(k), point(k + 1), c, k > 0); },
            [&](std::size_t k0, std::size_t) { return first = k0, true; });
        return first;
    }

    std::size_t UavModel::invalidSamples(const ob::StateSpace &space, const ob::State *a, const ob::State *b,
                                         std::size_t n, ob::State *probe, const std::function<void()> &poll) const
    {
        // The samples are the space's interpolations, as the generic count makes them; a
        // RealVectorStateSpace's (from + (to - from) t per coordinate) grow monotonically with t,
        // so a run's samples lie in the box of its first and last (firstTerrainFailure()).
        const bool monotone = typeid(space) == typeid(ob::RealVectorStateSpace);
        std::size_t work = 0, bad = 0;
        auto sample = [&](std::size_t j)
        {
            if (++work % kSamplesPerPoll == 0)
                poll();
            space.interpolate(a, b, (static_cast<double>(j) + 0.5) / static_cast<double>(n), probe);
            return toPoint(probe);
        };
        const auto judge = [&](std::size_t j0, std::size_t j1)
        {
            if (!monotone)
                return Run::Unknown;
            const Point3 p = sample(j0), q = sample(j1 - 1);
            const Run v = terrainVerdict(*world.terrain, world.terrainClearance, p, q);
            if (v != Run::Pass)
                return v;
            // The bounds test is monotone too: both ends inside, every sample inside.
            return inBounds(p) && inBounds(q) && threats->clearAround(p, q) ? Run::Pass : Run::Unknown;
        };
        ompl_mcoa::sampleRuns(
            n, kFirstSamples, kLeafRun, kMaxRun, judge, [&](std::size_t j) { return pointValid(sample(j)); },
            [&](std::size_t j0, std::size_t j1) { return bad += j1 - j0, false; });
        return bad;
    }

    bool UavModel::segmentValid(const Point3 &a, const Point3 &b) const
    {
        // The threats first: their exact test costs less than the terrain's samples.
        if (!threats->segmentClear(a, b))
            return false;
        std::size_t n;
        return firstTerrainFailure(a, b, n) >= n;
    }

    double UavModel::lastValidFraction(const Point3 &a, const Point3 &b) const
    {
        std::size_t n;
        const std::size_t bad = firstTerrainFailure(a, b, n);
        double tBad = 2, tGood = 1;
        if (bad < n)  // the piece [bad / n, (bad + 1) / n] dips; its start is valid (or is a)
        {
            tBad = static_cast<double>(bad + 1) / static_cast<double>(n);
            tGood = static_cast<double>(bad) / static_cast<double>(n);
        }
        const double tThreat = threats->firstContact(a, b);
        if (tThreat < tBad)
        {
            // Back off a little from the contact so that the reported state is valid.
            const double len = std::sqrt((b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]) +
                                         (b[2] - a[2]) * (b[2] - a[2]));
            const double back = len > 0 ? 1e-6 * std::max(1.0, world.droneRadius) / len : 0.0;
            return std::max(0.0, std::min(tGood, tThreat - back));
        }
        return tGood;
    }

    ob::StateSpacePtr makeUavStateSpace(const UavModel &model)
    {
        auto space = std::make_shared<ob::RealVectorStateSpace>(3);
        ob::RealVectorBounds b(3);
        b.setLow(0, model.world.xmin);
        b.setHigh(0, model.world.xmax);
        b.setLow(1, model.world.ymin);
        b.setHigh(1, model.world.ymax);
        b.setLow(2, model.zlo);
        b.setHigh(2, model.zhi);
        space->setBounds(b);
        space->setName("uav");
        return space;
    }

    Point3 toPoint(const ob::State *s)
    {
        const auto *v = s->as<ob::RealVectorStateSpace::StateType>();
        return {v->values[0], v->values[1], v->values[2]};
    }

    // ---------------------------------------------------------------------------------------
    UavValidityChecker::UavValidityChecker(const ob::SpaceInformationPtr &si, UavModelPtr model)
      : ob::StateValidityChecker(si), model_(std::move(model))
    {
        specs_.clearanceComputationType = ob::StateValidityCheckerSpecs::APPROXIMATE;
    }

    bool UavValidityChecker::isValid(const ob::State *state) const
    {
        return model_->pointValid(toPoint(state));
    }

    std::size_t UavValidityChecker::invalidSamples(const ob::StateSpace &space, const ob::State *a, const ob::State *b,
                                                   std::size_t n, ob::State *probe,
                                                   const std::function<void()> &poll) const
    {
        return model_->invalidSamples(space, a, b, n, probe, poll);
    }

    double UavValidityChecker::clearance(const ob::State *state) const
    {
        const Point3 p = toPoint(state);
        const World &w = model_->world;
        double c = p[2] - w.terrain->height(p[0], p[1]) - w.terrainClearance;
        c = std::min(c, model_->threats->clearance(p));
        c = std::min({c, p[0] - w.xmin, w.xmax - p[0], p[1] - w.ymin, w.ymax - p[1]});
        return c;
    }

    // ---------------------------------------------------------------------------------------
    UavMotionValidator::UavMotionValidator(const ob::SpaceInformationPtr &si, UavModelPtr model)
      : ob::MotionValidator(si), model_(std::move(model))
    {
    }

    bool UavMotionValidator::checkMotion(const ob::State *s1, const ob::State *s2) const
    {
        if (!si_->isValid(s2))
        {
            invalid_++;
            return false;
        }
        const bool ok = model_->segmentValid(toPoint(s1), toPoint(s2));
        ok ? valid_++ : invalid_++;
        return ok;
    }

    bool UavMotionValidator::checkMotion(const ob::State *s1, const ob::State *s2,
                                         std::pair<ob::State *, double> &lastValid) const
    {
        const Point3 a = toPoint(s1), b = toPoint(s2);
        if (si_->isValid(s2) && model_->segmentValid(a, b))
        {
            valid_++;
            return true;
        }
        const double t = model_->lastValidFraction(a, b);
        lastValid.second = t;
        if (lastValid.first)
            si_->getStateSpace()->interpolate(s1, s2, t, lastValid.first);
        invalid_++;
        return false;
    }

    // ---------------------------------------------------------------------------------------
    UavObjective::UavObjective(const ob::SpaceInformationPtr &si, UavModelPtr model, Weights weights)
      : ob::OptimizationObjective(si), model_(std::move(model)), w_(weights)
    {
        description_ = "UAV J1..J4 (weights " + std::to_string(w_.length) + "/" + std::to_string(w_.threat) + "/" +
                       std::to_string(w_.altitude) + "/" + std::to_string(w_.smoothness) + ")";
        setCostThreshold(ob::Cost(-inf));  // never "good enough": optimise for the whole time
        // Cost-to-go for the informed planners (InformedRRT*, BIT*, AIT*): w1 times the
        // distance to the goal region, a lower bound since J2, J3, J4 >= 0.
        const double w1 = w_.length;
        setCostToGoHeuristic(
            [w1](const ob::State *s, const ob::Goal *g)
            {
                const auto *region = dynamic_cast<const ob::GoalRegion *>(g);
                if (!region)
                    return ob::Cost(0.0);
                return ob::Cost(w1 * std::max(region->distanceGoal(s) - region->getThreshold(), 0.0));
            });
    }

    double UavObjective::length(const Point3 &a, const Point3 &b) const
    {
        return std::sqrt((b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]) + (b[2] - a[2]) * (b[2] - a[2]));
    }

    double UavObjective::threat(const Point3 &a, const Point3 &b) const
    {
        const World &w = model_->world;
        const ThreatField &f = *model_->threats;
        const double grow = w.droneRadius + w.dangerMargin;
        double J2 = 0;
        f.forEachCandidate(a, b, w.dangerMargin,
                           [&](std::size_t i)
                           {
                               const Cylinder &c = f.cylinders()[i];
                               // Part of the motion inside the z range grown by drone + margin.
                               double t0 = 0, t1 = 1;
                               const double dz = b[2] - a[2];
                               if (dz == 0)
                               {
                                   if (a[2] < c.zmin - grow || a[2] > c.zmax + grow)
                                       return false;
                               }
                               else
                               {
                                   double u0 = (c.zmin - grow - a[2]) / dz, u1 = (c.zmax + grow - a[2]) / dz;
                                   if (u0 > u1)
                                       std::swap(u0, u1);
                                   t0 = std::max(0.0, u0);
                                   t1 = std::min(1.0, u1);
                                   if (t0 > t1)
                                       return false;
                               }
                               const double ax = a[0] + t0 * (b[0] - a[0]), ay = a[1] + t0 * (b[1] - a[1]);
                               const double bx = a[0] + t1 * (b[0] - a[0]), by = a[1] + t1 * (b[1] - a[1]);
                               const double d = geometry::pointSegmentDistance(c.x, c.y, ax, ay, bx, by);
                               J2 += geometry::threatTerm(d, c.radius + w.droneRadius, c.radius + grow, w.jInf);
                               return false;
                           });
        return J2;
    }

    double UavObjective::altitude(const Point3 &p) const
    {
        const World &w = model_->world;
        return std::fabs(p[2] - w.terrain->height(p[0], p[1]) - 0.5 * (w.altitudeMin + w.altitudeMax));
    }

    ob::Cost UavObjective::stateCost(const ob::State *s) const
    {
        return ob::Cost(w_.altitude * altitude(toPoint(s)));
    }

    ob::Cost UavObjective::motionCost(const ob::State *s1, const ob::State *s2) const
    {
        const Point3 a = toPoint(s1), b = toPoint(s2);
        double c = 0;
        if (w_.length != 0)
            c += w_.length * length(a, b);
        if (w_.threat != 0)
            c += w_.threat * threat(a, b);
        if (w_.altitude != 0)
            c += w_.altitude * 0.5 * (altitude(a) + altitude(b));
        return ob::Cost(c);
    }

    ob::Cost UavObjective::motionCostHeuristic(const ob::State *s1, const ob::State *s2) const
    {
        return ob::Cost(w_.length * length(toPoint(s1), toPoint(s2)));
    }

    UavCostTerms UavObjective::terms(const std::vector<Point3> &p) const
    {
        UavCostTerms t;
        for (std::size_t i = 0; i + 1 < p.size(); ++i)
        {
            t.J1 += length(p[i], p[i + 1]);
            t.J2 += threat(p[i], p[i + 1]);
            t.J3 += 0.5 * (altitude(p[i]) + altitude(p[i + 1]));
        }
        if (p.size() >= 3)
        {
            std::vector<double> x(p.size()), y(p.size()), z(p.size());
            for (std::size_t i = 0; i < p.size(); ++i)
                x[i] = p[i][0], y[i] = p[i][1], z[i] = p[i][2];
            t.J4 = geometry::smoothness(x.data(), y.data(), z.data(), p.size(), model_->world.turnMax,
                                        model_->world.climbMax);
        }
        t.cost = w_.length * t.J1 + w_.threat * t.J2 + w_.altitude * t.J3 + w_.smoothness * t.J4;
        return t;
    }

    UavCostTerms UavObjective::terms(const std::vector<const ob::State *> &states) const
    {
        std::vector<Point3> p;
        p.reserve(states.size());
        for (const auto *s : states)
            p.push_back(toPoint(s));
        return terms(p);
    }

    ob::Cost UavObjective::pathCost(const std::vector<const ob::State *> &states) const
    {
        return ob::Cost(terms(states).cost);
    }

    std::shared_ptr<UavObjective> makeLengthObjective(const ob::SpaceInformationPtr &si, UavModelPtr m)
    {
        return std::make_shared<UavObjective>(si, std::move(m), Weights{1, 0, 0, 0});
    }
    std::shared_ptr<UavObjective> makeThreatObjective(const ob::SpaceInformationPtr &si, UavModelPtr m)
    {
        return std::make_shared<UavObjective>(si, std::move(m), Weights{0, 1, 0, 0});
    }
    std::shared_ptr<UavObjective> makeAltitudeObjective(const ob::SpaceInformationPtr &si, UavModelPtr m)
    {
        return std::make_shared<UavObjective>(si, std::move(m), Weights{0, 0, 1, 0});
    }
    std::shared_ptr<UavObjective> makeSmoothnessObjective(const ob::SpaceInformationPtr &si, UavModelPtr m)
    {
        return std::make_shared<UavObjective>(si, std::move(m), Weights{0, 0, 0, 1});
    }
}  // namespace ompl_mcoa::worlds::uav
