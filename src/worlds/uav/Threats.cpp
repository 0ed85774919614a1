#include "ompl_mcoa/worlds/uav/Threats.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>

#include "ompl_mcoa/worlds/uav/Geometry.h"

namespace ompl_mcoa::worlds::uav
{
    namespace
    {
        constexpr double inf = std::numeric_limits<double>::infinity();

        /// The [t0, t1] part of a + t(b - a), t in [0, 1], whose z lies in [zl, zh]; false when empty.
        bool clipZ(const Point3 &a, const Point3 &b, double zl, double zh, double &t0, double &t1)
        {
            t0 = 0;
            t1 = 1;
            const double dz = b[2] - a[2];
            if (dz == 0)
                return a[2] >= zl && a[2] <= zh;
            double u0 = (zl - a[2]) / dz, u1 = (zh - a[2]) / dz;
            if (u0 > u1)
                std::swap(u0, u1);
            t0 = std::max(0.0, u0);
            t1 = std::min(1.0, u1);
            return t0 <= t1;
        }
        Point3 lerp(const Point3 &a, const Point3 &b, double t)
        {
            return {a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])};
        }
        /// Query object of the broadphase, one per thread (the manager's traversal is const).
        fcl::CollisionObjectd &queryBox(const Point3 &a, const Point3 &b, double margin, double zmargin)
        {
            thread_local auto box = std::make_shared<fcl::Boxd>(1.0, 1.0, 1.0);
            thread_local fcl::CollisionObjectd obj(box);
            box->side = fcl::Vector3d(std::fabs(b[0] - a[0]) + 2 * margin, std::fabs(b[1] - a[1]) + 2 * margin,
                                      std::fabs(b[2] - a[2]) + 2 * zmargin);
            box->computeLocalAABB();
            obj.setTransform(
                fcl::Transform3d(fcl::Translation3d(0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2]))));
            obj.setUserData(nullptr);
            obj.computeAABB();
            return obj;
        }
        template <typename F>
        struct CallbackData
        {
            F *f;
            static bool call(fcl::CollisionObjectd *o1, fcl::CollisionObjectd *o2, void *cdata)
            {
                auto *self = static_cast<CallbackData *>(cdata);
                void *u = o1->getUserData() ? o1->getUserData() : o2->getUserData();
                if (!u)
                    return false;
                return (*self->f)(reinterpret_cast<std::size_t>(u) - 1);
            }
        };
    }  // namespace

    namespace
    {
        /// The offset (ex, ey) from the axis (cx, cy) to the closest point of a-b in x-y:
        /// axisSegmentDistance() is its hypot.
        void axisOffset(double cx, double cy, const Point3 &a, const Point3 &b, double &ex, double &ey)
        {
            const double dx = b[0] - a[0], dy = b[1] - a[1];
            const double L2 = dx * dx + dy * dy;
            double t = 0;
            if (L2 > 0)
                t = std::clamp(((cx - a[0]) * dx + (cy - a[1]) * dy) / L2, 0.0, 1.0);
            ex = a[0] + t * dx - cx;
            ey = a[1] + t * dy - cy;
        }

        /// Exactly axisSegmentDistance(cx, cy, a, b) < R, mostly without the (slow) hypot: the
        /// sum of squares, off by a relative 2^-52 at most, decides unless it lies within a
        /// relative 1e-12 of R^2 (hypot is within an ulp of the true distance). R^2 must not
        /// underflow for that, so a tiny R always takes hypot.
        bool axisCloserThan(double cx, double cy, const Point3 &a, const Point3 &b, double R)
        {
            double ex, ey;
            axisOffset(cx, cy, a, b, ex, ey);
            if (R > 1e-100 && R < 1e100)
            {
                const double s = ex * ex + ey * ey, R2 = R * R;
                if (s > R2 * (1 + 1e-12))
                    return false;
                if (s < R2 * (1 - 1e-12))
                    return true;
            }
            return std::hypot(ex, ey) < R;
        }
    }  // namespace

    double axisSegmentDistance(double cx, double cy, const Point3 &a, const Point3 &b)
    {
        double ex, ey;
        axisOffset(cx, cy, a, b, ex, ey);
        return std::hypot(ex, ey);
    }

    ThreatField::ThreatField(std::vector<Cylinder> cylinders, double inflation, double zlo, double zhi)
      : cyl_(std::move(cylinders)), inflation_(inflation), zlo_(zlo), zhi_(zhi)
    {
        if (!(inflation_ >= 0))
            throw std::invalid_argument("threats: inflation (drone radius) must be >= 0");
        if (!(zhi_ > zlo_))
            throw std::invalid_argument("threats: empty z range");
        std::vector<fcl::CollisionObjectd *> raw;
        for (std::size_t i = 0; i < cyl_.size(); ++i)
        {
            const Cylinder &c = cyl_[i];
            if (!(c.radius >= 0))
                throw std::invalid_argument("threats[" + std::to_string(i) + "].radius must be >= 0");
            const double lo = std::max(c.zmin, zlo_ - 1) - inflation_;
            const double hi = std::min(c.zmax, zhi_ + 1) + inflation_;
            const double h = std::max(hi - lo, 1e-9);
            auto geom = std::make_shared<fcl::Cylinderd>(c.radius + inflation_, h);
            auto obj = std::make_unique<fcl::CollisionObjectd>(
                geom, fcl::Transform3d(fcl::Translation3d(c.x, c.y, 0.5 * (lo + hi))));
            const double R = c.radius + inflation_;
            boxes_.push_back({c.x - R, c.x + R, c.y - R, c.y + R, lo, hi});
            obj->setUserData(reinterpret_cast<void *>(i + 1));
            obj->computeAABB();
            raw.push_back(obj.get());
            objects_.push_back(std::move(obj));
        }
        manager_ = std::make_unique<fcl::DynamicAABBTreeCollisionManagerd>();
        manager_->registerObjects(raw);
        manager_->setup();
    }

    ThreatField::~ThreatField() = default;

    template <typename F>
    void ThreatField::forCandidates(const Point3 &a, const Point3 &b, double margin, F &&f) const
    {
        if (cyl_.empty())
            return;
        if (cyl_.size() <= linearLimit_)
        {
            const double x0 = std::min(a[0], b[0]) - margin, x1 = std::max(a[0], b[0]) + margin;
            const double y0 = std::min(a[1], b[1]) - margin, y1 = std::max(a[1], b[1]) + margin;
            const double z0 = std::min(a[2], b[2]) - margin, z1 = std::max(a[2], b[2]) + margin;
            for (std::size_t i = 0; i < boxes_.size(); ++i)
            {
                const Box &q = boxes_[i];
                if (q.x0 > x1 || q.x1 < x0 || q.y0 > y1 || q.y1 < y0 || q.z0 > z1 || q.z1 < z0)
                    continue;
                if (f(i))
                    return;
            }
            return;
        }
        auto &q = queryBox(a, b, margin, margin);
        using Fn = std::remove_reference_t<F>;
        CallbackData<Fn> data{&f};
        manager_->collide(&q, &data, &CallbackData<Fn>::call);
    }

    bool ThreatField::segmentHits(std::size_t i, const Point3 &a, const Point3 &b) const
    {
        const Cylinder &c = cyl_[i];
        double t0, t1;
        if (!clipZ(a, b, c.zmin - inflation_, c.zmax + inflation_, t0, t1))
            return false;
        return axisCloserThan(c.x, c.y, lerp(a, b, t0), lerp(a, b, t1), c.radius + inflation_);
    }

    bool ThreatField::pointClear(const Point3 &p) const
    {
        return segmentClear(p, p);
    }

    bool ThreatField::clearAround(const Point3 &p, const Point3 &q) const
    {
        // The point test of a sample s near p-q: z in [zmin - r, zmax + r] and x-y distance to the
        // axis < R. Each sample's z lies between p's and q's (monotone rounding), its x-y
        // distance to the axis is at least the segment's minus its rounding error (~1e-15 of
        // the size): the margin covers that, the distance's own rounding and the broadphase's.
        double size = 0;
        for (int i = 0; i < 3; ++i)
            size = std::max({size, std::fabs(p[i]), std::fabs(q[i])});
        const double margin = 1e-9 + 1e-12 * size;
        bool near = false;
        forCandidates(p, q, 2 * margin,
                      [&](std::size_t i)
                      {
                          const Cylinder &c = cyl_[i];
                          const double R = c.radius + inflation_;
                          const double slack = margin + 1e-12 * (std::fabs(c.x) + std::fabs(c.y) + R);
                          if (std::max(p[2], q[2]) < c.zmin - inflation_ - slack ||
                              std::min(p[2], q[2]) > c.zmax + inflation_ + slack)
                              return false;
                          double ex, ey;
                          axisOffset(c.x, c.y, p, q, ex, ey);
                          const double far = R + slack;  // squares: off by a relative 1e-16
                          if (!(far < 1e100))
                              return near = true;  // its square could overflow: not decided here
                          return near = !(ex * ex + ey * ey >= far * far * (1 + 1e-12));
                      });
        return !near;
    }

    bool ThreatField::segmentClear(const Point3 &a, const Point3 &b) const
    {
        bool hit = false;
        forCandidates(a, b, 1e-9, [&](std::size_t i) { return hit = segmentHits(i, a, b); });
        return !hit;
    }

    double ThreatField::firstContact(const Point3 &a, const Point3 &b) const
    {
        double best = 2;
        forCandidates(a, b, 1e-9,
                      [&](std::size_t i)
                      {
                          const Cylinder &c = cyl_[i];
                          double t0, t1;
                          if (!clipZ(a, b, c.zmin - inflation_, c.zmax + inflation_, t0, t1))
                              return false;
                          const double R = c.radius + inflation_;
                          const double ax = a[0] + t0 * (b[0] - a[0]) - c.x, ay = a[1] + t0 * (b[1] - a[1]) - c.y;
                          if (ax * ax + ay * ay < R * R)
                          {
                              best = std::min(best, t0);
                              return false;
                          }
                          const double dx = b[0] - a[0], dy = b[1] - a[1];
                          const double qa = dx * dx + dy * dy;
                          if (qa == 0)
                              return false;
                          const double qb = 2 * (dx * ax + dy * ay), qc = ax * ax + ay * ay - R * R;
                          const double disc = qb * qb - 4 * qa * qc;
                          if (disc <= 0)
                              return false;
                          const double s = (-qb - std::sqrt(disc)) / (2 * qa);  // relative to t0
                          if (s >= 0 && t0 + s <= t1)
                              best = std::min(best, t0 + s);
                          return false;
                      });
        return best;
    }

    double ThreatField::clearance(const Point3 &p) const
    {
        double best = inf;
        for (const Cylinder &c : cyl_)
        {
            if (p[2] < c.zmin - inflation_ || p[2] > c.zmax + inflation_)
                continue;
            best = std::min(best, std::hypot(p[0] - c.x, p[1] - c.y) - (c.radius + inflation_));
        }
        return best;
    }

    std::vector<std::size_t> ThreatField::candidates(const Point3 &a, const Point3 &b, double margin) const
    {
        std::vector<std::size_t> out;
        forCandidates(a, b, margin + 1e-9,
                      [&](std::size_t i)
                      {
                          out.push_back(i);
                          return false;
                      });
        std::sort(out.begin(), out.end());
        return out;
    }

    void ThreatField::forEachCandidate(const Point3 &a, const Point3 &b, double margin,
                                       const std::function<bool(std::size_t)> &f) const
    {
        forCandidates(a, b, margin + 1e-9, [&](std::size_t i) { return f(i); });
    }

    bool ThreatField::fclSegmentCollides(std::size_t i, const Point3 &a, const Point3 &b) const
    {
        const Cylinder &c = cyl_[i];
        const double lo = std::max(c.zmin, zlo_ - 1), hi = std::min(c.zmax, zhi_ + 1);
        fcl::CollisionObjectd cyl(std::make_shared<fcl::Cylinderd>(c.radius, std::max(hi - lo, 1e-9)),
                                  fcl::Transform3d(fcl::Translation3d(c.x, c.y, 0.5 * (lo + hi))));
        const fcl::Vector3d A(a[0], a[1], a[2]), B(b[0], b[1], b[2]);
        const double len = (B - A).norm();
        const double r = std::max(inflation_, 1e-9);
        std::shared_ptr<fcl::CollisionGeometryd> seg;
        fcl::Transform3d tf = fcl::Transform3d::Identity();
        tf.translation() = 0.5 * (A + B);
        if (len > 0)
        {
            seg = std::make_shared<fcl::Capsuled>(r, len);
            tf.linear() = Eigen::Quaterniond::FromTwoVectors(fcl::Vector3d::UnitZ(), (B - A) / len).toRotationMatrix();
        }
        else
            seg = std::make_shared<fcl::Sphered>(r);
        fcl::CollisionObjectd capsule(seg, tf);
        fcl::CollisionRequestd req;
        fcl::CollisionResultd res;
        fcl::collide(&capsule, &cyl, req, res);
        return res.isCollision();
    }
}  // namespace ompl_mcoa::worlds::uav
