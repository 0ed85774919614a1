#pragma once
// Small OMPL worlds with exact geometry for the planner tests: discs and axis-aligned boxes
// in the plane (R^2 or the position part of SE2), free R^n boxes.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

namespace testworlds
{
    namespace ob = ompl::base;
    namespace og = ompl::geometric;

    struct Disc
    {
        double x, y, r;
    };
    struct Box
    {
        double x0, y0, x1, y1;
    };

    struct Obstacles
    {
        std::vector<Disc> discs;
        std::vector<Box> boxes;

        bool pointFree(double x, double y) const
        {
            for (const auto &d : discs)
                if (std::hypot(x - d.x, y - d.y) < d.r)
                    return false;
            for (const auto &b : boxes)
                if (x > b.x0 && x < b.x1 && y > b.y0 && y < b.y1)
                    return false;
            return true;
        }
        double clearance(double x, double y) const
        {
            double c = std::numeric_limits<double>::infinity();
            for (const auto &d : discs)
                c = std::min(c, std::hypot(x - d.x, y - d.y) - d.r);
            for (const auto &b : boxes)
            {
                const double dx = std::max({b.x0 - x, 0.0, x - b.x1}), dy = std::max({b.y0 - y, 0.0, y - b.y1});
                c = std::min(c, (dx == 0 && dy == 0) ? -std::min({x - b.x0, b.x1 - x, y - b.y0, b.y1 - y}) :
                                                       std::hypot(dx, dy));
            }
            return c;
        }
        // Exact: the segment's distance to each disc centre, Liang-Barsky clipping for boxes.
        bool segmentFree(double ax, double ay, double bx, double by) const
        {
            for (const auto &d : discs)
            {
                const double vx = bx - ax, vy = by - ay, l2 = vx * vx + vy * vy;
                double t = l2 > 0 ? ((d.x - ax) * vx + (d.y - ay) * vy) / l2 : 0.0;
                t = std::clamp(t, 0.0, 1.0);
                if (std::hypot(ax + t * vx - d.x, ay + t * vy - d.y) < d.r)
                    return false;
            }
            for (const auto &b : boxes)
            {
                double t0 = 0.0, t1 = 1.0;
                const double p[4] = {-(bx - ax), bx - ax, -(by - ay), by - ay};
                const double q[4] = {ax - b.x0, b.x1 - ax, ay - b.y0, b.y1 - ay};
                bool outside = false;
                for (int i = 0; i < 4 && !outside; ++i)
                {
                    if (p[i] == 0.0)
                    {
                        if (q[i] <= 0.0)
                            outside = true;
                    }
                    else
                    {
                        const double t = q[i] / p[i];
                        if (p[i] < 0)
                            t0 = std::max(t0, t);
                        else
                            t1 = std::min(t1, t);
                    }
                }
                if (!outside && t0 < t1)
                    return false;  // open interior crossed
            }
            return true;
        }
    };

