#pragma once
/// \file Threats.h
/// \brief The world's vertical cylinders (threats) in FCL, with an exact analytic validator.
///
/// Every cylinder is an fcl::Cylinderd (radius R + inflation, the inflation being the drone
/// radius; height = its z range grown by the inflation, an infinite range clipped to the
/// world's z limits) registered in an fcl::DynamicAABBTreeCollisionManagerd. FCL is the
/// BROADPHASE: a query box around the segment returns the few cylinders whose AABBs it meets,
/// so thousands of threats stay cheap. The NARROWPHASE is exact and analytic, not FCL's GJK on
/// cylinders (FCL 0.7 tests capsule-cylinder pairs by GJK/libccd, which is approximate and has
/// known defects): a segment collides with a cylinder when the part of it inside the grown z
/// range comes closer than R + inflation in x-y to the axis (strictly; touching is free).
/// fclSegmentCollides() runs FCL's own capsule-cylinder test for the cross-check in the tests.
///
/// The inflated solid is the cylinder of radius R + r and z range [zmin - r, zmax + r]: it
/// contains the true Minkowski sum with the drone's ball (rounded edges) and equals it for the
/// paper's infinite cylinders, so the validator is exact there and conservative by at most r at
/// the rim of a finite cylinder.

#include <array>
#include <functional>
#include <memory>
#include <vector>

#include "ompl_mcoa/worlds/uav/World.h"

namespace fcl
{
    template <typename S>
    class CollisionObject;
    template <typename S>
    class BroadPhaseCollisionManager;
}  // namespace fcl

namespace ompl_mcoa::worlds::uav
{
    using Point3 = std::array<double, 3>;

    class ThreatField
    {
    public:
        /// zlo/zhi bound the world's altitudes: infinite cylinders become FCL cylinders spanning
        /// them. Throws std::invalid_argument on a negative radius or inflation.
        ThreatField(std::vector<Cylinder> cylinders, double inflation, double zlo, double zhi);
        ~ThreatField();
        ThreatField(const ThreatField &) = delete;
        ThreatField &operator=(const ThreatField &) = delete;

        const std::vector<Cylinder> &cylinders() const
        {
            return cyl_;
        }
        double inflation() const
        {
            return inflation_;
        }
        std::size_t size() const
        {
            return cyl_.size();
        }

        /// Exact: the point lies in no inflated cylinder.
        bool pointClear(const Point3 &p) const;
        /// True when every inflated cylinder stays farther than a small margin (1e-9 + 1e-12 of
        /// the coordinates' size) from the segment p-q, in z or in x-y: then pointClear() holds
        /// at every point within rounding error of the segment (the samples of a straight
        /// motion between p and q), exactly. False says nothing. For testing many points at once.
        bool clearAround(const Point3 &p, const Point3 &q) const;
        /// Exact: the closed segment a-b meets no inflated cylinder (FCL broadphase + analytic).
        bool segmentClear(const Point3 &a, const Point3 &b) const;
        /// The smallest t in [0, 1] at which a + t(b - a) enters an inflated cylinder, or a value
        /// > 1 when the segment is clear.
        double firstContact(const Point3 &a, const Point3 &b) const;
        /// x-y gap to the nearest inflated cylinder whose z range contains p's z (negative
        /// inside), +infinity when none does. Linear in the number of threats.
        double clearance(const Point3 &p) const;

        /// Indices of the cylinders whose AABB (grown by `margin` in x-y) meets the segment's
        /// box: the broadphase answer. Allocates; for objectives and tests.
        std::vector<std::size_t> candidates(const Point3 &a, const Point3 &b, double margin) const;
        /// Same answer without allocating: f(index) for each candidate (in no particular
        /// order); f returns true to stop.
        void forEachCandidate(const Point3 &a, const Point3 &b, double margin,
                              const std::function<bool(std::size_t)> &f) const;

        /// FCL's own narrowphase: a capsule of radius `inflation` around the segment against the
        /// un-inflated cylinder i (fcl::collide, GJK). For the cross-check only.
        bool fclSegmentCollides(std::size_t i, const Point3 &a, const Point3 &b) const;

        /// Exact analytic test of the segment against cylinder i (inflated).
        bool segmentHits(std::size_t i, const Point3 &a, const Point3 &b) const;

        /// Up to this many threats the broadphase is a linear scan over the cylinders' boxes
        /// (cheaper than FCL's tree traversal for a handful); above it, FCL's DynamicAABBTree.
        /// Both give the same candidates to the exact test, hence the same answers.
        std::size_t linearScanLimit() const
        {
            return linearLimit_;
        }
        void setLinearScanLimit(std::size_t n)
        {
            linearLimit_ = n;
        }

    private:
        template <typename F>
        void forCandidates(const Point3 &a, const Point3 &b, double margin, F &&f) const;

        std::vector<Cylinder> cyl_;
        double inflation_, zlo_, zhi_;
        std::size_t linearLimit_{128};
        struct Box
        {
            double x0, x1, y0, y1, z0, z1;
        };
        std::vector<Box> boxes_;  ///< the inflated cylinders' AABBs (linear scan)
        std::vector<std::unique_ptr<fcl::CollisionObject<double>>> objects_;
        std::unique_ptr<fcl::BroadPhaseCollisionManager<double>> manager_;
    };

    /// x-y distance from the axis (cx, cy) to the segment a-b projected on the x-y plane
    /// (the analytic oracle; exact closest-point formula).
    double axisSegmentDistance(double cx, double cy, const Point3 &a, const Point3 &b);
}  // namespace ompl_mcoa::worlds::uav
