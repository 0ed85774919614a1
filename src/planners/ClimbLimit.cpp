#include "ompl_mcoa/planners/ClimbLimit.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "ompl_mcoa/planners/objectives/PathObjective.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ompl_mcoa
{
    namespace
    {
        /// The slope is taken this much below the limit's, so that rounding leaves no segment
        /// above it (the hard limit's own tolerance is 1e-3 of it).
        constexpr double kSlopeMargin = 1e-9;
        constexpr double kHalfPi = 1.57079632679489661923;
    }  // namespace

    double hardClimbLimit(const ob::OptimizationObjective &objective)
    {
        const auto *path = dynamic_cast<const objectives::PathObjective *>(&objective);
        if (!path)
            return 0.0;
        for (const auto &t : path->terms())
            if (t.kind == objectives::TermKind::Climb && t.hard)
                return t.limitValue();
        return 0.0;
    }

    bool liftToClimbLimit(og::PathGeometric &path, double limit)
    {
        const auto &space = path.getSpaceInformation()->getStateSpace();
        const std::size_t n = path.getStateCount();
        if (!(limit > 0.0 && limit < kHalfPi) || n < 3 || space->getType() != ob::STATE_SPACE_REAL_VECTOR ||
            space->getDimension() < 3)
            return false;
        const auto xy = [&](std::size_t i)
        { return path.getState(static_cast<unsigned>(i))->as<ob::RealVectorStateSpace::StateType>()->values; };
        const auto z = [&](std::size_t i) -> double & { return xy(i)[2]; };
        const double slope = std::tan(limit) * (1.0 - kSlopeMargin);
        std::vector<double> h(n - 1), s(n, 0.0), lifted(n);
        for (std::size_t i = 0; i + 1 < n; ++i)
        {
            h[i] = std::hypot(xy(i + 1)[0] - xy(i)[0], xy(i + 1)[1] - xy(i)[1]);
            s[i + 1] = s[i] + h[i];
        }
        bool breaks = false;
        for (std::size_t i = 0; i + 1 < n; ++i)
            breaks = breaks || std::fabs(z(i + 1) - z(i)) > slope * h[i];
        const double z0 = z(0), zn = z(n - 1);
        if (!breaks || std::fabs(zn - z0) > slope * s[n - 1])
            return false;
        // The least profile above the path's with the slope: one pass each way.
        for (std::size_t i = 0; i < n; ++i)
            lifted[i] = i == 0 ? z(0) : std::max(z(i), lifted[i - 1] - slope * h[i - 1]);
        for (std::size_t i = n - 1; i-- > 0;)
            lifted[i] = std::max(lifted[i], lifted[i + 1] - slope * h[i]);
        // Within the endpoints' reach (a slope-limited profile itself, so the least of both is).
        for (std::size_t i = 1; i + 1 < n; ++i)
            z(i) = std::min({lifted[i], z0 + slope * s[i], zn + slope * (s[n - 1] - s[i])});
        return true;
    }
}  // namespace ompl_mcoa
