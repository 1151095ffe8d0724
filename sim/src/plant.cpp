#include "exoservo/sim/plant.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <optional>
#include <random>

#include "exoservo/core/error.hpp"
#include "exoservo/sim/transmission.hpp"

namespace exoservo::sim {
namespace {

constexpr int kMaxDelay = 8;
constexpr int kElbow = 3;

}  // namespace

struct SimulatedExoskeleton::Impl {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  PlantConfig config;
  Spasticity spasticity;
  double dt = 0.0;
  Vector7 max_torque = Vector7::Zero();
  // Command path: delay line, then the first-order actuator lag, then saturation.
  std::array<Vector7, kMaxDelay + 1> delay_line{};
  int head = 0;
  Vector7 motor = Vector7::Zero();
  double lag_alpha = 1.0;
  Vector7 joint_torque = Vector7::Zero();
  std::optional<HarmonicDrives> drives;  // compliant transmissions; none: rigid
  // Encoders and the velocity estimate.
  Vector7 counts_per_rad = Vector7::Zero();
  Vector7 zero_offset = Vector7::Zero();  // what each encoder reads at the link's zero
  Vector7 q_measured = Vector7::Zero();
  Vector7 dq_measured = Vector7::Zero();
  double velocity_beta = 1.0;
  // Spasticity activation and the disturbance filter.
  double catch_activation = 0.0;
  Vector7 disturbance = Vector7::Zero();
  double disturbance_beta = 1.0;
  double disturbance_scale = 0.0;
  Vector7 applied = Vector7::Zero();  // set_applied_torque: forces of things the model lacks
  std::mt19937_64 rng;
  std::normal_distribution<double> normal{0.0, 1.0};
  // The brakes: requested (at brake_requested, s) or released; holding once engaged. A flag of its
  // own: a robot braked at once at power-up (t = 0) is requested "engage_s ago", a negative time.
  bool brake_on = false;
  double brake_requested = 0.0;
  bool brake_holding = false;
  Vector7 frictionloss = Vector7::Zero();  // the joints' own Coulomb friction, restored on release
  std::array<mjtNum, mjNREF * core::kDof> solref{};
  std::array<mjtNum, mjNIMP * core::kDof> solimp{};

  ~Impl() {
    if (d != nullptr) {
      mj_deleteData(d);
    }
    if (m != nullptr) {
      mj_deleteModel(m);
    }
  }

  Vector7 qpos() const noexcept { return Eigen::Map<const Vector7>(d->qpos); }
  Vector7 qvel() const noexcept { return Eigen::Map<const Vector7>(d->qvel); }
  // What the motor-side encoders turn with: the rotors, or the links through a rigid drive.
  Vector7 sensed_position() const noexcept { return drives ? drives->rotor_position() : qpos(); }
  Vector7 sensed_velocity() const noexcept { return drives ? drives->rotor_velocity() : qvel(); }

  Vector7 quantize(const Vector7& q) const noexcept {
    Vector7 out = q;
    for (int j = 0; j < core::kDof; ++j) {
      if (counts_per_rad[j] > 0.0) {
        out[j] = std::round(q[j] * counts_per_rad[j]) / counts_per_rad[j];
      }
    }
    return out;
  }

  // A rigid drive's brake: MuJoCo's friction loss is a constraint, it stops the joint and holds it
  // against up to this torque, as a friction brake does. A brake does not creep: MuJoCo's default
  // soft friction constraint (20 ms, impedance 0.9–0.95) lets a loaded joint slip at a steady
  // rate; this one is as hard as the time step allows.
  void hold_links() noexcept {
    Eigen::Map<Vector7>(m->dof_frictionloss) = config.brake_holding_factor * max_torque;
    for (int j = 0; j < core::kDof; ++j) {
      m->dof_solref[mjNREF * j] = 2.0 * dt;
      m->dof_solref[mjNREF * j + 1] = 1.0;
      m->dof_solimp[mjNIMP * j] = 0.9999;
      m->dof_solimp[mjNIMP * j + 1] = 0.9999;
    }
  }

