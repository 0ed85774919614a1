#include "ompl_mcoa/optim/algorithms/RandomSearch.h"

namespace ompl_mcoa::optim
{
    RandomSearch::RandomSearch()
      : Algorithm("Random", "Uniform random search over the bounds, the null optimizer (Brooks 1958)")
    {
    }

    void RandomSearch::iterate(Context &ctx)
    {
        const std::size_t n = pop_.size(), d = ctx.dim;
        x_.resize(n * d);
        f_.resize(n);
        for (std::size_t i = 0; i < n; ++i)
            uniformPoint(ctx.rng, ctx.lower, ctx.upper, x_.data() + i * d);
        ctx.eval.evaluate(x_.data(), n, f_.data());
        for (std::size_t i = 0; i < n; ++i)
            greedyReplace(pop_, i, x_.data() + i * d, f_[i]);
    }
}  // namespace ompl_mcoa::optim
