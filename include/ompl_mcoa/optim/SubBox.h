#pragma once
/// \file SubBox.h
/// \brief A problem seen in a moved frame through a narrower box: the search coordinates y are
/// the base problem's x = origin + y, and the box is a part of the base's.
///
/// Why a frame: optimizers with a pull toward the origin (COA and MCOA, whose food term shrinks
/// coordinates toward 0) search best near their origin, so a frame whose zero is a good point
/// (the straight line between a path's ends, the best path so far) helps them; for a
/// translation-invariant optimizer (PSO, DE, GWO, ...) a translation changes nothing. Why a
/// narrower box: a box around good points turns a global search into a local one (Restarts.h).
/// pagmo2 has the translation as a meta-problem (`translate`); the sub-box is this library's.
///
/// \code
/// SubBox view(problem);                         // the base's own frame and box
/// view.set(best, lower, upper);                 // zero at `best`, box [lower, upper] (base coordinates)
/// algorithm->run(view, budget);                 // searches y; view.toBase(y) is the base's point
/// \endcode

#include <cstddef>
#include <string>
#include <vector>

#include "ompl_mcoa/optim/Problem.h"

namespace ompl_mcoa::optim
{
    class SubBox : public Problem
    {
    public:
        /// The base's own frame (origin 0) and box. The base must outlive the view.
        explicit SubBox(const Problem &base);

        /// Moves the frame's zero to \p origin and narrows the box to [lower, upper], all in base
        /// coordinates; the box is intersected with the base's. Throws std::invalid_argument, and
        /// changes nothing, on a size mismatch, an empty intersection or a non-finite origin.
        void set(const std::vector<double> &origin, const std::vector<double> &lower, const std::vector<double> &upper);
        /// The frame's zero at \p origin, the base's whole box.
        void setOrigin(const std::vector<double> &origin);

        /// The frame's zero in base coordinates.
        const std::vector<double> &origin() const
        {
            return origin_;
        }
        /// The base's point of a search point: y + origin.
        std::vector<double> toBase(const double *y) const;
        /// The search point of a base point: x - origin (not clamped into the box).
        std::vector<double> fromBase(const std::vector<double> &x) const;
        /// The box in base coordinates (lowerBounds() + origin, without the rounding of a sum).
        const std::vector<double> &baseLower() const
        {
            return boxLower_;
        }
        const std::vector<double> &baseUpper() const
        {
            return boxUpper_;
        }
        const Problem &base() const
        {
            return base_;
        }

        std::size_t dimension() const override
        {
            return lower_.size();
        }
        const std::vector<double> &lowerBounds() const override
        {
            return lower_;
        }
        const std::vector<double> &upperBounds() const override
        {
            return upper_;
        }
        /// The base's fitness at y + origin.
        double fitness(const double *y) const override;
        bool hasBatchFitness() const override
        {
            return base_.hasBatchFitness();
        }
        void batchFitness(const double *Y, std::size_t n, double *out) const override;
        /// The base's structure (a translation keeps it).
        std::size_t pointDimension() const override
        {
            return base_.pointDimension();
        }
        std::string name() const override
        {
            return base_.name();
        }

    private:
        const Problem &base_;
        std::vector<double> origin_;
        std::vector<double> boxLower_, boxUpper_;  ///< base coordinates
        std::vector<double> lower_, upper_;        ///< the search's coordinates
    };
}  // namespace ompl_mcoa::optim
