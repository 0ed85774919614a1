// pathCost() and PathMeter (PathMetrics.h).
#include "ompl_mcoa/programs/PathMetrics.h"

#include <algorithm>
#include <cmath>

#include "ompl_mcoa/planners/PathCostObjective.h"
#include "ompl_mcoa/planners/objectives/PathObjective.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ompl_mcoa::programs
{
    double pathCost(const ob::OptimizationObjectivePtr &objective, const og::PathGeometric &path)
    {
        if (!objective)
            return path.length();
        if (const auto *whole = dynamic_cast<const PathCostObjective *>(objective.get()))
        {
            std::vector<const ob::State *> states;
            states.reserve(path.getStateCount());
            for (std::size_t i = 0; i < path.getStateCount(); ++i)
                states.push_back(path.getState(static_cast<unsigned>(i)));
            return whole->pathCost(states).value();
        }
        return path.cost(objective).value();
    }

    PathMeter::PathMeter(worlds::ScenarioPtr scenario, og::SimpleSetupPtr setup)
      : scenario_(std::move(scenario))
      , setup_(std::move(setup))
      , step_(setup_->getSpaceInformation()->getStateSpace()->getMaximumExtent() * 1e-4)
    {
    }

    namespace
    {
        /// The PathObjective's terms and limits, and Bench-MR's curvature and AOL.
        void measureShape(const og::PathGeometric &path, const ob::OptimizationObjectivePtr &objective, PathQuality &q)
        {
            std::vector<const ob::State *> states;
            for (std::size_t i = 0; i < path.getStateCount(); ++i)
                states.push_back(path.getState(static_cast<unsigned>(i)));
            if (const auto *po = dynamic_cast<const objectives::PathObjective *>(objective.get()))
            {
                const objectives::PathEvaluation e = po->evaluate(states);
                q.baseCost = e.base;
                q.withinLimits = e.withinLimits;
                for (std::size_t k = 0; k < po->terms().size(); ++k)
                    q.terms.emplace_back(objectives::termName(po->terms()[k].kind), e.values[k]);
            }
            try
            {
                const objectives::PositionReader reader(path.getSpaceInformation()->getStateSpace());
                const objectives::Polyline line(reader, states);
                q.aol = objectives::angleOverLength(line);
                q.maxCurvature = objectives::maxCurvature(line, kBenchMrWindow);
            }
            catch (const std::invalid_argument &)
            {
                // a space without a position part: no shape metrics (NaN)
            }
        }
    }  // namespace

    PathQuality PathMeter::measure(const og::PathGeometric &path) const
    {
        PathQuality q;
        const auto si = setup_->getSpaceInformation();
        q.states = path.getStateCount();
        if (path.getStateCount() == 0)
            return q;
        const auto objective = setup_->getProblemDefinition()->getOptimizationObjective();
        q.cost = pathCost(objective, path);
        q.additiveCost = objective ? path.cost(objective).value() : path.length();
        q.length = scenario_->pathLength(path);
        q.ratio = lengthRatio(q.length, scenario_->optimum());

        std::vector<std::vector<double>> pts;
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
        {
            pts.push_back(scenario_->toWorld(path.getState(static_cast<unsigned>(i))));
            q.world.push_back(pts.back());
        }
        q.turning = turningDegrees(pts);
        measureShape(path, objective, q);

        const auto checker = si->getStateValidityChecker();
        ob::State *s = si->allocState();
        bool ok = true;
        double clearance = std::numeric_limits<double>::infinity();
        auto visit = [&](const ob::State *st)
        {
            if (!si->satisfiesBounds(st) || !checker->isValid(st))
                ok = false;
            clearance = std::min(clearance, checker->clearance(st));
        };
        visit(path.getState(0));
        for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
        {
            const auto *a = path.getState(static_cast<unsigned>(i));
            const auto *b = path.getState(static_cast<unsigned>(i + 1));
            const double d = si->distance(a, b);
            const auto n = static_cast<std::size_t>(std::ceil(d / step_));
            for (std::size_t k = 1; k <= n; ++k)
            {
                si->getStateSpace()->interpolate(a, b, static_cast<double>(k) / static_cast<double>(n), s);
                visit(s);
            }
            if (n == 0)
                visit(b);
        }
        si->freeState(s);
        q.correct = ok;
        q.clearance = std::isfinite(clearance) ? clearance : PathQuality::nan;
        return q;
    }

    double lengthRatio(double length, double optimum)
    {
        return optimum > 0 && std::isfinite(optimum) ? length / optimum : PathQuality::nan;
    }

    double turningDegrees(const std::vector<std::vector<double>> &pts)
    {
        double total = 0;
        std::vector<double> prev;
        for (std::size_t i = 0; i + 1 < pts.size(); ++i)
        {
            std::vector<double> d(pts[i].size());
            double n = 0;
            for (std::size_t j = 0; j < d.size(); ++j)
            {
                d[j] = pts[i + 1][j] - pts[i][j];
                n += d[j] * d[j];
            }
            if (n < 1e-24)
                continue;
            n = std::sqrt(n);
            for (auto &v : d)
                v /= n;
            if (!prev.empty())
            {
                double dot = 0;
                for (std::size_t j = 0; j < d.size(); ++j)
                    dot += d[j] * prev[j];
                total += std::acos(std::clamp(dot, -1.0, 1.0)) * 180.0 / M_PI;
            }
            prev = d;
        }
        return total;
    }
}  // namespace ompl_mcoa::programs