  // Resistance to elbow extension (stretch): velocity-dependent part plus the catch.
  double spastic_torque(double elbow_velocity) noexcept {
    const double stretch = -elbow_velocity;
    const double excess = std::max(0.0, stretch - spasticity.threshold_speed);
    const double target = excess > 0.0 ? 1.0 : 0.0;
    const double tau = target > catch_activation ? spasticity.onset_s : spasticity.release_s;
    catch_activation += (1.0 - std::exp(-dt / tau)) * (target - catch_activation);
    if (stretch <= 0.0) {
      return 0.0;
    }
    return spasticity.gain * excess + spasticity.catch_torque * catch_activation;
  }
};

SimulatedExoskeleton::SimulatedExoskeleton(const kinematics::RobotModel& true_model, const PlantConfig& config,
                                           const Subject& subject, double dt, const Vector7& q0, std::uint64_t seed)
    : impl_(std::make_unique<Impl>()) {
  if (!(dt > 0.0)) {
    throw InputError("simulated exoskeleton: the tick must be positive");
  }
  if (config.command_delay_ticks < 0 || config.command_delay_ticks > kMaxDelay) {
    throw InputError("simulated exoskeleton: command delay must be 0.." + std::to_string(kMaxDelay) + " ticks");
  }
  Impl& s = *impl_;
  s.config = config;
  s.spasticity = subject.spasticity;
  s.spasticity.enabled = subject.spasticity.enabled && config.spasticity;
  s.dt = dt;
  s.rng.seed(seed ^ 0x9e3779b97f4a7c15ULL);
  // Their own stream, so that turning them on leaves the disturbance's draws as they were.
  std::mt19937_64 offset_rng(seed ^ 0x7a65726f6f6666ULL);
  std::uniform_real_distribution<double> offset(-config.encoder_zero_offset, config.encoder_zero_offset);
  for (int j = 0; j < core::kDof; ++j) {
    s.zero_offset[j] = config.encoder_zero_offset > 0.0 ? offset(offset_rng) : 0.0;
  }

  const std::string xml = make_mjcf(true_model, config, subject, dt);
  // mjVFS is large (about 2 MB); it lives on the heap only while the model compiles.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "exoservo_plant.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0) {
    throw InputError("simulated exoskeleton: MuJoCo's virtual file system refused the model");
  }
  const int index = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[index], xml.data(), xml.size());
  char error[1024] = "";
  s.m = mj_loadXML(name, vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (s.m == nullptr) {
    throw InputError(std::string("simulated exoskeleton: MuJoCo rejected the generated model: ") + error);
  }
  s.d = mj_makeData(s.m);

  for (int j = 0; j < core::kDof; ++j) {
    s.max_torque[j] = true_model.joints[static_cast<std::size_t>(j)].limits.max_torque;
    s.counts_per_rad[j] = config.encoder_counts_per_rev[j] / (2.0 * core::kPi);
  }
  s.lag_alpha = config.actuator_time_constant > 0.0 ? 1.0 - std::exp(-dt / config.actuator_time_constant) : 1.0;
  s.velocity_beta = 1.0 - std::exp(-2.0 * core::kPi * config.velocity_filter_hz * dt);
  s.disturbance_beta = 1.0 - std::exp(-2.0 * core::kPi * config.disturbance_bandwidth_hz * dt);
  // Input scaled so the filtered noise has the configured standard deviation: for
  // y ← (1−β) y + β x, var y = β / (2 − β) var x.
  s.disturbance_scale = std::sqrt((2.0 - s.disturbance_beta) / s.disturbance_beta);
  s.frictionloss = Eigen::Map<const Vector7>(s.m->dof_frictionloss);
  std::copy(s.m->dof_solref, s.m->dof_solref + mjNREF * core::kDof, s.solref.begin());
  std::copy(s.m->dof_solimp, s.m->dof_solimp + mjNIMP * core::kDof, s.solimp.begin());
  if (config.transmission) {
    TransmissionParameters p;
    for (int j = 0; j < core::kDof; ++j) {
      p.rotor_inertia[j] = true_model.joints[static_cast<std::size_t>(j)].armature;
    }
    p.stiffness = config.transmission_stiffness;
    p.lost_motion = config.transmission_lost_motion;
    p.damping_ratio = config.transmission_damping_ratio;
    p.coulomb = config.coulomb;
    p.viscous = config.viscous;
    // Each link's inertia about its axis at q0 as a torque on its joint alone sees it, the other
    // joints free, 1 / (M⁻¹)_jj (MuJoCo's model has no rotors in it): the least, so the fastest
    // ringing the tick must resolve.
    Eigen::Map<Vector7>(s.d->qpos) = q0;
    mj_forward(s.m, s.d);
    s.drives.emplace(p, mass_matrix().inverse().diagonal().cwiseInverse(), dt);
  }
  set_state(q0, Vector7::Zero());
}

SimulatedExoskeleton::~SimulatedExoskeleton() = default;

void SimulatedExoskeleton::set_state(const Vector7& q, const Vector7& dq) {
  Impl& s = *impl_;
  Eigen::Map<Vector7>(s.d->qpos) = q;
  Eigen::Map<Vector7>(s.d->qvel) = dq;
  mj_forward(s.m, s.d);
  if (s.drives) {
    // At rest, the drives pass what holds the links: M q̈ = passive + applied + drive − bias = 0.
    const Vector7 load = Eigen::Map<const Vector7>(s.d->qfrc_bias) - Eigen::Map<const Vector7>(s.d->qfrc_passive) -
                         s.applied;
    s.drives->reset(q, dq, load);
  }
  s.q_measured = s.quantize(s.sensed_position() + s.zero_offset);
  s.dq_measured = dq;
}

