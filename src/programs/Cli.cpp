// Strict conversions of option text (Cli.h): the one place a program turns "--x TEXT" into a
// number, so that every option refuses signs, fractions, NaN and overflow the same way.
#include "ompl_mcoa/programs/Cli.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <vector>

namespace ompl_mcoa::programs
{
    namespace
    {
        std::string fmt(double v)
        {
            char buf[64];
            std::snprintf(buf, sizeof buf, "%.10g", v);
            return buf;
        }

        std::string interval(std::uint64_t lo, std::uint64_t hi)
        {
            return "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
        }
    }  // namespace

    std::uint64_t parseInteger(const std::string &option, const std::string &text, std::uint64_t lo, std::uint64_t hi)
    {
        const std::size_t sign = !text.empty() && text[0] == '-' ? 1 : 0;
        const bool integer = text.size() > sign && std::all_of(text.begin() + static_cast<long>(sign), text.end(),
                                                               [](unsigned char c) { return std::isdigit(c); });
        if (!integer)
            throw BadInput(option + ": '" + text + "' is not an integer in " + interval(lo, hi));
        // A negative integer, or one too large for 64 bits, is simply outside the range.
        errno = 0;
        const unsigned long long v = sign ? 0 : std::strtoull(text.c_str(), nullptr, 10);
        if (sign || errno == ERANGE || v < lo || v > hi)
            throw BadInput(option + ": " + text + " is outside " + interval(lo, hi));
        return v;
    }

    double parseReal(const std::string &option, const std::string &text, double lo, double hi, bool openLow)
    {
        const std::string range = (openLow ? "(" : "[") + fmt(lo) + ", " + fmt(hi) + "]";
        char *end = nullptr;
        errno = 0;
        const double v = text.empty() ? 0.0 : std::strtod(text.c_str(), &end);
        const bool parsed = !text.empty() && end == text.c_str() + text.size() &&
                            !std::isspace(static_cast<unsigned char>(text.front()));
        if (!parsed || std::isnan(v))
            throw BadInput(option + ": '" + text + "' is not a number in " + range);
        if (!std::isfinite(v) || errno == ERANGE || v > hi || v < lo || (openLow && v == lo))
            throw BadInput(option + ": " + text + " is outside " + range);
        return v;
    }

    std::vector<std::string> splitList(const std::string &text, char sep)
    {
        std::vector<std::string> out;
        std::stringstream ss(text);
        for (std::string item; std::getline(ss, item, sep);)
            if (!item.empty())
                out.push_back(item);
        return out;
    }

    std::pair<std::uint64_t, std::uint64_t> parseRunRange(const std::string &text, std::uint64_t runs)
    {
        if (text.empty())
            return {0, runs};
        const auto colon = text.find(':');
        if (colon == std::string::npos)
            throw BadInput("--run-range '" + text + "': expected a:b (runs a..b-1)");
        const auto a = parseInteger("--run-range start", text.substr(0, colon), 0, runs);
        const auto b = parseInteger("--run-range end", text.substr(colon + 1), 0, runs);
        if (a >= b)
            throw BadInput("--run-range '" + text + "': need 0 <= a < b <= --runs (" + std::to_string(runs) + ")");
        return {a, b};
    }

    std::uint64_t parseSeed(const std::string &option, const std::string &text)
    {
        return parseInteger(option, text, kMinSeed, kMaxSeed);
    }

    bool numericRange(const std::string &suggestion, double &lo, double &hi)
    {
        std::vector<std::string> parts;
        std::stringstream ss(suggestion);
        for (std::string p; std::getline(ss, p, ':');)
            parts.push_back(p);
        if (parts.size() != 2 && parts.size() != 3)
            return false;
        char *e1 = nullptr, *e2 = nullptr;
        const double a = std::strtod(parts.front().c_str(), &e1), b = std::strtod(parts.back().c_str(), &e2);
        if (parts.front().empty() || parts.back().empty() || *e1 != '\0' || *e2 != '\0')
            return false;
        lo = a;
        hi = b;
        return true;
    }

    std::string describeRange(const std::string &suggestion)
    {
        double lo = 0, hi = 0;
        if (numericRange(suggestion, lo, hi))
            return "[" + fmt(lo) + ", " + fmt(hi) + "]";
        if (suggestion.empty())
            return "";
        std::string out = "one of ";
        for (char c : suggestion)
            out += c == ',' ? std::string(", ") : std::string(1, c);
        return out;
    }

    void checkPopulationMemory(std::uint64_t population, std::uint64_t dimension)
    {
        const double bytes = static_cast<double>(population) * static_cast<double>(dimension) * 8.0;
        if (bytes <= kMaxPopulationBytes)
            return;
        char buf[256];
        std::snprintf(buf, sizeof buf,
                      "population %llu x %llu dimensions needs %.3g GiB of decision vectors, more than the limit of "
                      "%.3g GiB",
                      static_cast<unsigned long long>(population), static_cast<unsigned long long>(dimension),
                      bytes / (1024.0 * 1024.0 * 1024.0), kMaxPopulationBytes / (1024.0 * 1024.0 * 1024.0));
        throw BadInput(buf);
    }
}  // namespace ompl_mcoa::programs
