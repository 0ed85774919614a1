#pragma once
/// \file Terrain.h
/// \brief Ground height over the map: the paper's 30*|peaks| surface or a height map image.
///
/// Convention (one grid for both queries). The terrain is a grid of rows x cols heights.
/// Grid point (row i, col j), 0-based, sits at world x = x0 + j*dx, y = y0 + i*dy: rows run
/// along y, columns along x, as the reference MATLAB's H(row = y, col = x). Two queries:
///  - nearest(): the paper's lookup. The point reads the grid point with 1-based index
///    clamp(|round(u)|, 1, n), u = (coordinate - origin)/spacing + 1, round half away from zero.
///    For the paper's grid (origin 1, spacing 1) u is the coordinate itself, so this is exactly
///    the reference's H(clamp(|round(y)|), clamp(|round(x)|)). The paper's cost uses it.
///  - height(): bilinear between the four surrounding grid points, coordinates clamped to the
///    grid first (the surface is extended flat-wise beyond its edge). Continuous, so OMPL's
///    validity checks see no steps. It equals nearest() on grid points. above() and
///    segmentAbove() test a point and a whole segment against it, exactly.

#include <array>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace ompl_mcoa::worlds::uav
{
    class Terrain
    {
    public:
        /// heights row by row (rows * cols values); throws std::invalid_argument on a size
        /// mismatch, an empty grid, a non-positive spacing or a non-finite height.
        Terrain(std::size_t rows, std::size_t cols, std::vector<double> heights, double x0, double y0, double dx,
                double dy);

        /// The paper's surface: 30*|peaks(1000)| with Octave's symmetric linspace(-3, 3, 1000),
        /// H(row = y, col = x) on integer map coordinates 1..1000. Built once (about 3 M exp
        /// calls) and shared: every caller gets the same immutable table.
        static std::shared_ptr<const Terrain> paperPeaks();

        /// A flat terrain of the given height over [xmin, xmax] x [ymin, ymax] (2 x 2 grid).
        static std::shared_ptr<const Terrain> flat(double height, double xmin, double xmax, double ymin, double ymax);

        /// A height map from a PNG (libpng; grey or colour, 8 or 16 bit; libpng turns colour into
        /// grey luminance) or a PGM/PPM/PNM image (P2, P3, P5, P6; colour becomes the mean of the
        /// channels), read by worlds/Image.h (at most kMaxImagePixels). Pixel value v in
        /// [0, maxval] becomes the height scale * v / maxval. The image's top row is the map's
        /// largest y (as a picture is seen from above); its pixels are spread evenly over
        /// [xmin, xmax] x [ymin, ymax]. Throws std::runtime_error naming the file and the problem.
        static std::shared_ptr<const Terrain> fromImage(const std::string &path, double scale, double xmin, double xmax,
                                                        double ymin, double ymax);

        std::size_t rows() const
        {
            return rows_;
        }
        std::size_t cols() const
        {
            return cols_;
        }
        double x0() const
        {
            return x0_;
        }
        double y0() const
        {
            return y0_;
        }
        double dx() const
        {
            return dx_;
        }
        double dy() const
        {
            return dy_;
        }
        double minHeight() const
        {
            return min_;
        }
        double maxHeight() const
        {
            return max_;
        }

        /// Height of grid point (row, col), 0-based, unchecked.
        double at(std::size_t row, std::size_t col) const
        {
            return h_[row * cols_ + col];
        }
        const std::vector<double> &data() const
        {
            return h_;
        }

        /// The paper's nearest-grid-point lookup (see the file comment). NaN reads index 1.
        double nearest(double x, double y) const
        {
            return at(nearestIndex((y - y0_) / dy_ + 1.0, rows_), nearestIndex((x - x0_) / dx_ + 1.0, cols_));
        }

        /// Bilinear height (see the file comment).
        double height(double x, double y) const;

        /// Exactly `z >= height(x, y) + clearance`, usually without reading the heights: the
        /// bounds of the block of blockSize x blockSize cells that holds (x, y)'s cell (a small
        /// table that stays in the cache, where the heights are 8 MB for the paper's world)
        /// decide first, the bilinear height only when z lies within them.
        bool above(double x, double y, double z, double clearance) const;

        /// Exactly whether every point of the segment p-q is at least `clearance` above height(),
        /// each decided as above() decides a point. Within a cell height() is bilinear and the
        /// segment's coordinates are linear, so z - height() is a quadratic along the cell's piece
        /// of the segment: its least value lies at the piece's ends (p, q and the grid lines the
        /// segment crosses) or at the piece's one stationary point, and those are the points
        /// tested. A ridge or a saddle between two samples is not missed. False for a non-finite
        /// coordinate. Costs a few above() tests per cell the segment crosses. `startKnown`: the
        /// caller has already found p above (a chain of pieces), so p is not tested again.
        bool segmentAbove(const std::array<double, 3> &p, const std::array<double, 3> &q, double clearance,
                          bool startKnown = false) const;

        /// 0-based grid index of the reference's clamp(|round(u)|, 1, n).
        static std::size_t nearestIndex(double u, std::size_t n);

        /// An upper bound of height() over the box [xlo, xhi] x [ylo, yhi]: the largest grid
        /// value of the blocks of blockSize x blockSize cells the box touches (clamped to the
        /// grid like height()). Cheap; lets a motion skip fine terrain checks where it clearly
        /// flies above the ground.
        double maxOver(double xlo, double xhi, double ylo, double yhi) const;
        static constexpr std::size_t blockSize = 8;

        /// Bounds of what height() computes anywhere in the box [xlo, xhi] x [ylo, yhi]:
        /// lo <= height(x, y) <= hi, the rounding of height()'s arithmetic included (a margin of
        /// 1e-12 (1 + the largest |height|)), so that a test against them is as exact as
        /// height() itself. From a pyramid of block minima and maxima (blocks of blockSize x 2^L
        /// cells, the level whose blocks are at least the box's size: at most 2 x 2 of them), so
        /// a box of any size costs a few look-ups; the bounds are looser the larger the box.
        void boundsOver(double xlo, double xhi, double ylo, double yhi, double &lo, double &hi) const;

    private:
        /// One level of the pyramid: blocks of `span` x `span` cells, each with the least and the
        /// largest value of its grid points, its border's included.
        struct Level
        {
            std::size_t span, rows, cols;
            std::vector<double> lo, hi;
        };
        /// The grid point range [a, b] along one axis that a coordinate range [lo, hi] reads
        /// (clamped like height(); the whole axis for NaN).
        static void pointRange(double lo, double hi, double o, double d, std::size_t n, std::size_t &a, std::size_t &b);
        /// Level 0 from the heights, then each level from the one below (2 x 2 blocks each).
        void buildPyramid();
        /// The cell height() reads at (x, y): its grid point of least indices (row i, col j) and
        /// (x, y)'s fractions across it.
        void locate(double x, double y, std::size_t &i, std::size_t &j, double &tu, double &tv) const;
        /// segmentAbove() on the piece p + s (q - p), s in [s0, s1], that lies in one cell, its
        /// start already tested: the tests of its end and of its stationary point, where
        /// z - height() is least when it is not at an end.
        bool pieceAbove(const std::array<double, 3> &p, const std::array<double, 3> &q, double s0, double s1,
                        double clearance) const;
        /// height()'s interpolation in the cell of (i, j) at fractions (tu, tv).
        double bilinear(std::size_t i, std::size_t j, double tu, double tv) const;

        std::size_t rows_, cols_;
        std::vector<double> h_;
        double x0_, y0_, dx_, dy_;
        double min_{0}, max_{0};
        double invDx_{1}, invDy_{1};  ///< 1 / dx, 1 / dy (boundsOver())
        double margin_{0};            ///< boundsOver()'s allowance for height()'s rounding
        std::vector<Level> levels_;   ///< level L: blocks of blockSize x 2^L cells, up to one block
        /// Level 0's bounds with the margin, side by side (one cache line per look-up): block k's
        /// at 2k (least) and 2k + 1 (largest).
        std::vector<double> blockBounds_;
    };

    using TerrainPtr = std::shared_ptr<const Terrain>;
}  // namespace ompl_mcoa::worlds::uav
