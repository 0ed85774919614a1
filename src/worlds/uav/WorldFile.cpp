#include "ompl_mcoa/worlds/uav/WorldFile.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <fstream>
#include <map>

#include <yaml-cpp/yaml.h>

#include "ompl_mcoa/optim/Params.h"
#include "ompl_mcoa/planners/objectives/PathTerms.h"

namespace ompl_mcoa::worlds::uav
{
    WorldFileError::WorldFileError(const std::string &file, int line, const std::string &field, const std::string &what)
      : std::runtime_error(file + ":" + (line > 0 ? std::to_string(line) : std::string("?")) + ": " + field + ": " +
                           what)
      , file_(file)
      , field_(field)
      , line_(line)
    {
    }

    namespace
    {
        constexpr double kCoord = kMaxWorldCoordinate;
        constexpr double kWeight = kMaxWorldWeight;
        constexpr std::size_t kMaxThreats = kMaxWorldThreats;
        constexpr std::size_t kMaxBytes = kMaxWorldFileBytes;
        constexpr int kMaxNesting = kMaxWorldNesting;

        std::string interval(double lo, double hi)
        {
            return "[" + optim::formatReal(lo) + ", " + optim::formatReal(hi) + "]";
        }

        /// optim's messages start with "FIELD: "; WorldFileError says the field already.
        std::string withoutPrefix(const std::string &msg, const std::string &field)
        {
            return msg.rfind(field + ": ", 0) == 0 ? msg.substr(field.size() + 2) : msg;
        }

        /// The deepest nesting of flow collections ([...] and {...}) outside quotes and comments: yaml-cpp
        /// parses recursively, and a few thousand '[' would overflow the stack.
        int flowNesting(const std::string &text)
        {
            int depth = 0, deepest = 0;
            char quote = 0;
            bool comment = false;
            for (char c : text)
            {
                if (comment)
                {
                    comment = c != '\n';
                    continue;
                }
                if (quote)
                {
                    if (c == quote || c == '\n')
                        quote = 0;
                    continue;
                }
                if (c == '#')
                    comment = true;
                else if (c == '"' || c == '\'')
                    quote = c;
                else if (c == '[' || c == '{')
                    deepest = std::max(deepest, ++depth);
                else if ((c == ']' || c == '}') && depth > 0)
                    --depth;
            }
            return deepest;
        }

        struct Parser
        {
            std::string origin, dir;
            std::map<std::string, int> lines;  // field -> 1-based line, for semantic errors

            static int lineOf(const YAML::Node &n)
            {
                return n.Mark().line >= 0 ? n.Mark().line + 1 : 0;
            }

            [[noreturn]] void fail(const YAML::Node &n, const std::string &field, const std::string &what) const
            {
                throw WorldFileError(origin, lineOf(n), field, what);
            }

            YAML::Node need(const YAML::Node &parent, const std::string &key, const std::string &field)
            {
                const YAML::Node n = parent[key];
                if (!n)
                    fail(parent, field, "missing field '" + key + "'");
                lines[field] = lineOf(n);
                return n;
            }

            /// A number in [lo, hi], parsed by optim's strict parser (no .inf/.nan, no hex, no
            /// trailing text); the message says the accepted range.
            double number(const YAML::Node &n, const std::string &field, double lo, double hi)
            {
                if (!n.IsScalar())
                    fail(n, field, "expected a number in " + interval(lo, hi));
                lines.emplace(field, lineOf(n));
                try
                {
                    return optim::parseDouble(field, n.Scalar(), lo, hi);
                }
                catch (const std::invalid_argument &e)
                {
                    fail(n, field, withoutPrefix(e.what(), field));
                }
            }

