/// \file GridValidity.cpp
/// \brief Exact point and segment validity on a grid map (see GridValidity.h for the model).

#include "ompl_mcoa/worlds/grid/GridValidity.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

namespace ompl_mcoa::worlds::grid
{
    // ---------------------------------------------------------------------------------------
    // Exact orientation sign: a floating-point filter (Shewchuk's bound for orient2d) and, when
    // the filter cannot decide, an exact sum of the 16 partial products as a nonoverlapping
    // floating-point expansion (TwoSum / fma-based TwoProduct).
    // ---------------------------------------------------------------------------------------
    namespace
    {
        inline void twoSum(double a, double b, double &s, double &e)
        {
            s = a + b;
            const double bv = s - a;
            const double av = s - bv;
            e = (a - av) + (b - bv);
        }

        inline void twoProduct(double a, double b, double &p, double &e)
        {
            p = a * b;
            e = std::fma(a, b, -p);
        }

        // h = e + b for a nonoverlapping expansion e (increasing magnitude), zeros eliminated.
        int growExpansion(int n, const double *e, double b, double *h)
        {
            double q = b;
            int k = 0;
            for (int i = 0; i < n; ++i)
            {
                double s, err;
                twoSum(q, e[i], s, err);
                if (err != 0.0)
                    h[k++] = err;
                q = s;
            }
            if (q != 0.0 || k == 0)
                h[k++] = q;
            return k;
        }

        int exactOrientation(double ax, double ay, double bx, double by, double cx, double cy)
        {
            // (bx-ax)(cy-ay) - (by-ay)(cx-ax), each difference an exact 2-term expansion.
            double p[2], q[2], u[2], v[2];
            twoSum(bx, -ax, p[1], p[0]);
            twoSum(cy, -ay, q[1], q[0]);
            twoSum(by, -ay, u[1], u[0]);
            twoSum(cx, -ax, v[1], v[0]);
            double terms[16];
            int t = 0;
            for (int i = 0; i < 2; ++i)
                for (int j = 0; j < 2; ++j)
                {
                    twoProduct(p[i], q[j], terms[t], terms[t + 1]);
                    t += 2;
                    double hi, lo;
                    twoProduct(u[i], v[j], hi, lo);
                    terms[t++] = -hi;
                    terms[t++] = -lo;
                }
            double bufA[40], bufB[40];
            double *cur = bufA, *nxt = bufB;
            int n = 0;
            for (double term : terms)
            {
                if (term == 0.0)
                    continue;
                n = growExpansion(n, cur, term, nxt);
                std::swap(cur, nxt);
            }
            if (n == 0)
                return 0;
            const double top = cur[n - 1];
            return top > 0.0 ? 1 : (top < 0.0 ? -1 : 0);
        }

        inline bool isInteger(double v)
        {
            return v == std::floor(v);
        }

        // Index of the unit interval entered when moving from v in direction s (+1/-1).
        inline long entryIndex(double v, int s)
        {
            const double f = std::floor(v);
            if (v == f)
                return static_cast<long>(s > 0 ? f : f - 1.0);
            return static_cast<long>(f);
        }
    }  // namespace

    int orientationSign(double ax, double ay, double bx, double by, double cx, double cy)
    {
        const double left = (bx - ax) * (cy - ay);
        const double right = (by - ay) * (cx - ax);
        const double det = left - right;
        // Shewchuk's ccwerrboundA = (3 + 16 eps) eps with eps = 2^-53.
        constexpr double eps = 1.1102230246251565e-16;
        constexpr double bound = (3.0 + 16.0 * eps) * eps;
        const double errbound = bound * (std::fabs(left) + std::fabs(right));
        if (det > errbound)
            return 1;
        if (-det > errbound)
            return -1;
        return exactOrientation(ax, ay, bx, by, cx, cy);
    }

    // ---------------------------------------------------------------------------------------
    GridValidity::GridValidity(GridMapPtr map) : map_(std::move(map))
    {
        if (!map_)
            throw std::invalid_argument("GridValidity: null map");
    }

    bool GridValidity::vertexValid(long k, long m) const
    {
        const GridMap &g = *map_;
        const bool a = g.blocked(k - 1, m - 1), b = g.blocked(k, m - 1);
        const bool c = g.blocked(k - 1, m), d = g.blocked(k, m);
        return !(a && d) && !(b && c);
    }

