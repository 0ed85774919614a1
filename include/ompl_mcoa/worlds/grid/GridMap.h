#pragma once
/// \file GridMap.h
/// \brief An occupancy grid read from a MovingAI `.map` file or a PPM/PGM image.
///
/// Coordinates: the map is the plane [0, W] x [0, H]; cell (col c, row r) is the unit square
/// [c, c+1] x [r, r+1]. Rows are counted from the TOP, as they are written in the file (and as
/// image rows are stored), so the y axis of the map plane points down: y = 0 is the first row
/// of the file, y = H the bottom edge. Everything outside the map counts as blocked.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "ompl_mcoa/worlds/Image.h"

namespace ompl_mcoa::worlds::grid
{
    /// The largest map any reader accepts, in cells (as many as an image may have pixels:
    /// 4096 x 4096); larger ones are refused before anything is allocated.
    constexpr std::size_t kMaxMapCells = kMaxImagePixels;

    /// How a map file is turned into free and blocked cells.
    struct MapReadOptions
    {
        /// MovingAI characters that are free. The format also knows '@' 'O' (out of bounds),
        /// 'T' (trees), 'S' (swamp), 'W' (water); by default all of them are blocked. Put e.g.
        /// "S" or "W" here to treat swamp or water as passable. Any other character is an error.
        std::string passable = ".G";
        /// Images: a pixel is free when the mean of its channels is >= threshold (0..255), so
        /// white is free and black is blocked, as in OMPL's Point2DPlanning demo.
        int threshold = 128;
    };

    /// A rectangular grid of free/blocked cells. Immutable once built.
    class GridMap
    {
    public:
        GridMap() = default;
        /// \p blocked has width*height entries, row-major from the top row. Throws
        /// std::invalid_argument on a size mismatch or a non-positive dimension.
        GridMap(int width, int height, std::vector<std::uint8_t> blocked, std::string source = "<memory>",
                int firstRowLine = 0);

        /// Builds a map from text rows ('.' free, '@' blocked; all rows the same length).
        /// Handy for tests and small examples; throws std::invalid_argument otherwise.
        static GridMap fromRows(const std::vector<std::string> &rows, const std::string &source = "<rows>");

        int width() const
        {
            return width_;
        }
        int height() const
        {
            return height_;
        }

        /// True for blocked cells and for every cell outside the map.
        bool blocked(long c, long r) const
        {
            if (c < 0 || r < 0 || c >= width_ || r >= height_)
                return true;
            return blocked_[static_cast<std::size_t>(r) * static_cast<std::size_t>(width_) +
                            static_cast<std::size_t>(c)] != 0;
        }
        bool free(long c, long r) const
        {
            return !blocked(c, r);
        }
        bool inside(long c, long r) const
        {
            return c >= 0 && r >= 0 && c < width_ && r < height_;
        }

        /// The file (or description) the map came from, for error messages.
        const std::string &source() const
        {
            return source_;
        }
        /// The 1-based line of the file that holds row 0 (0 when the map does not come from a
        /// text file); row r is on line firstRowLine() + r.
        int firstRowLine() const
        {
            return firstRowLine_;
        }

        /// The map as text rows, '.' free and '@' blocked, top row first.
        std::vector<std::string> rows() const;
        /// Number of free cells.
        std::size_t freeCount() const;

    private:
        int width_{0};
        int height_{0};
        std::vector<std::uint8_t> blocked_;
        std::string source_{"<memory>"};
        int firstRowLine_{0};
    };

    using GridMapPtr = std::shared_ptr<const GridMap>;

    /// Reads a MovingAI map: "type octile", "height H", "width W", "map", then exactly H rows of
    /// W characters. Throws std::runtime_error "FILE:LINE: problem" on any malformed input.
    GridMap readMovingAIMap(const std::string &path, const MapReadOptions &options = {});
    /// The same from a stream; \p name is used in error messages.
    GridMap parseMovingAIMap(std::istream &in, const std::string &name, const MapReadOptions &options = {});

    /// Reads a PGM/PPM/PNM (P2, P3, P5, P6) or PNG image (worlds/Image.h); one pixel is one
    /// cell, image row 0 is map row 0, a pixel is free when its grey value scaled to 0..255 is
    /// >= MapReadOptions::threshold. Throws std::runtime_error naming the file.
    GridMap readImageMap(const std::string &path, const MapReadOptions &options = {});

    /// Dispatches on the extension: .map -> MovingAI, .ppm/.pgm/.pnm/.png -> image. Throws
    /// std::invalid_argument for another extension, std::runtime_error for a malformed file.
    GridMap readMap(const std::string &path, const MapReadOptions &options = {});

    /// True when \p path ends in .map, .ppm, .pgm, .pnm or .png (case-insensitive).
    bool isMapFile(const std::string &path);

    /// A random map like the paper's: axis-aligned blocks of 1..4 x 1..4 cells dropped at random
    /// until about \p density of the cells are blocked; the bottom-left and top-right cells and
    /// their neighbours stay free. Deterministic for a seed (std::mt19937_64, libstdc++). It does
    /// not guarantee that the corners are connected: check with anyAngleShortestPath().
    GridMap randomBlockMap(int width, int height, double density, std::uint64_t seed);
}  // namespace ompl_mcoa::worlds::grid
