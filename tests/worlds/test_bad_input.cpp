// Bad input files: every case of docs/bad-input.md for maps, images, .scen and world files is
// refused with "FILE:LINE: FIELD: problem" (LINE where the format has lines) and the accepted
// range or limit, and sizes are refused before anything is allocated.
#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include <png.h>

#include "ompl_mcoa/worlds/Image.h"
#include "ompl_mcoa/worlds/grid/GridMap.h"
#include "ompl_mcoa/programs/Scen.h"  // the .scen harness lives with the programs
#include "ompl_mcoa/worlds/uav/Terrain.h"
#include "ompl_mcoa/worlds/uav/WorldFile.h"
#include "support/Errors.h"

using namespace ompl_mcoa::worlds;

using ompl_mcoa::test::errorOf;

namespace
{
#define EXPECT_HAS(msg, part) EXPECT_NE((msg).find(part), std::string::npos) << "message: " << (msg)

    std::string mapError(const std::string &text)
    {
        std::istringstream in(text);
        return errorOf([&] { grid::parseMovingAIMap(in, "m.map"); });
    }
    std::string pnmError(const std::string &text)
    {
        std::istringstream in(text, std::ios::binary);
        return errorOf([&] { parsePnm(in, "i.pgm"); });
    }
    std::string scenError(const std::string &line)
    {
        std::istringstream in("version 1\n" + line + "\n");
        return errorOf([&] { ompl_mcoa::programs::parseScen(in, "q.scen"); });
    }

    const std::string kWorld = R"(bounds: {x: [0, 100], y: [0, 100]}
terrain: {type: flat, height: 5}
threats:
  - {x: 50, y: 50, radius: 10}
start: [5, 5, 20]
goal: [95, 95, 20]
altitude: {min: 10, max: 30}
drone_radius: 1
)";
    std::string worldError(const std::string &text)
    {
        return errorOf([&] { uav::parseWorld(text, "w.yaml", ::testing::TempDir()); });
    }
    std::string replaced(std::string s, const std::string &a, const std::string &b)
    {
        const auto p = s.find(a);
        EXPECT_NE(p, std::string::npos) << a;
        return p == std::string::npos ? s : s.replace(p, a.size(), b);
    }
}  // namespace

// ---------------------------------------------------------------------------------------------
// MovingAI .map
TEST(BadMap, NegativeZeroNonNumericAndHugeSides)
{
    const std::string head = "type octile\n";
    EXPECT_HAS(mapError(head + "height -5\nwidth 4\nmap\n"),
               "m.map:2: bad header: height: '-5' is not a non-negative integer; accepted range [1, 65535]");
    EXPECT_HAS(mapError(head + "height 3\nwidth 0\nmap\n"),
               "m.map:3: bad header: width: '0' is outside the accepted range [1, 65535]");
    EXPECT_HAS(mapError(head + "height 3\nwidth four\nmap\n"), "m.map:3: bad header: width: 'four'");
    EXPECT_HAS(mapError(head + "height 5x\nwidth 4\nmap\n"), "m.map:2: bad header: height: '5x'");
    EXPECT_HAS(mapError(head + "height 100000\nwidth 4\nmap\n"),
               "m.map:2: bad header: height: '100000' is outside the accepted range [1, 65535]");
}

TEST(BadMap, CellCountOverTheLimitIsRefusedBeforeAllocation)
{
    // 65535 x 65535 would be 4 GiB of cells: refused at the header, with the figure.
    EXPECT_HAS(mapError("type octile\nheight 65535\nwidth 65535\nmap\n"),
               "m.map:3: map of width 65535 x height 65535 = 4294836225 cells exceeds the limit of 16777216 cells");
    EXPECT_HAS(errorOf([] { grid::randomBlockMap(5000, 5000, 0.1, 1); }), "exceeds the limit of 16777216 cells");
}

TEST(BadMap, RowsAndCharacters)
{
    const std::string head = "type octile\nheight 2\nwidth 3\nmap\n";
    EXPECT_HAS(mapError(head + "...\n"), "m.map:6: wrong row count");
    EXPECT_HAS(mapError(head + "...\n..\n"), "m.map:6: wrong width: row 1 has 2 cells, the header says width 3");
    EXPECT_HAS(mapError(head + "...\n.x.\n"), "m.map:6: unknown character 'x'");
    EXPECT_HAS(mapError(head + "...\n...\n...\n"), "m.map:7: wrong row count: more rows");
    EXPECT_HAS(mapError("type hex\n"), "m.map:1: bad header: expected \"type octile\"");
    EXPECT_HAS(mapError("type octile\nheight 2\n"), "m.map:3: unexpected end of file");
}

