#pragma once
/// \file Scen.h
/// \brief MovingAI scenario (.scen) files, a benchmark harness over the grid world: a list of
/// start/goal queries on a map with each query's stored optimal length, and the runner behind
/// `mcoa_plan --scen`. That stored length is an OCTILE length (8-connected moves of
/// 1 and sqrt(2) between cell centres, no corner cutting), not an any-angle optimum, so a ratio
/// to it below 1 is expected for any-angle planners.

#include <functional>
#include <istream>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <ompl/base/Planner.h>

#include "ompl_mcoa/worlds/grid/GridScenario.h"

namespace ompl_mcoa::programs
{
    using worlds::grid::GridMapPtr;
    using worlds::grid::GridScenario;

    struct ScenQuery
    {
        int bucket{0};
        std::string map;  ///< the map path as written in the file
        int mapWidth{0}, mapHeight{0};
        int startCol{0}, startRow{0}, goalCol{0}, goalRow{0};  ///< cells; rows from the top
        double octileOptimum{0.0};                             ///< the file's stored (8-connected) optimal length
        int line{0};                                           ///< 1-based line in the .scen file
    };

    struct ScenFile
    {
        std::string path;
        std::vector<ScenQuery> queries;
    };

    /// Reads a .scen file ("version 1" or "version 1.0" header optional). Throws
    /// std::runtime_error "FILE:LINE: FIELD: problem; accepted range [lo, hi]" on a malformed
    /// line: 9 fields, integers without sign, width and height in [1, 65535], start and goal
    /// cells inside the stated map size, the optimal length finite in [0, 2 * width * height].
    ScenFile readScen(const std::string &path);
    /// The same from a stream; \p path names it in messages and resolves relative map paths.
    ScenFile parseScen(std::istream &in, const std::string &path);

    /// The map file of a query: \p mapOverride when not empty; else the query's map path taken
    /// relative to the .scen file's directory, or, if that does not exist, its file name in that
    /// directory. Throws std::runtime_error (naming the .scen file and line) when none exists.
    std::string resolveScenMap(const ScenFile &scen, const ScenQuery &query, const std::string &mapOverride = "");

    /// A scenario for one query: start and goal are the query's cell centres. Throws
    /// std::runtime_error naming the .scen file and line when the map's size differs from the
    /// query's or the cells are blocked.
    std::shared_ptr<GridScenario> makeScenQueryScenario(const GridMapPtr &map, const ScenFile &scen,
                                                        const ScenQuery &query);

    /// The outcome of one query of a .scen run.
    struct ScenResult
    {
        ScenQuery query;
        std::string mapFile;
        bool exact{false};
        double length{std::numeric_limits<double>::quiet_NaN()};   ///< of the exact solution
        double optimum{std::numeric_limits<double>::quiet_NaN()};  ///< exact any-angle optimum
        std::string optimumNote;  ///< why optimum is NaN (not computed within its limit), or empty
        double seconds{0.0};
    };

    /// A fresh planner for one query's scenario (which offers its path refiner) and setup.
    using PlannerMaker =
        std::function<ompl::base::PlannerPtr(const worlds::Scenario &, const ompl::base::SpaceInformationPtr &)>;

    /// Solves the queries of \p scen in file order (at most \p maxQueries, 0 = all), each with a
    /// fresh planner from \p make and \p seconds of time; maps are read once. \p onResult is
    /// called after each query. When \p interrupted becomes true, the running query stops (as at
    /// its time limit) and no further query starts. Each query's exact optimum is computed after
    /// its planning, within \p optimumSeconds (0: not at all; GridScenario::setOptimumTimeLimit).
    /// Throws std::runtime_error for a missing/malformed map or a bad query (naming the .scen
    /// file and line).
    std::vector<ScenResult> runScen(const ScenFile &scen, const PlannerMaker &make, double seconds,
                                    std::size_t maxQueries = 0, const std::string &mapOverride = "",
                                    const std::function<void(const ScenResult &)> &onResult = {},
                                    const std::function<bool()> &interrupted = {},
                                    double optimumSeconds = std::numeric_limits<double>::infinity());

    /// The run as JSON: {"scen", "note", "count", "solved", "mean_ratio_octile", "mean_ratio",
    /// "queries": [{"line","map","start","goal","solved","length","octile_optimum",
    /// "ratio_octile","optimum","ratio","time_s"[,"optimum_note"]}]}. ratio_octile is to the file's stored
    /// 8-connected (octile, no corner cutting) length; ratio is to the exact any-angle optimum.
    nlohmann::json scenReport(const ScenFile &scen, const std::vector<ScenResult> &results);

}  // namespace ompl_mcoa::programs
