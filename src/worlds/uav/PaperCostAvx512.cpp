// The paper's cost kernel for AVX-512 (F, CD, DQ, BW: 8 lanes); this file alone is compiled
// with those flags (src/worlds/uav/CMakeLists.txt) and runs only where the CPU has them.
#include "PaperCostKernelImpl.h"

namespace ompl_mcoa::worlds::uav::kernel
{
    Function avx512Kernel()
    {
        return &detail::evaluatePaths<xsimd::avx512bw>;
    }
}  // namespace ompl_mcoa::worlds::uav::kernel
