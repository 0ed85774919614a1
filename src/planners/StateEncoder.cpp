#include "ompl_mcoa/planners/StateEncoder.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/base/spaces/SO3StateSpace.h>

namespace ob = ompl::base;

namespace ompl_mcoa
{
    namespace
    {
        constexpr double kPi = 3.14159265358979323846;
    }

    StateEncoder::StateEncoder(ob::StateSpacePtr space) : space_(std::move(space))
    {
        if (!space_)
            throw std::invalid_argument("StateEncoder: no state space given");
        std::size_t reals = 0;
        std::string desc;
        add(space_.get(), reals, desc);
        const std::size_t expected = space_->getValueLocations().size();
        if (reals != expected)
            throw std::invalid_argument("state space '" + space_->getName() + "' exposes " + std::to_string(expected) +
                                        " real values but its components account for " + std::to_string(reals) +
                                        " (is the space set up?)");
        if (lower_.empty())
            throw std::invalid_argument("state space '" + space_->getName() + "' has no real coordinates");
        realCount_ = reals;
        description_ = space_->getName() + ": " + desc;
    }

    void StateEncoder::add(const ob::StateSpace *s, std::size_t &reals, std::string &desc)
    {
        auto append = [&](const std::string &d) { desc += (desc.empty() ? "" : " + ") + d; };
        if (const auto *rv = dynamic_cast<const ob::RealVectorStateSpace *>(s))
        {
            const auto &b = rv->getBounds();
            const std::size_t n = rv->getDimension();
            for (std::size_t i = 0; i < n; ++i)
            {
                const double lo = b.low.at(i), hi = b.high.at(i);
                // A width that overflows is as good as unbounded: every sample would be infinite.
                if (!std::isfinite(lo) || !std::isfinite(hi) || lo > hi || !std::isfinite(hi - lo))
                {
                    std::ostringstream m;
                    m << "state space '" << s->getName()
                      << "' is unbounded, too wide or has reversed bounds in dimension " << i << " ([" << lo << ", "
                      << hi << "]); a waypoint planner needs finite bounds whose width is finite";
                    throw std::invalid_argument(m.str());
                }
                lower_.push_back(lo);
                upper_.push_back(hi);
            }
            parts_.push_back({Kind::Real, reals, lower_.size() - n, n});
            reals += n;
            append("R^" + std::to_string(n) + " [" + std::to_string(n) + "]");
            return;
        }
        if (dynamic_cast<const ob::SO2StateSpace *>(s))
        {
            parts_.push_back({Kind::SO2, reals, lower_.size(), 1});
            lower_.push_back(-kPi);
            upper_.push_back(kPi);
            reals += 1;
            append("SO2 angle [1]");
            return;
        }
        if (dynamic_cast<const ob::SO3StateSpace *>(s))
        {
            parts_.push_back({Kind::SO3, reals, lower_.size(), 3});
            for (int i = 0; i < 3; ++i)
            {
                lower_.push_back(-kPi);
                upper_.push_back(kPi);
            }
            reals += 4;
            append("SO3 rotation vector [3]");
            return;
        }
        if (s->isCompound())
        {
            const auto *c = s->as<ob::CompoundStateSpace>();
            if (c->getSubspaceCount() == 0)
                throw std::invalid_argument("state space '" + s->getName() + "' is a compound with no components");
            for (unsigned int i = 0; i < c->getSubspaceCount(); ++i)
                add(c->getSubspace(i).get(), reals, desc);
            return;
        }
        throw std::invalid_argument("state space '" + s->getName() + "' (type " + std::to_string(s->getType()) +
                                    ") is not supported by the waypoint planners: supported are RealVector (bounded), "
                                    "SO2, SO3, SE2, SE3 and compounds of these");
    }

    void StateEncoder::decode(const double *x, ob::State *state) const
    {
        std::vector<double> r(realCount_);
        for (const auto &p : parts_)
        {
            const double *c = x + p.code;
            switch (p.kind)
            {
                case Kind::Real:
                    for (std::size_t i = 0; i < p.n; ++i)
                        r[p.reals + i] = c[i];
                    break;
                case Kind::SO2:
                    r[p.reals] = c[0];
                    break;
                case Kind::SO3:
                {
                    const double theta = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
                    // sin(theta/2)/theta -> 1/2 as theta -> 0 (Taylor to avoid 0/0)
                    const double k = theta > 1e-8 ? std::sin(0.5 * theta) / theta : 0.5 - theta * theta / 48.0;
                    double q[4] = {k * c[0], k * c[1], k * c[2], std::cos(0.5 * theta)};
                    const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
                    for (int i = 0; i < 4; ++i)
                        r[p.reals + i] = q[i] / norm;  // x, y, z, w: SO3's value order
                    break;
                }
            }
        }
        space_->copyFromReals(state, r);
        space_->enforceBounds(state);
    }

    void StateEncoder::encode(const ob::State *state, double *x) const
    {
        std::vector<double> r;
        space_->copyToReals(r, state);
        for (const auto &p : parts_)
        {
            double *c = x + p.code;
            switch (p.kind)
            {
                case Kind::Real:
                    for (std::size_t i = 0; i < p.n; ++i)
                        c[i] = std::min(std::max(r[p.reals + i], lower_[p.code + i]), upper_[p.code + i]);
                    break;
                case Kind::SO2:
                {
                    double a = std::remainder(r[p.reals], 2.0 * kPi);
                    c[0] = std::min(std::max(a, -kPi), kPi);
                    break;
                }
                case Kind::SO3:
                {
                    double q[4] = {r[p.reals], r[p.reals + 1], r[p.reals + 2], r[p.reals + 3]};
                    const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
                    const double sign = q[3] < 0.0 ? -1.0 : 1.0;
                    for (auto &v : q)
                        v *= sign / (norm > 0.0 ? norm : 1.0);
                    const double s = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
                    const double theta = 2.0 * std::atan2(s, q[3]);  // in [0, pi] since w >= 0
                    const double k = s > 1e-12 ? theta / s : 2.0;
                    for (int i = 0; i < 3; ++i)
                        c[i] = std::min(std::max(k * q[i], -kPi), kPi);
                    break;
                }
            }
        }
    }
}  // namespace ompl_mcoa
