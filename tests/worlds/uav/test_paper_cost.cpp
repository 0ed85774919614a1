// The paper's UAV cost (PaperCost) against hand-computed paths and against the reference
// MATLAB code's own numbers (golden vectors computed under Octave, tests/worlds/uav/data/,
// layout in data/README-golden.md).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <png.h>

#include "CsvTable.h"
#include "ompl_mcoa/worlds/uav/Geometry.h"
#include "ompl_mcoa/worlds/uav/PaperCost.h"
#include "ompl_mcoa/worlds/uav/Terrain.h"
#include "ompl_mcoa/worlds/uav/World.h"

using namespace ompl_mcoa::worlds::uav;

namespace
{
    const std::string dataDir = OMPL_MCOA_TEST_DATA_DIR;

    // 1e-9 relative, with an absolute floor of 1e-9 near zero.
    ::testing::AssertionResult close(double got, double want, const std::string &what)
    {
        const double tol = std::max(1e-9, 1e-9 * std::fabs(want));
        if (std::fabs(got - want) <= tol)
            return ::testing::AssertionSuccess();
        char buf[256];
        std::snprintf(buf, sizeof buf, "%s: got %.17g, want %.17g (diff %.3g)", what.c_str(), got, want, got - want);
        return ::testing::AssertionFailure() << buf;
    }

    /// A flat world (height 0) for hand-computed costs.
    World flatWorld(unsigned waypoints)
    {
        World w = World::paper();
        w.xmin = 0;
        w.xmax = 100;
        w.ymin = 0;
        w.ymax = 100;
        w.terrain = Terrain::flat(0.0, 0, 100, 0, 100);
        w.terrainSource = TerrainSource{"flat", "", 1, 0};
        w.threats.clear();
        w.waypoints = waypoints;
        w.uavs = 1;
        return w;
    }
}  // namespace

TEST(UavTerrain, PeaksMatchesOctaveSamples)
{
    CsvTable t(dataDir + "/terrain-samples.csv");
    ASSERT_EQ(t.rows.size(), 24u);
    const auto terrain = Terrain::paperPeaks();
    EXPECT_EQ(terrain->rows(), 1000u);
    EXPECT_EQ(terrain->cols(), 1000u);
    for (std::size_t i = 0; i < t.rows.size(); ++i)
    {
        const double x = t.num(i, "x"), y = t.num(i, "y");
        EXPECT_TRUE(close(terrain->nearest(x, y), t.num(i, "H"), "H(" + t.str(i, "x") + "," + t.str(i, "y") + ")"));
        // On grid points, the bilinear query equals the table.
        EXPECT_TRUE(close(terrain->height(x, y), t.num(i, "H"), "bilinear on grid point"));
    }
    // The documented maximum, and the start cell is H(row = y, col = x), not its transpose.
    EXPECT_NEAR(terrain->maxHeight(), 243.18567284315031, 1e-12);
    EXPECT_NEAR(terrain->nearest(50, 150), 0.091502489124612771, 1e-15);
    EXPECT_GT(std::fabs(terrain->nearest(150, 50) - 0.091502489124612771), 0.1);
    // The same shared table every time.
    EXPECT_EQ(Terrain::paperPeaks().get(), terrain.get());
}

TEST(UavTerrain, NearestLookupRoundsAndClamps)
{
    const auto T = Terrain::paperPeaks();
    // round half away from zero, then clamp to 1..1000, as the reference.
    EXPECT_EQ(T->nearest(49.5, 150.4), T->at(149, 49));
    EXPECT_EQ(T->nearest(49.49, 150.5), T->at(150, 48));
    EXPECT_EQ(T->nearest(0.2, -3.0), T->at(2, 0));  // |round(-3)| = 3
    EXPECT_EQ(T->nearest(1e6, 1e6), T->at(999, 999));
    EXPECT_EQ(T->nearest(std::nan(""), 5), T->at(4, 0));  // NaN reads index 1 (documented)
}

