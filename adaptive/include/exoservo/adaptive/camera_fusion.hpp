// Camera/encoder fusion. The camera's measurements arrive at 30 Hz and 60–90 ms late; the loop
// runs at 2 kHz. Between and behind frames the current end-effector position is predicted from the
// last measurement plus the motion the joints made since its capture, through the estimated
// kinematics:  x̂(t) = x_cam(t_c) + R_cam_base [p(q(t); γ̂) − p(q(t_c); γ̂)].
// A measurement older than `max_age` or invalid is not used. With no valid measurement for
// `loss_timeout`, the estimate runs on the encoders alone (the last anchor plus the joints'
// motion) for at most `encoder_only_time`, then the fusion reports the camera lost and the loop
// must hold the posture. Every change of state is counted as an event. Real-time safe once
// constructed (the joint history is a fixed ring).
#pragma once

#include <array>
#include <cstddef>

#include "exoservo/core/pose_measurement.hpp"

namespace exoservo::adaptive {

using core::Vector3;
using core::Vector7;

enum class FusionState : int {
  kWaiting = 0,  ///< no valid measurement yet
  kTracking,     ///< a measurement younger than loss_timeout anchors the estimate
  kEncoderOnly,  ///< camera silent for longer than loss_timeout: encoders only, bounded time
  kLost,         ///< encoder_only_time exceeded as well: hold the posture
};

const char* to_string(FusionState state) noexcept;

struct FusionConfig {
  double max_age = 0.25;           ///< s; an older measurement (capture to now) is ignored on arrival
  double loss_timeout = 0.3;       ///< s without a valid measurement before encoder-only mode
  double encoder_only_time = 2.0;  ///< s of encoder-only estimate before "lost"
};

struct FusionEvent {
  double t = 0.0;
  FusionState from = FusionState::kWaiting;
  FusionState to = FusionState::kWaiting;
};

class CameraFusion {
 public:
  static constexpr std::size_t kHistory = 1024;  ///< ticks of joint history (0.51 s at 2 kHz)
  static constexpr std::size_t kMaxEvents = 32;

  explicit CameraFusion(FusionConfig config);

  /// Records the joints at loop time t (every tick, before estimate()).
  void record(double t, const Vector7& q) noexcept;
  /// A measurement that has just arrived: `p_cam` is the tracked point's position in the camera
  /// frame (m). Returns false when it is invalid or too old and so not used.
  bool measure(double t_now, const core::PoseMeasurement& m, const Vector3& p_cam) noexcept;
  /// The estimate at t. `p_of` maps joints to the tracked point's position in the *camera* frame
  /// through the estimated kinematics; it is called with the current joints and with the joints
  /// at the anchor's capture time.
  template <typename PositionOf>
  Vector3 estimate(double t, const Vector7& q, PositionOf&& p_of) noexcept {
    update_state(t);
    if (!has_anchor_) {
      return p_of(q);
    }
    return anchor_p_ + (p_of(q) - p_of(anchor_q_));
  }

  FusionState state() const noexcept { return state_; }
  /// The last measurement used (camera frame) and the joints at its capture.
  bool has_anchor() const noexcept { return has_anchor_; }
  const Vector3& anchor_position() const noexcept { return anchor_p_; }
  const Vector7& anchor_joints() const noexcept { return anchor_q_; }
  double anchor_capture_time() const noexcept { return anchor_capture_; }
  /// Age of the anchor measurement at t (capture to t), s; infinite before the first.
  double staleness(double t) const noexcept;
  std::size_t event_count() const noexcept { return events_recorded_; }
  const FusionEvent& event(std::size_t i) const noexcept { return events_[i]; }
  int used() const noexcept { return used_; }
  int rejected() const noexcept { return rejected_; }

 private:
  void update_state(double t) noexcept;
  void set_state(double t, FusionState s) noexcept;
  Vector7 joints_at(double t) const noexcept;

  FusionConfig config_;
  std::array<double, kHistory> history_t_{};
  std::array<Vector7, kHistory> history_q_{};
  std::size_t head_ = 0;
  std::size_t filled_ = 0;
  bool has_anchor_ = false;
  Vector3 anchor_p_ = Vector3::Zero();
  Vector7 anchor_q_ = Vector7::Zero();
  double anchor_capture_ = 0.0;
  double last_valid_arrival_ = 0.0;
  FusionState state_ = FusionState::kWaiting;
  std::array<FusionEvent, kMaxEvents> events_{};
  std::size_t events_recorded_ = 0;
  int used_ = 0;
  int rejected_ = 0;
};

}  // namespace exoservo::adaptive
