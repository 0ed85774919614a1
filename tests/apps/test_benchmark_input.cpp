// mcoa_benchmark, paper_uav, mcoa_cec2014, mcoa_classic and mcoa_route_maps refuse bad option values with exit code 2
// and exactly the message of docs/bad-input.md, before they write anything; mcoa_benchmark on SIGINT leaves a valid log
// of the runs it finished and exits 130.
#include <gtest/gtest.h>

#include "common/RunCommand.h"
#include "apps/CommandCases.h"

#include <chrono>
#include <csignal>
#include <cstdio>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace fs = std::filesystem;

namespace
{
    using Case = ompl_mcoa::testing::BadInputCase;
    using ompl_mcoa::testing::expandRanges;

    void expectRefused(const std::string &exe, const std::string &program, const std::string &fixed,
                       const std::vector<Case> &cases)
    {
        for (const Case &c : cases)
        {
            const auto r = ompl_mcoa::testing::runCommand(exe + " " + fixed + " " + c.args);
            EXPECT_EQ(r.rc, 2) << c.args << ": " << r.err;
            EXPECT_EQ(r.err, program + ": " + expandRanges(c.message) + "\n") << c.args;
        }
    }
}  // namespace

TEST(BenchmarkInput, McoaBenchmarkRefusesBadValues)
{
    const std::string out = ::testing::TempDir() + "/bench_input";
    expectRefused(
        MCOA_BENCHMARK_EXE, "mcoa_benchmark", "--scenario grid20 --no-db -q --out " + out,
        {
            {"--runs 0", "--runs: 0 is outside [1, 100000]"},
            {"--runs -3", "--runs: -3 is outside [1, 100000]"},
            {"--runs 1e9", "--runs: '1e9' is not an integer in [1, 100000]"},
            {"--time nan", "--time: 'nan' is not a number in (0, 86400]"},
            {"--time 0", "--time: 0 is outside (0, 86400]"},
            {"--optimum-time -1", "--optimum-time: -1 is outside [0, 86400]"},
            {"--time inf", "--time: inf is outside (0, 86400]"},
            {"--memory -1", "--memory: -1 is outside (0, 1048576]"},
            {"--progress-interval 0", "--progress-interval: 0 is outside [0.001, 3600]"},
            {"--seed 0", "--seed: 0 is outside [1, 4294967266]"},
            {"--seed -1", "--seed: -1 is outside [1, 4294967266]"},
            {"--runs 1 --seed 4294967296", "--seed: 4294967296 is outside [1, 4294967295]"},
            {"--population 99999999",
             "--population: 99999999 is outside {population_size} (the planner parameter 'population_size')"},
            {"--iterations 0", "--iterations: 0 is outside {iterations} (the planner parameter 'iterations')"},
            {"--waypoints -2", "--waypoints: -2 is outside {waypoints} (the planner parameter 'waypoints')"},
            {"--budget evals=0", "--budget evals: 0 is outside [1, 1000000000000]"},
            {"--budget evals=-5", "--budget evals: -5 is outside [1, 1000000000000]"},
            {"--budget fast", "--budget 'fast': expected paper, evals=N or time"},
            {"--run-range 2:40", "--run-range end: 40 is outside [0, 30]"},
            {"--run-range 3:3", "--run-range '3:3': need 0 <= a < b <= --runs (30)"},
            {"--warm-start maybe", "--warm-start: 'maybe' is not one of off, line, auto, planner"},
            {"--planners MCOA/population_size=-5",
             "MCOA: parameter 'population_size': -5 is outside {population_size}"},
            {"--planners MCOA,MCOA", "planner 'MCOA' is listed twice"},
            {"--name ../x", "--name: '../x' is not a file name (no '/'; the files go to --out)"},
            {"--planners MCOA,RRTstar/range=1/range=2",
             "planner spec 'RRTstar/range=1/range=2': parameter 'range' is given twice"},
            {"--planners ,", "--planners names no planner"},
            {"--objective aol/limit=1/weight=1",
             "--objective: path term 'aol': limit is the hard limit; add hard (the soft term is the AOL itself)"},
            {"--objective clearance/band=0/weight=1",
             "--objective: path term 'clearance': band=0 is outside (0, 1e+07]"},
        });
    EXPECT_FALSE(fs::exists(out)) << "nothing is written for bad input";
}