TEST(UavTerrain, BilinearBetweenGridPoints)
{
    std::vector<double> h{0, 10, 20, 30};  // rows y0, y1; cols x0, x1
    Terrain t(2, 2, h, 0, 0, 2, 4);        // grid points at x 0,2 and y 0,4
    EXPECT_DOUBLE_EQ(t.height(0, 0), 0);
    EXPECT_DOUBLE_EQ(t.height(2, 0), 10);
    EXPECT_DOUBLE_EQ(t.height(0, 4), 20);
    EXPECT_DOUBLE_EQ(t.height(1, 2), 15);  // centre: mean of the four
    EXPECT_DOUBLE_EQ(t.height(1, 0), 5);
    EXPECT_DOUBLE_EQ(t.height(-5, 100), 20);  // clamped to the grid
    EXPECT_THROW(Terrain(2, 2, {1, 2, 3}, 0, 0, 1, 1), std::invalid_argument);
}

// Hand-computed paper cost on flat ground (H = 0), 2 waypoints:
//   S (0,0,100) -> P1 (30,40,100) [r 50, psi 0, phi atan2(30,40): sin .6, cos .8]
//               -> P2 (30,80,100) [r 40, psi 0, phi 0] -> G (60,80,100).
// J1 = 50 + 40 + 30 = 120.  J3 = 2 * |100 - 150| = 100.
// J4: at P1 the turn between (30,40) and (0,40) is acos(0.8) = 36.87 < 45 -> 0; at P2 the
//     turn between (0,40) and (30,0) is 90 -> +90; no climbs.  J4 = 90.
// J2 (drone 1, danger 10): threat A (42,60,R 2): segment P1P2 (x = 30) at distance 12, inside
//     the band [3, 13] -> 13 - 12 = 1; S-P1: the foot lies beyond P1, |P1 - A| = 23.3 -> 0;
//     P2G at 20 -> 0.  Threat B (15,60,R 10): P1P2 at 15 -> 21 - 15 = 6; the others at 25 -> 0.
//     Threat C (20,20,R 5): S-P1 passes at |0.6*20 - 0.8*20| = 4 < 6 -> collision, 1e7.
//     J2 = 1e7 + 7, one collision.
// cost = 5*120 + (1e7 + 7) + 10*100 + 90 = 10001697.
TEST(UavPaperCost, HandComputedDetour)
{
    World w = flatWorld(2);
    w.start = {0, 0, 100};
    w.goal = {60, 80, 100};
    w.threats = {{42, 60, 2}, {15, 60, 10}, {20, 20, 5}};
    PaperCost cost(w, 1);
    ASSERT_EQ(cost.dimension(), 6u);
    const double x[6] = {50, 40, 0, 0, std::atan2(30.0, 40.0), 0};
    const auto p = cost.decode(x);
    ASSERT_EQ(p.size(), 4u);
    EXPECT_NEAR(p[1].x, 30, 1e-12);
    EXPECT_NEAR(p[1].y, 40, 1e-12);
    EXPECT_NEAR(p[2].x, 30, 1e-12);
    EXPECT_NEAR(p[2].y, 80, 1e-12);
    const PaperCostTerms t = cost.evaluateUav(x);
    EXPECT_NEAR(t.J1, 120, 1e-9);
    EXPECT_NEAR(t.J2, 1e7 + 7, 1e-6);
    EXPECT_NEAR(t.J3, 100, 1e-12);
    EXPECT_NEAR(t.J4, 90, 1e-9);
    EXPECT_EQ(t.collisions, 1u);
    EXPECT_NEAR(t.cost, 10001697, 1e-6);
    EXPECT_DOUBLE_EQ(cost.fitness(x), t.cost);
}

