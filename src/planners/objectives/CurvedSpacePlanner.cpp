// OMPL planners in a curvature-bounded space, for problems posed on positions (CurvedSpacePlanner.h).
#include "ompl_mcoa/planners/objectives/CurvedSpacePlanner.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#if __has_include(<ompl/base/spaces/DubinsMotionValidator.h>)
#include <ompl/base/spaces/DubinsMotionValidator.h>  // OMPL 2: a template over the Dubins space
#define OMPL_MCOA_DUBINS_VALIDATOR_TEMPLATE 1
#endif
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Exception.h>

#include "ompl_mcoa/planners/OmplCompat.h"
#include "ompl_mcoa/planners/OmplPlanners.h"
#include "ompl_mcoa/planners/objectives/PathObjective.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
#ifdef OMPL_MCOA_DUBINS_VALIDATOR_TEMPLATE
    using DubinsValidator = ob::DubinsMotionValidator<ob::DubinsStateSpace>;
#else
    using DubinsValidator = ob::DubinsMotionValidator;
#endif
}  // namespace

namespace ompl_mcoa::objectives
{
    namespace
    {
        constexpr double kPi = 3.14159265358979323846;

        const char *spaceName(CurvedSpacePlanner::Space s)
        {
            return s == CurvedSpacePlanner::Space::Dubins ? "Dubins" : "Owen";
        }

        /// The position and the yaw of a Dubins or Owen state (both: RealVector, then SO2).
        double *innerPosition(ob::State *s)
        {
            return s->as<ob::CompoundState>()->as<ob::RealVectorStateSpace::StateType>(0)->values;
        }
        double &innerYaw(ob::State *s)
        {
            return s->as<ob::CompoundState>()->as<ob::SO2StateSpace::StateType>(1)->value;
        }

        std::string lower(std::string s)
        {
            std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
            return s;
        }
    }  // namespace

    CurvedSpacePlanner::CurvedSpacePlanner(const ob::SpaceInformationPtr &si, Space space, const std::string &inner)
      : ob::Planner(si, std::string(spaceName(space)) + inner), space_(space), innerName_(inner)
    {
        if (space == Space::Dubins && !compat::kHasSafeDubinsStateSpace)
            throw std::invalid_argument("DubinsRRTstar needs OMPL 1.7 or newer (this is " + compat::omplVersion() +
                                        "): before 1.7, DubinsStateSpace stops the process on a failed assertion "
                                        "for paths many turning radii long");
        if (space == Space::Owen && !compat::kHasOwenStateSpace)
            throw std::invalid_argument("OwenStateSpace needs OMPL 1.6 or newer (this is " + compat::omplVersion() +
                                        ")");
        specs_.approximateSolutions = true;
        specs_.optimizingPaths = true;
        specs_.multithreaded = false;
        declareParam<double>("turning_radius", this, &CurvedSpacePlanner::setTurningRadius,
                             &CurvedSpacePlanner::getTurningRadius, "0:0.1:1000000");
        declareParam<double>("max_pitch", this, &CurvedSpacePlanner::setMaxPitch, &CurvedSpacePlanner::getMaxPitch,
                             "0:1:89");
        declareParam<unsigned int>("headings", this, &CurvedSpacePlanner::setHeadings, &CurvedSpacePlanner::getHeadings,
                                   "1:1:64");
        declareParam<double>("radius_margin", this, &CurvedSpacePlanner::setRadiusMargin,
                             &CurvedSpacePlanner::getRadiusMargin, "1:0.01:2");
        declareParam<double>("check_step", this, &CurvedSpacePlanner::setCheckStep, &CurvedSpacePlanner::getCheckStep,
                             "0:0.01:1000000");
    }

    void CurvedSpacePlanner::freeEnds()
    {
        for (auto *s : innerStarts_)
            innerSi_->freeState(s);
        for (auto *s : innerGoals_)
            innerSi_->freeState(s);
        innerStarts_.clear();
        innerGoals_.clear();
    }

    CurvedSpacePlanner::~CurvedSpacePlanner()
    {
        if (innerSi_)
            freeEnds();
        if (template_)
            si_->freeState(template_);
    }

