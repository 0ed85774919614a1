// mcoa_hypercube: the narrow-passage problem of OMPL's HypercubeBenchmark demo (Debian
// ompl-demos, /usr/share/ompl/demos/HypercubeBenchmark.cpp), rewritten for this project, with
// every planner of the project's factory (the MCOA planner, any optimizer of the registry, the
// OMPL planners it knows: PRM, KPIECE1, RRT, RRTConnect, ...) plus the demo's other feasibility
// planners (EST, STRIDE, ...), through ompl::tools::Benchmark. See docs/benchmark.md, "mcoa_hypercube".
//
//   mcoa_hypercube --dimension 6 --runs 3 --time 10 --planners MCOA,PRM,KPIECE1,RRT,RRTConnect
//                  --seed 1 --out results/hypercube_6.log
//
// The problem, as the demo states it: the unit hypercube [0,1]^n; a state is valid when it lies
// in a corridor of width w = 0.1 along a chain of n edges from the origin corner (0,...,0) to the
// opposite corner (1,...,1): there is an axis k such that every coordinate before k is within w
// of 1 and every coordinate after k is within w of 0 (coordinate k itself is free). The start is
// the origin corner, the goal the opposite one; motions are checked every 0.001 of the space's
// extent (setStateValidityCheckingResolution(0.001)), and planners with a "range" parameter get
// range w / 2, as in the demo. The free volume is n * w^(n-1): 6e-5 of the cube in 6-D.
//
// Departure from the demo, decided here: the problem definition gets an explicit objective, path
// length with an infinite cost threshold (any exact solution satisfies it). The demo sets none,
// and then each planner picks its own default; the MetaheuristicPlanner writes its default (path
// length, threshold 0) into the shared problem definition, after which PRM would optimise until
// the time limit instead of stopping at its first path, so the results would depend on the
// planners' order. With the explicit objective every planner solves the same feasibility problem
// and may stop at its first exact path.
//
// Per run the log adds: run index, seed, "first exact solution time" (the first intermediate
// solution the planner reports, else the run's time when it returned an exact path: planners
// that report none stop at their first path here) and "gave up early" (returned before the time
// limit without an exact solution). The table printed at the end summarises them per planner.
#include <boost/program_options.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/geometric/planners/stride/STRIDE.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "ompl_mcoa/optim/Strings.h"
#include "ompl_mcoa/planners/OmplPlanners.h"
#include "ompl_mcoa/planners/PlannerFactory.h"
#include "ompl_mcoa/programs/BenchmarkLog.h"
#include "ompl_mcoa/programs/Cli.h"
#include "ompl_mcoa/programs/CommandLine.h"
#include "ompl_mcoa/programs/PlannerSpec.h"
#include "ompl_mcoa/programs/RunRecord.h"

namespace po = boost::program_options;
namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace fs = std::filesystem;

namespace
{
    namespace pr = ompl_mcoa::programs;
    constexpr int kExitOk = pr::kExitOk;
    constexpr int kExitFailure = pr::kExitNoSolution;
    constexpr int kExitBadInput = pr::kExitBadInput;
    constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

    constexpr unsigned kMinDimension = 2, kMaxDimension = 32;
    constexpr unsigned kMaxRuns = 100000;
    using pr::kMaxSeconds;
    using pr::kMaxSeed;                    // ompl::RNG takes 32 bits; 0 is "unseeded"
    constexpr double kResolution = 0.001;  // the demo's state validity checking resolution

    /// Bad input: the message names the option and its accepted range; exit code 2.
    using pr::BadInput;
    using pr::buildDatabase;
    using pr::DatabaseResult;
    using pr::saveBenchmarkLog;

