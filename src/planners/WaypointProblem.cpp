#include "ompl_mcoa/planners/WaypointProblem.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ompl_mcoa
{
    namespace
    {
        /// Waypoint states allocated for one evaluation and freed on scope exit.
        struct StateBlock
        {
            StateBlock(const ob::SpaceInformation &si, std::size_t n) : si(si), states(n)
            {
                for (auto &s : states)
                    s = si.allocState();
            }
            ~StateBlock()
            {
                for (auto *s : states)
                    si.freeState(s);
            }
            StateBlock(const StateBlock &) = delete;
            StateBlock &operator=(const StateBlock &) = delete;
            const ob::SpaceInformation &si;
            std::vector<ob::State *> states;
        };

        /// A probe state for the samples of rejected segments, allocated at its first use and
        /// freed on scope exit (also when an interrupt throws).
        struct Probe
        {
            const ob::SpaceInformation &si;
            ob::State *state{nullptr};
            ~Probe()
            {
                if (state)
                    si.freeState(state);
            }
        };

        bool probeAscending(const ob::OptimizationObjective &opt)
        {
            // The objective's own order on two probe values decides the direction; identity vs
            // infinite cost settles objectives whose tolerance hides the probes.
            const bool lowBetter = opt.isCostBetterThan(ob::Cost(0.0), ob::Cost(1.0));
            const bool highBetter = opt.isCostBetterThan(ob::Cost(1.0), ob::Cost(0.0));
            if (lowBetter != highBetter)
                return lowBetter;
            return !(opt.identityCost().value() > opt.infiniteCost().value());
        }
    }  // namespace

    WaypointProblem::WaypointProblem(ob::SpaceInformationPtr si, ob::OptimizationObjectivePtr objective,
                                     const ob::State *start, const ob::State *goal, std::size_t waypoints)
      : WaypointProblem(si, std::move(objective),
                        std::make_shared<const StateEncoder>(si ? si->getStateSpace() : ob::StateSpacePtr()), start,
                        goal, waypoints)
    {
    }

    WaypointProblem::WaypointProblem(ob::SpaceInformationPtr si, ob::OptimizationObjectivePtr objective,
                                     std::shared_ptr<const StateEncoder> encoder, const ob::State *start,
                                     const ob::State *goal, std::size_t waypoints)
      : si_(std::move(si)), opt_(std::move(objective)), encoder_(std::move(encoder)), waypoints_(waypoints)
    {
        if (!si_ || !opt_ || !encoder_ || !start || !goal)
            throw std::invalid_argument("WaypointProblem: space information, objective, encoder, start and goal "
                                        "are all required");
        if (waypoints_ == 0)
            throw std::invalid_argument("WaypointProblem: at least one waypoint is needed");
        pathObjective_ = dynamic_cast<const PathCostObjective *>(opt_.get());
        sampler_ = std::dynamic_pointer_cast<const SegmentSampler>(si_->getStateValidityChecker());
        ascending_ = probeAscending(*opt_);
        for (std::size_t i = 0; i < waypoints_; ++i)
        {
            lower_.insert(lower_.end(), encoder_->lowerBounds().begin(), encoder_->lowerBounds().end());
            upper_.insert(upper_.end(), encoder_->upperBounds().begin(), encoder_->upperBounds().end());
        }
        start_ = si_->cloneState(start);
        goal_ = si_->cloneState(goal);
    }

    WaypointProblem::~WaypointProblem()
    {
        si_->freeState(start_);
        si_->freeState(goal_);
    }

    void WaypointProblem::poll(const std::function<bool()> &interrupt)
    {
        if (interrupt && interrupt())
            throw optim::EvaluationInterrupted{};
    }

    double WaypointProblem::fractionOf(double total, double invalid, std::size_t rejected, std::size_t segments)
    {
        if (rejected == 0)
            return 0.0;
        if (!(total > 0.0))
            return static_cast<double>(rejected) / static_cast<double>(segments);
        return std::min(1.0, invalid / total);
    }

    void WaypointProblem::fill(const double *x, std::vector<ob::State *> &wps) const
    {
        const std::size_t d = encoder_->dimension();
        for (std::size_t i = 0; i < waypoints_; ++i)
            encoder_->decode(x + i * d, wps[i]);
    }

    ob::Cost WaypointProblem::pathCost(const std::vector<const ob::State *> &states) const
    {
        if (pathObjective_)
            return pathObjective_->pathCost(states);
        if (states.empty())
            return opt_->identityCost();
        ob::Cost c = opt_->initialCost(states.front());
        for (std::size_t i = 0; i + 1 < states.size(); ++i)
            c = opt_->combineCosts(c, opt_->motionCost(states[i], states[i + 1]));
        return opt_->combineCosts(c, opt_->terminalCost(states.back()));
    }

    ob::Cost WaypointProblem::pathCost(const og::PathGeometric &path) const
    {
        std::vector<const ob::State *> s;
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
            s.push_back(path.getState(static_cast<unsigned int>(i)));
        return pathCost(s);
    }

    double WaypointProblem::invalidFraction(const std::vector<const ob::State *> &states,
                                            std::vector<bool> *segmentValid) const
    {
        return invalidFraction(states, segmentValid, {});
    }

    double WaypointProblem::invalidFraction(const std::vector<const ob::State *> &states,
                                            std::vector<bool> *segmentValid,
                                            const std::function<bool()> &interrupt) const
    {
        Probe owned{*si_};
        const std::size_t segments = states.size() < 2 ? 0 : states.size() - 1;
        if (segmentValid)
            segmentValid->assign(segments, true);
        double total = 0.0, invalid = 0.0;
        std::size_t rejected = 0;
        for (std::size_t i = 0; i < segments; ++i)
        {
            poll(interrupt);
            const SegmentCache::Facts f = measureSegment(states[i], states[i + 1], owned.state, interrupt);
            total += f.length;
            if (f.valid)
                continue;
            ++rejected;
            invalid += f.invalidLength;
            if (segmentValid)
                (*segmentValid)[i] = false;
        }
        return fractionOf(total, invalid, rejected, segments);
    }

    SegmentCache::Facts WaypointProblem::measureSegment(const ob::State *a, const ob::State *b, ob::State *&probe,
                                                        const std::function<bool()> &interrupt) const
    {
        SegmentCache::Facts f;
        f.length = si_->distance(a, b);
        f.valid = si_->checkMotion(a, b);
        if (f.valid)
            return f;
        if (!probe)
            probe = si_->allocState();
        const double step = std::max(si_->getStateSpace()->getLongestValidSegmentLength(), 1e-12);
        const std::size_t n = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(f.length / step)));
        std::size_t bad = 0;
        if (sampler_ && samplerOn_)
            bad = sampler_->invalidSamples(*si_->getStateSpace(), a, b, n, probe, [&interrupt] { poll(interrupt); });
        else
            for (std::size_t j = 0; j < n; ++j)
            {
                if ((j + 1) % kSamplesPerPoll == 0)
                    poll(interrupt);
                si_->getStateSpace()->interpolate(a, b, (j + 0.5) / static_cast<double>(n), probe);
                if (!si_->isValid(probe))
                    ++bad;
            }
        // A rejected segment counts at least one sample's share, even when the samples miss
        // what the (possibly exact) motion validator found.
        f.invalidLength = f.length * static_cast<double>(std::max<std::size_t>(bad, 1)) / static_cast<double>(n);
        return f;
    }

    WaypointProblem::Evaluation WaypointProblem::evaluateStates(const std::vector<const ob::State *> &states,
                                                                const std::function<bool()> &interrupt) const
    {
        const double m = invalidFraction(states, nullptr, interrupt);
        return score(m, m == 0.0 ? pathCost(states) : opt_->infiniteCost());
    }

    WaypointProblem::Evaluation WaypointProblem::score(double invalidFraction, ob::Cost cost) const
    {
        Evaluation e;
        e.invalidFraction = invalidFraction;
        e.valid = e.invalidFraction == 0.0;
        e.cost = cost;
        const double L = feasibleLimit();
        if (!e.valid)
        {
            e.fitness = 2.0 * L + L * e.invalidFraction;
            return e;
        }
        const double s = scalarise(e.cost);
        e.fitness = std::isnan(s) ? L : std::min(std::max(s, -L), L);
        return e;
    }

    WaypointProblem::Evaluation WaypointProblem::evaluate(const double *x) const
    {
        return evaluate(x, {});
    }

    WaypointProblem::Evaluation WaypointProblem::evaluate(const double *x, const std::function<bool()> &interrupt) const
    {
        if (cacheOn_)
            return evaluateCached(x, interrupt);
        StateBlock block(*si_, waypoints_);
        fill(x, block.states);
        std::vector<const ob::State *> states;
        states.reserve(waypoints_ + 2);
        states.push_back(start_);
        states.insert(states.end(), block.states.begin(), block.states.end());
        states.push_back(goal_);
        return evaluateStates(states, interrupt);
    }

    double WaypointProblem::fitness(const double *x) const
    {
        const double f = evaluate(x, interrupt_).fitness;
        calls_.fetch_add(1, std::memory_order_relaxed);
        return f;
    }

    og::PathGeometric WaypointProblem::decode(const double *x) const
    {
        og::PathGeometric path(si_);
        path.append(start_);
        ob::State *s = si_->allocState();
        const std::size_t d = encoder_->dimension();
        for (std::size_t i = 0; i < waypoints_; ++i)
        {
            encoder_->decode(x + i * d, s);
            path.append(s);
        }
        si_->freeState(s);
        path.append(goal_);
        return path;
    }

    std::vector<double> WaypointProblem::straightLine() const
    {
        og::PathGeometric line(si_, start_, goal_);
        return encode(line);
    }

    std::vector<double> WaypointProblem::encode(const og::PathGeometric &path) const
    {
        std::vector<double> x = encodeAbsolute(path);
        for (std::size_t j = 0; j < x.size(); ++j)
            x[j] = std::min(std::max(x[j], lower_[j]), upper_[j]);
        return x;
    }

    std::vector<double> WaypointProblem::encodeAbsolute(const og::PathGeometric &input) const
    {
        og::PathGeometric path(input);
        if (path.getStateCount() == 0)
            path.append(start_);
        if (path.getStateCount() == 1)
            path.append(goal_);
        return path.getStateCount() <= waypoints_ + 2 ? encodeBySplitting(path) : encodeByArcLength(path);
    }

    std::vector<double> WaypointProblem::encodeBySplitting(og::PathGeometric &path) const
    {
        // Split the longest segment until the count is right: same geometry, same validity. The
        // first longest in path order is split, as a scan would choose it; a heap keeps this
        // O(k log k) for k waypoints (a scan per split costs O(k^2): milliseconds at 1000
        // waypoints, paid for every seed). A piece is ordered by (its original segment, where it
        // starts in it): dyadic fractions, exact in a double.
        struct Piece
        {
            ob::State *from;  // owned by `owned`
            ob::State *to;
            std::size_t segment;
            double at;  // start of the piece in [0, 1) of its original segment
            double span;
            double length;
        };
        auto before = [](const Piece &a, const Piece &b)
        { return a.segment != b.segment ? a.segment < b.segment : a.at < b.at; };
        auto lower = [&before](const Piece &a, const Piece &b)  // heap order: longest, then first
        { return a.length != b.length ? a.length < b.length : before(b, a); };
        const auto space = si_->getStateSpace();
        std::vector<ob::State *> owned;
        for (auto *s : path.getStates())
            owned.push_back(si_->cloneState(s));
        std::vector<Piece> heap;
        for (std::size_t i = 0; i + 1 < owned.size(); ++i)
            heap.push_back({owned[i], owned[i + 1], i, 0.0, 1.0, si_->distance(owned[i], owned[i + 1])});
        std::make_heap(heap.begin(), heap.end(), lower);
        const std::size_t pieces = waypoints_ + 1;
        while (heap.size() < pieces)
        {
            std::pop_heap(heap.begin(), heap.end(), lower);
            const Piece p = heap.back();
            heap.pop_back();
            ob::State *mid = si_->allocState();
            owned.push_back(mid);
            space->interpolate(p.from, p.to, 0.5, mid);
            const double half = 0.5 * p.span;
            heap.push_back({p.from, mid, p.segment, p.at, half, si_->distance(p.from, mid)});
            std::push_heap(heap.begin(), heap.end(), lower);
            heap.push_back({mid, p.to, p.segment, p.at + half, half, si_->distance(mid, p.to)});
            std::push_heap(heap.begin(), heap.end(), lower);
        }
        std::sort(heap.begin(), heap.end(), before);
        const std::size_t d = encoder_->dimension();
        std::vector<double> x(waypoints_ * d);
        for (std::size_t i = 0; i < waypoints_; ++i)
            encoder_->encode(heap[i + 1].from, x.data() + i * d);
        for (auto *s : owned)
            si_->freeState(s);
        return x;
    }

    std::vector<double> WaypointProblem::encodeByArcLength(og::PathGeometric &path) const
    {
        // More states than slots: place waypoints at equal arc-length fractions.
        const std::size_t d = encoder_->dimension();
        std::vector<double> x(waypoints_ * d);
        const auto &st = path.getStates();
        std::vector<double> cum(st.size(), 0.0);
        for (std::size_t i = 1; i < st.size(); ++i)
            cum[i] = cum[i - 1] + si_->distance(st[i - 1], st[i]);
        const double total = cum.back();
        ob::State *tmp = si_->allocState();
        std::size_t seg = 0;
        for (std::size_t i = 0; i < waypoints_; ++i)
        {
            const double target = total * static_cast<double>(i + 1) / static_cast<double>(waypoints_ + 1);
            while (seg + 2 < st.size() && cum[seg + 1] < target)
                ++seg;
            const double len = cum[seg + 1] - cum[seg];
            const double t = len > 0.0 ? std::min(1.0, std::max(0.0, (target - cum[seg]) / len)) : 0.0;
            si_->getStateSpace()->interpolate(st[seg], st[seg + 1], t, tmp);
            encoder_->encode(tmp, x.data() + i * d);
        }
        si_->freeState(tmp);
        return x;
    }
}  // namespace ompl_mcoa
