// Positions, polylines and per-vertex measures (PathGeometry.h).
#include "ompl_mcoa/planners/objectives/PathGeometry.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <ompl/base/spaces/RealVectorStateSpace.h>

namespace ob = ompl::base;

namespace ompl_mcoa::objectives
{
    PositionReader::PositionReader(const ob::StateSpacePtr &space) : space_(space)
    {
        if (!space)
            throw std::invalid_argument("path objective: no state space");
        const ob::StateSpace *s = space.get();
        while (s->isCompound() && dynamic_cast<const ob::RealVectorStateSpace *>(s) == nullptr)
        {
            const auto *c = s->as<ob::CompoundStateSpace>();
            if (c->getSubspaceCount() == 0)
                break;
            components_.push_back(0);
            s = c->getSubspace(0).get();
        }
        const auto *rv = dynamic_cast<const ob::RealVectorStateSpace *>(s);
        if (rv == nullptr)
            throw std::invalid_argument("path objective: the state space '" + space->getName() +
                                        "' has no position part (a RealVectorStateSpace, or a compound whose first "
                                        "component is one, e.g. SE2, SE3, Dubins)");
        dimension_ = rv->getDimension();
        positionSpace_ = rv;
        if (dimension_ < 2)
            throw std::invalid_argument("path objective: the position of state space '" + space->getName() + "' has " +
                                        std::to_string(dimension_) + " coordinate(s); turns need at least 2");
    }

    const double *PositionReader::position(const ob::State *state) const
    {
        const ob::State *s = state;
        for (const unsigned int c : components_)
            s = s->as<ob::CompoundState>()->components[c];
        return s->as<ob::RealVectorStateSpace::StateType>()->values;
    }

    Polyline::Polyline(const PositionReader &reader, const std::vector<const ob::State *> &states)
      : dim_(reader.dimension())
    {
        points_.reserve(states.size() * dim_);
        arc_.reserve(states.size());
        for (const auto *s : states)
            add(reader.position(s));
    }

    Polyline::Polyline(std::size_t dim, const std::vector<double> &points) : dim_(dim)
    {
        if (dim == 0 || points.size() % dim != 0)
            throw std::invalid_argument("Polyline: the point list is not a whole number of points");
        for (std::size_t i = 0; i < points.size(); i += dim)
            add(points.data() + i);
    }

    void Polyline::add(const double *p)
    {
        if (arc_.empty())
        {
            points_.insert(points_.end(), p, p + dim_);
            arc_.push_back(0.0);
            return;
        }
        const double *q = point(arc_.size() - 1);
        double d2 = 0.0;
        for (std::size_t j = 0; j < dim_; ++j)
            d2 += (p[j] - q[j]) * (p[j] - q[j]);
        const double d = std::sqrt(d2);
        if (!(d > 1e-12))
            return;  // a zero-length segment: no direction, no length
        const double s = arc_.back() + d;
        points_.insert(points_.end(), p, p + dim_);
        arc_.push_back(s);
    }

    void Polyline::pointAt(double s, double *out, std::size_t &hint) const
    {
        const std::size_t n = arc_.size();
        if (n == 1 || s <= 0.0)
        {
            std::copy(point(0), point(0) + dim_, out);
            return;
        }
        if (s >= arc_.back())
        {
            std::copy(point(n - 1), point(n - 1) + dim_, out);
            return;
        }
        std::size_t j = std::min(hint, n - 2);
        while (j + 2 < n && arc_[j + 1] < s)
            ++j;
        while (j > 0 && arc_[j] > s)
            --j;
        hint = j;
        const double t = (s - arc_[j]) / (arc_[j + 1] - arc_[j]);
        const double *a = point(j), *b = point(j + 1);
        for (std::size_t k = 0; k < dim_; ++k)
            out[k] = a[k] + t * (b[k] - a[k]);
    }

    namespace
    {
        /// Angle between u and v and the Menger curvature of the points a, a + u, a + u + v, in
        /// the first `dim` coordinates.
        VertexMeasure angleAndCurvature(const double *u, const double *v, std::size_t dim)
        {
            VertexMeasure m;
            double uu = 0, vv = 0, uv = 0, ww = 0;
            for (std::size_t k = 0; k < dim; ++k)
            {
                uu += u[k] * u[k];
                vv += v[k] * v[k];
                uv += u[k] * v[k];
                ww += (u[k] + v[k]) * (u[k] + v[k]);
            }
            if (!(uu > 0 && vv > 0))
                return m;
            // |u x v| exactly in the plane, by Lagrange's identity otherwise.
            const double cross =
                dim == 2 ? std::fabs(u[0] * v[1] - u[1] * v[0]) : std::sqrt(std::max(0.0, uu * vv - uv * uv));
            m.turn = std::atan2(cross, uv);
            m.curvature = ww > 0 ? 2.0 * cross / std::sqrt(uu * vv * ww) : 0.0;
            return m;
        }
    }  // namespace

