#pragma once
/// \file StateEncoder.h
/// \brief Maps OMPL states to and from a box-bounded vector of reals, so that an optimizer of
/// the core can search over states.
///
/// Supported: RealVectorStateSpace of any dimension (finite bounds), SO2StateSpace,
/// SO3StateSpace, and compound spaces built from these (SE2, SE3, Dubins/Reeds-Shepp, user
/// compounds). The encoding per component:
/// - RealVector(n): the n coordinates, inside the space's bounds.
/// - SO2: the angle, in [-pi, pi].
/// - SO3: a rotation vector v (axis * angle) in the box [-pi, pi]^3. Every point of the box
///   decodes to a unit quaternion (rotation by |v| about v/|v|), so a candidate is always a
///   valid state; the encoding of a state has |v| <= pi. Three parameters instead of
///   copyToReals' four (x, y, z, w) keep the search space free of the non-normalised directions
///   (a 7-real SE3 vector has a dimension that changes nothing after normalisation).
///   So SE3 is encoded by 6 reals (= getDimension()), while copyToReals gives 7.
/// The decoded reals are written with StateSpace::copyFromReals and then enforceBounds() is
/// applied, so the state is inside the space's bounds.
///
/// Refused (std::invalid_argument naming the space): a RealVector dimension with an infinite
/// or reversed bound, a space type not listed above (no real coordinates we know how to
/// encode, e.g. a discrete or time space), or a compound with no components.

#include <cstddef>
#include <string>
#include <vector>

#include <ompl/base/StateSpace.h>

namespace ompl_mcoa
{
    class StateEncoder
    {
    public:
        /// Builds the encoding of `space` (which must have been set up, so that its value
        /// locations are known). Throws std::invalid_argument naming the space when unsupported.
        explicit StateEncoder(ompl::base::StateSpacePtr space);

        /// Reals per state in the encoding (6 for SE3, 3 for SE2, n for R^n).
        std::size_t dimension() const
        {
            return lower_.size();
        }
        const std::vector<double> &lowerBounds() const
        {
            return lower_;
        }
        const std::vector<double> &upperBounds() const
        {
            return upper_;
        }

        /// Writes the state encoded by x[0..dimension()) into `state` (always a valid state of the
        /// space, inside its bounds). Thread-safe.
        void decode(const double *x, ompl::base::State *state) const;

        /// Encodes `state` into x[0..dimension()), inside the box. decode(encode(s)) == s up to
        /// rounding (the quaternion sign is normalised to w >= 0). Thread-safe.
        void encode(const ompl::base::State *state, double *x) const;

        /// A one-line description, e.g. "SE3StateSpace0: R^3 [3] + SO3 rotation vector [3]".
        const std::string &description() const
        {
            return description_;
        }

        const ompl::base::StateSpacePtr &space() const
        {
            return space_;
        }

    private:
        enum class Kind
        {
            Real,
            SO2,
            SO3
        };
        struct Component
        {
            Kind kind;
            std::size_t reals;  ///< offset in copyToReals' layout
            std::size_t code;   ///< offset in the encoding
            std::size_t n;      ///< coordinates (Real only)
        };

        void add(const ompl::base::StateSpace *s, std::size_t &reals, std::string &desc);

        ompl::base::StateSpacePtr space_;
        std::vector<Component> parts_;
        std::vector<double> lower_, upper_;
        std::size_t realCount_{0};
        std::string description_;
    };
}  // namespace ompl_mcoa
