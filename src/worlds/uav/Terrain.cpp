#include "ompl_mcoa/worlds/uav/Terrain.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "ompl_mcoa/worlds/Image.h"

namespace ompl_mcoa::worlds::uav
{
    Terrain::Terrain(std::size_t rows, std::size_t cols, std::vector<double> heights, double x0, double y0, double dx,
                     double dy)
      : rows_(rows), cols_(cols), h_(std::move(heights)), x0_(x0), y0_(y0), dx_(dx), dy_(dy)
    {
        if (rows_ == 0 || cols_ == 0)
            throw std::invalid_argument("terrain: empty grid");
        if (h_.size() != rows_ * cols_)
            throw std::invalid_argument("terrain: " + std::to_string(h_.size()) + " heights for a " +
                                        std::to_string(rows_) + " x " + std::to_string(cols_) + " grid");
        if (!(dx_ > 0) || !(dy_ > 0) || !std::isfinite(dx_) || !std::isfinite(dy_) || !std::isfinite(x0_) ||
            !std::isfinite(y0_))
            throw std::invalid_argument("terrain: grid spacing must be positive and finite");
        for (double v : h_)
            if (!std::isfinite(v))
                throw std::invalid_argument("terrain: non-finite height");
        auto mm = std::minmax_element(h_.begin(), h_.end());
        min_ = *mm.first;
        max_ = *mm.second;
        // Block maxima: block (bi, bj) covers grid rows bi*B .. bi*B + B and columns
        // bj*B .. bj*B + B (inclusive, so the cells at its border are covered whole).
        brows_ = (rows_ + blockSize - 1) / blockSize;
        bcols_ = (cols_ + blockSize - 1) / blockSize;
        blockMax_.assign(brows_ * bcols_, -std::numeric_limits<double>::infinity());
        for (std::size_t r = 0; r < rows_; ++r)
            for (std::size_t c = 0; c < cols_; ++c)
            {
                const double v = h_[r * cols_ + c];
                const std::size_t br = r / blockSize, bc = c / blockSize;
                for (std::size_t i = br > 0 && r % blockSize == 0 ? br - 1 : br; i <= br; ++i)
                    for (std::size_t j = bc > 0 && c % blockSize == 0 ? bc - 1 : bc; j <= bc; ++j)
                        blockMax_[i * bcols_ + j] = std::max(blockMax_[i * bcols_ + j], v);
            }
    }

    double Terrain::maxOver(double xlo, double xhi, double ylo, double yhi) const
    {
        auto cellRange = [](double lo, double hi, double o, double d, std::size_t n, std::size_t &a, std::size_t &b)
        {
            const double top = static_cast<double>(n - 1);
            double u0 = std::clamp((lo - o) / d, 0.0, top), u1 = std::clamp((hi - o) / d, 0.0, top);
            if (std::isnan(u0) || std::isnan(u1))
                u0 = 0, u1 = top;
            a = static_cast<std::size_t>(u0);
            b = static_cast<std::size_t>(std::ceil(u1));
        };
        std::size_t c0, c1, r0, r1;
        cellRange(xlo, xhi, x0_, dx_, cols_, c0, c1);
        cellRange(ylo, yhi, y0_, dy_, rows_, r0, r1);
        // A grid point on a block border belongs to both blocks; the lower one suffices for the
        // cells below the border, so use (index - 1) / B for the upper ends except at 0.
        const std::size_t bc0 = c0 / blockSize, bc1 = std::min(bcols_ - 1, c1 == 0 ? 0 : (c1 - 1) / blockSize);
        const std::size_t br0 = r0 / blockSize, br1 = std::min(brows_ - 1, r1 == 0 ? 0 : (r1 - 1) / blockSize);
        double m = -std::numeric_limits<double>::infinity();
        for (std::size_t i = br0; i <= std::max(br0, br1); ++i)
            for (std::size_t j = bc0; j <= std::max(bc0, bc1); ++j)
                m = std::max(m, blockMax_[i * bcols_ + j]);
        return m;
    }

    std::size_t Terrain::nearestIndex(double u, std::size_t n)
    {
        if (std::isnan(u))
            return 0;  // the reference draws a random index here; we read the first one
        const double r = std::fabs(std::round(u));
        if (r < 1.0)
            return 0;
        if (r >= static_cast<double>(n))
            return n - 1;
        return static_cast<std::size_t>(r) - 1;
    }

