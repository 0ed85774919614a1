#pragma once
/// \file RandomSearch.h
/// \brief The null optimizer: uniform random search over the bounds, a baseline for what the
/// other optimizers' update rules add.
///
/// Reference: J. Matyas, "Random optimization", Automation and Remote Control 26, 1965, and
/// S. H. Brooks, "A discussion of random methods for seeking maxima", Operations Research 6,
/// 1958 (pure random search). There is no such algorithm in the MCOA reference repository:
/// issue 13 asks for it as the null hypothesis of "MCOA is what does it".
///
/// Each iteration draws N points independently and uniformly in the box (row by row,
/// coordinate by coordinate), evaluates them as one batch, and row i of the population keeps
/// the better of itself and the i-th new point (strict improvement). No proposal depends on the
/// population, so the search is the same whatever the population holds: warm-start points
/// (setInitialPoints()) are kept as long as nothing random beats them, but never guide it.
/// Evaluations: N at initialisation, N per iteration. The run returns the best point ever
/// evaluated (Evaluator), like every optimizer of the core. No parameters of its own.

#include <vector>

#include "ompl_mcoa/optim/Algorithm.h"

namespace ompl_mcoa::optim
{
    class RandomSearch : public Algorithm
    {
    public:
        RandomSearch();

    protected:
        void iterate(Context &ctx) override;

    private:
        std::vector<double> x_, f_;
    };
}  // namespace ompl_mcoa::optim