    void CurvedSpacePlanner::setTurningRadius(double r)
    {
        if (!(r >= 0) || !std::isfinite(r))
            throw std::invalid_argument(getName() + ": turning_radius must be >= 0 (0: from the objective)");
        radius_ = r;
    }
    void CurvedSpacePlanner::setMaxPitch(double degrees)
    {
        if (!(degrees >= 0 && degrees < 90))
            throw std::invalid_argument(getName() + ": max_pitch must be in [0, 90) degrees (0: from the objective)");
        pitch_ = degrees;
    }
    void CurvedSpacePlanner::setHeadings(unsigned int n)
    {
        if (n == 0 || n > 64)
            throw std::invalid_argument(getName() + ": headings must be in [1, 64]");
        headings_ = n;
    }
    void CurvedSpacePlanner::setRadiusMargin(double m)
    {
        if (!(m >= 1 && m <= 2))
            throw std::invalid_argument(getName() + ": radius_margin must be in [1, 2]");
        margin_ = m;
    }
    void CurvedSpacePlanner::setCheckStep(double s)
    {
        if (!(s >= 0) || !std::isfinite(s))
            throw std::invalid_argument(getName() + ": check_step must be >= 0 (0: automatic)");
        checkStep_ = s;
    }

    void CurvedSpacePlanner::resolveLimits()
    {
        usedRadius_ = radius_;
        usedPitch_ = pitch_;
        const auto *obj =
            pdef_ ? dynamic_cast<const PathObjective *>(pdef_->getOptimizationObjective().get()) : nullptr;
        if (obj)
            for (const PathTerm &t : obj->terms())
            {
                if (usedRadius_ == 0 && t.kind == TermKind::Curvature)
                    usedRadius_ = t.limit * margin_;
                if (usedPitch_ == 0 && t.kind == TermKind::Climb)
                    usedPitch_ = t.limit / margin_;
            }
        if (obj && usedRadius_ == 0)
            for (const PathTerm &t : obj->terms())
                if (t.kind == TermKind::Turn && t.window > 0 && t.limit > 0)
                    usedRadius_ = t.window / t.limitValue() * margin_;
        if (usedPitch_ == 0)
            usedPitch_ = 30.0;  // OMPL's own default for OwenStateSpace
        if (usedRadius_ == 0)
            refusal_ = getName() +
                       ": no turning radius: set turning_radius, or give the problem a PathObjective with a curvature "
                       "term or a turn term with a leg";
    }

    void CurvedSpacePlanner::buildInner()
    {
        const auto &bounds = reader_->positionSpace()->as<ob::RealVectorStateSpace>()->getBounds();
        ob::StateSpacePtr space;
        if (space_ == Space::Dubins)
        {
            auto dubins = std::make_shared<ob::DubinsStateSpace>(usedRadius_);
            dubins->setBounds(bounds);
            space = dubins;
        }
        else
        {
            space = compat::makeOwenStateSpace(usedRadius_, usedPitch_ * kPi / 180.0);
            if (!space)
                throw std::invalid_argument(getName() + ": OwenStateSpace needs OMPL 1.6 or newer");
            space->as<ob::CompoundStateSpace>()->getSubspace(0)->as<ob::RealVectorStateSpace>()->setBounds(bounds);
        }
        innerSi_ = std::make_shared<ob::SpaceInformation>(space);
        const ob::SpaceInformationPtr outer = si_;
        const PositionReader *reader = reader_.get();
        const ob::State *tmpl = template_;
        const std::size_t dim = reader_->dimension();
        innerSi_->setStateValidityChecker(
            [outer, reader, tmpl, dim](const ob::State *s)
            {
                ob::State *o = outer->cloneState(tmpl);
                const double *p = innerPosition(const_cast<ob::State *>(s));
                std::copy(p, p + dim, reader->position(o));
                const bool ok = outer->isValid(o);
                outer->freeState(o);
                return ok;
            });
        if (space_ == Space::Dubins)
            innerSi_->setMotionValidator(std::make_shared<DubinsValidator>(innerSi_));
        const double step = checkStep_ > 0 ?
                                checkStep_ :
                                std::min(usedRadius_ / 10.0, si_->getStateSpace()->getLongestValidSegmentLength());
        innerSi_->setStateValidityCheckingResolution(std::min(1.0, step / space->getMaximumExtent()));
        innerSi_->setup();
        inner_ = makeOmplPlanner(innerName_, innerSi_);
        if (!inner_)
            throw std::invalid_argument(getName() + ": unknown inner planner " + innerName_);
    }

    void CurvedSpacePlanner::setup()
    {
        ob::Planner::setup();
        refusal_.clear();
        inner_.reset();
        innerPdef_.reset();
        if (innerSi_)
            freeEnds();
        try
        {
            reader_ = std::make_unique<PositionReader>(si_->getStateSpace());
        }
        catch (const std::invalid_argument &e)
        {
            refusal_ = getName() + ": " + e.what();
            return;
        }
        const std::size_t want = space_ == Space::Dubins ? 2 : 3;
        if (reader_->dimension() != want)
        {
            refusal_ = getName() + ": plans for " + std::to_string(want) + "-D positions; this problem's have " +
                       std::to_string(reader_->dimension());
            return;
        }
        if (!pdef_ || pdef_->getStartStateCount() == 0)
        {
            refusal_ = getName() + ": the problem has no start state";
            return;
        }
        resolveLimits();
        if (!refusal_.empty())
            return;
        if (template_)
            si_->freeState(template_);
        template_ = si_->cloneState(pdef_->getStartState(0));
        buildInner();
    }

