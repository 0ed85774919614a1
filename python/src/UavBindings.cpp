// The paper's UAV world in Python: World (the paper's or a world file), UavValidity (what the
// planners' checkers answer) and PaperCost, the paper's 5-UAV cost as a problem of the optimizer
// core.
#include <memory>

#include <pybind11/stl.h>

#include "Bindings.h"
#include "Common.h"
#include "ompl_mcoa/worlds/uav/UavProblem.h"
#include "ompl_mcoa/worlds/uav/UavScenario.h"
#include "ompl_mcoa/worlds/uav/World.h"
#include "ompl_mcoa/worlds/uav/WorldFile.h"

namespace ompl_mcoa::python
{
    namespace
    {
        namespace uav = worlds::uav;
        using WorldPtr = std::shared_ptr<uav::World>;

        WorldPtr loadWorld(const std::string &path)
        {
            try
            {
                return std::make_shared<uav::World>(uav::loadWorldFile(path));
            }
            catch (const uav::WorldFileError &e)
            {
                throw py::value_error(e.what());  // bad input, as the programs treat it (exit code 2)
            }
        }

        /// Threats as rows x, y, radius, zmin, zmax.
        py::array_t<double> threats(const uav::World &w)
        {
            std::vector<double> v;
            for (const auto &c : w.threats)
                v.insert(v.end(), {c.x, c.y, c.radius, c.zmin, c.zmax});
            return toArray(std::move(v), {static_cast<py::ssize_t>(w.threats.size()), 5});
        }

        /// The terrain's heights, shape (rows, cols), row i at y = y0 + i dy (read-only, no copy).
        py::array terrainHeights(const WorldPtr &w)
        {
            const auto &t = *w->terrain;
            py::array a = readOnlyView(t.data().data(), static_cast<py::ssize_t>(t.rows()),
                                       static_cast<py::ssize_t>(t.cols()), py::cast(w));
            return a;
        }

        /// A function of (x, y) over arrays of points (broadcast), or of two floats.
        template <class F>
        py::object heightAt(py::handle x, py::handle y, F f)
        {
            if (py::isinstance<py::float_>(x) || py::isinstance<py::int_>(x))
                return py::float_(f(py::cast<double>(x), py::cast<double>(y)));
            py::object np = py::module_::import("numpy");
            const py::tuple b =
                np.attr("broadcast_arrays")(np.attr("asarray")(x, "float64"), np.attr("asarray")(y, "float64"));
            using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;
            const Array bx = Array::ensure(b[0]), by = Array::ensure(b[1]);
            std::vector<double> out(static_cast<std::size_t>(bx.size()));
            for (std::size_t i = 0; i < out.size(); ++i)
                out[i] = f(bx.data()[i], by.data()[i]);
            return toArray(std::move(out)).attr("reshape")(bx.attr("shape"));
        }

        py::dict weights(const uav::World &w)
        {
            py::dict d;
            d["length"] = w.weights.length;
            d["threat"] = w.weights.threat;
            d["altitude"] = w.weights.altitude;
            d["smoothness"] = w.weights.smoothness;
            return d;
        }

