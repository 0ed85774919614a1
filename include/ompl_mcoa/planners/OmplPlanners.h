#pragma once
/// \file OmplPlanners.h
/// \brief The OMPL planners the project creates by name: the ones the benchmarks compare
/// against and the ones the metaheuristic planners use for their warm start. It knows nothing
/// of the metaheuristic planners (PlannerFactory.h puts both together), so the planner layer
/// has no include cycle: PlannerFactory -> MCOAPlanner -> MetaheuristicPlanner -> OmplPlanners.
///
/// OMPL 1.5.2 pitfall handled here: BIT* and ABIT* register the progress properties "current
/// free states" and "current graph vertices", which read containers that solve() is
/// modifying; ompl::tools::Benchmark reads progress properties from another thread and can
/// crash (upstream issue 779, fixed in OMPL 1.6.0). The table returns subclasses without
/// those two properties.
///
/// OMPL pitfall (1.5.2 to 2.0.2) handled here: the default projection of a RealVectorStateSpace
/// of 1 or 2 dimensions, RealVectorIdentityProjectionEvaluator, maps the state with its size in
/// bytes as the count of values and aborts on an Eigen assertion at its first projection: KPIECE1
/// and BKPIECE1 crashed on every 2-D grid. The projection planners of the table (and of the
/// programs that use WithSafeProjection) get the same projection written as an orthogonal one
/// over every axis instead, in that case only.

#include <string>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>

namespace ompl_mcoa
{
    struct OmplPlannerInfo
    {
        std::string name;         ///< canonical name, e.g. "RRTstar"
        std::string description;  ///< one line
    };

    /// RRTstar, PRMstar, SerialPRMstar, InformedRRTstar, BITstar, ABITstar, AITstar, LBTRRT, RRTConnect, PRM,
    /// SerialPRM, KPIECE1, BKPIECE1, RRT (in this order).
    const std::vector<OmplPlannerInfo> &listOmplPlanners();

    /// Creates one of listOmplPlanners() by name, case-insensitively; nullptr for any other name.
    /// `range` > 0 sets the planner's parameter "range" (the longest motion it adds at once) when
    /// it has one; 0 leaves the planner's default.
    ompl::base::PlannerPtr makeOmplPlanner(const std::string &name, const ompl::base::SpaceInformationPtr &si,
                                           double range = 0.0);

    /// The canonical spelling of an OMPL planner name of the list, or "" when it is not one.
    std::string canonicalOmplPlannerName(const std::string &name);

    /// The names of listOmplPlanners(), comma-separated (for error messages).
    std::string omplPlannerNames();

    /// The value of a parameter \p param of planner \p planner that names an OMPL planner of
    /// the list or one of \p keywords (case-insensitive): the keyword in lower case or the
    /// planner's canonical name; otherwise std::invalid_argument naming the parameter and the
    /// valid values.
    std::string omplPlannerChoice(const std::string &planner, const char *param, const std::string &name,
                                  const std::vector<std::string> &keywords);
    /// The names of listOmplPlanners() after \p keywords (a parameter's range suggestion).
    std::vector<std::string> omplPlannerChoices(const std::vector<std::string> &keywords = {});

    /// The projection a projection planner should use instead of the space's default, or null
    /// when the default is fine: for a RealVectorStateSpace whose default projection is OMPL's
    /// identity projection (1 or 2 dimensions), an orthogonal projection on every axis with the
    /// same cells. Sets the space information up if it is not yet (the default projections are
    /// registered then).
    ompl::base::ProjectionEvaluatorPtr safeDefaultProjection(const ompl::base::SpaceInformationPtr &si);

    /// A projection planner P (KPIECE1, BKPIECE1, LBKPIECE1, SBL, ...) whose setup() takes
    /// safeDefaultProjection() when no projection was set on it.
    template <class P>
    class WithSafeProjection : public P
    {
    public:
        using P::P;
        void setup() override
        {
            if (!this->getProjectionEvaluator())
                if (auto proj = safeDefaultProjection(this->getSpaceInformation()))
                    this->setProjectionEvaluator(proj);
            P::setup();
        }
    };

    /// BIT* without the two progress properties that are not thread-safe in OMPL 1.5.2.
    class BenchmarkSafeBITstar : public ompl::geometric::BITstar
    {
    public:
        explicit BenchmarkSafeBITstar(const ompl::base::SpaceInformationPtr &si);
    };

    /// ABIT* without the same two progress properties.
    class BenchmarkSafeABITstar : public ompl::geometric::ABITstar
    {
    public:
        explicit BenchmarkSafeABITstar(const ompl::base::SpaceInformationPtr &si);
    };
}  // namespace ompl_mcoa
