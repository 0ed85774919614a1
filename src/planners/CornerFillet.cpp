#include "ompl_mcoa/planners/CornerFillet.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include <ompl/base/SpaceInformation.h>

#include "ompl_mcoa/planners/objectives/PathObjective.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ompl_mcoa
{
    namespace
    {
        using Point = std::vector<double>;

        /// The distance from \p from to \p to in the first \p dim coordinates, and the change of
        /// every coordinate per unit of it (in those coordinates, the unit vector).
        double direction(const Point &from, const Point &to, Point &unit, std::size_t dim)
        {
            unit.resize(from.size());
            double len2 = 0.0;
            for (std::size_t k = 0; k < from.size(); ++k)
            {
                unit[k] = to[k] - from[k];
                if (k < dim)
                    len2 += unit[k] * unit[k];
            }
            const double len = std::sqrt(len2);
            if (len > 0.0)
                for (double &u : unit)
                    u /= len;
            return len;
        }

        /// The turn at \p p between the legs a-p and p-b in the first \p dim coordinates (radians,
        /// [0, pi]); 0 when a leg has no length there.
        double turnAngle(const Point &a, const Point &p, const Point &b, std::size_t dim)
        {
            Point u, v;
            if (direction(a, p, u, dim) <= 0.0 || direction(p, b, v, dim) <= 0.0)
                return 0.0;
            double c = 0.0;
            for (std::size_t k = 0; k < dim; ++k)
                c += u[k] * v[k];
            return std::acos(std::clamp(c, -1.0, 1.0));
        }

        /// Turns below this are straight (no arc); above pi minus it, a reversal (no arc either:
        /// the arc's plane is undefined).
        constexpr double kStraight = 1e-9;
        /// Turns below this need no arc: a hundredth of the turn the limit allows within one
        /// window (about chord / radius), so that even many such corners in one window stay
        /// within it. An arc there would only move the points of a path taut against obstacles'
        /// corners off the lines its motions were checked on.
        double negligibleTurn(const FilletSpec &spec)
        {
            return 0.01 * spec.chord / spec.radius;
        }
        /// A moved corner goes this much further than its arc's depth (the arc then clears the
        /// obstacle corner it touched instead of grazing it).
        constexpr double kRoomMargin = 1.1;

        /// How many leading coordinates the arcs' plane has for points of \p size coordinates.
        std::size_t planeOf(const FilletSpec &spec, std::size_t size)
        {
            return spec.plane > 0 && spec.plane < size ? spec.plane : size;
        }

        /// A corner's directions in the first dim coordinates (direction()): u along a-p, v along
        /// p-b, \p in the unit bisector into the turn.
        struct CornerFrame
        {
            double theta{0};
            Point u, v, in;
            bool round() const
            {
                return theta >= kStraight && theta <= M_PI - kStraight;
            }
        };
        CornerFrame cornerFrame(const Point &a, const Point &p, const Point &b, std::size_t dim)
        {
            CornerFrame f;
            f.theta = turnAngle(a, p, b, dim);
            direction(a, p, f.u, dim);
            direction(p, b, f.v, dim);
            f.in.resize(p.size());
            double norm = 0.0;
            for (std::size_t k = 0; k < p.size(); ++k)
            {
                f.in[k] = f.v[k] - f.u[k];
                if (k < dim)
                    norm += f.in[k] * f.in[k];
            }
            norm = std::sqrt(norm);
            if (norm > 0.0)
                for (double &w : f.in)
                    w /= norm;
            return f;
        }
    }  // namespace

    FilletSpec filletSpec(const ob::OptimizationObjective &objective)
    {
        FilletSpec spec;
        const auto *path = dynamic_cast<const objectives::PathObjective *>(&objective);
        if (!path)
            return spec;
        for (const auto &t : path->terms())
            if (t.kind == objectives::TermKind::Curvature)
                spec = {t.limit * kFilletMargin, t.effectiveWindow(), t.horizontal ? std::size_t{2} : std::size_t{0}};
        return spec;
    }

    std::vector<Point> cornerArc(const Point &a, const Point &p, const Point &b, double allowance,
                                 const FilletSpec &spec)
    {
        const std::size_t dim = planeOf(spec, p.size());
        const CornerFrame f = cornerFrame(a, p, b, dim);
        if (!spec.active() || !f.round() || f.theta < negligibleTurn(spec) || !(allowance > 0.0))
            return {};
        const double half = std::tan(f.theta / 2.0);
        const double d = std::min(spec.radius * half, allowance);
        const double r = d / half;
        // The centre lies on the bisector, inside the turn, at r / cos(theta / 2) from p.
        const double toCentre = std::hypot(d, r);
        Point centre(p.size()), from(p.size()), to(p.size());
        for (std::size_t k = 0; k < p.size(); ++k)
        {
            centre[k] = p[k] + f.in[k] * toCentre;
            from[k] = p[k] - f.u[k] * d - centre[k];
            to[k] = p[k] + f.v[k] * d - centre[k];
        }
        // The arc from the first tangent point to the second spans the turn's angle; a point at
        // fraction t is the spherical interpolation of the two radii in the plane, the linear one
        // of the tangent points outside it.
        const auto pieces = static_cast<std::size_t>(std::max(1.0, std::ceil(r * f.theta / spec.chord)));
        std::vector<Point> arc(pieces + 1, Point(p.size()));
        const double s = std::sin(f.theta);
        for (std::size_t i = 0; i <= pieces; ++i)
        {
            const double t = static_cast<double>(i) / static_cast<double>(pieces);
            const double wa = std::sin((1.0 - t) * f.theta) / s, wb = std::sin(t * f.theta) / s;
            for (std::size_t k = 0; k < dim; ++k)
                arc[i][k] = centre[k] + wa * from[k] + wb * to[k];
            for (std::size_t k = dim; k < p.size(); ++k)
                arc[i][k] = (1.0 - t) * (p[k] - f.u[k] * d) + t * (p[k] + f.v[k] * d);
        }
        return arc;
    }

    double arcDepth(const Point &a, const Point &p, const Point &b, double allowance, const FilletSpec &spec)
    {
        const CornerFrame f = cornerFrame(a, p, b, planeOf(spec, p.size()));
        if (!spec.active() || !f.round() || f.theta < negligibleTurn(spec) || !(allowance > 0.0))
            return 0.0;
        const double half = std::tan(f.theta / 2.0);
        const double r = std::min(spec.radius * half, allowance) / half;
        return r / std::cos(f.theta / 2.0) - r;
    }
}  // namespace ompl_mcoa

