// Placeholder until the core tests land.
#include <gtest/gtest.h>
#include "ompl_mcoa/optim/Problem.h"
TEST(Core, Placeholder)
{
    ompl_mcoa::optim::FunctionProblem p({}, {}, [](const double *, std::size_t) { return 0.0; });
    EXPECT_THROW(p.validate(), std::invalid_argument);
}