    double Terrain::height(double x, double y) const
    {
        double u = (x - x0_) / dx_, v = (y - y0_) / dy_;
        u = std::clamp(std::isnan(u) ? 0.0 : u, 0.0, static_cast<double>(cols_ - 1));
        v = std::clamp(std::isnan(v) ? 0.0 : v, 0.0, static_cast<double>(rows_ - 1));
        std::size_t j = static_cast<std::size_t>(u), i = static_cast<std::size_t>(v);
        if (j + 1 >= cols_)
            j = cols_ >= 2 ? cols_ - 2 : 0;
        if (i + 1 >= rows_)
            i = rows_ >= 2 ? rows_ - 2 : 0;
        const double tu = cols_ >= 2 ? u - static_cast<double>(j) : 0.0;
        const double tv = rows_ >= 2 ? v - static_cast<double>(i) : 0.0;
        const std::size_t j1 = cols_ >= 2 ? j + 1 : j, i1 = rows_ >= 2 ? i + 1 : i;
        const double h00 = at(i, j), h01 = at(i, j1), h10 = at(i1, j), h11 = at(i1, j1);
        return (1 - tv) * ((1 - tu) * h00 + tu * h01) + tv * ((1 - tu) * h10 + tu * h11);
    }

    namespace
    {
        /// Octave's linspace(-3, 3, n), built symmetrically from both ends (liboctave does
        /// x1 + i*d for the first half and x2 - i*d for the second), so the grid ends exactly
        /// at +-3 and the golden vectors' terrain is reproduced to the last bit.
        std::vector<double> octaveLinspace(double a, double b, std::size_t n)
        {
            std::vector<double> g(n);
            const double d = (b - a) / static_cast<double>(n - 1);
            g[0] = a;
            g[n - 1] = b;
            for (std::size_t i = 1; i < n / 2; ++i)
            {
                g[i] = a + static_cast<double>(i) * d;
                g[n - 1 - i] = b - static_cast<double>(i) * d;
            }
            if (n % 2 == 1)
                g[n / 2] = (a + b) / 2;
            return g;
        }

        TerrainPtr buildPeaks()
        {
            constexpr std::size_t n = 1000;
            const std::vector<double> g = octaveLinspace(-3.0, 3.0, n);
            std::vector<double> h(n * n);
            for (std::size_t r = 0; r < n; ++r)
            {
                const double v = g[r];
                for (std::size_t c = 0; c < n; ++c)
                {
                    const double u = g[c];
                    const double z = 3 * (1 - u) * (1 - u) * std::exp(-u * u - (v + 1) * (v + 1)) -
                                     10 * (u / 5 - u * u * u - v * v * v * v * v) * std::exp(-u * u - v * v) -
                                     1.0 / 3.0 * std::exp(-(u + 1) * (u + 1) - v * v);
                    h[r * n + c] = 30 * std::fabs(z);
                }
            }
            return std::make_shared<const Terrain>(n, n, std::move(h), 1.0, 1.0, 1.0, 1.0);
        }

        [[noreturn]] void imageError(const std::string &path, const std::string &what)
        {
            throw std::runtime_error("height map '" + path + "': " + what);
        }
    }  // namespace

    TerrainPtr Terrain::paperPeaks()
    {
        static const TerrainPtr peaks = buildPeaks();  // thread-safe one-time initialisation
        return peaks;
    }

    TerrainPtr Terrain::flat(double height, double xmin, double xmax, double ymin, double ymax)
    {
        if (!(xmax > xmin) || !(ymax > ymin))
            throw std::invalid_argument("terrain: empty map bounds");
        return std::make_shared<const Terrain>(2, 2, std::vector<double>(4, height), xmin, ymin, xmax - xmin,
                                               ymax - ymin);
    }

    TerrainPtr Terrain::fromImage(const std::string &path, double scale, double xmin, double xmax, double ymin,
                                  double ymax)
    {
        if (!std::isfinite(scale) || scale < 0)
            imageError(path, "scale must be finite and >= 0");
        if (!(xmax > xmin) || !(ymax > ymin))
            imageError(path, "empty map bounds");
        GreyImage img;
        try
        {
            img = readGreyImage(path);
        }
        catch (const std::runtime_error &e)
        {
            throw std::runtime_error(std::string("height map ") + e.what());  // the message names the file
        }
        const std::size_t w = img.width, h = img.height;
        const double maxval = img.maxval;
        const auto &grey = img.grey;
        if (w < 2 || h < 2)
            imageError(path, "image must be at least 2 x 2 pixels (got " + std::to_string(w) + " x " +
                                 std::to_string(h) + ")");
        // Row 0 of the terrain is the smallest y, i.e. the image's bottom row.
        std::vector<double> heights(w * h);
        for (std::size_t r = 0; r < h; ++r)
            for (std::size_t c = 0; c < w; ++c)
                heights[r * w + c] = scale * grey[(h - 1 - r) * w + c] / maxval;
        return std::make_shared<const Terrain>(h, w, std::move(heights), xmin, ymin,
                                               (xmax - xmin) / static_cast<double>(w - 1),
                                               (ymax - ymin) / static_cast<double>(h - 1));
    }
}  // namespace ompl_mcoa::worlds::uav
