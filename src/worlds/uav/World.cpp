#include "ompl_mcoa/worlds/uav/World.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace ompl_mcoa::worlds::uav
{
    World World::paper()
    {
        World w;
        w.name = "uav";
        w.terrainSource = TerrainSource{"peaks", "", 30.0, 0.0};
        w.terrain = Terrain::paperPeaks();
        // (x, y, R): the reference's CreateModel.m; its threat 9 has R = 50 (the paper's table
        // prints 90).
        w.threats = {{400, 500, 30}, {700, 150, 50}, {550, 450, 40}, {350, 100, 50}, {400, 650, 30},
                     {800, 800, 30}, {750, 350, 70}, {150, 350, 60}, {920, 600, 50}, {920, 200, 50}};
        return w;
    }

    namespace
    {
        [[noreturn]] void bad(const std::string &field, const std::string &what)
        {
            throw std::invalid_argument(field + ": " + what);
        }
        void finite(const std::string &field, double v)
        {
            if (!std::isfinite(v))
                bad(field, "must be a finite number");
        }
        /// A start or goal: inside the bounds, above the terrain by its clearance, below the
        /// ceiling, outside every (inflated) threat.
        void checkEndpoint(const World &w, const char *f, const std::array<double, 3> &p)
        {
            for (double v : p)
                finite(f, v);
            if (p[0] < w.xmin || p[0] > w.xmax || p[1] < w.ymin || p[1] > w.ymax)
                bad(f, "lies outside the map bounds");
            const double h = w.terrain->height(p[0], p[1]);
            const double zabs = p[2] + h;
            if (p[2] < w.terrainClearance)
            {
                std::ostringstream s;
                s << "lies under the terrain (altitude above ground " << p[2] << " < clearance " << w.terrainClearance
                  << ")";
                bad(f, s.str());
            }
            if (zabs > w.zCeiling())
            {
                // Above the state space's top (the highest terrain point plus altitude.max): no
                // state there is valid, so a planner could only report no solution.
                std::ostringstream s;
                s << "lies above the world's ceiling (absolute altitude " << zabs << " > " << w.zCeiling()
                  << ", the highest terrain point plus altitude.max)";
                bad(f, s.str());
            }
            for (std::size_t i = 0; i < w.threats.size(); ++i)
            {
                const auto &c = w.threats[i];
                const double d = std::hypot(p[0] - c.x, p[1] - c.y);
                if (d < c.radius + w.droneRadius && zabs >= c.zmin - w.droneRadius && zabs <= c.zmax + w.droneRadius)
                    bad(f, "lies inside threat " + std::to_string(i) + " (inflated by the drone radius)");
            }
        }
    }  // namespace

    void World::validate() const
    {
        for (auto [f, v] : {std::pair{"bounds.x", xmin}, {"bounds.x", xmax}, {"bounds.y", ymin}, {"bounds.y", ymax}})
            finite(f, v);
        if (!(xmax > xmin))
            bad("bounds.x", "needs min < max");
        if (!(ymax > ymin))
            bad("bounds.y", "needs min < max");
        if (!terrain)
            bad("terrain", "missing");
        finite("altitude.min", altitudeMin);
        finite("altitude.max", altitudeMax);
        if (!(altitudeMax >= altitudeMin))
            bad("altitude", "needs min <= max");
        finite("drone_radius", droneRadius);
        if (droneRadius < 0)
            bad("drone_radius", "must be >= 0");
        finite("danger_margin", dangerMargin);
        if (dangerMargin < 0)
            bad("danger_margin", "must be >= 0");
        finite("terrain_clearance", terrainClearance);
        if (terrainClearance < 0)
            bad("terrain_clearance", "must be >= 0");
        for (auto [f, v] : {std::pair{"weights.length", weights.length},
                            {"weights.threat", weights.threat},
                            {"weights.altitude", weights.altitude},
                            {"weights.smoothness", weights.smoothness}})
        {
            finite(f, v);
            if (v < 0)
                bad(f, "must be >= 0");
        }
        if (waypoints < 1 || waypoints > 64)
            bad("waypoints", "must be in 1..64");
        if (uavs < 1)
            bad("uavs", "must be >= 1");
        for (std::size_t i = 0; i < threats.size(); ++i)
        {
            const auto &c = threats[i];
            const std::string f = "threats[" + std::to_string(i) + "]";
            finite(f + ".x", c.x);
            finite(f + ".y", c.y);
            finite(f + ".radius", c.radius);
            if (c.radius < 0)
                bad(f + ".radius", "must be >= 0 (got " + std::to_string(c.radius) + ")");
            if (std::isnan(c.zmin) || std::isnan(c.zmax) || !(c.zmax >= c.zmin))
                bad(f + ".z", "needs min <= max");
        }
        checkEndpoint(*this, "start", start);
        checkEndpoint(*this, "goal", goal);
    }
}  // namespace ompl_mcoa::worlds::uav
