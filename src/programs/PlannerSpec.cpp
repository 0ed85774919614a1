// Planner specs NAME[/param=value...] and checked parameter setting (PlannerSpec.h).
#include "ompl_mcoa/programs/PlannerSpec.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <map>
#include <mutex>
#include <sstream>

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "ompl_mcoa/optim/Registry.h"
#include "ompl_mcoa/optim/Strings.h"
#include "ompl_mcoa/planners/MetaheuristicPlanner.h"
#include "ompl_mcoa/planners/PlannerFactory.h"

namespace ob = ompl::base;

namespace ompl_mcoa::programs
{
    namespace
    {
        using optim::toLower;

        /// The '/'-separated parts of \p text, empty ones kept (splitList drops them).
        std::vector<std::string> specParts(const std::string &text)
        {
            std::vector<std::string> parts(1);
            for (const char c : text)
                if (c == '/')
                    parts.emplace_back();
                else
                    parts.back() += c;
            return parts;
        }

        /// Splits "NAME/p=v/..." into a spec whose name is still as written. Every part counts:
        /// an empty part, name or value, or a parameter given twice is refused, not skipped.
        PlannerSpec splitSpec(const std::string &text, const std::string &what)
        {
            const auto parts = specParts(text);
            if (std::all_of(parts.begin(), parts.end(), [](const std::string &p) { return p.empty(); }))
                throw BadInput("empty " + what + " spec");
            const std::string where = what + " spec '" + text + "': ";
            if (parts[0].empty())
                throw BadInput(where + "the " + what + " name before the first '/' is empty");
            PlannerSpec s;
            s.text = text;
            s.name = parts[0];
            for (std::size_t i = 1; i < parts.size(); ++i)
            {
                const std::string &part = parts[i];
                if (part.empty())
                    throw BadInput(where + "parameter " + std::to_string(i) +
                                   " is empty (a '/' at the end or two in a row); write NAME/param=value/...");
                const auto eq = part.find('=');
                if (eq == std::string::npos)
                    throw BadInput(where + "'" + part + "' is not param=value");
                if (eq == 0)
                    throw BadInput(where + "'" + part + "' has an empty parameter name (expected param=value)");
                const std::string name = part.substr(0, eq), value = part.substr(eq + 1);
                if (value.empty())
                    throw BadInput(where + "parameter '" + name + "' has an empty value (expected " + name + "=value)");
                if (s.find(name))
                    throw BadInput(where + "parameter '" + name + "' is given twice");
                s.params.emplace_back(name, value);
            }
            return s;
        }

        bool isInteger(const std::string &t)
        {
            const std::size_t start = !t.empty() && t[0] == '-' ? 1 : 0;
            return t.size() > start && std::all_of(t.begin() + static_cast<long>(start), t.end(),
                                                   [](unsigned char c) { return std::isdigit(c); });
        }

        bool integral(double v)
        {
            return std::floor(v) == v;
        }

        /// Checks \p value against a range suggestion; returns "" when it fits, else the reason.
        std::string outsideRange(const std::string &value, const std::string &range)
        {
            double lo = 0, hi = 0;
            if (numericRange(range, lo, hi))
            {
                const auto parts = splitList(range, ':');
                // OMPL's convention: a real parameter's range is written with a '.' ("0.:0.05:10.").
                const bool wholeSteps = range.find_first_of(".eE") == std::string::npos && integral(lo) &&
                                        integral(hi) &&
                                        (parts.size() < 3 || integral(std::strtod(parts[1].c_str(), nullptr)));
                char *end = nullptr;
                errno = 0;
                const double v = value.empty() ? 0.0 : std::strtod(value.c_str(), &end);
                const bool parsed = !value.empty() && end == value.c_str() + value.size() &&
                                    !std::isspace(static_cast<unsigned char>(value.front()));
                if (!parsed || std::isnan(v) || (wholeSteps && !isInteger(value)))
                    return "'" + value + "' is not " + (wholeSteps ? "an integer" : "a number") + " in " +
                           describeRange(range);
                if (!std::isfinite(v) || errno == ERANGE || v < lo || v > hi)
                    return value + " is outside " + describeRange(range);
                return "";
            }
            if (range.find(',') == std::string::npos)
                return "";  // no suggestion, or a single value: the setter decides
            const std::string v = toLower(value);
            if (range == "0,1")
            {
                for (const char *b : {"0", "1", "true", "false", "on", "off", "yes", "no"})
                    if (v == b)
                        return "";
                return "'" + value + "' is not a boolean (true/false, on/off, yes/no or 1/0)";
            }
            for (const auto &choice : splitList(range, ','))
                if (toLower(choice) == v)
                    return "";
            return "'" + value + "' is not " + describeRange(range);
        }
    }  // namespace

