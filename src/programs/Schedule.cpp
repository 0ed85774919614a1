// scheduleFor(): the schedule length for an evaluation budget (Schedule.h).
#include "ompl_mcoa/programs/Schedule.h"

#include <algorithm>
#include <vector>

#include "ompl_mcoa/optim/Budget.h"
#include "ompl_mcoa/optim/Registry.h"
#include "ompl_mcoa/planners/StateEncoder.h"

namespace ompl_mcoa::programs
{
    namespace
    {
        /// A fresh optimizer like \p configured: the parameters it changed from the defaults are
        /// copied by name (population_size included; seed and threads are the pilot's own).
        optim::AlgorithmPtr pilotLike(const optim::Algorithm &configured)
        {
            auto a = optim::createAlgorithm(configured.name());
            const auto defaults = optim::createAlgorithm(configured.name());
            for (const auto &p : configured.params().all())
            {
                if (p.name == "seed" || p.name == "threads")
                    continue;
                const std::string v = p.get();
                if (v != defaults->params().get(p.name))
                    a->params().set(p.name, v);
            }
            a->setSeed(kPilotSeed);
            a->setThreads(1);
            return a;
        }
    }  // namespace

    std::size_t scheduleFor(const optim::Algorithm &configured, const optim::Problem &problem,
                            std::size_t paperIterations, std::size_t evaluations)
    {
        auto a = pilotLike(configured);
        optim::Budget b;
        b.iterations = paperIterations;
        b.evaluations = kPilotEvaluations;
        const auto res = a->run(problem, b);
        if (res.history.size() < 2 || res.history.back().iteration == 0)
            return 1;
        const double e0 = static_cast<double>(res.history.front().evaluations);
        const double perIteration = (static_cast<double>(res.history.back().evaluations) - e0) /
                                    static_cast<double>(res.history.back().iteration);
        if (static_cast<double>(evaluations) <= e0 || perIteration <= 0)
            return 1;
        return std::max<std::size_t>(1,
                                     static_cast<std::size_t>((static_cast<double>(evaluations) - e0) / perIteration));
    }

    std::size_t scheduleFor(const MetaheuristicPlanner &planner, std::size_t paperIterations, std::size_t evaluations)
    {
        StateEncoder enc(planner.getSpaceInformation()->getStateSpace());
        std::vector<double> lo, hi;
        for (unsigned k = 0; k < planner.getWaypoints(); ++k)
        {
            lo.insert(lo.end(), enc.lowerBounds().begin(), enc.lowerBounds().end());
            hi.insert(hi.end(), enc.upperBounds().begin(), enc.upperBounds().end());
        }
        std::vector<double> mid(lo.size());
        for (std::size_t j = 0; j < lo.size(); ++j)
            mid[j] = 0.5 * (lo[j] + hi[j]) + 0.1 * (hi[j] - lo[j]);
        const optim::FunctionProblem sphere(lo, hi,
                                            [mid](const double *x, std::size_t d)
                                            {
                                                double s = 0;
                                                for (std::size_t j = 0; j < d; ++j)
                                                    s += (x[j] - mid[j]) * (x[j] - mid[j]);
                                                return s;
                                            });
        auto configured = optim::createAlgorithm(planner.optimizer().name());
        // The planner hands its population size to the optimizer only when a search starts.
        for (const auto &p : planner.optimizer().params().all())
            if (p.name != "seed" && p.name != "threads")
                configured->params().set(p.name, p.get());
        configured->setPopulationSize(planner.getPopulationSize());
        return scheduleFor(*configured, sphere, paperIterations, evaluations);
    }
}  // namespace ompl_mcoa::programs
