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
                                     const ob::State *start, const ob::State *goal, std::size_t waypoints, Frame frame)
      : WaypointProblem(si, std::move(objective),
                        std::make_shared<const StateEncoder>(si ? si->getStateSpace() : ob::StateSpacePtr()), start,
                        goal, waypoints, frame)
    {
    }

    WaypointProblem::WaypointProblem(ob::SpaceInformationPtr si, ob::OptimizationObjectivePtr objective,
                                     std::shared_ptr<const StateEncoder> encoder, const ob::State *start,
                                     const ob::State *goal, std::size_t waypoints, Frame frame)
      : si_(std::move(si))
      , opt_(std::move(objective))
      , encoder_(std::move(encoder))
      , waypoints_(waypoints)
      , frame_(frame)
    {
        if (!si_ || !opt_ || !encoder_ || !start || !goal)
            throw std::invalid_argument("WaypointProblem: space information, objective, encoder, start and goal "
                                        "are all required");
        if (waypoints_ == 0)
            throw std::invalid_argument("WaypointProblem: at least one waypoint is needed");
        pathObjective_ = dynamic_cast<const PathCostObjective *>(opt_.get());
        ascending_ = probeAscending(*opt_);
        for (std::size_t i = 0; i < waypoints_; ++i)
        {
            lower_.insert(lower_.end(), encoder_->lowerBounds().begin(), encoder_->lowerBounds().end());
            upper_.insert(upper_.end(), encoder_->upperBounds().begin(), encoder_->upperBounds().end());
        }
        start_ = si_->cloneState(start);
        goal_ = si_->cloneState(goal);
        origin_.assign(lower_.size(), 0.0);
        if (frame_ == Frame::Line)
        {
            origin_ = encodeAbsolute(og::PathGeometric(si_, start_, goal_));
            for (std::size_t j = 0; j < origin_.size(); ++j)
            {
                lower_[j] -= origin_[j];
                upper_[j] -= origin_[j];
            }
        }
    }

    std::vector<double> WaypointProblem::toAbsolute(const double *x) const
    {
        std::vector<double> a(x, x + lower_.size());
        for (std::size_t j = 0; j < a.size(); ++j)
            a[j] += origin_[j];
        return a;
    }

    WaypointProblem::~WaypointProblem()
    {
        si_->freeState(start_);
        si_->freeState(goal_);
    }

    void WaypointProblem::fill(const double *x, std::vector<ob::State *> &wps) const
    {
        const std::size_t d = encoder_->dimension();
        const std::vector<double> a = toAbsolute(x);
        for (std::size_t i = 0; i < waypoints_; ++i)
            encoder_->decode(a.data() + i * d, wps[i]);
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
        const std::size_t segments = states.size() < 2 ? 0 : states.size() - 1;
        if (segmentValid)
            segmentValid->assign(segments, true);
        const double step = std::max(si_->getStateSpace()->getLongestValidSegmentLength(), 1e-12);
        double total = 0.0, invalid = 0.0;
        std::size_t rejected = 0;
        ob::State *probe = nullptr;
        for (std::size_t i = 0; i < segments; ++i)
        {
            const double len = si_->distance(states[i], states[i + 1]);
            total += len;
            if (si_->checkMotion(states[i], states[i + 1]))
                continue;
            ++rejected;
            if (segmentValid)
                (*segmentValid)[i] = false;
            if (!probe)
                probe = si_->allocState();
            const std::size_t n = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(len / step)));
            std::size_t bad = 0;
            for (std::size_t j = 0; j < n; ++j)
            {
                si_->getStateSpace()->interpolate(states[i], states[i + 1], (j + 0.5) / static_cast<double>(n), probe);
                if (!si_->isValid(probe))
                    ++bad;
            }
            // A rejected segment counts at least one sample's share, even when the samples miss
            // what the (possibly exact) motion validator found.
            invalid += len * static_cast<double>(std::max<std::size_t>(bad, 1)) / static_cast<double>(n);
        }
        if (probe)
            si_->freeState(probe);
        if (rejected == 0)
            return 0.0;
        if (!(total > 0.0))
            return static_cast<double>(rejected) / static_cast<double>(segments);
        return std::min(1.0, invalid / total);
    }

    WaypointProblem::Evaluation WaypointProblem::evaluateStates(const std::vector<const ob::State *> &states) const
    {
        Evaluation e;
        e.invalidFraction = invalidFraction(states);
        e.valid = e.invalidFraction == 0.0;
        const double L = feasibleLimit();
        if (!e.valid)
        {
            e.cost = opt_->infiniteCost();
            e.fitness = 2.0 * L + L * e.invalidFraction;
            return e;
        }
        e.cost = pathCost(states);
        const double s = scalarise(e.cost);
        e.fitness = std::isnan(s) ? L : std::min(std::max(s, -L), L);
        return e;
    }

    WaypointProblem::Evaluation WaypointProblem::evaluate(const double *x) const
    {
        StateBlock block(*si_, waypoints_);
        fill(x, block.states);
        std::vector<const ob::State *> states;
        states.reserve(waypoints_ + 2);
        states.push_back(start_);
        states.insert(states.end(), block.states.begin(), block.states.end());
        states.push_back(goal_);
        return evaluateStates(states);
    }

    double WaypointProblem::fitness(const double *x) const
    {
        calls_.fetch_add(1, std::memory_order_relaxed);
        return evaluate(x).fitness;
    }

    og::PathGeometric WaypointProblem::decode(const double *x) const
    {
        og::PathGeometric path(si_);
        path.append(start_);
        ob::State *s = si_->allocState();
        const std::size_t d = encoder_->dimension();
        const std::vector<double> a = toAbsolute(x);
        for (std::size_t i = 0; i < waypoints_; ++i)
        {
            encoder_->decode(a.data() + i * d, s);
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
            x[j] = std::min(std::max(x[j] - origin_[j], lower_[j]), upper_[j]);
        return x;
    }

    std::vector<double> WaypointProblem::encodeAbsolute(const og::PathGeometric &input) const
    {
        const std::size_t d = encoder_->dimension();
        std::vector<double> x(waypoints_ * d);
        og::PathGeometric path(input);
        if (path.getStateCount() == 0)
            path.append(start_);
        if (path.getStateCount() == 1)
            path.append(goal_);
        const auto space = si_->getStateSpace();
        std::vector<ob::State *> interior;
        if (path.getStateCount() <= waypoints_ + 2)
        {
            // Split the longest segment until the count is right: same geometry, same validity.
            std::vector<ob::State *> states;
            for (auto *s : path.getStates())
                states.push_back(si_->cloneState(s));
            // Segment lengths are cached (the first longest is split, as a fresh scan would).
            std::vector<double> lengths;
            for (std::size_t i = 0; i + 1 < states.size(); ++i)
                lengths.push_back(si_->distance(states[i], states[i + 1]));
            while (states.size() < waypoints_ + 2)
            {
                std::size_t best = 0;
                double longest = -1.0;
                for (std::size_t i = 0; i < lengths.size(); ++i)
                    if (lengths[i] > longest)
                    {
                        longest = lengths[i];
                        best = i;
                    }
                ob::State *mid = si_->allocState();
                space->interpolate(states[best], states[best + 1], 0.5, mid);
                states.insert(states.begin() + static_cast<std::ptrdiff_t>(best) + 1, mid);
                lengths[best] = si_->distance(states[best], mid);
                lengths.insert(lengths.begin() + static_cast<std::ptrdiff_t>(best) + 1,
                               si_->distance(mid, states[best + 2]));
            }
            for (std::size_t i = 0; i < waypoints_; ++i)
                encoder_->encode(states[i + 1], x.data() + i * d);
            for (auto *s : states)
                si_->freeState(s);
            return x;
        }
        // More states than slots: place waypoints at equal arc-length fractions.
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
            space->interpolate(st[seg], st[seg + 1], t, tmp);
            encoder_->encode(tmp, x.data() + i * d);
        }
        si_->freeState(tmp);
        return x;
    }
}  // namespace ompl_mcoa