    std::string PlannerSpec::label() const
    {
        std::string l = name;
        for (std::size_t i = 0; i < params.size(); ++i)
            l += (i == 0 ? "(" : ",") + params[i].first + "=" + params[i].second;
        return params.empty() ? l : l + ")";
    }

    const std::string *PlannerSpec::find(const std::string &param) const
    {
        for (const auto &kv : params)
            if (kv.first == param)
                return &kv.second;
        return nullptr;
    }

    PlannerSpec splitPlannerSpec(const std::string &text)
    {
        return splitSpec(text, "planner");
    }

    PlannerSpec parsePlannerSpec(const std::string &text)
    {
        PlannerSpec s = splitSpec(text, "planner");
        const std::string written = s.name;
        s.name = canonicalPlannerName(written);
        if (s.name.empty())
        {
            std::string valid;
            for (const auto &p : listPlanners())
                valid += (valid.empty() ? "" : ", ") + p.name;
            throw BadInput("unknown planner '" + written + "'; valid planners: " + valid);
        }
        for (const auto &p : listPlanners())
            if (p.name == s.name)
                s.metaheuristic = p.metaheuristic;
        return s;
    }

    PlannerSpec parseOptimizerSpec(const std::string &text)
    {
        PlannerSpec s = splitSpec(text, "optimizer");
        const std::string written = s.name;
        s.name = optim::canonicalAlgorithmName(written);
        if (s.name.empty())
        {
            std::string valid;
            for (const auto &a : optim::listAlgorithms())
                valid += (valid.empty() ? "" : ", ") + a.name;
            throw BadInput("unknown optimizer '" + written + "'; valid optimizers: " + valid);
        }
        s.metaheuristic = true;
        return s;
    }

    std::vector<PlannerSpec> parsePlannerSpecs(const std::string &list, const std::string &what)
    {
        std::vector<PlannerSpec> out;
        for (const auto &item : splitList(list, ','))
            out.push_back(parsePlannerSpec(item));
        if (out.empty())
            throw BadInput(what + " names no planner");
        return out;
    }

    std::vector<PlannerSpec> parseOptimizerSpecs(const std::string &list, const std::string &what)
    {
        std::vector<PlannerSpec> out;
        for (const auto &item : splitList(list, ','))
            out.push_back(parseOptimizerSpec(item));
        if (out.empty())
            throw BadInput(what + " names no optimizer");
        return out;
    }

    void applyParam(ob::Planner &planner, const std::string &name, const std::string &value, const std::string &context)
    {
        const std::string where = context.empty() ? planner.getName() + ": parameter '" + name + "'" : context;
        auto &ps = planner.params();
        if (!ps.hasParam(name))
        {
            std::string known;
            for (const auto &p : ps.getParams())
                known += (known.empty() ? "" : ", ") + p.first;
            throw BadInput(planner.getName() + " has no parameter '" + name + "' (it has: " + known + ")");
        }
        const std::string range = ps[name].getRangeSuggestion();
        const std::string why = outsideRange(value, range);
        if (!why.empty())
            throw BadInput(where + ": " + why);
        bool ok = false;
        std::string reason;
        try
        {
            ok = ps.setParam(name, value);
        }
        catch (const std::exception &e)
        {
            reason = e.what();
        }
        if (!ok)
            throw BadInput(where + ": '" + value + "' refused" + (reason.empty() ? "" : " (" + reason + ")") +
                           (range.empty() ? "" : "; accepted: " + describeRange(range)));
    }

