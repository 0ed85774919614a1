#pragma once
/// \file PlannerFactory.h
/// \brief Planners by name: every optimizer of the core as a MetaheuristicPlanner, and the
/// OMPL planners the benchmarks compare against.
///
/// OMPL 1.5.2 pitfall handled here: BIT* and ABIT* register the progress properties "current
/// free states" and "current graph vertices", which read containers that solve() is
/// modifying; ompl::tools::Benchmark reads progress properties from another thread and can
/// crash (upstream issue 779, fixed in OMPL 1.6.0). The factory returns subclasses without
/// those two properties.

#include <string>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>

namespace ompl_mcoa
{
    struct PlannerInfo
    {
        std::string name;         ///< canonical name, e.g. "MCOA" or "RRTstar"
        std::string description;  ///< one line
        bool metaheuristic;       ///< true for the optimizers of the core
    };

    /// Every planner makePlanner() knows: the core's optimizers (in the registry's order), then
    /// RRTstar, PRMstar, InformedRRTstar, BITstar, ABITstar, AITstar, LBTRRT, RRTConnect.
    std::vector<PlannerInfo> listPlanners();

    /// Creates a planner by name, case-insensitively. Throws std::invalid_argument listing the
    /// valid names when the name is unknown.
    ompl::base::PlannerPtr makePlanner(const std::string &name, const ompl::base::SpaceInformationPtr &si);

    /// Only the OMPL planners of the list; nullptr for any other name (metaheuristics included).
    ompl::base::PlannerPtr makeOmplPlanner(const std::string &name, const ompl::base::SpaceInformationPtr &si);

    /// The canonical spelling of a planner name, or "" when unknown.
    std::string canonicalPlannerName(const std::string &name);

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
