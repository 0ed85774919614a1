// The grid maps in Python: GridMap, the exact validity model (GridValidity) and the exact
// any-angle optimum.
#include <memory>

#include <pybind11/stl.h>

#include "Bindings.h"
#include "Common.h"
#include "ompl_mcoa/worlds/grid/GridMap.h"
#include "ompl_mcoa/worlds/grid/GridValidity.h"
#include "ompl_mcoa/worlds/grid/Optimum.h"

namespace ompl_mcoa::python
{
    namespace
    {
        namespace grid = worlds::grid;
        using MapPtr = std::shared_ptr<grid::GridMap>;

        /// A map file's problems (malformed, missing) are bad input: ValueError.
        MapPtr readMap(const std::string &path, const std::string &passable, int threshold)
        {
            grid::MapReadOptions o;
            o.passable = passable;
            o.threshold = threshold;
            try
            {
                return std::make_shared<grid::GridMap>(grid::readMap(path, o));
            }
            catch (const std::runtime_error &e)
            {
                throw py::value_error(e.what());
            }
        }

        MapPtr fromArray(py::handle blocked)
        {
            py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast> a =
                py::module_::import("numpy").attr("asarray")(blocked, "bool").attr("astype")("uint8");
            if (a.ndim() != 2)
                throw py::value_error("blocked: expected a 2-D array (rows, columns), got shape " + shapeText(a));
            std::vector<std::uint8_t> cells(a.data(), a.data() + a.size());
            return std::make_shared<grid::GridMap>(static_cast<int>(a.shape(1)), static_cast<int>(a.shape(0)),
                                                   std::move(cells), "<array>");
        }

        py::array_t<bool> blockedCells(const grid::GridMap &g)
        {
            py::array_t<bool> a({g.height(), g.width()});
            auto v = a.mutable_unchecked<2>();
            for (int r = 0; r < g.height(); ++r)
                for (int c = 0; c < g.width(); ++c)
                    v(r, c) = g.blocked(c, r);
            return a;
        }

        py::array_t<double> pointsArray(const std::vector<grid::Point> &pts)
        {
            std::vector<double> v;
            for (const auto &p : pts)
                v.insert(v.end(), {p[0], p[1]});
            return toArray(std::move(v), {static_cast<py::ssize_t>(pts.size()), 2});
        }

        grid::Point pointArg(py::handle p, const char *what)
        {
            const auto v = toVector(p, what, 2);
            return {v[0], v[1]};
        }

        py::dict pathDict(const grid::GridPath &p)
        {
            py::dict d;
            d["length"] = p.length;
            d["points"] = pointsArray(p.points);
            d["stopped"] = p.stopped;
            return d;
        }

        /// point_valid / clearance over floats or arrays of points (n, 2).
        template <class F>
        py::object perPoint(py::handle x, py::handle y, F f)
        {
            if (!y.is_none())
                return py::cast(f(py::cast<double>(x), py::cast<double>(y)));
            const auto P = rowsArg(x, "points", 2);
            std::vector<decltype(f(0.0, 0.0))> out;
            for (py::ssize_t i = 0; i < P.shape(0); ++i)
                out.push_back(f(P.at(i, 0), P.at(i, 1)));
            return py::array(py::cast(out));
        }

        py::dict anyAngle(const MapPtr &g, py::handle start, py::handle goal, py::handle timeLimit)
        {
            const grid::GridValidity v(g);
            const auto s = pointArg(start, "start"), t = pointArg(goal, "goal");
            RunScope scope;
            const auto stop = stopPredicate(scope, secondsArg(timeLimit, "time_limit"));
            grid::GridPath p;
            {
                py::gil_scoped_release nogil;
                p = grid::anyAngleShortestPath(v, s, t, stop);
            }
            if (scope.finish())
            {
                PyErr_SetNone(PyExc_KeyboardInterrupt);
                throw py::error_already_set();
            }
            return pathDict(p);
        }

