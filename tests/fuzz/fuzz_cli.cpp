// libFuzzer target: the programs' command-line parsing (programs/Cli.h, PlannerSpec.h), what
// mcoa_plan, mcoa_benchmark, paper_uav and mcoa_cec2014 do with an option's text. The first byte
// picks the parser, the rest is the text. A refusal is BadInput (std::invalid_argument), nothing
// else; an accepted value lies in the stated range, and a planner spec's parameters are applied
// to a fresh planner exactly as the programs apply them (again only BadInput may come out).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Console.h>

#include "ompl_mcoa/planners/PlannerFactory.h"
#include "ompl_mcoa/programs/Cli.h"
#include "ompl_mcoa/programs/PlannerSpec.h"

namespace pr = ompl_mcoa::programs;

namespace
{
    const ompl::base::SpaceInformationPtr &space()
    {
        static auto si = []
        {
            ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
            auto s = std::make_shared<ompl::base::RealVectorStateSpace>(2);
            s->setBounds(0.0, 1.0);
            auto info = std::make_shared<ompl::base::SpaceInformation>(s);
            info->setup();
            return info;
        }();
        return si;
    }

    void check(bool ok)
    {
        if (!ok)
            __builtin_trap();
    }

    void parse(std::uint8_t which, const std::string &text)
    {
        switch (which % 8)
        {
            case 0:
            {
                const auto v = pr::parseInteger("--n", text, 3, 1000);
                check(v >= 3 && v <= 1000);
                break;
            }
            case 1:
            {
                const double v = pr::parseReal("--time", text, 0.0, pr::kMaxSeconds, true);
                check(std::isfinite(v) && v > 0.0 && v <= pr::kMaxSeconds);
                break;
            }
            case 2:
            {
                const double v = pr::parseReal("--optimum-time", text, 0.0, pr::kMaxSeconds, false);
                check(std::isfinite(v) && v >= 0.0 && v <= pr::kMaxSeconds);
                break;
            }
            case 3:
            {
                const auto v = pr::parseSeed("--seed", text);
                check(v >= pr::kMinSeed && v <= pr::kMaxSeed);
                break;
            }
            case 4:
            {
                const auto [a, b] = pr::parseRunRange(text, 30);
                check(a < b && b <= 30);
                break;
            }
            case 5:
            case 6:
            {
                const auto spec = pr::parsePlannerSpec(text);
                if (spec.metaheuristic)
                {
                    auto planner = ompl_mcoa::makePlanner(spec.name, space());
                    pr::applyParams(*planner, spec);
                }
                break;
            }
            default:
                pr::parseOptimizerSpecs(text, "--algorithms");
        }
    }
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    if (size == 0)
        return 0;
    try
    {
        parse(data[0], std::string(reinterpret_cast<const char *>(data + 1), size - 1));
    }
    catch (const pr::BadInput &)
    {
    }
    catch (const std::invalid_argument &)
    {
        // the planner factory's and the core's refusals name the value as BadInput does
    }
    return 0;
}