    bool GridValidity::pointValid(double x, double y) const
    {
        const GridMap &g = *map_;
        // Also rejects NaN (comparisons are false).
        if (!(x >= 0.0 && y >= 0.0 && x <= g.width() && y <= g.height()))
            return false;
        const double fx = std::floor(x), fy = std::floor(y);
        const long c = static_cast<long>(fx), r = static_cast<long>(fy);
        const bool ix = x == fx, iy = y == fy;
        if (!ix && !iy)
            return g.free(c, r);
        if (ix && !iy)
            return g.free(c - 1, r) || g.free(c, r);
        if (!ix && iy)
            return g.free(c, r - 1) || g.free(c, r);
        return vertexValid(c, r);
    }

    // A segment with constant x (vertical) or constant y; `fixed` is that coordinate and the
    // moving one goes from a0 to a1 (a0 != a1). Both endpoints are already known to be valid.
    bool GridValidity::axisSegmentValid(double fixed, double a0, double a1, bool vertical, std::size_t *steps) const
    {
        const GridMap &g = *map_;
        const int s = a1 > a0 ? 1 : -1;
        long i = entryIndex(a0, s);  // index along the moving axis
        const bool onLine = isInteger(fixed);
        const long k = static_cast<long>(std::floor(fixed));
        // cell(j, i) in (col, row) order whichever axis moves
        auto blockedAt = [&](long across, long along)
        { return vertical ? g.blocked(across, along) : g.blocked(along, across); };
        std::size_t n = 0;
        for (;;)
        {
            ++n;
            if (onLine)
            {
                // Running along the grid line `fixed`: the unit edge needs a free cell on one side.
                if (blockedAt(k - 1, i) && blockedAt(k, i))
                    break;
            }
            else if (blockedAt(k, i))
                break;
            const double next = s > 0 ? static_cast<double>(i + 1) : static_cast<double>(i);
            const bool reached = s > 0 ? a1 > next : a1 < next;
            if (!reached)
            {
                if (steps)
                    *steps = n;
                return true;
            }
            if (onLine)
            {
                const long m = static_cast<long>(next);
                if (!(vertical ? vertexValid(k, m) : vertexValid(m, k)))
                    break;
            }
            i += s;
        }
        if (steps)
            *steps = n;
        return false;
    }

    bool GridValidity::segmentValid(double x0, double y0, double x1, double y1, std::size_t *cellsVisited) const
    {
        if (cellsVisited)
            *cellsVisited = 0;
        if (!pointValid(x0, y0) || !pointValid(x1, y1))
            return false;
        if (x0 == x1 && y0 == y1)
            return true;
        if (x0 == x1)
            return axisSegmentValid(x0, y0, y1, true, cellsVisited);
        if (y0 == y1)
            return axisSegmentValid(y0, x0, x1, false, cellsVisited);

        const GridMap &g = *map_;
        const int sx = x1 > x0 ? 1 : -1, sy = y1 > y0 ? 1 : -1;
        long c = entryIndex(x0, sx), r = entryIndex(y0, sy);
        std::size_t n = 0;
        bool ok = true;
        for (;;)
        {
            ++n;
            if (g.blocked(c, r))
            {
                ok = false;
                break;
            }
            // The next vertical line x = X and horizontal line y = Y the segment would cross.
            const double X = static_cast<double>(sx > 0 ? c + 1 : c);
            const double Y = static_cast<double>(sy > 0 ? r + 1 : r);
            const bool reachX = sx > 0 ? x1 > X : x1 < X;  // strictly before the end point
            const bool reachY = sy > 0 ? y1 > Y : y1 < Y;
            if (!reachX && !reachY)
                break;  // the segment ends in (the closure of) this cell
            if (reachX && !reachY)
            {
                c += sx;
                continue;
            }
            if (!reachX && reachY)
            {
                r += sy;
                continue;
            }
            // Both lines are crossed before the end: which first? sign(tY - tX) equals
            // sign(orient(P0, P1, (X, Y))) * sx * sy.
            const int o = orientationSign(x0, y0, x1, y1, X, Y) * sx * sy;
            if (o > 0)
                c += sx;
            else if (o < 0)
                r += sy;
            else
            {
                // Exactly through the vertex (X, Y): the vertex itself must be free space.
                if (!vertexValid(static_cast<long>(X), static_cast<long>(Y)))
                {
                    ok = false;
                    break;
                }
                c += sx;
                r += sy;
            }
        }
        if (cellsVisited)
            *cellsVisited = n;
        return ok;
    }

    // ---------------------------------------------------------------------------------------
    namespace
    {
        inline const double *xy(const ompl::base::State *s)
        {
            return s->as<ompl::base::RealVectorStateSpace::StateType>()->values;
        }
    }  // namespace

