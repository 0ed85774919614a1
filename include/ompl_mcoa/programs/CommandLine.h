#pragma once
/// \file CommandLine.h
/// \brief The programs' one way of reading their options with boost::program_options: parse,
/// answer --help, check required options, and turn boost's errors into BadInput (exit code 2,
/// Cli.h). Options are declared as text and converted with Cli.h's strict parsers.

#include <string>

#include <boost/program_options.hpp>

namespace ompl_mcoa::programs
{
    /// Parses argv by `desc` (plus --version) into `vm`. Returns false when --help or --version
    /// was given: the usage (`desc`, then `epilogue` when it is not empty) or the version line
    /// (Revision.h) is printed to stdout and the caller exits with 0; both are answered before
    /// required options are checked. Otherwise notifies (required options, stored values) and
    /// returns true. Boost's errors (an unknown option, a missing or repeated value, an absent
    /// required option) throw BadInput with boost's message.
    bool readCommandLine(int argc, const char *const argv[], const boost::program_options::options_description &desc,
                         boost::program_options::variables_map &vm, const std::string &epilogue = "");
}  // namespace ompl_mcoa::programs