TEST(BenchmarkInput, PaperUavRefusesBadValues)
{
    expectRefused(
        PAPER_UAV_EXE, "paper_uav", "",
        {
            {"--runs 0", "--runs: 0 is outside [1, 100000]"},
            {"--seed 0", "--seed: 0 is outside [1, 4294967266]"},
            {"--population -5", "--population: -5 is outside [1, 1000000] (the optimizer parameter 'population_size')"},
            {"--iterations 0", "--iterations: 0 is outside [1, 1000000]"},
            {"--uavs 0", "--uavs: 0 is outside [1, 50]"},
            {"--algorithms MCOA --population 1", "MCOA: population size 1 is below its minimum 2"},
            {"--algorithms MCOA/population_size=1", "MCOA/population_size=1: population size 1 is below its minimum 2"},
            {"--algorithms CMAES --population 4", "CMAES: population size 4 is below its minimum 5"},
            {"--history-points nan", "--history-points: 'nan' is not an integer in [1, 1000000]"},
            {"--budget evals=x", "--budget evals: 'x' is not an integer in [1, 1000000000000]"},
            {"--algorithms MCOA/opposition=sometimes",
             "MCOA: parameter 'opposition': 'sometimes' is not one of every, init, off"},
            {"--algorithms MCOA/", "optimizer spec 'MCOA/': parameter 1 is empty (a '/' at the end or two in a row); "
                                   "write NAME/param=value/..."},
            {"--algorithms RRTstar",
             "unknown optimizer 'RRTstar'; valid optimizers: MCOA, COA, DBO, WOA, NRBO, "
             "LEA, HLOA, HEOA, GOOSE, CPO, GWO, BKA, PSO, DE, CMAES, xNES, SaDE, STOMP, Random"},
        });
}

#ifdef CEC2014_EXE
TEST(BenchmarkInput, Cec2014RefusesBadValues)
{
    expectRefused(CEC2014_EXE, "mcoa_cec2014", "",
                  {
                      {"--dim 7", "--dim: 7 is not one of 2, 10, 20, 30, 50, 100 (the dimensions of CEC2014's data)"},
                      {"--dim -10", "--dim: -10 is outside [2, 100]"},
                      {"--runs 0", "--runs: 0 is outside [1, 1000]"},
                      {"--first 0", "--first: 0 is outside [1, 30]"},
                      {"--first 5 --last 4", "--last: 4 is outside [5, 30]"},
                      {"--population 100000", "--population: 100000 is not below the budget of 10000 x 10 evaluations"},
                      {"--algorithms MCOA --population 1", "MCOA: population size 1 is below its minimum 2"},
                  });
    const auto r = ompl_mcoa::testing::runCommand(std::string(CEC2014_EXE) + " --algorithms MCOA/nosuch=1");
    EXPECT_EQ(r.rc, 2);
    EXPECT_EQ(r.err.rfind("mcoa_cec2014: MCOA has no parameter 'nosuch' (it has: population_size, seed, threads, ", 0),
              0u)
        << r.err;
}
#endif

