#include "ompl_mcoa/planners/OmplPlanners.h"

#include <algorithm>
#include <cctype>
#include <functional>

#include <numeric>
#include <stdexcept>

#include <ompl/base/spaces/RealVectorStateProjections.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/LBTRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

#include "ompl_mcoa/optim/Strings.h"
#include "ompl_mcoa/planners/SerialPRMstar.h"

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

        struct Entry
        {
            OmplPlannerInfo info;
            std::function<ob::PlannerPtr(const ob::SpaceInformationPtr &)> make;
        };

        template <class P>
        Entry entry(const char *name, const char *description)
        {
            return Entry{{name, description},
                         [](const ob::SpaceInformationPtr &si) { return std::make_shared<P>(si); }};
        }

        const std::vector<Entry> &table()
        {
            static const std::vector<Entry> t = {
                entry<og::RRTstar>("RRTstar", "OMPL RRT*: asymptotically optimal rapidly-exploring random tree"),
                entry<og::PRMstar>("PRMstar", "OMPL PRM*: asymptotically optimal probabilistic roadmap"),
                entry<SerialPRMstar>("SerialPRMstar",
                                     "OMPL PRM* grown in one thread: reproducible per seed (SerialPRMstar.h)"),
                entry<og::InformedRRTstar>("InformedRRTstar", "OMPL Informed RRT*: RRT* sampling the informed set"),
                entry<BenchmarkSafeBITstar>("BITstar", "OMPL BIT*: batch informed trees (Benchmark-safe properties)"),
                entry<BenchmarkSafeABITstar>("ABITstar", "OMPL ABIT*: advanced BIT* (Benchmark-safe properties)"),
                entry<og::AITstar>("AITstar", "OMPL AIT*: adaptively informed trees"),
                entry<og::LBTRRT>("LBTRRT", "OMPL LBT-RRT: lower-bound tree RRT, near-optimal"),
                entry<og::RRTConnect>("RRTConnect", "OMPL RRT-Connect: bidirectional RRT, fast first solution"),
                entry<og::PRM>("PRM", "OMPL PRM: probabilistic roadmap, feasibility"),
                entry<SerialPRM>("SerialPRM",
                                 "OMPL PRM grown in one thread: a feasibility roadmap, reproducible per seed "
                                 "(SerialPRMstar.h)"),
                entry<WithSafeProjection<og::KPIECE1>>("KPIECE1",
                                                       "OMPL KPIECE1: projection-based exploration, feasibility"),
                entry<WithSafeProjection<og::BKPIECE1>>("BKPIECE1",
                                                        "OMPL BKPIECE1: bidirectional KPIECE1, feasibility"),
                entry<og::RRT>("RRT", "OMPL RRT: rapidly-exploring random tree, feasibility"),
            };
            return t;
        }

        std::string lower(std::string s)
        {
            std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
            return s;
        }

        const Entry *find(const std::string &name)
        {
            const std::string key = lower(name);
            for (const auto &e : table())
                if (lower(e.info.name) == key)
                    return &e;
            return nullptr;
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

    ob::ProjectionEvaluatorPtr safeDefaultProjection(const ob::SpaceInformationPtr &si)
    {
        if (!si)
            return nullptr;
        if (!si->isSetup())
            si->setup();
        const auto &space = si->getStateSpace();
        if (!space->hasDefaultProjection() ||
            !dynamic_cast<const ob::RealVectorIdentityProjectionEvaluator *>(space->getDefaultProjection().get()))
            return nullptr;
        std::vector<unsigned int> axes(space->getDimension());
        std::iota(axes.begin(), axes.end(), 0u);
        auto proj = std::make_shared<ob::RealVectorOrthogonalProjectionEvaluator>(space, axes);
        const auto &identity = space->getDefaultProjection();
        if (!identity->getCellSizes().empty())
            proj->setCellSizes(identity->getCellSizes());
        return proj;
    }

    const std::vector<OmplPlannerInfo> &listOmplPlanners()
    {
        static const std::vector<OmplPlannerInfo> list = []
        {
            std::vector<OmplPlannerInfo> l;
            for (const auto &e : table())
                l.push_back(e.info);
            return l;
        }();
        return list;
    }

    ob::PlannerPtr makeOmplPlanner(const std::string &name, const ob::SpaceInformationPtr &si, double range)
    {
        const Entry *e = find(name);
        if (!e)
            return nullptr;
        auto planner = e->make(si);
        if (range > 0.0 && planner->params().hasParam("range"))
            planner->params().setParam("range", optim::exactString(range));
        return planner;
    }

    std::string canonicalOmplPlannerName(const std::string &name)
    {
        const Entry *e = find(name);
        return e ? e->info.name : "";
    }

    std::string omplPlannerNames()
    {
        std::string s;
        for (const auto &e : table())
            s += (s.empty() ? "" : ", ") + e.info.name;
        return s;
    }
}  // namespace ompl_mcoa

namespace ompl_mcoa
{
    std::string omplPlannerChoice(const std::string &planner, const char *param, const std::string &name,
                                  const std::vector<std::string> &keywords)
    {
        const std::string lower = optim::toLower(name);
        if (std::find(keywords.begin(), keywords.end(), lower) != keywords.end())
            return lower;
        const std::string c = canonicalOmplPlannerName(name);
        if (!c.empty())
            return c;
        std::string what = "is not";
        if (!keywords.empty())
        {
            what = "is neither ";
            for (std::size_t i = 0; i < keywords.size(); ++i)
                what += (i ? ", " : "") + keywords[i];
            what += " nor";
        }
        throw std::invalid_argument(planner + ": parameter '" + param + "': '" + name + "' " + what +
                                    " an OMPL planner of the factory (" + omplPlannerNames() + ")");
    }

    std::vector<std::string> omplPlannerChoices(const std::vector<std::string> &keywords)
    {
        std::vector<std::string> out(keywords);
        for (const auto &p : listOmplPlanners())
            out.push_back(p.name);
        return out;
    }
}  // namespace ompl_mcoa