            /// An integer in [lo, hi].
            unsigned integer(const YAML::Node &n, const std::string &field, unsigned lo, unsigned hi)
            {
                if (!n.IsScalar())
                    fail(n, field, "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
                lines.emplace(field, lineOf(n));
                try
                {
                    return static_cast<unsigned>(optim::parseUnsigned(field, n.Scalar(), lo, hi));
                }
                catch (const std::invalid_argument &e)
                {
                    fail(n, field, withoutPrefix(e.what(), field));
                }
            }

            std::string text(const YAML::Node &n, const std::string &field)
            {
                if (!n.IsScalar())
                    fail(n, field, "expected a text");
                lines.emplace(field, lineOf(n));
                return n.Scalar();
            }

            double optNumber(const YAML::Node &parent, const std::string &key, const std::string &field, double dflt,
                             double lo, double hi)
            {
                const YAML::Node n = parent[key];
                return n ? number(n, field, lo, hi) : dflt;
            }

            /// Refuses keys of a mapping that the format does not know (a misspelt optional field
            /// would otherwise be ignored in silence).
            void onlyKnown(const YAML::Node &map, const std::string &field, std::initializer_list<const char *> known)
            {
                for (const auto &kv : map)
                {
                    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "?";
                    bool ok = false;
                    std::string list;
                    for (const char *k : known)
                    {
                        ok = ok || key == k;
                        list += (list.empty() ? "" : ", ") + std::string(k);
                    }
                    if (!ok)
                        fail(kv.first, field.empty() ? key : field + "." + key,
                             "unknown field '" + key.substr(0, 64) + "' (known: " + list + ")");
                }
            }

            std::vector<double> list(const YAML::Node &n, const std::string &field, std::size_t size,
                                     double lo = -kCoord, double hi = kCoord)
            {
                if (!n.IsSequence() || n.size() != size)
                    fail(n, field, "expected a list of " + std::to_string(size) + " numbers in " + interval(lo, hi));
                lines[field] = lineOf(n);
                std::vector<double> v;
                for (std::size_t i = 0; i < size; ++i)
                    v.push_back(number(n[i], field + "[" + std::to_string(i) + "]", lo, hi));
                return v;
            }

            void range(const YAML::Node &n, const std::string &field, double &lo, double &hi)
            {
                const auto v = list(n, field, 2);
                lo = v[0];
                hi = v[1];
                if (!(hi > lo))
                    fail(n, field, "needs min < max");
            }

            void parseBounds(const YAML::Node &root, World &w)
            {
                const YAML::Node bounds = need(root, "bounds", "bounds");
                if (!bounds.IsMap())
                    fail(bounds, "bounds", "expected {x: [min, max], y: [min, max]}");
                onlyKnown(bounds, "bounds", {"x", "y"});
                range(need(bounds, "x", "bounds.x"), "bounds.x", w.xmin, w.xmax);
                range(need(bounds, "y", "bounds.y"), "bounds.y", w.ymin, w.ymax);
            }

            void peaksTerrain(const YAML::Node &terrain, World &w)
            {
                onlyKnown(terrain, "terrain", {"type", "scale"});
                const double scale = optNumber(terrain, "scale", "terrain.scale", 30, 0, kCoord);
                w.terrainSource = TerrainSource{"peaks", "", scale, 0};
                auto peaks = Terrain::paperPeaks();
                if (scale == 30)
                    w.terrain = peaks;
                else
                {
                    std::vector<double> h = peaks->data();
                    for (double &v : h)
                        v *= scale / 30.0;
                    w.terrain = std::make_shared<const Terrain>(peaks->rows(), peaks->cols(), std::move(h), peaks->x0(),
                                                                peaks->y0(), peaks->dx(), peaks->dy());
                }
            }

            void imageTerrain(const YAML::Node &terrain, World &w)
            {
                onlyKnown(terrain, "terrain", {"type", "file", "scale"});
                const YAML::Node file = need(terrain, "file", "terrain.file");
                std::string path = text(file, "terrain.file");
                if (!path.empty() && path[0] != '/')
                    path = dir + "/" + path;
                const double scale = number(need(terrain, "scale", "terrain.scale"), "terrain.scale", 0, kCoord);
                w.terrainSource = TerrainSource{"image", path, scale, 0};
                try
                {
                    w.terrain = Terrain::fromImage(path, scale, w.xmin, w.xmax, w.ymin, w.ymax);
                }
                catch (const std::exception &e)
                {
                    fail(file, "terrain.file", e.what());
                }
            }

            void parseTerrain(const YAML::Node &root, World &w)
            {
                const YAML::Node terrain = need(root, "terrain", "terrain");
                if (!terrain.IsMap())
                    fail(terrain, "terrain", "expected a mapping with 'type'");
                const std::string kind = text(need(terrain, "type", "terrain.type"), "terrain.type");
                if (kind == "peaks")
                    peaksTerrain(terrain, w);
                else if (kind == "image")
                    imageTerrain(terrain, w);
                else if (kind == "flat")
                {
                    onlyKnown(terrain, "terrain", {"type", "height"});
                    const double h = optNumber(terrain, "height", "terrain.height", 0, -kCoord, kCoord);
                    w.terrainSource = TerrainSource{"flat", "", 1, h};
                    w.terrain = Terrain::flat(h, w.xmin, w.xmax, w.ymin, w.ymax);
                }
                else
                    fail(terrain["type"], "terrain.type",
                         "unknown terrain type '" + kind.substr(0, 64) + "' (accepted: peaks, image, flat)");
            }

            Cylinder threat(const YAML::Node &t, const std::string &f)
            {
                if (!t.IsMap())
                    fail(t, f, "expected {x, y, radius[, z: [min, max]]}");
                onlyKnown(t, f, {"x", "y", "radius", "z"});
                lines[f] = lineOf(t);
                Cylinder c;
                c.x = number(need(t, "x", f + ".x"), f + ".x", -kCoord, kCoord);
                c.y = number(need(t, "y", f + ".y"), f + ".y", -kCoord, kCoord);
                c.radius = number(need(t, "radius", f + ".radius"), f + ".radius", 0, kCoord);
                if (t["z"])
                {
                    const auto z = list(t["z"], f + ".z", 2);
                    c.zmin = z[0];
                    c.zmax = z[1];
                    if (!(c.zmax >= c.zmin))
                        fail(t["z"], f + ".z", "needs min <= max");
                }
                return c;
            }

            void parseThreats(const YAML::Node &root, World &w)
            {
                const YAML::Node threats = need(root, "threats", "threats");
                if (!threats.IsSequence())
                    fail(threats, "threats", "expected a list of {x, y, radius[, z: [min, max]]}");
                if (threats.size() > kMaxThreats)
                    fail(threats, "threats",
                         std::to_string(threats.size()) + " threats exceed the limit of " +
                             std::to_string(kMaxThreats));
                for (std::size_t i = 0; i < threats.size(); ++i)
                    w.threats.push_back(threat(threats[i], "threats[" + std::to_string(i) + "]"));
            }

            /// start, goal, altitude, the drone's sizes and j_inf.
            void parseFlight(const YAML::Node &root, World &w)
            {
                auto s = list(need(root, "start", "start"), "start", 3);
                auto g = list(need(root, "goal", "goal"), "goal", 3);
                w.start = {s[0], s[1], s[2]};
                w.goal = {g[0], g[1], g[2]};

                const YAML::Node alt = need(root, "altitude", "altitude");
                if (!alt.IsMap())
                    fail(alt, "altitude", "expected {min: ..., max: ...} (above the terrain)");
                onlyKnown(alt, "altitude", {"min", "max"});
                w.altitudeMin = number(need(alt, "min", "altitude.min"), "altitude.min", -kCoord, kCoord);
                w.altitudeMax = number(need(alt, "max", "altitude.max"), "altitude.max", -kCoord, kCoord);
                if (!(w.altitudeMax >= w.altitudeMin))
                    fail(alt, "altitude", "needs min <= max");

                w.droneRadius = number(need(root, "drone_radius", "drone_radius"), "drone_radius", 0, kCoord);
                w.dangerMargin = optNumber(root, "danger_margin", "danger_margin", 10 * w.droneRadius, 0, kCoord);
                w.terrainClearance =
                    optNumber(root, "terrain_clearance", "terrain_clearance", w.droneRadius, 0, kCoord);
                w.jInf = optNumber(root, "j_inf", "j_inf", 1e7, 1, kMaxWorldJInf);
            }

            /// The optional weights and paper_cost mappings.
            void parseCostSettings(const YAML::Node &root, World &w)
            {
                if (const YAML::Node wt = root["weights"])
                {
                    lines["weights"] = lineOf(wt);
                    if (!wt.IsMap())
                        fail(wt, "weights", "expected {length, threat, altitude, smoothness}");
                    onlyKnown(wt, "weights", {"length", "threat", "altitude", "smoothness"});
                    w.weights.length = optNumber(wt, "length", "weights.length", 5, 0, kWeight);
                    w.weights.threat = optNumber(wt, "threat", "weights.threat", 1, 0, kWeight);
                    w.weights.altitude = optNumber(wt, "altitude", "weights.altitude", 10, 0, kWeight);
                    w.weights.smoothness = optNumber(wt, "smoothness", "weights.smoothness", 1, 0, kWeight);
                }
                if (const YAML::Node po = root["path_objective"])
                {
                    lines["path_objective"] = lineOf(po);
                    w.pathObjective = text(po, "path_objective");
                    try
                    {
                        objectives::parsePathTerms(w.pathObjective);
                    }
                    catch (const std::invalid_argument &e)
                    {
                        fail(po, "path_objective", e.what());
                    }
                }
                if (const YAML::Node p = root["paper_cost"])
                {
                    lines["paper_cost"] = lineOf(p);
                    if (!p.IsMap())
                        fail(p, "paper_cost", "expected {waypoints, uavs}");
                    onlyKnown(p, "paper_cost", {"waypoints", "uavs"});
                    w.waypoints = p["waypoints"] ? integer(p["waypoints"], "paper_cost.waypoints", 1, 64) : 8;
                    w.uavs = p["uavs"] ? integer(p["uavs"], "paper_cost.uavs", 1, 1000) : 5;
                }
            }

            /// Semantic checks (start inside a threat, under the terrain, ...): name the field
            /// and the line where it was written.
            void validate(const World &w) const
            {
                try
                {
                    w.validate();
                }
                catch (const std::invalid_argument &e)
                {
                    const std::string msg = e.what();
                    const std::string field = msg.substr(0, msg.find(':'));
                    int line = 0;
                    for (std::string f = field;;)
                    {
                        const auto it = lines.find(f);
                        if (it != lines.end())
                        {
                            line = it->second;
                            break;
                        }
                        const auto cut = f.find_last_of(".[");
                        if (cut == std::string::npos)
                            break;
                        f = f.substr(0, cut);  // threats[3].radius -> threats[3] -> threats
                    }
                    throw WorldFileError(origin, line, field, msg.substr(std::min(msg.size(), field.size() + 2)));
                }
            }

            World parse(const YAML::Node &root)
            {
                if (!root.IsMap())
                    fail(root, "(top level)", "expected a mapping of fields");
                onlyKnown(root, "",
                          {"name", "bounds", "terrain", "threats", "start", "goal", "altitude", "drone_radius",
                           "danger_margin", "terrain_clearance", "j_inf", "weights", "paper_cost", "path_objective"});
                World w = World::paper();  // defaults for the optional fields
                w.threats.clear();
                w.name = root["name"] ? text(root["name"], "name") : origin;
                parseBounds(root, w);
                parseTerrain(root, w);
                parseThreats(root, w);
                parseFlight(root, w);
                parseCostSettings(root, w);
                validate(w);
                return w;
            }
        };
    }  // namespace

