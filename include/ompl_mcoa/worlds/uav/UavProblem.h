#pragma once
/// \file UavProblem.h
/// \brief The UAV world as an OMPL problem: a RealVectorStateSpace(3) over the map, its
/// validity checker, an exact motion validator and the J1..J4 objectives.
///
/// States are (x, y, z) with z the ABSOLUTE altitude (above the terrain's zero level); the
/// space's bounds are the map in x-y and [min(0, lowest terrain), highest terrain +
/// altitudeMax] in z. The terrain is queried bilinearly here (Terrain::height), while the
/// paper's cost uses the reference's nearest-cell lookup.
///
/// A state is valid when it lies inside the bounds, at least terrainClearance above the
/// terrain, and outside every threat inflated by the drone radius (ThreatField). A motion is
/// valid when its end state is valid, it meets no inflated cylinder (exact, analytic;
/// ThreatField::segmentClear), and every point of it is at least terrainClearance above the
/// bilinear terrain (exact: Terrain::segmentAbove, on pieces of at most `terrainResolution` in
/// x-y, by default half the terrain's grid spacing, so that the terrain's bounds can decide
/// runs of pieces at once).

#include <functional>
#include <memory>
#include <vector>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>

#include "ompl_mcoa/planners/PathCostObjective.h"
#include "ompl_mcoa/planners/SegmentSampler.h"
#include "ompl_mcoa/worlds/uav/Threats.h"
#include "ompl_mcoa/worlds/uav/World.h"

namespace ompl_mcoa::worlds::uav
{
    /// The immutable data every OMPL object of one UAV problem shares.
    struct UavModel
    {
        explicit UavModel(World w, double terrainResolution = 0);
        World world;
        double zlo, zhi;                             ///< state-space z bounds
        double terrainResolution;                    ///< x-y length of a motion's pieces (firstTerrainFailure)
        std::shared_ptr<const ThreatField> threats;  ///< inflated by world.droneRadius

        /// Terrain part of validity at one point: z >= H(x, y) + clearance.
        bool aboveTerrain(double x, double y, double z) const
        {
            return world.terrain->above(x, y, z, world.terrainClearance);  // z >= H(x, y) + clearance
        }
        /// The whole validity test of a point (bounds, terrain, threats).
        bool pointValid(const Point3 &p) const;
        /// The segment test (threats and terrain exact); the end points' bounds are not
        /// checked here.
        bool segmentValid(const Point3 &a, const Point3 &b) const;
        /// Largest t in [0, 1] such that a..a + t(b - a) passes segmentValid (approximately: the
        /// start of the first piece of at most terrainResolution that dips below the terrain's
        /// clearance, or just before the first threat contact).
        double lastValidFraction(const Point3 &a, const Point3 &b) const;
        /// a-b as n pieces [k / n, (k + 1) / n] of x-y length at most terrainResolution: the index
        /// of the first piece some point of which is less than the clearance above the terrain
        /// (n when none). Runs of pieces are decided whole where the terrain's bounds near them
        /// (Terrain::boundsOver) leave no doubt; the answer is that of Terrain::segmentAbove on
        /// every piece.
        std::size_t firstTerrainFailure(const Point3 &a, const Point3 &b, std::size_t &n) const;
        /// SegmentSampler::invalidSamples for pointValid() on states of a RealVectorStateSpace(3)
        /// (any other space: one isValid-equivalent test per sample). Runs of samples below the
        /// terrain's lower bound count whole, runs above its upper bound, inside the bounds and
        /// clear of every threat's box pass whole; the others are tested one by one.
        std::size_t invalidSamples(const ompl::base::StateSpace &space, const ompl::base::State *a,
                                   const ompl::base::State *b, std::size_t n, ompl::base::State *probe,
                                   const std::function<void()> &poll) const;
        /// The bounds test of pointValid() alone.
        bool inBounds(const Point3 &p) const
        {
            return p[0] >= world.xmin && p[0] <= world.xmax && p[1] >= world.ymin && p[1] <= world.ymax &&
                   p[2] >= zlo && p[2] <= zhi;
        }
    };
    using UavModelPtr = std::shared_ptr<const UavModel>;

    /// RealVectorStateSpace(3) with the model's bounds.
    ompl::base::StateSpacePtr makeUavStateSpace(const UavModel &model);

    Point3 toPoint(const ompl::base::State *s);

