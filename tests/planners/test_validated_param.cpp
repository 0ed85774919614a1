// ValidatedParam: strict parsing and range checks of OMPL planner parameters, messages that name
// the parameter, the value and the accepted range, and a range suggestion equal to what is accepted.
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <ompl/util/Console.h>

#include "TestWorlds.h"
#include "ompl_mcoa/planners/MCOA.h"
#include "ompl_mcoa/planners/MetaheuristicPlanner.h"
#include "ompl_mcoa/planners/ValidatedParam.h"

namespace ob = ompl::base;

namespace
{
    /// Captures OMPL's log messages while alive.
    class CaptureLog : public ompl::msg::OutputHandler
    {
    public:
        CaptureLog() : previous_(ompl::msg::getOutputHandler())
        {
            ompl::msg::useOutputHandler(this);
        }
        ~CaptureLog() override
        {
            ompl::msg::useOutputHandler(previous_);
        }
        void log(const std::string &text, ompl::msg::LogLevel level, const char *, int) override
        {
            if (level == ompl::msg::LOG_ERROR)
                errors.push_back(text);
        }
        std::vector<std::string> errors;

    private:
        ompl::msg::OutputHandler *previous_;
    };

    struct Owner
    {
        void setCount(unsigned int n)
        {
            count = n;
        }
        unsigned int getCount() const
        {
            return count;
        }
        void setRate(double r)
        {
            rate = r;
        }
        double getRate() const
        {
            return rate;
        }
        void setOn(bool b)
        {
            on = b;
        }
        bool getOn() const
        {
            return on;
        }
        void setMode(const std::string &m)
        {
            if (m != "a" && m != "b")
                throw std::invalid_argument("mode must be a or b");
            mode = m;
        }
        std::string getMode() const
        {
            return mode;
        }
        void setOdd(unsigned int n)
        {
            if (n % 2 == 0)
                throw std::invalid_argument("parameter 'odd': must be odd");
            odd = n;
        }
        unsigned int getOdd() const
        {
            return odd;
        }
        unsigned int count{7}, odd{1};
        double rate{0.5};
        bool on{false};
        std::string mode{"a"};
    };

    std::shared_ptr<ompl_mcoa::MCOA> mcoa()
    {
        static auto ss = testworlds::free({1, 1}, {9, 9});
        return std::make_shared<ompl_mcoa::MCOA>(ss->getSpaceInformation());
    }
}  // namespace

TEST(ValidatedParam, UnsignedRefusesSignsGarbageAndOutOfRangeAndKeepsTheOldValue)
{
    Owner o;
    ob::ParamSet ps;
    ps.add(ompl_mcoa::makeValidatedParam("count", &o, &Owner::setCount, &Owner::getCount, 1, 100));
    EXPECT_EQ(ps["count"].getRangeSuggestion(), "1:1:100");
    EXPECT_TRUE(ps.setParam("count", "42"));
    EXPECT_EQ(o.count, 42u);
    EXPECT_TRUE(ps.setParam("count", " 100 "));
    EXPECT_EQ(o.count, 100u);
    for (const char *bad : {"-5", "-1", "+3", "0", "101", "4294967297", "18446744073709551616", "12abc", "1e2", "0x10",
                            "", " ", "3.0", "nan", "inf", "1 2"})
    {
        CaptureLog log;
        EXPECT_FALSE(ps.setParam("count", bad)) << bad;
        EXPECT_EQ(o.count, 100u) << bad;
        ASSERT_EQ(log.errors.size(), 1u) << bad;
        EXPECT_NE(log.errors[0].find("parameter 'count'"), std::string::npos) << log.errors[0];
        EXPECT_NE(log.errors[0].find("'" + std::string(bad) + "'"), std::string::npos) << log.errors[0];
        EXPECT_NE(log.errors[0].find("accepted range [1, 100]"), std::string::npos) << log.errors[0];
    }
    std::string v;
    ASSERT_TRUE(ps.getParam("count", v));
    EXPECT_EQ(v, "100");
}

TEST(ValidatedParam, RealRefusesNanInfinityAndOutOfRange)
{
    Owner o;
    ob::ParamSet ps;
    ps.add(ompl_mcoa::makeValidatedParam("rate", &o, &Owner::setRate, &Owner::getRate, 0.0, 2.0));
    // Reals carry a '.', which is how OMPL's tools tell them from integer ranges.
    EXPECT_EQ(ps["rate"].getRangeSuggestion(), "0.:0.02:2.");
    EXPECT_TRUE(ps.setParam("rate", "1.25"));
    EXPECT_EQ(o.rate, 1.25);
    EXPECT_TRUE(ps.setParam("rate", "2e0"));
    EXPECT_EQ(o.rate, 2.0);
    EXPECT_TRUE(ps.setParam("rate", "+0.5"));
    for (const char *bad :
         {"nan", "NaN", "inf", "-inf", "infinity", "1e999", "-0.001", "2.0000001", "0x1p0", "1,5", "1.5.", "abc", ""})
    {
        CaptureLog log;
        EXPECT_FALSE(ps.setParam("rate", bad)) << bad;
        EXPECT_EQ(o.rate, 0.5) << bad;
        ASSERT_EQ(log.errors.size(), 1u) << bad;
        EXPECT_NE(log.errors[0].find("parameter 'rate'"), std::string::npos) << log.errors[0];
        EXPECT_NE(log.errors[0].find("accepted range [0, 2]"), std::string::npos) << log.errors[0];
    }
    std::string v;
    ps.getParam("rate", v);
    EXPECT_EQ(v, "0.5");
}

