// mcoa_plan refuses bad option values with exit code 2, nothing on stdout and exactly the
// message of docs/bad-input.md; on SIGINT it stops, reports the best path so far and exits 130.
#include <gtest/gtest.h>

#include "common/RunCommand.h"
#include "apps/CommandCases.h"

#include <chrono>
#include <csignal>
#include <cstdio>
#include <fcntl.h>
#include <fstream>
#include <iterator>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include <nlohmann/json.hpp>

namespace
{
    ompl_mcoa::testing::CommandRun run(const std::string &args)
    {
        return ompl_mcoa::testing::runCommand(std::string(MCOA_PLAN_EXE) + " " + args);
    }

    using Case = ompl_mcoa::testing::BadInputCase;
    using ompl_mcoa::testing::expandRanges;

    // One row of docs/bad-input.md per case.
    const Case kCases[] = {
        {"--waypoints -2", "--waypoints: -2 is outside {waypoints} (the planner parameter 'waypoints')"},
        {"--waypoints 0", "--waypoints: 0 is outside {waypoints} (the planner parameter 'waypoints')"},
        {"--population 99999999",
         "--population: 99999999 is outside {population_size} (the planner parameter 'population_size')"},
        {"--population 1", "--population: 1 is outside {population_size} (the planner parameter 'population_size')"},
        {"--population 1e3",
         "--population: '1e3' is not an integer in {population_size} (the planner parameter 'population_size')"},
        {"--iterations 0", "--iterations: 0 is outside {iterations} (the planner parameter 'iterations')"},
        {"--iterations 123456789012345678901234567890",
         "--iterations: 123456789012345678901234567890 is outside {iterations} (the planner parameter 'iterations')"},
        {"--seed -1", "--seed: -1 is outside [1, 4294967295]"},
        {"--seed 0", "--seed: 0 is outside [1, 4294967295]"},
        {"--seed 4294967296", "--seed: 4294967296 is outside [1, 4294967295]"},
        {"--seed minus-one", "--seed: 'minus-one' is not an integer in [1, 4294967295]"},
        {"--time -3", "--time: -3 is outside (0, 86400]"},
        {"--time 0", "--time: 0 is outside (0, 86400]"},
        {"--time nan", "--time: 'nan' is not a number in (0, 86400]"},
        {"--time inf", "--time: inf is outside (0, 86400]"},
        {"--time 1e300", "--time: 1e300 is outside (0, 86400]"},
        {"--time 5s", "--time: '5s' is not a number in (0, 86400]"},
        {"--scen-count -1", "--scen-count: -1 is outside [0, 10000000]"},
        {"--optimum-time -1", "--optimum-time: -1 is outside [0, 86400]"},
        {"--optimum-time nan", "--optimum-time: 'nan' is not a number in [0, 86400]"},
        {"--planner MCOA/population_size=-5", "MCOA: parameter 'population_size': -5 is outside {population_size}"},
        {"--planner MCOA/waypoints=100000", "MCOA: parameter 'waypoints': 100000 is outside {waypoints}"},
        {"--planner MCOA/warm_start_time=inf", "MCOA: parameter 'warm_start_time': inf is outside {warm_start_time}"},
        {"--planner MCOA/warm_start=maybe",
         "MCOA: parameter 'warm_start': 'maybe' is not one of off, line, auto, planner"},
        {"--planner MCOA/opposition", "planner spec 'MCOA/opposition': 'opposition' is not param=value"},
        {"--planner MCOA//", "planner spec 'MCOA//': parameter 1 is empty (a '/' at the end or two in a row); "
                             "write NAME/param=value/..."},
        {"--planner MCOA/", "planner spec 'MCOA/': parameter 1 is empty (a '/' at the end or two in a row); "
                            "write NAME/param=value/..."},
        {"--planner MCOA/=3", "planner spec 'MCOA/=3': '=3' has an empty parameter name (expected param=value)"},
        {"--planner MCOA/iterations=",
         "planner spec 'MCOA/iterations=': parameter 'iterations' has an empty value (expected iterations=value)"},
        {"--planner MCOA/iterations=1/iterations=2",
         "planner spec 'MCOA/iterations=1/iterations=2': parameter 'iterations' is given twice"},
        {"--param warm_start=off", "--param is replaced by the planner spec: write --planner NAME/warm_start=off "
                                   "(docs/planner.md)"},
        {"--start 1,nan", "--start: 'nan' is not a finite number (expected x,y[,z])"},
        {"--objective wiggle/weight=1",
         "--objective: unknown path term 'wiggle' (known: turn, climb, curvature, aol, clearance)"},
        {"--objective turn/limit=200/weight=1", "--objective: path term 'turn': limit=200 is outside [0, 180)"},
        {"--objective turn/limit=30",
         "--objective: path term 'turn' is neither soft nor hard: give weight=W (0, 1e+06], share=S (0, 10] or hard"},
        {"--objective curvature/weight=1", "--objective: path term 'curvature' needs radius"},
        {"--objective turn/weight=1+turn/hard",
         "--objective: path objective 'turn/weight=1+turn/hard': the term turn is given twice"},
        {"--objective turn/speed=3/weight=1",
         "--objective: path term 'turn' has no parameter 'speed' (known: weight, share, hard, tolerance, limit, leg, horizontal)"},
        {"--objective climb/limit=10/weight=1",
         "--objective: path term 'climb' needs a 3-D position; the grid worlds are 2-D"},
        {"--plot /nonexistent-dir/x.png", "--plot: cannot write '/nonexistent-dir/x.png'"},
        {"--plot picture.txt", "--plot: 'picture.txt' names no picture format (accepted: .png, .pdf, .svg)"},
        {"--planner RRTstar --iterations 5",
         "--iterations applies to the metaheuristics only; RRTstar is an OMPL planner (its budget is --time)"},
    };
}  // namespace