// Climb: S (0,0,100), step r = sqrt(500), psi = atan(2), phi = 0 -> P1 (0,10,120) (dz 20 over
// 10); then r 10, psi 0 -> P2 (0,20,120); G (0,30,120).
// J1 = sqrt(500) + 10 + 10; J3 = 2 * 30 = 60; J4: at P1 the climb angle goes 63.43 -> 0,
// a change of atan2d(2,1) = 63.434948822922 > 45; at P2 0 -> 0; no turns.
TEST(UavPaperCost, HandComputedClimb)
{
    World w = flatWorld(2);
    w.start = {0, 0, 100};
    w.goal = {0, 30, 120};
    PaperCost cost(w, 1);
    const double x[6] = {std::sqrt(500.0), 10, std::atan(2.0), 0, 0, 0};
    const PaperCostTerms t = cost.evaluateUav(x);
    EXPECT_NEAR(t.J1, std::sqrt(500.0) + 20, 1e-9);
    EXPECT_EQ(t.J2, 0);
    EXPECT_NEAR(t.J3, 60, 1e-9);
    EXPECT_NEAR(t.J4, 63.434948822922010, 1e-9);
    // Exactly 45 degrees is not penalised (strict comparison): psi = pi/4 gives 45 -> 0.
    const double y[6] = {std::sqrt(200.0), 10, std::atan(1.0), 0, 0, 0};
    w.goal = {0, 30, 110};
    PaperCost cost2(w, 1);
    EXPECT_NEAR(cost2.evaluateUav(y).J4, 0, 1e-12);
}

// The paper's world, straight start-goal line: every waypoint on the x-y line at k/9, psi = 0
// (z is lifted to the band's floor 100 at the first step and stays there). The line runs
// through threat 3 (550,450,R 40): the two segments around it pass within R + 1.
TEST(UavPaperCost, PaperWorldStraightLine)
{
    const World w = World::paper();
    PaperCost cost(w, 1);
    ASSERT_EQ(cost.dimension(), 24u);
    const double dx = 850, dy = 570, L = std::hypot(dx, dy);
    std::vector<double> x(24);
    for (int i = 0; i < 8; ++i)
    {
        x[i] = L / 9;
        x[8 + i] = 0;
        x[16 + i] = std::atan2(dx, dy);  // heading from +y
    }
    const PaperCostTerms t = cost.evaluateUav(x.data());
    // Independent J1 and J4 from the terrain table: all 10 points on one x-y line, so no
    // turns; J4 is the sum of climb-angle changes above 45 degrees (the relief of 30|peaks|).
    const auto T = Terrain::paperPeaks();
    std::vector<double> za{50 + T->nearest(50, 150)};
    for (int k = 1; k <= 9; ++k)
        za.push_back((k == 9 ? 150 : 100) + T->nearest(50 + dx * k / 9, 150 + dy * k / 9));
    double J1 = 0, J4 = 0;
    for (int k = 0; k < 9; ++k)
        J1 += std::sqrt((L / 9) * (L / 9) + (za[k + 1] - za[k]) * (za[k + 1] - za[k]));
    for (int k = 1; k <= 8; ++k)
    {
        const double c1 = std::atan2(za[k] - za[k - 1], L / 9) * 180 / M_PI;
        const double c2 = std::atan2(za[k + 1] - za[k], L / 9) * 180 / M_PI;
        if (std::fabs(c2 - c1) > 45)
            J4 += std::fabs(c2 - c1);
    }
    EXPECT_GT(J4, 0);  // this line does have steep climb changes
    EXPECT_TRUE(close(t.J1, J1, "J1"));
    EXPECT_EQ(t.collisions, 2u);
    EXPECT_GE(t.J2, 2e7);
    EXPECT_LT(t.J2, 2e7 + 10 * 90);  // band terms are at most 10 each
    EXPECT_NEAR(t.J3, 8 * 50, 1e-9);
    EXPECT_TRUE(close(t.J4, J4, "J4"));
}

