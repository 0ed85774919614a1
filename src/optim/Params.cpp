#include "ompl_mcoa/optim/Params.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <system_error>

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

        std::string lower(std::string s)
        {
            std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
            return s;
        }

        /// Quotes a user's text for a message, cut short and with control bytes escaped, so that
        /// a megabyte of garbage or a terminal escape does not end up in the log verbatim.
        std::string quote(const std::string &text)
        {
            constexpr std::size_t kMax = 64;
            std::string q = "'";
            for (std::size_t i = 0; i < text.size() && i < kMax; ++i)
            {
                const unsigned char c = static_cast<unsigned char>(text[i]);
                if (c < 0x20 || c == 0x7f)
                {
                    static const char *hex = "0123456789abcdef";
                    q += "\\x";
                    q += hex[c >> 4];
                    q += hex[c & 15];
                }
                else
                    q += static_cast<char>(c);
            }
            if (text.size() > kMax)
                q += "...";
            return q + "'";
        }

        std::string unsignedInterval(std::uint64_t lo, std::uint64_t hi)
        {
            return "accepted range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
        }
        std::string realInterval(double lo, double hi)
        {
            return "accepted range [" + formatReal(lo) + ", " + formatReal(hi) + "]";
        }
        std::string paramWhat(const std::string &name)
        {
            return "parameter '" + name + "'";
        }
    }  // namespace

    std::string formatReal(double v)
    {
        char buf[64];
        const auto r = std::to_chars(buf, buf + sizeof buf, v);
        return std::string(buf, r.ptr);
    }

    std::string unsignedRange(std::uint64_t lo, std::uint64_t hi)
    {
        return std::to_string(lo) + ":1:" + std::to_string(hi);
    }

    std::string realRange(double lo, double hi)
    {
        const auto real = [](double v)
        {
            std::string s = formatReal(v);
            if (s.find('.') == std::string::npos)
            {
                const auto e = s.find('e');
                s.insert(e == std::string::npos ? s.size() : e, ".");
            }
            return s;
        };
        return real(lo) + ":" + real((hi - lo) / 100.0) + ":" + real(hi);
    }

    double parseDouble(const std::string &what, const std::string &text)
    {
        const std::string t = trim(text);
        const bool decimal = !t.empty() && std::all_of(t.begin(), t.end(),
                                                       [](unsigned char c) {
                                                           return std::isdigit(c) || c == '.' || c == '-' || c == '+' ||
                                                                  c == 'e' || c == 'E';
                                                       });
        const char *first = t.c_str();
        const char *last = first + t.size();
        if (decimal && *first == '+')
            ++first;
        double v = 0.0;
        const auto r =
            decimal ? std::from_chars(first, last, v) : std::from_chars_result{first, std::errc::invalid_argument};
        if (r.ec == std::errc::result_out_of_range)
            throw std::invalid_argument(what + ": " + quote(text) + " is out of the range of a double");
        if (r.ec != std::errc() || r.ptr != last || !std::isfinite(v))
            throw std::invalid_argument(what + ": " + quote(text) + " is not a finite decimal number");
        return v;
    }

    std::uint64_t parseUnsigned(const std::string &what, const std::string &text)
    {
        const std::string t = trim(text);
        if (t.empty() || !std::all_of(t.begin(), t.end(), [](unsigned char c) { return std::isdigit(c); }))
            throw std::invalid_argument(what + ": " + quote(text) + " is not a non-negative integer");
        std::uint64_t v = 0;
        const auto r = std::from_chars(t.c_str(), t.c_str() + t.size(), v);
        if (r.ec == std::errc::result_out_of_range)
            throw std::invalid_argument(what + ": " + quote(text) + " is too large (more than 2^64 - 1)");
        return v;
    }

    std::uint64_t parseUnsigned(const std::string &what, const std::string &text, std::uint64_t lo, std::uint64_t hi)
    {
        std::uint64_t v = 0;
        try
        {
            v = parseUnsigned(what, text);
        }
        catch (const std::invalid_argument &e)
        {
            throw std::invalid_argument(std::string(e.what()) + "; " + unsignedInterval(lo, hi));
        }
        if (v < lo || v > hi)
            throw std::invalid_argument(what + ": " + quote(trim(text)) + " is outside the " +
                                        unsignedInterval(lo, hi));
        return v;
    }

    double parseDouble(const std::string &what, const std::string &text, double lo, double hi)
    {
        double v = 0.0;
        try
        {
            v = parseDouble(what, text);
        }
        catch (const std::invalid_argument &e)
        {
            throw std::invalid_argument(std::string(e.what()) + "; " + realInterval(lo, hi));
        }
        if (v < lo || v > hi)
            throw std::invalid_argument(what + ": " + quote(trim(text)) + " is outside the " + realInterval(lo, hi));
        return v;
    }

    bool parseBool(const std::string &what, const std::string &text)
    {
        const std::string t = lower(trim(text));
        if (t == "1" || t == "true" || t == "on" || t == "yes")
            return true;
        if (t == "0" || t == "false" || t == "off" || t == "no")
            return false;
        throw std::invalid_argument(what + ": " + quote(text) +
                                    " is not a boolean; accepted: true/false, on/off, yes/no, 1/0");
    }

    Param unsignedParam(const std::string &name, const std::string &description, std::uint64_t lo, std::uint64_t hi,
                        std::function<void(std::uint64_t)> set, std::function<std::uint64_t()> get)
    {
        if (lo > hi)
            throw std::logic_error("parameter '" + name + "': empty range");
        return Param{name, description, unsignedRange(lo, hi),
                     [name, lo, hi, set](const std::string &v) { set(parseUnsigned(paramWhat(name), v, lo, hi)); },
                     [get] { return std::to_string(get()); }};
    }

    Param realParam(const std::string &name, const std::string &description, double lo, double hi,
                    std::function<void(double)> set, std::function<double()> get)
    {
        if (!(lo <= hi) || !std::isfinite(lo) || !std::isfinite(hi))
            throw std::logic_error("parameter '" + name + "': the range must be finite and not empty");
        return Param{name, description, realRange(lo, hi),
                     [name, lo, hi, set](const std::string &v) { set(parseDouble(paramWhat(name), v, lo, hi)); },
                     [get] { return formatReal(get()); }};
    }

    Param boolParam(const std::string &name, const std::string &description, std::function<void(bool)> set,
                    std::function<bool()> get)
    {
        return Param{name, description, "0,1",
                     [name, set](const std::string &v) { set(parseBool(paramWhat(name), v)); },
                     [get] { return std::string(get() ? "1" : "0"); }};
    }

    Param choiceParam(const std::string &name, const std::string &description, std::vector<std::string> choices,
                      std::function<void(std::size_t)> set, std::function<std::size_t()> get)
    {
        std::string range;
        for (const auto &c : choices)
            range += (range.empty() ? "" : ",") + c;
        return Param{name, description + " (" + range + ")", range,
                     [choices, set, name, range](const std::string &v)
                     {
                         const std::string t = lower(trim(v));
                         for (std::size_t i = 0; i < choices.size(); ++i)
                             if (t == choices[i])
                                 return set(i);
                         throw std::invalid_argument(paramWhat(name) + ": " + quote(v) + " is not one of " + range);
                     },
                     [choices, get] { return choices.at(get()); }};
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
        add(realParam(
            name, description, lo, hi, [r](double x) { *r = x; }, [r] { return *r; }));
    }

    void ParamSet::add(const std::string &name, const std::string &description, std::size_t &ref, std::size_t lo,
                       std::size_t hi)
    {
        std::size_t *r = &ref;
        add(unsignedParam(
            name, description, lo, hi, [r](std::uint64_t x) { *r = static_cast<std::size_t>(x); },
            [r] { return static_cast<std::uint64_t>(*r); }));
    }

    void ParamSet::add(const std::string &name, const std::string &description, std::uint64_t &ref)
    {
        std::uint64_t *r = &ref;
        add(unsignedParam(
            name, description, 0, std::numeric_limits<std::uint64_t>::max(), [r](std::uint64_t x) { *r = x; },
            [r] { return *r; }));
    }

    void ParamSet::add(const std::string &name, const std::string &description, bool &ref)
    {
        bool *r = &ref;
        add(boolParam(
            name, description, [r](bool x) { *r = x; }, [r] { return *r; }));
    }

    void ParamSet::addChoice(const std::string &name, const std::string &description, std::vector<std::string> choices,
                             std::function<void(std::size_t)> set, std::function<std::size_t()> get)
    {
        add(choiceParam(name, description, std::move(choices), std::move(set), std::move(get)));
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
        throw std::invalid_argument("unknown parameter " + quote(name) + " (known: " + known + ")");
    }

    void ParamSet::set(const std::string &name, const std::string &value)
    {
        find(name).set(value);
    }
    std::string ParamSet::get(const std::string &name) const
    {
        return find(name).get();
    }
}  // namespace ompl_mcoa::optim
