#pragma once
/// \file World.h
/// \brief The UAV world as data: map bounds, terrain, cylindrical threats, start and goal,
/// altitude band, drone size and the cost weights. World::paper() is the paper's Experiment 1
/// (every constant of ../shared/docs/mcoa-reference.md section 2, named as the paper names it);
/// data/worlds/paper-uav.yaml holds the same world as a file.

#include <array>
#include <limits>
#include <string>
#include <vector>

#include "ompl_mcoa/worlds/uav/Terrain.h"

namespace ompl_mcoa::worlds::uav
{
    /// A vertical cylinder (threat). zmin/zmax are absolute altitudes (above the terrain's zero
    /// level); the default is an infinite cylinder, as in the paper.
    struct Cylinder
    {
        double x{0}, y{0}, radius{0};
        double zmin{-std::numeric_limits<double>::infinity()};
        double zmax{std::numeric_limits<double>::infinity()};
    };

    /// Weights of cost = length*J1 + threat*J2 + altitude*J3 + smoothness*J4 (paper: 5/1/10/1).
    struct Weights
    {
        double length{5}, threat{1}, altitude{10}, smoothness{1};
    };

    /// Where the terrain came from (for describe() and plots).
    struct TerrainSource
    {
        std::string kind{"peaks"};  ///< "peaks", "image" or "flat"
        std::string path;           ///< image file
        double scale{1};            ///< image: height of the brightest pixel; peaks: the factor 30
        double height{0};           ///< flat
    };

    struct World
    {
        std::string name{"uav"};
        double xmin{1}, xmax{1000}, ymin{1}, ymax{1000};  ///< map bounds (paper: 1..1000)
        TerrainSource terrainSource;
        TerrainPtr terrain;  ///< never null in a valid world
        std::vector<Cylinder> threats;
        /// Start and goal; z is the altitude ABOVE THE TERRAIN (as in the paper's model).
        std::array<double, 3> start{{50, 150, 50}}, goal{{900, 720, 150}};
        double altitudeMin{100}, altitudeMax{200};  ///< relative altitude band (zmin, zmax)
        double droneRadius{1};                      ///< "drone size" of the paper
        double dangerMargin{10};                    ///< danger band width beyond R + drone (10 x drone)
        double terrainClearance{1};                 ///< OMPL validity: z_abs >= H + clearance
        Weights weights;
        double jInf{1e7};       ///< the reference's finite "infinite" cost
        double turnMax{45};     ///< degrees
        double climbMax{45};    ///< degrees
        unsigned waypoints{8};  ///< free waypoints per UAV (paper's encoding)
        unsigned uavs{5};       ///< UAVs optimised jointly by the paper's cost
        /// Whole-path terms added to the J1..J4 cost (docs/objectives.md: a spec such as
        /// "turn/limit=45/leg=60/horizontal/weight=20+climb/limit=15/hard"); empty: none.
        std::string pathObjective;

        /// The paper's world (Exp1 as coded): the 10 threats with threat 9 at radius 50 and
        /// the start (50, 150, 50) of the code and figures.
        static World paper();

        /// Absolute altitude of a point whose z is relative to the terrain (bilinear height).
        double absoluteZ(double x, double y, double zrel) const
        {
            return zrel + terrain->height(x, y);
        }

        /// Upper bound of the OMPL state space's z: highest terrain + altitudeMax.
        double zCeiling() const
        {
            return terrain->maxHeight() + altitudeMax;
        }

        /// Throws std::invalid_argument naming the first inconsistent field (field names as
        /// in the world file: "threats[3].radius", "start", ...).
        void validate() const;
    };
}  // namespace ompl_mcoa::worlds::uav