        void bindMap(py::module_ &m)
        {
            py::class_<grid::GridMap, MapPtr>(m, "GridMap",
                                              "An occupancy grid: the plane [0, W] x [0, H], cell (c, r) the unit "
                                              "square [c, c+1] x [r, r+1], rows counted from the top (y points down).")
                .def(py::init([](const std::vector<std::string> &rows)
                              { return std::make_shared<grid::GridMap>(grid::GridMap::fromRows(rows)); }),
                     py::arg("rows"), "From text rows: '.' free, '@' blocked, all of one length.")
                .def_static("from_array", &fromArray, py::arg("blocked"),
                            "From a 2-D array, true (non-zero) where a cell is blocked, row 0 at the top.")
                .def_property_readonly("width", &grid::GridMap::width)
                .def_property_readonly("height", &grid::GridMap::height)
                .def_property_readonly("source", &grid::GridMap::source)
                .def_property_readonly("blocked", &blockedCells, "Blocked cells, a bool array (height, width).")
                .def_property_readonly("free_count", &grid::GridMap::freeCount)
                .def("rows", &grid::GridMap::rows, "The map as text rows, '.' free and '@' blocked.")
                .def("__repr__",
                     [](const grid::GridMap &g)
                     {
                         return "<ompl_mcoa.GridMap " + std::to_string(g.width()) + " x " + std::to_string(g.height()) +
                                " from " + g.source() + ">";
                     });
            m.def("read_map", &readMap, py::arg("path"), py::arg("passable") = ".G", py::arg("threshold") = 128,
                  "A MovingAI .map or a PGM/PPM/PNG image as a GridMap; ValueError naming the file (and line).");
            m.def(
                "random_block_map",
                [](int w, int h, double density, std::uint64_t seed)
                { return std::make_shared<grid::GridMap>(grid::randomBlockMap(w, h, density, seed)); },
                py::arg("width"), py::arg("height"), py::arg("density"), py::arg("seed"),
                "A random map like the paper's (blocks of 1..4 cells up to about density of the cells).");
        }

        void bindValidity(py::module_ &m)
        {
            py::class_<grid::GridValidity>(m, "GridValidity",
                                           "The exact validity model of a grid map (docs/grid.md): what the "
                                           "planners' validity checker and motion validator decide.")
                .def(py::init([](const MapPtr &g) { return grid::GridValidity(g); }), py::arg("map"))
                .def(
                    "point_valid",
                    [](const grid::GridValidity &v, py::handle x, py::handle y)
                    { return perPoint(x, y, [&](double a, double b) { return v.pointValid(a, b); }); },
                    py::arg("x"), py::arg("y") = py::none(),
                    "Point (x, y) in free space? Or for each row of points (n, 2).")
                .def(
                    "clearance",
                    [](const grid::GridValidity &v, py::handle x, py::handle y)
                    { return perPoint(x, y, [&](double a, double b) { return v.clearance(a, b); }); },
                    py::arg("x"), py::arg("y") = py::none(),
                    "Distance to the nearest blocked cell (or for rows (n, 2)).")
                .def(
                    "segment_valid",
                    [](const grid::GridValidity &v, py::handle a, py::handle b)
                    {
                        const auto p = pointArg(a, "a"), q = pointArg(b, "b");
                        return v.segmentValid(p[0], p[1], q[0], q[1]);
                    },
                    py::arg("a"), py::arg("b"), "Is the closed segment a-b wholly in free space (exact)?")
                .def(
                    "path_valid",
                    [](const grid::GridValidity &v, py::handle points)
                    {
                        const auto P = rowsArg(points, "points", 2);
                        bool ok = P.shape(0) > 0 && v.pointValid(P.at(0, 0), P.at(0, 1));
                        for (py::ssize_t i = 1; ok && i < P.shape(0); ++i)
                            ok = v.segmentValid(P.at(i - 1, 0), P.at(i - 1, 1), P.at(i, 0), P.at(i, 1));
                        return ok;
                    },
                    py::arg("points"), "Is every segment of the polyline (n, 2) valid?")
                .def("vertex_valid", &grid::GridValidity::vertexValid, py::arg("k"), py::arg("m"));
        }
    }  // namespace

    void bindGrid(py::module_ &m)
    {
        bindMap(m);
        bindValidity(m);
        m.def("any_angle_shortest_path", &anyAngle, py::arg("map"), py::arg("start"), py::arg("goal"),
              py::arg("time_limit") = py::none(),
              "The exact any-angle shortest path under the validity model: {'length', 'points' (k, 2), 'stopped'}; "
              "length inf when there is none; stopped (length NaN) when time_limit seconds ran out. Ctrl-C raises "
              "KeyboardInterrupt.");
        m.def(
            "octile_shortest_path",
            [](const MapPtr &g, std::pair<int, int> s, std::pair<int, int> t)
            { return pathDict(grid::octileShortestPath(*g, s.first, s.second, t.first, t.second)); },
            py::arg("map"), py::arg("start_cell"), py::arg("goal_cell"),
            "8-connected A* between cell centres (c, r), no corner cutting (MovingAI's .scen optima).");
        m.def(
            "convex_corners", [](const grid::GridMap &g) { return pointsArray(grid::convexCorners(g)); },
            py::arg("map"), "The walls' convex corners (k, 2), the vertices of the exact optimum's visibility graph.");
    }
}  // namespace ompl_mcoa::python
