#pragma once
/// \file Cli.h
/// \brief What every command-line program of the project shares about its options: the exit
/// codes, the error type for bad input, and strict conversions of option text to numbers.
///
/// Options are read as text and converted here, never by boost::program_options' typed values:
/// those wrap "-2" around to 4294967294 for an unsigned option and accept "1e400" as infinity.
/// Every conversion names the option and the accepted range in its message, and every range
/// that belongs to a planner or optimizer parameter comes from that parameter's declared range
/// (PlannerSpec.h), so it has one source.

#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace ompl_mcoa::programs
{
    /// Exit codes of every program: 0 done (a path found), 1 no solution or a failure after the
    /// input was accepted, 2 bad input, 130 interrupted by SIGINT, 143 by SIGTERM (128 + the
    /// signal, the shell's rule; Interrupt.h).
    enum ExitCode : int
    {
        kExitOk = 0,
        kExitNoSolution = 1,
        kExitBadInput = 2,
        kExitInterrupted = 130,
        kExitTerminated = 143,
    };

    /// Bad input: a program prints "program: what()" and exits with kExitBadInput.
    struct BadInput : std::invalid_argument
    {
        using std::invalid_argument::invalid_argument;
    };

    /// The seeds every program accepts: OMPL's generator takes 32 bits and treats 0 as
    /// "unseeded", and MetaheuristicPlanner's seed 0 means "draw one from ompl::RNG".
    constexpr std::uint64_t kMinSeed = 1;
    constexpr std::uint64_t kMaxSeed = 4294967295ULL;

    /// Longest --time a program accepts, seconds (one day): more is a typo, and OMPL's timed
    /// termination condition would overflow its clock for absurd values.
    constexpr double kMaxSeconds = 86400.0;

    /// Default of --optimum-time: how long a program may spend on a world's exact optimum (the
    /// grids'), which it reports beside the path; it is not part of --time. One second covers the
    /// paper's maps (ms) and random maps up to 512 x 512 (0.7 s); a 1024 x 1024 map takes over a
    /// minute, so there the optimum is reported as not computed unless the user allows more.
    constexpr double kDefaultOptimumSeconds = 1.0;

    /// Most memory the population of an optimizer run on its own (paper_uav, mcoa_cec2014) may
    /// need before it is allocated: 1 GiB of decision vectors (population x dimension doubles).
    /// A planner's search has the planner's own, smaller limit (kMaxSearchMemoryBytes,
    /// MetaheuristicPlanner.h), which buildPlanner() applies.
    constexpr double kMaxPopulationBytes = 1024.0 * 1024.0 * 1024.0;

    /// An integer in [lo, hi] written in decimal digits (an optional '-'; no '+', fraction,
    /// exponent or spaces). Throws BadInput "OPTION: 'TEXT' is not an integer in [lo, hi]" or
    /// "OPTION: N is outside [lo, hi]" (negative numbers and numbers beyond 64 bits included).
    std::uint64_t parseInteger(const std::string &option, const std::string &text, std::uint64_t lo, std::uint64_t hi);

    /// A finite real number in (lo, hi] (openLow) or [lo, hi]. NaN, infinities, trailing text and
    /// out-of-range values throw BadInput naming the option and the range.
    double parseReal(const std::string &option, const std::string &text, double lo, double hi, bool openLow);

    /// The items of a \p sep separated list, empty items dropped.
    std::vector<std::string> splitList(const std::string &text, char sep);

    /// --run-range "a:b" (runs a..b-1 of \p runs; empty: all runs) as [a, b). Throws BadInput.
    std::pair<std::uint64_t, std::uint64_t> parseRunRange(const std::string &text, std::uint64_t runs);

    /// The seed option: an integer in [kMinSeed, kMaxSeed].
    std::uint64_t parseSeed(const std::string &option, const std::string &text);

    /// A range suggestion of OMPL's style, "lo:step:hi" or "lo:hi", as [lo, hi]; false when
    /// the text is not of that form (a choice list "a,b,c", or empty).
    bool numericRange(const std::string &suggestion, double &lo, double &hi);

    /// "[lo, hi]" for a numeric suggestion, "one of a, b, c" for a choice list, "" when empty.
    std::string describeRange(const std::string &suggestion);

    /// Refuses an optimizer run whose decision vectors (population x dimension doubles) would
    /// need more than kMaxPopulationBytes, before anything is allocated; the message names the
    /// figure: "population N x D dimensions needs 1.49 GiB of decision vectors, more than the
    /// limit of 1 GiB".
    void checkPopulationMemory(std::uint64_t population, std::uint64_t dimension);
}  // namespace ompl_mcoa::programs
