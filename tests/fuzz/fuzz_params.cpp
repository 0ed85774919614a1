// libFuzzer target: parameter parsing. Lines "name=value" go to the optimizer core's ParamSet
// (optim::Params) of every optimizer and to the OMPL planner's ParamSet (ValidatedParam). A
// refusal is std::invalid_argument (core) or false (planner); a value that is accepted must
// read back as a value that is accepted again and gives the same text.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Console.h>

#include "ompl_mcoa/optim/Registry.h"
#include "ompl_mcoa/planners/MetaheuristicPlanner.h"

namespace
{
    ompl_mcoa::MetaheuristicPlanner &planner()
    {
        static auto si = []
        {
            ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
            auto space = std::make_shared<ompl::base::RealVectorStateSpace>(2);
            space->setBounds(0.0, 1.0);
            return std::make_shared<ompl::base::SpaceInformation>(space);
        }();
        static ompl_mcoa::MetaheuristicPlanner p(si, "MCOA");
        return p;
    }
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    if (size == 0)
        return 0;
    const auto algorithms = ompl_mcoa::optim::listAlgorithms();
    auto alg = ompl_mcoa::optim::createAlgorithm(algorithms[data[0] % algorithms.size()].name);
    std::istringstream in(std::string(reinterpret_cast<const char *>(data + 1), size - 1));
    for (std::string line; std::getline(in, line);)
    {
        const auto eq = line.find('=');
        const std::string name = line.substr(0, eq), value = eq == std::string::npos ? "" : line.substr(eq + 1);
        try
        {
            alg->params().set(name, value);
            const std::string back = alg->params().get(name);
            alg->params().set(name, back);
            if (alg->params().get(name) != back)
                __builtin_trap();
        }
        catch (const std::invalid_argument &)
        {
        }
        if (planner().params().setParam(name, value))
        {
            std::string back, again;
            planner().params().getParam(name, back);
            if (!planner().params().setParam(name, back))
                __builtin_trap();
            planner().params().getParam(name, again);
            if (again != back)
                __builtin_trap();
        }
    }
    return 0;
}
