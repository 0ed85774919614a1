#pragma once
/// \file RunCommand.h
/// \brief Runs a command line as a user would (through the shell) and captures its exit code,
/// standard output and standard error, for the tests of the command-line programs. Standard
/// error goes to a fresh temporary file per call, so test cases that ctest runs in parallel
/// never share one.

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace ompl_mcoa::testing
{
    struct CommandRun
    {
        int rc;           ///< exit code, -1 when the command could not run or was killed
        std::string out;  ///< standard output
        std::string err;  ///< standard error
    };

    inline CommandRun runCommand(const std::string &commandLine)
    {
        CommandRun r{-1, "", ""};
        char errName[] = "/tmp/ompl_mcoa_test_stderr_XXXXXX";
        const int fd = mkstemp(errName);
        if (fd < 0)
            return r;
        close(fd);
        const std::string cmd = commandLine + " 2>" + errName;
        if (FILE *p = popen(cmd.c_str(), "r"))
        {
            std::array<char, 4096> buf;
            std::size_t n;
            while ((n = fread(buf.data(), 1, buf.size(), p)) > 0)
                r.out.append(buf.data(), n);
            const int st = pclose(p);
            r.rc = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
            std::ifstream e(errName);
            r.err.assign(std::istreambuf_iterator<char>(e), {});
        }
        std::remove(errName);
        return r;
    }
}  // namespace ompl_mcoa::testing