        void bindWorld(py::module_ &m)
        {
            py::class_<uav::World, WorldPtr>(m, "World",
                                             "A UAV world: map bounds, terrain, cylindrical threats, start and goal, "
                                             "altitude band, drone size and cost weights (docs/uav.md).")
                .def_static(
                    "paper", [] { return std::make_shared<uav::World>(uav::World::paper()); },
                    "The paper's world (Exp1 of arXiv 2503.02700, as its MATLAB code has it).")
                .def_readonly("name", &uav::World::name)
                .def_property_readonly(
                    "bounds", [](const uav::World &w) { return py::make_tuple(w.xmin, w.xmax, w.ymin, w.ymax); },
                    "(xmin, xmax, ymin, ymax).")
                .def_property_readonly("threats", &threats, "Threats as rows (x, y, radius, zmin, zmax).")
                .def_readonly("start", &uav::World::start, "(x, y, z) with z above the terrain.")
                .def_readonly("goal", &uav::World::goal, "(x, y, z) with z above the terrain.")
                .def_readonly("altitude_min", &uav::World::altitudeMin)
                .def_readonly("altitude_max", &uav::World::altitudeMax)
                .def_readonly("drone_radius", &uav::World::droneRadius)
                .def_readonly("danger_margin", &uav::World::dangerMargin)
                .def_readonly("terrain_clearance", &uav::World::terrainClearance)
                .def_readonly("j_inf", &uav::World::jInf)
                .def_readonly("waypoints", &uav::World::waypoints, "Free waypoints per UAV of the paper's encoding.")
                .def_readonly("uavs", &uav::World::uavs, "UAVs the paper's cost optimises jointly.")
                .def_property_readonly("weights", &weights, "The cost weights w1..w4 by name.")
                .def_property_readonly(
                    "terrain_heights", &terrainHeights,
                    "Heights, shape (rows, cols): row i at y = y0 + i dy, column j at x = x0 + j dx.")
                .def_property_readonly(
                    "terrain_grid",
                    [](const uav::World &w)
                    {
                        const auto &t = *w.terrain;
                        return py::make_tuple(t.x0(), t.y0(), t.dx(), t.dy());
                    },
                    "(x0, y0, dx, dy) of the terrain's grid.")
                .def(
                    "height",
                    [](const uav::World &w, py::handle x, py::handle y)
                    { return heightAt(x, y, [&](double a, double b) { return w.terrain->height(a, b); }); },
                    py::arg("x"), py::arg("y"), "Bilinear terrain height (the OMPL problem's), floats or arrays.")
                .def(
                    "nearest_height",
                    [](const uav::World &w, py::handle x, py::handle y)
                    { return heightAt(x, y, [&](double a, double b) { return w.terrain->nearest(a, b); }); },
                    py::arg("x"), py::arg("y"), "The paper cost's nearest-grid-point terrain height.")
                .def(
                    "describe",
                    [](const uav::World &w) { return fromJson(uav::UavScenario(w, w.name).describe().dump()); },
                    "The world as the plots read it (terrain grid, threats, start, goal), a dict.");
            m.def("load_world", &loadWorld, py::arg("path"),
                  "Reads a UAV world file (YAML or JSON, docs/uav.md); ValueError 'FILE:LINE: FIELD: problem'.");
        }
    }  // namespace

    namespace
    {
        uav::Point3 point3(py::handle p, const char *what)
        {
            const auto v = toVector(p, what, 3);
            return {v[0], v[1], v[2]};
        }

        void bindValidity(py::module_ &m)
        {
            using Model = uav::UavModel;
            py::class_<Model, std::shared_ptr<Model>>(
                m, "UavValidity",
                "What the UAV world's OMPL checkers answer (docs/uav.md), on states (x, y, z) with z the "
                "absolute altitude, as the OMPL problem's states and the planners' paths have it.")
                .def(py::init([](const WorldPtr &w) { return std::make_shared<Model>(*w); }), py::arg("world"))
                .def(
                    "point_valid", [](const Model &v, py::handle p) { return v.pointValid(point3(p, "p")); },
                    py::arg("p"),
                    "Inside the bounds, at least terrain_clearance above the terrain, outside every threat?")
                .def(
                    "segment_valid",
                    [](const Model &v, py::handle a, py::handle b)
                    {
                        const auto p = point3(a, "a"), q = point3(b, "b");
                        return v.pointValid(q) && v.segmentValid(p, q);
                    },
                    py::arg("a"), py::arg("b"),
                    "The motion validator's verdict on a-b (a assumed valid, as OMPL assumes): b valid, no "
                    "threat met and every point at least terrain_clearance above the terrain (exact).")
                .def(
                    "path_valid",
                    [](const Model &v, py::handle points)
                    {
                        const auto P = rowsArg(points, "points", 3);
                        auto row = [&](py::ssize_t i) { return uav::Point3{P.at(i, 0), P.at(i, 1), P.at(i, 2)}; };
                        bool ok = P.shape(0) > 0 && v.pointValid(row(0));
                        for (py::ssize_t i = 1; ok && i < P.shape(0); ++i)
                            ok = v.pointValid(row(i)) && v.segmentValid(row(i - 1), row(i));
                        return ok;
                    },
                    py::arg("points"), "Is the first state and every motion of the polyline (n, 3) valid?");
        }
    }  // namespace

    void bindUav(py::module_ &m)
    {
        bindWorld(m);
        bindValidity(m);
        bindPaperCost(m);
    }
}  // namespace ompl_mcoa::python
