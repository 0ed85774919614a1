#include "ompl_mcoa/planners/CountedChecks.h"

#include <utility>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/StateValidityChecker.h>

namespace ob = ompl::base;

namespace ompl_mcoa
{
    namespace
    {
        using Counter = std::shared_ptr<std::atomic<std::uint64_t>>;

        class CountedValidityChecker : public ob::StateValidityChecker
        {
        public:
            CountedValidityChecker(ob::SpaceInformation *si, ob::StateValidityCheckerPtr inner, Counter counter)
              : ob::StateValidityChecker(si), inner_(std::move(inner)), counter_(std::move(counter))
            {
                specs_ = inner_->getSpecs();
            }
            bool isValid(const ob::State *state) const override
            {
                counter_->fetch_add(1, std::memory_order_relaxed);
                return inner_->isValid(state);
            }
            bool isValid(const ob::State *state, double &dist) const override
            {
                counter_->fetch_add(1, std::memory_order_relaxed);
                return inner_->isValid(state, dist);
            }
            bool isValid(const ob::State *state, double &dist, ob::State *validState,
                         bool &validStateAvailable) const override
            {
                counter_->fetch_add(1, std::memory_order_relaxed);
                return inner_->isValid(state, dist, validState, validStateAvailable);
            }
            double clearance(const ob::State *state) const override
            {
                return inner_->clearance(state);
            }
            double clearance(const ob::State *state, ob::State *validState, bool &validStateAvailable) const override
            {
                return inner_->clearance(state, validState, validStateAvailable);
            }

        private:
            ob::StateValidityCheckerPtr inner_;
            Counter counter_;
        };

        /// Does not update MotionValidator's own valid/invalid counters (plain integers, not
        /// safe across threads); the inner validator keeps its own.
        class CountedMotionValidator : public ob::MotionValidator
        {
        public:
            CountedMotionValidator(ob::SpaceInformation *si, ob::MotionValidatorPtr inner, Counter counter)
              : ob::MotionValidator(si), inner_(std::move(inner)), counter_(std::move(counter))
            {
            }
            bool checkMotion(const ob::State *s1, const ob::State *s2) const override
            {
                counter_->fetch_add(1, std::memory_order_relaxed);
                return inner_->checkMotion(s1, s2);
            }
            bool checkMotion(const ob::State *s1, const ob::State *s2,
                             std::pair<ob::State *, double> &lastValid) const override
            {
                counter_->fetch_add(1, std::memory_order_relaxed);
                return inner_->checkMotion(s1, s2, lastValid);
            }

        private:
            ob::MotionValidatorPtr inner_;
            Counter counter_;
        };
    }  // namespace

    ob::SpaceInformationPtr countedSpaceInformation(const ob::SpaceInformationPtr &si, Counter counter)
    {
        auto counted = std::make_shared<ob::SpaceInformation>(si->getStateSpace());
        counted->setStateValidityChecker(
            std::make_shared<CountedValidityChecker>(counted.get(), si->getStateValidityChecker(), counter));
        counted->setMotionValidator(
            std::make_shared<CountedMotionValidator>(counted.get(), si->getMotionValidator(), std::move(counter)));
        counted->setStateValidityCheckingResolution(si->getStateValidityCheckingResolution());
        counted->setup();
        return counted;
    }
}  // namespace ompl_mcoa
