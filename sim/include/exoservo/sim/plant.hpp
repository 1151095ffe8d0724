// The simulated ETS-MARSE with a subject in it: MuJoCo integrates the true rigid-body dynamics
// (generated in memory from the same robot model the controllers load, plus the subject), and this
// class adds what sits between a controller and the joints on real hardware: command delay with
// zero-order hold, actuator lag, torque saturation, the harmonic drives' compliance (the motors'
// rotors sprung to the links, sim/transmission.hpp), encoders on the motor side, friction, the
// subject's passive joints and spasticity, disturbances. MuJoCo stays behind this interface.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "exoservo/core/robot_driver.hpp"
#include "exoservo/kinematics/robot_model.hpp"
#include "exoservo/sim/plant_config.hpp"
#include "exoservo/sim/subject.hpp"

namespace exoservo::sim {

/// The robot the simulator integrates: `robot` (full or diagonal inertias), its links' masses and
/// centres of mass perturbed as `config` says (seeded), with the subject's arm attached.
kinematics::RobotModel make_true_model(const kinematics::RobotModel& robot, const Subject& subject,
                                       const PlantConfig& config, std::uint64_t seed);

/// MJCF text for `model`: one body per link, hinge joints along each frame's z, friction, the
/// subject's passive joints and end stops from `config` and `subject`. Exposed for tests.
std::string make_mjcf(const kinematics::RobotModel& model, const PlantConfig& config, const Subject& subject,
                      double dt);

class SimulatedExoskeleton final : public core::RobotDriver {
 public:
  /// `true_model` from make_true_model; starts at rest at q0. Throws InputError if MuJoCo rejects
  /// the generated model.
  SimulatedExoskeleton(const kinematics::RobotModel& true_model, const PlantConfig& config, const Subject& subject,
                       double dt, const Vector7& q0, std::uint64_t seed);
  ~SimulatedExoskeleton() override;
  SimulatedExoskeleton(const SimulatedExoskeleton&) = delete;
  SimulatedExoskeleton& operator=(const SimulatedExoskeleton&) = delete;

  core::RobotState read() noexcept override;
  void write(const Vector7& tau) noexcept override;
  /// Integrates one tick (dt). Real-time safe.
  void advance() noexcept;
  /// The brakes: engaged (from PlantConfig::brake_engage_s after the first request, or at once:
  /// a robot that powers up braked) or released (at once). The motors still apply what is
  /// written. Real-time safe.
  void set_brake(bool engaged, bool at_once = false) noexcept;
  /// core::RobotDriver: the loop's brake request (a sensor fault).
  void engage_brakes() noexcept override { set_brake(true); }
  bool brake_engaged() const noexcept;

  /// Joint torques of what the rigid-body model lacks (the cuff's pull on the hand), held until
  /// set again and added to the actuators' during each step. Real-time safe.
  void set_applied_torque(const Vector7& tau) noexcept;
  const Vector7& applied_torque() const noexcept;
  /// What each encoder reads when its link is at zero (PlantConfig::encoder_zero_offset; tests).
  const Vector7& encoder_zero_offset() const noexcept;

  double time() const noexcept;
  /// The links' angle and rate (through compliant drives, not what the encoders read).
  Vector7 true_position() const noexcept;
  Vector7 true_velocity() const noexcept;
  /// Torque the actuators put on the joints during the last tick (after delay, lag, saturation):
  /// through compliant drives, the motors' torque on the rotors, not what the springs pass on.
  const Vector7& joint_torque() const noexcept;

  /// MuJoCo's joint-space inertia (without the rotors when the drives are compliant) and bias
  /// force C q̇ + G at the current state (for tests).
  core::Matrix7 mass_matrix() const;
  Vector7 bias_force() const;
  /// Puts the plant at (q, q̇) without advancing time (for tests).
  void set_state(const Vector7& q, const Vector7& dq);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace exoservo::sim