TEST(BenchmarkInput, ClassicFunctionsRefusesBadValues)
{
    // Options read as text (Cli.h): a negative count is refused, not wrapped around.
    expectRefused(
        MCOA_CLASSIC_EXE, "mcoa_classic", "",
        {
            {"--dim -3", "--dim: -3 is outside [1, 1000]"},
            {"--dim 0", "--dim: 0 is outside [1, 1000]"},
            {"--runs -1", "--runs: -1 is outside [1, 100000]"},
            {"--iterations 1e3", "--iterations: '1e3' is not an integer in [1, 100000]"},
            {"--population -5", "--population: -5 is outside [1, 1000000] (the optimizer parameter 'population_size')"},
            {"--functions nope",
             "--functions: unknown 'nope' (sphere, rosenbrock, rastrigin, ackley, griewank, schwefel, all)"},
            {"--algorithms MCOA/opposition=sometimes",
             "MCOA: parameter 'opposition': 'sometimes' is not one of every, init, off"},
            {"--bogus 1", "unrecognised option '--bogus'"},
            {"--algorithms MCOA --population 1", "MCOA: population size 1 is below its minimum 2"},
        });
}

TEST(BenchmarkInput, CountEvaluationsTakesNoOptions)
{
    // An argument is refused at once instead of being ignored by a run of the whole table (minutes).
    expectRefused(MCOA_COUNT_EVALUATIONS_EXE, "mcoa_count_evaluations", "",
                  {{"--runs 3", "takes no options ('--runs' given; --help)"}});
    const auto help = ompl_mcoa::testing::runCommand(std::string(MCOA_COUNT_EVALUATIONS_EXE) + " --help");
    EXPECT_EQ(help.rc, 0);
    EXPECT_NE(help.out.find("it takes no options"), std::string::npos) << help.out;
}

TEST(BenchmarkInput, RouteMapsRefusesBadValuesAndWritesNothing)
{
    const std::string out = ::testing::TempDir() + "/route_maps_input";
    fs::remove_all(out);
    expectRefused(MCOA_ROUTE_MAPS_EXE, "mcoa_route_maps", "--out " + out,
                  {
                      {"--count -1", "--count: -1 is outside [1, 1000]"},
                      {"--count 0", "--count: 0 is outside [1, 1000]"},
                      {"--seed 0", "--seed: 0 is outside [1, 4294967295]"},
                      {"--min-size 7", "--min-size: 7 is outside [8, 1024]"},
                      {"--min-size 40 --max-size 20", "--max-size: 20 is outside [40, 1024]"},
                      {"--max-density 0.7", "--max-density: 0.7 is outside [0.15, 0.6]"},
                      {"--min-density nan", "--min-density: 'nan' is not a number in [0, 0.6]"},
                  });
    EXPECT_FALSE(fs::exists(out));
    const auto r = ompl_mcoa::testing::runCommand(std::string(MCOA_ROUTE_MAPS_EXE) + " --count 1");
    EXPECT_EQ(r.rc, 2);
    EXPECT_EQ(r.err, "mcoa_route_maps: the option '--out' is required but missing\n");
    // A good call: one map and its index, the same for the same seed.
    const auto ok = ompl_mcoa::testing::runCommand(std::string(MCOA_ROUTE_MAPS_EXE) +
                                                   " --count 1 --seed 3 --min-size 16 --max-size 20 --out " + out);
    ASSERT_EQ(ok.rc, 0) << ok.err;
    std::ifstream index(out + "/index.csv");
    std::string header, row;
    std::getline(index, header);
    std::getline(index, row);
    EXPECT_EQ(header, "file,width,height,density,map_seed,blocked,optimum");
    EXPECT_EQ(row.rfind("random-01-", 0), 0u) << row;
}