    /// The corridor of the demo. With p the number of leading coordinates >= 1 - w and q the
    /// number of trailing coordinates <= w, an axis k with [0, k) near 1 and (k, n) near 0 exists
    /// exactly when p + q >= n - 1 (k may be any of n-1-q .. p). Bounds are left to the state
    /// space, as in the demo (samples and straight motions between them stay in the cube).
    class CorridorValidityChecker : public ob::StateValidityChecker
    {
    public:
        CorridorValidityChecker(const ob::SpaceInformationPtr &si, unsigned n, double width)
          : ob::StateValidityChecker(si), n_(n), width_(width)
        {
        }

        bool isValid(const ob::State *state) const override
        {
            const double *x = state->as<ob::RealVectorStateSpace::StateType>()->values;
            unsigned p = 0, q = 0;
            while (p < n_ && x[p] >= 1.0 - width_)
                ++p;
            while (q < n_ && x[n_ - 1 - q] <= width_)
                ++q;
            return p + q + 1 >= n_;
        }

    private:
        unsigned n_;
        double width_;
    };

    using pr::splitList;

    /// A REAL of the log (and the figures printed): "%.10g", nan, inf.
    std::string num(double v)
    {
        return pr::logNumber(v);
    }

    // Options through the programs library's strict conversions (programs/Cli.h).
    using pr::parseInteger;

    /// A finite real in (lo, hi]; otherwise BadInput naming the option and the range.
    double parseReal(const std::string &option, const std::string &text, double lo, double hi)
    {
        return pr::parseReal(option, text, lo, hi, true);
    }

    /// OMPL's feasibility planners of the demo's family that the project's factory does not list
    /// (it has PRM, KPIECE1, BKPIECE1, RRT, RRTConnect): the demo's STRIDE and EST, and relatives.
    /// The factory's planner wins should it gain one of these names. Matched case-insensitively.
    struct ExtraPlanner
    {
        const char *name;
        std::function<ob::PlannerPtr(const ob::SpaceInformationPtr &)> make;
    };

    template <class P>
    ExtraPlanner extra(const char *name)
    {
        return {name, [](const ob::SpaceInformationPtr &si) { return std::make_shared<P>(si); }};
    }

    const std::vector<ExtraPlanner> &extraPlanners()
    {
        static const std::vector<ExtraPlanner> t = {
            // The projection planners with the factory's safe projection (OmplPlanners.h): in
            // 2-D OMPL's default one aborts.
            extra<og::LazyPRM>("LazyPRM"),
            extra<ompl_mcoa::WithSafeProjection<og::LBKPIECE1>>("LBKPIECE1"),
            extra<og::EST>("EST"),
            extra<og::BiEST>("BiEST"),
            extra<ompl_mcoa::WithSafeProjection<og::SBL>>("SBL"),
            extra<ompl_mcoa::WithSafeProjection<og::STRIDE>>("STRIDE"),
        };
        return t;
    }

    std::string validPlannerNames()
    {
        std::string valid;
        for (const auto &p : ompl_mcoa::listPlanners())
            valid += (valid.empty() ? "" : ", ") + p.name;
        for (const auto &e : extraPlanners())
            if (ompl_mcoa::canonicalPlannerName(e.name).empty())
                valid += std::string(", ") + e.name;
        return valid;
    }

    /// A planner of the command line, NAME or NAME/param=value/... (programs/PlannerSpec.h's
    /// syntax), whose name is the factory's or one of extraPlanners().
    pr::PlannerSpec parseSpec(const std::string &text)
    {
        pr::PlannerSpec s;
        try
        {
            s = pr::splitPlannerSpec(text);
        }
        catch (const BadInput &e)
        {
            throw BadInput(std::string("--planners: ") + e.what());
        }
        const std::string written = s.name;
        s.name = ompl_mcoa::canonicalPlannerName(written);
        for (const auto &e : extraPlanners())
            if (s.name.empty() && ompl_mcoa::optim::toLower(e.name) == ompl_mcoa::optim::toLower(written))
                s.name = e.name;
        if (s.name.empty())
            throw BadInput("--planners: unknown planner '" + written + "'; valid names: " + validPlannerNames());
        return s;
    }

