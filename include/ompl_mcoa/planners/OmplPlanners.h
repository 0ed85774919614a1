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

#include <string>
#include <vector>

#include <ompl/base/Planner.h>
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
    /// KPIECE1, BKPIECE1, RRT (in this order).
    const std::vector<OmplPlannerInfo> &listOmplPlanners();

    /// Creates one of listOmplPlanners() by name, case-insensitively; nullptr for any other name.
    ompl::base::PlannerPtr makeOmplPlanner(const std::string &name, const ompl::base::SpaceInformationPtr &si);

    /// The canonical spelling of an OMPL planner name of the list, or "" when it is not one.
    std::string canonicalOmplPlannerName(const std::string &name);

    /// The names of listOmplPlanners(), comma-separated (for error messages).
    std::string omplPlannerNames();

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
