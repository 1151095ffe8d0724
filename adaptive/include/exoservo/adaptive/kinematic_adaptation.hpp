// The kinematic adaptation law of Brahmi et al. 2018, eq. (22), with the sign of its first term
// corrected: printed as +k_f⁻¹ φᵀ k2 (φ γ̂ − z), it would make the Lyapunov function (30) grow
// by Δγᵀ φᵀ k2 φ Δγ (Δγ = γ − γ̂, z = φ γ); the paper's own eq. (33) needs the opposite sign:
//   γ̂̇ = k_f⁻¹ [ Qᵀ (k1 + β k2) e_x − φᵀ k2 (φ γ̂ − z) ].
// A projection keeps γ̂ inside physical bounds (each parameter clamped to [lower, upper], which
// for this box is the Euclidean projection and keeps V from increasing when the bound is active).
// Real-time safe.
#pragma once

#include "exoservo/kinematics/regressor.hpp"

namespace exoservo::adaptive {

using core::Vector3;
using kinematics::Matrix35;
using kinematics::Vector5;

/// No defaults: the controller files set them (control/adaptive_tde_controller.hpp).
struct AdaptationGains {
  Vector5 k_f = Vector5::Zero();  ///< diagonal of k_f (eq. 22)
  double k1 = 0.0;                ///< k1 I (eqs. 22–23)
  double k2 = 0.0;                ///< k2 I
  double beta = 0.0;              ///< β (eq. 10)
};

class KinematicAdaptation {
 public:
  KinematicAdaptation(AdaptationGains gains, Vector5 gamma0, Vector5 lower, Vector5 upper);

  /// One tick (explicit Euler, dt). e_x = x − x_d.
  void update(const Matrix35& phi, const Vector3& z, const Matrix35& Q, const Vector3& e_x, double dt) noexcept;
  void reset(const Vector5& gamma0) noexcept { gamma_hat_ = gamma0.cwiseMax(lower_).cwiseMin(upper_); }

  const Vector5& gamma_hat() const noexcept { return gamma_hat_; }
  /// ‖φ γ̂ − z‖ of the last update, m/s: the filtered prediction error (eq. 22's first term).
  double prediction_error() const noexcept { return prediction_error_; }

 private:
  AdaptationGains gains_;
  Vector5 gamma_hat_;
  Vector5 lower_;
  Vector5 upper_;
  double prediction_error_ = 0.0;
};

}  // namespace exoservo::adaptive
