#include "exoservo/adaptive/joint_observer.hpp"

#include <Eigen/Cholesky>
#include <cmath>

#include "exoservo/core/error.hpp"
#include "exoservo/kinematics/dynamics.hpp"

namespace exoservo::adaptive {
namespace {

using Matrix3 = Eigen::Matrix3d;

// Ackermann's formula for the current-estimate observer: e_k = (A − L C A) e_{k−1} is the
// predictor observer of the pair (A, C A), so L = φ(A) O⁻¹ [0 0 1]ᵀ with O = [CA; CA²; CA³] and
// φ(z) = (z − p)³.
Vector3 observer_gain(double T, double pole) {
  Matrix3 A;
  A << 1.0, T, 0.5 * T * T, 0.0, 1.0, T, 0.0, 0.0, 1.0;
  const Eigen::RowVector3d C(1.0, 0.0, 0.0);
  const Eigen::RowVector3d CA = C * A;
  Matrix3 O;
  O << CA, CA * A, CA * A * A;
  const Matrix3 shifted = A - pole * Matrix3::Identity();
  return shifted * shifted * shifted * O.inverse() * Vector3::UnitZ();
}

}  // namespace

JointObserver::JointObserver(double dt, const JointObserverConfig& config)
    : dt_(dt),
      rotor_inertia_(config.rotor_inertia),
      coulomb_(config.coulomb),
      coulomb_smoothing_(config.coulomb_smoothing) {
  const double omega = 2.0 * core::kPi * config.bandwidth_hz;
  if (!(dt > 0.0) || !(omega > 0.0) || !(omega * dt <= 1.0)) {
    throw InputError("joint observer: the bandwidth must be positive and at most 1/(2π·tick) (" +
                     std::to_string(1.0 / (2.0 * core::kPi * dt)) + " Hz)");
  }
  if (!(rotor_inertia_.array() >= 0.0).all()) {
    throw InputError("joint observer: the rotor inertia must not be negative");
  }
  if (!(coulomb_.array() >= 0.0).all() || !(coulomb_smoothing_ > 0.0)) {
    throw InputError("joint observer: the Coulomb friction must not be negative, its smoothing positive");
  }
  L_ = observer_gain(dt, std::exp(-omega * dt));
}

void JointObserver::reset(double t, const Vector7& q) noexcept {
  started_ = true;
  t_ = t;
  q_ = q;
  dq_.setZero();
  d_.setZero();
  a_model_.setZero();
}

void JointObserver::update(double t, const Vector7& q_encoder, bool fresh) noexcept {
  if (!started_) {
    if (q_encoder.allFinite()) {
      reset(t, q_encoder);
    }
    return;
  }
  const double h = t - t_;
  if (h > 0.0) {
    t_ = t;
    const Vector7 acceleration = a_model_ + d_;
    q_ += h * dq_ + 0.5 * h * h * acceleration;
    dq_ += h * acceleration;
  }
  if (!fresh || !q_encoder.allFinite()) {
    return;
  }
  const Vector7 r = q_encoder - q_;
  q_ += L_[0] * r;
  dq_ += L_[1] * r;
  d_ += L_[2] * r;
}

void JointObserver::drive(const core::Matrix7& mass_matrix, const Vector7& bias, const Vector7& tau_sent) noexcept {
  core::Matrix7 M = mass_matrix;
  M.diagonal() += rotor_inertia_;
  // Eq. (2)'s smoothed Coulomb term, as control::coulomb_friction evaluates it for the laws (control
  // sits above this module, so the one line is written here again).
  Vector7 a = tau_sent - bias - coulomb_.cwiseProduct((dq_ / coulomb_smoothing_).array().tanh().matrix());
  Eigen::LLT<core::Matrix7>(M).solveInPlace(a);
  a_model_ = a.allFinite() ? a : Vector7::Zero();  // never carry a NaN into the next prediction
}

}  // namespace exoservo::adaptive
