#include "ompl_mcoa/planners/pipeline/Endpoints.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <ompl/util/Console.h>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ompl_mcoa
{
    ob::PlannerStatus Endpoints::collect(ob::PlannerInputStates &pis, const ob::SpaceInformationPtr &si,
                                         const ob::GoalSampleableRegion &goal,
                                         const ob::PlannerTerminationCondition &ptc, const std::string &name)
    {
        while (const ob::State *s = pis.nextStart())
            starts.push_back(s);
        if (starts.empty())
        {
            OMPL_ERROR("%s: There are no valid initial states!", name.c_str());
            return ob::PlannerStatus::INVALID_START;
        }
        // Goal samples available now (a GoalState or GoalStates is exhausted after its states;
        // a region is sampled up to kGoalSampleAttempts times). Only a goal that cannot sample
        // yet but could later (GoalLazySamples) is waited for, under ptc.
        for (unsigned attempt = 0; attempt < kGoalSampleAttempts && goals.size() < kGoalSamples; ++attempt)
        {
            if (const ob::State *g = pis.nextGoal())
                goals.emplace_back(si->getStateSpace(), g);
            else if (!(pis.getSampledGoalsCount() < goal.maxSampleCount() && goal.canSample()))
                break;
        }
        if (goals.empty() && !goal.canSample() && goal.couldSample())
            if (const ob::State *g = pis.nextGoal(ptc))
                goals.emplace_back(si->getStateSpace(), g);
        if (goals.empty())
        {
            OMPL_ERROR("%s: Unable to sample any valid states for goal tree", name.c_str());
            return ob::PlannerStatus::INVALID_GOAL;
        }
        return ob::PlannerStatus::UNKNOWN;
    }

    std::unique_ptr<WaypointProblem> Endpoints::choose(const ob::SpaceInformationPtr &si,
                                                       const ob::OptimizationObjectivePtr &opt,
                                                       const std::shared_ptr<const StateEncoder> &encoder,
                                                       std::size_t waypoints, const std::string &name) const
    {
        std::unique_ptr<WaypointProblem> chosen;
        double chosenFitness = std::numeric_limits<double>::infinity();
        for (const auto *s : starts)
            for (const auto &g : goals)
            {
                auto p = std::make_unique<WaypointProblem>(si, opt, encoder, s, g.get(), waypoints);
                const double f = p->evaluate(p->straightLine().data()).fitness;
                if (!chosen || f < chosenFitness)
                {
                    chosen = std::move(p);
                    chosenFitness = f;
                }
            }
        if (starts.size() > 1 || goals.size() > 1)
            OMPL_INFORM("%s: %zu starts and %zu goal samples; optimising the pair whose straight line ranks best",
                        name.c_str(), starts.size(), goals.size());
        return chosen;
    }

    og::PathGeometric approximatePath(const ob::SpaceInformationPtr &si, const og::PathGeometric &cand,
                                      const ob::GoalSampleableRegion &goal, double &distance)
    {
        const auto space = si->getStateSpace();
        const double step = std::max(space->getLongestValidSegmentLength(), 1e-12);
        ob::ScopedState<> last(si), probe(si), cut(si);
        si->copyState(cut.get(), cand.getState(0));
        std::size_t cutSegment = 0;  // the path is states[0..cutSegment] then `cut`
        double cutT = 0.0;
        distance = goal.distanceGoal(cand.getState(0));
        for (std::size_t i = 0; i + 1 < cand.getStateCount(); ++i)
        {
            const ob::State *a = cand.getState(static_cast<unsigned int>(i));
            const ob::State *b = cand.getState(static_cast<unsigned int>(i + 1));
            std::pair<ob::State *, double> lastValid(last.get(), 0.0);
            const bool ok = si->checkMotion(a, b, lastValid);
            const double tEnd = ok ? 1.0 : std::min(1.0, std::max(0.0, lastValid.second));
            const double len = si->distance(a, b) * tEnd;
            const std::size_t n = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(len / step)));
            // The probe nearest the goal whose motion from a is valid (the first on ties): the
            // probes closer than the best so far are checked nearest first, so usually one
            // motion check per segment instead of one per probe (the report runs after the
            // deadline).
            std::vector<std::pair<double, std::size_t>> closer;
            for (std::size_t j = 1; j <= n; ++j)
            {
                space->interpolate(a, b, tEnd * static_cast<double>(j) / static_cast<double>(n), probe.get());
                const double d = goal.distanceGoal(probe.get());
                if (d < distance)
                    closer.emplace_back(d, j);
            }
            std::sort(closer.begin(), closer.end());
            for (const auto &[d, j] : closer)
            {
                const double t = tEnd * static_cast<double>(j) / static_cast<double>(n);
                space->interpolate(a, b, t, probe.get());
                if (si->checkMotion(a, probe.get()))
                {
                    distance = d;
                    cutSegment = i;
                    cutT = t;
                    si->copyState(cut.get(), probe.get());
                    break;
                }
            }
            if (!ok)
                break;
        }
        og::PathGeometric path(si);
        for (std::size_t i = 0; i <= cutSegment; ++i)
            path.append(cand.getState(static_cast<unsigned int>(i)));
        if (cutT > 0.0)
            path.append(cut.get());
        return path;
    }
}  // namespace ompl_mcoa