namespace ompl_mcoa
{
    namespace
    {
        /// The path's positions, consecutive repeats dropped.
        std::vector<Point> pathPoints(const og::PathGeometric &path)
        {
            const auto &space = path.getSpaceInformation()->getStateSpace();
            std::vector<Point> points;
            for (std::size_t i = 0; i < path.getStateCount(); ++i)
            {
                Point q;
                space->copyToReals(q, path.getState(i));
                if (points.empty() || q != points.back())
                    points.push_back(std::move(q));
            }
            return points;
        }

        /// The tangent length each corner's radius asks (0 at the path's ends, where it turns back
        /// on itself and where it turns less than negligibleTurn).
        std::vector<double> wants(const std::vector<Point> &points, const FilletSpec &spec)
        {
            std::vector<double> want(points.size(), 0.0);
            for (std::size_t i = 1; i + 1 < points.size(); ++i)
            {
                const double theta =
                    turnAngle(points[i - 1], points[i], points[i + 1], planeOf(spec, points[i].size()));
                const bool arc = theta >= negligibleTurn(spec) && theta < M_PI - kStraight;
                want[i] = arc ? spec.radius * std::tan(theta / 2.0) : 0.0;
            }
            return want;
        }

        /// The tangent length each interior corner may use: what its radius asks, or its share of
        /// a leg it shares with a neighbour asking too much.
        std::vector<double> allowances(const std::vector<Point> &points, const FilletSpec &spec)
        {
            const std::vector<double> want = wants(points, spec);
            std::vector<double> allow(want);
            Point unit;
            for (std::size_t i = 0; i + 1 < points.size(); ++i)
            {
                const double leg = direction(points[i], points[i + 1], unit, planeOf(spec, points[i].size()));
                const double asked = want[i] + want[i + 1];
                if (asked <= leg)
                    continue;
                allow[i] = std::min(allow[i], leg * want[i] / asked);
                allow[i + 1] = std::min(allow[i + 1], leg * want[i + 1] / asked);
            }
            return allow;
        }

