// Time delay estimation (Brahmi et al. 2018, eq. 24) and the recursive time-delay-error estimator
// (eq. 25).
//
// TDE: with the robot written as η̇2 = U + f + H (eq. 3), the unknown H one tick ago is what the
// measured acceleration leaves after the known parts: Ĥ(t) = η̇2(t − t_d) − f(t − t_d) − U(t − t_d).
// The acceleration comes from the encoders' velocity estimate (a filtered difference in the
// driver), differentiated again: far too noisy to use raw at 2 kHz. Both the acceleration and the
// known part f + U go through the same first-order low-pass, so Ĥ is the low-passed H itself
// (filtering only the acceleration would leave Ĥ lagging f + U by the filter's delay and feed that
// lag back as a disturbance); the cutoff trades noise against how fast Ĥ follows a change.
//
// Recursive estimator: ε̂(t) = ε̂(t − t_d) + k4 s. The closed loop (26) is ṡ = … + ε − ε̂, so ε̂
// must grow while s > 0; eq. (25) prints −k4 s, a sign that follows the appendix's definition of
// ε̃ (ε − ε̂), the opposite of the main text's (26, ε̂ − ε). Real-time safe.
#pragma once

#include "exoservo/core/types.hpp"

namespace exoservo::adaptive {

using core::Vector7;

class TimeDelayEstimator {
 public:
  /// dt: tick, s; cutoff_hz: the low-pass applied to the acceleration and to f + U.
  TimeDelayEstimator(double dt, double cutoff_hz);

  void reset() noexcept;
  /// Call once per tick with this tick's measured velocity, and the f and U the controller used
  /// on the previous tick (zero before the first). Returns Ĥ(t).
  const Vector7& update(const Vector7& dq, const Vector7& f_previous, const Vector7& U_previous) noexcept;
  const Vector7& H_hat() const noexcept { return H_hat_; }

 private:
  double dt_;
  double a_;
  bool first_ = true;
  Vector7 dq_previous_ = Vector7::Zero();
  Vector7 ddq_filtered_ = Vector7::Zero();
  Vector7 known_filtered_ = Vector7::Zero();
  Vector7 H_hat_ = Vector7::Zero();
};

class RecursiveErrorEstimator {
 public:
  explicit RecursiveErrorEstimator(double k4) : k4_(k4) {}
  void reset() noexcept { eps_hat_.setZero(); }
  /// ε̂ ← ε̂ + k4 s; zero on start (eq. 25: ε̂ = 0 on [−t_d, 0]).
  const Vector7& update(const Vector7& s) noexcept {
    eps_hat_ += k4_ * s;
    return eps_hat_;
  }
  const Vector7& eps_hat() const noexcept { return eps_hat_; }
  double k4() const noexcept { return k4_; }

 private:
  double k4_;
  Vector7 eps_hat_ = Vector7::Zero();
};

}  // namespace exoservo::adaptive
