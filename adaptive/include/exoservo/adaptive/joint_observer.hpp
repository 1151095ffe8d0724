// The joints' velocity and acceleration from the encoder counts: a linear extended state observer
// (Han's ESO with Gao's bandwidth parameterisation, "Scaling and bandwidth-parameterization based
// controller tuning", ACC 2003) driven by the nominal model and the torque that was sent.
//
// Why not differences. The encoders are Hall commutation counts (0.73 mrad on the shoulder): one
// count per 0.5 ms tick is 1.45 rad/s, so a backward difference must be low-passed hard (20 Hz:
// 8 ms of lag) and its difference again (the TDE's acceleration, eq. 24) harder still. The model
// knows most of the acceleration from the torque it just sent; the observer integrates that and
// corrects with the counts, so what it must filter is only what the model does not know.
//
// Per joint, state x = [q, q̇, d] with q̈ = a + d: a = M̄(q)⁻¹ (τ_sent − C q̇ − G − c sgn q̇) the
// nominal model's acceleration under the torque sent (held over the tick), with its Coulomb
// friction (Rahman et al. eq. 2, smoothed as the laws smooth it), d what it misses (the rest of the
// friction, the patient, the model's errors), modelled as constant. The friction is in the model
// because it steps at every reversal: left to d̂, the step is followed with the observer's lag,
// and on the light wrist joints (0.15 N·m is tens of rad/s²) that lag lets a joint that broke
// away from stiction slip past and stick again, over and over (docs/results.md, "Joint observer"). Each tick: predict over the elapsed
// time, then correct with the counts, x̂ ← x̂⁻ + L (q_enc − q̂⁻). L places the three poles of the
// error dynamics e_k = (A − L C A) e_{k−1} at z = exp(−ω T) (Ackermann's formula, at
// construction): one parameter, the bandwidth ω, trades the counts' quantisation noise against
// how fast d̂ follows what the model misses. Its d̂ is what TDE estimates (eq. 24, H), through a
// different filter: Ĥ is formed from this observer's acceleration (time_delay_estimation.hpp).
// Real-time safe: update() and drive() are noexcept and allocate nothing.
#pragma once

#include "exoservo/core/types.hpp"

namespace exoservo::adaptive {

using core::Vector3;
using core::Vector7;

struct JointObserverConfig {
  /// ω/2π of the triple pole; 0: no observer (the loop takes the driver's velocity, and its
  /// difference per tick as the acceleration)
  double bandwidth_hz = 0.0;
  Vector7 rotor_inertia = Vector7::Zero();    ///< reflected rotor inertia added to the model's M, kg·m²
  Vector7 coulomb = Vector7::Zero();          ///< the nominal model's Coulomb friction c, N·m
  double coulomb_smoothing = 0.02;            ///< sgn q̇ as tanh(q̇ / this), rad/s (as the laws')
};

class JointObserver {
 public:
  /// dt: the tick the gain is designed for, s. Throws InputError unless 0 < ω T < 1.
  JointObserver(double dt, const JointObserverConfig& config);

  /// Starts at rest at q (time t).
  void reset(double t, const Vector7& q) noexcept;
  /// Predicts to time t under the held model acceleration and, for a fresh finite reading,
  /// corrects with it (a repeated or non-finite one is not a measurement: predict only).
  void update(double t, const Vector7& q_encoder, bool fresh) noexcept;
  /// The model's acceleration under the torque just sent, held until the next update(): call
  /// after the supervisor, with the nominal model's M̄ at this tick's q (without the rotor inertia
  /// this observer adds) and its C̄ q̇ + Ḡ at q and this observer's velocity() (what
  /// EstimatedKinematics::mass_matrix() and bias() give, shared with the law).
  void drive(const core::Matrix7& mass_matrix, const Vector7& bias, const Vector7& tau_sent) noexcept;

  const Vector7& position() const noexcept { return q_; }
  const Vector7& velocity() const noexcept { return dq_; }
  /// The acceleration over the tick just ended: the model's part plus d̂, rad/s².
  Vector7 acceleration() const noexcept { return a_model_ + d_; }
  /// d̂: what the model's acceleration missed, rad/s².
  const Vector7& disturbance() const noexcept { return d_; }
  /// L = [l_q, l_v, l_d] (the same for every joint).
  const Vector3& gain() const noexcept { return L_; }
  double dt() const noexcept { return dt_; }

 private:
  double dt_;
  Vector7 rotor_inertia_;
  Vector7 coulomb_;
  double coulomb_smoothing_;
  Vector3 L_ = Vector3::Zero();
  bool started_ = false;
  double t_ = 0.0;
  Vector7 q_ = Vector7::Zero();
  Vector7 dq_ = Vector7::Zero();
  Vector7 d_ = Vector7::Zero();
  Vector7 a_model_ = Vector7::Zero();
};

}  // namespace exoservo::adaptive
