// WaypointProblem's evaluation through the segment cache (SegmentCache.h): a pool of
// workspaces, each a cache and an evaluation's scratch, one per evaluation in progress.
#include "ompl_mcoa/planners/WaypointProblem.h"

#include <algorithm>
#include <thread>

namespace ob = ompl::base;

namespace ompl_mcoa
{
    /// What one evaluating thread keeps from one evaluation to the next: its segment cache and
    /// the evaluation's scratch (keys, facts, waypoint states), so that an evaluation allocates
    /// nothing.
    struct WaypointProblem::Workspace
    {
        explicit Workspace(const WaypointProblem &p)
          : si(*p.si_)
          , cache(p.encoder_->dimension(), std::max<std::size_t>(4096, 16 * (p.waypoints_ + 1)))
          , keys((p.waypoints_ + 1) * cache.keyWords())
          , hashes(p.waypoints_ + 1)
          , facts(p.waypoints_ + 1)
          , states(p.waypoints_ + 2, nullptr)
          , owned(p.waypoints_, nullptr)
          , decoded(p.waypoints_, 0)
        {
            // The cache: room for the segments of 16 candidates of this length, and at least 4096
            // segments (a population of 50 of 8 waypoints: its last 9 generations'; 320 KB for
            // 2-D states, 384 KB for 3-D ones). Nearly every hit is a segment of the last two
            // generations (a child keeps its parent's pinned waypoints): a 1024-segment cache
            // answers 71-79 % of the look-ups of bench_waypoint's BM_Fitness, a 65536 one 0.1 %
            // more.
            states.front() = p.start_;
            states.back() = p.goal_;
        }
        ~Workspace()
        {
            for (auto *s : owned)
                if (s)
                    si.freeState(s);
            if (probe)
                si.freeState(probe);
        }
        Workspace(const Workspace &) = delete;
        Workspace &operator=(const Workspace &) = delete;

        std::thread::id thread;  ///< the thread that took it last
        bool busy{false};        ///< taken (guarded by the problem's workspacesMutex_)
        const ob::SpaceInformation &si;
        SegmentCache cache;
        std::vector<std::uint64_t> keys;         ///< segment i's key at i * keyWords()
        std::vector<std::uint64_t> hashes;       ///< segment i's key's hash
        std::vector<SegmentCache::Facts> facts;  ///< segment i's facts
        std::vector<const ob::State *> states;   ///< start, waypoints (when decoded), goal
        std::vector<ob::State *> owned;          ///< the waypoint states, allocated at first use
        std::vector<char> decoded;               ///< waypoint j decoded for this evaluation
        ob::State *probe{nullptr};               ///< for the samples of rejected segments
    };

    void WaypointProblem::WorkspaceDeleter::operator()(Workspace *w) const
    {
        delete w;
    }

    /// A candidate's states through a workspace, each waypoint decoded at its first use (a
    /// candidate whose segments are all known needs none).
    class WaypointProblem::LazyPath
    {
    public:
        LazyPath(const WaypointProblem &p, Workspace &ws, const double *x) : p_(p), ws_(ws), x_(x)
        {
            std::fill(ws.decoded.begin(), ws.decoded.end(), 0);
        }
        /// State j: 0 the start, 1..k the waypoints, k + 1 the goal.
        const ob::State *state(std::size_t j)
        {
            if (j == 0 || j == ws_.states.size() - 1 || ws_.decoded[j - 1])
                return ws_.states[j];
            ob::State *&s = ws_.owned[j - 1];
            if (!s)
                s = p_.si_->allocState();
            p_.encoder_->decode(x_ + (j - 1) * p_.encoder_->dimension(), s);
            ws_.decoded[j - 1] = 1;
            return ws_.states[j] = s;
        }
        const std::vector<const ob::State *> &all()
        {
            for (std::size_t j = 1; j + 1 < ws_.states.size(); ++j)
                state(j);
            return ws_.states;
        }

    private:
        const WaypointProblem &p_;
        Workspace &ws_;
        const double *x_;
    };