TEST(BenchmarkInput, SigintLeavesAValidLogOfTheFinishedRuns)
{
    const std::string out = ::testing::TempDir() + "/bench_sigint";
    fs::remove_all(out);
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0)
    {
        const int devnull = open("/dev/null", O_WRONLY);
        dup2(devnull, 1);
        dup2(devnull, 2);
        // 200 runs of 0.3 s: a minute, far longer than the test waits.
        execl(MCOA_BENCHMARK_EXE, MCOA_BENCHMARK_EXE, "--scenario", "grid20", "--planners", "RRTConnect,RRTstar",
              "--runs", "200", "--time", "0.3", "--budget", "time", "--no-db", "-q", "--name", "t", "--out",
              out.c_str(), static_cast<char *>(nullptr));
        _exit(127);
    }
    std::this_thread::sleep_for(std::chrono::seconds(3));
    ASSERT_EQ(kill(pid, SIGINT), 0);
    int status = 0;
    if (!ompl_mcoa::testing::waitOrKill(pid, 60, status))
        FAIL() << "mcoa_benchmark did not stop within 60 s of SIGINT";
    ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
    EXPECT_EQ(WEXITSTATUS(status), 130);

    // The log: OMPL's format, the planners' run counts summing to the runs recorded in the
    // paths file, fewer than asked for.
    std::ifstream log(out + "/t.log");
    ASSERT_TRUE(log.good());
    std::stringstream text;
    text << log.rdbuf();
    const std::string s = text.str();
    EXPECT_EQ(s.rfind("OMPL version ", 0), 0u);
    EXPECT_NE(s.find("2 planners"), std::string::npos);
    // Each planner's block has "N runs" before its run data, and again before the progress data
    // (after "K progress properties for each run"): count the first.
    std::size_t logged = 0;
    bool progressBlock = false;
    const std::regex runsLine("([0-9]+) runs");
    std::istringstream lines_(s);
    for (std::string line; std::getline(lines_, line);)
    {
        std::smatch m;
        if (line.find("progress properties for each run") != std::string::npos)
            progressBlock = true;
        else if (std::regex_match(line, m, runsLine))
        {
            if (!progressBlock)
                logged += std::stoul(m[1]);
            progressBlock = false;
        }
    }
    std::ifstream paths(out + "/t.paths.jsonl");
    std::size_t lines = 0;
    for (std::string line; std::getline(paths, line);)
        ++lines;
    EXPECT_GE(logged, 1u);
    EXPECT_LT(logged, 400u);
    EXPECT_EQ(logged, lines);
}

TEST(BenchmarkInput, AnOutputThatCannotBeWrittenIsAnErrorNotALostTable)
{
    // /dev/full opens and then refuses every write: before Output.h the programs ended with
    // exit 0 and no table.
    struct Case
    {
        std::string command, message;
    };
    const std::string classic = std::string(MCOA_CLASSIC_EXE) + " --functions sphere --dim 5 --runs 1 --iterations 5 "
                                                                "--algorithms PSO";
    for (const Case &c : {
             Case{classic + " --out /dev/full", "mcoa_classic: cannot write '/dev/full'\n"},
             Case{classic + " > /dev/full", "mcoa_classic: cannot write 'standard output'\n"},
             Case{std::string(PAPER_UAV_EXE) +
                      " --algorithms PSO --runs 1 --iterations 2 --population 5 --out /dev/full",
                  "paper_uav: cannot write '/dev/full'\n"},
         })
    {
        const auto r = ompl_mcoa::testing::runCommand(c.command);
        EXPECT_EQ(r.rc, 1) << c.command << ": " << r.err;
        ASSERT_GE(r.err.size(), c.message.size()) << c.command << ": " << r.err;
        EXPECT_EQ(r.err.substr(r.err.size() - c.message.size()), c.message) << c.command;
    }
#ifdef CEC2014_EXE
    // The same rule for mcoa_cec2014 (it exited 2, the bad-input code, until 2026-12-17).
    const auto r =
        ompl_mcoa::testing::runCommand(std::string(CEC2014_EXE) + " --dim 2 --runs 1 --first 1 --last 1 --population 5 "
                                                                  "--algorithms PSO --out /dev/full");
    EXPECT_EQ(r.rc, 1) << r.err;
    EXPECT_NE(r.err.find("mcoa_cec2014: cannot write '/dev/full'"), std::string::npos) << r.err;
#endif
}
