#include "ompl_mcoa/planners/PathPolish.h"

#include <vector>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ompl_mcoa
{
    namespace
    {
        /// The indices greedyShortcut keeps.
        template <class StatePtr>
        std::vector<std::size_t> shortcutIndices(const ob::SpaceInformation &si, const std::vector<StatePtr> &s,
                                                 const ob::PlannerTerminationCondition *ptc = nullptr)
        {
            std::vector<std::size_t> keep;
            if (s.empty())
                return keep;
            keep.push_back(0);
            std::size_t i = 0;
            bool stopped = false;
            while (i + 1 < s.size())
            {
                std::size_t j = s.size() - 1;
                // Stopped: i -> i + 1 is the path's own segment, kept without a check.
                while (j > i + 1 && !(stopped = stopped || (ptc && (*ptc)())) && !si.checkMotion(s[i], s[j]))
                    --j;
                if (stopped)
                    j = i + 1;
                keep.push_back(j);
                i = j;
            }
            return keep;
        }

        /// greedyShortcut on owned states: the dropped ones go to `drop`.
        std::vector<ob::State *> shortcut(const ob::SpaceInformation &si, const std::vector<ob::State *> &in,
                                          std::vector<ob::State *> &drop)
        {
            std::vector<ob::State *> out;
            std::size_t next = 0;
            for (std::size_t k : shortcutIndices(si, in))
            {
                for (; next < k; ++next)
                    drop.push_back(in[next]);
                out.push_back(in[k]);
                next = k + 1;
            }
            return out;
        }

        double length(const ob::SpaceInformation &si, const std::vector<ob::State *> &s)
        {
            double L = 0.0;
            for (std::size_t i = 1; i < s.size(); ++i)
                L += si.distance(s[i - 1], s[i]);
            return L;
        }
    }  // namespace

    namespace
    {
        og::PathGeometric shortcutPath(const og::PathGeometric &path, const ob::PlannerTerminationCondition *ptc)
        {
            og::PathGeometric out(path.getSpaceInformation());
            std::vector<const ob::State *> states;
            for (std::size_t i = 0; i < path.getStateCount(); ++i)
                states.push_back(path.getState(static_cast<unsigned int>(i)));
            for (std::size_t k : shortcutIndices(*path.getSpaceInformation(), states, ptc))
                out.append(states[k]);
            return out;
        }
    }  // namespace

    og::PathGeometric greedyShortcut(const og::PathGeometric &path)
    {
        return shortcutPath(path, nullptr);
    }

    og::PathGeometric greedyShortcut(const og::PathGeometric &path, const ob::PlannerTerminationCondition &ptc)
    {
        return shortcutPath(path, &ptc);
    }

    namespace
    {
        /// The deepest cut of the corner a -> v -> b that keeps the cut's chord and both remaining
        /// pieces valid (bisection); false when none does. Into \p pa and \p pb.
        bool cutCorner(const ob::SpaceInformation &si, const ob::State *a, const ob::State *v, const ob::State *b,
                       ob::State *pa, ob::State *pb)
        {
            ob::State *ta = si.allocState(), *tb = si.allocState();
            double lo = 0.0, hi = 1.0;
            for (int it = 0; it < 30; ++it)
            {
                const double mid = 0.5 * (lo + hi);
                si.getStateSpace()->interpolate(v, a, mid, ta);
                si.getStateSpace()->interpolate(v, b, mid, tb);
                // The cut's own chord and, since interpolated states may be rounded and leave a
                // segment that grazes an obstacle, the two remaining pieces too.
                if (si.checkMotion(ta, tb) && si.checkMotion(a, ta) && si.checkMotion(tb, b))
                {
                    lo = mid;
                    si.copyState(pa, ta);
                    si.copyState(pb, tb);
                }
                else
                    hi = mid;
            }
            si.freeState(ta);
            si.freeState(tb);
            return lo > 0.0;
        }

        /// One round of cuts: every interior corner dropped or cut as deep as it goes.
        std::vector<ob::State *> cutCorners(const ob::SpaceInformation &si, const std::vector<ob::State *> &states,
                                            std::vector<ob::State *> &drop)
        {
            std::vector<ob::State *> next{states.front()};
            for (std::size_t k = 1; k + 1 < states.size(); ++k)
            {
                ob::State *a = next.back(), *v = states[k], *b = states[k + 1];
                if (si.checkMotion(a, b))
                {
                    drop.push_back(v);
                    continue;  // the corner is not needed at all
                }
                ob::State *pa = si.allocState(), *pb = si.allocState();
                if (cutCorner(si, a, v, b, pa, pb))
                {
                    drop.push_back(v);
                    next.push_back(pa);
                    next.push_back(pb);
                }
                else
                {
                    si.freeState(pa);
                    si.freeState(pb);
                    next.push_back(v);
                }
            }
            next.push_back(states.back());
            return next;
        }
    }  // namespace

    bool tautenPath(const ob::SpaceInformationPtr &si, og::PathGeometric &path, unsigned int rounds, double tolerance)
    {
        if (path.getStateCount() < 2 || !path.check())
            return false;
        const double before = path.length();
        // Work on our own copies of the states; `path` owns its states and frees them.
        std::vector<ob::State *> states;
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
            states.push_back(si->cloneState(path.getState(i)));
        std::vector<ob::State *> drop;
        states = shortcut(*si, states, drop);
        double current = length(*si, states);
        for (unsigned int round = 0; round < rounds && states.size() > 2; ++round)
        {
            states = shortcut(*si, cutCorners(*si, states, drop), drop);
            const double now = length(*si, states);
            const bool small = current - now <= tolerance * current;
            current = now;
            if (small)
                break;
        }
        bool improved = false;
        if (current < before)
        {
            og::PathGeometric out(si);
            for (ob::State *s : states)
                out.append(s);
            if (out.check())
            {
                path = out;
                improved = true;
            }
        }
        for (ob::State *s : states)
            si->freeState(s);
        for (ob::State *s : drop)
            si->freeState(s);
        return improved;
    }
}  // namespace ompl_mcoa

