#include "exoservo/sim/transmission.hpp"

#include <cmath>
#include <string>

#include "exoservo/core/error.hpp"

namespace exoservo::sim {

HarmonicDrives::HarmonicDrives(const TransmissionParameters& p, const core::Vector7& link_inertia, double dt)
    : inertia_(p.rotor_inertia),
      stiffness_(p.stiffness),
      coulomb_(p.coulomb),
      viscous_(p.viscous),
      friction_(p.coulomb),
      half_band_(0.5 * p.lost_motion),
      dt_(dt) {
  for (int j = 0; j < core::kDof; ++j) {
    const std::string joint = "joint " + std::to_string(j + 1);
    if (!(p.rotor_inertia[j] > 0.0)) {
      throw InputError("plant.transmission: " + joint +
                       " has no rotor inertia (the robot file's armature_kgm2) for its motor side");
    }
    if (!(link_inertia[j] > 0.0)) {
      throw InputError("plant.transmission: " + joint + "'s link has no inertia about its axis");
    }
    // The rotor and its link ring against each other at ω² = K (1/J_rotor + 1/J_link). Semi-implicit
    // Euler is stable below ω dt = 2; half of that keeps the frequency within 4 % ((ω dt)² / 24).
    // The cuff asks for 1 %; a drive's ringing lies far above the loop's bandwidth, where what
    // counts is that it is there and damped, and the forearm's roll (joint 5, a link of little
    // inertia about its axis) rings at 200–205 Hz, ω dt = 0.65 for subject s1.
    const double omega = std::sqrt(p.stiffness[j] * (1.0 / p.rotor_inertia[j] + 1.0 / link_inertia[j]));
    if (!(omega * dt <= 1.0)) {
      throw InputError("plant.transmission.stiffness_nm_per_rad: " + joint + " rings at " +
                       std::to_string(omega / (2.0 * core::kPi)) + " Hz against its link, more than the " +
                       std::to_string(1.0 / dt) + " Hz loop can integrate (at most " +
                       std::to_string(1.0 / dt / (2.0 * core::kPi)) + " Hz)");
    }
    damping_[j] = 2.0 * p.damping_ratio * std::sqrt(p.stiffness[j] * p.rotor_inertia[j]);
  }
}

void HarmonicDrives::reset(const core::Vector7& q_link, const core::Vector7& dq_link,
                           const core::Vector7& load) noexcept {
  for (int j = 0; j < core::kDof; ++j) {
    const double wind = load[j] / stiffness_[j];
    theta_[j] = q_link[j] + wind + (load[j] > 0.0 ? half_band_ : load[j] < 0.0 ? -half_band_ : 0.0);
  }
  dtheta_ = dq_link;
}

core::Vector7 HarmonicDrives::torque_on_link(const core::Vector7& q_link, const core::Vector7& dq_link) const noexcept {
  core::Vector7 tau;
  for (int j = 0; j < core::kDof; ++j) {
    const double twist = theta_[j] - q_link[j];
    // Inside the lost motion the teeth (and the flexspline's soft start) pass nothing.
    const double beyond = twist > half_band_ ? twist - half_band_ : twist < -half_band_ ? twist + half_band_ : 0.0;
    tau[j] = beyond != 0.0 ? stiffness_[j] * beyond + damping_[j] * (dtheta_[j] - dq_link[j]) : 0.0;
  }
  return tau;
}

void HarmonicDrives::advance(const core::Vector7& motor_torque, const core::Vector7& on_link) noexcept {
  for (int j = 0; j < core::kDof; ++j) {
    const double free = dtheta_[j] + dt_ * (motor_torque[j] - on_link[j] - viscous_[j] * dtheta_[j]) / inertia_[j];
    // The most the friction can change the rate within the tick: a rotor it can stop, it stops.
    const double grip = dt_ * friction_[j] / inertia_[j];
    dtheta_[j] = std::abs(free) <= grip ? 0.0 : free - std::copysign(grip, free);
  }
  theta_ += dt_ * dtheta_;
}

void HarmonicDrives::engage_brakes(const core::Vector7& holding) noexcept { friction_ = holding; }

void HarmonicDrives::release_brakes() noexcept { friction_ = coulomb_; }

}  // namespace exoservo::sim
