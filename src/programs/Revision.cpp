#include "ompl_mcoa/programs/Revision.h"

#include "ompl_mcoa/planners/OmplCompat.h"

namespace ompl_mcoa::programs
{
    const char *buildRevision()
    {
        // Written at every build by cmake/WriteRevision.cmake.
        return
#include "ompl_mcoa_revision.inc"
            ;
    }

    std::string versionLine(const std::string &program)
    {
        return program + " (ompl-mcoa " + OMPL_MCOA_VERSION + ", revision " + buildRevision() + ", OMPL " +
               compat::omplVersion() + ")";
    }
}  // namespace ompl_mcoa::programs