TEST(UavPaperCost, BoundsAndDimension)
{
    PaperCost five(World::paper());
    EXPECT_EQ(five.dimension(), 120u);
    EXPECT_EQ(five.uavs(), 5u);
    EXPECT_NEAR(five.upperBounds()[0], 257.0748918117053, 1e-12);
    EXPECT_NEAR(five.lowerBounds()[8], -0.78539816339744828, 1e-15);
    EXPECT_NEAR(five.lowerBounds()[16], -0.19468553938394983, 1e-15);
    EXPECT_NEAR(five.upperBounds()[23], 1.3761107874109468, 1e-15);
    EXPECT_NEAR(five.upperBounds()[24 * 4 + 23], 1.3761107874109468, 1e-15);
    EXPECT_NO_THROW(five.validate());
}

namespace
{
    void checkWaypoints(const PaperCost &cost, const CsvTable &wp, bool fiveUav,
                        const std::vector<std::vector<double>> &vectors)
    {
        std::size_t checked = 0;
        for (std::size_t i = 0; i < wp.rows.size(); ++i)
        {
            const int c = static_cast<int>(wp.num(i, "case"));
            const int u = fiveUav ? static_cast<int>(wp.num(i, "uav")) - 1 : 0;
            const int k = static_cast<int>(wp.num(i, "point"));
            const auto pts = cost.decode(vectors.at(c - 1).data() + u * 24);
            const std::string where =
                "case " + std::to_string(c) + " uav " + std::to_string(u + 1) + " point " + std::to_string(k);
            EXPECT_TRUE(close(pts[k].x, wp.num(i, "x"), where + " x"));
            EXPECT_TRUE(close(pts[k].y, wp.num(i, "y"), where + " y"));
            EXPECT_TRUE(close(pts[k].zrel, wp.num(i, "z_rel"), where + " z_rel"));
            EXPECT_TRUE(close(pts[k].zabs - pts[k].zrel, wp.num(i, "H"), where + " H"));
            EXPECT_TRUE(close(pts[k].zabs, wp.num(i, "z_abs"), where + " z_abs"));
            ++checked;
        }
        EXPECT_EQ(checked, wp.rows.size());
    }
}  // namespace

namespace
{
    void goldenOneUav(PaperCostKernel kernel)
    {
        CsvTable t(dataDir + "/cases-1uav.csv");
        ASSERT_EQ(t.rows.size(), 21u);
        PaperCost cost(World::paper(), 1);
        cost.setKernel(kernel);
        std::vector<std::vector<double>> vectors;
        const char *groups[3] = {"r", "psi", "phi"};
        for (std::size_t i = 0; i < t.rows.size(); ++i)
        {
            ASSERT_EQ(static_cast<std::size_t>(t.num(i, "case")), i + 1);
            std::vector<double> x;
            for (const char *g : groups)
                for (int k = 1; k <= 8; ++k)
                    x.push_back(t.num(i, g + std::to_string(k)));
            vectors.push_back(x);
            const PaperCostTerms r = cost.evaluateUav(x.data());
            const std::string where = "case " + t.str(i, "case") + " (" + t.str(i, "label") + ")";
            EXPECT_TRUE(close(r.J1, t.num(i, "J1"), where + " J1"));
            EXPECT_TRUE(close(r.J2, t.num(i, "J2"), where + " J2"));
            EXPECT_TRUE(close(r.J3, t.num(i, "J3"), where + " J3"));
            EXPECT_TRUE(close(r.J4, t.num(i, "J4"), where + " J4"));
            EXPECT_TRUE(close(r.cost, t.num(i, "cost"), where + " cost"));
            EXPECT_TRUE(close(cost.fitness(x.data()), t.num(i, "cost"), where + " fitness"));
            EXPECT_EQ(r.collisions, static_cast<unsigned>(t.num(i, "n_collisions"))) << where;
        }
        checkWaypoints(cost, CsvTable(dataDir + "/waypoints-1uav.csv"), false, vectors);
    }
}  // namespace

// Every kernel this CPU offers (the scalar one always) against the reference's values.
TEST(UavPaperCostGolden, OneUav)
{
    for (PaperCostKernel k : {PaperCostKernel::Scalar, PaperCostKernel::Avx2, PaperCostKernel::Avx512})
        if (PaperCost::kernelAvailable(k))
        {
            SCOPED_TRACE(toString(k));
            goldenOneUav(k);
        }
}