    ob::PlannerPtr makeAnyPlanner(const pr::PlannerSpec &spec, const ob::SpaceInformationPtr &si)
    {
        if (!ompl_mcoa::canonicalPlannerName(spec.name).empty())
            return ompl_mcoa::makePlanner(spec.name, si);
        for (const auto &e : extraPlanners())
            if (e.name == spec.name)
                return e.make(si);
        throw std::logic_error("planner '" + spec.name + "' is in no table");
    }

    /// What the table needs of one run.
    struct RunRecord
    {
        bool exact{false}, approximate{false}, early{false};
        double time{kNaN}, firstExact{kNaN};
    };

    void printTable(std::ostream &os, const std::vector<std::string> &labels,
                    const std::map<std::string, std::vector<RunRecord>> &records)
    {
        std::size_t width = 12;
        for (const auto &label : labels)
            width = std::max(width, label.size() + 1);
        auto pad = [width](const std::string &text) { return text + std::string(width - text.size(), ' '); };
        char line[128];
        std::snprintf(line, sizeof line, "%8s %8s %8s %14s %18s\n", "exact", "approx", "early", "mean time [s]",
                      "mean 1st exact [s]");
        os << pad("planner") << line;
        for (const auto &label : labels)
        {
            const auto it = records.find(label);
            if (it == records.end())
                continue;
            const auto &runs = it->second;
            std::size_t exact = 0, approx = 0, early = 0, firstCount = 0;
            double time = 0, first = 0;
            for (const auto &r : runs)
            {
                exact += r.exact;
                approx += r.approximate;
                early += r.early;
                time += r.time;
                if (r.exact && std::isfinite(r.firstExact))
                {
                    first += r.firstExact;
                    ++firstCount;
                }
            }
            const std::string n = "/" + std::to_string(runs.size());
            char firstText[32] = "-";
            if (firstCount > 0)
                std::snprintf(firstText, sizeof firstText, "%.3f", first / static_cast<double>(firstCount));
            std::snprintf(line, sizeof line, "%8s %8s %8s %14.3f %18s\n", (std::to_string(exact) + n).c_str(),
                          (std::to_string(approx) + n).c_str(), (std::to_string(early) + n).c_str(),
                          time / static_cast<double>(runs.size()), firstText);
            os << pad(label) << line;
        }
    }

    /// The options as written (converted by readRequest()).
    struct OptionText
    {
        std::string dimensionText = "6", runsText = "3", timeText = "10", seedText = "1", widthText = "0.1", rangeText,
                    memoryText = "4096", plannersText = "MCOA,PRM,KPIECE1,RRT,RRTConnect", out;
        bool quiet = false, noDb = false, verbose = false;
    };

    /// The command line, checked.
    struct Request
    {
        unsigned n = 0, runs = 0;
        double maxTime = 0, width = 0, range = 0, memory = 0;
        std::uint64_t seed = 1;
        std::string out;
        std::vector<pr::PlannerSpec> specs;
        std::vector<std::string> labels;
        bool quiet = false, noDb = false, verbose = false;
    };

    po::options_description describeOptions(OptionText &o)
    {
        po::options_description desc("mcoa_hypercube: OMPL's narrow-passage hypercube (HypercubeBenchmark demo) "
                                     "through ompl::tools::Benchmark\nOptions");
        desc.add_options()("help,h", "this help")("list", "list the planners")(
            "dimension", po::value(&o.dimensionText)->default_value("6"), "dimension n of the hypercube, 2..32")(
            "width", po::value(&o.widthText)->default_value("0.1"),
            "corridor width w, in (0, 0.5)")("planners", po::value(&o.plannersText)->default_value(o.plannersText),
                                             "comma-separated planners NAME[/param=value...] (see --list)")(
            "runs", po::value(&o.runsText)->default_value("3"), "runs per planner, 1..100000")(
            "time", po::value(&o.timeText)->default_value("10"), "time limit per run, seconds, (0, 86400]")(
            "seed", po::value(&o.seedText)->default_value("1"), "base seed, 1..4294967295: run r uses seed + r")(
            "range", po::value(&o.rangeText), "\"range\" of the planners that have one (default w / 2, as the demo)")(
            "memory", po::value(&o.memoryText)->default_value("4096"), "memory limit per run, MB")(
            "out", po::value(&o.out), "log file (default hypercube_N.log); the database is written beside it (.db)")(
            "no-db", po::bool_switch(&o.noDb), "do not call ompl_benchmark_statistics")(
            "verbose,v", po::bool_switch(&o.verbose),
            "OMPL's informational messages (default: warnings only); during the runs Benchmark writes them to "
            "ompl_HOST_DATE.console in the working directory")("quiet,q", po::bool_switch(&o.quiet),
                                                               "no progress display");
        return desc;
    }

