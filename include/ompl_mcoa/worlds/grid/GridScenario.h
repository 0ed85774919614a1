#pragma once
/// \file GridScenario.h
/// \brief Grid maps as ready-to-solve Scenarios: the paper's built-in maps grid20/grid40/grid60
/// and any MovingAI .map or PPM/PGM file.
///
/// The OMPL state is (x, y) in the map plane of GridMap.h: RealVectorStateSpace(2) with bounds
/// [0, W] x [0, H], y pointing down (row 0 of the file is at y in [0, 1]). Start and goal are
/// cell centres; by default the bottom-left cell (0, H-1) and the top-right cell (W-1, 0), the
/// paper's (1,1) and (n,n). The objective is path length, or path length plus the whole-path
/// terms of ScenarioOptions::objective (docs/objectives.md; a term's share is calibrated on the
/// exact shortest path, its clearance is GridValidity::clearance capped at the band);
/// optimum() is the exact any-angle shortest path length under the same validity model
/// (Optimum.h).

#include <limits>
#include <mutex>
#include <string>
#include <vector>

#include "ompl_mcoa/planners/objectives/PathTerms.h"
#include "ompl_mcoa/worlds/Scenario.h"
#include "ompl_mcoa/worlds/grid/GridValidity.h"
#include "ompl_mcoa/worlds/grid/Optimum.h"

namespace ompl_mcoa::worlds::grid
{
    class GridScenario : public Scenario
    {
    public:
        /// Throws std::runtime_error naming the map's file (and line, for a .map) when start or
        /// goal is outside the map or not a valid point. The optimum is computed at the first
        /// optimum(), optimalPath() or describe(), within setOptimumTimeLimit() (none by default:
        /// about (convex corners)^2 segment checks, 73 s on a random 1024 x 1024 map).
        GridScenario(GridMapPtr map, std::string name, Point start, Point goal);

        std::string name() const override
        {
            return name_;
        }
        std::string kind() const override
        {
            return "grid";
        }
        std::string plotScript() const override
        {
            return "plot_grid.py";
        }
        ompl::geometric::SimpleSetupPtr makeSetup() const override;
        std::vector<double> toWorld(const ompl::base::State *state) const override;
        double optimum() const override
        {
            return optimalPath().length;
        }
        void setOptimumTimeLimit(double seconds) override;
        std::string optimumNote() const override;
        /// {"kind","name","source","width","height","rows":[".@.."...] (top row first),
        ///  "start","goal","optimum","optimal_path":[[x,y]...],"y_axis":"down"}.
        nlohmann::json describe() const override;
        /// refineThroughCorners() within 2 cells of the path (PathRefiner.h).
        PathRefiner pathRefiner() const override;

        const GridMap &map() const
        {
            return validity_.map();
        }
        const GridValidity &validity() const
        {
            return validity_;
        }
        /// The optimal path (computed at the first call); `stopped` when not within the limit.
        const GridPath &optimalPath() const;
        const Point &start() const
        {
            return start_;
        }
        const Point &goal() const
        {
            return goal_;
        }
        /// The whole-path terms every setup's objective gets (empty: path length alone).
        void setPathTerms(std::vector<objectives::PathTerm> terms);
        /// The terms with every share resolved into a weight on the exact shortest path (computed
        /// at the first call, within setOptimumTimeLimit()). Throws std::runtime_error naming the
        /// map when a share needs the shortest path and it is not known (no path, or not
        /// computed within the limit).
        const std::vector<objectives::PathTerm> &pathTerms() const;

    private:
        std::vector<objectives::PathTerm> calibrateOnPath(const GridPath &ref) const;

        std::string name_;
        GridValidity validity_;
        Point start_, goal_;
        double optimumLimit_ = std::numeric_limits<double>::infinity();
        mutable std::mutex optimumMutex_;
        mutable bool optimumDone_ = false;
        mutable GridPath optimal_;
        mutable std::string optimumNote_;
        std::vector<objectives::PathTerm> terms_;
        mutable std::mutex termsMutex_;
        mutable bool termsResolved_ = false;
        mutable std::vector<objectives::PathTerm> resolved_;
    };

    /// The directory holding maps/mcoa-*.map: $OMPL_MCOA_DATA_DIR when set, else the source
    /// tree's data/ (a compile definition).
    std::string gridDataDir();

    /// "grid20", "grid40", "grid60".
    std::vector<std::string> builtinGridScenarios();

    /// True for a built-in grid name or a path ending in .map/.ppm/.pgm.
    bool isGridSpec(const std::string &spec);

    /// The centre of cell (c, r) (row from the top); throws std::runtime_error naming the map's
    /// file and line when the cell is outside the map or blocked. \p what is "start"/"goal".
    Point cellCentre(const GridMap &map, const std::vector<double> &cell, const std::string &what);

    /// Builds a grid scenario; start/goal in \p options are cells "c,r". Throws
    /// std::invalid_argument when \p spec is not a grid spec, std::runtime_error for a malformed
    /// map or a bad start/goal (the message names the file, the line and the problem).
    ScenarioPtr makeGridScenario(const std::string &spec, const ScenarioOptions &options = {});
}  // namespace ompl_mcoa::worlds::grid
