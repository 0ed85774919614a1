/// \file Scen.cpp
/// \brief MovingAI .scen files: the reader and the runner of mcoa_plan --scen (Scen.h).

#include "ompl_mcoa/programs/Scen.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <sys/stat.h>

#include <ompl/base/PlannerTerminationCondition.h>

#include "ompl_mcoa/optim/Params.h"
#include "ompl_mcoa/programs/PathMetrics.h"
#include "ompl_mcoa/worlds/Image.h"

namespace ompl_mcoa::programs
{
    using namespace worlds::grid;
    using worlds::kMaxImageSide;

    namespace
    {
        bool exists(const std::string &p)
        {
            struct stat st;
            return ::stat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode);
        }

        std::string dirOf(const std::string &p)
        {
            const auto s = p.find_last_of('/');
            return s == std::string::npos ? std::string(".") : p.substr(0, s);
        }

        std::string baseOf(const std::string &p)
        {
            const auto s = p.find_last_of("/\\");
            return s == std::string::npos ? p : p.substr(s + 1);
        }

        std::vector<std::string> split(const std::string &line)
        {
            std::vector<std::string> out;
            if (line.find('\t') != std::string::npos)
            {
                std::string field;
                std::istringstream ss(line);
                while (std::getline(ss, field, '\t'))
                    out.push_back(field);
            }
            else
            {
                std::istringstream ss(line);
                std::string field;
                while (ss >> field)
                    out.push_back(field);
            }
            return out;
        }
    }  // namespace

    ScenFile parseScen(std::istream &in, const std::string &path)
    {
        ScenFile scen;
        scen.path = path;
        std::string line;
        int lineNo = 0;
        while (std::getline(in, line))
        {
            ++lineNo;
            while (!line.empty() && (line.back() == '\r' || line.back() == ' '))
                line.pop_back();
            if (line.empty())
                continue;
            const std::string at = path + ":" + std::to_string(lineNo) + ": ";
            if (lineNo == 1 && line.rfind("version", 0) == 0)
            {
                std::istringstream ss(line);
                std::string k, v, extra;
                ss >> k >> v;
                if (k != "version" || (v != "1" && v != "1.0") || (ss >> extra))
                    throw std::runtime_error(at + "version: unsupported scenario version \"" + line.substr(0, 64) +
                                             "\" (accepted: version 1, version 1.0)");
                continue;
            }
            const auto f = split(line);
            if (f.size() != 9)
                throw std::runtime_error(at +
                                         "expected 9 fields (bucket map width height start-x start-y goal-x "
                                         "goal-y optimal-length), got " +
                                         std::to_string(f.size()));
            ScenQuery q;
            q.line = lineNo;
            q.map = f[1];
            if (q.map.empty())
                throw std::runtime_error(at + "map: empty file name");
            // optim's strict parsers: no sign, no trailing text, no NaN or infinity; every
            // message names the field and the accepted range.
            auto field = [&](const char *name, const std::string &text, std::uint64_t lo, std::uint64_t hi)
            {
                try
                {
                    return static_cast<int>(optim::parseUnsigned(name, text, lo, hi));
                }
                catch (const std::invalid_argument &e)
                {
                    throw std::runtime_error(at + e.what());
                }
            };
            q.bucket = field("bucket", f[0], 0, 1000000);
            q.mapWidth = field("width", f[2], 1, kMaxImageSide);
            q.mapHeight = field("height", f[3], 1, kMaxImageSide);
            q.startCol = field("start-x", f[4], 0, static_cast<std::uint64_t>(q.mapWidth - 1));
            q.startRow = field("start-y", f[5], 0, static_cast<std::uint64_t>(q.mapHeight - 1));
            q.goalCol = field("goal-x", f[6], 0, static_cast<std::uint64_t>(q.mapWidth - 1));
            q.goalRow = field("goal-y", f[7], 0, static_cast<std::uint64_t>(q.mapHeight - 1));
            // The longest octile path through a map is below 2 * cells; anything beyond is garbage.
            const double maxLength = 2.0 * static_cast<double>(q.mapWidth) * static_cast<double>(q.mapHeight);
            try
            {
                q.octileOptimum = optim::parseDouble("optimal-length", f[8], 0.0, maxLength);
            }
            catch (const std::invalid_argument &e)
            {
                throw std::runtime_error(at + e.what());
            }
            scen.queries.push_back(q);
        }
        if (scen.queries.empty())
            throw std::runtime_error(path + ": no queries");
        return scen;
    }

    ScenFile readScen(const std::string &path)
    {
        std::ifstream in(path);
        if (!in)
            throw std::runtime_error(path + ": cannot open the scenario file");
        return parseScen(in, path);
    }

    std::string resolveScenMap(const ScenFile &scen, const ScenQuery &query, const std::string &mapOverride)
    {
        if (!mapOverride.empty())
            return mapOverride;
        const std::string dir = dirOf(scen.path);
        const std::string rel = (!query.map.empty() && query.map[0] == '/') ? query.map : dir + "/" + query.map;
        if (exists(rel))
            return rel;
        const std::string flat = dir + "/" + baseOf(query.map);
        if (exists(flat))
            return flat;
        throw std::runtime_error(scen.path + ":" + std::to_string(query.line) + ": map \"" + query.map +
                                 "\" not found (tried " + rel + " and " + flat + ")");
    }

    std::shared_ptr<GridScenario> makeScenQueryScenario(const GridMapPtr &map, const ScenFile &scen,
                                                        const ScenQuery &query)
    {
        const std::string at = scen.path + ":" + std::to_string(query.line) + ": ";
        if (map->width() != query.mapWidth || map->height() != query.mapHeight)
            throw std::runtime_error(at + "the query is for a " + std::to_string(query.mapWidth) + "x" +
                                     std::to_string(query.mapHeight) + " map, " + map->source() + " is " +
                                     std::to_string(map->width()) + "x" + std::to_string(map->height()));
        try
        {
            const Point s = cellCentre(*map, {double(query.startCol), double(query.startRow)}, "start");
            const Point g = cellCentre(*map, {double(query.goalCol), double(query.goalRow)}, "goal");
            return std::make_shared<GridScenario>(map, scen.path + "#" + std::to_string(query.line), s, g);
        }
        catch (const std::runtime_error &e)
        {
            throw std::runtime_error(at + e.what());
        }
    }

    std::vector<ScenResult> runScen(const ScenFile &scen, const PlannerMaker &make, double seconds,
                                    std::size_t maxQueries, const std::string &mapOverride,
                                    const std::function<void(const ScenResult &)> &onResult,
                                    const std::function<bool()> &interrupted, double optimumSeconds)
    {
        std::map<std::string, GridMapPtr> maps;
        std::vector<ScenResult> out;
        for (const auto &q : scen.queries)
        {
            if ((maxQueries != 0 && out.size() >= maxQueries) || (interrupted && interrupted()))
                break;
            ScenResult r;
            r.query = q;
            r.mapFile = resolveScenMap(scen, q, mapOverride);
            auto &map = maps[r.mapFile];
            if (!map)
                map = std::make_shared<GridMap>(readMap(r.mapFile));
            const auto sc = makeScenQueryScenario(map, scen, q);
            sc->setOptimumTimeLimit(optimumSeconds);
            auto ss = sc->makeSetup();
            ss->setPlanner(make(*sc, ss->getSpaceInformation()));
            const auto t0 = std::chrono::steady_clock::now();
            if (interrupted)
                ss->solve(ompl::base::plannerOrTerminationCondition(
                    ompl::base::timedPlannerTerminationCondition(seconds, std::min(seconds / 100.0, 0.1)),
                    ompl::base::PlannerTerminationCondition(interrupted)));
            else
                ss->solve(seconds);
            r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            r.exact = ss->haveExactSolutionPath();
            if (r.exact)
                r.length = ss->getSolutionPath().length();
            r.optimum = sc->optimum();  // after planning, within its own limit
            r.optimumNote = sc->optimumNote();
            out.push_back(r);
            if (onResult)
                onResult(out.back());
        }
        return out;
    }

    nlohmann::json scenReport(const ScenFile &scen, const std::vector<ScenResult> &results)
    {
        using nlohmann::json;
        json qs = json::array();
        double sumOct = 0.0, sumOpt = 0.0;
        std::size_t solved = 0, withOct = 0, withOpt = 0;  // a query whose start is its goal has no ratio
        auto num = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
        for (const auto &r : results)
        {
            const double ro = r.exact ? lengthRatio(r.length, r.query.octileOptimum) : NAN;
            const double ra = r.exact ? lengthRatio(r.length, r.optimum) : NAN;
            if (r.exact)
            {
                ++solved;
                if (std::isfinite(ro))
                {
                    sumOct += ro;
                    ++withOct;
                }
                if (std::isfinite(ra))
                {
                    sumOpt += ra;
                    ++withOpt;
                }
            }
            qs.push_back({{"line", r.query.line},
                          {"map", r.mapFile},
                          {"start", {r.query.startCol, r.query.startRow}},
                          {"goal", {r.query.goalCol, r.query.goalRow}},
                          {"solved", r.exact},
                          {"length", num(r.length)},
                          {"octile_optimum", r.query.octileOptimum},
                          {"ratio_octile", num(ro)},
                          {"optimum", num(r.optimum)},
                          {"ratio", num(ra)},
                          {"time_s", r.seconds}});
            if (!r.optimumNote.empty())
                qs.back()["optimum_note"] = r.optimumNote;
        }
        json j;
        j["scen"] = scen.path;
        j["note"] = "ratio_octile = length / the file's stored optimum, an 8-connected (octile, no corner "
                    "cutting) length, so any-angle paths can go below 1; ratio = length / the exact any-angle "
                    "optimum under the same validity model";
        j["count"] = results.size();
        j["solved"] = solved;
        j["mean_ratio_octile"] = withOct ? json(sumOct / static_cast<double>(withOct)) : json(nullptr);
        j["mean_ratio"] = withOpt ? json(sumOpt / static_cast<double>(withOpt)) : json(nullptr);
        j["queries"] = qs;
        return j;
    }
}  // namespace ompl_mcoa::programs
