// The joint-space controllers of Rahman et al. (seed 000): PID, computed torque with an integral
// term (eq. 4) and sliding mode with a boundary layer (eq. 21). Sign conventions follow the paper:
// eq. (6) defines E = θ_d − θ for PID/CTC, eq. (8) defines e = θ − θ_d for SMC. CTC and SMC
// evaluate M, V and G on the tick's estimated model (the nominal one: joint tasks adapt nothing).
#pragma once

#include "exoservo/control/controller.hpp"

namespace exoservo::control {

/// A law that follows the joint reference; reset() clears its integrators.
class JointController : public Controller {
 public:
  TaskSpace space() const noexcept final { return TaskSpace::kJoint; }
  void reset(const ControlInput& /*input*/, const adaptive::EstimatedKinematics& /*model*/) noexcept final { clear(); }

 protected:
  /// Clears the law's integrators.
  virtual void clear() noexcept = 0;
};

struct PidGains {
  Vector7 kp = Vector7::Zero();
  Vector7 ki = Vector7::Zero();
  Vector7 kd = Vector7::Zero();
};

/// τ = Kp E + Ki ∫E dt + Kv Ė, E = θ_d − θ (seed 000 §IV, Fig. 7 gains). No model.
class PidController final : public JointController {
 public:
  explicit PidController(const PidGains& gains);
  const std::string& name() const noexcept override { return name_; }
  void clear() noexcept override { integral_.setZero(); }
  ControlStatus update(const ControlInput& input, const adaptive::EstimatedKinematics& model,
                       Vector7& tau) noexcept override;

 private:
  std::string name_ = "pid";
  PidGains gains_;
  Vector7 integral_ = Vector7::Zero();
};

struct CtcGains {
  Vector7 kp = Vector7::Zero();
  Vector7 kv = Vector7::Zero();
  Vector7 ki = Vector7::Zero();
};

/// Rahman et al. eq. (4): τ = M(θ)[θ̈_d + Kv Ė + Kp E + Ki ∫E dt] + V(θ, θ̇) + G(θ) + F(θ̇),
/// with the nominal model's M, V = C θ̇, G and F = c sgn(θ̇) (eq. 2).
class ComputedTorqueController final : public JointController {
 public:
  ComputedTorqueController(const CtcGains& gains, NominalModel nominal);
  const std::string& name() const noexcept override { return name_; }
  void clear() noexcept override { integral_.setZero(); }
  ControlStatus update(const ControlInput& input, const adaptive::EstimatedKinematics& model,
                       Vector7& tau) noexcept override;

 private:
  std::string name_ = "ctc";
  CtcGains gains_;
  NominalModel nominal_;
  Vector7 integral_ = Vector7::Zero();
};

struct SmcGains {
  Vector7 lambda = Vector7::Zero();  ///< Λ, 1/s
  Vector7 k = Vector7::Zero();       ///< K, rad/s²
  Vector7 phi = Vector7::Zero();     ///< boundary-layer width Φ on Σ, rad/s
};

/// Rahman et al. eq. (21): τ = −M(θ)(Λ Ė − θ̈_d + K sat(Σ/Φ)) + V + G + F, with e = θ − θ_d
/// (eq. 8), Σ = Λ e + ė (eq. 10) and sat of eq. (15).
class SlidingModeController final : public JointController {
 public:
  SlidingModeController(const SmcGains& gains, NominalModel nominal);
  const std::string& name() const noexcept override { return name_; }
  void clear() noexcept override {}
  ControlStatus update(const ControlInput& input, const adaptive::EstimatedKinematics& model,
                       Vector7& tau) noexcept override;
  /// Σ of the last update (for tests and logs).
  const Vector7& sliding_surface() const noexcept { return sigma_; }

 private:
  std::string name_ = "smc";
  SmcGains gains_;
  NominalModel nominal_;
  Vector7 sigma_ = Vector7::Zero();
};

/// c sgn(θ̇) of Rahman et al. eq. (2), smoothed as NominalModel documents.
Vector7 coulomb_friction(const NominalModel& nominal, const Vector7& dq) noexcept;

}  // namespace exoservo::control
