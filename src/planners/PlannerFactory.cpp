#include "ompl_mcoa/planners/PlannerFactory.h"

#include <algorithm>
#include <cctype>
#include <functional>
#include <stdexcept>

#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/LBTRRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

#include "ompl_mcoa/optim/Registry.h"
#include "ompl_mcoa/planners/MCOA.h"
#include "ompl_mcoa/planners/MetaheuristicPlanner.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ompl_mcoa
{
    namespace
    {
        void dropUnsafeProgressProperties(std::map<std::string, ob::Planner::PlannerProgressProperty> &props)
        {
            props.erase("current free states INTEGER");
            props.erase("current graph vertices INTEGER");
        }

        struct OmplEntry
        {
            const char *name;
            const char *description;
            std::function<ob::PlannerPtr(const ob::SpaceInformationPtr &)> make;
        };

        template <class P>
        OmplEntry entry(const char *name, const char *description)
        {
            return OmplEntry{name, description, [](const ob::SpaceInformationPtr &si) { return std::make_shared<P>(si); }};
        }

        const std::vector<OmplEntry> &omplTable()
        {
            static const std::vector<OmplEntry> t = {
                entry<og::RRTstar>("RRTstar", "OMPL RRT*: asymptotically optimal rapidly-exploring random tree"),
                entry<og::PRMstar>("PRMstar", "OMPL PRM*: asymptotically optimal probabilistic roadmap"),
                entry<og::InformedRRTstar>("InformedRRTstar", "OMPL Informed RRT*: RRT* sampling the informed set"),
                entry<BenchmarkSafeBITstar>("BITstar", "OMPL BIT*: batch informed trees (Benchmark-safe properties)"),
                entry<BenchmarkSafeABITstar>("ABITstar", "OMPL ABIT*: advanced BIT* (Benchmark-safe properties)"),
                entry<og::AITstar>("AITstar", "OMPL AIT*: adaptively informed trees"),
                entry<og::LBTRRT>("LBTRRT", "OMPL LBT-RRT: lower-bound tree RRT, near-optimal"),
                entry<og::RRTConnect>("RRTConnect", "OMPL RRT-Connect: bidirectional RRT, fast first solution"),
            };
            return t;
        }

        std::string lower(std::string s)
        {
            std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
            return s;
        }
    }  // namespace

    BenchmarkSafeBITstar::BenchmarkSafeBITstar(const ob::SpaceInformationPtr &si) : og::BITstar(si, "BITstar")
    {
        dropUnsafeProgressProperties(plannerProgressProperties_);
    }

    BenchmarkSafeABITstar::BenchmarkSafeABITstar(const ob::SpaceInformationPtr &si) : og::ABITstar(si, "ABITstar")
    {
        dropUnsafeProgressProperties(plannerProgressProperties_);
    }

    std::vector<PlannerInfo> listPlanners()
    {
        std::vector<PlannerInfo> out;
        for (const auto &a : optim::listAlgorithms())
            out.push_back({a.name, "waypoint optimisation with " + a.description, true});
        for (const auto &e : omplTable())
            out.push_back({e.name, e.description, false});
        return out;
    }

    std::string canonicalPlannerName(const std::string &name)
    {
        const std::string c = optim::canonicalAlgorithmName(name);
        if (!c.empty())
            return c;
        const std::string key = lower(name);
        for (const auto &e : omplTable())
            if (lower(e.name) == key)
                return e.name;
        return "";
    }

    ob::PlannerPtr makeOmplPlanner(const std::string &name, const ob::SpaceInformationPtr &si)
    {
        const std::string key = lower(name);
        for (const auto &e : omplTable())
            if (lower(e.name) == key)
                return e.make(si);
        return nullptr;
    }

    ob::PlannerPtr makePlanner(const std::string &name, const ob::SpaceInformationPtr &si)
    {
        const std::string c = optim::canonicalAlgorithmName(name);
        if (c == "MCOA")
            return std::make_shared<MCOA>(si);
        if (!c.empty())
            return std::make_shared<MetaheuristicPlanner>(si, c);
        if (auto p = makeOmplPlanner(name, si))
            return p;
        std::string valid;
        for (const auto &p : listPlanners())
            valid += (valid.empty() ? "" : ", ") + p.name;
        throw std::invalid_argument("unknown planner '" + name + "'; valid names: " + valid);
    }
}  // namespace ompl_mcoa
