#pragma once
/// \file Params.h
/// \brief Parameters settable by name, so that the OMPL planner can forward them (ValidatedParam)
/// and the command line can set them as strings.
///
/// Every value goes through one strict parser and one range check: no wrap-around of "-1" into a
/// huge unsigned, no NaN or infinity, no trailing text ("5x"), no value outside the declared
/// range. A refused value throws std::invalid_argument whose message names the parameter, the
/// text and the accepted range, e.g.
///   parameter 'population_size': '-5' is not a non-negative integer; accepted range [1, 1000000]
/// The range suggestion shown to users (OMPL's "lo:step:hi", "0,1" or "a,b,c") is built from the
/// same bounds, so the two never disagree.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace ompl_mcoa::optim
{
    /// One named parameter: a description, a range suggestion (OMPL's "lo:step:hi" style, may be
    /// empty), and string accessors bound to the owning object.
    struct Param
    {
        std::string name;
        std::string description;
        std::string range;
        std::function<void(const std::string &)> set;  ///< throws std::invalid_argument on a bad value
        std::function<std::string()> get;
    };

    /// A parameter holding an unsigned integer in [lo, hi]; `set` only ever sees values in range.
    Param unsignedParam(const std::string &name, const std::string &description, std::uint64_t lo, std::uint64_t hi,
                        std::function<void(std::uint64_t)> set, std::function<std::uint64_t()> get);
    /// A parameter holding a finite real in [lo, hi] (both finite, lo <= hi).
    Param realParam(const std::string &name, const std::string &description, double lo, double hi,
                    std::function<void(double)> set, std::function<double()> get);
    /// A boolean: true/false, on/off, yes/no, 1/0 (any case).
    Param boolParam(const std::string &name, const std::string &description, std::function<void(bool)> set,
                    std::function<bool()> get);
    /// A choice among fixed lower-case strings (an enum in disguise), matched ignoring case.
    Param choiceParam(const std::string &name, const std::string &description, std::vector<std::string> choices,
                      std::function<void(std::size_t)> set, std::function<std::size_t()> get);

    /// An ordered set of parameters.
    class ParamSet
    {
    public:
        /// Declares a parameter bound to a variable. A numeric value outside [lo, hi] is refused.
        void add(const std::string &name, const std::string &description, double &ref, double lo, double hi);
        void add(const std::string &name, const std::string &description, std::size_t &ref, std::size_t lo,
                 std::size_t hi);
        /// Any 64-bit unsigned value (a seed).
        void add(const std::string &name, const std::string &description, std::uint64_t &ref);
        void add(const std::string &name, const std::string &description, bool &ref);
        /// A choice among fixed strings (an enum in disguise): the setter maps the string.
        void addChoice(const std::string &name, const std::string &description, std::vector<std::string> choices,
                       std::function<void(std::size_t)> set, std::function<std::size_t()> get);
        /// A fully custom parameter (prefer the factories above, which parse strictly).
        void add(Param p);

        bool has(const std::string &name) const;
        /// Throws std::invalid_argument naming the parameter (unknown name, or a bad value, why,
        /// and the accepted range).
        void set(const std::string &name, const std::string &value);
        std::string get(const std::string &name) const;
        /// The parameter called `name`; throws std::invalid_argument listing the known names.
        const Param &find(const std::string &name) const;
        const std::vector<Param> &all() const
        {
            return params_;
        }

    private:
        std::vector<Param> params_;
    };

    /// Strict parsers: they throw std::invalid_argument that names `what`, quotes the text and
    /// says what was expected. Leading and trailing blanks are ignored; nothing else is.
    /// parseDouble accepts decimal notation only (no inf, nan, hex) and finite results only;
    /// parseUnsigned accepts decimal digits only (no sign) up to 2^64 - 1.
    double parseDouble(const std::string &what, const std::string &text);
    std::uint64_t parseUnsigned(const std::string &what, const std::string &text);
    bool parseBool(const std::string &what, const std::string &text);
    /// parseUnsigned / parseDouble followed by a check against [lo, hi]; the message of either
    /// failure ends with "accepted range [lo, hi]".
    std::uint64_t parseUnsigned(const std::string &what, const std::string &text, std::uint64_t lo, std::uint64_t hi);
    double parseDouble(const std::string &what, const std::string &text, double lo, double hi);

    /// Shortest text that reads back to exactly v ("0.1", "1e+12").
    std::string formatReal(double v);
    /// OMPL range suggestions: "lo:1:hi" and "lo.:step:hi." (reals always carry a '.', which
    /// is how OMPL's tools tell a real range from an integer one).
    std::string unsignedRange(std::uint64_t lo, std::uint64_t hi);
    std::string realRange(double lo, double hi);
}  // namespace ompl_mcoa::optim