    void printPlannerList()
    {
        for (const auto &p : ompl_mcoa::listPlanners())
            std::cout << p.name << (p.metaheuristic ? " [metaheuristic]" : "") << ": " << p.description << "\n";
        for (const auto &e : extraPlanners())
            if (ompl_mcoa::canonicalPlannerName(e.name).empty())
                std::cout << e.name << ": OMPL " << e.name << " (feasibility planner of the demo's family)\n";
    }

    /// --planners: the specs and their labels, each label once.
    void readPlanners(const std::string &plannersText, Request &rq)
    {
        for (const auto &text : splitList(plannersText, ','))
        {
            rq.specs.push_back(parseSpec(text));
            if (std::find(rq.labels.begin(), rq.labels.end(), rq.specs.back().label()) != rq.labels.end())
                throw BadInput("--planners: '" + rq.specs.back().label() + "' is listed twice");
            rq.labels.push_back(rq.specs.back().label());
        }
        if (rq.specs.empty())
            throw BadInput("--planners: names no planner; valid names: " + validPlannerNames());
    }

    /// Converts the options' text (Cli.h's strict parsers). Throws BadInput.
    Request readRequest(const OptionText &o)
    {
        Request rq;
        rq.n = static_cast<unsigned>(parseInteger("--dimension", o.dimensionText, kMinDimension, kMaxDimension));
        rq.runs = static_cast<unsigned>(parseInteger("--runs", o.runsText, 1, kMaxRuns));
        rq.maxTime = parseReal("--time", o.timeText, 0.0, kMaxSeconds);
        rq.seed = parseInteger("--seed", o.seedText, 1, kMaxSeed);
        if (rq.seed + rq.runs - 1 > kMaxSeed)
            throw BadInput("--seed: run r uses seed + r, so --seed + --runs - 1 must be at most " +
                           std::to_string(kMaxSeed));
        rq.width = parseReal("--width", o.widthText, 0.0, 0.5);
        if (rq.width >= 0.5)
            throw BadInput("--width: " + o.widthText + " is outside (0, 0.5) (the corridors of the edges would meet)");
        const double extent = std::sqrt(static_cast<double>(rq.n));
        rq.range = o.rangeText.empty() ? rq.width / 2 : parseReal("--range", o.rangeText, 0.0, extent);
        rq.memory = parseReal("--memory", o.memoryText, 0.0, 1048576.0);
        rq.out = o.out.empty() ? "hypercube_" + std::to_string(rq.n) + ".log" : o.out;
        if (fs::is_directory(rq.out))
            throw BadInput("--out: '" + rq.out + "' is a directory; give the log file's name");
        readPlanners(o.plannersText, rq);
        rq.quiet = o.quiet;
        rq.noDb = o.noDb;
        rq.verbose = o.verbose;
        return rq;
    }

    /// Reads the command line into \p rq; an exit code when the program is done (--help,
    /// --version, --list). Throws BadInput.
    std::optional<int> parseCommandLine(int argc, char **argv, Request &rq)
    {
        OptionText o;
        const po::options_description desc = describeOptions(o);
        po::variables_map vm;
        if (!ompl_mcoa::programs::readCommandLine(argc, argv, desc, vm))
            return kExitOk;
        if (vm.count("list"))
        {
            printPlannerList();
            return kExitOk;
        }
        rq = readRequest(o);
        return std::nullopt;
    }