// ---------------------------------------------------------------------------------------------
// PGM / PPM (grid maps and height maps share the reader)
TEST(BadImage, HeaderValues)
{
    EXPECT_HAS(pnmError("GIF89a"), "i.pgm: not a PNM image");
    EXPECT_HAS(pnmError("P5\n-3 2\n255\n"),
               "i.pgm: PNM header: width: '-3' is not a non-negative integer; accepted range [1, 65535]");
    EXPECT_HAS(pnmError("P5\n3 0\n255\n"), "i.pgm: PNM header: height: '0' is outside the accepted range [1, 65535]");
    EXPECT_HAS(pnmError("P5\n3 2\n0\n"),
               "i.pgm: PNM header: maximum value: '0' is outside the accepted range [1, 65535]");
    EXPECT_HAS(pnmError("P5\n3 2\n70000\n"), "maximum value: '70000' is outside the accepted range [1, 65535]");
    EXPECT_HAS(pnmError("P5\n3x 2\n255\n"), "width: '3x'");
    EXPECT_HAS(pnmError("P6"), "i.pgm: PNM header: missing width");  // ompl::PPM looped forever here
    EXPECT_HAS(pnmError("P5\n" + std::string(100, '9')), "PNM token longer than 32 characters");
}

TEST(BadImage, PixelCountOverTheLimitIsRefusedBeforeAllocation)
{
    EXPECT_HAS(pnmError("P5\n65535 65535\n255\n"),
               "i.pgm: image of 65535 x 65535 = 4294836225 pixels exceeds the limit of 16777216 pixels");
    EXPECT_HAS(pnmError("P6 4097 4096 255\n"), "4097 x 4096 = 16781312 pixels exceeds the limit");
    // PNG: the header is read, the size checked, nothing decoded.
    const std::string path = ::testing::TempDir() + "/huge.png";
    {
        png_image img{};
        img.version = PNG_IMAGE_VERSION;
        img.width = 4100;
        img.height = 4100;
        img.format = PNG_FORMAT_GRAY;
        std::vector<unsigned char> px(std::size_t{4100} * 4100, 0);
        ASSERT_TRUE(png_image_write_to_file(&img, path.c_str(), 0, px.data(), 0, nullptr));
    }
    EXPECT_HAS(errorOf([&] { readPng(path); }), "4100 x 4100 = 16810000 pixels exceeds the limit of 16777216 pixels");
    EXPECT_HAS(errorOf([&] { grid::readMap(path); }), "exceeds the limit");
}

TEST(BadImage, SamplesAboveMaxvalAndTruncatedData)
{
    EXPECT_HAS(pnmError("P2\n2 1\n255\n0 300\n"),
               "i.pgm: pixel 1 (row 0, column 1): '300' is outside the accepted range [0, 255]");
    EXPECT_HAS(pnmError("P2\n2 1\n255\n0 -1\n"), "pixel 1 (row 0, column 1): '-1' is not a non-negative integer");
    EXPECT_HAS(pnmError("P2\n2 1\n255\n0 nan\n"), "pixel 1 (row 0, column 1): 'nan'");
    EXPECT_HAS(pnmError(std::string("P5\n2 1\n100\n\x05\xc8", 14)),
               "pixel 1 (row 0, column 1): sample 200 exceeds the image's maximum value 100");
    EXPECT_HAS(pnmError("P5\n2 2\n255\n\x01\x02"), "image data ends after 2 of 4 pixels");
    EXPECT_HAS(pnmError("P2\n2 2\n255\n1 2 3"), "image data ends after 3 of 4 pixels");
}

TEST(BadImage, ColourIsTheMeanOfTheChannelsAndSixteenBitIsBigEndian)
{
    std::istringstream p3("P3 2 1 255  30 60 90  255 255 255\n");
    const GreyImage a = parsePnm(p3, "a.ppm");
    ASSERT_EQ(a.grey.size(), 2u);
    EXPECT_EQ(a.grey[0], 60);
    EXPECT_EQ(a.grey[1], 255);
    std::istringstream p5(std::string("P5 1 1 1000\n\x03\xe7", 14), std::ios::binary);
    const GreyImage b = parsePnm(p5, "b.pgm");
    EXPECT_EQ(b.maxval, 1000u);
    EXPECT_EQ(b.grey[0], 999);
}