core::RobotState SimulatedExoskeleton::read() noexcept {
  core::RobotState state;
  state.t = impl_->d->time;
  state.q = impl_->q_measured;
  state.dq = impl_->dq_measured;
  state.tau = impl_->joint_torque;
  return state;
}

void SimulatedExoskeleton::write(const Vector7& tau) noexcept {
  impl_->delay_line[static_cast<std::size_t>(impl_->head)] = tau;
}

void SimulatedExoskeleton::advance() noexcept {
  Impl& s = *impl_;
  // The command written `delay` ticks ago acts during this whole tick (zero-order hold).
  const int delay = s.config.command_delay_ticks;
  const int slot = (s.head - delay + kMaxDelay + 1) % (kMaxDelay + 1);
  const Vector7 command = s.delay_line[static_cast<std::size_t>(slot)];
  const Vector7 latest = s.delay_line[static_cast<std::size_t>(s.head)];
  s.head = (s.head + 1) % (kMaxDelay + 1);
  s.delay_line[static_cast<std::size_t>(s.head)] = latest;  // the last command is held until a new one

  s.motor += s.lag_alpha * (command - s.motor);
  s.joint_torque = s.config.torque_saturation ? s.motor.cwiseMax(-s.max_torque).cwiseMin(s.max_torque) : s.motor;

  Vector7 external = Vector7::Zero();
  if (s.spasticity.enabled) {
    external[kElbow] = s.spastic_torque(s.d->qvel[kElbow]);
  }
  if (s.config.disturbance) {
    for (int j = 0; j < core::kDof; ++j) {
      const double x = s.config.disturbance_std[j] * s.disturbance_scale * s.normal(s.rng);
      s.disturbance[j] += s.disturbance_beta * (x - s.disturbance[j]);
    }
    external += s.disturbance;
  }
  // Through compliant drives the links feel the springs, wound by the rotors' motion up to now.
  const Vector7 drive = s.drives ? s.drives->torque_on_link(s.qpos(), s.qvel()) : s.joint_torque;
  Eigen::Map<Vector7>(s.d->qfrc_applied) = drive + external + s.applied;
  if (s.brake_on && !s.brake_holding && s.d->time >= s.brake_requested + s.config.brake_engage_s) {
    s.brake_holding = true;
    if (s.drives) {  // on the motor shafts, holding the links through the drives' springs
      s.drives->engage_brakes(s.config.brake_holding_factor * s.max_torque);
    } else {
      s.hold_links();
    }
  }
  mj_step(s.m, s.d);
  if (s.drives) {
    s.drives->advance(s.joint_torque, drive);
  }

  const Vector7 q_new = s.quantize(s.sensed_position() + s.zero_offset);
  const Vector7 raw_velocity = (q_new - s.q_measured) / s.dt;
  s.dq_measured += s.velocity_beta * (raw_velocity - s.dq_measured);
  if (s.config.ideal_velocity) {
    s.dq_measured = s.sensed_velocity();
  }
  s.q_measured = q_new;
}

void SimulatedExoskeleton::set_brake(bool engaged, bool at_once) noexcept {
  Impl& s = *impl_;
  if (engaged && !s.brake_on) {
    s.brake_on = true;
    s.brake_requested = at_once ? s.d->time - s.config.brake_engage_s : s.d->time;
  } else if (!engaged && s.brake_on) {
    s.brake_on = false;
    s.brake_holding = false;
    if (s.drives) {
      s.drives->release_brakes();
    }
    Eigen::Map<Vector7>(s.m->dof_frictionloss) = s.frictionloss;
    std::copy(s.solref.begin(), s.solref.end(), s.m->dof_solref);
    std::copy(s.solimp.begin(), s.solimp.end(), s.m->dof_solimp);
  }
}

void SimulatedExoskeleton::set_applied_torque(const Vector7& tau) noexcept { impl_->applied = tau; }
const Vector7& SimulatedExoskeleton::applied_torque() const noexcept { return impl_->applied; }

const Vector7& SimulatedExoskeleton::encoder_zero_offset() const noexcept { return impl_->zero_offset; }

bool SimulatedExoskeleton::brake_engaged() const noexcept { return impl_->brake_holding; }

double SimulatedExoskeleton::time() const noexcept { return impl_->d->time; }
Vector7 SimulatedExoskeleton::true_position() const noexcept { return impl_->qpos(); }
Vector7 SimulatedExoskeleton::true_velocity() const noexcept { return impl_->qvel(); }
const Vector7& SimulatedExoskeleton::joint_torque() const noexcept { return impl_->joint_torque; }

core::Matrix7 SimulatedExoskeleton::mass_matrix() const {
  const Impl& s = *impl_;
  Eigen::Matrix<double, core::kDof, core::kDof, Eigen::RowMajor> M;
  mj_fullM(s.m, M.data(), s.d->qM);
  return M;
}

Vector7 SimulatedExoskeleton::bias_force() const { return Eigen::Map<const Vector7>(impl_->d->qfrc_bias); }

}  // namespace exoservo::sim