        /// The motion validator's answers on points of a real-vector space (two scratch states).
        class Motions
        {
        public:
            explicit Motions(ob::SpaceInformationPtr si)
              : si_(std::move(si)), x_(si_->allocState()), y_(si_->allocState())
            {
            }
            ~Motions()
            {
                si_->freeState(x_);
                si_->freeState(y_);
            }
            Motions(const Motions &) = delete;
            Motions &operator=(const Motions &) = delete;

            /// Whether every motion along \p chain is valid (false for an empty chain).
            bool valid(const std::vector<Point> &chain)
            {
                std::vector<const Point *> points;
                points.reserve(chain.size());
                for (const Point &q : chain)
                    points.push_back(&q);
                return valid(points);
            }
            bool valid(const std::vector<const Point *> &chain)
            {
                if (chain.empty())
                    return false;
                const auto &space = si_->getStateSpace();
                ob::State *x = x_, *y = y_;
                space->copyFromReals(x, *chain.front());
                for (std::size_t i = 1; i < chain.size(); ++i)
                {
                    space->copyFromReals(y, *chain[i]);
                    if (!si_->checkMotion(x, y))
                        return false;
                    std::swap(x, y);
                }
                return true;
            }

            /// The points as a path of the space.
            og::PathGeometric path(const std::vector<const Point *> &points)
            {
                og::PathGeometric result(si_);
                for (const Point *q : points)
                {
                    si_->getStateSpace()->copyFromReals(x_, *q);
                    result.append(x_);
                }
                return result;
            }

        private:
            ob::SpaceInformationPtr si_;
            ob::State *x_, *y_;
        };

        /// \p p + \p s x \p dir.
        Point along(const Point &p, const Point &dir, double s)
        {
            Point q(p);
            for (std::size_t k = 0; k < q.size(); ++k)
                q[k] += dir[k] * s;
            return q;
        }
    }  // namespace
}  // namespace ompl_mcoa

namespace ompl_mcoa
{
    namespace
    {
        /// Where the leg into corner \p i, continued, meets the leg out of corner i + 1, continued
        /// backwards, in the first \p dim coordinates (the others: the first leg's, continued);
        /// empty when they do not meet ahead of both (they turn opposite ways, or are not in one
        /// plane).
        std::optional<Point> legsMeet(const std::vector<Point> &points, std::size_t i, std::size_t dim)
        {
            Point dA, dB, gap;
            direction(points[i - 1], points[i], dA, dim);
            direction(points[i + 2], points[i + 1], dB, dim);
            const Point &A = points[i], &B = points[i + 1];
            const double span = direction(A, B, gap, dim);
            double ab = 0.0, ga = 0.0, gb = 0.0;
            for (std::size_t k = 0; k < dim; ++k)
            {
                ab += dA[k] * dB[k];
                ga += gap[k] * span * dA[k];
                gb += gap[k] * span * dB[k];
            }
            // A + s dA = B + t dB, least squares in s and t.
            const double det = ab * ab - 1.0;
            if (std::fabs(det) < 1e-12)
                return std::nullopt;
            const double s = (ab * gb - ga) / det, t = (gb - ab * ga) / det;
            const Point qa = along(A, dA, s), qb = along(B, dB, t);
            if (!(s > 0.0 && t > 0.0) || direction(qa, qb, gap, dim) > 1e-9 * (1.0 + span))
                return std::nullopt;
            return qa;
        }

