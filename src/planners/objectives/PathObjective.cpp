// The whole-path objective (PathObjective.h).
#include "ompl_mcoa/planners/objectives/PathObjective.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ompl_mcoa::objectives
{
    namespace
    {
        ob::OptimizationObjectivePtr orLength(const ob::SpaceInformationPtr &si, ob::OptimizationObjectivePtr base)
        {
            if (base)
                return base;
            return std::make_shared<ob::PathLengthOptimizationObjective>(si);
        }

        double distance(const double *a, const double *b, std::size_t d)
        {
            double s = 0;
            for (std::size_t k = 0; k < d; ++k)
                s += (a[k] - b[k]) * (a[k] - b[k]);
            return std::sqrt(s);
        }

        std::vector<const ob::State *> statesOf(const og::PathGeometric &path)
        {
            std::vector<const ob::State *> s;
            s.reserve(path.getStateCount());
            for (std::size_t i = 0; i < path.getStateCount(); ++i)
                s.push_back(path.getState(static_cast<unsigned>(i)));
            return s;
        }
    }  // namespace

    PathObjective::PathObjective(const ob::SpaceInformationPtr &si, ob::OptimizationObjectivePtr base,
                                 std::vector<PathTerm> terms, ClearanceFunction clearance)
      : ob::OptimizationObjective(si)
      , base_(orLength(si, std::move(base)))
      , terms_(std::move(terms))
      , clearance_(std::move(clearance))
      , reader_(si->getStateSpace())
    {
        if (!base_->isCostBetterThan(ob::Cost(0.0), ob::Cost(1.0)))
            throw std::invalid_argument("path objective: the base objective '" + base_->getDescription() +
                                        "' prefers larger costs; the terms add costs to be minimised");
        baseWhole_ = dynamic_cast<const PathCostObjective *>(base_.get());
        for (std::size_t k = 0; k < terms_.size(); ++k)
        {
            const PathTerm &t = terms_[k];
            const std::string name = termName(t.kind);
            if (!(t.weight > 0) && !std::isnan(t.share))
                throw std::invalid_argument("path term '" + name + "': its share=" + std::to_string(t.share) +
                                            " is not resolved into a weight (calibrateTerms needs the world's "
                                            "reference path)");
            if (t.kind == TermKind::Climb && reader_.dimension() < 3)
                throw std::invalid_argument("path term 'climb' needs a 3-D position (z the third coordinate); this "
                                            "space's has " +
                                            std::to_string(reader_.dimension()));
            if (t.horizontal && reader_.dimension() < 3)
                throw std::invalid_argument("path term '" + name +
                                            "': horizontal needs a 3-D position; this space's "
                                            "has " +
                                            std::to_string(reader_.dimension()));
            if (t.kind == TermKind::Clearance)
            {
                clearanceTerm_ = static_cast<int>(k);
                clearanceStep_ = t.limit / 4.0;
            }
        }
        if (!clearance_)
        {
            const ob::SpaceInformation *raw = si.get();
            clearance_ = [raw](const ob::State *s, double) { return raw->getStateValidityChecker()->clearance(s); };
        }
        setCostThreshold(base_->getCostThreshold());
        description_ = "path objective: " + base_->getDescription() + " + " + describeTerms(terms_);
    }

    ob::Cost PathObjective::stateCost(const ob::State *s) const
    {
        return base_->stateCost(s);
    }

    ob::Cost PathObjective::motionCost(const ob::State *s1, const ob::State *s2) const
    {
        ob::Cost c = base_->motionCost(s1, s2);
        if (clearanceTerm_ >= 0 && terms_[clearanceTerm_].soft())
        {
            const PathTerm &t = terms_[clearanceTerm_];
            c = ob::Cost(c.value() + t.weight * clearanceDeficit(s1, s2, t.limit, nullptr));
        }
        return c;
    }

    ob::Cost PathObjective::motionCostHeuristic(const ob::State *s1, const ob::State *s2) const
    {
        return base_->motionCostHeuristic(s1, s2);
    }

    ob::Cost PathObjective::initialCost(const ob::State *s) const
    {
        return base_->initialCost(s);
    }

    ob::Cost PathObjective::terminalCost(const ob::State *s) const
    {
        return base_->terminalCost(s);
    }

    ob::InformedSamplerPtr PathObjective::allocInformedStateSampler(const ob::ProblemDefinitionPtr &probDefn,
                                                                    unsigned int maxNumberCalls) const
    {
        return base_->allocInformedStateSampler(probDefn, maxNumberCalls);
    }

    ob::Cost PathObjective::pathCost(const std::vector<const ob::State *> &states) const
    {
        return ob::Cost(evaluate(states).cost);
    }

    double PathObjective::baseCost(const std::vector<const ob::State *> &states) const
    {
        if (baseWhole_)
            return baseWhole_->pathCost(states).value();
        if (states.empty())
            return base_->identityCost().value();
        ob::Cost c = base_->initialCost(states.front());
        for (std::size_t i = 0; i + 1 < states.size(); ++i)
            c = base_->combineCosts(c, base_->motionCost(states[i], states[i + 1]));
        return base_->combineCosts(c, base_->terminalCost(states.back())).value();
    }

    double PathObjective::clearanceDeficit(const ob::State *a, const ob::State *b, double band, double *least) const
    {
        const std::size_t d = reader_.dimension();
        const double len = distance(reader_.position(a), reader_.position(b), d);
        const auto n = static_cast<std::size_t>(std::max(1.0, std::ceil(len / clearanceStep_)));
        ob::State *s = si_->allocState();
        double deficit = 0.0;
        for (std::size_t j = 0; j < n; ++j)
        {
            si_->getStateSpace()->interpolate(a, b, (static_cast<double>(j) + 0.5) / static_cast<double>(n), s);
            const double c = clearance_(s, band);
            if (least)
                *least = std::min(*least, c);
            deficit += std::max(0.0, band - c);
        }
        si_->freeState(s);
        return deficit * len / static_cast<double>(n);
    }

    void PathObjective::evaluateTerm(std::size_t k, const Polyline &line, const std::vector<const ob::State *> &states,
                                     PathEvaluation &e) const
    {
        const PathTerm &t = terms_[k];
        const double lim = t.limitValue(), slack = t.hard ? lim * (1.0 + t.tolerance) : lim;
        double value = 0.0, violation = 0.0;
        bool met = true;
        switch (t.kind)
        {
            case TermKind::Turn:
            case TermKind::Curvature:
            {
                const bool turn = t.kind == TermKind::Turn;
                const double w = t.effectiveWindow();
                for (const VertexMeasure &m : measureVertices(line, w, t.horizontal))
                {
                    const double x = turn ? m.turn : m.curvature;
                    // A turn counts for the share of a leg its vertex stands for; a curvature for its arc.
                    const double f = turn ? (w > 0 ? std::min(1.0, m.share / w) : 1.0) : m.share;
                    value += std::max(0.0, x - lim) * f;
                    violation += std::max(0.0, x - slack) * f;
                }
                if (turn && lim > 0)
                    violation /= lim;
                break;
            }
            case TermKind::Climb:
                value = climbExcess(line, lim);
                violation =
                    t.hard ? climbExcess(line, std::min(slack, 1.5707963)) / std::max(line.length(), 1e-300) : 0;
                break;
            case TermKind::Aol:
                value = angleOverLength(line);
                violation = t.hard ? std::max(0.0, value - slack) / lim : 0.0;
                break;
            case TermKind::Clearance:
            {
                const double hardBand = t.limit * (1.0 - t.tolerance);
                double hardDeficit = 0.0;
                for (std::size_t i = 0; i + 1 < states.size(); ++i)
                {
                    double least = t.limit;
                    value += clearanceDeficit(states[i], states[i + 1], t.limit, &least);
                    if (t.hard && least < hardBand)
                        hardDeficit += clearanceDeficit(states[i], states[i + 1], hardBand, nullptr);
                }
                violation = hardDeficit / (t.limit * std::max(line.length(), 1e-300));
                break;
            }
        }
        if (t.hard && violation > 0)
            met = false;
        e.values[k] = value;
        e.met[k] = met;
        if (t.hard)
            e.violation += violation;
    }

    double PathObjective::softCost(const PathEvaluation &e) const
    {
        double soft = 0.0;
        for (std::size_t k = 0; k < terms_.size(); ++k)
            if (terms_[k].soft())
                soft += terms_[k].weight * e.values[k];
        return soft;
    }

    PathEvaluation PathObjective::evaluate(const std::vector<const ob::State *> &states) const
    {
        PathEvaluation e;
        e.base = baseCost(states);
        e.values.assign(terms_.size(), 0.0);
        e.met.assign(terms_.size(), true);
        const Polyline line(reader_, states);
        for (std::size_t k = 0; k < terms_.size(); ++k)
            evaluateTerm(k, line, states, e);
        e.withinLimits = std::all_of(e.met.begin(), e.met.end(), [](bool m) { return m; });
        if (e.withinLimits)
            e.cost = std::min(e.base + softCost(e), kHardLimitCost * (1.0 - 1e-12));
        else
            e.cost = kHardLimitCost * (1.0 + e.violation / (1.0 + e.violation));
        return e;
    }

    PathEvaluation PathObjective::evaluate(const og::PathGeometric &path) const
    {
        return evaluate(statesOf(path));
    }

    std::vector<PathTerm> calibrateTerms(const ob::SpaceInformationPtr &si, const ob::OptimizationObjectivePtr &base,
                                         std::vector<PathTerm> terms, const std::vector<const ob::State *> &reference,
                                         const ClearanceFunction &clearance)
    {
        for (PathTerm &t : terms)
        {
            if (t.weight > 0 || std::isnan(t.share))
                continue;
            if (reference.size() < 2)
                throw std::invalid_argument(std::string("path term '") + termName(t.kind) +
                                            "': share needs the world's reference path (the grids' exact shortest "
                                            "path), and this world has none: give weight=W instead");
            PathTerm unit = t;
            unit.weight = 1.0;
            unit.share = PathTerm::nan;
            unit.hard = false;
            const PathObjective probe(si, base, {unit}, clearance);
            const PathEvaluation e = probe.evaluate(reference);
            const double value = e.values.front();
            t.weight = std::min(kMaxTermWeight, t.share * e.base / (value > 0 ? value : 1.0));
        }
        return terms;
    }

    bool PathObjective::hasHardLimit(const ob::OptimizationObjective &objective)
    {
        const auto *path = dynamic_cast<const PathObjective *>(&objective);
        return path && std::any_of(path->terms_.begin(), path->terms_.end(), [](const PathTerm &t) { return t.hard; });
    }

    double PathObjective::limitViolation(const ob::OptimizationObjective &objective, const og::PathGeometric &path)
    {
        if (!hasHardLimit(objective))
            return 0.0;
        const PathEvaluation e = static_cast<const PathObjective &>(objective).evaluate(path);
        return e.withinLimits ? 0.0 : e.violation;
    }

    bool PathObjective::isSatisfied(ob::Cost c) const
    {
        return withinLimits(c) && ob::OptimizationObjective::isSatisfied(c);
    }
}  // namespace ompl_mcoa::objectives
