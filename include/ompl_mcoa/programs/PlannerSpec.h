#pragma once
/// \file PlannerSpec.h
/// \brief The one planner syntax of every program: `NAME[/param=value...]`.
///
/// `mcoa_plan --planner MCOA/opposition=init/waypoints=12`, `mcoa_benchmark --planners
/// MCOA,MCOA/opposition=off,RRTstar/range=5` and `paper_uav --algorithms MCOA/opposition=off`
/// all read a planner (or an optimizer of the core) and its parameters this way, and set the
/// parameters through the planner's own ParamSet, so the accepted names and ranges are the ones
/// the planner declares (declareParam and its range suggestion): one source for both.
///
/// A parameter is refused, with a BadInput naming the planner, the parameter and the accepted
/// range, when its name is unknown, its value is not of the parameter's form, lies outside the
/// declared numeric range ("lo:step:hi"), is not one of a declared choice list ("a,b,c"), or
/// when the planner's setter refuses it (setParam returns false or throws). A spec itself is
/// refused when a part is empty (`MCOA//`, `MCOA/`, `/MCOA`), a parameter has no name
/// (`MCOA/=3`) or no value (`MCOA/iterations=`), or a parameter is given twice
/// (`MCOA/iterations=1/iterations=2`; names are case-sensitive, as the planners' ParamSets are, so
/// `Iterations` is another name, which the planner then refuses as unknown).

#include <string>
#include <utility>
#include <vector>

#include <ompl/base/Planner.h>

#include "ompl_mcoa/optim/Algorithm.h"
#include "ompl_mcoa/programs/Cli.h"

namespace ompl_mcoa::programs
{
    struct PlannerSpec
    {
        std::string text;                                         ///< as written, e.g. "mcoa/opposition=off"
        std::string name;                                         ///< canonical planner or optimizer name, e.g. "MCOA"
        std::vector<std::pair<std::string, std::string>> params;  ///< in the order written
        bool metaheuristic{false};                                ///< an optimizer of the core (a MetaheuristicPlanner)

        /// NAME, or NAME(p=v,q=w): a name without '/' for OMPL's benchmark logs.
        std::string label() const;
        /// The value the spec gives parameter \p param (given at most once), or nullptr.
        const std::string *find(const std::string &param) const;
    };

    /// Splits a planner spec into its name, as written, and its parameters, checking the syntax
    /// only (see above); for a program whose planners are not all PlannerFactory's
    /// (mcoa_hypercube). Throws BadInput "planner spec 'TEXT': ...".
    PlannerSpec splitPlannerSpec(const std::string &text);

    /// Parses a planner spec; the name is any planner of PlannerFactory (listPlanners()).
    /// Throws BadInput for an unknown name (listing the valid ones) or a bad part (see above).
    PlannerSpec parsePlannerSpec(const std::string &text);

    /// Parses an optimizer spec (paper_uav, mcoa_cec2014): the name is any optimizer of the
    /// core's registry (optim::listAlgorithms()).
    PlannerSpec parseOptimizerSpec(const std::string &text);

    /// Comma-separated specs (empty items skipped); \p what names the option in messages.
    std::vector<PlannerSpec> parsePlannerSpecs(const std::string &list, const std::string &what);
    std::vector<PlannerSpec> parseOptimizerSpecs(const std::string &list, const std::string &what);

    /// Sets one parameter through planner.params() after checking it against the declared
    /// range; \p context prefixes the message (e.g. "--population" when an option stands for the
    /// parameter; default: "PLANNER: parameter 'NAME'"). Throws BadInput.
    void applyParam(ompl::base::Planner &planner, const std::string &name, const std::string &value,
                    const std::string &context = "");

    /// Every parameter of the spec, in order (later ones override earlier ones).
    void applyParams(ompl::base::Planner &planner, const PlannerSpec &spec);

    /// The same for an optimizer of the core (optim::ParamSet::set, which checks its ranges).
    void applyParam(optim::Algorithm &algorithm, const std::string &name, const std::string &value,
                    const std::string &context = "");
    void applyParams(optim::Algorithm &algorithm, const PlannerSpec &spec);

    /// Throws BadInput when \p population is below what \p algorithm accepts
    /// (Algorithm::minPopulationSize; start() would refuse it only after the output began):
    /// "SPEC: population size N is below its minimum M".
    void checkMinimumPopulation(const optim::Algorithm &algorithm, const PlannerSpec &spec, std::uint64_t population);

    /// The range MetaheuristicPlanner declares for \p param ("lo:step:hi" or a choice list), so a
    /// program option that stands for the parameter (--population for population_size) can be
    /// checked before any planner exists. Empty when the parameter declares none.
    std::string metaheuristicParamRange(const std::string &param);

    /// Checks the text of an option that stands for a MetaheuristicPlanner parameter against
    /// that parameter's declared range and returns it as an integer. Throws BadInput
    /// "OPTION: ... [lo, hi] (the planner's parameter PARAM)".
    std::uint64_t parsePlannerCount(const std::string &option, const std::string &text, const std::string &param);

    /// The same for an option that stands for a parameter every optimizer of the core declares
    /// (population_size): the range of optim::Algorithm's ParamSet.
    std::uint64_t parseOptimizerCount(const std::string &option, const std::string &text, const std::string &param);
}  // namespace ompl_mcoa::programs
