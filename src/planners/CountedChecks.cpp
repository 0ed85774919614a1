#include "ompl_mcoa/planners/CountedChecks.h"

#include <utility>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/samplers/InformedStateSampler.h>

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

        /// OMPL 2's subtractCosts and motionCostBestEstimate keep OMPL's defaults: no planner of
        /// OMPL 2.0.2 calls them.
        class CountedObjective : public ob::OptimizationObjective
        {
        public:
            CountedObjective(ob::OptimizationObjectivePtr inner, Counter counter)
              : ob::OptimizationObjective(inner->getSpaceInformation())
              , inner_(std::move(inner))
              , counter_(std::move(counter))
            {
                description_ = inner_->getDescription();
                setCostThreshold(inner_->getCostThreshold());
                if (inner_->hasCostToGoHeuristic())
                {
                    const ob::OptimizationObjective *in = inner_.get();
                    setCostToGoHeuristic([in](const ob::State *s, const ob::Goal *g) { return in->costToGo(s, g); });
                }
            }
            bool isSatisfied(ob::Cost c) const override
            {
                return inner_->isSatisfied(c);
            }
            bool isCostBetterThan(ob::Cost c1, ob::Cost c2) const override
            {
                return inner_->isCostBetterThan(c1, c2);
            }
            bool isCostEquivalentTo(ob::Cost c1, ob::Cost c2) const override
            {
                return inner_->isCostEquivalentTo(c1, c2);
            }
            bool isFinite(ob::Cost c) const override
            {
                return inner_->isFinite(c);
            }
            ob::Cost betterCost(ob::Cost c1, ob::Cost c2) const override
            {
                return inner_->betterCost(c1, c2);
            }
            ob::Cost stateCost(const ob::State *s) const override
            {
                return inner_->stateCost(s);
            }
            ob::Cost motionCost(const ob::State *s1, const ob::State *s2) const override
            {
                counter_->fetch_add(1, std::memory_order_relaxed);
                return inner_->motionCost(s1, s2);
            }
            ob::Cost combineCosts(ob::Cost c1, ob::Cost c2) const override
            {
                return inner_->combineCosts(c1, c2);
            }
            ob::Cost identityCost() const override
            {
                return inner_->identityCost();
            }
            ob::Cost infiniteCost() const override
            {
                return inner_->infiniteCost();
            }
            ob::Cost initialCost(const ob::State *s) const override
            {
                return inner_->initialCost(s);
            }
            ob::Cost terminalCost(const ob::State *s) const override
            {
                return inner_->terminalCost(s);
            }
            bool isSymmetric() const override
            {
                return inner_->isSymmetric();
            }
            ob::Cost averageStateCost(unsigned int numStates) const override
            {
                return inner_->averageStateCost(numStates);
            }
            ob::Cost motionCostHeuristic(const ob::State *s1, const ob::State *s2) const override
            {
                return inner_->motionCostHeuristic(s1, s2);
            }
            ob::InformedSamplerPtr allocInformedStateSampler(const ob::ProblemDefinitionPtr &pdef,
                                                             unsigned int maxNumberCalls) const override
            {
                return inner_->allocInformedStateSampler(pdef, maxNumberCalls);
            }
            void print(std::ostream &out) const override
            {
                inner_->print(out);
            }

        private:
            ob::OptimizationObjectivePtr inner_;
            Counter counter_;
        };
    }  // namespace

    ompl::geometric::PathGeometric onSpaceInformation(const ompl::geometric::PathGeometric &path,
                                                      const ob::SpaceInformationPtr &si)
    {
        if (path.getSpaceInformation() == si)
            return path;
        ompl::geometric::PathGeometric own(si);
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
            own.append(path.getState(i));
        return own;
    }

    ob::OptimizationObjectivePtr countedObjective(const ob::OptimizationObjectivePtr &opt, Counter counter)
    {
        return std::make_shared<CountedObjective>(opt, std::move(counter));
    }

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

    CountedSpace::CountedSpace(const ob::SpaceInformationPtr &original, const ob::OptimizationObjectivePtr &opt)
      : counter(std::make_shared<std::atomic<std::uint64_t>>(0))
    {
        si = countedSpaceInformation(original, counter);
        objective = countedObjective(opt, counter);
    }
}  // namespace ompl_mcoa
