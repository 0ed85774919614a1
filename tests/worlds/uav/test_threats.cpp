// FCL threats: the exact validator and FCL's own capsule-cylinder test against the analytic
// oracle (x-y distance from the axis to the segment), and validity near a cylinder's wall.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "ompl_mcoa/worlds/uav/Threats.h"

using namespace ompl_mcoa::worlds::uav;

namespace
{
    /// The oracle, written independently of the library: closest point of the projected
    /// segment to the axis by sampling-free projection.
    double oracleDistance(double cx, double cy, const Point3 &a, const Point3 &b)
    {
        const double dx = b[0] - a[0], dy = b[1] - a[1];
        const double L2 = dx * dx + dy * dy;
        double t = L2 > 0 ? ((cx - a[0]) * dx + (cy - a[1]) * dy) / L2 : 0.0;
        t = t < 0 ? 0 : (t > 1 ? 1 : t);
        const double px = a[0] + t * dx - cx, py = a[1] + t * dy - cy;
        return std::sqrt(px * px + py * py);
    }
}  // namespace

// 10,000 random segment / infinite-cylinder pairs. The inflated cylinder of an infinite
// threat is exactly the set of segments whose x-y distance to the axis is < R + r, so the
// validator must agree with the oracle on every pair. FCL's GJK capsule-cylinder test is
// compared too, away from a thin shell around the boundary where GJK's tolerance decides.
TEST(UavThreats, ExactAndFclAgreeWithAnalyticOracle)
{
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> U(0, 100), Rd(1, 20), Zd(0, 100);
    const int pairs = 10000;
    int exactMismatch = 0, broadMismatch = 0, fclMismatch = 0, fclCompared = 0, hits = 0;
    for (int k = 0; k < pairs; ++k)
    {
        const double inflation = 1.0;
        Cylinder c{U(rng), U(rng), Rd(rng)};
        ThreatField field({c}, inflation, 0, 100);
        Point3 a{U(rng), U(rng), Zd(rng)}, b{U(rng), U(rng), Zd(rng)};
        if (k % 10 == 0)
            b = a;  // some zero-length segments (a point)
        const double d = oracleDistance(c.x, c.y, a, b);
        const bool oracleHit = d < c.radius + inflation;
        hits += oracleHit;
        exactMismatch += field.segmentHits(0, a, b) != oracleHit;
        broadMismatch += field.segmentClear(a, b) == oracleHit;
        if (std::fabs(d - (c.radius + inflation)) > 1e-3)
        {
            ++fclCompared;
            fclMismatch += field.fclSegmentCollides(0, a, b) != oracleHit;
        }
    }
    EXPECT_GT(hits, pairs / 10);
    EXPECT_LT(hits, pairs * 9 / 10);
    EXPECT_EQ(exactMismatch, 0);
    EXPECT_EQ(broadMismatch, 0);
    EXPECT_GT(fclCompared, pairs * 9 / 10);
    RecordProperty("fcl_mismatches", fclMismatch);
    std::printf("FCL capsule-cylinder vs oracle: %d mismatches in %d pairs away from the boundary\n", fclMismatch,
                fclCompared);
    EXPECT_EQ(fclMismatch, 0);
}

// Segments built to pass at R + r +- eps from the axis: the exact validator gets every one
// right; FCL's GJK (libccd) is only as good as its tolerance, so its misses are counted and
// reported (none on FCL 0.7.0 here, down to 1e-6). The validator stays analytic anyway (exact
// by construction and cheaper); FCL is the broadphase and this cross-check.
TEST(UavThreats, NearTheWall)
{
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> U(0, 1), Rd(1, 20);
    for (double eps : {1e-1, 1e-3, 1e-6})
    {
        int exactWrong = 0, fclWrong = 0;
        const int n = 1000;
        for (int k = 0; k < n; ++k)
        {
            Cylinder c{50, 50, Rd(rng)};
            ThreatField field({c}, 1.0, 0, 100);
            const double th = 2 * M_PI * U(rng);
            const bool inside = k % 2 == 0;
            const double d = c.radius + 1.0 + (inside ? -eps : eps);
            // Tangent line at distance d, direction perpendicular to (cos th, sin th).
            const double fx = c.x + d * std::cos(th), fy = c.y + d * std::sin(th);
            const double ux = -std::sin(th), uy = std::cos(th);
            const double s0 = -10 - 30 * U(rng), s1 = 10 + 30 * U(rng);
            Point3 a{fx + s0 * ux, fy + s0 * uy, 20 + 60 * U(rng)}, b{fx + s1 * ux, fy + s1 * uy, 20 + 60 * U(rng)};
            exactWrong += field.segmentHits(0, a, b) != inside;
            exactWrong += field.segmentClear(a, b) == inside;
            fclWrong += field.fclSegmentCollides(0, a, b) != inside;
        }
        std::printf("eps %g: exact wrong %d / %d, FCL wrong %d / %d\n", eps, exactWrong, 2 * n, fclWrong, n);
        EXPECT_EQ(exactWrong, 0) << "eps " << eps;
        if (eps >= 1e-3)  // FCL 0.7 agreed at 1e-6 too on this machine; only reported there
        {
            EXPECT_EQ(fclWrong, 0) << "eps " << eps;
        }
    }
}

