// One sample per control tick, recorded by the loop and read by the report. Storage is reserved
// before the loop starts so recording never allocates in the tick.
#pragma once

#include <cstddef>
#include <vector>

#include "exoservo/core/types.hpp"

namespace exoservo::core {

struct TickSample {
  double t = 0.0;                    ///< s
  Vector7 q_ref = Vector7::Zero();   ///< reference, rad
  Vector7 dq_ref = Vector7::Zero();  ///< rad/s
  Vector7 q = Vector7::Zero();       ///< measured (encoders), rad
  Vector7 dq = Vector7::Zero();      ///< measured (filtered difference), rad/s
  Vector7 q_true = Vector7::Zero();  ///< plant's true state (simulation only; else = q)
  Vector7 dq_true = Vector7::Zero();
  Vector7 tau_command = Vector7::Zero();  ///< the controller's output, N·m
  Vector7 tau_sent = Vector7::Zero();     ///< after the safety supervisor, N·m
  Vector7 tau_joint = Vector7::Zero();    ///< what acted on the joints (delay, lag, saturation), N·m
  Vector3 x_ref = Vector3::Zero();        ///< tool position the reference puts it at (base), m
  Vector3 x_true = Vector3::Zero();       ///< true tool position, m
  Vector3 x_measured = Vector3::Zero();   ///< what the loop believes (camera or encoders), m
  int safety_state = 0;                   ///< control::SafetyState as int (0 running)
  // Cartesian sessions (zero otherwise): positions above are then in the camera frame.
  int phase = 0;                                                                ///< control::CartesianPhase as int
  int fusion_state = 0;                                                         ///< adaptive::FusionState as int
  Eigen::Matrix<double, 5, 1> gamma_hat = Eigen::Matrix<double, 5, 1>::Zero();  ///< γ̂_k
  Vector7 H_hat = Vector7::Zero();                                              ///< TDE estimate Ĥ, rad/s²
  Vector7 eps_hat = Vector7::Zero();                                            ///< recursive estimate ε̂, rad/s²
  double prediction_error = 0.0;                                                ///< ‖φ γ̂ − z‖, m/s
  Matrix3 R_ref = Matrix3::Identity();  ///< the hand orientation the task holds (camera frame)
  double orientation_error_rad = 0.0;   ///< angle from R_ref to the true hand orientation
  double swivel_rad = 0.0;              ///< the true elbow swivel angle (kinematics/swivel_angle.hpp)
};

class SessionLog {
 public:
  void reserve(std::size_t ticks) { samples_.reserve(ticks); }
  /// Appends if there is reserved room; returns false (and drops the sample) otherwise.
  bool push(const TickSample& s) noexcept {
    if (samples_.size() == samples_.capacity()) {
      ++dropped_;
      return false;
    }
    samples_.push_back(s);
    return true;
  }
  const std::vector<TickSample>& samples() const noexcept { return samples_; }
  std::size_t dropped() const noexcept { return dropped_; }

 private:
  std::vector<TickSample> samples_;
  std::size_t dropped_ = 0;
};

}  // namespace exoservo::core
