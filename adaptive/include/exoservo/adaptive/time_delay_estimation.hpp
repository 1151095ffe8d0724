// Time delay estimation (Brahmi et al. 2018, eq. 24) and the recursive time-delay-error estimator
// (eq. 25).
//
// TDE: with the robot written as η̇2 = U + f + H (eq. 3), the unknown H one tick ago is what the
// acceleration leaves after the known parts: Ĥ(t) = η̇2(t − t_d) − f(t − t_d) − U(t − t_d).
// Two choices the paper leaves open, both the caller's:
//   - U(t − t_d): the torque that reached the drives (M̄⁻¹ τ_sent, after the supervisor's rate
//     and torque limits) or the law's command; fed the command, a limiter that clips is learnt
//     as part of H, added to the next command, clipped again, and winds up (tests/adaptive);
//   - η̇2: the joint observer's acceleration (joint_observer.hpp) or the drive's velocity
//     differenced per tick (the session file's loop.observer_bandwidth_hz says which).
// Both the acceleration and the known part f + U go through the same first-order low-pass, so Ĥ
// is the low-passed H itself (filtering only the acceleration would leave Ĥ lagging f + U by the
// filter's delay and feed that lag back as a disturbance); the cutoff trades noise against how
// fast Ĥ follows a change.
//
// Recursive estimator: ε̂(t) = ρ ε̂(t − t_d) + k4 s. The closed loop (26) is ṡ = … + ε − ε̂, so ε̂
// must grow while s > 0; eq. (25) prints −k4 s, a sign that follows the appendix's definition of
// ε̃ (ε − ε̂), the opposite of the main text's (26, ε̂ − ε). Eq. (25) has ρ = 1: a pure integrator
// of s, which on the simulated plant (camera delay, Coulomb friction, and the redundant joints
// where only the weak posture term opposes it) builds a slow oscillation that grows over repeated
// movements and, at k4 = 0.01, diverges within three repetitions of the reaching task
// (docs/results.md, "Recursive estimator"). ρ = exp(−t_d/τ) with a forgetting time τ (σ-modification,
// the usual robust fix of an adaptive integrator) bounds ε̂ to k4/(1 − ρ) · |s| and keeps the
// estimator's action at the frequencies it is for; τ = 0 keeps the paper's ρ = 1. Real-time safe.
#pragma once

#include "exoservo/core/types.hpp"

namespace exoservo::adaptive {

using core::Vector7;

class TimeDelayEstimator {
 public:
  /// dt: tick, s; cutoff_hz: the low-pass applied to the acceleration and to f + U.
  TimeDelayEstimator(double dt, double cutoff_hz);

  void reset() noexcept;
  /// Call once per tick with the acceleration over the last tick, and the f and the applied U of
  /// the previous tick. Returns Ĥ(t) (zero on the first call after reset: no history yet).
  const Vector7& update(const Vector7& ddq, const Vector7& f_previous, const Vector7& U_applied) noexcept;
  const Vector7& H_hat() const noexcept { return H_hat_; }

 private:
  double a_;
  bool first_ = true;
  Vector7 ddq_filtered_ = Vector7::Zero();
  Vector7 known_filtered_ = Vector7::Zero();
  Vector7 H_hat_ = Vector7::Zero();
};

class RecursiveErrorEstimator {
 public:
  /// k4: gain per tick; forgetting_time: τ, s (0: none, the paper's pure recursion); dt: tick, s.
  RecursiveErrorEstimator(double k4, double forgetting_time, double dt);
  void reset() noexcept { eps_hat_.setZero(); }
  /// ε̂ ← ρ ε̂ + k4 s; zero on start (eq. 25: ε̂ = 0 on [−t_d, 0]).
  const Vector7& update(const Vector7& s) noexcept {
    eps_hat_ = rho_ * eps_hat_ + k4_ * s;
    return eps_hat_;
  }
  const Vector7& eps_hat() const noexcept { return eps_hat_; }
  double k4() const noexcept { return k4_; }

 private:
  double k4_;
  double rho_;
  Vector7 eps_hat_ = Vector7::Zero();
};

}  // namespace exoservo::adaptive
