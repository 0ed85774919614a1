#pragma once
/// \file Params.h
/// \brief Parameters settable by name, so that the OMPL planner can forward them with
/// declareParam and the command line can set them as strings.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace ompl_mcoa::optim
{
    /// One named parameter: a description, a range hint (OMPL's "lo:step:hi" style, may be
    /// empty), and string accessors bound to the owning object.
    struct Param
    {
        std::string name;
        std::string description;
        std::string range;
        std::function<void(const std::string &)> set;  ///< throws std::invalid_argument on a bad value
        std::function<std::string()> get;
    };

    /// An ordered set of parameters.
    class ParamSet
    {
    public:
        /// Declares a parameter bound to a variable of type double, bool, int, std::size_t,
        /// std::uint64_t or std::string. A numeric value outside [lo, hi] is refused.
        void add(const std::string &name, const std::string &description, double &ref, double lo, double hi);
        void add(const std::string &name, const std::string &description, std::size_t &ref, std::size_t lo,
                 std::size_t hi);
        void add(const std::string &name, const std::string &description, std::uint64_t &ref);
        void add(const std::string &name, const std::string &description, bool &ref);
        /// A choice among fixed strings (an enum in disguise): the setter maps the string.
        void addChoice(const std::string &name, const std::string &description, std::vector<std::string> choices,
                       std::function<void(std::size_t)> set, std::function<std::size_t()> get);
        /// A fully custom parameter.
        void add(Param p);

        bool has(const std::string &name) const;
        /// Throws std::invalid_argument naming the parameter (unknown name, or a bad value and why).
        void set(const std::string &name, const std::string &value);
        std::string get(const std::string &name) const;
        const std::vector<Param> &all() const { return params_; }

    private:
        const Param &find(const std::string &name) const;
        std::vector<Param> params_;
    };

    /// Parses a double / unsigned / bool from a string, throwing std::invalid_argument that names
    /// `what` and the offending text.
    double parseDouble(const std::string &what, const std::string &text);
    std::uint64_t parseUnsigned(const std::string &what, const std::string &text);
    bool parseBool(const std::string &what, const std::string &text);
}  // namespace ompl_mcoa::optim
