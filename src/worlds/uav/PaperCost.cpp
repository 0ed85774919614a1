#include "ompl_mcoa/worlds/uav/PaperCost.h"

#include "ompl_mcoa/worlds/uav/Geometry.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#ifdef OMPL_MCOA_HAVE_XSIMD_KERNELS
#include <xsimd/config/xsimd_cpuid.hpp>
#endif

#include "PaperCostKernel.h"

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

        /// One (threat, segment) pair that passed the box test: the reference's distance and band.
        void addPairTerm(double cx, double cy, double collide, double band, double jInf, double ax, double ay,
                         double bx, double by, double &J2, unsigned &collisions)
        {
            const double dist = geometry::pointSegmentDistance(cx, cy, ax, ay, bx, by);
            if (dist > band)
                return;
            if (dist < collide)
            {
                J2 += jInf;
                ++collisions;
            }
            else
                J2 += band - dist;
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
            threats_.push_back(
                {c.x, c.y, c.radius + world.droneRadius, c.radius + world.droneRadius + world.dangerMargin});
        for (const Threat &c : threats_)
            cx_.push_back(c.x), cy_.push_back(c.y), collide_.push_back(c.collide), band_.push_back(c.band);
        if (threats_.size() > bucketThreshold)
            buildBuckets();
        kernel_ = bestKernel();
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

    void PaperCost::buildBuckets()
    {
        // Buckets of threat centres on a square grid over the centres' box; a centre outside
        // the map still lands in an edge bucket, which the clamped query ranges reach.
        double x0 = threats_[0].x, x1 = x0, y0 = threats_[0].y, y1 = y0;
        maxBand_ = 0;
        for (const Threat &c : threats_)
        {
            x0 = std::min(x0, c.x), x1 = std::max(x1, c.x), y0 = std::min(y0, c.y), y1 = std::max(y1, c.y);
            maxBand_ = std::max(maxBand_, c.band);
        }
        const double extent = std::max({x1 - x0, y1 - y0, 1e-9});
        bucketSize_ = std::max(extent / 64.0, 1e-9);
        bucketX0_ = x0;
        bucketY0_ = y0;
        bucketCols_ = static_cast<std::size_t>(std::floor((x1 - x0) / bucketSize_)) + 1;
        bucketRows_ = static_cast<std::size_t>(std::floor((y1 - y0) / bucketSize_)) + 1;
        std::vector<std::size_t> cell(threats_.size());
        bucketStart_.assign(bucketCols_ * bucketRows_ + 1, 0);
        for (std::size_t i = 0; i < threats_.size(); ++i)
        {
            const auto c = std::min(bucketCols_ - 1, static_cast<std::size_t>((threats_[i].x - x0) / bucketSize_));
            const auto r = std::min(bucketRows_ - 1, static_cast<std::size_t>((threats_[i].y - y0) / bucketSize_));
            cell[i] = r * bucketCols_ + c;
            ++bucketStart_[cell[i] + 1];
        }
        for (std::size_t b = 0; b + 1 < bucketStart_.size(); ++b)
            bucketStart_[b + 1] += bucketStart_[b];
        bucketThreat_.assign(threats_.size(), 0);
        std::vector<std::size_t> fill(bucketStart_.begin(), bucketStart_.end() - 1);
        for (std::size_t i = 0; i < threats_.size(); ++i)
            bucketThreat_[fill[cell[i]]++] = i;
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
            double sp, cp, sf, cf;
            ::sincos(psi[i], &sp, &cp);  // glibc: the same values as sin() and cos(), one call
            ::sincos(phi[i], &sf, &cf);
            px[i + 1] = clampRef(px[i] + r[i] * cp * sf, w.xmin, w.xmax);
            py[i + 1] = clampRef(py[i] + r[i] * cp * cf, w.ymin, w.ymax);
            pz[i + 1] = clampRef(pz[i] + r[i] * sp, w.altitudeMin, w.altitudeMax);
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
        // Through the selected kernel, so that the points are the ones its cost saw.
        const std::size_t N = n_ + 2;
        double p[4 * (maxWaypoints + 2)];
        kernel::Terms t;
        evaluatePaths(block, 1, &t, p);
        std::vector<PaperPathPoint> out(N);
        for (std::size_t k = 0; k < N; ++k)
            out[k] = {p[k], p[N + k], p[2 * N + k], p[3 * N + k]};
        return out;
    }

    void PaperCost::threatTerm(const double *px, const double *py, std::size_t N, double &J2,
                               unsigned &collisions) const
    {
        // One (threat, segment) pair: a cheap exact reject first (a centre outside the
        // segment's box grown by the band lies farther than the band: the term is 0), then the
        // reference's distance and band.
        auto pair = [&](const Threat &c, std::size_t j)
        {
            const double ax = px[j], ay = py[j], bx = px[j + 1], by = py[j + 1];
            if (c.x < std::min(ax, bx) - c.band || c.x > std::max(ax, bx) + c.band || c.y < std::min(ay, by) - c.band ||
                c.y > std::max(ay, by) + c.band)
                return;
            addPairTerm(c.x, c.y, c.collide, c.band, world_.jInf, ax, ay, bx, by, J2, collisions);
        };
        if (bucketCols_ == 0)
        {
            // Threats outer, segments inner: the reference's summation order, bit for bit.
            for (const Threat &c : threats_)
                for (std::size_t j = 0; j + 1 < N; ++j)
                    pair(c, j);
            return;
        }
        // Many threats: per segment, only the buckets its box grown by the largest band meets
        // (same terms; summed segment by segment, so the last bits may differ).
        for (std::size_t j = 0; j + 1 < N; ++j)
        {
            const auto range = [&](double lo, double hi, double o, std::size_t n, std::size_t &i0, std::size_t &i1)
            {
                const double top = static_cast<double>(n - 1);
                i0 = static_cast<std::size_t>(std::clamp(std::floor((lo - o) / bucketSize_), 0.0, top));
                i1 = static_cast<std::size_t>(std::clamp(std::floor((hi - o) / bucketSize_), 0.0, top));
            };
            std::size_t c0, c1, r0, r1;
            range(std::min(px[j], px[j + 1]) - maxBand_, std::max(px[j], px[j + 1]) + maxBand_, bucketX0_, bucketCols_,
                  c0, c1);
            range(std::min(py[j], py[j + 1]) - maxBand_, std::max(py[j], py[j + 1]) + maxBand_, bucketY0_, bucketRows_,
                  r0, r1);
            for (std::size_t r = r0; r <= r1; ++r)
                for (std::size_t c = c0; c <= c1; ++c)
                {
                    const std::size_t b = r * bucketCols_ + c;
                    for (std::size_t k = bucketStart_[b]; k < bucketStart_[b + 1]; ++k)
                        pair(threats_[bucketThreat_[k]], j);
                }
        }
    }

    kernel::Terms PaperCost::scalarUav(const double *block, double *pts) const
    {
        double px[maxWaypoints + 2], py[maxWaypoints + 2], pz[maxWaypoints + 2], pa[maxWaypoints + 2];
        const std::size_t N = decodeInto(block, px, py, pz, pa);
        const World &w = world_;
        kernel::Terms t{0, 0, 0, 0, 0, 0};
        if (pts)
            for (std::size_t k = 0; k < N; ++k)
                pts[k] = px[k], pts[N + k] = py[k], pts[2 * N + k] = pz[k], pts[3 * N + k] = pa[k];

        // J1: 3-D length with absolute altitudes.
        for (std::size_t i = 0; i + 1 < N; ++i)
        {
            const double dx = px[i + 1] - px[i], dy = py[i + 1] - py[i], dz = pa[i + 1] - pa[i];
            t.J1 += std::sqrt(dx * dx + dy * dy + dz * dz);
        }
        threatTerm(px, py, N, t.J2, t.collisions);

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

    const char *toString(PaperCostKernel k)
    {
        switch (k)
        {
            case PaperCostKernel::Scalar:
                return "scalar";
            case PaperCostKernel::Avx2:
                return "avx2";
            case PaperCostKernel::Avx512:
                return "avx512";
        }
        return "?";
    }

    bool PaperCost::kernelAvailable(PaperCostKernel k)
    {
        if (k == PaperCostKernel::Scalar)
            return true;
#ifdef OMPL_MCOA_HAVE_XSIMD_KERNELS
        const auto cpu = xsimd::available_architectures();  // CPUID and the OS's saved registers
        if (k == PaperCostKernel::Avx2)
            return kernel::avx2Kernel() && cpu.avx2 && cpu.fma3_avx2;
        if (k == PaperCostKernel::Avx512)
            return kernel::avx512Kernel() && cpu.avx512f && cpu.avx512cd && cpu.avx512dq && cpu.avx512bw;
#endif
        return false;
    }

    PaperCostKernel PaperCost::bestKernel()
    {
        static const PaperCostKernel best = kernelAvailable(PaperCostKernel::Avx512) ? PaperCostKernel::Avx512 :
                                            kernelAvailable(PaperCostKernel::Avx2)   ? PaperCostKernel::Avx2 :
                                                                                       PaperCostKernel::Scalar;
        return best;
    }

    void PaperCost::setKernel(PaperCostKernel k)
    {
        if (!kernelAvailable(k))
            throw std::invalid_argument(
                std::string("PaperCost: the ") + toString(k) +
                " kernel is not available on this CPU or build (best: " + toString(bestKernel()) + ")");
        kernel_ = k;
    }

    void PaperCost::evaluatePaths(const double *paths, std::size_t count, kernel::Terms *out, double *pts) const
    {
        const std::size_t b = blockSize(), N = n_ + 2;
        if (kernel_ == PaperCostKernel::Scalar)
        {
            for (std::size_t k = 0; k < count; ++k)
                out[k] = scalarUav(paths + k * b, pts ? pts + k * 4 * N : nullptr);
            return;
        }
        const World &w = world_;
        const Terrain &T = *terrain_;
        kernel::Setup s{n_,
                        w.start[0],
                        w.start[1],
                        w.start[2],
                        w.goal[0],
                        w.goal[1],
                        w.goal[2],
                        w.xmin,
                        w.xmax,
                        w.ymin,
                        w.ymax,
                        w.altitudeMin,
                        w.altitudeMax,
                        w.jInf,
                        w.turnMax,
                        w.climbMax,
                        w.weights.length,
                        w.weights.threat,
                        w.weights.altitude,
                        w.weights.smoothness,
                        T.data().data(),
                        T.rows(),
                        T.cols(),
                        T.x0(),
                        T.y0(),
                        T.dx(),
                        T.dy(),
                        threats_.size(),
                        cx_.data(),
                        cy_.data(),
                        collide_.data(),
                        band_.data(),
                        nullptr,
                        this};
        if (bucketCols_ != 0)
            s.bucketedJ2 = [](const void *self, const double *px, const double *py, std::size_t n, double &J2,
                              unsigned &c) { static_cast<const PaperCost *>(self)->threatTerm(px, py, n, J2, c); };
        const kernel::Function f = kernel_ == PaperCostKernel::Avx512 ? kernel::avx512Kernel() : kernel::avx2Kernel();
        f(s, paths, count, out, pts);
    }

    PaperCostTerms PaperCost::evaluateUav(const double *block) const
    {
        kernel::Terms t;
        evaluatePaths(block, 1, &t, nullptr);
        return {t.J1, t.J2, t.J3, t.J4, t.cost, t.collisions};
    }

    void PaperCost::batchFitness(const double *X, std::size_t n, double *out) const
    {
        // Chunks of whole points, at most 256 paths (5 UAVs: 51 points) on the stack.
        constexpr std::size_t maxPaths = 256;
        kernel::Terms t[maxPaths];
        const std::size_t per = std::max<std::size_t>(1, maxPaths / uavs_);
        if (uavs_ > maxPaths)
        {
            for (std::size_t i = 0; i < n; ++i)
            {
                out[i] = 0;
                for (unsigned u = 0; u < uavs_; ++u)
                {
                    evaluatePaths(X + i * dimension() + u * blockSize(), 1, t, nullptr);
                    out[i] += t[0].cost;
                }
            }
            return;
        }
        for (std::size_t i = 0; i < n; i += per)
        {
            const std::size_t m = std::min(per, n - i);
            evaluatePaths(X + i * dimension(), m * uavs_, t, nullptr);
            for (std::size_t p = 0; p < m; ++p)
            {
                double sum = 0;
                for (unsigned u = 0; u < uavs_; ++u)
                    sum += t[p * uavs_ + u].cost;
                out[i + p] = sum;
            }
        }
    }

    double PaperCost::fitness(const double *x) const
    {
        double v;
        batchFitness(x, 1, &v);
        return v;
    }

    std::vector<PaperCostTerms> PaperCost::evaluateAll(const double *x) const
    {
        std::vector<kernel::Terms> t(uavs_);
        evaluatePaths(x, uavs_, t.data(), nullptr);
        std::vector<PaperCostTerms> out;
        for (const kernel::Terms &u : t)
            out.push_back({u.J1, u.J2, u.J3, u.J4, u.cost, u.collisions});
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