        /// The corner that stands for corners \p i and i + 1 (sharing a leg too short for both
        /// arcs), with valid legs: where their outer legs meet when the two turn the same way; else
        /// (a kink, turning one way and back) corner i + 1 or corner i alone, the other dropped.
        std::optional<Point> mergedCorner(const std::vector<Point> &points, std::size_t i, std::size_t dim,
                                          Motions &motions)
        {
            if (const auto meet = legsMeet(points, i, dim))
                return motions.valid({points[i - 1], *meet, points[i + 2]}) ? meet : std::nullopt;
            for (const std::size_t kept : {i + 1, i})
                if (motions.valid({points[i - 1], points[kept], points[i + 2]}))
                    return points[kept];
            return std::nullopt;
        }

        /// Two corners that share a leg too short for both arcs become one (mergedCorner): one
        /// arc then turns through both.
        void mergeCrowded(std::vector<Point> &points, const FilletSpec &spec, Motions &motions,
                          const ob::PlannerTerminationCondition &ptc)
        {
            Point unit;
            std::vector<double> want = wants(points, spec);
            const std::size_t dim = planeOf(spec, points.front().size());
            for (std::size_t i = 1; i + 2 < points.size() && !ptc();)
            {
                const double leg = direction(points[i], points[i + 1], unit, dim);
                const auto merged = want[i] + want[i + 1] > leg ? mergedCorner(points, i, dim, motions) : std::nullopt;
                if (merged)
                {
                    points[i] = *merged;
                    points.erase(points.begin() + static_cast<std::ptrdiff_t>(i) + 1);
                    want = wants(points, spec);  // the merged corner may crowd its next one
                }
                else
                    ++i;
            }
        }
    }  // namespace
}  // namespace ompl_mcoa

namespace ompl_mcoa
{
    namespace
    {
        /// Corner p of a-p-b moved out along its bisector far enough that its arc passes outside
        /// where p was, between \p q1 and \p q2 on its old legs (the corner's neighbours when
        /// they are a and b): [q1, p', q2], or [p'] alone when q1 and q2 are a and b.
        std::vector<Point> detour(const Point &a, const Point &p, const Point &b, double reach, double allowance,
                                  const FilletSpec &spec, double push)
        {
            const CornerFrame f = cornerFrame(a, p, b, planeOf(spec, p.size()));
            const bool whole = !(reach > 0.0);
            const Point q1 = whole ? a : along(p, f.u, -reach), q2 = whole ? b : along(p, f.v, reach);
            const double allow = whole ? allowance : reach / 2.0;
            // The moved corner turns more than p did, so its arc cuts deeper: a few fixed-point
            // steps find the distance that clears p.
            double out = arcDepth(a, p, b, allowance, spec) * kRoomMargin * push;
            Point moved;
            for (int step = 0; step < 4; ++step)
            {
                moved = along(p, f.in, -out);
                out = std::max(out, arcDepth(q1, moved, q2, allow, spec) * kRoomMargin * push);
            }
            moved = along(p, f.in, -out);
            return whole ? std::vector<Point>{moved} : std::vector<Point>{q1, moved, q2};
        }

        /// Corner p of a-p-b split into two at \p reach before and after it on the line through p
        /// halfway between its legs: the path then runs straight through p (a gap between two
        /// obstacles' corners, where no arc fits) and turns half as much at each new corner.
        std::vector<Point> split(const Point &a, const Point &p, const Point &b, double reach, std::size_t dim)
        {
            const CornerFrame f = cornerFrame(a, p, b, dim);
            Point mean(p.size());
            for (std::size_t k = 0; k < p.size(); ++k)
                mean[k] = f.u[k] + f.v[k];
            Point unit;
            direction(Point(p.size(), 0.0), mean, unit, dim);
            return {along(p, unit, -reach), p, along(p, unit, reach)};
        }