TEST(McoaPlanInput, BadValuesExitTwoWithTheTablesMessage)
{
    for (const Case &c : kCases)
    {
        const auto r = run(std::string("--scenario grid20 --json ") + c.args);
        EXPECT_EQ(r.rc, 2) << c.args;
        EXPECT_TRUE(r.out.empty()) << c.args << ": " << r.out;
        EXPECT_EQ(r.err, "mcoa_plan: " + expandRanges(c.message) + "\n") << c.args;
    }
}

TEST(McoaPlanInput, UnknownParameterListsTheKnownOnes)
{
    const auto r = run("--scenario grid20 --json --planner MCOA/no_such=1");
    EXPECT_EQ(r.rc, 2);
    EXPECT_TRUE(r.out.empty());
    EXPECT_EQ(r.err.rfind("mcoa_plan: MCOA has no parameter 'no_such' (it has: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find("population_size"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("opposition"), std::string::npos) << r.err;
}

TEST(McoaPlanInput, TheSpecsParametersReachThePlanner)
{
    // The same seed with and without a parameter that changes the search: different results;
    // the spec's value wins over the option (waypoints: 10 states = start, 8, goal). Seeded with
    // the straight line only (the first-path planners' own paths are reported as found and can
    // win with fewer states), and without the final smoothing (which may change the count).
    const auto a = run("--json --iterations 30 --population 20 --seed 2 --planner MCOA/warm_start=line/simplify=0");
    const auto b =
        run("--json --iterations 30 --population 20 --seed 2 --planner MCOA/waypoints=5/warm_start=line/simplify=0");
    ASSERT_EQ(a.rc, 0) << a.err;
    ASSERT_EQ(b.rc, 0) << b.err;
    EXPECT_EQ(nlohmann::json::parse(a.out)["waypoints"].size(), 10u);
    EXPECT_EQ(nlohmann::json::parse(b.out)["waypoints"].size(), 7u);
}

TEST(McoaPlanInput, SigintReportsTheBestPathSoFarAndExits130)
{
    // A search far longer than the test: 100000 iterations with a 600 s limit.
    char outName[] = "/tmp/ompl_mcoa_sigint_XXXXXX";
    const int outFd = mkstemp(outName);
    ASSERT_GE(outFd, 0);
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0)
    {
        dup2(outFd, 1);
        const int devnull = open("/dev/null", O_WRONLY);
        dup2(devnull, 2);
        execl(MCOA_PLAN_EXE, MCOA_PLAN_EXE, "--json", "--iterations", "100000", "--time", "600", "--seed", "3",
              static_cast<char *>(nullptr));
        _exit(127);
    }
    close(outFd);
    std::this_thread::sleep_for(std::chrono::seconds(2));
    ASSERT_EQ(kill(pid, SIGINT), 0);
    // Wait at most 60 s (a hang would otherwise stall the suite), then kill it.
    int status = 0;
    if (!ompl_mcoa::testing::waitOrKill(pid, 60, status))
        FAIL() << "mcoa_plan did not stop within 60 s of SIGINT";
    std::ifstream f(outName);
    const std::string out((std::istreambuf_iterator<char>(f)), {});
    std::remove(outName);
    ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
    EXPECT_EQ(WEXITSTATUS(status), 130);
    nlohmann::json j;
    ASSERT_NO_THROW(j = nlohmann::json::parse(out)) << out;
    EXPECT_TRUE(j["interrupted"].get<bool>());
    EXPECT_TRUE(j["solved"].get<bool>());
    EXPECT_GE(j["waypoints"].size(), 2u);
    EXPECT_LT(j["iterations"].get<std::size_t>(), 100000u);
    EXPECT_LT(j["time_s"].get<double>(), 590.0);
}

TEST(McoaPlanInput, ASearchTooLargeForMemoryIsRefusedWithTheFigure)
{
    // 10000 x 8 waypoints x 2 reals x 8 bytes is over the planner's 1 MiB: refused before anything
    // is allocated, exit 2 (the planner itself would return ABORT).
    const auto r = run("--scenario grid20 --json --population 10000 --waypoints 8");
    EXPECT_EQ(r.rc, 2);
    EXPECT_TRUE(r.out.empty());
    EXPECT_EQ(r.err, "mcoa_plan: population 10000 x 8 waypoints x 2 reals per state x 8 bytes = 1280000 bytes (1.2 "
                     "MiB) exceeds the planner's limit of 1048576 bytes (1 MiB)\n");
}

TEST(McoaPlanInput, APathBreakingAHardLimitIsNoSolution)
{
    // Informed RRT* optimises the length alone: its path turns at the walls' corners, sharper
    // than a radius of one cell allows (docs/objectives.md). About 0.3 s.
    const auto r = run("--scenario grid20 --planner InformedRRTstar --objective curvature/radius=1/hard --time 0.2 "
                       "--seed 3 --json");
    EXPECT_EQ(r.rc, 1) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_TRUE(j["exact"].get<bool>());
    EXPECT_FALSE(j["within_limits"].get<bool>());
    EXPECT_GE(j["cost"].get<double>(), 1e9);
    EXPECT_EQ(j["objective"], "curvature/radius=1/hard");
    EXPECT_GT(j["terms"]["curvature"].get<double>(), 0.0);
    const auto text = run("--scenario grid20 --planner InformedRRTstar --objective curvature/radius=1/hard --time 0.2 "
                          "--seed 3");
    EXPECT_EQ(text.rc, 1);
    EXPECT_NE(text.out.find("breaks a hard limit: no solution"), std::string::npos) << text.out;
}