    World parseWorld(const std::string &text, const std::string &origin, const std::string &dir)
    {
        if (text.size() > kMaxBytes)
            throw WorldFileError(origin, 0, "(file)",
                                 "larger than the limit of " + std::to_string(kMaxBytes) +
                                     " bytes (1 MiB) of a world file");
        if (const int depth = flowNesting(text); depth > kMaxNesting)
            throw WorldFileError(origin, 0, "(syntax)",
                                 "lists and mappings nested " + std::to_string(depth) + " deep exceed the limit of " +
                                     std::to_string(kMaxNesting));
        YAML::Node root;
        try
        {
            root = YAML::Load(text);
        }
        catch (const YAML::Exception &e)
        {
            throw WorldFileError(origin, e.mark.line >= 0 ? e.mark.line + 1 : 0, "(syntax)", e.msg);
        }
        Parser p{origin, dir, {}};
        try
        {
            return p.parse(root);
        }
        catch (const WorldFileError &)
        {
            throw;
        }
        catch (const YAML::Exception &e)
        {
            throw WorldFileError(origin, e.mark.line >= 0 ? e.mark.line + 1 : 0, "(value)", e.msg);
        }
    }

    World loadWorldFile(const std::string &path)
    {
        std::ifstream in(path, std::ios::binary);
        if (!in)
            throw WorldFileError(path, 0, "(file)", "cannot open the world file");
        // Read one byte more than the limit, so that parseWorld refuses an oversized file
        // without this reading gigabytes first.
        std::string text(kMaxBytes + 1, '\0');
        in.read(text.data(), static_cast<std::streamsize>(text.size()));
        text.resize(static_cast<std::size_t>(in.gcount()));
        const auto slash = path.find_last_of('/');
        return parseWorld(text, path, slash == std::string::npos ? "." : path.substr(0, slash));
    }
}  // namespace ompl_mcoa::worlds::uav