namespace
{
    void goldenFiveUavs(PaperCostKernel kernel)
    {
        CsvTable t(dataDir + "/cases-5uav.csv");
        ASSERT_EQ(t.rows.size(), 40u);
        PaperCost cost(World::paper());
        cost.setKernel(kernel);
        std::vector<std::vector<double>> vectors;
        for (std::size_t i = 0; i < t.rows.size(); ++i)
        {
            const int c = static_cast<int>(t.num(i, "case"));
            ASSERT_EQ(static_cast<std::size_t>(c), i + 1);
            std::vector<double> x;
            for (int k = 1; k <= 120; ++k)
                x.push_back(t.num(i, "v" + std::to_string(k)));
            vectors.push_back(x);
            const std::string where = "case " + t.str(i, "case") + " (" + t.str(i, "label") + ")";
            const auto per = cost.evaluateAll(x.data());
            ASSERT_EQ(per.size(), 5u);
            // Case 32, UAV 1 (repo_BestPosition_reconstructed) sits on the J4 threshold: one climb
            // change is 45 + 1e-12 degrees in the reference (margin_J4 ~ 1e-12). A port may get
            // J4 = 0 there; then J4, the UAV's cost and the total differ by exactly that one term
            // (45.000000000000966), which is what we accept for that row and nowhere else.
            double knifeEdge = 0;
            for (int u = 0; u < 5; ++u)
            {
                const std::string pre = "u" + std::to_string(u + 1) + "_";
                const std::string wu = where + " uav " + std::to_string(u + 1);
                double wantJ4 = t.num(i, pre + "J4"), wantCost = t.num(i, pre + "cost");
                if (c == 32 && u == 0 && std::fabs(per[u].J4 - wantJ4) > 1e-9)
                {
                    EXPECT_NEAR(wantJ4 - per[u].J4, 45.000000000000966, 1e-9) << wu << ": only the knife-edge term";
                    knifeEdge = wantJ4 - per[u].J4;
                    wantJ4 -= knifeEdge;
                    wantCost -= knifeEdge;  // weight of J4 is 1
                }
                EXPECT_TRUE(close(per[u].J1, t.num(i, pre + "J1"), wu + " J1"));
                EXPECT_TRUE(close(per[u].J2, t.num(i, pre + "J2"), wu + " J2"));
                EXPECT_TRUE(close(per[u].J3, t.num(i, pre + "J3"), wu + " J3"));
                EXPECT_TRUE(close(per[u].J4, wantJ4, wu + " J4"));
                EXPECT_TRUE(close(per[u].cost, wantCost, wu + " cost"));
            }
            EXPECT_TRUE(close(cost.fitness(x.data()), t.num(i, "total") - knifeEdge, where + " total"));
            EXPECT_EQ(cost.evaluate(x.data()).collisions, static_cast<unsigned>(t.num(i, "n_collisions"))) << where;
        }
        checkWaypoints(cost, CsvTable(dataDir + "/waypoints-5uav.csv"), true, vectors);
    }
}  // namespace

// Every kernel this CPU offers (the scalar one always) against the reference's values.
TEST(UavPaperCostGolden, FiveUavs)
{
    for (PaperCostKernel k : {PaperCostKernel::Scalar, PaperCostKernel::Avx2, PaperCostKernel::Avx512})
        if (PaperCost::kernelAvailable(k))
        {
            SCOPED_TRACE(toString(k));
            goldenFiveUavs(k);
        }
}

