#pragma once
/// \file BenchmarkLog.h
/// \brief What the benchmark programs (mcoa_benchmark, mcoa_hypercube) do with an
/// ompl::tools::Benchmark after its runs: write the log with a usable version line, then build
/// the Planner Arena database with OMPL's own `ompl_benchmark_statistics` when it is installed.

#include <string>

namespace ompl::tools
{
    class Benchmark;
}

namespace ompl_mcoa::programs
{
    /// Writes the benchmark's log to `file` and rewrites its first line to "OMPL version X.Y.Z"
    /// from the headers (compat::omplVersion()): Debian's 1.5.2 leaves OMPL_VERSION empty, so
    /// its own line reads "OMPL version ", which ompl_benchmark_statistics stores as is.
    /// Throws std::runtime_error naming the file when it cannot be written.
    void saveBenchmarkLog(const ompl::tools::Benchmark &benchmark, const std::string &file);

    /// What buildDatabase() did.
    enum class DatabaseResult
    {
        kBuilt,      ///< the database exists
        kNoTool,     ///< ompl_benchmark_statistics is not on PATH (package ompl-demos): nothing done
        kToolFailed  ///< the tool ran and failed; its output is in the statistics file
    };

    /// Builds a fresh Planner Arena database `db` from `log` with ompl_benchmark_statistics
    /// (an older `db` is removed first: the tool would append this experiment to it), writing the
    /// tool's output to `statisticsFile`; `plots` also asks for its PDF plots (-p).
    DatabaseResult buildDatabase(const std::string &log, const std::string &db, const std::string &statisticsFile,
                                 bool plots = false);

    /// True when `program` is a regular file in a folder of $PATH.
    bool onPath(const std::string &program);

    /// `s` quoted for /bin/sh (single quotes, an embedded quote written '\'').
    std::string shellQuote(const std::string &s);
}  // namespace ompl_mcoa::programs
