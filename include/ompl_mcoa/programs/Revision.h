#pragma once
/// \file Revision.h
/// \brief Which source the programs were built from, for `--version` and for the reports that
/// name the binaries they ran (benchmark/experiments/route-study.sh): a study run with `--build`
/// on another build names that build's revision, not the checkout's.

#include <string>

namespace ompl_mcoa::programs
{
    /// The git revision of the source tree at build time ("git describe --always --dirty", e.g.
    /// "e1143be" or "e1143be-dirty"), or "unknown" when it was not a git checkout.
    const char *buildRevision();

    /// The --version option's description in every program's usage.
    inline constexpr const char *kVersionOptionHelp = "the program's version, source revision and OMPL version";

    /// "PROGRAM (ompl-mcoa VERSION, revision REV, OMPL X.Y.Z)": what `--version` prints.
    std::string versionLine(const std::string &program);
}  // namespace ompl_mcoa::programs