    void CurvedSpacePlanner::clear()
    {
        ob::Planner::clear();
        innerPdef_.reset();
        if (inner_)
            inner_->clear();
    }

    bool CurvedSpacePlanner::startInner(const ob::PlannerTerminationCondition &ptc)
    {
        const ob::State *start = pis_.nextStart();
        const auto *goal = pdef_->getGoal()->as<ob::GoalSampleableRegion>();
        if (!start || !goal)
            return false;
        ob::State *g = si_->allocState();
        const ob::State *goalState = nullptr;
        while (!goalState && !ptc())
        {
            if (goal->maxSampleCount() > 0)
            {
                goal->sampleGoal(g);
                goalState = g;
            }
            else if (!goal->couldSample())
                break;
        }
        if (!goalState)
        {
            si_->freeState(g);
            return false;
        }
        const std::size_t dim = reader_->dimension();
        innerPdef_ = std::make_shared<ob::ProblemDefinition>(innerSi_);
        auto goals = std::make_shared<ob::GoalStates>(innerSi_);
        freeEnds();
        for (unsigned int h = 0; h < headings_; ++h)
        {
            const double yaw = -kPi + 2.0 * kPi * h / headings_;
            ob::State *s = innerSi_->allocState();
            std::copy(reader_->position(start), reader_->position(start) + dim, innerPosition(s));
            innerYaw(s) = yaw;
            innerPdef_->addStartState(s);
            innerStarts_.push_back(s);
            ob::State *e = innerSi_->allocState();
            std::copy(reader_->position(g), reader_->position(g) + dim, innerPosition(e));
            innerYaw(e) = yaw;
            goals->addState(e);
            innerGoals_.push_back(e);
        }
        si_->freeState(g);
        innerPdef_->setGoal(goals);
        innerPdef_->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(innerSi_));
        forwardImprovements();
        inner_->setProblemDefinition(innerPdef_);
        inner_->setup();
        return true;
    }

    og::PathGeometric CurvedSpacePlanner::completed(const std::vector<const ob::State *> &states) const
    {
        // OMPL's planners pass their path goal first (RRT* without its start and goal, BIT* and
        // AIT* with them): in start-to-goal order, and closed with the start and goal headings
        // nearest to its ends (an unchecked edge makes the path invalid; it is then skipped).
        const std::size_t d = reader_->dimension();
        auto gap = [&](const ob::State *a, const ob::State *b)
        {
            const double *p = innerPosition(const_cast<ob::State *>(a)), *q = innerPosition(const_cast<ob::State *>(b));
            double s = 0;
            for (std::size_t k = 0; k < d; ++k)
                s += (p[k] - q[k]) * (p[k] - q[k]);
            return s;
        };
        std::vector<const ob::State *> seq(states.begin(), states.end());
        if (!seq.empty() && gap(seq.front(), innerGoals_.front()) < gap(seq.front(), innerStarts_.front()))
            std::reverse(seq.begin(), seq.end());
        auto nearest = [&](const std::vector<ob::State *> &ends, const ob::State *to, bool from)
        {
            const ob::State *best = ends.front();
            for (const auto *e : ends)
                if ((from ? innerSi_->distance(e, to) : innerSi_->distance(to, e)) <
                    (from ? innerSi_->distance(best, to) : innerSi_->distance(to, best)))
                    best = e;
            return best;
        };
        og::PathGeometric path(innerSi_);
        if (seq.empty() || gap(seq.front(), innerStarts_.front()) > 1e-18)
            path.append(nearest(innerStarts_, seq.empty() ? innerGoals_.front() : seq.front(), true));
        for (const auto *s : seq)
            path.append(s);
        if (gap(path.getStates().back(), innerGoals_.front()) > 1e-18)
            path.append(nearest(innerGoals_, path.getStates().back(), false));
        return path;
    }

    og::PathGeometric CurvedSpacePlanner::convert(const og::PathGeometric &inner) const
    {
        og::PathGeometric dense(inner);
        const double step = usedRadius_ / 50.0;
        dense.interpolate(static_cast<unsigned int>(std::min(1e6, std::ceil(dense.length() / step))) + 1);
        og::PathGeometric out(si_);
        ob::State *o = si_->cloneState(template_);
        const std::size_t dim = reader_->dimension();
        for (std::size_t i = 0; i < dense.getStateCount(); ++i)
        {
            const double *p = innerPosition(dense.getState(static_cast<unsigned int>(i)));
            std::copy(p, p + dim, reader_->position(o));
            out.append(o);
        }
        si_->freeState(o);
        return out;
    }

    ob::PlannerStatus CurvedSpacePlanner::solve(const ob::PlannerTerminationCondition &ptc)
    {
        checkValidity();
        if (!refusal_.empty() || !inner_)
        {
            OMPL_ERROR("%s", refusal_.empty() ? (getName() + ": not set up").c_str() : refusal_.c_str());
            return ob::PlannerStatus::ABORT;
        }
        if (!innerPdef_ && !startInner(ptc))
            return ob::PlannerStatus::INVALID_START;
        inner_->solve(ptc);
        if (!innerPdef_->hasSolution())
            return ob::PlannerStatus::TIMEOUT;
        const auto innerPath = std::dynamic_pointer_cast<og::PathGeometric>(innerPdef_->getSolutionPath());
        auto path = std::make_shared<og::PathGeometric>(convert(*innerPath));
        const bool approximate = report(path, innerPdef_->hasApproximateSolution() || !path->check());
        return ob::PlannerStatus(true, approximate);
    }

    bool CurvedSpacePlanner::report(const std::shared_ptr<og::PathGeometric> &path, bool approximate)
    {
        double distance = 0.0;
        pdef_->getGoal()->isSatisfied(path->getState(path->getStateCount() - 1), &distance);
        // A path that breaks one of the objective's hard limits (the radius is met by the space,
        // a clearance band or a climb limit may not be) is no solution either.
        const auto &objective = pdef_->getOptimizationObjective();
        const double broken = objective ? PathObjective::limitViolation(*objective, *path) : 0.0;
        approximate = approximate || broken > 0;
        pdef_->addSolutionPath(path, approximate, !approximate ? 0.0 : distance > 0 ? distance : broken, getName());
        return approximate;
    }

    void CurvedSpacePlanner::forwardImprovements()
    {
        // Every better inner path becomes a solution of the problem at once, so that a caller's
        // termination condition on the problem's solution and its intermediate-solution callback
        // (a benchmark's time to the first solution) see it when the inner planner finds it.
        innerPdef_->setIntermediateSolutionCallback(
            [this](const ob::Planner *, const std::vector<const ob::State *> &states, const ob::Cost)
            {
                const og::PathGeometric inner = completed(states);
                auto path = std::make_shared<og::PathGeometric>(convert(inner));
                if (!path->check())
                    return;
                report(path, false);
                if (const auto &cb = pdef_->getIntermediateSolutionCallback())
                {
                    std::vector<const ob::State *> out(path->getStates().begin(), path->getStates().end());
                    cb(this, out, path->cost(pdef_->getOptimizationObjective()));
                }
            });
    }

    std::vector<std::pair<std::string, std::string>> listCurvedSpacePlanners()
    {
        std::vector<std::pair<std::string, std::string>> out;
        if (compat::kHasSafeDubinsStateSpace)
            out.push_back({"DubinsRRTstar", "OMPL RRT* in OMPL's DubinsStateSpace (turning radius from the objective), "
                                            "its path handed back on the problem's 2-D positions"});
        if (compat::kHasOwenStateSpace)
        {
            out.push_back({"OwenRRTstar", "OMPL RRT* in OMPL's OwenStateSpace (Dubins airplane: turning radius and "
                                          "climb limit from the objective), on the problem's 3-D positions"});
            out.push_back({"OwenBITstar", "OMPL BIT* in OMPL's OwenStateSpace, on the problem's 3-D positions"});
        }
        return out;
    }

    std::string canonicalCurvedSpacePlannerName(const std::string &name)
    {
        for (const auto &entry : listCurvedSpacePlanners())
            if (lower(entry.first) == lower(name))
                return entry.first;
        return {};
    }

    ob::PlannerPtr makeCurvedSpacePlanner(const std::string &name, const ob::SpaceInformationPtr &si)
    {
        const std::string known = canonicalCurvedSpacePlannerName(name);
        if (!known.empty())
        {
            const bool dubins = known.rfind("Dubins", 0) == 0;
            const std::string inner = known.substr(dubins ? 6 : 4);
            return std::make_shared<CurvedSpacePlanner>(
                si, dubins ? CurvedSpacePlanner::Space::Dubins : CurvedSpacePlanner::Space::Owen, inner);
        }
        return nullptr;
    }
}  // namespace ompl_mcoa::objectives
