#include "ompl_mcoa/worlds/uav/WorldFile.h"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include <yaml-cpp/yaml.h>

namespace ompl_mcoa::worlds::uav
{
    WorldFileError::WorldFileError(const std::string &file, int line, const std::string &field, const std::string &what)
      : std::runtime_error(file + ":" + (line > 0 ? std::to_string(line) : std::string("?")) + ": " + field + ": " + what),
        file_(file),
        field_(field),
        line_(line)
    {
    }

    namespace
    {
        struct Parser
        {
            std::string origin, dir;
            std::map<std::string, int> lines;  // field -> 1-based line, for semantic errors

            static int lineOf(const YAML::Node &n) { return n.Mark().line >= 0 ? n.Mark().line + 1 : 0; }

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

            double number(const YAML::Node &n, const std::string &field)
            {
                if (!n.IsScalar())
                    fail(n, field, "expected a number");
                lines.emplace(field, lineOf(n));
                double v;
                try
                {
                    v = n.as<double>();
                }
                catch (const YAML::Exception &)
                {
                    fail(n, field, "expected a number, got '" + n.Scalar() + "'");
                }
                if (!std::isfinite(v))
                    fail(n, field, "must be finite");
                return v;
            }

            double optNumber(const YAML::Node &parent, const std::string &key, const std::string &field, double dflt)
            {
                const YAML::Node n = parent[key];
                return n ? number(n, field) : dflt;
            }

