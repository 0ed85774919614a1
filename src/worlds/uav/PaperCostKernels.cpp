// The vector kernels' entry points when they are not built (no xsimd, or not x86-64): none,
// so PaperCost runs its scalar code.
#include "PaperCostKernel.h"

#ifndef OMPL_MCOA_HAVE_XSIMD_KERNELS
namespace ompl_mcoa::worlds::uav::kernel
{
    Function avx2Kernel()
    {
        return nullptr;
    }
    Function avx512Kernel()
    {
        return nullptr;
    }
}  // namespace ompl_mcoa::worlds::uav::kernel
#endif
