#include "ompl_mcoa/planners/PlannerFactory.h"

#include <stdexcept>

#include "ompl_mcoa/optim/Registry.h"
#include "ompl_mcoa/planners/MCOAPlanner.h"
#include "ompl_mcoa/planners/MetaheuristicPlanner.h"
#include "ompl_mcoa/planners/PortfolioPlanner.h"
#include "ompl_mcoa/planners/objectives/CurvedSpacePlanner.h"

namespace ob = ompl::base;

namespace ompl_mcoa
{
    std::vector<PlannerInfo> listPlanners()
    {
        std::vector<PlannerInfo> out;
        for (const auto &a : optim::listAlgorithms())
            out.push_back({a.name, "waypoint optimisation with " + a.description, true});
        for (const auto &a : optim::listAlgorithms())
            out.push_back({PortfolioPlanner::nameFor(a.name),
                           "portfolio: " + a.name +
                               " waypoint optimisation beside OMPL's InformedRRTstar and "
                               "SerialPRMstar (co-planners)",
                           true});
        for (const auto &e : listOmplPlanners())
            out.push_back({e.name, e.description, false});
        for (const auto &[name, description] : objectives::listCurvedSpacePlanners())
            out.push_back({name, description, false});
        return out;
    }

    std::string canonicalPlannerName(const std::string &name)
    {
        const std::string c = optim::canonicalAlgorithmName(name);
        if (!c.empty())
            return c;
        const std::string p = PortfolioPlanner::optimizerOf(name);
        if (!p.empty())
            return PortfolioPlanner::nameFor(p);
        const std::string o = canonicalOmplPlannerName(name);
        if (!o.empty())
            return o;
        return objectives::canonicalCurvedSpacePlannerName(name);
    }

    ob::PlannerPtr makePlanner(const std::string &name, const ob::SpaceInformationPtr &si)
    {
        const std::string c = optim::canonicalAlgorithmName(name);
        if (c == "MCOA")
            return std::make_shared<MCOAPlanner>(si);
        if (!c.empty())
            return std::make_shared<MetaheuristicPlanner>(si, c);
        const std::string portfolio = PortfolioPlanner::optimizerOf(name);
        if (!portfolio.empty())
            return std::make_shared<PortfolioPlanner>(si, portfolio);
        if (auto p = makeOmplPlanner(name, si))
            return p;
        if (auto p = objectives::makeCurvedSpacePlanner(name, si))
            return p;
        std::string valid;
        for (const auto &p : listPlanners())
            valid += (valid.empty() ? "" : ", ") + p.name;
        throw std::invalid_argument("unknown planner '" + name + "'; valid names: " + valid);
    }
}  // namespace ompl_mcoa