        /// Whether \p local (a corner's new points between its neighbours a and b) gives every
        /// new corner the tangent length its radius asks, and the motion validator takes it and
        /// the new corners' arcs.
        bool fits(const std::vector<Point> &local, const FilletSpec &spec, Motions &motions)
        {
            const std::vector<double> want = wants(local, spec), allow = allowances(local, spec);
            for (std::size_t j = 1; j + 1 < local.size(); ++j)
                if (allow[j] < want[j] * (1.0 - 1e-9))
                    return false;
            if (!motions.valid(local))
                return false;
            for (std::size_t j = 1; j + 1 < local.size(); ++j)
            {
                const auto arc = cornerArc(local[j - 1], local[j], local[j + 1], allow[j], spec);
                if (!arc.empty() && !motions.valid(arc))
                    return false;
            }
            return true;
        }

        /// The first of a corner's remedies (detours, then splits, each from near to far) whose
        /// points fit (fits()); empty when none does.
        std::vector<Point> remedy(const Point &a, const Point &p, const Point &b, double allow, double room,
                                  const FilletSpec &spec, Motions &motions)
        {
            // Detours pushed out by 1, 2 and 4 times the arc's depth (an obstacle's corner beside
            // the corner, not at it, needs more), then splits.
            for (double push : {1.0, 2.0, 4.0, 0.0})
                for (double scale : {2.0, 4.0, 8.0, 16.0, 0.0})
                {
                    const double reach = scale * std::max(allow, spec.chord);
                    if ((scale > 0.0 && reach >= room) || (push == 0.0 && scale == 0.0))
                        continue;
                    std::vector<Point> d = push > 0.0 ? detour(a, p, b, reach, allow, spec, push) :
                                                        split(a, p, b, reach, planeOf(spec, p.size()));
                    std::vector<Point> local{a};
                    local.insert(local.end(), d.begin(), d.end());
                    local.push_back(b);
                    if (fits(local, spec, motions))
                        return d;
                }
            return {};
        }

        /// Room for the arcs that cut into an obstacle (most often at a corner that touches an
        /// obstacle's corner, as a taut path does): such a corner is replaced by its remedy().
        void makeRoom(std::vector<Point> &points, const FilletSpec &spec, Motions &motions,
                      const ob::PlannerTerminationCondition &ptc)
        {
            std::vector<double> allow = allowances(points, spec);
            Point unit;
            for (std::size_t i = 1; i + 1 < points.size() && !ptc(); ++i)
            {
                const Point a = points[i - 1], p = points[i], b = points[i + 1];
                if (allow[i] <= 0.0 || motions.valid(cornerArc(a, p, b, allow[i], spec)))
                    continue;
                const std::size_t dim = planeOf(spec, p.size());
                const double room =
                    std::min(direction(a, p, unit, dim) - allow[i - 1], direction(p, b, unit, dim) - allow[i + 1]);
                const std::vector<Point> d = remedy(a, p, b, allow[i], room, spec, motions);
                if (d.empty())
                    continue;
                points.erase(points.begin() + static_cast<std::ptrdiff_t>(i));
                points.insert(points.begin() + static_cast<std::ptrdiff_t>(i), d.begin(), d.end());
                i += d.size() - 1;
                allow = allowances(points, spec);
            }
        }

        /// How many corners of \p points have an arc the motion validator refuses.
        std::size_t blockedArcs(const std::vector<Point> &points, const FilletSpec &spec, Motions &motions)
        {
            const std::vector<double> allow = allowances(points, spec);
            std::size_t blocked = 0;
            for (std::size_t i = 1; i + 1 < points.size(); ++i)
            {
                const auto arc = cornerArc(points[i - 1], points[i], points[i + 1], allow[i], spec);
                blocked += !arc.empty() && !motions.valid(arc) ? 1 : 0;
            }
            return blocked;
        }

