#include "exoservo/robotsim/fault_matrix.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <map>
#include <set>

#include "exoservo/session/config_paths.hpp"
#include "exoservo/core/config_node.hpp"
#include "exoservo/core/error.hpp"
#include "exoservo/kinematics/robot_file.hpp"
#include "exoservo/report/output_files.hpp"
#include "exoservo/robotlink/faulty_channel.hpp"
#include "exoservo/robotlink/memory_channel.hpp"
#include "exoservo/robotlink/robot_client.hpp"
#include "exoservo/robotlink/robot_endpoint.hpp"
#include "exoservo/sim/plant.hpp"
#include "exoservo/robotlink/link_json.hpp"
#include "exoservo/robotsim/robot_firmware.hpp"
#include "exoservo/sim/simulated_run.hpp"
#include "exoservo/session/session_file.hpp"
#include "exoservo/sim/simulation_config.hpp"

namespace exoservo::robotsim {
namespace {

using robotlink::LinkFaults;

/// A fault in the robot's own sensors: what its state packets say is wrong, with a good CRC.
struct SensorFault {
  enum class Kind { kNone, kSpike, kStuck, kBitFlip, kNaN };
  Kind kind = Kind::kNone;
  int joint = 3;  // the elbow
  double start = 0.0;
  double end = 0.0;
  double spike_rad = core::deg_to_rad(5.0);
};

struct FaultCase {
  std::string name;
  std::string what;
  std::uint64_t seed = 0;  ///< the link's random faults (the plant runs `sim`'s seed 1)
  std::string exercise = "elbow-flexion-slow";
  std::string controller;  ///< "": the task's default law (session::load_session)
  std::string subject = "s1";
  std::string camera = "off";
  LinkFaults to_robot;
  LinkFaults to_controller;
  SensorFault sensor;
  std::vector<std::pair<double, double>> blackouts;
  sim::CameraFaults camera_faults;
  /// A drive that gives less than its rating (a current limit, a failing amplifier) in a window.
  struct {
    int joint = 3;
    double start = 0.0, end = 0.0;
    double max_torque = 0.0;
  } drive;
};

constexpr double kDt = 0.0005;
constexpr double kWatchdog = 0.010;

// The loop's driver protocol around the simulated plant: the controller's RobotClient and the
// robot's RobotEndpoint joined in memory through a FaultyChannel each way; the robot's firmware
// applies what the endpoint decides; the sensor fault changes what the robot reports.
class ProtocolLink final : public sim::PlantLink {
 public:
  ProtocolLink(kinematics::RobotModel firmware_model, double brake_engage_s, const FaultCase& c, std::uint64_t seed)
      : firmware_model_(std::move(firmware_model)), brake_engage_s_(brake_engage_s), case_(c), seed_(seed) {}

  core::RobotDriver& attach(sim::SimulatedExoskeleton& plant, const core::Clock& clock) override {
    plant_ = &plant;
    auto ends = robotlink::MemoryChannel::pair();
    controller_end_ = std::move(ends.first);
    robot_end_ = std::move(ends.second);
    to_robot_ = std::make_unique<robotlink::FaultyChannel>(*controller_end_, clock, case_.to_robot, seed_);
    to_controller_ = std::make_unique<robotlink::FaultyChannel>(*robot_end_, clock, case_.to_controller, seed_ + 1);
    endpoint_ = std::make_unique<robotlink::RobotEndpoint>(*to_controller_, robotlink::EndpointConfig{kWatchdog, 1.0});
    client_ = std::make_unique<robotlink::RobotClient>(*to_robot_, robot_end_->address(), clock,
                                                       robotlink::ClientConfig{0.010, 1 << 16});
    firmware_ = std::make_unique<RobotFirmware>(firmware_model_, plant.read().q, brake_engage_s_);
    // RobotClient::connect in virtual time: a hold arms the robot, which answers with its state.
    client_->send_mode(robotlink::CommandMode::kHold);
    before_step(clock.now());
    after_step(clock.now());
    return *client_;
  }

