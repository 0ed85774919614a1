// PaperCost in Python: the paper's UAV cost on one vector or a batch, its terms and decoded paths.
#include <memory>

#include <pybind11/stl.h>

#include "Bindings.h"
#include "Common.h"
#include "ompl_mcoa/worlds/uav/PaperCost.h"

namespace ompl_mcoa::python
{
    namespace
    {
        namespace uav = worlds::uav;
        using CostPtr = std::shared_ptr<uav::PaperCost>;

        uav::PaperCostKernel kernelNamed(const std::string &name)
        {
            for (auto k : {uav::PaperCostKernel::Scalar, uav::PaperCostKernel::Avx2, uav::PaperCostKernel::Avx512})
                if (name == uav::toString(k))
                    return k;
            throw py::value_error("PaperCost: unknown kernel '" + name + "'; known: scalar, avx2, avx512");
        }

        /// Terms of \p rows vectors as a dict of arrays (or of floats when \p scalar).
        py::dict termsDict(const std::vector<uav::PaperCostTerms> &t, bool scalar)
        {
            std::vector<double> J1, J2, J3, J4, cost;
            std::vector<std::uint32_t> collisions;
            for (const auto &e : t)
            {
                J1.push_back(e.J1), J2.push_back(e.J2), J3.push_back(e.J3), J4.push_back(e.J4);
                cost.push_back(e.cost), collisions.push_back(e.collisions);
            }
            py::dict d;
            if (scalar)
            {
                d["J1"] = J1[0], d["J2"] = J2[0], d["J3"] = J3[0], d["J4"] = J4[0], d["cost"] = cost[0];
                d["collisions"] = collisions[0];
                return d;
            }
            d["J1"] = toArray(std::move(J1)), d["J2"] = toArray(std::move(J2)), d["J3"] = toArray(std::move(J3));
            d["J4"] = toArray(std::move(J4)), d["cost"] = toArray(std::move(cost));
            d["collisions"] = toArray(std::move(collisions));
            return d;
        }

        /// The summed terms of one vector (floats) or of every row of a batch (arrays).
        py::dict evaluate(const uav::PaperCost &c, py::handle x)
        {
            const auto X = rowsArg(x, "x", c.dimension());
            const bool one = py::array::ensure(x).ndim() == 1;
            std::vector<uav::PaperCostTerms> t(static_cast<std::size_t>(X.shape(0)));
            {
                py::gil_scoped_release nogil;
                for (std::size_t i = 0; i < t.size(); ++i)
                    t[i] = c.evaluate(X.data() + i * c.dimension());
            }
            return termsDict(t, one);
        }

        /// The terms of each UAV of one vector (arrays of length uavs).
        py::dict evaluateUavs(const uav::PaperCost &c, py::handle x)
        {
            const auto a = vectorArg(x, "x", c.dimension());
            return termsDict(c.evaluateAll(a.data()), false);
        }

        /// The decoded paths of one vector: shape (uavs, waypoints + 2, 4), columns x, y, z above the
        /// terrain, absolute z.
        py::array_t<double> decode(const uav::PaperCost &c, py::handle x)
        {
            const auto a = vectorArg(x, "x", c.dimension());
            std::vector<double> v;
            for (unsigned u = 0; u < c.uavs(); ++u)
                for (const auto &p : c.decode(a.data() + u * c.blockSize()))
                    v.insert(v.end(), {p.x, p.y, p.zrel, p.zabs});
            return toArray(std::move(v), {static_cast<py::ssize_t>(c.uavs()),
                                          static_cast<py::ssize_t>(c.waypoints() + 2), py::ssize_t{4}});
        }

        CostPtr makeCost(const std::shared_ptr<uav::World> &world, py::handle uavs)
        {
            const auto n = static_cast<unsigned>(countArg(uavs, "uavs", 0, 50));
            return std::make_shared<uav::PaperCost>(world ? *world : uav::World::paper(), n);
        }
    }  // namespace

    void bindPaperCost(py::module_ &m)
    {
        py::class_<uav::PaperCost, optim::Problem, CostPtr>(
            m, "PaperCost",
            "The paper's UAV cost (Exp1 of arXiv 2503.02700 as its MATLAB code computes it) as a problem: per UAV "
            "3n variables r_1..r_n, psi_1..psi_n, phi_1..phi_n (n = world.waypoints); cost = w1 J1 + w2 J2 + w3 J3 + "
            "w4 J4 summed over the UAVs. Call it on one vector (d,) or a batch (n, d). C++ throughout: an optimizer "
            "runs on it at C++ speed.")
            .def(py::init(&makeCost), py::arg("world") = nullptr, py::arg("uavs") = 0,
                 "world: a World (default World.paper()); uavs: 1..50, 0 = the world's (5 for the paper).")
            .def_property_readonly("uavs", &uav::PaperCost::uavs)
            .def_property_readonly("waypoints", &uav::PaperCost::waypoints)
            .def_property_readonly("block_size", &uav::PaperCost::blockSize, "Variables per UAV (3 waypoints).")
            .def_property_readonly("world",
                                   [](const uav::PaperCost &c) { return std::make_shared<uav::World>(c.world()); })
            .def_property(
                "kernel", [](const uav::PaperCost &c) { return std::string(uav::toString(c.kernel())); },
                [](uav::PaperCost &c, const std::string &k) { c.setKernel(kernelNamed(k)); },
                "'scalar', 'avx2' or 'avx512' (default: the widest this CPU offers).")
            .def_static(
                "kernels",
                []
                {
                    std::vector<std::string> v;
                    for (auto k :
                         {uav::PaperCostKernel::Scalar, uav::PaperCostKernel::Avx2, uav::PaperCostKernel::Avx512})
                        if (uav::PaperCost::kernelAvailable(k))
                            v.emplace_back(uav::toString(k));
                    return v;
                },
                "The kernels this CPU and build offer.")
            .def("evaluate", &evaluate, py::arg("x"),
                 "J1..J4, cost and collisions summed over the UAVs: floats for one vector (d,), arrays for a batch "
                 "(n, d).")
            .def("evaluate_uavs", &evaluateUavs, py::arg("x"), "The terms of each UAV of one vector (arrays).")
            .def("decode", &decode, py::arg("x"),
                 "The decoded paths (start, waypoints, goal) of one vector: shape (uavs, waypoints + 2, 4), columns "
                 "x, y, z above the terrain, absolute z.");
    }
}  // namespace ompl_mcoa::python