            std::vector<double> list(const YAML::Node &n, const std::string &field, std::size_t size)
            {
                if (!n.IsSequence() || n.size() != size)
                    fail(n, field, "expected a list of " + std::to_string(size) + " numbers");
                lines[field] = lineOf(n);
                std::vector<double> v;
                for (std::size_t i = 0; i < size; ++i)
                    v.push_back(number(n[i], field + "[" + std::to_string(i) + "]"));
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

            World parse(const YAML::Node &root)
            {
                if (!root.IsMap())
                    fail(root, "(top level)", "expected a mapping of fields");
                World w = World::paper();  // defaults for the optional fields
                w.threats.clear();
                if (root["name"])
                    w.name = root["name"].as<std::string>();
                else
                    w.name = origin;

                const YAML::Node bounds = need(root, "bounds", "bounds");
                if (!bounds.IsMap())
                    fail(bounds, "bounds", "expected {x: [min, max], y: [min, max]}");
                range(need(bounds, "x", "bounds.x"), "bounds.x", w.xmin, w.xmax);
                range(need(bounds, "y", "bounds.y"), "bounds.y", w.ymin, w.ymax);

                const YAML::Node terrain = need(root, "terrain", "terrain");
                if (!terrain.IsMap())
                    fail(terrain, "terrain", "expected a mapping with 'type'");
                const YAML::Node type = need(terrain, "type", "terrain.type");
                const std::string kind = type.as<std::string>();
                if (kind == "peaks")
                {
                    const double scale = optNumber(terrain, "scale", "terrain.scale", 30);
                    if (scale < 0)
                        fail(terrain["scale"], "terrain.scale", "must be >= 0");
                    w.terrainSource = TerrainSource{"peaks", "", scale, 0};
                    auto peaks = Terrain::paperPeaks();
                    if (scale == 30)
                        w.terrain = peaks;
                    else
                    {
                        std::vector<double> h = peaks->data();
                        for (double &v : h)
                            v *= scale / 30.0;
                        w.terrain = std::make_shared<const Terrain>(peaks->rows(), peaks->cols(), std::move(h),
                                                                    peaks->x0(), peaks->y0(), peaks->dx(), peaks->dy());
                    }
                }
                else if (kind == "image")
                {
                    const YAML::Node file = need(terrain, "file", "terrain.file");
                    std::string path = file.as<std::string>();
                    if (!path.empty() && path[0] != '/')
                        path = dir + "/" + path;
                    const double scale = number(need(terrain, "scale", "terrain.scale"), "terrain.scale");
                    if (scale < 0)
                        fail(terrain["scale"], "terrain.scale", "must be >= 0");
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
                else if (kind == "flat")
                {
                    const double h = optNumber(terrain, "height", "terrain.height", 0);
                    w.terrainSource = TerrainSource{"flat", "", 1, h};
                    w.terrain = Terrain::flat(h, w.xmin, w.xmax, w.ymin, w.ymax);
                }
                else
                    fail(type, "terrain.type", "unknown terrain type '" + kind + "' (peaks, image or flat)");

                const YAML::Node threats = need(root, "threats", "threats");
                if (!threats.IsSequence())
                    fail(threats, "threats", "expected a list of {x, y, radius[, z: [min, max]]}");
                for (std::size_t i = 0; i < threats.size(); ++i)
                {
                    const YAML::Node t = threats[i];
                    const std::string f = "threats[" + std::to_string(i) + "]";
                    if (!t.IsMap())
                        fail(t, f, "expected {x, y, radius[, z: [min, max]]}");
                    lines[f] = lineOf(t);
                    Cylinder c;
                    c.x = number(need(t, "x", f + ".x"), f + ".x");
                    c.y = number(need(t, "y", f + ".y"), f + ".y");
                    c.radius = number(need(t, "radius", f + ".radius"), f + ".radius");
                    if (c.radius < 0)
                        fail(t["radius"], f + ".radius", "must be >= 0 (got " + t["radius"].Scalar() + ")");
                    if (t["z"])
                    {
                        const auto z = list(t["z"], f + ".z", 2);
                        c.zmin = z[0];
                        c.zmax = z[1];
                        if (!(c.zmax >= c.zmin))
                            fail(t["z"], f + ".z", "needs min <= max");
                    }
                    w.threats.push_back(c);
                }

                auto s = list(need(root, "start", "start"), "start", 3);
                auto g = list(need(root, "goal", "goal"), "goal", 3);
                w.start = {s[0], s[1], s[2]};
                w.goal = {g[0], g[1], g[2]};

                const YAML::Node alt = need(root, "altitude", "altitude");
                if (!alt.IsMap())
                    fail(alt, "altitude", "expected {min: ..., max: ...} (above the terrain)");
                w.altitudeMin = number(need(alt, "min", "altitude.min"), "altitude.min");
                w.altitudeMax = number(need(alt, "max", "altitude.max"), "altitude.max");
                if (!(w.altitudeMax >= w.altitudeMin))
                    fail(alt, "altitude", "needs min <= max");

                w.droneRadius = number(need(root, "drone_radius", "drone_radius"), "drone_radius");
                if (w.droneRadius < 0)
                    fail(root["drone_radius"], "drone_radius", "must be >= 0");
                w.dangerMargin = optNumber(root, "danger_margin", "danger_margin", 10 * w.droneRadius);
                w.terrainClearance = optNumber(root, "terrain_clearance", "terrain_clearance", w.droneRadius);
                w.jInf = optNumber(root, "j_inf", "j_inf", 1e7);

                if (const YAML::Node wt = root["weights"])
                {
                    lines["weights"] = lineOf(wt);
                    if (!wt.IsMap())
                        fail(wt, "weights", "expected {length, threat, altitude, smoothness}");
                    w.weights.length = optNumber(wt, "length", "weights.length", 5);
                    w.weights.threat = optNumber(wt, "threat", "weights.threat", 1);
                    w.weights.altitude = optNumber(wt, "altitude", "weights.altitude", 10);
                    w.weights.smoothness = optNumber(wt, "smoothness", "weights.smoothness", 1);
                }
                if (const YAML::Node p = root["paper_cost"])
                {
                    lines["paper_cost"] = lineOf(p);
                    const double n = optNumber(p, "waypoints", "waypoints", 8);
                    const double u = optNumber(p, "uavs", "uavs", 5);
                    if (n < 1 || n > 64 || n != std::floor(n))
                        fail(p, "paper_cost.waypoints", "must be an integer in 1..64");
                    if (u < 1 || u > 1000 || u != std::floor(u))
                        fail(p, "paper_cost.uavs", "must be an integer >= 1");
                    w.waypoints = static_cast<unsigned>(n);
                    w.uavs = static_cast<unsigned>(u);
                }

                // Semantic checks (start inside a threat, under the terrain, ...): name the field
                // and the line where it was written.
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
                return w;
            }
        };
    }  // namespace

    World parseWorld(const std::string &text, const std::string &origin, const std::string &dir)
    {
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
        std::ifstream in(path);
        if (!in)
            throw WorldFileError(path, 0, "(file)", "cannot open the world file");
        std::stringstream ss;
        ss << in.rdbuf();
        const auto slash = path.find_last_of('/');
        return parseWorld(ss.str(), path, slash == std::string::npos ? "." : path.substr(0, slash));
    }
}  // namespace ompl_mcoa::worlds::uav