    /// A workspace taken from the problem's pool for one evaluation and returned after it.
    class WaypointProblem::Borrowed
    {
    public:
        explicit Borrowed(const WaypointProblem &p) : p_(p), ws_(p.takeWorkspace())
        {
        }
        ~Borrowed()
        {
            std::lock_guard<std::mutex> guard(p_.workspacesMutex_);
            ws_.busy = false;
        }
        Borrowed(const Borrowed &) = delete;
        Borrowed &operator=(const Borrowed &) = delete;
        Workspace &operator*() const
        {
            return ws_;
        }

    private:
        const WaypointProblem &p_;
        Workspace &ws_;
    };

    WaypointProblem::Workspace &WaypointProblem::takeWorkspace() const
    {
        // The free workspace this thread used last (its cache holds what this thread's share of
        // the population checked), else any free one, else a new one: as many as evaluations
        // run at once.
        const std::thread::id id = std::this_thread::get_id();
        std::lock_guard<std::mutex> guard(workspacesMutex_);
        Workspace *chosen = nullptr;
        for (auto &w : workspaces_)
            if (!w->busy && (!chosen || w->thread == id))
                chosen = w.get();
        if (!chosen)
        {
            workspaces_.emplace_back(new Workspace(*this));
            chosen = workspaces_.back().get();
        }
        chosen->busy = true;
        chosen->thread = id;
        return *chosen;
    }

    SegmentCache::Stats WaypointProblem::segmentCacheStats() const
    {
        SegmentCache::Stats total;
        std::lock_guard<std::mutex> guard(workspacesMutex_);
        for (const auto &w : workspaces_)
        {
            const auto s = w->cache.stats();
            total.hits += s.hits;
            total.misses += s.misses;
        }
        return total;
    }

    WaypointProblem::Evaluation WaypointProblem::evaluateCached(const double *x,
                                                                const std::function<bool()> &interrupt) const
    {
        // invalidFraction() and pathCost() with every segment looked up first: the same sums in
        // the same order, so the same bits. An infeasible path needs every segment's verdict
        // and length (its fitness is its invalid-length fraction), so none is skipped.
        const Borrowed borrowed(*this);
        Workspace &ws = *borrowed;
        SegmentCache &cache = ws.cache;
        const std::size_t segments = waypoints_ + 1, d = encoder_->dimension(), w = cache.keyWords();
        LazyPath path(*this, ws, x);
        double total = 0.0, invalid = 0.0;
        std::size_t rejected = 0;
        for (std::size_t i = 0; i < segments; ++i)
        {
            std::uint64_t *key = ws.keys.data() + i * w;
            cache.makeKey(i == 0 ? nullptr : x + (i - 1) * d, i == waypoints_ ? nullptr : x + i * d, key);
            const std::uint64_t h = ws.hashes[i] = cache.hash(key);
            SegmentCache::Facts &f = ws.facts[i];
            if (const SegmentCache::Facts *known = cache.find(key, h))
                f = *known;
            else
            {
                poll(interrupt);
                f = measureSegment(path.state(i), path.state(i + 1), ws.probe, interrupt);
                cache.store(key, h, f);
            }
            total += f.length;
            if (!f.valid)
            {
                ++rejected;
                invalid += f.invalidLength;
            }
        }
        const double m = fractionOf(total, invalid, rejected, segments);
        if (m != 0.0)
            return score(m, opt_->infiniteCost());
        if (pathObjective_)  // a whole-path cost: nothing of it is per segment
            return score(m, pathObjective_->pathCost(path.all()));
        return score(m, additiveCost(ws, path));
    }

    ob::Cost WaypointProblem::additiveCost(Workspace &ws, LazyPath &path) const
    {
        // pathCost()'s sum for an additive objective, each motion cost looked up first.
        ob::Cost c = opt_->initialCost(start_);
        for (std::size_t i = 0; i < ws.facts.size(); ++i)
        {
            SegmentCache::Facts &f = ws.facts[i];
            if (!f.hasCost)
            {
                f.cost = opt_->motionCost(path.state(i), path.state(i + 1)).value();
                f.hasCost = true;
                ws.cache.storeCost(ws.keys.data() + i * ws.cache.keyWords(), ws.hashes[i], f.cost);
            }
            c = opt_->combineCosts(c, ob::Cost(f.cost));
        }
        return opt_->combineCosts(c, opt_->terminalCost(goal_));
    }

}  // namespace ompl_mcoa