    namespace
    {
        /// The window point of vertex i on one side (dir = -1 before it, +1 after): the first
        /// vertex at least w away along the path when it lies within 2w (on a dense path: a
        /// point of the path itself, so a sampled circle stays a circle), else the point exactly
        /// w away (on a straight leg: exact), clamped to the path's ends.
        void windowPoint(const Polyline &line, std::size_t i, int dir, double w, double *out, std::size_t &hint)
        {
            const std::size_t n = line.size(), d = line.dimension();
            const double s = line.arc(i);
            std::size_t j = i;
            while (true)
            {
                if ((dir < 0 && j == 0) || (dir > 0 && j + 1 == n))
                    break;
                j = dir < 0 ? j - 1 : j + 1;
                if (std::fabs(line.arc(j) - s) >= w)
                    break;
            }
            const double reach = std::fabs(line.arc(j) - s);
            if (reach <= 2.0 * w || reach < w)
                std::copy(line.point(j), line.point(j) + d, out);
            else
                line.pointAt(s + dir * w, out, hint);
        }
    }  // namespace

    std::vector<VertexMeasure> measureVertices(const Polyline &line, double window, bool horizontal)
    {
        std::vector<VertexMeasure> out;
        const std::size_t n = line.size(), d = line.dimension();
        if (n < 3)
            return out;
        const std::size_t dim = horizontal ? 2 : d;
        std::vector<double> a(d), b(d), u(d), v(d);
        std::size_t ha = 0, hb = 0;
        out.reserve(n - 2);
        for (std::size_t i = 1; i + 1 < n; ++i)
        {
            const double *p = line.point(i);
            if (window > 0)
            {
                windowPoint(line, i, -1, window, a.data(), ha);
                windowPoint(line, i, +1, window, b.data(), hb);
            }
            else
            {
                std::copy(line.point(i - 1), line.point(i - 1) + d, a.begin());
                std::copy(line.point(i + 1), line.point(i + 1) + d, b.begin());
            }
            for (std::size_t k = 0; k < d; ++k)
            {
                u[k] = p[k] - a[k];
                v[k] = b[k] - p[k];
            }
            VertexMeasure m = angleAndCurvature(u.data(), v.data(), dim);
            m.share = 0.5 * (line.arc(i + 1) - line.arc(i - 1));
            out.push_back(m);
        }
        return out;
    }

    double maxCurvature(const Polyline &line, double window)
    {
        double best = 0.0;
        for (const auto &m : measureVertices(line, window, false))
            best = std::max(best, m.curvature);
        return best;
    }

    double angleOverLength(const Polyline &line)
    {
        const double length = line.length();
        if (!(length > 0))
            return 0.0;
        double total = 0.0;
        for (const auto &m : measureVertices(line, 0.0, false))
            total += m.turn;
        return total / length;
    }

    double climbExcess(const Polyline &line, double limit)
    {
        if (line.dimension() < 3)
            throw std::invalid_argument("climb: the path's positions have " + std::to_string(line.dimension()) +
                                        " coordinates; a climb angle needs 3 (z is the third)");
        const double slope = std::tan(limit);
        double excess = 0.0;
        for (std::size_t i = 0; i + 1 < line.size(); ++i)
        {
            const double *a = line.point(i), *b = line.point(i + 1);
            const double h = std::hypot(b[0] - a[0], b[1] - a[1]);
            excess += std::max(0.0, std::fabs(b[2] - a[2]) - slope * h);
        }
        return excess;
    }

    double maxClimbAngle(const Polyline &line)
    {
        double best = 0.0;
        if (line.dimension() < 3)
            return best;
        for (std::size_t i = 0; i + 1 < line.size(); ++i)
        {
            const double *a = line.point(i), *b = line.point(i + 1);
            best = std::max(best, std::atan2(std::fabs(b[2] - a[2]), std::hypot(b[0] - a[0], b[1] - a[1])));
        }
        return best;
    }
}  // namespace ompl_mcoa::objectives
