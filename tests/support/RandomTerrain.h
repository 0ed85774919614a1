#pragma once
/// \file RandomTerrain.h
/// \brief A rough test terrain: independent uniform heights on a grid, so that neighbouring
/// cells differ sharply (ridges and saddles everywhere), from a fixed seed.

#include <cstddef>
#include <random>
#include <vector>

#include "ompl_mcoa/worlds/uav/Terrain.h"

namespace ompl_mcoa::test
{
    /// rows x cols heights uniform in [lo, hi] from seed, grid point (0, 0) at (x0, y0),
    /// spacing dx, dy.
    inline worlds::uav::Terrain randomTerrain(std::size_t rows, std::size_t cols, double lo, double hi, double x0,
                                              double y0, double dx, double dy, unsigned seed)
    {
        std::mt19937_64 rng(seed);
        std::uniform_real_distribution<double> H(lo, hi);
        std::vector<double> h(rows * cols);
        for (auto &v : h)
            v = H(rng);
        return worlds::uav::Terrain(rows, cols, std::move(h), x0, y0, dx, dy);
    }
}  // namespace ompl_mcoa::test