TEST(BadImage, HeightMapTooSmallOrUnknownType)
{
    const std::string dir = ::testing::TempDir();
    {
        std::ofstream f(dir + "/one.pgm");
        f << "P2 1 5 255 0 0 0 0 0\n";
    }
    EXPECT_HAS(errorOf([&] { uav::Terrain::fromImage(dir + "/one.pgm", 1, 0, 1, 0, 1); }),
               "image must be at least 2 x 2 pixels (got 1 x 5)");
    EXPECT_HAS(errorOf([&] { uav::Terrain::fromImage(dir + "/x.gif", 1, 0, 1, 0, 1); }),
               "unknown image type '.gif' (expected .pgm, .ppm, .pnm or .png)");
}

// ---------------------------------------------------------------------------------------------
// MovingAI .scen
TEST(BadScen, NegativeOutsideNonNumericNanAndHugeFields)
{
    const std::string ok = "0\tm.map\t4\t3\t0\t2\t3\t0\t4.2";
    std::istringstream good("version 1\n" + ok + "\n");
    EXPECT_EQ(ompl_mcoa::programs::parseScen(good, "q.scen").queries.size(), 1u);
    EXPECT_HAS(scenError("0\tm.map\t4\t3\t-1\t2\t3\t0\t4.2"),
               "q.scen:2: start-x: '-1' is not a non-negative integer; accepted range [0, 3]");
    EXPECT_HAS(scenError("0\tm.map\t4\t3\t4\t2\t3\t0\t4.2"),
               "q.scen:2: start-x: '4' is outside the accepted range [0, 3]");
    EXPECT_HAS(scenError("0\tm.map\t4\t3\t0\t2\t3\t3\t4.2"),
               "q.scen:2: goal-y: '3' is outside the accepted range [0, 2]");
    EXPECT_HAS(scenError("0\tm.map\t0\t3\t0\t2\t3\t0\t4.2"),
               "q.scen:2: width: '0' is outside the accepted range [1, 65535]");
    EXPECT_HAS(scenError("0\tm.map\t4\t99999999999\t0\t2\t3\t0\t4.2"), "q.scen:2: height: '99999999999' is outside");
    EXPECT_HAS(scenError("x\tm.map\t4\t3\t0\t2\t3\t0\t4.2"), "q.scen:2: bucket: 'x' is not a non-negative integer");
    EXPECT_HAS(scenError("0\tm.map\t4\t3\t0\t2\t3\t0\tnan"),
               "q.scen:2: optimal-length: 'nan' is not a finite decimal number; accepted range [0, 24]");
    EXPECT_HAS(scenError("0\tm.map\t4\t3\t0\t2\t3\t0\tinf"), "optimal-length: 'inf' is not a finite decimal number");
    EXPECT_HAS(scenError("0\tm.map\t4\t3\t0\t2\t3\t0\t-4"),
               "optimal-length: '-4' is outside the accepted range [0, 24]");
    EXPECT_HAS(scenError("0\tm.map\t4\t3\t0\t2\t3\t0\t1e300"), "optimal-length: '1e300' is outside");
    EXPECT_HAS(scenError("0\tm.map\t4\t3\t0\t2\t3\t0"), "q.scen:2: expected 9 fields");
    EXPECT_HAS(scenError("0\t\t4\t3\t0\t2\t3\t0\t4.2"), "q.scen:2: map: empty file name");
    std::istringstream v2("version 2\n" + ok + "\n");
    EXPECT_HAS(errorOf([&] { ompl_mcoa::programs::parseScen(v2, "q.scen"); }),
               "q.scen:1: version: unsupported scenario version");
    std::istringstream empty("version 1\n\n");
    EXPECT_HAS(errorOf([&] { ompl_mcoa::programs::parseScen(empty, "q.scen"); }), "q.scen: no queries");
}

