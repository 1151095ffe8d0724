#include "exoservo/sim/camera_rig.hpp"

#include <algorithm>
#include <cmath>

#include "exoservo/core/error.hpp"

namespace exoservo::sim {

CameraRig::CameraRig(CameraRigConfig config, std::uint64_t seed)
    : config_(std::move(config)), period_(1.0 / config_.camera.rate_hz), timing_rng_(seed ^ 0x74696d696e67ULL) {
  if (config_.mode == CameraMode::kOff) {
    return;
  }
  camera_ =
      std::make_unique<vision::SimulatedCamera>(config_.camera, config_.bundle, config_.simulated, seed ^ 0xca3e7aULL);
  if (config_.mode == CameraMode::kRendered) {
    tracker_ = std::make_unique<vision::TagTracker>(config_.camera, config_.bundle, config_.detector);
  }
}

void CameraRig::use_tracker_intrinsics(const vision::CameraModel& camera) {
  if (config_.mode == CameraMode::kRendered) {
    tracker_ = std::make_unique<vision::TagTracker>(camera, config_.bundle, config_.detector);
  }
}

void CameraRig::capture(double t, const core::Isometry3& T_base_ee) {
  if (config_.mode == CameraMode::kOff || t + 1e-12 < next_capture_) {
    return;
  }
  next_capture_ += period_;
  ++frames_;
  const auto within = [t](const std::vector<std::pair<double, double>>& windows) {
    return std::any_of(windows.begin(), windows.end(), [t](const auto& w) { return t >= w.first && t < w.second; });
  };
  if (!within(config_.faults.freezes)) {
    frozen_.reset();
  } else if (!frozen_) {
    frozen_ = T_base_ee;
  }
  const core::Isometry3 T_cam_ee = config_.T_base_cam.inverse() * (frozen_ ? *frozen_ : T_base_ee);
  // The frame's stamp, as the camera's driver gives it: the exposure at t, read off by a little.
  // The image and everything measured from it carry it (a recording's cam0/ and measurements/).
  double stamp = t;
  if (config_.simulated.timestamp_noise_s > 0.0) {
    stamp += config_.simulated.timestamp_noise_s * std::normal_distribution<double>(0.0, 1.0)(timing_rng_);
    // In whole nanoseconds, as a driver's stamp and a dataset hold it (datasets::to_ns), so that a
    // recording replays to the bit.
    // Not before the session's clock starts (the frame at t = 0 is the session's first).
    stamp = std::max(0.0, static_cast<double>(std::llround(stamp * 1e9)) * 1e-9);
  }
  InFlight f;
  f.captured = t;
  f.flip = within(config_.faults.flips);
  core::PoseMeasurement& m = f.measurement;
  m.t_capture = stamp;
  if (within(config_.blackouts)) {
    m.status = core::MeasurementStatus::kNoTags;
  } else if (config_.mode == CameraMode::kIdeal) {
    m = camera_->ideal(T_cam_ee, stamp);
    m.T_cam_tag.translation().z() *= ideal_scale_;  // a focal-length error biases depth only
  } else if (std::optional<vision::Frame> frame = camera_->render(T_cam_ee, stamp)) {
    if (frame_sink_) {
      frame_sink_(*frame);
    }
    f.frame = std::move(frame);  // tracked on arrival at the host, as a live tracker does
  } else {
    m.status = core::MeasurementStatus::kDropped;
    ++status_counts_[static_cast<std::size_t>(m.status)];
    return;  // nothing arrives
  }
  const double late = within(config_.faults.latency_spikes) ? config_.faults.latency_spike_s : 0.0;
  double latency = config_.simulated.latency_s + late;
  if (config_.simulated.latency_jitter_s > 0.0) {
    latency += config_.simulated.latency_jitter_s * std::uniform_real_distribution<double>(-1.0, 1.0)(timing_rng_);
  }
  // One stream: a frame never overtakes the one before it.
  last_arrival_ = std::max(last_arrival_, t + latency);
  f.arrival = last_arrival_;
  in_flight_.push_back(std::move(f));
}

void CameraRig::measure(double t, InFlight& f, core::MeasurementMailbox& mailbox) {
  core::PoseMeasurement& m = f.measurement;
  if (f.frame) {
    // The loop's newest prediction when the frame reaches the tracker, unless the loop has stopped
    // publishing: a stale prior would steer the tracker's region of interest to where the hand
    // was. Tracking on arrival, with the prior of that tick, is what replay can repeat to the bit:
    // a recording holds the arrival exactly, and the capture only as the (noisy) stamp.
    m = tracker_->track(*f.frame, core::fresh_prior(mailbox.prior(), t));
  }
  if (m.valid() && f.flip) {
    // The planar ambiguity's other solution: the tag's normal mirrored about the line of sight,
    // at the same position (what a tracker with nothing to decide by may report).
    const core::Vector3 v = -m.T_cam_tag.translation().normalized();
    const core::Vector3 n = m.T_cam_tag.linear().col(2);
    const core::Vector3 mirrored = 2.0 * n.dot(v) * v - n;
    m.T_cam_tag.linear() = Eigen::Quaterniond::FromTwoVectors(n, mirrored).toRotationMatrix() * m.T_cam_tag.linear();
  }
  ++status_counts_[static_cast<std::size_t>(m.status)];
  detections_ += m.valid() ? 1 : 0;
}

void CameraRig::deliver(double t, core::MeasurementMailbox& mailbox) {
  while (!in_flight_.empty() && in_flight_.front().arrival <= t + 1e-12) {
    measure(t, in_flight_.front(), mailbox);
    latencies_ms_.push_back((t - in_flight_.front().captured) * 1000.0);
    mailbox.post(in_flight_.front().measurement);
    in_flight_.pop_front();
  }
}

}  // namespace exoservo::sim
