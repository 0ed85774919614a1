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
        // height() is a convex combination of four grid values computed in a few roundings
        // (relative error well below 1e-15 of the largest |value|): this allowance covers it.
        invDx_ = 1.0 / dx_;
        invDy_ = 1.0 / dy_;
        margin_ = 1e-12 * (1.0 + std::max(std::fabs(min_), std::fabs(max_)));
        buildPyramid();
    }

    void Terrain::buildPyramid()
    {
        // Block (bi, bj) of level 0 covers grid rows bi*B .. bi*B + B and columns bj*B .. bj*B + B
        // (inclusive, so the cells at its border are covered whole). A block of level L + 1 is
        // the 2 x 2 blocks of level L it covers, so it covers its grid points, borders included.
        constexpr double inf = std::numeric_limits<double>::infinity();
        Level base{blockSize, (rows_ + blockSize - 1) / blockSize, (cols_ + blockSize - 1) / blockSize, {}, {}};
        base.lo.assign(base.rows * base.cols, inf);
        base.hi.assign(base.rows * base.cols, -inf);
        for (std::size_t r = 0; r < rows_; ++r)
            for (std::size_t c = 0; c < cols_; ++c)
            {
                const double v = h_[r * cols_ + c];
                const std::size_t br = r / blockSize, bc = c / blockSize;
                for (std::size_t i = br > 0 && r % blockSize == 0 ? br - 1 : br; i <= br; ++i)
                    for (std::size_t j = bc > 0 && c % blockSize == 0 ? bc - 1 : bc; j <= bc; ++j)
                    {
                        base.lo[i * base.cols + j] = std::min(base.lo[i * base.cols + j], v);
                        base.hi[i * base.cols + j] = std::max(base.hi[i * base.cols + j], v);
                    }
            }
        blockBounds_.resize(2 * base.lo.size());
        for (std::size_t k = 0; k < base.lo.size(); ++k)
        {
            blockBounds_[2 * k] = base.lo[k] - margin_;
            blockBounds_[2 * k + 1] = base.hi[k] + margin_;
        }
        levels_.assign(1, std::move(base));
        while (levels_.back().rows > 1 || levels_.back().cols > 1)
        {
            const Level &f = levels_.back();
            Level up{2 * f.span, (f.rows + 1) / 2, (f.cols + 1) / 2, {}, {}};
            up.lo.assign(up.rows * up.cols, inf);
            up.hi.assign(up.rows * up.cols, -inf);
            for (std::size_t i = 0; i < f.rows; ++i)
                for (std::size_t j = 0; j < f.cols; ++j)
                {
                    const std::size_t k = (i / 2) * up.cols + j / 2;
                    up.lo[k] = std::min(up.lo[k], f.lo[i * f.cols + j]);
                    up.hi[k] = std::max(up.hi[k], f.hi[i * f.cols + j]);
                }
            levels_.push_back(std::move(up));
        }
    }

    void Terrain::pointRange(double lo, double hi, double o, double d, std::size_t n, std::size_t &a, std::size_t &b)
    {
        const double top = static_cast<double>(n - 1);
        double u0 = std::clamp((lo - o) / d, 0.0, top), u1 = std::clamp((hi - o) / d, 0.0, top);
        if (std::isnan(u0) || std::isnan(u1))
            u0 = 0, u1 = top;
        a = static_cast<std::size_t>(u0);
        b = static_cast<std::size_t>(std::ceil(u1));
    }

    double Terrain::maxOver(double xlo, double xhi, double ylo, double yhi) const
    {
        std::size_t c0, c1, r0, r1;
        pointRange(xlo, xhi, x0_, dx_, cols_, c0, c1);
        pointRange(ylo, yhi, y0_, dy_, rows_, r0, r1);
        // A grid point on a block border belongs to both blocks; the lower one suffices for the
        // cells below the border, so use (index - 1) / B for the upper ends except at 0.
        const Level &L = levels_.front();
        const std::size_t bc0 = c0 / blockSize, bc1 = std::min(L.cols - 1, c1 == 0 ? 0 : (c1 - 1) / blockSize);
        const std::size_t br0 = r0 / blockSize, br1 = std::min(L.rows - 1, r1 == 0 ? 0 : (r1 - 1) / blockSize);
        double m = -std::numeric_limits<double>::infinity();
        for (std::size_t i = br0; i <= std::max(br0, br1); ++i)
            for (std::size_t j = bc0; j <= std::max(bc0, bc1); ++j)
                m = std::max(m, L.hi[i * L.cols + j]);
        return m;
    }

    void Terrain::boundsOver(double xlo, double xhi, double ylo, double yhi, double &lo, double &hi) const
    {
        // The grid point ranges by a multiplication (a division costs more than the rest), widened
        // by one point each way for its rounding (a relative 1e-16, far below one point).
        const auto range = [](double a, double b, double o, double inv, std::size_t n, std::size_t &i0, std::size_t &i1)
        {
            const double top = static_cast<double>(n - 1);
            const double u0 = (a - o) * inv - 1.0, u1 = (b - o) * inv + 1.0;
            if (!(u0 <= top && u1 >= 0.0))  // NaN, or wholly beyond one edge: the whole axis
            {
                i0 = 0, i1 = n - 1;
                return;
            }
            i0 = u0 > 0.0 ? static_cast<std::size_t>(u0) : 0;
            i1 = u1 < top ? static_cast<std::size_t>(std::ceil(u1)) : n - 1;
        };
        std::size_t c0, c1, r0, r1;
        range(xlo, xhi, x0_, invDx_, cols_, c0, c1);
        range(ylo, yhi, y0_, invDy_, rows_, r0, r1);
        // The first level whose blocks span the range: it meets at most two blocks per axis.
        const std::size_t extent = std::max(c1 - c0, r1 - r0);
        std::size_t l = 0;
        while (l + 1 < levels_.size() && levels_[l].span < extent)
            ++l;
        const Level &L = levels_[l];
        const std::size_t s = L.span;
        const std::size_t bc0 = std::min(L.cols - 1, c0 / s), bc1 = std::min(L.cols - 1, c1 == 0 ? 0 : (c1 - 1) / s);
        const std::size_t br0 = std::min(L.rows - 1, r0 / s), br1 = std::min(L.rows - 1, r1 == 0 ? 0 : (r1 - 1) / s);
        double a = std::numeric_limits<double>::infinity(), b = -a;
        for (std::size_t i = br0; i <= std::max(br0, br1); ++i)
            for (std::size_t j = bc0; j <= std::max(bc0, bc1); ++j)
            {
                a = std::min(a, L.lo[i * L.cols + j]);
                b = std::max(b, L.hi[i * L.cols + j]);
            }
        lo = a - margin_;
        hi = b + margin_;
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

    void Terrain::locate(double x, double y, std::size_t &i, std::size_t &j, double &tu, double &tv) const
    {
        double u = (x - x0_) / dx_, v = (y - y0_) / dy_;
        u = std::clamp(std::isnan(u) ? 0.0 : u, 0.0, static_cast<double>(cols_ - 1));
        v = std::clamp(std::isnan(v) ? 0.0 : v, 0.0, static_cast<double>(rows_ - 1));
        j = static_cast<std::size_t>(u), i = static_cast<std::size_t>(v);
        if (j + 1 >= cols_)
            j = cols_ >= 2 ? cols_ - 2 : 0;
        if (i + 1 >= rows_)
            i = rows_ >= 2 ? rows_ - 2 : 0;
        tu = cols_ >= 2 ? u - static_cast<double>(j) : 0.0;
        tv = rows_ >= 2 ? v - static_cast<double>(i) : 0.0;
    }

    double Terrain::bilinear(std::size_t i, std::size_t j, double tu, double tv) const
    {
        const std::size_t j1 = cols_ >= 2 ? j + 1 : j, i1 = rows_ >= 2 ? i + 1 : i;
        const double h00 = at(i, j), h01 = at(i, j1), h10 = at(i1, j), h11 = at(i1, j1);
        return (1 - tv) * ((1 - tu) * h00 + tu * h01) + tv * ((1 - tu) * h10 + tu * h11);
    }

    double Terrain::height(double x, double y) const
    {
        std::size_t i, j;
        double tu, tv;
        locate(x, y, i, j, tu, tv);
        return bilinear(i, j, tu, tv);
    }

    bool Terrain::above(double x, double y, double z, double clearance) const
    {
        // The cell's four grid points (i..i + 1, j..j + 1) lie in block (i / B, j / B), whose
        // border belongs to it. lo <= height <= hi, so fl(lo + c) <= fl(height + c) <= fl(hi + c)
        // (rounding is monotone): z decided against them is decided against the height.
        std::size_t i, j;
        double tu, tv;
        locate(x, y, i, j, tu, tv);
        const double *b = blockBounds_.data() + 2 * ((i / blockSize) * levels_.front().cols + j / blockSize);
        if (z >= b[1] + clearance)
            return true;
        if (z < b[0] + clearance)
            return false;
        return z >= bilinear(i, j, tu, tv) + clearance;
    }

    namespace
    {
        /// The parameters s in (0, 1), increasing, at which the grid coordinate ua + s (ub - ua)
        /// crosses an integer of [0, n - 1]: where a segment crosses the grid lines of one axis.
        /// Beyond the grid height() is constant along the axis, so no line there matters.
        class Crossings
        {
        public:
            Crossings(double ua, double ub, std::size_t n) : ua_(ua), span_(ub - ua)
            {
                const double top = n >= 2 ? static_cast<double>(n - 1) : -1.0;
                if (ub > ua)
                    first_ = std::max(0.0, std::floor(ua) + 1), last_ = std::min(top, std::ceil(ub) - 1), step_ = 1;
                else
                    first_ = std::min(top, std::ceil(ua) - 1), last_ = std::max(0.0, std::floor(ub) + 1), step_ = -1;
                const double count = (last_ - first_) * step_ + 1;
                count_ = ub != ua && n >= 2 && count > 0 ? static_cast<std::size_t>(count) : 0;
            }
            bool done() const
            {
                return i_ >= count_;
            }
            double at() const
            {
                return (first_ + step_ * static_cast<double>(i_) - ua_) / span_;
            }
            void next()
            {
                ++i_;
            }

        private:
            double ua_, span_, first_{0}, last_{0}, step_{1};
            std::size_t count_{0}, i_{0};
        };

        std::array<double, 3> along(const std::array<double, 3> &p, const std::array<double, 3> &q, double s)
        {
            return {p[0] + s * (q[0] - p[0]), p[1] + s * (q[1] - p[1]), p[2] + s * (q[2] - p[2])};
        }
    }  // namespace

    bool Terrain::segmentAbove(const std::array<double, 3> &p, const std::array<double, 3> &q, double clearance,
                               bool startKnown) const
    {
        for (int k = 0; k < 3; ++k)
            if (!std::isfinite(p[k]) || !std::isfinite(q[k]))
                return false;
        if (!startKnown && !above(p[0], p[1], p[2], clearance))
            return false;
        // The pieces between consecutive crossings of either axis's grid lines each lie in one
        // cell; each piece's end and stationary point are tested (pieceAbove()).
        Crossings cu((p[0] - x0_) / dx_, (q[0] - x0_) / dx_, cols_), cv((p[1] - y0_) / dy_, (q[1] - y0_) / dy_, rows_);
        double s0 = 0;
        while (!cu.done() || !cv.done())
        {
            const double su = cu.done() ? 2.0 : cu.at(), sv = cv.done() ? 2.0 : cv.at(), s1 = std::min(su, sv);
            if (su == s1)
                cu.next();
            if (sv == s1)
                cv.next();
            if (s1 > s0 && !pieceAbove(p, q, s0, s1, clearance))
                return false;
            s0 = std::max(s0, s1);
        }
        return pieceAbove(p, q, s0, 1.0, clearance);
    }

    bool Terrain::pieceAbove(const std::array<double, 3> &p, const std::array<double, 3> &q, double s0, double s1,
                             double clearance) const
    {
        // Its end (q itself for the last piece), then its stationary point. In the cell, height =
        // h00 + (h01 - h00) tu + (h10 - h00) tv + e tu tv with tu, tv linear along the piece
        // (tu0 + du r, tv0 + dv r, r in [0, 1]); z - height has the second derivative
        // -2 e du dv, so an interior least value needs e du dv < 0.
        const auto m = along(p, q, 0.5 * (s0 + s1));
        std::size_t i, j;
        double tum, tvm;
        locate(m[0], m[1], i, j, tum, tvm);
        const auto fraction = [](double u, std::size_t n, std::size_t cell)
        { return n >= 2 ? std::clamp(u, 0.0, static_cast<double>(n - 1)) - static_cast<double>(cell) : 0.0; };
        const auto a = along(p, q, s0), b = s1 == 1.0 ? q : along(p, q, s1);
        const double *block = blockBounds_.data() + 2 * ((i / blockSize) * levels_.front().cols + j / blockSize);
        if (std::min(a[2], b[2]) >= block[1] + clearance)
            return true;  // above the cell's block, the end included: no height read (above())
        if (!above(b[0], b[1], b[2], clearance))
            return false;
        const double tu0 = fraction((a[0] - x0_) / dx_, cols_, j), tv0 = fraction((a[1] - y0_) / dy_, rows_, i);
        const double du = fraction((b[0] - x0_) / dx_, cols_, j) - tu0,
                     dv = fraction((b[1] - y0_) / dy_, rows_, i) - tv0;
        const std::size_t j1 = cols_ >= 2 ? j + 1 : j, i1 = rows_ >= 2 ? i + 1 : i;
        const double h00 = at(i, j), h01 = at(i, j1), h10 = at(i1, j), h11 = at(i1, j1);
        const double e = h00 - h01 - h10 + h11, bend = e * du * dv;
        if (!(bend < 0))
            return true;  // z - height is concave or linear here: its least value is at an end
        const double slope = (b[2] - a[2]) - (h01 - h00) * du - (h10 - h00) * dv - e * (du * tv0 + dv * tu0);
        const double r = slope / (2 * bend);
        if (!(r > 0 && r < 1))
            return true;
        const auto x = along(p, q, s0 + r * (s1 - s0));
        return above(x[0], x[1], x[2], clearance);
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
