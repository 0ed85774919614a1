#include "ompl_mcoa/optim/Registry.h"

#include <algorithm>
#include <cctype>
#include <functional>
#include <stdexcept>

// One include per algorithm file; keep the table below in the same order.
#include "ompl_mcoa/optim/algorithms/COA.h"
#include "ompl_mcoa/optim/algorithms/MCOA.h"
#include "ompl_mcoa/optim/algorithms/DBO.h"
#include "ompl_mcoa/optim/algorithms/WOA.h"
#include "ompl_mcoa/optim/algorithms/NRBO.h"
#include "ompl_mcoa/optim/algorithms/LEA.h"
#include "ompl_mcoa/optim/algorithms/HLOA.h"
#include "ompl_mcoa/optim/algorithms/HEOA.h"
#include "ompl_mcoa/optim/algorithms/GOOSE.h"
#include "ompl_mcoa/optim/algorithms/CPO.h"
#include "ompl_mcoa/optim/algorithms/GWO.h"
#include "ompl_mcoa/optim/algorithms/BKA.h"
#include "ompl_mcoa/optim/algorithms/PSO.h"
#include "ompl_mcoa/optim/algorithms/DE.h"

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
                entry<DBO>("DBO", "Dung Beetle Optimizer (Xue & Shen 2023)"),
                entry<WOA>("WOA", "Whale Optimization Algorithm (Mirjalili & Lewis 2016)"),
                entry<NRBO>("NRBO", "Newton-Raphson-Based Optimizer (Sowmya et al. 2024)"),
                entry<LEA>("LEA", "Love Evolution Algorithm (Gao et al. 2024); T = evaluation budget by default"),
                entry<HLOA>("HLOA", "Horned Lizard Optimization Algorithm (Peraza-Vazquez et al. 2024)"),
                entry<HEOA>("HEOA", "Human Evolutionary Optimization Algorithm (Lian & Hui 2024); N^2 evaluations per iteration by default"),
                entry<GOOSE>("GOOSE", "GOOSE algorithm (Hamad & Rashid 2024)"),
                entry<CPO>("CPO", "Crested Porcupine Optimizer (Abdel-Basset et al. 2024)"),
                entry<GWO>("GWO", "Grey Wolf Optimizer, standard (Mirjalili et al. 2014)"),
                entry<BKA>("BKA", "Black-winged Kite Algorithm (Wang et al. 2024)"),
                entry<PSO>("PSO", "Particle Swarm Optimization, inertia weight 0.9 -> 0.4 (Shi & Eberhart 1998)"),
                entry<DE>("DE", "Differential Evolution DE/rand/1/bin (Storn & Price 1997)"),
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
