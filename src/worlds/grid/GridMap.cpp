/// \file GridMap.cpp
/// \brief MovingAI .map and PPM/PGM readers with errors that name the file, the line and the problem.

#include "ompl_mcoa/worlds/grid/GridMap.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>

#include "ompl_mcoa/optim/Params.h"
#include "ompl_mcoa/worlds/Image.h"

namespace ompl_mcoa::worlds::grid
{
    GridMap::GridMap(int width, int height, std::vector<std::uint8_t> blocked, std::string source, int firstRowLine)
      : width_(width)
      , height_(height)
      , blocked_(std::move(blocked))
      , source_(std::move(source))
      , firstRowLine_(firstRowLine)
    {
        if (width_ <= 0 || height_ <= 0)
            throw std::invalid_argument(source_ + ": map dimensions must be positive (got " + std::to_string(width_) +
                                        "x" + std::to_string(height_) + ")");
        if (blocked_.size() != static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_))
            throw std::invalid_argument(source_ + ": " + std::to_string(blocked_.size()) + " cells for a " +
                                        std::to_string(width_) + "x" + std::to_string(height_) + " map");
    }

    GridMap GridMap::fromRows(const std::vector<std::string> &rows, const std::string &source)
    {
        if (rows.empty())
            throw std::invalid_argument(source + ": no rows");
        const std::size_t w = rows.front().size();
        std::vector<std::uint8_t> cells;
        cells.reserve(w * rows.size());
        for (std::size_t r = 0; r < rows.size(); ++r)
        {
            if (rows[r].size() != w)
                throw std::invalid_argument(source + ": row " + std::to_string(r) + " has " +
                                            std::to_string(rows[r].size()) + " cells, expected " + std::to_string(w));
            for (char ch : rows[r])
            {
                if (ch != '.' && ch != '@')
                    throw std::invalid_argument(source + ": row " + std::to_string(r) + ": character '" +
                                                std::string(1, ch) + "' is neither '.' nor '@'");
                cells.push_back(ch == '@' ? 1 : 0);
            }
        }
        return GridMap(static_cast<int>(w), static_cast<int>(rows.size()), std::move(cells), source);
    }

    std::vector<std::string> GridMap::rows() const
    {
        std::vector<std::string> out(static_cast<std::size_t>(height_),
                                     std::string(static_cast<std::size_t>(width_), '.'));
        for (int r = 0; r < height_; ++r)
            for (int c = 0; c < width_; ++c)
                if (blocked(c, r))
                    out[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)] = '@';
        return out;
    }

    std::size_t GridMap::freeCount() const
    {
        return static_cast<std::size_t>(std::count(blocked_.begin(), blocked_.end(), std::uint8_t{0}));
    }

    namespace
    {
        [[noreturn]] void fail(const std::string &name, int line, const std::string &problem)
        {
            throw std::runtime_error(name + ":" + std::to_string(line) + ": " + problem);
        }

        std::string trimRight(std::string s)
        {
            while (!s.empty() && (s.back() == '\r' || s.back() == ' ' || s.back() == '\t'))
                s.pop_back();
            return s;
        }

        // "key value" header line; returns the value, an integer in [1, kMaxImageSide].
        int headerInt(const std::string &name, int lineNo, const std::string &line, const std::string &key)
        {
            std::istringstream ss(line);
            std::string k, v, extra;
            if (!(ss >> k) || k != key)
                fail(name, lineNo, "bad header: expected \"" + key + " <N>\", got \"" + line.substr(0, 64) + "\"");
            if (!(ss >> v) || (ss >> extra))
                fail(name, lineNo, "bad header: \"" + key + "\" needs one integer, got \"" + line.substr(0, 64) + "\"");
            try
            {
                return static_cast<int>(optim::parseUnsigned("bad header: " + key, v, 1, kMaxImageSide));
            }
            catch (const std::invalid_argument &e)
            {
                fail(name, lineNo, e.what());
            }
        }

        std::string lower(std::string s)
        {
            std::transform(s.begin(), s.end(), s.begin(), [](unsigned char ch) { return std::tolower(ch); });
            return s;
        }

        std::string extension(const std::string &path)
        {
            const auto dot = path.find_last_of('.');
            const auto slash = path.find_last_of("/\\");
            if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
                return "";
            return lower(path.substr(dot));
        }
    }  // namespace

    GridMap parseMovingAIMap(std::istream &in, const std::string &name, const MapReadOptions &options)
    {
        static const std::string known = ".G@OTSW";
        for (char ch : options.passable)
            if (known.find(ch) == std::string::npos)
                throw std::invalid_argument("MapReadOptions::passable: '" + std::string(1, ch) +
                                            "' is not a MovingAI map character (.G@OTSW)");
        std::string line;
        int lineNo = 0;
        auto next = [&](const char *what)
        {
            if (!std::getline(in, line))
                fail(name, lineNo + 1, std::string("unexpected end of file: expected ") + what);
            ++lineNo;
            line = trimRight(line);
        };
        next("\"type octile\"");
        {
            std::istringstream ss(line);
            std::string k, v, extra;
            ss >> k >> v;
            if (k != "type" || v != "octile" || (ss >> extra))
                fail(name, lineNo, "bad header: expected \"type octile\", got \"" + line.substr(0, 64) + "\"");
        }
        next("\"height <N>\"");
        const int height = headerInt(name, lineNo, line, "height");
        next("\"width <N>\"");
        const int width = headerInt(name, lineNo, line, "width");
        if (static_cast<std::uint64_t>(width) * static_cast<std::uint64_t>(height) > kMaxMapCells)
            fail(name, lineNo,
                 "map of width " + std::to_string(width) + " x height " + std::to_string(height) + " = " +
                     std::to_string(static_cast<std::uint64_t>(width) * static_cast<std::uint64_t>(height)) +
                     " cells exceeds the limit of " + std::to_string(kMaxMapCells) + " cells (4096 x 4096)");
        next("\"map\"");
        if (line != "map")
            fail(name, lineNo, "bad header: expected \"map\", got \"" + line.substr(0, 64) + "\"");
        const int firstRowLine = lineNo + 1;
        std::vector<std::uint8_t> cells;
        cells.reserve(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
        for (int r = 0; r < height; ++r)
        {
            if (!std::getline(in, line))
                fail(name, lineNo + 1,
                     "wrong row count: the header says height " + std::to_string(height) + " but the file ends after " +
                         std::to_string(r) + " rows");
            ++lineNo;
            line = trimRight(line);
            if (static_cast<int>(line.size()) != width)
                fail(name, lineNo,
                     "wrong width: row " + std::to_string(r) + " has " + std::to_string(line.size()) +
                         " cells, the header says width " + std::to_string(width));
            for (int c = 0; c < width; ++c)
            {
                const char ch = line[static_cast<std::size_t>(c)];
                if (known.find(ch) == std::string::npos)
                    fail(name, lineNo,
                         "unknown character '" + std::string(1, ch) + "' (code " +
                             std::to_string(static_cast<unsigned char>(ch)) + ") in column " + std::to_string(c + 1) +
                             "; a MovingAI map uses . G @ O T S W");
                cells.push_back(options.passable.find(ch) == std::string::npos ? 1 : 0);
            }
        }
        while (std::getline(in, line))
        {
            ++lineNo;
            if (!trimRight(line).empty())
                fail(name, lineNo, "wrong row count: more rows than the header's height " + std::to_string(height));
        }
        return GridMap(width, height, std::move(cells), name, firstRowLine);
    }

    GridMap readMovingAIMap(const std::string &path, const MapReadOptions &options)
    {
        std::ifstream in(path);
        if (!in)
            throw std::runtime_error(path + ": cannot open the map file");
        return parseMovingAIMap(in, path, options);
    }

    GridMap readImageMap(const std::string &path, const MapReadOptions &options)
    {
        const GreyImage img = readGreyImage(path);
        std::vector<std::uint8_t> cells(img.grey.size());
        for (std::size_t i = 0; i < cells.size(); ++i)
            cells[i] = 255.0 * img.grey[i] / img.maxval >= options.threshold ? 0 : 1;
        return GridMap(static_cast<int>(img.width), static_cast<int>(img.height), std::move(cells), path);
    }

    bool isMapFile(const std::string &path)
    {
        const std::string ext = extension(path);
        return ext == ".map" || ext == ".ppm" || ext == ".pgm" || ext == ".pnm" || ext == ".png";
    }

    GridMap randomBlockMap(int width, int height, double density, std::uint64_t seed)
    {
        if (width < 4 || height < 4 || !(density >= 0.0 && density < 0.9))
            throw std::invalid_argument("randomBlockMap: needs width, height >= 4 and density in [0, 0.9)");
        if (static_cast<std::uint64_t>(width) * static_cast<std::uint64_t>(height) > kMaxMapCells)
            throw std::invalid_argument("randomBlockMap: " + std::to_string(width) + " x " + std::to_string(height) +
                                        " cells exceeds the limit of " + std::to_string(kMaxMapCells) + " cells");
        std::mt19937_64 rng(seed);
        std::vector<std::uint8_t> cells(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0);
        auto keepFree = [&](int c, int r) { return (c <= 1 && r >= height - 2) || (c >= width - 2 && r <= 1); };
        const std::size_t target = static_cast<std::size_t>(density * static_cast<double>(cells.size()));
        std::size_t blocked = 0;
        for (int attempt = 0; blocked < target && attempt < 100000; ++attempt)
        {
            const int w = 1 + static_cast<int>(rng() % 4), h = 1 + static_cast<int>(rng() % 4);
            const int c0 = static_cast<int>(rng() % static_cast<std::uint64_t>(width - w + 1));
            const int r0 = static_cast<int>(rng() % static_cast<std::uint64_t>(height - h + 1));
            for (int r = r0; r < r0 + h; ++r)
                for (int c = c0; c < c0 + w; ++c)
                {
                    auto &cell = cells[static_cast<std::size_t>(r) * static_cast<std::size_t>(width) +
                                       static_cast<std::size_t>(c)];
                    if (!cell && !keepFree(c, r))
                    {
                        cell = 1;
                        ++blocked;
                    }
                }
        }
        return GridMap(width, height, std::move(cells),
                       "random-" + std::to_string(width) + "x" + std::to_string(height) + "-seed" +
                           std::to_string(seed));
    }

    GridMap readMap(const std::string &path, const MapReadOptions &options)
    {
        const std::string ext = extension(path);
        if (ext == ".map")
            return readMovingAIMap(path, options);
        if (ext == ".ppm" || ext == ".pgm" || ext == ".pnm" || ext == ".png")
            return readImageMap(path, options);
        throw std::invalid_argument(path + ": unknown map format '" + ext +
                                    "' (expected .map, .ppm, .pgm, .pnm or .png)");
    }
}  // namespace ompl_mcoa::worlds::grid
