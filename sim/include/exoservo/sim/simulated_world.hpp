// Everything outside the loop in a simulated session, stepped between ticks: the plant (the
// loop's driver), the camera rig (posting into the loop's mailbox), the virtual clock, and the
// truth of each tick (core::TruthSample), which stays here and goes only to the report.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "exoservo/control/base_frame_reference.hpp"
#include "exoservo/control/session_loop.hpp"
#include "exoservo/core/clock.hpp"
#include "exoservo/core/measurement_mailbox.hpp"
#include "exoservo/core/truth_sample.hpp"
#include "exoservo/kinematics/forward_kinematics.hpp"
#include "exoservo/sim/camera_rig.hpp"
#include "exoservo/sim/cuff.hpp"
#include "exoservo/sim/plant.hpp"

namespace exoservo::sim {

/// Something between the loop and the plant, as a robot's controller and its link are: handed
/// the plant, it gives the loop its driver, and is called around each plant step on the loop's
/// thread in virtual time (the fault matrix puts the driver protocol here: robotsim/src/fault_matrix.cpp).
class PlantLink {
 public:
  virtual ~PlantLink() = default;
  /// The driver the loop uses instead of the plant itself.
  virtual core::RobotDriver& attach(SimulatedExoskeleton& plant, const core::Clock& clock) = 0;
  /// Before the plant steps at loop time t: the robot's side takes the loop's commands and writes
  /// the plant.
  virtual void before_step(double t) noexcept = 0;
  /// After the step, at the next tick's time: the robot's side publishes the plant's state.
  virtual void after_step(double t) noexcept = 0;
};

struct WorldTruth {
  kinematics::RobotModel model;                         ///< the true arm
  core::Isometry3 T_cam_base = core::Isometry3::Identity();  ///< the true camera placement
  bool cartesian = false;  ///< truth in the camera frame (Cartesian task) or the base frame
  /// Not truth: the rotation the loop maps a path's offsets with (its calibration), which the
  /// base-frame reference undoes (control/base_frame_reference.hpp).
  core::Matrix3 R_cam_base_loop = core::Matrix3::Identity();
};

class SimulatedWorld final : public control::TickPacer {
 public:
  SimulatedWorld(WorldTruth truth, const PlantConfig& plant, const Subject& subject, double dt,
                 const core::Vector7& q0, CameraRigConfig camera, const vision::CameraModel& tracker_camera,
                 double ideal_scale, std::uint64_t seed, std::size_t reserve_ticks);

  SimulatedExoskeleton& plant() noexcept { return plant_; }
  const core::Clock& clock() const noexcept { return clock_; }
  core::MeasurementMailbox& mailbox() noexcept { return mailbox_; }
  const CameraRig& camera() const noexcept { return camera_; }
  const std::vector<core::TruthSample>& truth() const noexcept { return truth_; }
  std::vector<core::TruthSample> take_truth() noexcept { return std::move(truth_); }

  /// Called with each rendered camera frame (a recording's cam0/ stream).
  void set_frame_sink(std::function<void(const vision::Frame&)> sink) { camera_.set_frame_sink(std::move(sink)); }
  /// The link around the plant (nullptr: the loop drives the plant directly).
  void set_link(PlantLink* link) noexcept { link_ = link; }
  /// Called with each tick's truth as it is made (a recording's truth/ stream).
  void set_truth_sink(std::function<void(const core::TruthSample&)> sink) { truth_sink_ = std::move(sink); }

  /// The camera exposes at this tick's true pose (the loop's prediction as its prior), the plant
  /// steps under the torque the tick sent, the clock moves on, what has arrived is posted.
  bool await_next_tick(const control::TickRecord& done) override;

 private:
  WorldTruth world_;
  control::BaseFrameReference base_reference_;
  SimulatedExoskeleton plant_;
  std::optional<CompliantCuff> cuff_;  // the tags' cuff, if it is not rigid (PlantConfig::cuff)
  CameraRig camera_;
  core::VirtualClock clock_;
  core::MeasurementMailbox mailbox_;
  std::vector<core::TruthSample> truth_;
  kinematics::Frames frames_;
  std::function<void(const core::TruthSample&)> truth_sink_;
  PlantLink* link_ = nullptr;
};

}  // namespace exoservo::sim
