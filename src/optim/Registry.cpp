#include "ompl_mcoa/optim/Registry.h"

#include <algorithm>
#include <cctype>
#include <functional>
#include <stdexcept>

// One include per algorithm file; keep the table below in the same order.
#include "ompl_mcoa/optim/algorithms/COA.h"
#include "ompl_mcoa/optim/algorithms/MCOA.h"

namespace ompl_mcoa::optim
{
    namespace
    {
        struct Entry
        {
            const char *name;
            const char *description;
            std::function<AlgorithmPtr()> make;
        };

        template <class A>
        Entry entry(const char *name, const char *description)
        {
            return Entry{name, description, [] { return AlgorithmPtr(new A()); }};
        }

        const std::vector<Entry> &table()
        {
            static const std::vector<Entry> t = {
                entry<MCOA>("MCOA", "Multi-strategy enhanced Crayfish Optimization (Wang et al. 2025)"),
                entry<COA>("COA", "Crayfish Optimization Algorithm (Jia et al. 2023)"),
            };
            return t;
        }

        std::string lower(std::string s)
        {
            std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
            return s;
        }
    }  // namespace

    std::vector<AlgorithmInfo> listAlgorithms()
    {
        std::vector<AlgorithmInfo> out;
        for (const auto &e : table())
            out.push_back({e.name, e.description});
        return out;
    }

    std::string canonicalAlgorithmName(const std::string &name)
    {
        const std::string key = lower(name);
        for (const auto &e : table())
            if (lower(e.name) == key)
                return e.name;
        return "";
    }

    AlgorithmPtr createAlgorithm(const std::string &name)
    {
        const std::string key = lower(name);
        for (const auto &e : table())
            if (lower(e.name) == key)
                return e.make();
        std::string valid;
        for (const auto &e : table())
            valid += (valid.empty() ? "" : ", ") + std::string(e.name);
        throw std::invalid_argument("unknown optimizer '" + name + "'; valid names: " + valid);
    }
}  // namespace ompl_mcoa::optim