    void applyParams(ob::Planner &planner, const PlannerSpec &spec)
    {
        for (const auto &[k, v] : spec.params)
            applyParam(planner, k, v);
    }

    void applyParam(optim::Algorithm &algorithm, const std::string &name, const std::string &value,
                    const std::string &context)
    {
        if (!algorithm.params().has(name))
        {
            std::string known;
            for (const auto &p : algorithm.params().all())
                known += (known.empty() ? "" : ", ") + p.name;
            throw BadInput(algorithm.name() + " has no parameter '" + name + "' (it has: " + known + ")");
        }
        std::string range;
        for (const auto &p : algorithm.params().all())
            if (p.name == name)
                range = p.range;
        const std::string where = context.empty() ? algorithm.name() + ": parameter '" + name + "'" : context;
        const std::string why = outsideRange(value, range);
        if (!why.empty())
            throw BadInput(where + ": " + why);
        try
        {
            algorithm.params().set(name, value);
        }
        catch (const std::exception &e)
        {
            throw BadInput(context.empty() ? algorithm.name() + ": " + e.what() : context + ": " + e.what());
        }
    }

    void applyParams(optim::Algorithm &algorithm, const PlannerSpec &spec)
    {
        for (const auto &[k, v] : spec.params)
            applyParam(algorithm, k, v);
    }

    void checkMinimumPopulation(const optim::Algorithm &algorithm, const PlannerSpec &spec, std::uint64_t population)
    {
        if (population < algorithm.minPopulationSize())
            throw BadInput(spec.text + ": population size " + std::to_string(population) + " is below its minimum " +
                           std::to_string(algorithm.minPopulationSize()));
    }

    std::string metaheuristicParamRange(const std::string &param)
    {
        static std::mutex m;
        static std::map<std::string, std::string> ranges;
        std::lock_guard<std::mutex> lock(m);
        if (ranges.empty())
        {
            // A planner on a throw-away space, only to read what it declares.
            auto space = std::make_shared<ob::RealVectorStateSpace>(1);
            space->setBounds(0.0, 1.0);
            auto si = std::make_shared<ob::SpaceInformation>(space);
            MetaheuristicPlanner planner(si, "MCOA");
            for (const auto &[k, p] : planner.params().getParams())
                ranges[k] = p->getRangeSuggestion();
        }
        const auto it = ranges.find(param);
        return it == ranges.end() ? std::string() : it->second;
    }

    namespace
    {
        /// An integer option checked against a parameter's declared range; \p whose names the
        /// parameter in the message.
        std::uint64_t parseCountIn(const std::string &option, const std::string &text, const std::string &whose,
                                   const std::string &range)
        {
            double lo = 0, hi = 0;
            if (!numericRange(range, lo, hi))
                return parseInteger(option, text, 0, std::numeric_limits<std::uint64_t>::max());
            try
            {
                // 2^64 and more (a range up to UINT64_MAX, read as a double) cannot be converted.
                const auto top = hi >= 18446744073709551615.0 ? std::numeric_limits<std::uint64_t>::max() :
                                                                static_cast<std::uint64_t>(hi);
                return parseInteger(option, text, static_cast<std::uint64_t>(std::max(lo, 0.0)), top);
            }
            catch (const BadInput &e)
            {
                throw BadInput(std::string(e.what()) + " (" + whose + ")");
            }
        }
    }  // namespace

    std::uint64_t parsePlannerCount(const std::string &option, const std::string &text, const std::string &param)
    {
        return parseCountIn(option, text, "the planner parameter '" + param + "'", metaheuristicParamRange(param));
    }

    std::uint64_t parseOptimizerCount(const std::string &option, const std::string &text, const std::string &param)
    {
        const auto a = optim::createAlgorithm("MCOA");
        std::string range;
        for (const auto &p : a->params().all())
            if (p.name == param)
                range = p.range;
        return parseCountIn(option, text, "the optimizer parameter '" + param + "'", range);
    }
}  // namespace ompl_mcoa::programs
