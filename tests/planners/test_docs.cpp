// docs/planner.md documents every parameter the planners declare: the metaheuristic planners'
// own and every optimizer's forwarded ones. A parameter added in code without a line in the docs
// fails here with its name.
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <ompl/util/Console.h>

#include "TestWorlds.h"
#include "ompl_mcoa/planners/MetaheuristicPlanner.h"
#include "ompl_mcoa/planners/PlannerFactory.h"

TEST(PlannerDocs, EveryDeclaredParameterAppearsInPlannerMd)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    std::ifstream in(std::string(OMPL_MCOA_DOCS_DIR) + "/planner.md");
    ASSERT_TRUE(in) << "cannot read docs/planner.md";
    std::stringstream text;
    text << in.rdbuf();
    const std::string docs = text.str();
    auto ss = testworlds::free({1, 1}, {9, 9});
    std::size_t checked = 0;
    for (const auto &info : ompl_mcoa::listPlanners())
    {
        if (!info.metaheuristic)
            continue;
        auto planner = ompl_mcoa::makePlanner(info.name, ss->getSpaceInformation());
        std::vector<std::string> names;
        planner->params().getParamNames(names);
        for (const auto &name : names)
        {
            ++checked;
            EXPECT_NE(docs.find("`" + name + "`"), std::string::npos)
                << info.name << " declares `" << name << "`, which docs/planner.md does not mention";
        }
    }
    EXPECT_GT(checked, 13u);
}
