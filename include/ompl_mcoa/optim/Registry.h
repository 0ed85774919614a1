#pragma once
/// \file Registry.h
/// \brief Every optimizer of the core, created by name.

#include <string>
#include <vector>

#include "ompl_mcoa/optim/Algorithm.h"

namespace ompl_mcoa::optim
{
    struct AlgorithmInfo
    {
        std::string name;         ///< canonical name, e.g. "MCOA"
        std::string description;  ///< one line
    };

    /// All optimizers, in a stable order (MCOA, COA, then the baselines).
    std::vector<AlgorithmInfo> listAlgorithms();

    /// Creates an optimizer by name, case-insensitively. Throws std::invalid_argument listing
    /// the valid names when the name is unknown.
    AlgorithmPtr createAlgorithm(const std::string &name);

    /// The canonical spelling of a name, or "" when unknown.
    std::string canonicalAlgorithmName(const std::string &name);
}  // namespace ompl_mcoa::optim