TEST(ValidatedParam, BoolChoiceAndSetterRefusals)
{
    Owner o;
    ob::ParamSet ps;
    ps.add(ompl_mcoa::makeValidatedParam("on", &o, &Owner::setOn, &Owner::getOn));
    ps.add(ompl_mcoa::makeValidatedParam("mode", &o, &Owner::setMode, &Owner::getMode, {"a", "b"}));
    ps.add(ompl_mcoa::makeValidatedParam("odd", &o, &Owner::setOdd, &Owner::getOdd, 1, 99));
    EXPECT_EQ(ps["on"].getRangeSuggestion(), "0,1");
    EXPECT_EQ(ps["mode"].getRangeSuggestion(), "a,b");
    EXPECT_TRUE(ps.setParam("on", "Yes"));
    EXPECT_TRUE(o.on);
    EXPECT_FALSE(ps.setParam("on", "2"));
    EXPECT_TRUE(o.on);
    EXPECT_TRUE(ps.setParam("mode", "b"));
    {
        CaptureLog log;
        EXPECT_FALSE(ps.setParam("mode", "c"));
        ASSERT_EQ(log.errors.size(), 1u);
        // The setter's message lacks the accepted values: the suggestion is appended.
        EXPECT_EQ(log.errors[0], "mode must be a or b (accepted: a,b)");
    }
    EXPECT_EQ(o.mode, "b");
    EXPECT_FALSE(ps.setParam("odd", "4"));  // in range, refused by the setter
    EXPECT_EQ(o.odd, 1u);
    EXPECT_TRUE(ps.setParam("odd", "5"));
    EXPECT_EQ(o.odd, 5u);
}

TEST(ValidatedParam, WideTypesKeepTheirFullRange)
{
    struct Wide
    {
        void set(unsigned long v)
        {
            value = v;
        }
        unsigned long get() const
        {
            return value;
        }
        unsigned long value{0};
    } w;
    auto p =
        ompl_mcoa::makeValidatedParam("seed", &w, &Wide::set, &Wide::get, 0, std::numeric_limits<unsigned long>::max());
    EXPECT_TRUE(p->setValue("18446744073709551615"));
    EXPECT_EQ(w.value, std::numeric_limits<unsigned long>::max());
    EXPECT_FALSE(p->setValue("18446744073709551616"));
    EXPECT_FALSE(p->setValue("-1"));  // std::stoul would give 2^64 - 1
    EXPECT_NE(p->lastError().find("not a non-negative integer"), std::string::npos);
    EXPECT_EQ(w.value, std::numeric_limits<unsigned long>::max());
}

// The cases of issue 12 through the planner's ParamSet (what --param and Planner Arena use).
TEST(ValidatedParam, PlannerRefusesTheIssuesValues)
{
    auto p = mcoa();
    const unsigned pop = p->getPopulationSize(), k = p->getWaypoints();
    struct Case
    {
        const char *name, *value, *range;
    };
    for (const Case &c :
         {Case{"population_size", "-5", "[2, 100000]"}, Case{"population_size", "99999999", "[2, 100000]"},
          Case{"population_size", "1", "[2, 100000]"}, Case{"population_size", "0", "[2, 100000]"},
          Case{"waypoints", "-2", "[1, 1000]"}, Case{"waypoints", "100000", "[1, 1000]"},
          Case{"seed", "-1", "[0, 18446744073709551615]"}, Case{"threads", "0", "[1, 256]"},
          Case{"iterations", "0", "[1, 100000000]"}, Case{"warm_start_time", "nan", "[0, 3600]"},
          Case{"warm_start_time", "-1", "[0, 3600]"}, Case{"warm_start_runs", "-1", "[1, 1000]"},
          Case{"max_evaluations", "-1", "[0, 1000000000000]"}, Case{"max_waypoints", "5000", "[0, 1000]"}})
    {
        CaptureLog log;
        EXPECT_FALSE(p->params().setParam(c.name, c.value)) << c.name << "=" << c.value;
        ASSERT_EQ(log.errors.size(), 1u) << c.name << "=" << c.value;
        const std::string &m = log.errors[0];
        EXPECT_NE(m.find(std::string("parameter '") + c.name + "'"), std::string::npos) << m;
        EXPECT_NE(m.find(std::string("'") + c.value + "'"), std::string::npos) << m;
        EXPECT_NE(m.find(std::string("accepted range ") + c.range), std::string::npos) << m;
    }
    EXPECT_EQ(p->getPopulationSize(), pop);
    EXPECT_EQ(p->getWaypoints(), k);
    EXPECT_EQ(p->getSeed(), 0u);
    // The optimizer's own parameters, forwarded: the optimizer's parser and range decide.
    CaptureLog log;
    EXPECT_FALSE(p->params().setParam("centroid", "2"));
    EXPECT_FALSE(p->params().setParam("opposition", "-1"));
    ASSERT_EQ(log.errors.size(), 2u);
    EXPECT_NE(log.errors[0].find("parameter 'centroid'"), std::string::npos) << log.errors[0];
    EXPECT_NE(log.errors[1].find("not one of every,init,off"), std::string::npos) << log.errors[1];
}

