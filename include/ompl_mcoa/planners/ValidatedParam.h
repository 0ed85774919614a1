#pragma once
/// \file ValidatedParam.h
/// \brief An OMPL planner parameter that parses strictly and checks a range.
///
/// OMPL's SpecificParam<unsigned int> converts with std::stoul, which turns "-5" into 4294967291
/// and "12abc" into 12; a planner then allocates a population of four billion. A ValidatedParam
/// is added with `params().add(...)` in place of `declareParam<T>`: ParamSet::setParam() returns
/// false, with an OMPL_ERROR naming the parameter, the value and the accepted range, for
///   - a sign on an unsigned value, trailing text, an empty value, NaN, infinity, hex;
///   - a value outside the declared range;
///   - a value the setter itself refuses (it throws std::invalid_argument);
/// and the old value stays. The range suggestion that Planner Arena and getParams() show is
/// built from the same bounds as the check (optim::unsignedParam and friends), so what a GUI
/// offers is what the planner accepts.
///
/// \code
/// params().add(ompl_mcoa::makeValidatedParam("waypoints", this, &MyPlanner::setWaypoints,
///                                            &MyPlanner::getWaypoints, 1, 1000));
/// \endcode

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include <ompl/base/GenericParam.h>

#include "ompl_mcoa/optim/Params.h"

namespace ompl_mcoa
{
    /// A parameter of an OMPL ParamSet backed by an optim::Param (strict parser + range).
    class ValidatedParam : public ompl::base::GenericParam
    {
    public:
        /// Takes the name, the range suggestion and the accessors of `param`.
        explicit ValidatedParam(optim::Param param);

        /// Parses, checks and sets; false (old value kept, OMPL_ERROR logged) on a refused value.
        bool setValue(const std::string &value) override;
        std::string getValue() const override;

        /// The message of the last refused value ("" after a successful set).
        const std::string &lastError() const
        {
            return lastError_;
        }

    private:
        optim::Param param_;
        std::string lastError_;
    };

    using ValidatedParamPtr = std::shared_ptr<ValidatedParam>;

    /// An unsigned integer parameter in [lo, hi] bound to a setter and getter of `owner`.
    template <typename Owner, typename T>
    ValidatedParamPtr makeValidatedParam(
        const std::string &name, Owner *owner, void (Owner::*set)(T), T (Owner::*get)() const, std::uint64_t lo,
        std::uint64_t hi,
        std::enable_if_t<std::is_integral_v<T> && std::is_unsigned_v<T> && !std::is_same_v<T, bool>, int> = 0)
    {
        static_assert(sizeof(T) <= sizeof(std::uint64_t));
        return std::make_shared<ValidatedParam>(optim::unsignedParam(
            name, "", lo, hi, [owner, set](std::uint64_t v) { (owner->*set)(static_cast<T>(v)); },
            [owner, get] { return static_cast<std::uint64_t>((owner->*get)()); }));
    }

    /// A finite real parameter in [lo, hi].
    template <typename Owner>
    ValidatedParamPtr makeValidatedParam(const std::string &name, Owner *owner, void (Owner::*set)(double),
                                         double (Owner::*get)() const, double lo, double hi)
    {
        return std::make_shared<ValidatedParam>(optim::realParam(
            name, "", lo, hi, [owner, set](double v) { (owner->*set)(v); }, [owner, get] { return (owner->*get)(); }));
    }

    /// A boolean parameter (true/false, on/off, yes/no, 1/0).
    template <typename Owner>
    ValidatedParamPtr makeValidatedParam(const std::string &name, Owner *owner, void (Owner::*set)(bool),
                                         bool (Owner::*get)() const)
    {
        return std::make_shared<ValidatedParam>(optim::boolParam(
            name, "", [owner, set](bool v) { (owner->*set)(v); }, [owner, get] { return (owner->*get)(); }));
    }

    /// A string parameter whose setter validates (throws std::invalid_argument) and whose
    /// accepted values are `choices` (shown as the range suggestion "a,b,c").
    template <typename Owner>
    ValidatedParamPtr makeValidatedParam(const std::string &name, Owner *owner, void (Owner::*set)(const std::string &),
                                         std::string (Owner::*get)() const, const std::vector<std::string> &choices)
    {
        std::string range;
        for (const auto &c : choices)
            range += (range.empty() ? "" : ",") + c;
        return std::make_shared<ValidatedParam>(optim::Param{name, "", range,
                                                             [owner, set](const std::string &v) { (owner->*set)(v); },
                                                             [owner, get] { return (owner->*get)(); }});
    }

    /// The same kinds bound to a field of a stage's settings (the pipeline's stages declare their
    /// parameters this way): an unsigned integer in [lo, hi], a finite real in [lo, hi], a boolean.
    template <typename T>
    ValidatedParamPtr makeFieldParam(
        const std::string &name, T &field, std::uint64_t lo, std::uint64_t hi,
        std::enable_if_t<std::is_integral_v<T> && std::is_unsigned_v<T> && !std::is_same_v<T, bool>, int> = 0)
    {
        return std::make_shared<ValidatedParam>(optim::unsignedParam(
            name, "", lo, hi, [&field](std::uint64_t v) { field = static_cast<T>(v); },
            [&field] { return static_cast<std::uint64_t>(field); }));
    }
    inline ValidatedParamPtr makeFieldParam(const std::string &name, double &field, double lo, double hi)
    {
        return std::make_shared<ValidatedParam>(optim::realParam(
            name, "", lo, hi, [&field](double v) { field = v; }, [&field] { return field; }));
    }
    inline ValidatedParamPtr makeFieldParam(const std::string &name, bool &field)
    {
        return std::make_shared<ValidatedParam>(optim::boolParam(
            name, "", [&field](bool v) { field = v; }, [&field] { return field; }));
    }
    /// A string field whose \p parse turns a value into the stored one or throws
    /// std::invalid_argument; `choices` is the range suggestion "a,b,c".
    inline ValidatedParamPtr makeFieldParam(const std::string &name, std::string &field,
                                            const std::vector<std::string> &choices,
                                            std::function<std::string(const std::string &)> parse)
    {
        std::string range;
        for (const auto &c : choices)
            range += (range.empty() ? "" : ",") + c;
        return std::make_shared<ValidatedParam>(optim::Param{
            name, "", range, [&field, parse](const std::string &v) { field = parse(v); }, [&field] { return field; }});
    }
}  // namespace ompl_mcoa
