#pragma once
/// \file CommandCases.h
/// \brief What the command-line tests share: a table row of docs/bad-input.md (arguments and
/// the exact message), the expansion of planner-parameter ranges in a message, and waiting for a
/// child process with a deadline (so a hang fails the test instead of stalling the suite).

#include <chrono>
#include <csignal>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include "ompl_mcoa/programs/Cli.h"
#include "ompl_mcoa/programs/PlannerSpec.h"

namespace ompl_mcoa::testing
{
    struct BadInputCase
    {
        const char *args;
        /// The whole of stderr without "PROGRAM: " and the newline; {NAME} stands for the range
        /// MetaheuristicPlanner declares for parameter NAME, e.g. [2, 1000].
        const char *message;
    };

    inline std::string expandRanges(std::string message)
    {
        for (std::size_t a; (a = message.find('{')) != std::string::npos;)
        {
            const std::size_t b = message.find('}', a);
            const std::string param = message.substr(a + 1, b - a - 1);
            message.replace(a, b - a + 1, programs::describeRange(programs::metaheuristicParamRange(param)));
        }
        return message;
    }

    /// Waits for \p pid at most \p seconds; on time-out kills it (SIGKILL) and returns false.
    inline bool waitOrKill(pid_t pid, int seconds, int &status)
    {
        for (int i = 0; i < seconds * 10; ++i)
        {
            if (waitpid(pid, &status, WNOHANG) == pid)
                return true;
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
        }
        kill(pid, SIGKILL);
        waitpid(pid, &status, 0);
        return false;
    }
}  // namespace ompl_mcoa::testing