    /// ompl::RNG::setSeed without OMPL's "Random number generation already started" warning
    /// (the tests reseed on purpose, to run one seed twice); the log level is ERROR afterwards.
    inline void reseed(std::uint_fast32_t seed)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
        ompl::RNG::setSeed(seed);
        ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    }

    /// Sets OMPL's log level before a test file's tests run: a file declares one at namespace
    /// scope (`const testworlds::LogLevel quiet(ompl::msg::LOG_ERROR);`), so that the planners'
    /// informational lines do not flood the test output.
    struct LogLevel
    {
        explicit LogLevel(ompl::msg::LogLevel level)
        {
            ompl::msg::setLogLevel(level);
        }
    };

    /// The plane coordinates of a state of R^n or SE2.
    inline const double *xy(const ob::StateSpace &space, const ob::State *s)
    {
        if (space.getType() == ob::STATE_SPACE_SE2)
            return s->as<ob::SE2StateSpace::StateType>()->as<ob::RealVectorStateSpace::StateType>(0)->values;
        return s->as<ob::RealVectorStateSpace::StateType>()->values;
    }

    class Checker : public ob::StateValidityChecker
    {
    public:
        Checker(const ob::SpaceInformationPtr &si, Obstacles o) : ob::StateValidityChecker(si), o_(std::move(o))
        {
        }
        bool isValid(const ob::State *s) const override
        {
            const double *p = xy(*si_->getStateSpace(), s);
            return si_->satisfiesBounds(s) && o_.pointFree(p[0], p[1]);
        }
        double clearance(const ob::State *s) const override
        {
            const double *p = xy(*si_->getStateSpace(), s);
            return o_.clearance(p[0], p[1]);
        }

    private:
        Obstacles o_;
    };

    class ExactMotion : public ob::MotionValidator
    {
    public:
        ExactMotion(const ob::SpaceInformationPtr &si, Obstacles o) : ob::MotionValidator(si), o_(std::move(o))
        {
        }
        bool checkMotion(const ob::State *a, const ob::State *b) const override
        {
            if (!si_->isValid(b))
                return false;
            const double *p = xy(*si_->getStateSpace(), a), *q = xy(*si_->getStateSpace(), b);
            return o_.segmentFree(p[0], p[1], q[0], q[1]);
        }
        bool checkMotion(const ob::State *a, const ob::State *b, std::pair<ob::State *, double> &last) const override
        {
            if (checkMotion(a, b))
                return true;
            // bisection for the last valid point along the segment
            double lo = 0.0, hi = 1.0;
            ob::State *tmp = si_->allocState();
            for (int i = 0; i < 40; ++i)
            {
                const double mid = 0.5 * (lo + hi);
                si_->getStateSpace()->interpolate(a, b, mid, tmp);
                if (checkMotion(a, tmp))
                    lo = mid;
                else
                    hi = mid;
            }
            if (last.first)
                si_->getStateSpace()->interpolate(a, b, lo, last.first);
            last.second = lo;
            si_->freeState(tmp);
            return false;
        }

    private:
        Obstacles o_;
    };

    /// R^dim box [0, 10]^dim with obstacles in the first two coordinates.
    inline og::SimpleSetupPtr plane(Obstacles o, std::vector<double> start, std::vector<double> goal)
    {
        const unsigned dim = static_cast<unsigned>(start.size());
        auto space = std::make_shared<ob::RealVectorStateSpace>(dim);
        space->setBounds(0.0, 10.0);
        auto ss = std::make_shared<og::SimpleSetup>(space);
        auto si = ss->getSpaceInformation();
        ss->setStateValidityChecker(std::make_shared<Checker>(si, o));
        si->setMotionValidator(std::make_shared<ExactMotion>(si, o));
        ob::ScopedState<> s(space), g(space);
        for (unsigned i = 0; i < dim; ++i)
        {
            s[i] = start[i];
            g[i] = goal[i];
        }
        ss->setStartAndGoalStates(s, g);
        si->setup();
        return ss;
    }

    inline og::SimpleSetupPtr free(std::vector<double> start, std::vector<double> goal)
    {
        return plane(Obstacles{}, std::move(start), std::move(goal));
    }

    /// One disc of radius 2 at (5, 5); start (1, 5), goal (9, 5).
    inline Obstacles oneDisc()
    {
        return Obstacles{{Disc{5.0, 5.0, 2.0}}, {}};
    }
    inline og::SimpleSetupPtr discWorld()
    {
        return plane(oneDisc(), {1.0, 5.0}, {9.0, 5.0});
    }

    /// Tangent-arc-tangent length around a disc of radius r whose centre is at distance d from
    /// both start and goal, start-centre-goal collinear.
    inline double tangentArcTangent(double d, double r)
    {
        const double pi = 3.14159265358979323846;
        return 2.0 * std::sqrt(d * d - r * r) + r * (pi - 2.0 * std::acos(r / d));
    }

    /// A wall x in [4.5, 5.5] over the whole height: no path exists.
    inline og::SimpleSetupPtr wallWorld()
    {
        return plane(Obstacles{{}, {Box{4.5, -1.0, 5.5, 11.0}}}, {1.0, 5.0}, {9.0, 5.0});
    }

    /// An SE(2) space over [-half, half]^2 where every state is valid, set up.
    inline ob::SpaceInformationPtr freeSe2(double half)
    {
        auto se2 = std::make_shared<ob::SE2StateSpace>();
        ob::RealVectorBounds b(2);
        b.setLow(-half);
        b.setHigh(half);
        se2->setBounds(b);
        auto si = std::make_shared<ob::SpaceInformation>(se2);
        si->setStateValidityChecker([](const ob::State *) { return true; });
        si->setup();
        return si;
    }

    /// A path through \p points, each a state's coordinates (StateSpace::copyFromReals).
    inline og::PathGeometric pathOf(const ob::SpaceInformationPtr &si, const std::vector<std::vector<double>> &points)
    {
        og::PathGeometric p(si);
        ob::State *s = si->allocState();
        for (const auto &q : points)
        {
            si->getStateSpace()->copyFromReals(s, q);
            p.append(s);
        }
        si->freeState(s);
        return p;
    }

    /// The coordinates of every state of \p p (StateSpace::copyToReals).
    inline std::vector<std::vector<double>> pointsOf(const og::PathGeometric &p)
    {
        std::vector<std::vector<double>> out(p.getStateCount());
        for (std::size_t i = 0; i < out.size(); ++i)
            p.getSpaceInformation()->getStateSpace()->copyToReals(out[i], p.getState(static_cast<unsigned>(i)));
        return out;
    }

    /// Independent fine check of a path: every segment sampled at 1e-3.
    inline bool pathValidFine(const og::PathGeometric &p, const Obstacles &o)
    {
        const auto &space = *p.getSpaceInformation()->getStateSpace();
        for (std::size_t i = 0; i + 1 < p.getStateCount(); ++i)
        {
            const double *a = xy(space, p.getState(i)), *b = xy(space, p.getState(i + 1));
            const double len = std::hypot(b[0] - a[0], b[1] - a[1]);
            const int n = std::max(1, static_cast<int>(len / 1e-3));
            for (int k = 0; k <= n; ++k)
            {
                const double t = static_cast<double>(k) / n;
                if (!o.pointFree(a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])))
                    return false;
            }
        }
        return true;
    }
}  // namespace testworlds
