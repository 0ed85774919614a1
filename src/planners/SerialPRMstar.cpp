#include "ompl_mcoa/planners/SerialPRMstar.h"

#include <algorithm>
#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <set>
#include <unordered_map>

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/util/Console.h>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ompl_mcoa
{
    SerialPRM::SerialPRM(const ob::SpaceInformationPtr &si, bool star) : og::PRM(si, star)
    {
        setName(star ? "SerialPRMstar" : "SerialPRM");
        if (star)
            params().remove("max_nearest_neighbors");  // PRM*'s rule sets k
        declareParam<bool>("first_solution", this, &SerialPRM::setFirstSolution, &SerialPRM::getFirstSolution, "0,1");
    }

    ob::PlannerStatus SerialPRM::solve(const ob::PlannerTerminationCondition &ptc)
    {
        checkValidity();
        auto *goal = dynamic_cast<ob::GoalSampleableRegion *>(pdef_->getGoal().get());
        if (!goal)
        {
            OMPL_ERROR("%s: Unknown type of goal (a GoalSampleableRegion is needed)", getName().c_str());
            return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
        }
        for (const ob::State *s = pis_.nextStart(); s; s = pis_.nextStart())
            startM_.push_back(addMilestone(si_->cloneState(s)));
        if (startM_.empty())
        {
            OMPL_ERROR("%s: There are no valid initial states!", getName().c_str());
            return ob::PlannerStatus::INVALID_START;
        }
        if (!goal->couldSample())
        {
            OMPL_ERROR("%s: Insufficient states in sampleable goal region", getName().c_str());
            return ob::PlannerStatus::INVALID_GOAL;
        }
        if (goalM_.empty() || goal->maxSampleCount() > goalM_.size())
        {
            const ob::State *g = goalM_.empty() ? pis_.nextGoal(ptc) : pis_.nextGoal();
            if (g)
                goalM_.push_back(addMilestone(si_->cloneState(g)));
            if (goalM_.empty())
            {
                OMPL_ERROR("%s: Unable to find any valid goal states", getName().c_str());
                return ob::PlannerStatus::INVALID_GOAL;
            }
        }

        bestCost_ = opt_->infiniteCost();
        ob::PathPtr best;
        // The best path of the roadmap as it is now; true when it satisfies the objective.
        const auto search = [this, &best]
        {
            ob::PathPtr path;
            const bool satisfied = maybeConstructSolution(startM_, goalM_, path);
            if (path && (!best || opt_->isCostBetterThan(path->cost(opt_), best->cost(opt_))))
                best = path;
            return satisfied;
        };
        const std::size_t before = boost::num_vertices(g_);
        bool satisfied = search();
        while (!satisfied && !(firstSolution_ && best) && !ptc())
        {
            const std::size_t target = boost::num_vertices(g_) + std::max(kSearchEvery, boost::num_vertices(g_) / 4);
            growRoadmap(ob::plannerOrTerminationCondition(
                ptc, ob::PlannerTerminationCondition([this, target] { return boost::num_vertices(g_) >= target; })));
            satisfied = search();
        }
        OMPL_DEBUG("%s: %zu milestones added, %zu in the roadmap", getName().c_str(), boost::num_vertices(g_) - before,
                   boost::num_vertices(g_));

        if (best)
        {
            ob::PlannerSolution solution(best);
            solution.setPlannerName(getName());
            solution.setOptimized(opt_, best->cost(opt_), satisfied);
            pdef_->addSolutionPath(solution);
            return ob::PlannerStatus::EXACT_SOLUTION;
        }
        ob::PathPtr approximate;
        const ob::Cost gap = constructApproximateSolution(startM_, goalM_, approximate);
        if (!approximate || !opt_->isFinite(gap))
            return ob::PlannerStatus::TIMEOUT;
        pdef_->addSolutionPath(approximate, true, gap.value(), getName());
        return ob::PlannerStatus::APPROXIMATE_SOLUTION;
    }

    std::vector<og::PathGeometric> SerialPRM::routes(std::size_t count, double penalty) const
    {
        std::vector<og::PathGeometric> out;
        if (startM_.empty() || goalM_.empty())
            return out;
        const std::size_t n = boost::num_vertices(g_);
        const auto key = [n](Vertex a, Vertex b)
        { return static_cast<std::uint64_t>(std::min(a, b)) * n + static_cast<std::uint64_t>(std::max(a, b)); };
        std::unordered_map<std::uint64_t, double> factor;
        std::set<std::vector<Vertex>> seen;
        for (std::size_t attempt = 0; attempt < 2 * count && out.size() < count; ++attempt)
        {
            // Dijkstra from every start to the nearest goal, over the penalised values.
            std::vector<double> dist(n, std::numeric_limits<double>::infinity());
            std::vector<Vertex> parent(n, std::numeric_limits<Vertex>::max());
            using Item = std::pair<double, Vertex>;
            std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
            for (Vertex s : startM_)
                open.emplace(dist[s] = 0.0, s);
            const std::set<Vertex> goals(goalM_.begin(), goalM_.end());
            Vertex reached = std::numeric_limits<Vertex>::max();
            while (!open.empty())
            {
                const auto [d, v] = open.top();
                open.pop();
                if (d > dist[v])
                    continue;
                if (goals.count(v))
                {
                    reached = v;
                    break;
                }
                for (const auto &e : boost::make_iterator_range(boost::out_edges(v, g_)))
                {
                    const Vertex u = boost::target(e, g_);
                    const auto f = factor.find(key(v, u));
                    const double w = weightProperty_[e].value() * (f == factor.end() ? 1.0 : f->second);
                    if (d + w < dist[u])
                    {
                        parent[u] = v;
                        open.emplace(dist[u] = d + w, u);
                    }
                }
            }
            if (reached == std::numeric_limits<Vertex>::max())
                break;
            std::vector<Vertex> chain;
            for (Vertex v = reached; v != std::numeric_limits<Vertex>::max(); v = parent[v])
                chain.push_back(v);
            std::reverse(chain.begin(), chain.end());
            if (seen.insert(chain).second)
            {
                og::PathGeometric path(si_);
                for (Vertex v : chain)
                    path.append(stateProperty_[v]);
                out.push_back(std::move(path));
            }
            for (std::size_t i = 1; i + 1 < chain.size(); ++i)
                for (const auto &e : boost::make_iterator_range(boost::out_edges(chain[i], g_)))
                {
                    auto &f = factor.emplace(key(chain[i], boost::target(e, g_)), 1.0).first->second;
                    f *= 1.0 + penalty;
                }
        }
        return out;
    }

    og::PathGeometric SerialPRM::anyAngleRoute() const
    {
        // Lazy Theta* over the roadmap (Nash, Koenig, Tovey, AAAI 2010): a vertex's parent may be
        // any earlier vertex of the search, so a path bends only where it must; the line of sight
        // to the parent is checked when the vertex is expanded, once. Costs are distances.
        og::PathGeometric path(si_);
        if (startM_.empty() || goalM_.empty())
            return path;
        const std::size_t n = boost::num_vertices(g_);
        const Vertex none = std::numeric_limits<Vertex>::max();
        std::vector<double> g(n, std::numeric_limits<double>::infinity());
        std::vector<Vertex> parent(n, none);
        std::vector<char> closed(n, 0);
        using Item = std::pair<double, Vertex>;
        std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
        for (Vertex s : startM_)
        {
            g[s] = 0.0;
            parent[s] = s;
            open.emplace(0.0, s);
        }
        const std::set<Vertex> goals(goalM_.begin(), goalM_.end());
        const auto d = [this](Vertex a, Vertex b) { return si_->distance(stateProperty_[a], stateProperty_[b]); };
        Vertex reached = none;
        while (!open.empty())
        {
            const auto [key, v] = open.top();
            open.pop();
            if (closed[v] || key > g[v])
                continue;
            if (parent[v] != v && !si_->checkMotion(stateProperty_[parent[v]], stateProperty_[v]))
            {
                // No line of sight: the best closed neighbour is the parent.
                g[v] = std::numeric_limits<double>::infinity();
                for (const auto &e : boost::make_iterator_range(boost::out_edges(v, g_)))
                {
                    const Vertex u = boost::target(e, g_);
                    if (closed[u] && g[u] + d(u, v) < g[v])
                    {
                        g[v] = g[u] + d(u, v);
                        parent[v] = u;
                    }
                }
            }
            closed[v] = 1;
            if (goals.count(v))
            {
                reached = v;
                break;
            }
            for (const auto &e : boost::make_iterator_range(boost::out_edges(v, g_)))
            {
                const Vertex u = boost::target(e, g_);
                const Vertex p = parent[v];
                const double c = g[p] + d(p, u);
                if (!closed[u] && c < g[u])
                {
                    g[u] = c;
                    parent[u] = p;
                    open.emplace(c, u);
                }
            }
        }
        if (reached == none)
            return path;
        std::vector<Vertex> chain;
        for (Vertex v = reached;; v = parent[v])
        {
            chain.push_back(v);
            if (parent[v] == v)
                break;
        }
        std::reverse(chain.begin(), chain.end());
        for (Vertex v : chain)
            path.append(stateProperty_[v]);
        return path;
    }
}  // namespace ompl_mcoa
