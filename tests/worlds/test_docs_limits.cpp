// The size limits have one source each, a constant in the code; docs/uav.md, docs/grid.md and
// docs/bad-input.md state the same figures. Each page must contain the figures below, written
// from the constants (a changed constant without changed docs fails here).
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "ompl_mcoa/planners/MetaheuristicPlanner.h"
#include "ompl_mcoa/worlds/Image.h"
#include "ompl_mcoa/worlds/grid/GridMap.h"
#include "ompl_mcoa/worlds/uav/WorldFile.h"

namespace
{
    std::string page(const std::string &name)
    {
        std::ifstream in(std::string(OMPL_MCOA_DOCS_DIR) + "/" + name);
        std::stringstream s;
        s << in.rdbuf();
        // Line breaks inside a paragraph and bold markers do not matter.
        std::string t;
        const std::string raw = s.str();
        for (std::size_t i = 0; i < raw.size(); ++i)
            if (raw.compare(i, 2, "**") == 0)
                ++i;
            else
                t += raw[i] == '\n' ? ' ' : raw[i];
        return t;
    }

    /// 16777216 -> "16,777,216".
    std::string grouped(std::size_t v)
    {
        std::string d = std::to_string(v), out;
        for (std::size_t i = 0; i < d.size(); ++i)
        {
            if (i > 0 && (d.size() - i) % 3 == 0)
                out += ',';
            out += d[i];
        }
        return out;
    }

    /// 1e7 -> "1e7" (the docs write powers of ten so).
    std::string power(double v)
    {
        int e = 0;
        while (v >= 10.0)
        {
            v /= 10.0;
            ++e;
        }
        EXPECT_EQ(v, 1.0) << "not a power of ten";
        return "1e" + std::to_string(e);
    }

    void expectAll(const std::string &name, const std::vector<std::string> &figures)
    {
        const std::string text = page(name);
        ASSERT_FALSE(text.empty()) << "cannot read docs/" << name;
        for (const auto &f : figures)
            EXPECT_NE(text.find(f), std::string::npos) << "docs/" << name << " does not say \"" << f << "\"";
    }
}  // namespace

TEST(DocsLimits, MapAndImageLimits)
{
    namespace w = ompl_mcoa::worlds;
    const std::size_t side = 4096;
    ASSERT_EQ(side * side, w::kMaxImagePixels);
    ASSERT_EQ(w::grid::kMaxMapCells, w::kMaxImagePixels);
    const std::string cells = grouped(w::grid::kMaxMapCells) + " cells (4096 x 4096)";
    const std::string perSide = grouped(w::kMaxImageSide) + " per side";
    for (const char *name : {"grid.md", "bad-input.md"})
        expectAll(name, {cells, perSide});
    expectAll("uav.md", {grouped(w::kMaxImagePixels) + " pixels (4096 x 4096)", perSide});
}

TEST(DocsLimits, WorldFileLimits)
{
    namespace u = ompl_mcoa::worlds::uav;
    ASSERT_EQ(u::kMaxWorldFileBytes, std::size_t{1} << 20);
    const std::string bytes = "1 MiB (" + grouped(u::kMaxWorldFileBytes) + " bytes)";
    for (const char *name : {"uav.md", "bad-input.md"})
        expectAll(name,
                  {bytes, grouped(u::kMaxWorldThreats) + " threats", std::to_string(u::kMaxWorldNesting) + " deep",
                   power(u::kMaxWorldCoordinate), power(u::kMaxWorldWeight), power(u::kMaxWorldJInf)});
}

TEST(DocsLimits, SearchMemoryLimit)
{
    ASSERT_EQ(ompl_mcoa::kMaxSearchMemoryBytes, std::size_t{1} << 20);
    const std::string figure = "1 MiB (" + grouped(ompl_mcoa::kMaxSearchMemoryBytes) + " bytes)";
    for (const char *name : {"uav.md", "grid.md", "bad-input.md"})
        expectAll(name, {figure, "kMaxSearchMemoryBytes"});
}
