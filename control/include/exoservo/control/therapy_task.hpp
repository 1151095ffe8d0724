// What a session follows: a joint-space exercise (seed 000: a joint trajectory from t = 0) or a
// Cartesian one (seed 001: a path of hand offsets from wherever the camera first sees the hand,
// in the base frame, mapped once into the camera frame through the calibration). One type, so
// that one tick and one loop run both.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "exoservo/control/cartesian_exercise.hpp"
#include "exoservo/control/controller.hpp"
#include "exoservo/control/exercise.hpp"

namespace exoservo::control {

class TherapyTask {
 public:
  TherapyTask() = default;  ///< no task (a joint task of length 0 at the zero posture)
  static TherapyTask joint(const Exercise& exercise);
  static TherapyTask cartesian(const CartesianExercise& exercise);

  const std::string& name() const noexcept { return name_; }
  TaskSpace space() const noexcept { return space_; }
  bool is_cartesian() const noexcept { return space_ == TaskSpace::kCartesian; }
  /// Position (3-D) or pose (6-D) task; kPosition for joint tasks.
  CartesianTask cartesian_task() const noexcept { return cartesian_task_; }
  /// The posture the session starts in, rad.
  const Vector7& rest() const noexcept { return rest_; }
  /// Length of the reference, s (the joint trajectory, or the path after it starts).
  double duration() const noexcept;
  /// Joint tasks: the reference at t. Real-time safe.
  TrajectorySample joint_sample(double t) const noexcept;
  /// Cartesian tasks: the offset from the start at τ into the path, base frame. Real-time safe.
  PathSample<3> path_sample(double tau) const noexcept;
  /// The reference's moves as [start, end], s from the reference's own start.
  std::vector<std::pair<double, double>> moves() const;
  /// The most ticks a session of this task runs: a joint task its reference and `settle_after`;
  /// a Cartesian one also up to 5 s to acquire the hand and its settle time before and after.
  std::int64_t max_ticks(double settle_after, double cartesian_settle, double dt) const noexcept;
  /// Joints that move (joint tasks; all seven for Cartesian ones).
  const std::vector<int>& moving_joints() const noexcept { return moving_joints_; }
  /// A calibration plan's dwells (a joint exercise with `calibration: true`), which must see the
  /// arm as it really is.
  bool calibration_plan() const noexcept { return calibration_plan_; }

 private:
  std::string name_;
  TaskSpace space_ = TaskSpace::kJoint;
  CartesianTask cartesian_task_ = CartesianTask::kPosition;
  Vector7 rest_ = Vector7::Zero();
  std::optional<JointTrajectory> joints_;
  std::optional<CartesianPath> path_;
  std::vector<int> moving_joints_;
  bool calibration_plan_ = false;
};

/// The task an exercise file describes, joint or Cartesian by its `space:` (the one place that
/// tells them apart); the file is read and checked as load_exercise or load_cartesian_exercise do.
TherapyTask load_therapy_task(const std::string& path, const kinematics::RobotModel& robot);

}  // namespace exoservo::control
