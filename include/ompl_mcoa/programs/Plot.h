#pragma once
/// \file Plot.h
/// \brief Drawing a result: the scenario names its script (Scenario::plotScript()), the
/// programs run it with Debian's /usr/bin/python3 (matplotlib).

#include <string>

#include <nlohmann/json.hpp>

#include "ompl_mcoa/worlds/Scenario.h"

namespace ompl_mcoa::programs
{
    /// The directory of the plot scripts: $OMPL_MCOA_PLOT_DIR when set, else the source tree's
    /// scripts/plot (a compile definition).
    std::string plotDirectory();

    /// Writes \p data (the result, with "world" = scenario.describe() added) to a temporary JSON
    /// file and runs plotDirectory()/scenario.plotScript() on it to write the PNG \p png; the
    /// script's output goes to stderr (stdout may carry JSON). Returns "" on success, else what
    /// failed.
    std::string plotResult(const worlds::Scenario &scenario, nlohmann::json data, const std::string &png);

    /// What is wrong with \p file as a picture's name: "" when it ends in one of the formats
    /// the plot scripts write (.png, .pdf, .svg; matplotlib takes the format from the name),
    /// else a message naming them.
    std::string pictureNameProblem(const std::string &file);
}  // namespace ompl_mcoa::programs
