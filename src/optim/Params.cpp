#include "ompl_mcoa/optim/Params.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace ompl_mcoa::optim
{
    namespace
    {
        std::string trim(const std::string &s)
        {
            const auto b = s.find_first_not_of(" \t\r\n");
            if (b == std::string::npos)
                return "";
            return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
        }
        std::string fmt(double v)
        {
            std::ostringstream s;
            s.precision(17);
            s << v;
            return s.str();
        }
    }  // namespace

    double parseDouble(const std::string &what, const std::string &text)
    {
        const std::string t = trim(text);
        char *end = nullptr;
        errno = 0;
        const double v = std::strtod(t.c_str(), &end);
        if (t.empty() || end != t.c_str() + t.size() || errno == ERANGE || std::isnan(v))
            throw std::invalid_argument(what + ": '" + text + "' is not a number");
        return v;
    }

    std::uint64_t parseUnsigned(const std::string &what, const std::string &text)
    {
        const std::string t = trim(text);
        if (t.empty() || !std::all_of(t.begin(), t.end(), [](unsigned char c) { return std::isdigit(c); }))
            throw std::invalid_argument(what + ": '" + text + "' is not a non-negative integer");
        errno = 0;
        char *end = nullptr;
        const unsigned long long v = std::strtoull(t.c_str(), &end, 10);
        if (errno == ERANGE)
            throw std::invalid_argument(what + ": '" + text + "' is too large");
        return static_cast<std::uint64_t>(v);
    }

    bool parseBool(const std::string &what, const std::string &text)
    {
        std::string t = trim(text);
        std::transform(t.begin(), t.end(), t.begin(), [](unsigned char c) { return std::tolower(c); });
        if (t == "1" || t == "true" || t == "on" || t == "yes")
            return true;
        if (t == "0" || t == "false" || t == "off" || t == "no")
            return false;
        throw std::invalid_argument(what + ": '" + text + "' is not a boolean (use true/false, on/off or 1/0)");
    }

    void ParamSet::add(Param p)
    {
        if (has(p.name))
            throw std::logic_error("parameter '" + p.name + "' declared twice");
        params_.push_back(std::move(p));
    }

    void ParamSet::add(const std::string &name, const std::string &description, double &ref, double lo, double hi)
    {
        double *r = &ref;
        add(Param{name, description, fmt(lo) + ":" + fmt((hi - lo) / 100.0) + ":" + fmt(hi),
                  [r, name, lo, hi](const std::string &v) {
                      const double x = parseDouble("parameter '" + name + "'", v);
                      if (x < lo || x > hi)
                          throw std::invalid_argument("parameter '" + name + "': " + v + " is outside [" + fmt(lo) +
                                                      ", " + fmt(hi) + "]");
                      *r = x;
                  },
                  [r] { return fmt(*r); }});
    }

    void ParamSet::add(const std::string &name, const std::string &description, std::size_t &ref, std::size_t lo,
                       std::size_t hi)
    {
        std::size_t *r = &ref;
        add(Param{name, description, std::to_string(lo) + ":1:" + std::to_string(hi),
                  [r, name, lo, hi](const std::string &v) {
                      const std::uint64_t x = parseUnsigned("parameter '" + name + "'", v);
                      if (x < lo || x > hi)
                          throw std::invalid_argument("parameter '" + name + "': " + v + " is outside [" +
                                                      std::to_string(lo) + ", " + std::to_string(hi) + "]");
                      *r = static_cast<std::size_t>(x);
                  },
                  [r] { return std::to_string(*r); }});
    }

    void ParamSet::add(const std::string &name, const std::string &description, std::uint64_t &ref)
    {
        std::uint64_t *r = &ref;
        add(Param{name, description, "",
                  [r, name](const std::string &v) { *r = parseUnsigned("parameter '" + name + "'", v); },
                  [r] { return std::to_string(*r); }});
    }

    void ParamSet::add(const std::string &name, const std::string &description, bool &ref)
    {
        bool *r = &ref;
        add(Param{name, description, "0,1",
                  [r, name](const std::string &v) { *r = parseBool("parameter '" + name + "'", v); },
                  [r] { return std::string(*r ? "1" : "0"); }});
    }

    void ParamSet::addChoice(const std::string &name, const std::string &description,
                             std::vector<std::string> choices, std::function<void(std::size_t)> set,
                             std::function<std::size_t()> get)
    {
        std::string range;
        for (const auto &c : choices)
            range += (range.empty() ? "" : ",") + c;
        add(Param{name, description + " (" + range + ")", range,
                  [choices, set, name, range](const std::string &v) {
                      std::string t = trim(v);
                      std::transform(t.begin(), t.end(), t.begin(), [](unsigned char c) { return std::tolower(c); });
                      for (std::size_t i = 0; i < choices.size(); ++i)
                          if (t == choices[i])
                              return set(i);
                      throw std::invalid_argument("parameter '" + name + "': '" + v + "' is not one of " + range);
                  },
                  [choices, get] { return choices.at(get()); }});
    }

    bool ParamSet::has(const std::string &name) const
    {
        return std::any_of(params_.begin(), params_.end(), [&](const Param &p) { return p.name == name; });
    }

    const Param &ParamSet::find(const std::string &name) const
    {
        for (const auto &p : params_)
            if (p.name == name)
                return p;
        std::string known;
        for (const auto &p : params_)
            known += (known.empty() ? "" : ", ") + p.name;
        throw std::invalid_argument("unknown parameter '" + name + "' (known: " + known + ")");
    }

    void ParamSet::set(const std::string &name, const std::string &value) { find(name).set(value); }
    std::string ParamSet::get(const std::string &name) const { return find(name).get(); }
}  // namespace ompl_mcoa::optim