    std::size_t GridValidity::invalidSamples(const ompl::base::StateSpace &space, const ompl::base::State *a,
                                             const ompl::base::State *b, std::size_t n, ompl::base::State *probe,
                                             const std::function<void()> &poll) const
    {
        // The samples one by one, as the generic loop makes them, without its two virtual calls
        // per sample (SpaceInformation::isValid, then isValid()): a sample's test costs about
        // as much as they do. Runs decided by a summed-area table of the blocked cells were
        // tried and were slower: on these maps a run's neighbourhood is seldom all free or all
        // blocked, and its two end samples cost more than the tests they save.
        std::size_t bad = 0;
        for (std::size_t j = 0; j < n; ++j)
        {
            if ((j + 1) % kSamplesPerPoll == 0)
                poll();
            space.interpolate(a, b, (static_cast<double>(j) + 0.5) / static_cast<double>(n), probe);
            const double *v = xy(probe);
            bad += !pointValid(v[0], v[1]);
        }
        return bad;
    }

    double GridValidity::clearance(double x, double y, double cap) const
    {
        const GridMap &g = *map_;
        const long w = g.width(), h = g.height();
        double best = std::min({x, y, static_cast<double>(w) - x, static_cast<double>(h) - y, cap});
        if (!(best > 0))
            return 0.0;  // on or outside the border (or NaN)
        const long cx = static_cast<long>(std::floor(x)), cy = static_cast<long>(std::floor(y));
        for (long k = 0; k < std::max(w, h); ++k)
        {
            // Every cell of ring k is at least k - 1 away from the point.
            if (k >= 1 && static_cast<double>(k - 1) >= best)
                break;
            for (long r = cy - k; r <= cy + k; ++r)
                for (long c = cx - k; c <= cx + k; ++c)
                {
                    if (std::max(std::labs(r - cy), std::labs(c - cx)) != k)
                        continue;
                    // Cells outside the map are already covered by the border distance.
                    if (c < 0 || r < 0 || c >= w || r >= h || g.free(c, r))
                        continue;
                    const double dx = std::max({static_cast<double>(c) - x, 0.0, x - static_cast<double>(c + 1)});
                    const double dy = std::max({static_cast<double>(r) - y, 0.0, y - static_cast<double>(r + 1)});
                    best = std::min(best, std::hypot(dx, dy));
                }
        }
        return best;
    }

    GridStateValidityChecker::GridStateValidityChecker(const ompl::base::SpaceInformationPtr &si, GridValidity validity)
      : ompl::base::StateValidityChecker(si), validity_(std::move(validity))
    {
    }

    bool GridStateValidityChecker::isValid(const ompl::base::State *state) const
    {
        const double *v = xy(state);
        return validity_.pointValid(v[0], v[1]);
    }

    std::size_t GridStateValidityChecker::invalidSamples(const ompl::base::StateSpace &space,
                                                         const ompl::base::State *a, const ompl::base::State *b,
                                                         std::size_t n, ompl::base::State *probe,
                                                         const std::function<void()> &poll) const
    {
        return validity_.invalidSamples(space, a, b, n, probe, poll);
    }

    double GridStateValidityChecker::clearance(const ompl::base::State *state) const
    {
        const double *v = xy(state);
        return validity_.clearance(v[0], v[1]);
    }

    GridMotionValidator::GridMotionValidator(const ompl::base::SpaceInformationPtr &si, GridValidity validity)
      : ompl::base::MotionValidator(si), validity_(std::move(validity))
    {
    }

    bool GridMotionValidator::checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const
    {
        const double *a = xy(s1), *b = xy(s2);
        const bool ok = validity_.segmentValid(a[0], a[1], b[0], b[1]);
        if (ok)
            ++valid_;
        else
            ++invalid_;
        return ok;
    }

    bool GridMotionValidator::checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                                          std::pair<ompl::base::State *, double> &lastValid) const
    {
        const double *a = xy(s1), *b = xy(s2);
        if (validity_.segmentValid(a[0], a[1], b[0], b[1]))
        {
            ++valid_;
            return true;
        }
        ++invalid_;
        double lo = 0.0, hi = 1.0;
        if (validity_.pointValid(a[0], a[1]))
        {
            for (int it = 0; it < 40 && hi - lo > 1e-12; ++it)
            {
                const double mid = 0.5 * (lo + hi);
                const double px = a[0] + mid * (b[0] - a[0]), py = a[1] + mid * (b[1] - a[1]);
                if (validity_.segmentValid(a[0], a[1], px, py))
                    lo = mid;
                else
                    hi = mid;
            }
        }
        if (lastValid.first != nullptr)
            si_->getStateSpace()->interpolate(s1, s2, lo, lastValid.first);
        lastValid.second = lo;
        return false;
    }
}  // namespace ompl_mcoa::worlds::grid
