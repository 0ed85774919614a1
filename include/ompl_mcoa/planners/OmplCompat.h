#pragma once
/// \file OmplCompat.h
/// \brief The one place where the project differs between the OMPL versions it supports
/// (1.5.2, Debian bookworm's, and 2.0.2, the newest release; both built and tested by CI).
///
/// Everything else includes OMPL's headers and calls its API directly; where a name or a
/// signature changed between 1.x and 2.x, the code calls the function here instead, so that a
/// reader finds every version difference in this file and no `#if` appears anywhere else.
/// The version numbers come from `ompl/config.h` (OMPL_MAJOR/MINOR/PATCH_VERSION; the
/// `OMPL_VERSION` string is empty in Debian's 1.5.2 package, so it is not used).
///
/// Differences handled:
/// - PathSimplifier::shortcutPath (random partial shortcuts, Geraerts & Overmars 2004) was
///   renamed partialShortcutPath in OMPL 1.7.0, same parameters and behaviour; the
///   ropeShortcutPath added then (RRT-Rope, deterministic) is another algorithm, no stand-in.
/// - OwenStateSpace (the Dubins airplane: a turning radius and a climb-angle limit) exists from
///   OMPL 1.6.0 on: makeOwenStateSpace() returns null before (the Owen peers of
///   objectives/CurvedSpacePlanner.h are then not offered).
/// - BIT* and ABIT* register the progress properties "current free states" and "current graph
///   vertices" (which read the graph while solve() changes it) before OMPL 1.6.0 only (removed
///   upstream by "Clean up BIT* planner progress properties", ompl#784): see
///   kBitstarHasUnsafeProgressProperties.

#include <memory>
#include <string>

#include <ompl/base/StateSpace.h>
#include <ompl/config.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>

/// OMPL's version as one comparable number, major * 1000000 + minor * 1000 + patch (the
/// encoding of OMPL_VERSION_VALUE in ompl/config.h).
#define OMPL_MCOA_OMPL_VERSION_NUMBER(major, minor, patch) ((major)*1000000 + (minor)*1000 + (patch))
/// True when the OMPL being compiled against is at least major.minor.patch.
#define OMPL_MCOA_OMPL_AT_LEAST(major, minor, patch)                                                                   \
    (OMPL_MCOA_OMPL_VERSION_NUMBER(OMPL_MAJOR_VERSION, OMPL_MINOR_VERSION, OMPL_PATCH_VERSION) >=                      \
     OMPL_MCOA_OMPL_VERSION_NUMBER(major, minor, patch))

#if !OMPL_MCOA_OMPL_AT_LEAST(1, 5, 0)
#error "ompl-mcoa needs OMPL 1.5 or newer (tested: 1.5.2 and 2.0.2)"
#endif

#if OMPL_MCOA_OMPL_AT_LEAST(1, 6, 0)
#include <ompl/base/spaces/OwenStateSpace.h>
#endif

namespace ompl_mcoa::compat
{
    /// The OMPL version compiled against, "major.minor.patch" (from the numeric macros, which
    /// every release fills in).
    inline std::string omplVersion()
    {
        return std::to_string(OMPL_MAJOR_VERSION) + "." + std::to_string(OMPL_MINOR_VERSION) + "." +
               std::to_string(OMPL_PATCH_VERSION);
    }

    /// Whether OMPL's BIT* and ABIT* still register the two progress properties that read their
    /// graph unsynchronised (OMPL < 1.6.0); the factory's variants drop them either way.
    constexpr bool kBitstarHasUnsafeProgressProperties = !OMPL_MCOA_OMPL_AT_LEAST(1, 6, 0);

    /// Whether OMPL's DubinsStateSpace can be used on long paths (1.7.0 on). Before, its path
    /// formulas assert their result to a fixed tolerance of 2e-6, which a path many turning radii
    /// long exceeds by rounding, and a failed assertion stops the process (Debian's 1.5.2 is
    /// built with assertions: a 64 x 64 game-map crop with a turning radius of one cell hit it
    /// within 5 runs of 1 s); 1.7.0 scales the tolerance with the path's length.
    constexpr bool kHasSafeDubinsStateSpace = OMPL_MCOA_OMPL_AT_LEAST(1, 7, 0);

    /// Whether OMPL has OwenStateSpace (1.6.0 on).
    constexpr bool kHasOwenStateSpace = OMPL_MCOA_OMPL_AT_LEAST(1, 6, 0);

    /// An OwenStateSpace (a compound: position RealVector(3), then yaw SO2) with this turning
    /// radius and largest climb angle (radians); null before OMPL 1.6.0.
    inline ompl::base::StateSpacePtr makeOwenStateSpace(double turningRadius, double maxPitch)
    {
#if OMPL_MCOA_OMPL_AT_LEAST(1, 6, 0)
        return std::make_shared<ompl::base::OwenStateSpace>(turningRadius, maxPitch);
#else
        (void)turningRadius;
        (void)maxPitch;
        return nullptr;
#endif
    }

    /// Random partial shortcutting with OMPL's defaults (as many attempts as the path has
    /// states): `shortcutPath` before OMPL 1.7, `partialShortcutPath` from 1.7 on. Returns true
    /// if the path changed.
    inline bool partialShortcutPath(ompl::geometric::PathSimplifier &simplifier, ompl::geometric::PathGeometric &path)
    {
#if OMPL_MCOA_OMPL_AT_LEAST(1, 7, 0)
        return simplifier.partialShortcutPath(path);
#else
        return simplifier.shortcutPath(path);
#endif
    }
}  // namespace ompl_mcoa::compat
