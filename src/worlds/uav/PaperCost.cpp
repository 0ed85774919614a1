#include "ompl_mcoa/worlds/uav/PaperCost.h"

#include "ompl_mcoa/worlds/uav/Geometry.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ompl_mcoa::worlds::uav
{
    namespace
    {
        constexpr double kPi = geometry::pi;

        inline double clampRef(double v, double lo, double hi)
        {
            // The reference: if v > max, v = max; if v < min, v = min (NaN passes through).
            if (v > hi)
                v = hi;
            if (v < lo)
                v = lo;
            return v;
        }
    }  // namespace

    PaperCost::PaperCost(const World &world, unsigned uavs)
      : world_(world), terrain_(world.terrain.get()), uavs_(uavs == 0 ? world.uavs : uavs), n_(world.waypoints)
    {
        if (!terrain_)
            throw std::invalid_argument("PaperCost: the world has no terrain");
        if (n_ < 1 || n_ > maxWaypoints)
            throw std::invalid_argument("PaperCost: waypoints must be in 1.." + std::to_string(maxWaypoints));
        if (uavs_ < 1)
            throw std::invalid_argument("PaperCost: at least one UAV");
        for (const auto &c : world.threats)
            threats_.push_back({c.x, c.y, c.radius + world.droneRadius,
                                c.radius + world.droneRadius + world.dangerMargin});
        const auto &S = world.start, &G = world.goal;
        const double dx = G[0] - S[0], dy = G[1] - S[1], dz = G[2] - S[2];
        const double rmax = 2 * std::sqrt(dx * dx + dy * dy + dz * dz) / n_;
        const double angle = kPi / 4;
        const double phi0 = std::atan2(dy, dx);
        std::vector<double> lo, hi;
        for (unsigned i = 0; i < n_; ++i)
            lo.push_back(0.0), hi.push_back(rmax);
        for (unsigned i = 0; i < n_; ++i)
            lo.push_back(-angle), hi.push_back(angle);
        for (unsigned i = 0; i < n_; ++i)
            lo.push_back(phi0 - angle), hi.push_back(phi0 + angle);
        for (unsigned u = 0; u < uavs_; ++u)
        {
            lower_.insert(lower_.end(), lo.begin(), lo.end());
            upper_.insert(upper_.end(), hi.begin(), hi.end());
        }
    }

    std::string PaperCost::name() const
    {
        return "uav-paper-cost(" + std::to_string(uavs_) + " UAV" + (uavs_ == 1 ? "" : "s") + ")";
    }

    std::size_t PaperCost::decodeInto(const double *b, double *px, double *py, double *pz, double *pa) const
    {
        const double *r = b, *psi = b + n_, *phi = b + 2 * n_;
        const World &w = world_;
        px[0] = w.start[0];
        py[0] = w.start[1];
        pz[0] = w.start[2];
        for (unsigned i = 0; i < n_; ++i)
        {
            const double cp = std::cos(psi[i]);
            px[i + 1] = clampRef(px[i] + r[i] * cp * std::sin(phi[i]), w.xmin, w.xmax);
            py[i + 1] = clampRef(py[i] + r[i] * cp * std::cos(phi[i]), w.ymin, w.ymax);
            pz[i + 1] = clampRef(pz[i] + r[i] * std::sin(psi[i]), w.altitudeMin, w.altitudeMax);
        }
        const std::size_t N = n_ + 2;
        px[N - 1] = w.goal[0];
        py[N - 1] = w.goal[1];
        pz[N - 1] = w.goal[2];
        for (std::size_t k = 0; k < N; ++k)
            pa[k] = pz[k] + terrain_->nearest(px[k], py[k]);
        return N;
    }

    std::vector<PaperPathPoint> PaperCost::decode(const double *block) const
    {
        double px[maxWaypoints + 2], py[maxWaypoints + 2], pz[maxWaypoints + 2], pa[maxWaypoints + 2];
        const std::size_t N = decodeInto(block, px, py, pz, pa);
        std::vector<PaperPathPoint> out(N);
        for (std::size_t k = 0; k < N; ++k)
            out[k] = {px[k], py[k], pz[k], pa[k]};
        return out;
    }

    PaperCostTerms PaperCost::evaluateUav(const double *block) const
    {
        double px[maxWaypoints + 2], py[maxWaypoints + 2], pz[maxWaypoints + 2], pa[maxWaypoints + 2];
        const std::size_t N = decodeInto(block, px, py, pz, pa);
        const World &w = world_;
        PaperCostTerms t;

        // J1: 3-D length with absolute altitudes.
        for (std::size_t i = 0; i + 1 < N; ++i)
        {
            const double dx = px[i + 1] - px[i], dy = py[i + 1] - py[i], dz = pa[i + 1] - pa[i];
            t.J1 += std::sqrt(dx * dx + dy * dy + dz * dz);
        }

        // J2: threats outer, segments inner (the reference's summation order).
        for (const Threat &c : threats_)
        {
            for (std::size_t j = 0; j + 1 < N; ++j)
            {
                const double ax = px[j], ay = py[j], bx = px[j + 1], by = py[j + 1];
                // Cheap exact reject: a centre outside the segment's box grown by the band
                // lies farther than the band from the segment (the term is 0).
                if (c.x < std::min(ax, bx) - c.band || c.x > std::max(ax, bx) + c.band ||
                    c.y < std::min(ay, by) - c.band || c.y > std::max(ay, by) + c.band)
                    continue;
                const double dist = geometry::pointSegmentDistance(c.x, c.y, ax, ay, bx, by);
                if (dist > c.band)
                    continue;
                if (dist < c.collide)
                {
                    t.J2 += w.jInf;
                    ++t.collisions;
                }
                else
                    t.J2 += c.band - dist;
            }
        }

        // J3: waypoints only.
        const double mid = (w.altitudeMax + w.altitudeMin) / 2;
        for (std::size_t i = 1; i + 1 < N; ++i)
            t.J3 += pz[i] < 0 ? w.jInf : std::fabs(pz[i] - mid);

        // J4: interior points, with the reference's search for non-zero x-y segments.
        t.J4 = geometry::smoothness(px, py, pa, N, w.turnMax, w.climbMax);

        const Weights &W = w.weights;
        t.cost = W.length * t.J1 + W.threat * t.J2 + W.altitude * t.J3 + W.smoothness * t.J4;
        return t;
    }

    double PaperCost::fitness(const double *x) const
    {
        double sum = 0;
        const std::size_t b = blockSize();
        for (unsigned u = 0; u < uavs_; ++u)
            sum += evaluateUav(x + u * b).cost;
        return sum;
    }

    std::vector<PaperCostTerms> PaperCost::evaluateAll(const double *x) const
    {
        std::vector<PaperCostTerms> out;
        for (unsigned u = 0; u < uavs_; ++u)
            out.push_back(evaluateUav(x + u * blockSize()));
        return out;
    }

    PaperCostTerms PaperCost::evaluate(const double *x) const
    {
        PaperCostTerms s;
        for (const auto &t : evaluateAll(x))
        {
            s.J1 += t.J1;
            s.J2 += t.J2;
            s.J3 += t.J3;
            s.J4 += t.J4;
            s.cost += t.cost;
            s.collisions += t.collisions;
        }
        return s;
    }
}  // namespace ompl_mcoa::worlds::uav
