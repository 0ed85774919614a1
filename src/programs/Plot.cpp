// Plotting a result with the scenario's script (Plot.h).
#include "ompl_mcoa/programs/Plot.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>

#include <sys/wait.h>
#include <unistd.h>

#ifndef OMPL_MCOA_PLOT_DIR
#define OMPL_MCOA_PLOT_DIR "scripts/plot"
#endif

namespace ompl_mcoa::programs
{
    namespace
    {
        /// Runs /usr/bin/python3 script in out; returns its exit status (-1: could not run).
        int runPython(const std::string &script, const std::string &in, const std::string &out)
        {
            const pid_t pid = fork();
            if (pid < 0)
                return -1;
            if (pid == 0)
            {
                dup2(2, 1);  // the child must not write to our stdout
                execl("/usr/bin/python3", "python3", script.c_str(), in.c_str(), out.c_str(),
                      static_cast<char *>(nullptr));
                _exit(127);
            }
            int status = 0;
            if (waitpid(pid, &status, 0) < 0)
                return -1;
            return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        }
    }  // namespace

    std::string plotDirectory()
    {
        const char *env = std::getenv("OMPL_MCOA_PLOT_DIR");
        return env && *env ? env : OMPL_MCOA_PLOT_DIR;
    }

    std::string plotResult(const worlds::Scenario &scenario, nlohmann::json data, const std::string &png)
    {
        data["world"] = scenario.describe();
        char tmpl[] = "/tmp/ompl_mcoa_plot_XXXXXX.json";
        const int fd = mkstemps(tmpl, 5);
        if (fd < 0)
            return "cannot create a temporary file";
        const std::string text = data.dump();
        const bool written = write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size());
        close(fd);
        const std::string script = plotDirectory() + "/" + scenario.plotScript();
        const int st = written ? runPython(script, tmpl, png) : -1;
        std::remove(tmpl);
        if (st != 0)
            return script + " exited with " + std::to_string(st);
        return "";
    }

    std::string pictureNameProblem(const std::string &file)
    {
        const std::size_t dot = file.find_last_of('.');
        const std::size_t slash = file.find_last_of('/');
        std::string ext =
            dot == std::string::npos || (slash != std::string::npos && dot < slash) ? "" : file.substr(dot + 1);
        std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
        if (ext == "png" || ext == "pdf" || ext == "svg")
            return "";
        return "'" + file + "' names no picture format (accepted: .png, .pdf, .svg)";
    }
}  // namespace ompl_mcoa::programs