TEST(ValidatedParam, ForwardedRealParametersOfEveryOptimizerRefuseNanAndOutOfRange)
{
    auto ss = testworlds::free({1, 1}, {9, 9});
    auto p = std::make_shared<ompl_mcoa::MetaheuristicPlanner>(ss->getSpaceInformation(), "DE");
    const std::string before = p->optimizer().params().get("F");
    for (const char *bad : {"nan", "inf", "-1", "2.5", "1x", ""})
    {
        CaptureLog log;
        EXPECT_FALSE(p->params().setParam("F", bad)) << bad;
        ASSERT_EQ(log.errors.size(), 1u);
        EXPECT_NE(log.errors[0].find("parameter 'F'"), std::string::npos) << log.errors[0];
        EXPECT_NE(log.errors[0].find("accepted range [0, 2]"), std::string::npos) << log.errors[0];
    }
    EXPECT_EQ(p->optimizer().params().get("F"), before);
    EXPECT_TRUE(p->params().setParam("F", "0.7"));
    EXPECT_EQ(p->optimizer().params().get("F"), "0.7");
}

// What Planner Arena and getParams() suggest is exactly what setParam accepts: both ends of
// every numeric range are accepted, one step beyond either end is refused.
TEST(ValidatedParam, RangeSuggestionIsTheAcceptedRangeForEveryPlannerParameter)
{
    for (const std::string optimizer : {"MCOA", "DE", "GWO", "PSO", "CPO", "HEOA"})
    {
        auto ss = testworlds::free({1, 1}, {9, 9});
        auto p = std::make_shared<ompl_mcoa::MetaheuristicPlanner>(ss->getSpaceInformation(), optimizer);
        std::size_t checked = 0;
        for (const auto &kv : p->params().getParams())
        {
            const std::string &name = kv.first;
            const std::string range = kv.second->getRangeSuggestion();
            ASSERT_FALSE(range.empty()) << optimizer << " " << name << " has no range suggestion";
            std::string old = kv.second->getValue();
            const auto c1 = range.find(':'), c2 = range.rfind(':');
            if (c1 == std::string::npos)
            {
                // "a,b,c": every choice accepted, something else refused
                std::size_t start = 0;
                while (start <= range.size())
                {
                    const auto comma = std::min(range.find(',', start), range.size());
                    const std::string choice = range.substr(start, comma - start);
                    EXPECT_TRUE(p->params().setParam(name, choice)) << optimizer << " " << name << "=" << choice;
                    start = comma + 1;
                }
                EXPECT_FALSE(p->params().setParam(name, "no-such-choice")) << optimizer << " " << name;
            }
            else
            {
                const std::string lo = range.substr(0, c1), hi = range.substr(c2 + 1);
                EXPECT_TRUE(p->params().setParam(name, lo)) << optimizer << " " << name << "=" << lo;
                EXPECT_TRUE(p->params().setParam(name, hi)) << optimizer << " " << name << "=" << hi;
                if (range.find('.') == std::string::npos)
                {
                    const auto l = std::stoull(lo), h = std::stoull(hi);
                    if (l > 0)
                    {
                        EXPECT_FALSE(p->params().setParam(name, std::to_string(l - 1))) << optimizer << " " << name;
                    }
                    if (h < std::numeric_limits<unsigned long long>::max())
                    {
                        EXPECT_FALSE(p->params().setParam(name, std::to_string(h + 1))) << optimizer << " " << name;
                    }
                }
                else
                {
                    const double l = std::stod(lo), h = std::stod(hi);
                    const double eps = 1e-6 * std::max(1.0, h - l);
                    EXPECT_FALSE(p->params().setParam(name, std::to_string(l - eps))) << optimizer << " " << name;
                    EXPECT_FALSE(p->params().setParam(name, std::to_string(h + eps))) << optimizer << " " << name;
                }
            }
            EXPECT_TRUE(p->params().setParam(name, old)) << optimizer << " " << name << "=" << old;
            ++checked;
        }
        EXPECT_GT(checked, 12u) << optimizer;
    }
}
