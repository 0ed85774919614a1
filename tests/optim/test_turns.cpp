// Tests of the turn functions (Turns.h): sin and cos of 2 pi u against an exactly reduced
// long-double reference, their known values, and the foraging row against the single values.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ompl_mcoa/optim/Rng.h"
#include "ompl_mcoa/optim/Turns.h"

using namespace ompl_mcoa::optim;

namespace
{
    /// sin(2 pi u + q pi / 2) in long double: u's nearest quarter turn k taken off exactly, so
    /// the reference is accurate near the zeros too (a long double 2 pi u is not).
    long double exactSin(double u, int q)
    {
        const double k = std::nearbyint(4.0 * u);
        const long double x = 6.283185307179586476925286766559L * static_cast<long double>(u - 0.25 * k);
        const int quadrant = (static_cast<int>(k) + q) & 3;
        const long double v = (quadrant & 1) != 0 ? cosl(x) : sinl(x);
        return (quadrant & 2) != 0 ? -v : v;
    }

    /// |v - ref| in units of the last place of ref rounded to double.
    double ulpsOff(double v, long double ref)
    {
        const double r = std::fabs(static_cast<double>(ref));
        return static_cast<double>(fabsl(static_cast<long double>(v) - ref) / (std::nextafter(r, INFINITY) - r));
    }
}  // namespace

TEST(Turns, WithinTwoUlpOfTheExactValue)
{
    // Random turns, and turns within 1e-12 of every 64th of a turn (the quadrant boundaries
    // and the ends of the polynomials' interval among them).
    Rng rng(5);
    double worstSin = 0, worstCos = 0;
    for (int i = 0; i < 600000; ++i)
    {
        double u = rng.uniform();
        if (i % 2 == 0)
            u = std::fabs(std::nearbyint(u * 64) / 64 + (rng.uniform() - 0.5) * 1e-12);
        if (u >= 1.0)
            continue;
        worstSin = std::max(worstSin, ulpsOff(sinOfTurn(u), exactSin(u, 0)));
        worstCos = std::max(worstCos, ulpsOff(cosOfTurn(u), exactSin(u, 1)));
    }
    EXPECT_LE(worstSin, 2.0);
    EXPECT_LE(worstCos, 2.0);
}

TEST(Turns, KnownValues)
{
    const double quarters[] = {0.0, 0.25, 0.5, 0.75};
    const double sines[] = {0.0, 1.0, 0.0, -1.0}, cosines[] = {1.0, 0.0, -1.0, 0.0};
    for (int k = 0; k < 4; ++k)
    {
        EXPECT_EQ(sinOfTurn(quarters[k]), sines[k]) << quarters[k];
        EXPECT_EQ(cosOfTurn(quarters[k]), cosines[k]) << quarters[k];
    }
    EXPECT_NEAR(sinOfTurn(1.0 / 12), 0.5, 1e-16);
    EXPECT_NEAR(cosOfTurn(1.0 / 6), 0.5, 1e-16);
    EXPECT_NEAR(sinOfTurn(0.125), std::sqrt(0.5), 2e-16);
    EXPECT_NEAR(cosOfTurn(0.875), std::sqrt(0.5), 2e-16);
    // The last draw below 1: just short of a whole turn.
    const double last = 1.0 - 0x1.0p-53;
    EXPECT_LT(sinOfTurn(last), 0.0);
    EXPECT_NEAR(sinOfTurn(last), -6.283185307179586 * 0x1.0p-53, 1e-30);
    EXPECT_EQ(cosOfTurn(last), 1.0);
}

TEST(Turns, ForagingRowIsTheSingleValuesBitForBit)
{
    // Every length from 0 to 70 (the vector loops' bodies and tails), against the scalar
    // functions bit for bit, and against glibc's within the distance of their arguments.
    Rng rng(9);
    for (std::size_t n = 0; n <= 70; ++n)
    {
        std::vector<double> u(2 * n), out(n + 1, 7.0);
        rng.uniform(u.data(), u.size());
        cosMinusSinOfTurns(u.data(), n, out.data());
        for (std::size_t j = 0; j < n; ++j)
        {
            ASSERT_EQ(out[j], cosOfTurn(u[2 * j]) - sinOfTurn(u[2 * j + 1])) << "n " << n << ", j " << j;
            ASSERT_NEAR(out[j], std::cos(2 * M_PI * u[2 * j]) - std::sin(2 * M_PI * u[2 * j + 1]), 4e-15);
        }
        EXPECT_EQ(out[n], 7.0) << "wrote past n = " << n;
    }
}