    /// The demo's problem: the corridor, the two corners, the resolution, and the explicit
    /// feasibility objective (see the file's comment).
    og::SimpleSetupPtr makeCorridorSetup(const Request &rq)
    {
        auto space = std::make_shared<ob::RealVectorStateSpace>(rq.n);
        space->setBounds(0.0, 1.0);
        auto ss = std::make_shared<og::SimpleSetup>(space);
        const auto si = ss->getSpaceInformation();
        ss->setStateValidityChecker(std::make_shared<CorridorValidityChecker>(si, rq.n, rq.width));
        si->setStateValidityCheckingResolution(kResolution);
        ob::ScopedState<> start(space), goal(space);
        for (unsigned i = 0; i < rq.n; ++i)
        {
            start[i] = 0.0;
            goal[i] = 1.0;
        }
        ss->setStartAndGoalStates(start, goal);
        auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
        objective->setCostThreshold(objective->infiniteCost());  // feasibility: any exact path will do
        ss->setOptimizationObjective(objective);
        si->setup();
        return ss;
    }

    /// The experiment's parameters and its planners ("range" w / 2 unless given, then the spec's).
    void addPlanners(ompl::tools::Benchmark &b, const Request &rq, const ob::SpaceInformationPtr &si)
    {
        b.addExperimentParameter("num_dims", "INTEGER", std::to_string(rq.n));
        b.addExperimentParameter("corridor_width", "REAL", num(rq.width));
        b.addExperimentParameter("range", "REAL", num(rq.range));
        b.addExperimentParameter("base_seed", "INTEGER", std::to_string(rq.seed));
        b.addExperimentParameter("objective", "VARCHAR(64)", "path length, any exact path satisfies it");
        for (const auto &spec : rq.specs)
        {
            auto planner = makeAnyPlanner(spec, si);
            if (planner->params().hasParam("range"))
                planner->params().setParam("range", num(rq.range));
            for (const auto &[k, v] : spec.params)
                pr::applyParam(*planner, k, v, "--planners: " + spec.name + ": parameter '" + k + "'");
            planner->setName(spec.label());
            b.addPlanner(planner);
        }
    }

    /// The Benchmark's events: seed each run, time its first exact solution, and record per run
    /// what the table needs (records(), by planner label) and the log's extra properties.
    class RunRecorder
    {
    public:
        RunRecorder(const Request &rq, og::SimpleSetup &ss, ompl::tools::Benchmark &b) : rq_(rq), ss_(ss)
        {
            // Intermediate solutions are exact paths (RRT*, the metaheuristic planners).
            ss.getProblemDefinition()->setIntermediateSolutionCallback(
                [this](const ob::Planner *, const std::vector<const ob::State *> &, const ob::Cost)
                { firstExact_.report(); });
            b.setPlannerSwitchEvent([this](const ob::PlannerPtr &) { runIndex_ = 0; });
            b.setPreRunEvent(
                [this](const ob::PlannerPtr &p)
                {
                    pr::seedRun(*p, rq_.seed + runIndex_);
                    firstExact_.start();
                });
            b.setPostRunEvent([this](const ob::PlannerPtr &p, ompl::tools::Benchmark::RunProperties &run)
                              { postRun(*p, run); });
        }

        const std::map<std::string, std::vector<RunRecord>> &records() const
        {
            return records_;
        }

