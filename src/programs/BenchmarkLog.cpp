#include "ompl_mcoa/programs/BenchmarkLog.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <ompl/tools/benchmark/Benchmark.h>

#include "ompl_mcoa/planners/OmplCompat.h"
#include "ompl_mcoa/programs/Cli.h"

namespace fs = std::filesystem;

namespace ompl_mcoa::programs
{
    void saveBenchmarkLog(const ompl::tools::Benchmark &benchmark, const std::string &file)
    {
        if (!benchmark.saveResultsToFile(file.c_str()))
            throw std::runtime_error("cannot write the log '" + file + "'");
        std::string text;
        {
            std::ifstream in(file);
            std::stringstream all;
            all << in.rdbuf();
            text = all.str();
        }
        const auto eol = text.find('\n');
        if (text.rfind("OMPL version", 0) != 0 || eol == std::string::npos)
            return;
        std::ofstream out(file);
        out << "OMPL version " << compat::omplVersion() << text.substr(eol);
        if (!out)
            throw std::runtime_error("cannot write the log '" + file + "'");
    }

    DatabaseResult buildDatabase(const std::string &log, const std::string &db, const std::string &statisticsFile,
                                 bool plots)
    {
        if (!onPath("ompl_benchmark_statistics"))
            return DatabaseResult::kNoTool;
        std::error_code ec;
        fs::remove(db, ec);
        const std::string cmd = "ompl_benchmark_statistics " + shellQuote(log) + " -d " + shellQuote(db) +
                                (plots ? " -p" : "") + " > " + shellQuote(statisticsFile) + " 2>&1";
        return std::system(cmd.c_str()) == 0 ? DatabaseResult::kBuilt : DatabaseResult::kToolFailed;
    }

    bool onPath(const std::string &program)
    {
        const char *path = std::getenv("PATH");
        for (const auto &dir : splitList(path ? path : "", ':'))
        {
            std::error_code ec;
            if (!dir.empty() && fs::is_regular_file(fs::path(dir) / program, ec))
                return true;
        }
        return false;
    }

    std::string shellQuote(const std::string &s)
    {
        std::string out = "'";
        for (char c : s)
            out += c == '\'' ? std::string("'\\''") : std::string(1, c);
        return out + "'";
    }
}  // namespace ompl_mcoa::programs