namespace ompl_mcoa
{
    bool slideVertices(og::PathGeometric &path, unsigned int sweeps, const ob::PlannerTerminationCondition &ptc)
    {
        const auto &si = path.getSpaceInformation();
        const auto &space = si->getStateSpace();
        auto &s = path.getStates();
        if (s.size() < 3)
            return false;
        ob::State *mid = si->allocState();
        ob::State *cand = si->allocState();
        bool movedAny = false;
        for (unsigned sweep = 0; sweep < sweeps && !ptc(); ++sweep)
        {
            bool moved = false;
            for (std::size_t i = 1; i + 1 < s.size() && !ptc(); ++i)
            {
                space->interpolate(s[i - 1], s[i + 1], 0.5, mid);
                if (si->distance(s[i], mid) <= 1e-12)
                    continue;
                double lo = 0.0, hi = 1.0, t = 1.0;
                for (int it = 0; it < 7; ++it)
                {
                    space->interpolate(s[i], mid, t, cand);
                    if (si->isValid(cand) && si->checkMotion(s[i - 1], cand) && si->checkMotion(cand, s[i + 1]))
                        lo = t;
                    else
                        hi = t;
                    if (lo == 1.0)
                        break;
                    t = 0.5 * (lo + hi);
                }
                if (lo > 0.0)
                {
                    space->interpolate(s[i], mid, lo, cand);
                    si->copyState(s[i], cand);
                    moved = true;
                }
            }
            movedAny = movedAny || moved;
            if (!moved)
                break;
        }
        si->freeState(mid);
        si->freeState(cand);
        return movedAny;
    }

    void subdivide(og::PathGeometric &path)
    {
        if (path.getStateCount() < 2)
            return;
        path.interpolate(static_cast<unsigned int>(2 * path.getStateCount() - 1));
    }
}  // namespace ompl_mcoa
