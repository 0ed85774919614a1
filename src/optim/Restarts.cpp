#include "ompl_mcoa/optim/Restarts.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace ompl_mcoa::optim
{
    namespace
    {
        void check(const Restarts::Settings &s)
        {
            if (!(s.margin >= 0.0 && s.margin <= 1.0))
                throw std::invalid_argument("Restarts: margin must lie in [0, 1]");
            if (s.block == 0)
                throw std::invalid_argument("Restarts: block must be at least 1");
            if (!(s.carry > 0.0 && s.carry <= 1.0))
                throw std::invalid_argument("Restarts: carry must lie in (0, 1]");
        }
    }  // namespace

    Restarts::Restarts(Algorithm &inner) : Restarts(inner, Settings{})
    {
    }

    Restarts::Restarts(Algorithm &inner, Settings settings) : inner_(inner), settings_(settings)
    {
        check(settings_);
        inner_.setImprovementCallback([this](const double *x, double v) { onImprovement(x, v); });
        inner_.setIterationCallback([this](const HistoryEntry &h) { onIteration(h); });
    }

    void Restarts::setSettings(const Settings &settings)
    {
        check(settings);
        settings_ = settings;
    }

    void Restarts::setProblem(const Problem &base, const std::vector<double> &origin)
    {
        auto frame = std::make_unique<SubBox>(base);
        if (!origin.empty())
            frame->setOrigin(origin);
        base_ = &base;
        frame_ = std::move(frame);
    }

    std::vector<std::vector<double>> Restarts::carriedRows() const
    {
        const Population &pop = inner_.population();
        std::vector<std::vector<double>> rows;
        if (!frame_ || pop.dim != frame_->dimension() || pop.size() == 0)
            return rows;
        std::vector<std::size_t> order(pop.size());
        std::iota(order.begin(), order.end(), std::size_t(0));
        std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return pop.f[a] < pop.f[b]; });
        const auto keep = std::max<std::size_t>(
            1, static_cast<std::size_t>(settings_.carry * static_cast<double>(pop.size()) + 1e-9));
        for (std::size_t r = 0; r < keep && r < order.size(); ++r)
            rows.emplace_back(pop.row(order[r]), pop.row(order[r]) + pop.dim);
        return rows;
    }

    void Restarts::recentre(const Seeds &seeds, std::vector<std::vector<double>> &carried)
    {
        if (seeds.anchor.empty() || settings_.margin <= 0.0)
            return;
        const std::vector<double> &origin = seeds.anchor;
        std::vector<double> lower(origin), upper(origin);
        const auto include = [&](const std::vector<double> &a)
        {
            for (std::size_t j = 0; j < a.size() && j < lower.size(); ++j)
            {
                lower[j] = std::min(lower[j], a[j]);
                upper[j] = std::max(upper[j], a[j]);
            }
        };
        for (const auto &p : seeds.boxed)
            include(p);
        for (auto &row : carried)
        {
            row = frame_->toBase(row.data());
            include(row);
        }
        const auto &lo = base_->lowerBounds(), &hi = base_->upperBounds();
        for (std::size_t j = 0; j < origin.size(); ++j)
        {
            const double margin = settings_.margin * (hi[j] - lo[j]);
            lower[j] -= margin;
            upper[j] += margin;
        }
        const std::size_t d = settings_.block, k = origin.size() / d;
        const std::size_t w = settings_.window;
        if (w > 0 && w < k)
        {
            std::size_t first = (static_cast<std::size_t>(restarts_) * w) % k;
            first = std::min(first, k - w);
            for (std::size_t i = 0; i < k; ++i)
                if (i < first || i >= first + w)
                    for (std::size_t j = i * d; j < (i + 1) * d; ++j)
                        lower[j] = upper[j] = origin[j];
        }
        frame_->set(origin, lower, upper);
        for (auto &row : carried)
            for (std::size_t j = 0; j < row.size(); ++j)
                row[j] -= origin[j];
    }

    void Restarts::startRun(const Seeds &seeds)
    {
        if (!frame_)
            throw std::logic_error("Restarts: startRun() before setProblem()");
        std::vector<std::vector<double>> carried;
        if (seeds.carry)
            carried = carriedRows();
        recentre(seeds, carried);
        std::vector<std::vector<double>> points;
        for (const auto &p : seeds.points)
            points.push_back(frame_->fromBase(p));
        points.insert(points.end(), carried.begin(), carried.end());
        inner_.setInitialPoints(std::move(points));
        if (runs_ == 0)
            firstSeed_ = inner_.seed();
        else
            inner_.setSeed(seedFor(++restarts_));
        ++runs_;
        // runIteration_ keeps the previous run's last iteration until this run's first: an
        // improvement by the new run's first population counts there, so such a run lasts at
        // least the previous run's length plus `stagnation` (runs grow). Resetting it makes the
        // planner worse under time limits (benchmark/RESULTS.md, "Why the search does not beat the
        // null optimizer"); it is kept, and documented, until restart_stagnation is re-chosen.
        lastImprovement_ = 0;
        runSchedule_ = 0;
        inner_.start(*frame_);
    }

    void Restarts::beginSchedule(std::size_t iterations, bool keepRun)
    {
        iterationsLeft_ = iterations;
        if (!keepRun)
            runSchedule_ = 0;
    }

    Result Restarts::resume(std::size_t evaluations, const std::function<bool()> &stop)
    {
        if (runSchedule_ == 0)
            runSchedule_ = std::max<std::size_t>(1, iterationsLeft_);
        Budget budget;
        budget.iterations = runSchedule_;
        budget.evaluations = evaluations;
        budget.stop = [this, &stop] { return due_ || (stop && stop()); };
        due_ = false;
        const std::size_t before = inner_.result().iterations;
        const Result &r = inner_.resume(budget);
        const std::size_t done = r.iterations - before;
        iterationsLeft_ = done >= iterationsLeft_ ? 0 : iterationsLeft_ - done;
        return r;
    }

    void Restarts::onIteration(const HistoryEntry &h)
    {
        runIteration_ = h.iteration;
        if (settings_.stagnation > 0 && h.iteration >= lastImprovement_ + settings_.stagnation &&
            (!allowed_ || allowed_()))
            due_ = true;
        if (iterated_)
            iterated_(h);
    }

    void Restarts::onImprovement(const double *x, double value)
    {
        if (value <= settings_.counts)
            lastImprovement_ = runIteration_;
        if (improved_)
            improved_(x, value);
    }

    std::uint64_t Restarts::seedFor(unsigned n) const
    {
        // splitmix64 of (first seed, n): a fresh, reproducible stream per restart.
        std::uint64_t z = firstSeed_ + 0x9E3779B97F4A7C15ULL * (static_cast<std::uint64_t>(n) + 1);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
        return z ^ (z >> 31);
    }

    Result Restarts::run(const Problem &problem, const Budget &budget, std::vector<std::vector<double>> points)
    {
        setProblem(problem);
        runs_ = restarts_ = 0;
        Result total;
        Seeds seeds;
        seeds.points = std::move(points);
        startRun(seeds);
        beginSchedule(budget.iterations);
        const bool limited = budget.evaluations != Budget::unlimited;
        for (;;)
        {
            const std::size_t left = limited ? budget.evaluations - total.evaluations : Budget::unlimited;
            const Result r = resume(left, budget.stop);
            for (const auto &h : r.history)
                total.history.push_back({total.iterations + h.iteration, total.evaluations + h.evaluations,
                                         std::min(h.best, total.bestValue)});
            total.iterations += r.iterations;
            total.evaluations += r.evaluations;
            total.reason = r.reason;
            if (!r.bestPoint.empty() && (total.bestPoint.empty() || r.bestValue < total.bestValue))
            {
                total.bestValue = r.bestValue;
                total.bestPoint = frame_->toBase(r.bestPoint.data());
            }
            if (!due_ || iterationsLeft_ == 0 || (limited && total.evaluations >= budget.evaluations))
                return total;
            Seeds next;
            next.anchor = total.bestPoint;
            next.points = {total.bestPoint};
            next.carry = true;
            startRun(next);
        }
    }
}  // namespace ompl_mcoa::optim