TEST(UavThreats, PointsAndFiniteZRange)
{
    // Cylinder at (0,0), R 10, z in [50, 80], drone radius 1: inflated to R 11, z [49, 81].
    ThreatField f({{0, 0, 10, 50, 80}}, 1.0, 0, 200);
    EXPECT_FALSE(f.pointClear({10.999, 0, 60}));
    EXPECT_TRUE(f.pointClear({11.001, 0, 60}));
    EXPECT_FALSE(f.pointClear({0, 0, 49.001}));
    EXPECT_TRUE(f.pointClear({0, 0, 48.999}));
    EXPECT_TRUE(f.pointClear({0, 0, 81.001}));
    EXPECT_NEAR(f.clearance({20, 0, 60}), 9, 1e-12);
    EXPECT_TRUE(std::isinf(f.clearance({20, 0, 100})));
    // Over the top: a segment at z 85 crosses the axis but stays above the grown range.
    EXPECT_TRUE(f.segmentClear({-50, 0, 85}, {50, 0, 85}));
    EXPECT_FALSE(f.segmentClear({-50, 0, 85}, {50, 0, 60}));
    // First contact of a horizontal pass through the middle: enters at x = -11.
    EXPECT_NEAR(f.firstContact({-50, 0, 60}, {50, 0, 60}), 39.0 / 100.0, 1e-12);
    EXPECT_GT(f.firstContact({-50, 20, 60}, {50, 20, 60}), 1.0);
    EXPECT_THROW(ThreatField({{0, 0, -1}}, 1.0, 0, 10), std::invalid_argument);
}

TEST(UavThreats, BroadphaseFindsOnlyNearCylinders)
{
    std::vector<Cylinder> cs;
    for (int i = 0; i < 100; ++i)
        for (int j = 0; j < 100; ++j)
            cs.push_back({10.0 * i + 5, 10.0 * j + 5, 1});
    ThreatField f(cs, 0.5, 0, 100);
    const auto near = f.candidates({0, 0, 10}, {20, 0, 10}, 0);
    // AABBs of x-centres 5 and 15 (radius 1.5), y-centre 5 only reaches y 3.5 > 0: none.
    EXPECT_TRUE(near.empty());
    const auto row = f.candidates({0, 5, 10}, {30, 5, 10}, 0);
    EXPECT_EQ(row.size(), 3u);
    EXPECT_FALSE(f.segmentClear({0, 5, 10}, {30, 5, 10}));
    EXPECT_TRUE(f.segmentClear({0, 0, 10}, {1000, 0, 10}));
}

TEST(UavThreats, LinearScanAndFclTreeAgree)
{
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> U(0, 1000), Rd(5, 60), Zd(0, 300);
    std::vector<Cylinder> cs;
    for (int i = 0; i < 100; ++i)
    {
        Cylinder c{U(rng), U(rng), Rd(rng)};
        if (i % 3 == 0)
            c.zmin = Zd(rng), c.zmax = c.zmin + 50;
        cs.push_back(c);
    }
    ThreatField linear(cs, 1.0, 0, 400), tree(cs, 1.0, 0, 400);
    linear.setLinearScanLimit(1000);
    tree.setLinearScanLimit(0);
    int hits = 0;
    for (int k = 0; k < 2000; ++k)
    {
        Point3 a{U(rng), U(rng), Zd(rng)}, b{U(rng), U(rng), Zd(rng)};
        const bool l = linear.segmentClear(a, b);
        hits += !l;
        ASSERT_EQ(l, tree.segmentClear(a, b)) << k;
        ASSERT_EQ(linear.firstContact(a, b), tree.firstContact(a, b)) << k;
        bool any = false;
        for (std::size_t i = 0; i < cs.size(); ++i)
            any = any || linear.segmentHits(i, a, b);
        ASSERT_EQ(any, !l) << k;
        ASSERT_EQ(linear.candidates(a, b, 10), tree.candidates(a, b, 10)) << k;
    }
    EXPECT_GT(hits, 100);
}