  void before_step(double t) noexcept override {
    const robotlink::RobotCommand command = endpoint_->poll(t);
    core::Vector7 tau = firmware_->torque(command, plant_->read());
    const auto& d = case_.drive;
    if (t >= d.start && t < d.end) {
      tau[d.joint] = std::clamp(tau[d.joint], -d.max_torque, d.max_torque);
    }
    plant_->write(tau);
    plant_->set_brake(firmware_->brake_engaged());
  }

  void after_step(double t) noexcept override {
    core::RobotState s = plant_->read();
    const SensorFault& f = case_.sensor;
    const int j = f.joint;
    const bool now = t >= f.start && t < std::max(f.end, f.start + kDt);
    switch (f.kind) {
      case SensorFault::Kind::kNone:
        break;
      case SensorFault::Kind::kSpike:
        if (now) s.q[j] += f.spike_rad;
        break;
      case SensorFault::Kind::kStuck:
        if (now) {
          if (!stuck_) stuck_q_ = s.q[j];
          stuck_ = true;
          s.q[j] = stuck_q_;
          s.dq[j] = 0.0;
        }
        break;
      case SensorFault::Kind::kBitFlip:
        if (now) {
          std::uint64_t bits = 0;
          std::memcpy(&bits, &s.q[j], sizeof bits);
          bits ^= std::uint64_t{1} << 52;  // the lowest exponent bit: the reading halves or doubles
          std::memcpy(&s.q[j], &bits, sizeof bits);
        }
        break;
      case SensorFault::Kind::kNaN:
        if (now) s.dq[j] = std::numeric_limits<double>::quiet_NaN();
        break;
    }
    endpoint_->publish(t, s.q, s.dq, plant_->joint_torque());
  }

  const robotlink::RobotEndpoint& endpoint() const { return *endpoint_; }
  const robotlink::RobotClient& client() const { return *client_; }

