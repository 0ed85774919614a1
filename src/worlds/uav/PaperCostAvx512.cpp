// The paper's cost kernel for AVX-512 (F, CD, DQ, BW: 8 lanes); this file alone is compiled
// with those flags (src/worlds/uav/CMakeLists.txt) and runs only where the CPU has them.
// xsimd defines two non-template scalar helpers (the large-argument range reduction of sin
// and cos) inline in its headers: compiled here with this file's flags, each would be a weak
// symbol the linker could also pick for the other kernel. Renamed per file, they stay apart.
#define __kernel_rem_pio2 ompl_mcoa_kernel_rem_pio2_avx512
#define __ieee754_rem_pio2 ompl_mcoa_ieee754_rem_pio2_avx512
#include "PaperCostKernelImpl.h"

namespace ompl_mcoa::worlds::uav::kernel
{
    Function avx512Kernel()
    {
        return &detail::evaluatePaths<xsimd::avx512bw>;
    }
}  // namespace ompl_mcoa::worlds::uav::kernel
