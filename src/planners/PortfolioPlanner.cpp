#include "ompl_mcoa/planners/PortfolioPlanner.h"

#include "ompl_mcoa/optim/Registry.h"
#include "ompl_mcoa/optim/Strings.h"

namespace ompl_mcoa
{
    const char *const PortfolioPlanner::kSuffix = "+InformedRRTstar+SerialPRMstar";

    PortfolioPlanner::PortfolioPlanner(const ompl::base::SpaceInformationPtr &si, const std::string &optimizerName)
      : MetaheuristicPlanner(si, optimizerName), co_(installCoPlanners()), optimizer_(getName())
    {
        setName(nameFor(optimizer_));
    }

    std::string PortfolioPlanner::nameFor(const std::string &optimizer)
    {
        return optimizer + kSuffix;
    }

    std::string PortfolioPlanner::optimizerOf(const std::string &name)
    {
        const std::string suffix = optim::toLower(kSuffix);
        const std::string lower = optim::toLower(name);
        if (lower.size() <= suffix.size() || lower.compare(lower.size() - suffix.size(), suffix.size(), suffix) != 0)
            return "";
        return optim::canonicalAlgorithmName(name.substr(0, name.size() - suffix.size()));
    }
}  // namespace ompl_mcoa
