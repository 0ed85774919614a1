#pragma once
/// \file Geometry.h
/// \brief The small formulas shared by the paper's cost and the OMPL objectives, written once:
/// the reference's point-to-segment distance (DistP2S.m) and its smoothness term J4 (MyCost.m).

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace ompl_mcoa::worlds::uav::geometry
{
    constexpr double pi = 3.14159265358979323846;
    constexpr double degPerRad = 180.0 / pi;  // Octave's atan2d: 180 ./ pi .* atan2(y, x)

    /// 2-D distance from (px, py) to the closed segment (ax, ay)-(bx, by), as DistP2S.m: the
    /// perpendicular distance when the foot lies on the segment, the nearer end otherwise, the
    /// distance to the point for a zero-length segment.
    inline double pointSegmentDistance(double px, double py, double ax, double ay, double bx, double by)
    {
        const double abx = bx - ax, aby = by - ay;
        const double dab = std::sqrt(abx * abx + aby * aby);
        if (dab == 0)
            return std::hypot(ax - px, ay - py);
        const double dotB = (ax - bx) * (px - bx) + (ay - by) * (py - by);
        const double dotA = abx * (px - ax) + aby * (py - ay);
        if (dotB * dotA >= 0)
            return std::fabs(abx * (py - ay) - aby * (px - ax)) / dab;
        return std::min(std::hypot(ax - px, ay - py), std::hypot(bx - px, by - py));
    }

    /// J4 of a polyline of N points (x, y, absolute z): at every interior point, the x-y turning
    /// angle when above turnMax plus the climb-angle change when above climbMax, in degrees
    /// (strict comparisons). A zero x-y segment is replaced by the nearest non-zero one before
    /// it (incoming) or after it (outgoing; the last segment when none), as the reference does;
    /// the altitude differences always come from the direct neighbours.
    inline double smoothness(const double *x, const double *y, const double *z, std::size_t N, double turnMax,
                             double climbMax)
    {
        // Two shortcuts that leave every result unchanged: (1) a node's outgoing climb angle is
        // the next node's incoming one whenever the segment between them is non-zero in x-y
        // (same inputs), so it is reused; (2) a turn whose tangent |s1 x s2| / (s1 . s2) is at
        // most 0.999 is below atan(0.999) = 44.97 degrees and is not computed when turnMax is
        // 45 or more.
        const bool skipSmallTurns = turnMax >= 45.0;
        double J4 = 0, prevClimb2 = 0;
        bool havePrev = false;
        for (std::size_t i = 0; i + 2 < N; ++i)
        {
            double s1x = 0, s1y = 0;
            for (std::size_t j = i + 1; j-- > 0;)
            {
                s1x = x[j + 1] - x[j];
                s1y = y[j + 1] - y[j];
                if (s1x != 0 || s1y != 0)
                    break;
            }
            double s2x = 0, s2y = 0;
            for (std::size_t j = i; j + 2 < N; ++j)
            {
                s2x = x[j + 2] - x[j + 1];
                s2y = y[j + 2] - y[j + 1];
                if (s2x != 0 || s2y != 0)
                    break;
            }
            // Segment i (into node i+1) is non-zero in x-y: then s1 is segment i itself, the
            // same inputs that gave the previous node's climb2.
            const bool direct = x[i + 1] != x[i] || y[i + 1] != y[i];
            const double climb1 = havePrev && direct ?
                                      prevClimb2 :
                                      degPerRad * std::atan2(z[i + 1] - z[i], std::sqrt(s1x * s1x + s1y * s1y));
            const double climb2 = degPerRad * std::atan2(z[i + 2] - z[i + 1], std::sqrt(s2x * s2x + s2y * s2y));
            prevClimb2 = climb2;
            havePrev = true;
            const double cr = std::fabs(s1x * s2y - s1y * s2x), dt = s1x * s2x + s1y * s2y;
            if (!(skipSmallTurns && dt > 0 && cr <= 0.999 * dt))
            {
                const double turn = degPerRad * std::atan2(cr, dt);
                if (std::fabs(turn) > turnMax)
                    J4 += std::fabs(turn);
            }
            const double dc = std::fabs(climb2 - climb1);
            if (dc > climbMax)
                J4 += dc;
        }
        return J4;
    }

    /// The paper's threat term for one (threat, segment) pair from the x-y distance d:
    /// 0 beyond `band` (R + drone + danger), jInf inside `collide` (R + drone), band - d between.
    inline double threatTerm(double d, double collide, double band, double jInf)
    {
        if (d > band)
            return 0;
        if (d < collide)
            return jInf;
        return band - d;
    }
}  // namespace ompl_mcoa::worlds::uav::geometry
