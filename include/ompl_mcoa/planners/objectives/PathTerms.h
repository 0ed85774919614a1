#pragma once
/// \file PathTerms.h
/// \brief The terms of a whole-path objective (docs/objectives.md): a turning-angle limit, a
/// climb-angle limit, a curvature bound from a minimum turning radius, angle over length
/// (Bench-MR's AOL) and a clearance band, each a soft term (weight x value, added to the base
/// cost) and/or a hard limit (a path that breaks it is not a solution). Parsed from the spec
/// syntax of the programs: `TERM[/key=value|/flag...]`, terms joined by `+`, e.g.
/// `turn/limit=45/leg=1/share=0.3+curvature/radius=2/hard`.

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace ompl_mcoa::objectives
{
    enum class TermKind
    {
        Turn,       ///< heading change at a vertex over a leg, beyond a limit (degrees)
        Climb,      ///< climb or descent angle of a segment beyond a limit (degrees); 3-D
        Curvature,  ///< windowed curvature beyond 1 / minimum turning radius
        Aol,        ///< Bench-MR's angle over length (radians per unit length)
        Clearance,  ///< clearance below a band (the validity checker's clearance())
    };

    /// "turn", "climb", "curvature", "aol", "clearance".
    const char *termName(TermKind kind);

    /// One term. value() of a path (PathObjective::evaluate) is, by kind:
    /// - Turn: sum over vertices of max(0, turn - limit) * min(1, share / leg), radians (turn
    ///   over the leg as in PathGeometry.h; share = the vertex's arc length; leg 0: factor 1).
    /// - Climb: the altitude climbed or descended beyond the limit angle (climbExcess).
    /// - Curvature: sum over vertices of max(0, curvature - 1 / radius) * share (radians).
    /// - Aol: angle over length itself (no limit as a soft term).
    /// - Clearance: integral along the path of max(0, band - clearance) (length x length).
    /// The hard limit of each: every vertex's turn <= limit, every segment's climb <= limit,
    /// every vertex's curvature <= 1 / radius, AOL <= limit, every clearance sample >= band;
    /// each with a relative slack `tolerance` (curvature and clearance are sampled measures).
    struct PathTerm
    {
        static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
        TermKind kind{TermKind::Turn};
        double weight{0};        ///< soft weight: cost units per unit of value(); 0: no soft term
        double share{nan};       ///< calibrated weight: value(reference) x weight = share x base cost(reference)
        bool hard{false};        ///< also a hard limit
        double limit{nan};       ///< turn, climb: degrees; curvature: minimum radius; clearance: band; aol: max AOL
        double window{0};        ///< turn: the leg; curvature: the window (0: radius / 4); 0 for the others
        bool horizontal{false};  ///< turn, curvature: in the plane of the first two coordinates
        double tolerance{1e-3};  ///< relative slack of the hard limit

        bool soft() const
        {
            return weight > 0;
        }
        /// The limit in the unit value() compares with: radians for angles, 1 / radius for the
        /// curvature, the band for clearance, the AOL itself.
        double limitValue() const;
        /// The window actually used (curvature: radius / 4 when 0).
        double effectiveWindow() const;
        /// The term as a spec, with the weight actually used (e.g. "turn/limit=45/leg=1/weight=2.5").
        std::string spec() const;
    };

    /// Largest accepted weight of a soft term (as the UAV world file's weights).
    constexpr double kMaxTermWeight = 1e6;
    /// Largest accepted calibration share.
    constexpr double kMaxTermShare = 10.0;

    /// Parses a spec; throws std::invalid_argument naming the term, the key and the accepted
    /// range (docs/bad-input.md lists every message). An empty text gives no terms.
    std::vector<PathTerm> parsePathTerms(const std::string &text);

    /// The terms as one spec (terms joined by '+').
    std::string describeTerms(const std::vector<PathTerm> &terms);
}  // namespace ompl_mcoa::objectives
