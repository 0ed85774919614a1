#pragma once
/// \file STOMP.h
/// \brief STOMP: Stochastic Trajectory Optimization for Motion Planning.
///
/// Paper: M. Kalakrishnan, S. Chitta, E. Theodorou, P. Pastor, S. Schaal, "STOMP: Stochastic
/// Trajectory Optimization for Motion Planning", IEEE ICRA 2011 (Table I, the algorithm).
///
/// The decision vector is a trajectory theta of n timesteps (waypoints) of p coordinates, point
/// i at x[i p .. (i+1) p) (Problem::pointDimension() = p). Start and goal are fixed and not part
/// of theta. Each coordinate's n values form one trajectory of the paper. An unstructured
/// problem (p = 0) is D trajectories of one timestep each (R = [6], M = [1]: independent noise
/// per coordinate, and the update is the probability-weighted mean of the noise); a problem
/// that wants one smooth trajectory over its D coordinates declares p = 1. Per iteration
/// (K = population size):
///   A = the (n+2) x n second-difference matrix (accelerations, the fixed endpoints as zero
///   padding), R = A^T A (pentadiagonal 6, -4, 1), M = R^-1 with each column scaled so that its
///   largest element is 1/n.
///   1. K noisy trajectories theta_k = theta + eps_k, eps_k ~ N(0, R^-1) per coordinate (scaled,
///      below), clamped to the box; evaluated as one batch: S_k.
///   2. P_k = exp(-h (S_k - min S) / (max S - min S)), normalised over k (the paper's
///      practical form of exp(-S/lambda), h = 10).
///   3. delta~ = sum_k P_k eps_k;  delta = M delta~ (per coordinate);  theta <- clamp(theta +
///      delta); theta is evaluated (step 6, the trajectory cost Q(theta)).
/// The initial theta is the best of the initial population (the warm-start points, then uniform
/// ones); the population holds the last iteration's K noisy trajectories.
///
/// Departures from the paper (each with its reason):
/// - Per-timestep costs: the core's problem has one fitness for the whole vector, so
///   S(theta_k, i) is not available. Every timestep of rollout k gets the trajectory's cost S_k
///   (what STOMP implementations do for costs that do not decompose): the weights P_k are the
///   same at every timestep, and delta~ is the probability-weighted mean of the noise. Getting
///   per-timestep costs by perturbing one timestep at a time would cost n times the
///   evaluations.
/// - Q(theta) is the problem's fitness; no control cost theta^T R theta / 2 is added (the core
///   minimises the problem as given; smoothness enters through the noise and M).
/// - Noise scale: the paper samples N(0, R^-1) unscaled; its magnitude grows like n^4. Here the
///   sample is normalised so that its largest per-timestep standard deviation is 1, then scaled
///   by sigma_t times each coordinate's range (ub - lb), with sigma_1 = noise_stddev and
///   sigma_{t+1} = max(noise_min, noise_decay sigma_t) (the noise_stddev and noise_decay of the
///   authors' implementation; the paper's Table I has none).
/// - The noise actually applied after clamping (theta_k - theta) enters delta~, so that a
///   clamped coordinate does not pull theta outside the box.
/// - All costs equal (max S = min S): equal weights. A non-finite cost (+inf) gets weight 0;
///   when every cost is +inf, equal weights.
/// - No rollout reuse (the authors' max_rollouts keeps good rollouts of earlier iterations;
///   Table I does not): the K rollouts are fresh each iteration.
/// - The iterations run until the core's budget ends (no convergence test on Q(theta)).
///
/// Evaluations: K + 1 per iteration. Needs K >= 2 (weights compare rollouts).

#include <cstddef>
#include <vector>

#include "ompl_mcoa/optim/Algorithm.h"

namespace ompl_mcoa::optim
{
    /// STOMP's matrices for n timesteps: R = A^T A (banded Cholesky factor), sampling from
    /// N(0, R^-1) and the smoothing M = R^-1 with column scaling. O(n) per sample and per
    /// smoothing, O(n^2) once to build.
    class StompSmoothing
    {
    public:
        explicit StompSmoothing(std::size_t n = 1);

        std::size_t timesteps() const
        {
            return n_;
        }

        /// out[0..n) ~ N(0, R^-1 / max_i (R^-1)_ii): the largest standard deviation is 1.
        void sample(Rng &rng, double *out) const;

        /// v <- M v (in place, n values).
        void smooth(double *v) const;

        /// R^-1 v (in place).
        void solve(double *v) const;

        /// M as a dense row-major n x n matrix (for tests and inspection).
        std::vector<double> smoothingMatrix() const;

        /// max_i (R^-1)_ii, the normalisation of sample().
        double maxVariance() const
        {
            return maxVariance_;
        }

    private:
        std::size_t n_;
        std::vector<double> l0_, l1_, l2_;  ///< L(i,i), L(i,i-1), L(i,i-2) of R = L L^T
        std::vector<double> scale_;         ///< column j of M is (R^-1)_{:,j} scale_j
        double maxVariance_{1.0};
    };

    class STOMP : public Algorithm
    {
    public:
        STOMP();
        std::size_t minPopulationSize() const override
        {
            return 2;
        }

        /// Step 2's probabilities for costs S (see the header comment for non-finite costs).
        static std::vector<double> weights(const std::vector<double> &costs, double h);

        /// The current trajectory theta (empty before the initial population).
        const std::vector<double> &trajectory() const
        {
            return theta_;
        }
        /// The current noise scale sigma_t.
        double noiseScale() const
        {
            return sigma_;
        }

    protected:
        void reset() override;
        void initialise(Context &ctx) override;
        void iterate(Context &ctx) override;

    private:
        double h_{10.0}, noiseStddev_{0.1}, noiseDecay_{0.99}, noiseMin_{0.001};
        std::size_t p_{1}, n_{1};  ///< coordinates per point, timesteps
        StompSmoothing smoothing_;
        std::vector<double> theta_, eps_, delta_, column_;
        double sigma_{0.0};
    };
}  // namespace ompl_mcoa::optim
