// The paper's cost kernel for AVX2 with FMA (4 lanes); this file alone is compiled with
// -mavx2 -mfma (src/worlds/uav/CMakeLists.txt) and runs only where the CPU has them.
#include "PaperCostKernelImpl.h"

namespace ompl_mcoa::worlds::uav::kernel
{
    Function avx2Kernel()
    {
        return &detail::evaluatePaths<xsimd::fma3<xsimd::avx2>>;
    }
}  // namespace ompl_mcoa::worlds::uav::kernel
