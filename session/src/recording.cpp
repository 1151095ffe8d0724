#include "exoservo/session/recording.hpp"

#include <fstream>

#include "exoservo/core/error.hpp"
#include "exoservo/core/version.hpp"

namespace exoservo::session {
namespace {

datasets::SupervisorState supervisor_state(control::SafetyState s) noexcept {
  switch (s) {
    case control::SafetyState::kRunning:
      return datasets::SupervisorState::kRunning;
    case control::SafetyState::kHolding:
      return datasets::SupervisorState::kHolding;
    case control::SafetyState::kBraking:
      return datasets::SupervisorState::kBraking;
    case control::SafetyState::kStopped:
      return datasets::SupervisorState::kStopped;
  }
  return datasets::SupervisorState::kStopped;
}

}  // namespace

// The loop's records into joint rows, changes of phase, supervisor and camera state into events,
// the measurements as the tick took them. Real-time safe (the writer's producer side).
class Recording::LoopRecorder final : public control::Recorder {
 public:
  explicit LoopRecorder(datasets::DatasetWriter& writer) : writer_(writer) {}

  void record(const control::TickRecord& r) noexcept override {
    datasets::JointRow row;
    row.t_ns = datasets::to_ns(r.t);
    row.q = r.q;
    row.dq = r.dq;
    row.tau_command = r.tau_command;
    row.tau_sent = r.tau_sent;
    row.supervisor = supervisor_state(r.safety);
    row.fresh = r.fresh;
    writer_.joints(row);
    datasets::EstimateRow estimate;
    estimate.t_ns = row.t_ns;
    for (int i = 0; i < 5; ++i) {
      estimate.gamma[static_cast<std::size_t>(i)] = r.gamma_hat[i];
    }
    writer_.estimate(estimate);
    if (first_ || r.phase != last_.phase) {
      writer_.event(datasets::make_event(row.t_ns, "phase", control::to_string(r.phase)));
    }
    if (!first_ && r.safety != last_.safety) {
      writer_.event(datasets::make_event(row.t_ns, "supervisor", control::to_string(r.safety)));
    }
    if (!first_ && r.fusion != last_.fusion) {
      writer_.event(datasets::make_event(row.t_ns, "camera", adaptive::to_string(r.fusion)));
    }
    // A pause ends in a resume, or in the stop the supervisor's own event already marks.
    if (!first_ && r.paused != last_.paused && (r.paused || r.safety == control::SafetyState::kRunning)) {
      writer_.event(datasets::make_event(row.t_ns, "supervisor", r.paused ? "paused (resistance)" : "resumed"));
    }
    first_ = false;
    last_ = {r.phase, r.safety, r.fusion, r.paused};
  }

  void measurement(double t_arrival, const core::PoseMeasurement& m) noexcept override {
    datasets::MeasurementRow row;
    row.t_arrival_ns = datasets::to_ns(t_arrival);
    row.measurement = m;
    writer_.measurement(row);
  }

 private:
  struct States {
    control::SessionPhase phase = control::SessionPhase::kAcquiring;
    control::SafetyState safety = control::SafetyState::kRunning;
    adaptive::FusionState fusion = adaptive::FusionState::kWaiting;
    bool paused = false;
  };
  datasets::DatasetWriter& writer_;
  States last_;
  bool first_ = true;
};

Recording::Recording(const std::string& dir, const RecordingSource& source) : gamma_true_(source.gamma_true) {
  datasets::DatasetMeta meta;
  meta.exoservo_version = core::version();
  meta.created_utc = datasets::utc_now();
  meta.producer = source.producer;
  meta.seed = source.seed;
  meta.camera = source.camera;
  for (const auto& [role, path] : source.files) {
    meta.files.emplace_back(role, datasets::file_copy(path));
  }
  for (const auto& [role, text] : source.texts) {
    meta.files.emplace_back(role, text);
  }
  meta.files.emplace_back("calibration", source.calibration_yaml);
  datasets::WriterConfig config;
  config.truth = source.truth;
  config.images = source.images;
  config.wait_when_full = source.producer == "sim";  // virtual time: wait for the writer, lose nothing
  writer_ = std::make_unique<datasets::DatasetWriter>(dir, std::move(meta), config);
  recorder_ = std::make_unique<LoopRecorder>(*writer_);
}

Recording::~Recording() = default;

control::Recorder* Recording::recorder() noexcept { return recorder_.get(); }

std::function<void(const core::TruthSample&)> Recording::truth_sink() {
  datasets::DatasetWriter* writer = writer_.get();
  const kinematics::Vector5 gamma = gamma_true_;
  return [writer, gamma](const core::TruthSample& s) {
    datasets::TruthRow row;
    row.t_ns = datasets::to_ns(s.t);
    row.q = s.q;
    row.T_cam_tool = s.T_cam_tool;
    for (int i = 0; i < 5; ++i) {
      row.gamma[static_cast<std::size_t>(i)] = gamma[i];
    }
    writer->truth(row);
  };
}

std::function<void(const vision::Frame&)> Recording::frame_sink() {
  datasets::DatasetWriter* writer = writer_.get();
  return [writer](const vision::Frame& f) { writer->frame(datasets::to_ns(f.t_capture), f.sequence, f.image); };
}

datasets::WriterStats Recording::close(std::optional<std::int64_t> robot_clock_offset_ns) {
  writer_->close(robot_clock_offset_ns);
  return writer_->stats();
}

std::vector<std::pair<std::string, double>> recording_counts(const datasets::WriterStats& w, bool simulated,
                                                             double recorded_seconds) {
  const auto n = [](std::uint64_t v) { return static_cast<double>(v); };
  const double megabytes = n(w.bytes) / 1e6;
  if (!simulated) {
    return {{"joint_rows", n(w.joints)},
            {"measurement_rows", n(w.measurements)},
            {"event_rows", n(w.events)},
            {"estimate_rows", n(w.estimates)},
            {"rows_dropped", n(w.joints_dropped + w.measurements_dropped + w.events_dropped + w.estimates_dropped)},
            {"megabytes", megabytes}};
  }
  const double minutes = recorded_seconds / 60.0;
  return {{"joint_rows", n(w.joints)},
          {"measurement_rows", n(w.measurements)},
          {"event_rows", n(w.events)},
          {"truth_rows", n(w.truth)},
          {"estimate_rows", n(w.estimates)},
          {"images", n(w.images)},
          {"rows_dropped",
           n(w.joints_dropped + w.measurements_dropped + w.events_dropped + w.truth_dropped + w.estimates_dropped)},
          {"images_dropped", n(w.images_dropped)},
          {"megabytes", megabytes},
          {"megabytes_per_recorded_minute", minutes > 0 ? megabytes / minutes : 0.0}};
}

}  // namespace exoservo::session
