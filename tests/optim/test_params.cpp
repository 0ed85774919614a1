// The optimizer core's parameters: strict parsing, ranges, and messages that name the parameter,
// the value and the accepted range, for every parameter of every optimizer.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "ompl_mcoa/optim/Params.h"
#include "ompl_mcoa/optim/Registry.h"

using namespace ompl_mcoa::optim;

namespace
{
    std::string refusal(ParamSet &ps, const std::string &name, const std::string &value)
    {
        try
        {
            ps.set(name, value);
        }
        catch (const std::invalid_argument &e)
        {
            return e.what();
        }
        return "";
    }
}  // namespace

TEST(Params, StrictParsers)
{
    EXPECT_EQ(parseUnsigned("n", " 42 "), 42u);
    EXPECT_EQ(parseUnsigned("n", "18446744073709551615"), std::numeric_limits<std::uint64_t>::max());
    for (const char *bad : {"-1", "+1", "1.0", "1e3", "0x10", "12abc", "", " ", "18446744073709551616", "1 2"})
        EXPECT_THROW(parseUnsigned("n", bad), std::invalid_argument) << bad;
    EXPECT_EQ(parseDouble("x", "-2.5e-3"), -2.5e-3);
    EXPECT_EQ(parseDouble("x", "+.5"), 0.5);
    for (const char *bad : {"nan", "inf", "-inf", "infinity", "1e999", "0x1p3", "1,5", "1.5x", "", "--1"})
        EXPECT_THROW(parseDouble("x", bad), std::invalid_argument) << bad;
    try
    {
        parseUnsigned("n", "-1", 1, 9);
        FAIL();
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_EQ(std::string(e.what()), "n: '-1' is not a non-negative integer; accepted range [1, 9]");
    }
    try
    {
        parseDouble("x", "3", 0, 2);
        FAIL();
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_EQ(std::string(e.what()), "x: '3' is outside the accepted range [0, 2]");
    }
    EXPECT_EQ(realRange(0, 2), "0.:0.02:2.");
    EXPECT_EQ(realRange(1e-12, 1e12), "1.e-12:1.e+10:1.e+12");
    EXPECT_EQ(unsignedRange(1, 64), "1:1:64");
    // Control bytes and long garbage are not echoed verbatim.
    try
    {
        parseUnsigned("n", std::string("\x1b[2J") + std::string(200, '9') + "x");
        FAIL();
    }
    catch (const std::invalid_argument &e)
    {
        const std::string m = e.what();
        EXPECT_EQ(m.find('\x1b'), std::string::npos);
        EXPECT_NE(m.find("\\x1b"), std::string::npos);
        EXPECT_LT(m.size(), 160u);
    }
}

TEST(Params, StrictParsingAndRangesForEveryParameterOfEveryAlgorithm)
{
    std::size_t checked = 0;
    for (const auto &info : listAlgorithms())
    {
        auto a = createAlgorithm(info.name);
        ParamSet &ps = a->params();
        for (const Param &p : std::vector<Param>(ps.all()))
        {
            const std::string where = info.name + " " + p.name;
            ASSERT_FALSE(p.range.empty()) << where;
            const std::string old = ps.get(p.name);
            const auto c1 = p.range.find(':'), c2 = p.range.rfind(':');
            if (c1 == std::string::npos)
            {
                const std::string m = refusal(ps, p.name, "no-such-value");
                EXPECT_NE(m.find("parameter '" + p.name + "'"), std::string::npos) << m;
                EXPECT_TRUE(m.find("not one of") != std::string::npos || m.find("accepted:") != std::string::npos) << m;
            }
            else
            {
                const std::string lo = p.range.substr(0, c1), hi = p.range.substr(c2 + 1);
                EXPECT_EQ(refusal(ps, p.name, lo), "") << where << "=" << lo;
                EXPECT_EQ(refusal(ps, p.name, hi), "") << where << "=" << hi;
                for (const char *bad : {"nan", "inf", "abc", "", "1x"})
                {
                    const std::string m = refusal(ps, p.name, bad);
                    EXPECT_NE(m.find("parameter '" + p.name + "'"), std::string::npos) << where << " " << m;
                    EXPECT_NE(m.find("accepted range ["), std::string::npos) << where << " " << m;
                }
                const bool real = p.range.find('.') != std::string::npos;
                const double l = std::stod(lo), h = std::stod(hi);
                if (real)
                {
                    EXPECT_NE(refusal(ps, p.name, formatReal(h + 1e-6 * std::max(1.0, h - l))), "") << where;
                    EXPECT_NE(refusal(ps, p.name, formatReal(l - 1e-6 * std::max(1.0, h - l))), "") << where;
                }
                else
                {
                    EXPECT_NE(refusal(ps, p.name, "-1"), "") << where;
                    if (l > 0)
                    {
                        EXPECT_NE(refusal(ps, p.name, std::to_string(static_cast<std::uint64_t>(l) - 1)), "") << where;
                    }
                }
            }
            EXPECT_EQ(refusal(ps, p.name, old), "") << where << "=" << old;
            EXPECT_EQ(ps.get(p.name), old) << where;
            ++checked;
        }
    }
    EXPECT_GT(checked, 60u);
    auto mcoa = createAlgorithm("MCOA");
    EXPECT_NE(refusal(mcoa->params(), "no_such", "1").find("unknown parameter 'no_such' (known: population_size"),
              std::string::npos);
}
