// cost = paper_cost_oct(x): the port's paper UAV cost (PaperCost on World::paper(), 5 UAVs,
// dimension 120) as an Octave function, so the reference MATLAB optimizer (coedv-hub/MCOA,
// MCOA.m, not part of this repository) can be run under Octave on the port's cost at the
// paper's full budget: the reference's own Cost.m costs about 30 ms per evaluation under
// Octave, this about 10 us. The two costs agree on 61 reference vectors to 1e-9
// (tests/worlds/uav, golden values), so a difference between the reference optimizer and the
// port's on this cost lies in the optimizers. With a second output, [cost, J] = ..., J is the
// 1x4 vector J1..J4 summed over the UAVs. Build: benchmark/experiments/reference/build-octave-cost.sh.
#include <octave/oct.h>

#include "ompl_mcoa/worlds/uav/PaperCost.h"

DEFUN_DLD(paper_cost_oct, args, nargout, "cost = paper_cost_oct(x): the port's paper UAV cost (5 UAVs, 120 values)")
{
    using namespace ompl_mcoa::worlds::uav;
    static const World world = World::paper();
    static const PaperCost cost(world);
    if (args.length() != 1)
        print_usage();
    const NDArray x = args(0).array_value();
    if (static_cast<std::size_t>(x.numel()) != cost.dimension())
        error("paper_cost_oct: x has %ld values, the paper's cost needs %zu", static_cast<long>(x.numel()),
              cost.dimension());
    const PaperCostTerms t = cost.evaluate(x.data());
    octave_value_list out;
    out(0) = t.cost;
    if (nargout > 1)
    {
        RowVector j(4);
        j(0) = t.J1;
        j(1) = t.J2;
        j(2) = t.J3;
        j(3) = t.J4;
        out(1) = j;
    }
    return out;
}