        /// makeRoom() from the start and, where that leaves arcs blocked, from the end: two corners
        /// that both need a remedy compete for the leg between them, and the first one served may
        /// leave the other too little. The order with fewer blocked arcs is kept.
        void makeRoomEitherWay(std::vector<Point> &points, const FilletSpec &spec, Motions &motions,
                               const ob::PlannerTerminationCondition &ptc)
        {
            std::vector<Point> ahead(points);
            makeRoom(ahead, spec, motions, ptc);
            const std::size_t blocked = blockedArcs(ahead, spec, motions);
            if (blocked > 0 && !ptc())
            {
                std::vector<Point> back(points.rbegin(), points.rend());
                makeRoom(back, spec, motions, ptc);
                std::reverse(back.begin(), back.end());
                if (blockedArcs(back, spec, motions) < blocked)
                    ahead = std::move(back);
            }
            points = std::move(ahead);
        }

        /// The points, a repeat dropped (where two arcs share a leg's whole length, or an arc
        /// ends at an end of the path); the path's own ends kept exactly.
        std::vector<const Point *> distinct(const std::vector<Point> &out, double near)
        {
            std::vector<const Point *> kept;
            Point gap;
            for (std::size_t j = 0; j < out.size(); ++j)
            {
                const bool repeat = !kept.empty() && direction(*kept.back(), out[j], gap, out[j].size()) <= near;
                if (repeat && j + 1 == out.size() && kept.size() > 1)
                    kept.back() = &out[j];
                else if (!repeat)
                    kept.push_back(&out[j]);
            }
            return kept;
        }

        /// Whether the motions distinct() made by dropping points of \p out (between kept points
        /// that are not neighbours there) are valid. The others are out's own: arcs checked as
        /// they were drawn, and straight pieces of legs (the caller checks the whole path).
        bool bridgesValid(const std::vector<const Point *> &kept, Motions &motions)
        {
            for (std::size_t j = 1; j < kept.size(); ++j)
                if (kept[j] != kept[j - 1] + 1 && !motions.valid(std::vector<const Point *>{kept[j - 1], kept[j]}))
                    return false;
            return true;
        }
    }  // namespace

    std::size_t filletCorners(og::PathGeometric &path, const FilletSpec &spec,
                              const ob::PlannerTerminationCondition &ptc)
    {
        const auto &si = path.getSpaceInformation();
        if (!spec.active() || si->getStateSpace()->getType() != ob::STATE_SPACE_REAL_VECTOR)
            return 0;
        std::vector<Point> points = pathPoints(path);
        if (points.size() < 3)
            return 0;
        Motions motions(si);
        mergeCrowded(points, spec, motions, ptc);
        makeRoomEitherWay(points, spec, motions, ptc);
        const std::vector<double> allow = allowances(points, spec);
        std::vector<Point> out{points.front()};
        std::size_t rounded = 0;
        for (std::size_t i = 1; i + 1 < points.size(); ++i)
        {
            std::vector<Point> arc;
            if (!ptc())
                arc = cornerArc(points[i - 1], points[i], points[i + 1], allow[i], spec);
            if (motions.valid(arc))
            {
                out.insert(out.end(), arc.begin(), arc.end());
                ++rounded;
            }
            else
                out.push_back(points[i]);
        }
        out.push_back(points.back());
        if (rounded == 0)
            return 0;
        // Dropping a repeat within 1e-9 chords makes a motion no step checked; where that motion
        // is invalid (a path taut through obstacles' corners, valid to the last bits, whose
        // waypoints met), only exact repeats are dropped.
        std::vector<const Point *> kept = distinct(out, 1e-9 * spec.chord);
        if (!bridgesValid(kept, motions))
            kept = distinct(out, 0.0);
        path = motions.path(kept);
        return rounded;
    }
}  // namespace ompl_mcoa