TEST(UavTerrain, BlockMaximumBoundsTheSurface)
{
    const auto T = Terrain::paperPeaks();
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> U(-20, 1020), S(0, 40);
    for (int k = 0; k < 3000; ++k)
    {
        const double x0 = U(rng), y0 = U(rng), x1 = x0 + S(rng), y1 = y0 + S(rng);
        const double m = T->maxOver(x0, x1, y0, y1);
        double seen = -1;
        for (int i = 0; i <= 10; ++i)
            for (int j = 0; j <= 10; ++j)
                seen = std::max(seen, T->height(x0 + (x1 - x0) * i / 10, y0 + (y1 - y0) * j / 10));
        ASSERT_GE(m, seen) << x0 << " " << y0;
    }
    EXPECT_EQ(T->maxOver(-1e9, 1e9, -1e9, 1e9), T->maxHeight());
    EXPECT_EQ(T->maxOver(499, 499, 764, 764), T->maxHeight());
}

// Above 64 threats the cost buckets the threats; the terms must equal the plain sum over every
// (threat, segment) pair, computed here independently.
TEST(UavPaperCost, ManyThreatsBucketsMatchEveryPair)
{
    World w = World::paper();
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> U(-50, 1050), R(1, 40);
    for (int i = 0; i < 500; ++i)
        w.threats.push_back({U(rng), U(rng), R(rng)});
    PaperCost cost(w, 1);
    std::uniform_real_distribution<double> V(0, 1);
    for (int k = 0; k < 200; ++k)
    {
        std::vector<double> x(24);
        for (std::size_t d = 0; d < 24; ++d)
            x[d] = cost.lowerBounds()[d] + V(rng) * (cost.upperBounds()[d] - cost.lowerBounds()[d]);
        const auto p = cost.decode(x.data());
        double J2 = 0;
        unsigned coll = 0;
        for (const auto &c : w.threats)
            for (std::size_t j = 0; j + 1 < p.size(); ++j)
            {
                const double d = geometry::pointSegmentDistance(c.x, c.y, p[j].x, p[j].y, p[j + 1].x, p[j + 1].y);
                if (d < c.radius + 1)
                    J2 += 1e7, ++coll;
                else if (d <= c.radius + 11)
                    J2 += c.radius + 11 - d;
            }
        const auto t = cost.evaluateUav(x.data());
        ASSERT_EQ(t.collisions, coll) << k;
        ASSERT_NEAR(t.J2, J2, 1e-9 * std::max(1.0, J2)) << k;
    }
}

// PNG height maps through libpng: an 8-bit and a 16-bit grey image (written with libpng's
// simplified API); the top image row is the map's largest y.
TEST(UavTerrain, PngHeightMaps)
{
    const std::string dir = ::testing::TempDir();
    {
        png_image img{};
        img.version = PNG_IMAGE_VERSION;
        img.width = 2;
        img.height = 2;
        img.format = PNG_FORMAT_GRAY;
        const unsigned char px[4] = {255, 0, 0, 51};  // top row: 255 0; bottom row: 0 51
        ASSERT_TRUE(png_image_write_to_file(&img, (dir + "/hm8.png").c_str(), 0, px, 0, nullptr));
    }
    auto T = Terrain::fromImage(dir + "/hm8.png", 100, 0, 1, 0, 1);
    EXPECT_DOUBLE_EQ(T->height(0, 1), 100);  // top-left pixel at (xmin, ymax)
    EXPECT_DOUBLE_EQ(T->height(1, 0), 20);   // bottom-right: 51/255 * 100
    EXPECT_DOUBLE_EQ(T->height(1, 1), 0);
    {
        png_image img{};
        img.version = PNG_IMAGE_VERSION;
        img.width = 2;
        img.height = 1 + 1;
        img.format = PNG_FORMAT_LINEAR_Y;
        const png_uint_16 px[4] = {65535, 0, 0, 13107};
        ASSERT_TRUE(png_image_write_to_file(&img, (dir + "/hm16.png").c_str(), 0, px, 0, nullptr));
    }
    T = Terrain::fromImage(dir + "/hm16.png", 100, 0, 1, 0, 1);
    EXPECT_NEAR(T->height(0, 1), 100, 1e-9);
    EXPECT_NEAR(T->height(1, 0), 20, 1e-9);
    EXPECT_THROW(Terrain::fromImage(dir + "/hm8.gif", 1, 0, 1, 0, 1), std::runtime_error);
}