// ---------------------------------------------------------------------------------------------
// UAV world files (YAML/JSON)
TEST(BadWorld, NegativeNanInfiniteHugeAndNonNumericValues)
{
    EXPECT_EQ(worldError(kWorld), "");
    EXPECT_HAS(worldError(replaced(kWorld, "radius: 10", "radius: -10")),
               "w.yaml:4: threats[0].radius: '-10' is outside the accepted range [0, 1e+07]");
    EXPECT_HAS(worldError(replaced(kWorld, "radius: 10", "radius: .nan")),
               "w.yaml:4: threats[0].radius: '.nan' is not a finite decimal number; accepted range [0, 1e+07]");
    EXPECT_HAS(worldError(replaced(kWorld, "radius: 10", "radius: nan")), "w.yaml:4: threats[0].radius: 'nan'");
    EXPECT_HAS(worldError(replaced(kWorld, "x: 50,", "x: .inf,")), "w.yaml:4: threats[0].x: '.inf' is not a finite");
    EXPECT_HAS(worldError(replaced(kWorld, "start: [5, 5, 20]", "start: [5, 1e300, 20]")),
               "w.yaml:5: start[1]: '1e300' is outside the accepted range [-1e+07, 1e+07]");
    EXPECT_HAS(worldError(replaced(kWorld, "drone_radius: 1", "drone_radius: one")),
               "w.yaml:8: drone_radius: 'one' is not a finite decimal number; accepted range [0, 1e+07]");
    EXPECT_HAS(worldError(replaced(kWorld, "drone_radius: 1", "drone_radius: 1m")), "w.yaml:8: drone_radius: '1m'");
    EXPECT_HAS(worldError(replaced(kWorld, "drone_radius: 1", "drone_radius: 0x10")), "w.yaml:8: drone_radius: '0x10'");
    EXPECT_HAS(worldError(kWorld + "j_inf: 0\n"), "w.yaml:9: j_inf: '0' is outside the accepted range [1, 1e+15]");
    EXPECT_HAS(worldError(kWorld + "weights: {length: -1}\n"),
               "w.yaml:9: weights.length: '-1' is outside the accepted range [0, 1e+06]");
    EXPECT_HAS(worldError(kWorld + "paper_cost: {waypoints: 0}\n"),
               "w.yaml:9: paper_cost.waypoints: '0' is outside the accepted range [1, 64]");
    EXPECT_HAS(worldError(kWorld + "paper_cost: {waypoints: 2.5}\n"),
               "paper_cost.waypoints: '2.5' is not a non-negative integer; accepted range [1, 64]");
    EXPECT_HAS(worldError(kWorld + "paper_cost: {uavs: -1}\n"),
               "paper_cost.uavs: '-1' is not a non-negative integer; accepted range [1, 1000]");
    EXPECT_HAS(worldError(replaced(kWorld, "height: 5", "height: -1e9")),
               "w.yaml:2: terrain.height: '-1e9' is outside the accepted range [-1e+07, 1e+07]");
    EXPECT_HAS(worldError(replaced(kWorld, "drone_radius: 1", "drone_radius: [1]")),
               "w.yaml:8: drone_radius: expected a number in [0, 1e+07]");
}

TEST(BadWorld, UnknownFieldsAreNamed)
{
    EXPECT_HAS(worldError(kWorld + "danger_margn: 3\n"),
               "w.yaml:9: danger_margn: unknown field 'danger_margn' (known: name, bounds, terrain");
    EXPECT_HAS(worldError(replaced(kWorld, "radius: 10", "radius: 10, height: 3")),
               "w.yaml:4: threats[0].height: unknown field 'height' (known: x, y, radius, z)");
    EXPECT_HAS(worldError(replaced(kWorld, "type: flat", "type: lunar")),
               "w.yaml:2: terrain.type: unknown terrain type 'lunar' (accepted: peaks, image, flat)");
}

TEST(BadWorld, SizesOverTheLimits)
{
    std::string many = replaced(kWorld, "  - {x: 50, y: 50, radius: 10}\n", "");
    std::string list;
    for (int i = 0; i < 10001; ++i)
        list += "  - {x: 50, y: 50, radius: 1}\n";
    EXPECT_HAS(worldError(replaced(many, "threats:\n", "threats:\n" + list)),
               "w.yaml:4: threats: 10001 threats exceed the limit of 10000");
    EXPECT_HAS(worldError(kWorld + "name: " + std::string(1 << 20, 'a') + "\n"),
               "w.yaml:?: (file): larger than the limit of 1048576 bytes");
    EXPECT_HAS(worldError(kWorld + "name: " + std::string(100, '[') + std::string(100, ']') + "\n"),
               "w.yaml:?: (syntax): lists and mappings nested 100 deep exceed the limit of 64");
    // An image terrain whose header claims 4 G pixels: refused before allocation, at terrain.file.
    {
        std::ofstream f(::testing::TempDir() + "/huge.pgm");
        f << "P5 65535 65535 255\n";
    }
    EXPECT_HAS(worldError(replaced(kWorld, "{type: flat, height: 5}", "{type: image, file: huge.pgm, scale: 10}")),
               "w.yaml:2: terrain.file: height map ");
    EXPECT_HAS(worldError(replaced(kWorld, "{type: flat, height: 5}", "{type: image, file: huge.pgm, scale: 10}")),
               "65535 x 65535 = 4294836225 pixels exceeds the limit of 16777216 pixels");
}
