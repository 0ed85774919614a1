#include "ompl_mcoa/optim/Registry.h"
#include "ompl_mcoa/optim/Strings.h"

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
#include "ompl_mcoa/optim/algorithms/Pagmo.h"
#include "ompl_mcoa/optim/algorithms/STOMP.h"
#include "ompl_mcoa/optim/algorithms/RandomSearch.h"

namespace ompl_mcoa::optim
{
    namespace
    {
        /// Name and description are read from one instance, so that each algorithm's constructor
        /// is the one source of both (the table only lists which algorithms exist).
        struct Entry
        {
            std::string name;
            std::string description;
            std::function<AlgorithmPtr()> make;
        };

        template <class A>
        Entry entry()
        {
            const A instance;
            return Entry{instance.name(), instance.description(), [] { return AlgorithmPtr(new A()); }};
        }

        const std::vector<Entry> &table()
        {
            static const std::vector<Entry> t = {
                entry<MCOA>(), entry<COA>(),  entry<DBO>(),   entry<WOA>(),          entry<NRBO>(),
                entry<LEA>(),  entry<HLOA>(), entry<HEOA>(),  entry<GOOSE>(),        entry<CPO>(),
                entry<GWO>(),  entry<BKA>(),  entry<PSO>(),   entry<DE>(),           entry<CMAES>(),
                entry<XNES>(), entry<SADE>(), entry<STOMP>(), entry<RandomSearch>(),
            };
            return t;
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
        const std::string key = toLower(name);
        for (const auto &e : table())
            if (toLower(e.name) == key)
                return e.name;
        return "";
    }

    AlgorithmPtr createAlgorithm(const std::string &name)
    {
        const std::string key = toLower(name);
        for (const auto &e : table())
            if (toLower(e.name) == key)
                return e.make();
        std::string valid;
        for (const auto &e : table())
            valid += (valid.empty() ? "" : ", ") + e.name;
        throw std::invalid_argument("unknown optimizer '" + name + "'; valid names: " + valid);
    }
}  // namespace ompl_mcoa::optim