    private:
        void postRun(const ob::Planner &p, ompl::tools::Benchmark::RunProperties &run)
        {
            const auto pdef = ss_.getProblemDefinition();
            RunRecord r;
            r.exact = pdef->hasExactSolution();
            r.approximate = pdef->hasSolution() && !r.exact;
            const auto t = run.find("time REAL");
            r.time = t != run.end() ? std::stod(t->second) : kNaN;
            const double first = firstExact_.seconds();
            r.firstExact = r.exact ? (std::isnan(first) ? r.time : first) : kNaN;
            // Benchmark stops a run at the limit or a little after; a run that ended before it
            // was ended by the planner itself.
            r.early = !r.exact && r.time < 0.99 * rq_.maxTime;
            run["run index INTEGER"] = std::to_string(runIndex_);
            run["seed INTEGER"] = std::to_string(rq_.seed + runIndex_);
            run["first exact solution time REAL"] = num(r.firstExact);
            run["gave up early BOOLEAN"] = r.early ? "1" : "0";
            records_[p.getName()].push_back(r);
            ++runIndex_;
        }

        const Request &rq_;
        og::SimpleSetup &ss_;
        unsigned runIndex_{0};
        pr::FirstSolutionClock firstExact_;
        std::map<std::string, std::vector<RunRecord>> records_;
    };

    /// The Planner Arena database beside the log (unless --no-db); exit code 1 when the tool failed.
    int writeDatabase(const Request &rq)
    {
        if (rq.noDb)
            return kExitOk;
        const fs::path stem = fs::path(rq.out).replace_extension();
        const std::string db = stem.string() + ".db";
        const DatabaseResult built = buildDatabase(rq.out, db, stem.string() + ".statistics.txt");
        if (built == DatabaseResult::kNoTool)
        {
            std::cout << "ompl_benchmark_statistics is not on PATH (Debian package ompl-demos): no database; the "
                         "log is kept\n";
            return kExitOk;
        }
        if (built == DatabaseResult::kToolFailed)
        {
            std::cerr << "mcoa_hypercube: ompl_benchmark_statistics failed (see " << stem.string()
                      << ".statistics.txt); the log is kept\n";
            return kExitFailure;
        }
        std::cout << "database: " << db << "\n";
        return kExitOk;
    }

    /// Runs the benchmark, writes its log and prints the table.
    void run(const Request &rq)
    {
        ompl::msg::setLogLevel(rq.verbose ? ompl::msg::LOG_INFO : ompl::msg::LOG_WARN);
        // The global seed before any OMPL generator exists, so the log's "random seed" is it.
        ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(rq.seed));
        const og::SimpleSetupPtr ss = makeCorridorSetup(rq);
        ompl::tools::Benchmark b(*ss, "Hypercube");
        addPlanners(b, rq, ss->getSpaceInformation());
        RunRecorder recorder(rq, *ss, b);

        std::cout << "Hypercube " << rq.n << "-D, corridor width " << num(rq.width) << ", range " << num(rq.range)
                  << ", " << rq.runs << " run(s) per planner, " << num(rq.maxTime) << " s limit, seed " << rq.seed
                  << "\n";
        ompl::tools::Benchmark::Request req(rq.maxTime, rq.memory, rq.runs, 0.05, !rq.quiet, rq.verbose, true);
        b.benchmark(req);

        if (fs::path(rq.out).has_parent_path())
            fs::create_directories(fs::path(rq.out).parent_path());
        saveBenchmarkLog(b, rq.out);

        std::cout << "\n";
        printTable(std::cout, rq.labels, recorder.records());
        std::cout << "(exact: solved exactly; approx: returned an approximate path; early: returned before the "
                     "limit without an exact path)\nlog: "
                  << rq.out << "\n";
    }
}  // namespace

int main(int argc, char **argv)
{
    try
    {
        Request rq;
        if (const auto done = parseCommandLine(argc, argv, rq))
            return *done;
        run(rq);
        return writeDatabase(rq);
    }
    catch (const BadInput &e)
    {
        std::cerr << "mcoa_hypercube: " << e.what() << "\n";
        return kExitBadInput;
    }
    catch (const std::exception &e)
    {
        std::cerr << "mcoa_hypercube: " << e.what() << "\n";
        return kExitFailure;
    }
}
