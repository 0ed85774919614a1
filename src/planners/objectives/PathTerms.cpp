// Path terms and their spec syntax (PathTerms.h).
#include "ompl_mcoa/planners/objectives/PathTerms.h"

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace ompl_mcoa::objectives
{
    namespace
    {
        constexpr double kPi = 3.14159265358979323846;
        constexpr double kMaxLength = 1e7;  // the world files' largest coordinate

        std::string fmt(double v)
        {
            std::ostringstream s;
            s << v;
            return s.str();
        }

        std::vector<std::string> split(const std::string &text, char sep)
        {
            std::vector<std::string> parts;
            std::string cur;
            for (const char c : text)
            {
                if (c == sep)
                {
                    parts.push_back(cur);
                    cur.clear();
                }
                else
                    cur += c;
            }
            parts.push_back(cur);
            return parts;
        }

        struct Range
        {
            double lo, hi;
            bool loOpen, hiOpen;
            std::string text() const
            {
                return std::string(loOpen ? "(" : "[") + fmt(lo) + ", " + fmt(hi) + (hiOpen ? ")" : "]");
            }
            bool holds(double v) const
            {
                return (loOpen ? v > lo : v >= lo) && (hiOpen ? v < hi : v <= hi);
            }
        };

        double number(const std::string &term, const std::string &key, const std::string &text, const Range &r)
        {
            char *end = nullptr;
            const double v = std::strtod(text.c_str(), &end);
            if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v))
                throw std::invalid_argument("path term '" + term + "': " + key + "='" + text +
                                            "' is not a number (accepted: " + r.text() + ")");
            if (!r.holds(v))
                throw std::invalid_argument("path term '" + term + "': " + key + "=" + text + " is outside " +
                                            r.text());
            return v;
        }

        bool flag(const std::string &term, const std::string &key, const std::string &text)
        {
            if (text.empty() || text == "1" || text == "true")
                return true;
            if (text == "0" || text == "false")
                return false;
            throw std::invalid_argument("path term '" + term + "': " + key + "='" + text +
                                        "' is not a switch (accepted: " + key + ", " + key + "=1 or " + key + "=0)");
        }

        TermKind kindOf(const std::string &name)
        {
            for (const TermKind k :
                 {TermKind::Turn, TermKind::Climb, TermKind::Curvature, TermKind::Aol, TermKind::Clearance})
                if (name == termName(k))
                    return k;
            throw std::invalid_argument("unknown path term '" + name +
                                        "' (known: turn, climb, curvature, aol, clearance)");
        }

        /// The keys a kind accepts besides weight, share, hard and tolerance.
        std::string ownKeys(TermKind k)
        {
            switch (k)
            {
                case TermKind::Turn:
                    return "limit, leg, horizontal";
                case TermKind::Climb:
                    return "limit";
                case TermKind::Curvature:
                    return "radius, window, horizontal";
                case TermKind::Aol:
                    return "limit";
                case TermKind::Clearance:
                    return "band";
            }
            return "";
        }

        /// Sets one key of `t`; false when the kind has no such key.
        bool setKey(PathTerm &t, const std::string &name, const std::string &key, const std::string &value)
        {
            const Range weight{0, kMaxTermWeight, false, false}, share{0, kMaxTermShare, true, false};
            const Range length{0, kMaxLength, false, false}, positive{0, kMaxLength, true, false};
            if (key == "weight")
                t.weight = number(name, key, value, weight);
            else if (key == "share")
                t.share = number(name, key, value, share);
            else if (key == "hard")
                t.hard = flag(name, key, value);
            else if (key == "tolerance")
                t.tolerance = number(name, key, value, {0, 0.5, false, false});
            else if (key == "limit" && t.kind == TermKind::Turn)
                t.limit = number(name, key, value, {0, 180, false, true});
            else if (key == "limit" && t.kind == TermKind::Climb)
                t.limit = number(name, key, value, {0, 90, true, true});
            else if (key == "limit" && t.kind == TermKind::Aol)
                t.limit = number(name, key, value, positive);
            else if (key == "leg" && t.kind == TermKind::Turn)
                t.window = number(name, key, value, length);
            else if (key == "radius" && t.kind == TermKind::Curvature)
                t.limit = number(name, key, value, positive);
            else if (key == "window" && t.kind == TermKind::Curvature)
                t.window = number(name, key, value, length);
            else if (key == "band" && t.kind == TermKind::Clearance)
                t.limit = number(name, key, value, positive);
            else if (key == "horizontal" && (t.kind == TermKind::Turn || t.kind == TermKind::Curvature))
                t.horizontal = flag(name, key, value);
            else
                return false;
            return true;
        }

        void checkTerm(const PathTerm &t, const std::string &name)
        {
            const bool calibrated = !std::isnan(t.share);
            if (calibrated && t.weight > 0)
                throw std::invalid_argument("path term '" + name + "': give weight or share, not both");
            if (!calibrated && !(t.weight > 0) && !t.hard)
                throw std::invalid_argument("path term '" + name +
                                            "' is neither soft nor hard: give weight=W (0, 1e+06], share=S (0, 10] "
                                            "or hard");
            const char *required = t.kind == TermKind::Climb     ? "limit" :
                                   t.kind == TermKind::Curvature ? "radius" :
                                   t.kind == TermKind::Clearance ? "band" :
                                                                   nullptr;
            if (required && std::isnan(t.limit))
                throw std::invalid_argument("path term '" + name + "' needs " + required);
            if (t.kind == TermKind::Aol && t.hard && std::isnan(t.limit))
                throw std::invalid_argument("path term 'aol' with hard needs limit (the largest AOL, radians per "
                                            "unit length)");
            if (t.kind == TermKind::Aol && !t.hard && !std::isnan(t.limit))
                throw std::invalid_argument("path term 'aol': limit is the hard limit; add hard (the soft term is "
                                            "the AOL itself)");
        }

        PathTerm parseTerm(const std::string &text)
        {
            const std::vector<std::string> parts = split(text, '/');
            if (parts.front().empty())
                throw std::invalid_argument("path objective '" + text + "': a term has no name");
            PathTerm t;
            const std::string &name = parts.front();
            t.kind = kindOf(name);
            if (t.kind == TermKind::Turn)
                t.limit = 45.0;  // the UAV literature's turning limit
            std::vector<std::string> seen;
            for (std::size_t i = 1; i < parts.size(); ++i)
            {
                const std::string &p = parts[i];
                const auto eq = p.find('=');
                const std::string key = p.substr(0, eq), value = eq == std::string::npos ? "" : p.substr(eq + 1);
                if (key.empty())
                    throw std::invalid_argument("path term '" + name + "': an empty parameter in '" + text + "'");
                for (const auto &s : seen)
                    if (s == key)
                        throw std::invalid_argument("path term '" + name + "': " + key + " is given twice");
                seen.push_back(key);
                const bool isFlag = key == "hard" || key == "horizontal";
                if (!isFlag && value.empty())
                    throw std::invalid_argument("path term '" + name + "': " + key + " has no value");
                if (!setKey(t, name, key, value))
                    throw std::invalid_argument("path term '" + name + "' has no parameter '" + key +
                                                "' (known: weight, share, hard, tolerance, " + ownKeys(t.kind) + ")");
            }
            checkTerm(t, name);
            return t;
        }
    }  // namespace

    const char *termName(TermKind kind)
    {
        switch (kind)
        {
            case TermKind::Turn:
                return "turn";
            case TermKind::Climb:
                return "climb";
            case TermKind::Curvature:
                return "curvature";
            case TermKind::Aol:
                return "aol";
            case TermKind::Clearance:
                return "clearance";
        }
        return "?";
    }

    double PathTerm::limitValue() const
    {
        switch (kind)
        {
            case TermKind::Turn:
            case TermKind::Climb:
                return limit * kPi / 180.0;
            case TermKind::Curvature:
                return 1.0 / limit;
            case TermKind::Aol:
            case TermKind::Clearance:
                return limit;
        }
        return limit;
    }

    double PathTerm::effectiveWindow() const
    {
        if (kind == TermKind::Curvature && !(window > 0))
            return limit / 4.0;
        return window;
    }

    std::string PathTerm::spec() const
    {
        std::string s = termName(kind);
        const char *limitKey = kind == TermKind::Curvature ? "radius" : kind == TermKind::Clearance ? "band" : "limit";
        if (!std::isnan(limit))
            s += std::string("/") + limitKey + "=" + fmt(limit);
        if (kind == TermKind::Turn && window > 0)
            s += "/leg=" + fmt(window);
        if (kind == TermKind::Curvature && window > 0)
            s += "/window=" + fmt(window);
        if (horizontal)
            s += "/horizontal";
        if (weight > 0)
            s += "/weight=" + fmt(weight);
        else if (!std::isnan(share))
            s += "/share=" + fmt(share);
        if (hard)
            s += "/hard";
        if (hard && tolerance != 1e-3)
            s += "/tolerance=" + fmt(tolerance);
        return s;
    }

    std::vector<PathTerm> parsePathTerms(const std::string &text)
    {
        std::vector<PathTerm> terms;
        if (text.empty())
            return terms;
        for (const std::string &part : split(text, '+'))
        {
            if (part.empty())
                throw std::invalid_argument("path objective '" + text +
                                            "': an empty term (two '+' in a row, or '+' "
                                            "at an end)");
            PathTerm t = parseTerm(part);
            for (const auto &other : terms)
                if (other.kind == t.kind)
                    throw std::invalid_argument("path objective '" + text + "': the term " + termName(t.kind) +
                                                " is given twice");
            terms.push_back(t);
        }
        return terms;
    }

    std::string describeTerms(const std::vector<PathTerm> &terms)
    {
        std::string s;
        for (const auto &t : terms)
            s += (s.empty() ? "" : "+") + t.spec();
        return s;
    }
}  // namespace ompl_mcoa::objectives
