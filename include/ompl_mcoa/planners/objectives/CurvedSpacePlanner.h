#pragma once
/// \file CurvedSpacePlanner.h
/// \brief The way an OMPL user plans under a turning radius today: an OMPL planner run in a
/// curvature-bounded state space (OMPL's DubinsStateSpace in 2-D; OwenStateSpace, the Dubins
/// airplane with a climb-angle limit, in 3-D from OMPL 1.6 on), for a problem posed in a space
/// with a position part (R^2, R^3, SE2, ...). The path found is sampled densely and handed back
/// in the problem's own space, so that it is scored on the problem's objective like any other
/// planner's (docs/objectives.md, "Peers").
///
/// Names (PlannerFactory): DubinsRRTstar (2-D positions), OwenRRTstar and OwenBITstar (3-D
/// positions, OMPL >= 1.6 only). The turning radius is the parameter `turning_radius`; 0 (the
/// default) takes it from the problem's objective when it is a PathObjective: the curvature
/// term's radius, else a turn term's leg / limit (a turn of `limit` over a leg is the heading
/// change of an arc of that radius), times `radius_margin` (default 1.02, so that the sampled
/// path meets the objective's own limit despite the sampling). The Owen planners' climb limit
/// `max_pitch` (degrees) likewise comes from a climb term (times 1 / radius_margin). The start
/// and the goal get `headings` evenly spaced headings each (the problem gives positions only).
///
/// Validity: a state of the curved space is valid when the problem's state with that position
/// is (the problem's validity checker); motions are checked at `check_step` (default: a tenth
/// of the turning radius, at most the problem's longest valid segment length), and the path
/// handed back is sampled every turning radius / 50 and checked again with the problem's own
/// motion validator (an invalid one is reported as approximate). Every better path the inner
/// planner finds is added to the problem's solutions at once (and passed to its intermediate-
/// solution callback), so that a termination condition on the problem's solution sees it.

#include <memory>
#include <string>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/geometric/PathGeometric.h>

#include "ompl_mcoa/planners/objectives/PathGeometry.h"

namespace ompl_mcoa::objectives
{
    class CurvedSpacePlanner : public ompl::base::Planner
    {
    public:
        enum class Space
        {
            Dubins,  ///< OMPL's DubinsStateSpace (forward only), 2-D positions
            Owen,    ///< OMPL's OwenStateSpace (turning radius, climb limit), 3-D positions, OMPL >= 1.6
        };

        /// \p inner: "RRTstar" or "BITstar". Throws std::invalid_argument for Owen before OMPL 1.6.
        CurvedSpacePlanner(const ompl::base::SpaceInformationPtr &si, Space space, const std::string &inner);
        ~CurvedSpacePlanner() override;

        void setup() override;
        void clear() override;
        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;

        double getTurningRadius() const
        {
            return radius_;
        }
        void setTurningRadius(double r);
        double getMaxPitch() const
        {
            return pitch_;
        }
        void setMaxPitch(double degrees);
        unsigned int getHeadings() const
        {
            return headings_;
        }
        void setHeadings(unsigned int n);
        double getRadiusMargin() const
        {
            return margin_;
        }
        void setRadiusMargin(double m);
        double getCheckStep() const
        {
            return checkStep_;
        }
        void setCheckStep(double s);

        /// The radius and pitch the last setup() used (after the objective and the margin).
        double usedTurningRadius() const
        {
            return usedRadius_;
        }
        double usedMaxPitch() const
        {
            return usedPitch_;
        }
        /// Why setup() refused (empty when it did not).
        const std::string &refusal() const
        {
            return refusal_;
        }

    private:
        void resolveLimits();
        void buildInner();
        bool startInner(const ompl::base::PlannerTerminationCondition &ptc);
        /// Adds \p path to the problem, approximate when \p approximate or when it breaks a hard
        /// limit of the objective; returns whether it was added as approximate.
        bool report(const std::shared_ptr<ompl::geometric::PathGeometric> &path, bool approximate);
        /// An inner planner's intermediate path, start to goal, with its start and goal.
        ompl::geometric::PathGeometric completed(const std::vector<const ompl::base::State *> &states) const;
        void freeEnds();
        void forwardImprovements();
        /// The inner path handed back in the problem's space.
        ompl::geometric::PathGeometric convert(const ompl::geometric::PathGeometric &inner) const;

        Space space_;
        std::string innerName_;
        double radius_{0}, pitch_{0}, margin_{1.02}, checkStep_{0};
        unsigned int headings_{8};
        double usedRadius_{0}, usedPitch_{0};
        std::string refusal_;
        std::unique_ptr<PositionReader> reader_;
        ompl::base::SpaceInformationPtr innerSi_;
        ompl::base::ProblemDefinitionPtr innerPdef_;
        ompl::base::PlannerPtr inner_;
        ompl::base::State *template_{nullptr};  ///< the problem's start: what a converted state keeps
        std::vector<ompl::base::State *> innerStarts_, innerGoals_;  ///< one per heading (owned)
    };

    /// The curved-space planners this OMPL provides: name and one-line description.
    std::vector<std::pair<std::string, std::string>> listCurvedSpacePlanners();

    /// The canonical spelling of one of them (case-insensitive), or "" for another name.
    std::string canonicalCurvedSpacePlannerName(const std::string &name);

    /// One of them by name (case-insensitive), or null for another name.
    ompl::base::PlannerPtr makeCurvedSpacePlanner(const std::string &name, const ompl::base::SpaceInformationPtr &si);
}  // namespace ompl_mcoa::objectives