    class UavValidityChecker : public ompl::base::StateValidityChecker, public ompl_mcoa::SegmentSampler
    {
    public:
        UavValidityChecker(const ompl::base::SpaceInformationPtr &si, UavModelPtr model);
        bool isValid(const ompl::base::State *state) const override;
        /// UavModel::invalidSamples: the count the samples' isValid() would give, faster.
        std::size_t invalidSamples(const ompl::base::StateSpace &space, const ompl::base::State *a,
                                   const ompl::base::State *b, std::size_t n, ompl::base::State *probe,
                                   const std::function<void()> &poll) const override;
        /// min(height above terrain - clearance, x-y gap to the nearest inflated threat at this
        /// altitude, distance to the map's x-y edge); negative when invalid.
        double clearance(const ompl::base::State *state) const override;

    private:
        UavModelPtr model_;
    };

    class UavMotionValidator : public ompl::base::MotionValidator
    {
    public:
        UavMotionValidator(const ompl::base::SpaceInformationPtr &si, UavModelPtr model);
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override;
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                         std::pair<ompl::base::State *, double> &lastValid) const override;

    private:
        UavModelPtr model_;
    };

    /// J1..J4 of a path and the weighted total.
    struct UavCostTerms
    {
        double J1{0}, J2{0}, J3{0}, J4{0}, cost{0};
    };

    /// The UAV objective, weights w: cost = w.length J1 + w.threat J2 + w.altitude J3 +
    /// w.smoothness J4 (default 5/1/10/1, the paper's).
    ///  - J1: 3-D length of every motion (absolute altitudes).
    ///  - J2 (per motion): for each threat, with d the x-y distance from its axis to the motion
    ///    (the part of it inside the threat's z range grown by drone + danger margin): 0 if
    ///    d > R + drone + margin, jInf if d < R + drone, else R + drone + margin - d.
    ///  - J3 (per state): |altitude above terrain - (altitudeMin + altitudeMax)/2|. A motion adds
    ///    the mean of its two end states' terms, so every interior state counts once and the
    ///    start and goal count half (constants of the problem). The mean keeps motionCost
    ///    symmetric, which OMPL's RRT* (cost reuse when rewiring) and PRM* (undirected graph)
    ///    assume of an objective whose space interpolates symmetrically.
    ///  - J4 (whole path): the paper's turn / climb-angle term (geometry::smoothness) over the
    ///    path's states.
    /// motionCost() is the additive part w1 J1 + w2 J2 + w3 J3, which OMPL's
    /// optimising planners (RRT*, PRM*, InformedRRT*, BIT*) use; pathCost() (the planner layer's
    /// PathCostObjective) adds w4 J4 for planners that look at whole paths. The cost-to-go
    /// heuristic is w1 times the straight-line distance (admissible: the other terms are >= 0).
    class UavObjective : public ompl::base::OptimizationObjective, public ompl_mcoa::PathCostObjective
    {
    public:
        UavObjective(const ompl::base::SpaceInformationPtr &si, UavModelPtr model, Weights weights);

        ompl::base::Cost stateCost(const ompl::base::State *s) const override;
        ompl::base::Cost motionCost(const ompl::base::State *s1, const ompl::base::State *s2) const override;
        ompl::base::Cost motionCostHeuristic(const ompl::base::State *s1, const ompl::base::State *s2) const override;
        ompl::base::Cost pathCost(const std::vector<const ompl::base::State *> &states) const override;

        /// The terms of a path given as points (x, y, absolute z).
        UavCostTerms terms(const std::vector<Point3> &points) const;
        UavCostTerms terms(const std::vector<const ompl::base::State *> &states) const;

        /// The single terms (unweighted).
        double length(const Point3 &a, const Point3 &b) const;
        double threat(const Point3 &a, const Point3 &b) const;
        double altitude(const Point3 &p) const;
        const Weights &weights() const
        {
            return w_;
        }

    private:
        UavModelPtr model_;
        Weights w_;
    };

    /// Single-term objectives (weight 1 on one term).
    std::shared_ptr<UavObjective> makeLengthObjective(const ompl::base::SpaceInformationPtr &si, UavModelPtr m);
    std::shared_ptr<UavObjective> makeThreatObjective(const ompl::base::SpaceInformationPtr &si, UavModelPtr m);
    std::shared_ptr<UavObjective> makeAltitudeObjective(const ompl::base::SpaceInformationPtr &si, UavModelPtr m);
    std::shared_ptr<UavObjective> makeSmoothnessObjective(const ompl::base::SpaceInformationPtr &si, UavModelPtr m);
}  // namespace ompl_mcoa::worlds::uav
