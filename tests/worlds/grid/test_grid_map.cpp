/// MovingAI and image map readers: contents, orientation and error messages.

#include <gtest/gtest.h>

#include <sstream>

#include "ompl_mcoa/worlds/grid/GridMap.h"

using namespace ompl_mcoa::worlds::grid;

namespace
{
    const std::string kData = OMPL_MCOA_TEST_DATA_DIR;

    // Expects readMap(file) to throw std::runtime_error whose message holds all of `parts`.
    void expectError(const std::string &file, const std::vector<std::string> &parts)
    {
        try
        {
            (void)readMap(kData + "/" + file);
            ADD_FAILURE() << file << ": no error";
        }
        catch (const std::runtime_error &e)
        {
            const std::string msg = e.what();
            for (const auto &p : parts)
                EXPECT_NE(msg.find(p), std::string::npos) << "message \"" << msg << "\" lacks \"" << p << "\"";
        }
    }
}  // namespace

TEST(GridMap, ReadsAMovingAIMapRowsFromTheTop)
{
    const GridMap m = readMap(kData + "/small.map");
    EXPECT_EQ(m.width(), 4);
    EXPECT_EQ(m.height(), 3);
    EXPECT_TRUE(m.blocked(1, 1));   // '@'
    EXPECT_TRUE(m.blocked(2, 1));   // 'T' is blocked by default
    EXPECT_FALSE(m.blocked(2, 2));  // 'G' is free
    EXPECT_FALSE(m.blocked(0, 0));
    EXPECT_TRUE(m.blocked(-1, 0));  // outside
    EXPECT_TRUE(m.blocked(4, 0));
    EXPECT_EQ(m.firstRowLine(), 5);
    EXPECT_EQ(m.freeCount(), 10u);
    EXPECT_EQ(m.rows(), (std::vector<std::string>{"....", ".@@.", "...."}));
}

TEST(GridMap, PassableOptionFreesTrees)
{
    MapReadOptions o;
    o.passable = ".GT";
    const GridMap m = readMap(kData + "/small.map", o);
    EXPECT_FALSE(m.blocked(2, 1));
    EXPECT_TRUE(m.blocked(1, 1));
    o.passable = ".x";
    EXPECT_THROW(readMap(kData + "/small.map", o), std::invalid_argument);
}

TEST(GridMap, MalformedMapsNameFileLineAndProblem)
{
    expectError("bad-type.map", {"bad-type.map:1:", "type octile"});
    expectError("bad-height.map", {"bad-height.map:2:", "height"});
    expectError("short.map", {"short.map:7:", "wrong row count", "height 3"});
    expectError("long.map", {"long.map:7:", "wrong row count"});
    expectError("wide-row.map", {"wide-row.map:6:", "wrong width", "5 cells", "width 4"});
    expectError("bad-char.map", {"bad-char.map:6:", "unknown character 'x'", "column 3"});
    expectError("does-not-exist.map", {"does-not-exist.map", "cannot open"});
    EXPECT_THROW(readMap(kData + "/small.txt"), std::invalid_argument);
}

TEST(GridMap, ParsesFromAStreamWithCRLF)
{
    std::istringstream in("type octile\r\nheight 1\r\nwidth 2\r\nmap\r\n.@\r\n");
    const GridMap m = parseMovingAIMap(in, "crlf");
    EXPECT_FALSE(m.blocked(0, 0));
    EXPECT_TRUE(m.blocked(1, 0));
}

TEST(GridMap, ReadsPPMAndPGM)
{
    for (const char *file : {"small.ppm", "small.pgm"})
    {
        const GridMap m = readMap(kData + "/" + file);
        ASSERT_EQ(m.width(), 4) << file;
        ASSERT_EQ(m.height(), 3) << file;
        EXPECT_TRUE(m.blocked(1, 1)) << file;   // 0 (black)
        EXPECT_TRUE(m.blocked(2, 1)) << file;   // 100 < 128
        EXPECT_FALSE(m.blocked(2, 2)) << file;  // 200
        EXPECT_FALSE(m.blocked(0, 0)) << file;
        MapReadOptions o;
        o.threshold = 90;
        EXPECT_FALSE(readMap(kData + "/" + file, o).blocked(2, 1)) << file;
        o.threshold = 220;
        EXPECT_TRUE(readMap(kData + "/" + file, o).blocked(2, 2)) << file;
    }
}

TEST(GridMap, ThePaperMapsLoad)
{
    for (int n : {20, 40, 60})
    {
        const GridMap m = readMap(std::string(OMPL_MCOA_DATA_DIR) + "/maps/mcoa-" + std::to_string(n) + "x" +
                                  std::to_string(n) + ".map");
        EXPECT_EQ(m.width(), n);
        EXPECT_EQ(m.height(), n);
        EXPECT_FALSE(m.blocked(0, n - 1));  // start: bottom-left
        EXPECT_FALSE(m.blocked(n - 1, 0));  // goal: top-right
        EXPECT_LT(m.freeCount(), static_cast<std::size_t>(n * n));
    }
}