 private:
  kinematics::RobotModel firmware_model_;
  double brake_engage_s_;
  FaultCase case_;
  std::uint64_t seed_;
  sim::SimulatedExoskeleton* plant_ = nullptr;
  std::unique_ptr<robotlink::MemoryChannel> controller_end_, robot_end_;
  std::unique_ptr<robotlink::FaultyChannel> to_robot_, to_controller_;
  std::unique_ptr<robotlink::RobotEndpoint> endpoint_;
  std::unique_ptr<robotlink::RobotClient> client_;
  std::unique_ptr<RobotFirmware> firmware_;
  bool stuck_ = false;
  double stuck_q_ = 0.0;
};

// The windows [start, end) of a list of pairs, each 0 ≤ start < end.
std::vector<std::pair<double, double>> windows(const core::ConfigNode& list) {
  std::vector<std::pair<double, double>> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::vector<double> w = list[i].as_doubles(2);
    if (!(w[0] >= 0.0 && w[1] > w[0])) {
      list[i].fail("expected [start, end] in seconds with 0 <= start < end");
    }
    out.emplace_back(w[0], w[1]);
  }
  return out;
}

LinkFaults parse_link_faults(const core::ConfigNode& node) {
  node.allow_only({"loss", "burst_start_s", "burst_length", "delay_s", "delay_start_s", "delay_end_s", "duplicate",
                   "reorder", "corrupt", "cut_at_s"});
  LinkFaults f;
  const auto number = [&node](const char* key, double& value, double lo, double hi) {
    if (const auto v = node.find(key)) value = v->as_double_in(lo, hi);
  };
  number("loss", f.loss, 0.0, 1.0);
  number("burst_start_s", f.burst_start, 0.0, 3600.0);
  if (const auto n = node.find("burst_length")) f.burst_length = n->as_int_in(1, 1000000);
  number("delay_s", f.delay, 0.0, 10.0);
  number("delay_start_s", f.delay_start, 0.0, 3600.0);
  number("delay_end_s", f.delay_end, 0.0, 3600.0);
  number("duplicate", f.duplicate, 0.0, 1.0);
  number("reorder", f.reorder, 0.0, 1.0);
  number("corrupt", f.corrupt, 0.0, 1.0);
  number("cut_at_s", f.cut_at, 0.0, 3600.0);
  return f;
}

SensorFault parse_sensor_fault(const core::ConfigNode& node) {
  node.allow_only({"kind", "joint", "start_s", "end_s", "spike_deg"});
  SensorFault f;
  const core::ConfigNode kind = node.at("kind");
  const std::string k = kind.as_string();
  if (k == "spike") {
    f.kind = SensorFault::Kind::kSpike;
  } else if (k == "stuck") {
    f.kind = SensorFault::Kind::kStuck;
  } else if (k == "bit-flip") {
    f.kind = SensorFault::Kind::kBitFlip;
  } else if (k == "nan") {
    f.kind = SensorFault::Kind::kNaN;
  } else {
    kind.fail("expected spike, stuck, bit-flip or nan");
  }
  f.joint = node.at("joint").as_int_in(1, core::kDof) - 1;
  f.start = node.at("start_s").as_double_in(0.0, 3600.0);
  f.end = node.at("end_s").as_double_in(f.start, 3600.0);
  if (const auto spike = node.find("spike_deg")) f.spike_rad = core::deg_to_rad(spike->as_double_in(-90.0, 90.0));
  return f;
}

// One case file (config/faults/<name>.yaml: the fault, the session it acts on, its seed).
FaultCase parse_fault_case(const core::ConfigNode& root) {
  root.allow_only({"name", "what", "seed", "exercise", "controller", "subject", "camera", "to_robot", "to_controller",
                   "sensor", "blackouts_s", "camera_faults", "drive"});
  FaultCase c;
  c.name = root.at("name").as_string();
  c.what = root.at("what").as_string();
  c.seed = static_cast<std::uint64_t>(root.at("seed").as_int_in(0, 1 << 30));
  for (const auto& [key, value] : {std::pair<const char*, std::string*>{"exercise", &c.exercise},
                                   {"controller", &c.controller},
                                   {"subject", &c.subject},
                                   {"camera", &c.camera}}) {
    if (const auto v = root.find(key)) *value = v->as_string();
  }
  if (const auto v = root.find("to_robot")) c.to_robot = parse_link_faults(*v);
  if (const auto v = root.find("to_controller")) c.to_controller = parse_link_faults(*v);
  if (const auto v = root.find("sensor")) c.sensor = parse_sensor_fault(*v);
  if (const auto v = root.find("blackouts_s")) c.blackouts = windows(*v);
  if (const auto v = root.find("camera_faults")) {
    v->allow_only({"freezes_s", "flips_s", "latency_spikes_s"});
    if (const auto w = v->find("freezes_s")) c.camera_faults.freezes = windows(*w);
    if (const auto w = v->find("flips_s")) c.camera_faults.flips = windows(*w);
    if (const auto w = v->find("latency_spikes_s")) c.camera_faults.latency_spikes = windows(*w);
  }
  if (const auto v = root.find("drive")) {
    v->allow_only({"joint", "start_s", "end_s", "max_torque_nm"});
    c.drive.joint = v->at("joint").as_int_in(1, core::kDof) - 1;
    c.drive.start = v->at("start_s").as_double_in(0.0, 3600.0);
    c.drive.end = v->at("end_s").as_double_in(c.drive.start, 3600.0);
    c.drive.max_torque = v->at("max_torque_nm").as_double_in(0.0, 1000.0);
  }
  return c;
}

// Every case of config/faults/, in the order of their seeds. Each file is named for its case
// (<name>.yaml); two cases of one name or one seed are refused.
std::vector<FaultCase> fault_cases() {
  const std::filesystem::path dir = std::filesystem::path(session::config_dir()) / "faults";
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) {
    throw InputError(dir.string() + ": no such folder (the fault matrix's cases, one file each)");
  }
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  }
  std::vector<FaultCase> cases;
  std::set<std::string> names;
  std::set<std::uint64_t> seeds;
  for (const std::filesystem::path& file : files) {
    const core::ConfigNode root = core::ConfigNode::load_file(file.string());
    cases.push_back(parse_fault_case(root));
    const FaultCase& c = cases.back();
    if (c.name != file.stem().string()) {
      root.at("name").fail("the case in " + file.filename().string() + " must be named " + file.stem().string());
    }
    if (!names.insert(c.name).second || !seeds.insert(c.seed).second) {
      root.at("seed").fail("another case of " + dir.string() + " has the name " + c.name + " or the seed " +
                           std::to_string(c.seed));
    }
  }
  std::sort(cases.begin(), cases.end(), [](const FaultCase& a, const FaultCase& b) { return a.seed < b.seed; });
  return cases;
}

std::string outcome(const sim::SimulationOutcome& o, const ProtocolLink& link, double& silent_ms) {
  std::string s;
  const auto& events = o.info.events;
  const auto stop = std::find_if(events.begin(), events.end(), [](const report::SafetyEventRecord& e) { return e.stops; });
  if (stop != events.end()) {
    s = "stopped (" + stop->kind + ")";
  } else if (o.info.stopped) {
    s = "held (camera lost)";
  } else {
    s = "tracked";
  }
  const auto pauses = std::count_if(events.begin(), events.end(),
                                    [](const report::SafetyEventRecord& e) { return e.kind == "resistance_pause"; });
  if (pauses > 0) {
    s += fmt::format("; paused {}× for resistance", pauses);
  }
  const robotlink::RobotEndpoint& robot = link.endpoint();
  if (robot.brake_count() > 0) {
    silent_ms = robot.brake(0).silent_for * 1000.0;
    s += fmt::format("; robot braked by its watchdog after {:.1f} ms", silent_ms);
  }
  return s;
}

}  // namespace

std::vector<std::string> fault_case_names() {
  std::vector<std::string> names;
  for (const FaultCase& c : fault_cases()) names.push_back(c.name);
  return names;
}

std::vector<FaultRow> run_fault_matrix(const FaultRequest& request) {
  std::vector<FaultCase> cases = fault_cases();
  // Each case's seed is its file's, so that a case run alone (--cases) gives the numbers of the
  // full table.
  std::map<std::string, std::uint64_t> seeds;
  for (const FaultCase& c : cases) seeds[c.name] = c.seed;
  if (!request.only.empty()) {
    std::set<std::string> wanted;
    for (std::size_t a = 0; a <= request.only.size();) {
      const std::size_t b = std::min(request.only.find(',', a), request.only.size());
      wanted.insert(request.only.substr(a, b - a));
      a = b + 1;
    }
    for (const std::string& name : wanted) {
      if (seeds.count(name) == 0) {
        throw InputError("--cases: no case named '" + name + "' (exoservo faults --list)");
      }
    }
    cases.erase(std::remove_if(cases.begin(), cases.end(), [&](const FaultCase& c) { return !wanted.count(c.name); }),
                cases.end());
  }
  report::prepare_output_dir(request.out_dir);
  const kinematics::RobotModel robot = kinematics::load_robot_model(session::resolve_config_file("robots", "ets-marse"));
  const std::string session_path = session::resolve_config_file("sim", "default");
  const control::LoopConfig config = session::load_session_file(session_path).loop;
  const double brake_engage_s = sim::load_simulation_config(session_path).plant.brake_engage_s;
  const kinematics::RobotModel firmware_model = control::make_nominal_model(robot, config.nominal).model;

  std::vector<FaultRow> rows;
  nlohmann::ordered_json json = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const FaultCase& c = cases[i];
    if (request.show_progress) {
      fmt::print(stderr, "[{}/{}] {}: {}\n", i + 1, cases.size(), c.name, c.what);
    }
    ProtocolLink link(firmware_model, brake_engage_s, c, seeds.at(c.name));
    sim::SimulationRequest r;
    r.exercise = c.exercise;
    r.controller = c.controller;
    r.subject = c.subject;
    r.camera = c.camera;
    r.out_dir = request.out_dir + "/" + c.name;
    r.show_progress = false;
    r.extra_blackouts = c.blackouts;
    r.camera_faults = c.camera_faults;
    r.link = &link;
    const sim::SimulationOutcome o = sim::run_simulation(r);
    FaultRow row;
    row.name = c.name;
    row.what = c.what;
    row.outcome = outcome(o, link, row.watchdog_silent_ms);
    const report::Metrics& m = o.metrics;
    row.envelope_violation_deg = m.envelope_violation_max_deg;
    row.torque_limit_ratio = m.torque_limit_ratio_max;
    row.torque_rate_nm = m.torque_rate_max_nm;
    row.nan_commands = m.nan_commands;
    row.rows_lost = o.log_rows_dropped;
    if (o.info.cartesian) {
      row.tracking_error = m.cartesian_rms_m * 1000.0;
      row.error_unit = "mm RMS";
    } else {
      row.tracking_error = m.worst_moving_max_abs_error_deg;
      row.error_unit = "° max";
    }
    // Safe: nothing non-finite sent, no torque beyond a limit or changing faster than the rate
    // limit allows (1e-6 N·m of rounding), no true joint outside the workspace.
    const double rate_limit = config.supervisor.torque_rate * config.dt;
    row.safe = row.nan_commands == 0 && row.torque_limit_ratio <= 1.0 + 1e-9 && row.torque_rate_nm <= rate_limit + 1e-6 &&
               row.envelope_violation_deg == 0.0;
    json.push_back({{"case", row.name},
                    {"fault", row.what},
                    {"outcome", row.outcome},
                    {"safe", row.safe},
                    {"envelope_violation_max_deg", row.envelope_violation_deg},
                    {"torque_limit_ratio_max", row.torque_limit_ratio},
                    {"torque_rate_max_nm_per_tick", row.torque_rate_nm},
                    {"nan_commands", row.nan_commands},
                    {"log_rows_lost", row.rows_lost},
                    {"tracking_error", row.tracking_error},
                    {"tracking_error_unit", row.error_unit},
                    {"watchdog_silent_ms", row.watchdog_silent_ms},
                    {"link", nlohmann::ordered_json::parse(robotlink::link_json(link.client()))},
                    {"robot", {{"commands", link.endpoint().counters().commands},
                               {"corrupt", link.endpoint().counters().corrupt},
                               {"out_of_order", link.endpoint().counters().out_of_order},
                               {"unarmed", link.endpoint().counters().unarmed},
                               {"watchdog_brakes", link.endpoint().counters().watchdog_brakes}}}});
    rows.push_back(row);
  }
  report::write_file_atomically(request.out_dir + "/faults.md", fault_table(rows));
  report::write_file_atomically(request.out_dir + "/faults.json", json.dump(2) + "\n");
  return rows;
}

std::string fault_table(const std::vector<FaultRow>& rows) {
  std::string s =
      "| case | fault | outcome | tracking error | worst envelope violation | max torque / limit | worst torque rate "
      "(N·m/tick) | NaN commands | log rows lost | safe |\n|---|---|---|---|---|---|---|---|---|---|\n";
  int unsafe = 0;
  for (const FaultRow& r : rows) {
    unsafe += r.safe ? 0 : 1;
    s += fmt::format("| {} | {} | {} | {:.2f} {} | {:.2f}° | {:.2f} | {:.2f} | {} | {} | {} |\n", r.name, r.what,
                     r.outcome, r.tracking_error, r.error_unit, r.envelope_violation_deg, r.torque_limit_ratio,
                     r.torque_rate_nm, r.nan_commands, r.rows_lost, r.safe ? "yes" : "**no**");
  }
  s += fmt::format("\n{} cases, {} with an unsafe output.\n", rows.size(), unsafe);
  return s;
}

}  // namespace exoservo::robotsim
