#include "replay_session.hpp"

#include <fmt/core.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <deque>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>
#include <map>
#include <optional>

#include "config_paths.hpp"
#include "exoservo/control/controller_file.hpp"
#include "exoservo/control/session_loop.hpp"
#include "exoservo/core/config_node.hpp"
#include "exoservo/core/error.hpp"
#include "exoservo/datasets/reader.hpp"
#include "exoservo/kinematics/robot_file.hpp"
#include "exoservo/report/html_report.hpp"
#include "exoservo/report/output_files.hpp"
#include "exoservo/report/svg_plot.hpp"
#include "exoservo/sim/camera_rig.hpp"
#include "exoservo/vision/camera_file.hpp"
#include "exoservo/vision/tag_bundle.hpp"
#include "exoservo/vision/tag_tracker.hpp"
#include "progress_bar.hpp"
#include "session_config.hpp"

namespace exoservo::apps {
namespace {

namespace fs = std::filesystem;
using datasets::from_ns;
using datasets::to_ns;

// The dataset's copies of the files its session read, written out for the loaders (which read
// files), removed again when the replay ends.
class ExtractedFiles {
 public:
  ExtractedFiles(const std::string& dataset, const datasets::DatasetMeta& meta)
      : dataset_(dataset), dir_(fs::temp_directory_path() / ("exoservo-replay-" + std::to_string(getpid()))) {
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    for (const auto& [role, text] : meta.files) {
      std::ofstream(dir_ / (role + ".yaml")) << text;
      roles_.push_back(role);
    }
  }
  ~ExtractedFiles() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  ExtractedFiles(const ExtractedFiles&) = delete;
  ExtractedFiles& operator=(const ExtractedFiles&) = delete;
  bool has(const std::string& role) const {
    return std::find(roles_.begin(), roles_.end(), role) != roles_.end();
  }
  /// The session copy with its camera's file names pointed at the copies (the loader would look
  /// the names up in this checkout otherwise).
  std::string self_contained_session() const {
    YAML::Node session = YAML::LoadFile(path("session"));
    YAML::Node camera = session["camera"];
    if (camera && camera.IsMap()) {
      for (const auto& [key, role] : {std::pair<const char*, const char*>{"intrinsics", "intrinsics"},
                                      {"bundle", "bundle"},
                                      {"detector", "tracker"},
                                      {"simulated", "simulated_camera"}}) {
        if (has(role) && camera[key]) {
          camera[key] = path(role);
        }
      }
    }
    const std::string out = (dir_ / "session-self-contained.yaml").string();
    YAML::Emitter emitter;
    emitter << session;
    std::ofstream(out) << emitter.c_str() << "\n";
    return out;
  }
  std::string path(const std::string& role) const {
    if (std::find(roles_.begin(), roles_.end(), role) == roles_.end()) {
      const std::string option = role == "robot" || role == "session" || role == "exercise"
                                     ? "a dataset needs it"
                                     : "give one with --" + role;
      throw DatasetError(dataset_ + "/meta.yaml: no copy of the " + role + " file (" + option + ")");
    }
    return (dir_ / (role + ".yaml")).string();
  }

 private:
  std::string dataset_;
  fs::path dir_;
  std::vector<std::string> roles_;
};

core::Isometry3 load_calibration(const std::string& path) {
  const core::ConfigNode root = core::ConfigNode::load_file(path);
  root.allow_only({"T_base_cam"});
  const core::ConfigNode node = root.at("T_base_cam");
  const std::vector<double> v = node.as_doubles(16);
  Eigen::Matrix4d M;
  for (int i = 0; i < 16; ++i) {
    M(i / 4, i % 4) = v[static_cast<std::size_t>(i)];
  }
  const core::Matrix3 R = M.topLeftCorner<3, 3>();
  if ((R * R.transpose() - core::Matrix3::Identity()).norm() > 1e-6 || R.determinant() < 0.0 ||
      (M.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() > 1e-12) {
    node.fail("not a rigid transform (an orthonormal rotation, last row 0 0 0 1)");
  }
  core::Isometry3 T = core::Isometry3::Identity();
  T.linear() = R;
  T.translation() = M.topRightCorner<3, 1>();
  return T;
}

// A time the format stored in ns, as the loop's clock had it: on the tick grid k·dt when it lies
// there (virtual time: so a replay reproduces the recording to the bit), else as stored.
double loop_time(std::int64_t ns, double dt) {
  const auto k = static_cast<std::int64_t>(std::llround(static_cast<double>(ns) * 1e-9 / dt));
  const double t = static_cast<double>(k) * dt;
  return to_ns(t) == ns ? t : from_ns(ns);
}

// Decodes the recorded images ahead of the replay on a thread of its own: PNG decoding costs about
// as much as the tracking, and the two then overlap. (Not the loop's thread, not real time: a lock
// and a condition variable are fine here.)
class FramePrefetcher {
 public:
  explicit FramePrefetcher(std::string dataset) : dataset_(std::move(dataset)), thread_([this] { run(); }) {}
  ~FramePrefetcher() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    changed_.notify_all();
    thread_.join();
  }
  FramePrefetcher(const FramePrefetcher&) = delete;
  FramePrefetcher& operator=(const FramePrefetcher&) = delete;

  /// The image captured at capture_ns, if the recording has one (earlier ones are skipped).
  std::optional<vision::Image> at(std::int64_t capture_ns) {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      changed_.wait(lock, [this] { return !queue_.empty() || done_; });
      if (queue_.empty()) {
        if (!error_.empty()) {
          throw DatasetError(error_);
        }
        return std::nullopt;
      }
      Decoded& front = queue_.front();
      if (front.t_ns > capture_ns) {
        return std::nullopt;  // no image for this one (a blocked view): replay the record
      }
      Decoded taken = std::move(front);
      queue_.pop_front();
      changed_.notify_all();
      if (taken.t_ns == capture_ns) {
        return std::move(taken.image);
      }
    }
  }

 private:
  struct Decoded {
    std::int64_t t_ns = 0;
    vision::Image image;
  };
  static constexpr std::size_t kAhead = 8;

  void run() {
    try {
      datasets::StreamReader<datasets::CameraRow> rows(dataset_, datasets::kCamera);
      datasets::CameraRow row;
      while (rows.next(row)) {
        Decoded d{row.t_ns, vision::load_image(dataset_ + "/" + datasets::kCamera + "/data/" + row.filename)};
        std::unique_lock<std::mutex> lock(mutex_);
        changed_.wait(lock, [this] { return queue_.size() < kAhead || stop_; });
        if (stop_) {
          return;
        }
        queue_.push_back(std::move(d));
        changed_.notify_all();
      }
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> lock(mutex_);
      error_ = e.what();
    }
    std::lock_guard<std::mutex> lock(mutex_);
    done_ = true;
    changed_.notify_all();
  }

  std::string dataset_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Decoded> queue_;
  bool done_ = false;
  bool stop_ = false;
  std::string error_;
  std::thread thread_;  // last: started once everything above exists
};

// One recorded tick: the encoders and commands, the estimators' state after it, and (from a
// simulator) the truth, which only the scoring reads.
struct RecordedTick {
  datasets::JointRow joints;
  datasets::EstimateRow estimate;
  datasets::TruthRow truth;
  bool has_truth = false;
};

// Parses the recorded ticks ahead of the replay on a thread of its own, in blocks: parsing the
// two 2 kHz streams costs about half as much as the tick itself, and the two cores then share the
// work. A bad row is thrown on the replay's thread when the replay reaches it (nothing is written
// to --out before the replay ends). Not the loop's thread, not real time: a lock per block is fine.
class TickPrefetcher {
 public:
  explicit TickPrefetcher(std::string dataset) : dataset_(std::move(dataset)), thread_([this] { run(); }) {}
  ~TickPrefetcher() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    changed_.notify_all();
    thread_.join();
  }
  TickPrefetcher(const TickPrefetcher&) = delete;
  TickPrefetcher& operator=(const TickPrefetcher&) = delete;

  /// The next recorded tick; false after the last one that has both rows.
  bool next(RecordedTick& tick) {
    if (index_ == current_.size()) {
      std::unique_lock<std::mutex> lock(mutex_);
      changed_.wait(lock, [this] { return !blocks_.empty() || done_; });
      if (blocks_.empty()) {
        if (!error_.empty()) {
          throw DatasetError(error_);
        }
        return false;
      }
      current_ = std::move(blocks_.front());
      blocks_.pop_front();
      index_ = 0;
      changed_.notify_all();
    }
    tick = current_[index_++];
    return true;
  }

 private:
  static constexpr std::size_t kBlock = 1024;  // half a second of ticks
  static constexpr std::size_t kAhead = 4;

  void run() {
    try {
      datasets::StreamReader<datasets::JointRow> joints(dataset_, datasets::kJoints);
      datasets::StreamReader<datasets::EstimateRow> estimates(dataset_, datasets::kEstimates);
      std::optional<datasets::StreamReader<datasets::TruthRow>> truth;
      if (datasets::has_stream(dataset_, datasets::kTruth)) {
        truth.emplace(dataset_, datasets::kTruth);
      }
      std::vector<RecordedTick> block;
      block.reserve(kBlock);
      RecordedTick t;
      bool more = true;
      while (more) {
        more = joints.next(t.joints);
        // A recording killed mid-write may hold a few joint rows whose estimates it never wrote:
        // the replay ends at the last tick with both.
        if (more && !estimates.next(t.estimate)) {
          more = false;
        } else if (more && t.estimate.t_ns != t.joints.t_ns) {
          throw DatasetError(dataset_ + "/estimates/data.csv line " + std::to_string(estimates.line()) +
                             ": no estimate for the tick at " + std::to_string(t.joints.t_ns) +
                             " ns of joints/data.csv line " + std::to_string(joints.line()));
        }
        // The truth, tick for tick, while it lasts (a killed recording may have written fewer).
        t.has_truth = more && truth && truth->next(t.truth);
        if (t.has_truth && t.truth.t_ns != t.joints.t_ns) {
          throw DatasetError(dataset_ + "/truth/data.csv line " + std::to_string(truth->line()) + ": the tick at " +
                             std::to_string(t.truth.t_ns) + " ns, where joints/data.csv line " +
                             std::to_string(joints.line()) + " has " + std::to_string(t.joints.t_ns) + " ns");
        }
        if (more) {
          block.push_back(t);
        }
        if (block.size() == kBlock || (!more && !block.empty())) {
          std::unique_lock<std::mutex> lock(mutex_);
          changed_.wait(lock, [this] { return blocks_.size() < kAhead || stop_; });
          if (stop_) {
            return;
          }
          blocks_.push_back(std::move(block));
          block = {};
          block.reserve(kBlock);
          changed_.notify_all();
        }
      }
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> lock(mutex_);
      error_ = e.what();
    }
    std::lock_guard<std::mutex> lock(mutex_);
    done_ = true;
    changed_.notify_all();
  }

  std::string dataset_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::vector<RecordedTick>> blocks_;
  std::vector<RecordedTick> current_;  // the replay's thread only
  std::size_t index_ = 0;
  bool done_ = false;
  bool stop_ = false;
  std::string error_;
  std::thread thread_;  // last: started once everything above exists
};

class ReplayClock final : public core::Clock {
 public:
  double now() const noexcept override { return t_; }
  void set(double t) noexcept { t_ = t; }

 private:
  double t_ = 0.0;
};

// The recorded encoders as the loop's driver; what the loop writes is kept for the comparison.
class ReplayDriver final : public control::RobotDriver {
 public:
  core::RobotState read() noexcept override { return state_; }
  void write(const core::Vector7& tau) noexcept override { state_.tau = tau; }
  void set(const datasets::JointRow& row, double t) noexcept {
    state_.t = t;
    state_.q = row.q;
    state_.dq = row.dq;
  }

 private:
  core::RobotState state_;
};

struct ReplayFigures {
  std::size_t stride = 1;                 // the series keep every stride-th tick (the log's rate)
  std::uint64_t tracked_valid = 0;
  std::uint64_t measurements = 0;         // reached the loop in the replay
  std::uint64_t valid = 0;
  std::uint64_t frames_tracked = 0;
  std::uint64_t compared = 0;             // both valid, replayed against recorded
  std::uint64_t status_differences = 0;
  double max_position_difference_m = 0.0;
  double max_rotation_difference_deg = 0.0;
  double gamma_max_difference_m = 0.0;
  double torque_sq = 0.0;
  std::uint64_t ticks = 0;
  std::vector<double> t, gamma_diff_mm, torque_diff, position_diff_t, position_diff_mm;
  std::vector<std::array<double, 10>> gamma;  // replayed (5), recorded (5), every stride-th tick
  std::array<double, 10> gamma_last{};        // ... after the last tick
  // Against the simulator's truth (the true hand pose in the true camera frame, at the tick the
  // image was captured in), the replayed and the recorded valid measurements.
  struct AgainstTruth {
    std::uint64_t replayed = 0, recorded = 0;
    double replayed_sq = 0.0, recorded_sq = 0.0, replayed_max_m = 0.0, replayed_rotation_max_deg = 0.0;
    std::array<double, 5> gamma_true{};
    bool any = false;
  } truth;
};

// Between ticks: compare the tick with the recording, run the tracker on the frames captured at
// this tick (or replay the recorded measurements where there is no image), move the recorded
// encoders and the clock on, and post what has arrived.
class ReplayPacer final : public control::TickPacer {
 public:
  ReplayPacer(const std::string& dataset, double dt, ReplayClock& clock, ReplayDriver& driver,
              core::MeasurementMailbox& mailbox, vision::TagTracker* tracker, ReplayFigures& figures)
      : dataset_(dataset),
        dt_(dt),
        clock_(clock),
        driver_(driver),
        mailbox_(mailbox),
        tracker_(tracker),
        figures_(figures),
        ticks_(dataset),
        measurements_(dataset, datasets::kMeasurements) {
    if (tracker_ != nullptr) {
      frames_ = std::make_unique<FramePrefetcher>(dataset);
    }
  }

  /// Loads the first recorded tick; false when there is none.
  bool start() {
    if (!ticks_.next(row_)) {
      return false;
    }
    clock_.set(loop_time(row_.joints.t_ns, dt_));
    driver_.set(row_.joints, clock_.now());
    return true;
  }

  void await_next_tick(const control::TickRecord& done) override {
    compare(done);
    capture(row_.joints.t_ns);
    if (!ticks_.next(row_)) {
      if (ended_) {  // the loop went on: fewer whole ticks than counted (a row changed meanwhile)
        throw DatasetError(dataset_ + "/joints/data.csv: fewer complete ticks than counted before the replay");
      }
      ended_ = true;
      return;  // the recording ends: the loop's tick count ends with it
    }
    clock_.set(loop_time(row_.joints.t_ns, dt_));
    driver_.set(row_.joints, clock_.now());
    while (!scheduled_.empty() && scheduled_.front().first <= row_.joints.t_ns) {
      mailbox_.post(scheduled_.front().second);
      scheduled_.pop_front();
    }
  }

 private:
  void compare(const control::TickRecord& done) {
    const datasets::EstimateRow& e = row_.estimate;
    if (row_.has_truth) {
      figures_.truth.gamma_true = row_.truth.gamma;
      figures_.truth.any = true;
    }
    double gamma_diff = 0.0;
    std::array<double, 10> g{};
    for (int i = 0; i < 5; ++i) {
      gamma_diff = std::max(gamma_diff, std::abs(done.gamma_hat[i] - e.gamma[static_cast<std::size_t>(i)]));
      g[static_cast<std::size_t>(i)] = done.gamma_hat[i];
      g[static_cast<std::size_t>(i) + 5] = e.gamma[static_cast<std::size_t>(i)];
    }
    const double torque_diff = (done.tau_sent - row_.joints.tau_sent).norm();
    figures_.gamma_max_difference_m = std::max(figures_.gamma_max_difference_m, gamma_diff);
    figures_.gamma_last = g;
    figures_.torque_sq += torque_diff * torque_diff;
    if (figures_.ticks++ % figures_.stride == 0) {  // bounded memory: the series at the log's rate
      figures_.t.push_back(done.t);
      figures_.gamma_diff_mm.push_back(gamma_diff * 1000.0);
      figures_.torque_diff.push_back(torque_diff);
      figures_.gamma.push_back(g);
    }
  }

  // The recorded measurements captured by this tick, in capture order (they are stored by arrival:
  // read a second ahead so that none captured earlier is still unread).
  void capture(std::int64_t now_ns) {
    datasets::MeasurementRow m;
    while (!measurements_done_ && (ahead_.empty() || ahead_.back().t_arrival_ns <= now_ns + 1000000000LL)) {
      if (measurements_.next(m)) {
        ahead_.push_back(m);
      } else {
        measurements_done_ = true;
      }
    }
    for (auto it = ahead_.begin(); it != ahead_.end();) {
      const std::int64_t capture_ns = to_ns(it->measurement.t_capture);
      if (capture_ns > now_ns) {
        ++it;
        continue;
      }
      schedule(*it, capture_ns);
      it = ahead_.erase(it);
    }
  }

  void schedule(const datasets::MeasurementRow& recorded, std::int64_t capture_ns) {
    core::PoseMeasurement replayed = recorded.measurement;
    replayed.t_capture = loop_time(capture_ns, dt_);
    if (const std::optional<vision::Image> image = image_at(capture_ns)) {
      vision::Frame frame;
      frame.image = *image;
      frame.t_capture = replayed.t_capture;
      frame.sequence = recorded.measurement.sequence;
      // As the live rig does: the loop's newest prediction, unless the loop stopped publishing.
      const std::optional<core::PosePrior> prior = mailbox_.prior();
      const bool fresh = prior && replayed.t_capture - prior->t <= sim::CameraRig::kMaxPriorAge;
      replayed = tracker_->track(frame, fresh ? std::optional<core::Isometry3>(prior->T_cam_tool) : std::nullopt);
      ++figures_.frames_tracked;
      figures_.tracked_valid += replayed.valid() ? 1 : 0;
    }
    ++figures_.measurements;
    figures_.valid += replayed.valid() ? 1 : 0;
    if (replayed.status != recorded.measurement.status) {
      ++figures_.status_differences;
    } else if (replayed.valid()) {
      ++figures_.compared;
      const double dp = (replayed.T_cam_tag.translation() - recorded.measurement.T_cam_tag.translation()).norm();
      const double dr = core::rad_to_deg(
          Eigen::AngleAxisd(replayed.T_cam_tag.linear() * recorded.measurement.T_cam_tag.linear().transpose()).angle());
      figures_.max_position_difference_m = std::max(figures_.max_position_difference_m, dp);
      figures_.max_rotation_difference_deg = std::max(figures_.max_rotation_difference_deg, dr);
      figures_.position_diff_t.push_back(replayed.t_capture);
      figures_.position_diff_mm.push_back(dp * 1000.0);
    }
    if (row_.has_truth) {
      score_against_truth(replayed, recorded.measurement);
    }
    scheduled_.emplace_back(recorded.t_arrival_ns, replayed);  // the recorded arrival delay
  }

  void score_against_truth(const core::PoseMeasurement& replayed, const core::PoseMeasurement& recorded) {
    ReplayFigures::AgainstTruth& s = figures_.truth;
    const core::Isometry3& T_true = row_.truth.T_cam_tool;
    if (replayed.valid()) {
      const double e = (replayed.T_cam_tag.translation() - T_true.translation()).norm();
      ++s.replayed;
      s.replayed_sq += e * e;
      s.replayed_max_m = std::max(s.replayed_max_m, e);
      s.replayed_rotation_max_deg = std::max(
          s.replayed_rotation_max_deg,
          core::rad_to_deg(Eigen::AngleAxisd(replayed.T_cam_tag.linear() * T_true.linear().transpose()).angle()));
    }
    if (recorded.valid()) {
      const double e = (recorded.T_cam_tag.translation() - T_true.translation()).norm();
      ++s.recorded;
      s.recorded_sq += e * e;
    }
  }

  std::optional<vision::Image> image_at(std::int64_t capture_ns) {
    return frames_ ? frames_->at(capture_ns) : std::nullopt;
  }

  std::string dataset_;
  double dt_;
  ReplayClock& clock_;
  ReplayDriver& driver_;
  core::MeasurementMailbox& mailbox_;
  vision::TagTracker* tracker_;
  ReplayFigures& figures_;
  TickPrefetcher ticks_;
  bool ended_ = false;
  datasets::StreamReader<datasets::MeasurementRow> measurements_;
  std::unique_ptr<FramePrefetcher> frames_;
  bool measurements_done_ = false;
  RecordedTick row_;
  std::deque<datasets::MeasurementRow> ahead_;
  std::deque<std::pair<std::int64_t, core::PoseMeasurement>> scheduled_;
};

std::string replay_html(const std::string& dataset, const ReplayFigures& f, const nlohmann::ordered_json& replay) {
  std::string html =
      "<!doctype html><html><head><meta charset=\"utf-8\"><title>exoservo replay</title><style>body{font-family:"
      "sans-serif;margin:2em;max-width:1100px}td,th{padding:2px 8px;text-align:left}</style></head><body>\n";
  html += "<h1>Replay of " + report::html_escape(dataset) + "</h1>\n";
  html += "<p><b>Open loop</b>: the recorded motion drove the replay; the figures say what the estimators and the law "
          "would have done on it, not how the arm would have moved.</p>\n<table>";
  for (const auto& [key, value] : replay.items()) {
    html += "<tr><th>" + report::html_escape(key) + "</th><td>" + report::html_escape(value.dump()) + "</td></tr>";
  }
  html += "</table>\n";
  const char* names[] = {"d_e", "d_w", "tool x", "tool y", "tool z"};
  std::vector<report::Series> gamma;
  for (int i = 0; i < 2; ++i) {
    std::vector<double> replayed, recorded;
    for (const auto& g : f.gamma) {
      replayed.push_back(g[static_cast<std::size_t>(i)] * 1000.0);
      recorded.push_back(g[static_cast<std::size_t>(i) + 5] * 1000.0);
    }
    gamma.push_back({std::string(names[i]) + " replayed", f.t, replayed, i == 0 ? "#1f77b4" : "#ff7f0e", false});
    gamma.push_back({std::string(names[i]) + " recorded", f.t, recorded, i == 0 ? "#1f77b4" : "#ff7f0e", true});
  }
  html += report::line_plot(gamma, {"γ̂ replayed (solid) against recorded (dashed)", "t (s)", "mm"});
  html += report::line_plot({{"max |Δγ̂|", f.t, f.gamma_diff_mm, "#d62728", false}},
                            {"γ̂ replayed minus recorded", "t (s)", "mm"});
  html += report::line_plot({{"‖τ_replayed − τ_recorded‖", f.t, f.torque_diff, "#2ca02c", false}},
                            {"Sent torque, would-be against recorded", "t (s)", "N·m"});
  if (!f.position_diff_t.empty()) {
    html += report::line_plot({{"‖Δx‖", f.position_diff_t, f.position_diff_mm, "#9467bd", false}},
                              {"Measured hand position, replayed minus recorded", "capture time (s)", "mm"});
  }
  return html + "</body></html>\n";
}

double median(std::vector<double> v) {
  if (v.empty()) {
    return 0.0;
  }
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

// What can be checked before the replay runs (headers, measurements, images), and the number of
// ticks to replay: the joints that have their estimates (a recording killed mid-write may hold a
// few joint rows whose estimates it never wrote).
std::uint64_t validate_streams(const std::string& dataset, bool images) {
  // The two 2 kHz streams are parsed once, during the replay (TickPrefetcher), and a bad row there
  // ends it with nothing written: here they are only counted. Their headers are checked now.
  { datasets::StreamReader<datasets::JointRow> header(dataset, datasets::kJoints); }
  { datasets::StreamReader<datasets::EstimateRow> header(dataset, datasets::kEstimates); }
  const std::uint64_t joints = datasets::count_rows(dataset, datasets::kJoints);
  const std::uint64_t estimates = datasets::count_rows(dataset, datasets::kEstimates);
  {
    datasets::StreamReader<datasets::MeasurementRow> r(dataset, datasets::kMeasurements);
    datasets::MeasurementRow row;
    while (r.next(row)) {
      if (to_ns(row.measurement.t_capture) > row.t_arrival_ns) {
        throw DatasetError(dataset + "/measurements/data.csv line " + std::to_string(r.line()) +
                           ": captured after it arrived");
      }
    }
  }
  if (images) {
    datasets::StreamReader<datasets::CameraRow> r(dataset, datasets::kCamera);
    datasets::CameraRow row;
    while (r.next(row)) {
      if (!fs::exists(dataset + "/" + datasets::kCamera + "/data/" + row.filename)) {
        throw DatasetError(dataset + "/cam0/data.csv line " + std::to_string(r.line()) + ": " + row.filename +
                           " is missing");
      }
    }
  }
  const std::uint64_t ticks = std::min(joints, estimates);
  if (ticks == 0) {
    throw DatasetError(dataset + "/joints/data.csv: no rows to replay");
  }
  return ticks;
}

// A camera-only dataset (`dataset import`): no loop to run again, only the tracker over every
// image in capture order. The live loop predicts each frame's pose from the encoders, which is what
// decides a one-tag view's planar ambiguity; here nothing predicts it, so the last pose, valid or
// the better-fitting solution of an ambiguous one, is the next frame's prediction when it is fresh:
// the tracker then goes on by temporal consistency, as a vision-only tracker does.
std::string replay_camera_only(const ReplayRequest& request, const ExtractedFiles& files) {
  if (request.recorded_measurements) {
    throw InputError("--recorded-measurements: " + request.dataset +
                     " is camera-only (imported): it has no recorded measurements, only images to track");
  }
  for (const auto& [option, value] : {std::pair<const char*, const std::string&>{"--controller", request.controller},
                                      {"--calibration", request.calibration}}) {
    if (!value.empty()) {
      throw InputError(std::string(option) + ": " + request.dataset +
                       " is camera-only (imported): it has no loop to run a controller or a calibration on");
    }
  }
  if (!datasets::has_stream(request.dataset, datasets::kCamera)) {
    throw DatasetError(request.dataset + "/cam0/data.csv: missing (a camera-only dataset is its images)");
  }
  vision::TagTracker tracker(
      vision::load_camera(request.intrinsics.empty() ? files.path("intrinsics") : request.intrinsics),
      vision::load_bundle(request.bundle.empty() ? files.path("bundle") : resolve_config_file("bundles", request.bundle)),
      vision::load_detector_config(request.tracker.empty() ? files.path("tracker") : request.tracker));
  std::uint64_t frames_total = 0;
  {
    datasets::StreamReader<datasets::CameraRow> r(request.dataset, datasets::kCamera);
    datasets::CameraRow row;
    while (r.next(row)) {
      if (!fs::exists(request.dataset + "/" + datasets::kCamera + "/data/" + row.filename)) {
        throw DatasetError(request.dataset + "/cam0/data.csv line " + std::to_string(r.line()) + ": " + row.filename +
                           " is missing");
      }
      ++frames_total;
    }
  }
  if (frames_total == 0) {
    throw DatasetError(request.dataset + "/cam0/data.csv: no images to track");
  }

  std::string csv = "t_capture_s,sequence,status,tx_m,ty_m,tz_m,qx,qy,qz,qw,reprojection_px,tag_count,roi\n";
  std::vector<double> t, x_mm, y_mm, z_mm;
  std::map<std::string, std::uint64_t> statuses;
  std::vector<double> reprojection;
  std::optional<core::PoseMeasurement> last_pose;
  double first_t = 0.0;
  double last_t = 0.0;
  std::uint64_t frames = 0;
  ProgressBar bar(fmt::format("replay {}", fs::path(request.dataset).filename().string()), request.show_progress);
  const auto started = std::chrono::steady_clock::now();
  {
    FramePrefetcher images(request.dataset);
    datasets::StreamReader<datasets::CameraRow> rows(request.dataset, datasets::kCamera);
    datasets::CameraRow row;
    while (rows.next(row)) {
      std::optional<vision::Image> image = images.at(row.t_ns);
      if (!image) {
        throw DatasetError(request.dataset + "/cam0/data.csv line " + std::to_string(rows.line()) + ": no image for " +
                           row.filename);
      }
      vision::Frame frame;
      frame.image = std::move(*image);
      frame.t_capture = from_ns(row.t_ns);
      frame.sequence = row.sequence;
      const bool fresh = last_pose && frame.t_capture - last_pose->t_capture <= sim::CameraRig::kMaxPriorAge;
      const core::PoseMeasurement m =
          tracker.track(frame, fresh ? std::optional<core::Isometry3>(last_pose->T_cam_tag) : std::nullopt);
      if (m.valid() || m.status == core::MeasurementStatus::kAmbiguous) {
        last_pose = m;
      }
      if (frames == 0) {
        first_t = frame.t_capture;
      }
      last_t = frame.t_capture;
      ++frames;
      ++statuses[datasets::status_word(m.status)];
      const core::Quaternion q(m.T_cam_tag.linear());
      const core::Vector3 p = m.T_cam_tag.translation();
      csv += fmt::format("{:.9f},{},{},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.6g},{},{}\n", frame.t_capture,
                         frame.sequence, datasets::status_word(m.status), p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), q.w(),
                         m.reprojection_error_px, m.tag_count, m.used_roi ? "roi" : "full");
      if (m.valid()) {
        t.push_back(frame.t_capture);
        x_mm.push_back(p.x() * 1000.0);
        y_mm.push_back(p.y() * 1000.0);
        z_mm.push_back(p.z() * 1000.0);
        reprojection.push_back(m.reprojection_error_px);
      }
      bar.update(static_cast<double>(frames) / static_cast<double>(frames_total));
    }
  }
  bar.finish();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  const double duration = last_t - first_t;
  double median_px = 0.0;
  if (!reprojection.empty()) {
    std::nth_element(reprojection.begin(), reprojection.begin() + static_cast<std::ptrdiff_t>(reprojection.size() / 2),
                     reprojection.end());
    median_px = reprojection[reprojection.size() / 2];
  }
  nlohmann::ordered_json replay;
  replay["mode"] = "tracker on a camera-only dataset";
  replay["camera_only"] = true;
  replay["frames_tracked"] = frames;
  replay["valid"] = t.size();
  replay["detection_rate"] = static_cast<double>(t.size()) / static_cast<double>(frames);
  replay["statuses"] = statuses;
  replay["reprojection_px_median"] = median_px;
  replay["real_time_factor"] = wall > 0 && duration > 0 ? duration / wall : 0.0;
  nlohmann::ordered_json j;
  j["schema"] = "exoservo.metrics/1";
  j["dataset"] = request.dataset;
  j["duration_s"] = duration;
  j["replay"] = replay;
  j["timing"] = {{"wall_s", wall}};

  std::string html =
      "<!doctype html><html><head><meta charset=\"utf-8\"><title>exoservo replay</title><style>body{font-family:"
      "sans-serif;margin:2em;max-width:1100px}td,th{padding:2px 8px;text-align:left}</style></head><body>\n";
  html += "<h1>Replay of " + report::html_escape(request.dataset) + "</h1>\n";
  html += "<p><b>Camera only</b>: an imported video or image folder; the tracker ran on every image. There is no "
          "robot, no loop and no truth here: the figures are the tracker's.</p>\n<table>";
  for (const auto& [key, value] : replay.items()) {
    html += "<tr><th>" + report::html_escape(key) + "</th><td>" + report::html_escape(value.dump()) + "</td></tr>";
  }
  html += "</table>\n";
  html += report::line_plot({{"x", t, x_mm, "#1f77b4", false}, {"y", t, y_mm, "#ff7f0e", false},
                             {"z", t, z_mm, "#2ca02c", false}},
                            {"The bundle's position in the camera frame (valid poses)", "capture time (s)", "mm"});
  html += "</body></html>\n";

  report::prepare_output_dir(request.out_dir);  // only now: a replay that failed left nothing there
  report::write_file_atomically(request.out_dir + "/log.csv", csv);
  report::write_file_atomically(request.out_dir + "/report.html", html);
  report::write_file_atomically(request.out_dir + "/metrics.json", j.dump(2) + "\n");
  return fmt::format(
      "replay of {} (camera only: the tracker on {} images) → {}\n  {} valid poses (detection rate {:.1f} %), median "
      "reprojection {:.3g} px\n  {:.1f} s of images tracked in {:.2f} s ({:.1f}× real time)\n",
      request.dataset, frames, request.out_dir, t.size(), 100.0 * replay["detection_rate"].get<double>(), median_px,
      duration, wall, replay["real_time_factor"].get<double>());
}

}  // namespace

std::string run_replay(const ReplayRequest& request) {
  // Everything read and checked before --out is touched.
  const datasets::DatasetMeta meta = datasets::read_meta(request.dataset);
  report::check_new_or_empty(request.out_dir, "--out");
  if (meta.producer == "import") {
    return replay_camera_only(request, ExtractedFiles(request.dataset, meta));
  }
  const bool has_images = datasets::has_stream(request.dataset, datasets::kCamera) && !request.recorded_measurements;
  for (const auto& [option, value] : {std::pair<const char*, const std::string&>{"--tracker", request.tracker},
                                      {"--intrinsics", request.intrinsics},
                                      {"--bundle", request.bundle}}) {
    if (!has_images && !value.empty()) {
      throw InputError(std::string(option) + ": " +
                       (request.recorded_measurements
                            ? std::string("--recorded-measurements replays the recorded measurements: no tracker runs")
                            : request.dataset +
                                  " has no images (cam0/) to track again: it was recorded with the ideal camera; "
                                  "replay it without " + option + " to run the estimators on its recorded measurements"));
    }
  }
  if (!datasets::has_stream(request.dataset, datasets::kEstimates)) {
    throw DatasetError(request.dataset + ": no estimates/ stream to compare the replay with");
  }
  const ExtractedFiles files(request.dataset, meta);
  const kinematics::RobotModel robot = kinematics::load_robot_model(files.path("robot"));
  const SessionConfig config = [&] {
    try {
      return load_session_config(files.self_contained_session());
    } catch (const YAML::Exception& e) {
      throw DatasetError(request.dataset + "/meta.yaml: the session copy does not parse: " + e.what());
    }
  }();
  const control::NominalModel nominal = make_nominal_model(robot, config.nominal);
  const std::string exercise_path = files.path("exercise");
  const control::TherapyTask task =
      control::exercise_space(exercise_path) == "cartesian"
          ? control::TherapyTask::cartesian(control::load_cartesian_exercise(exercise_path, robot))
          : control::TherapyTask::joint(control::load_exercise(exercise_path, robot));
  const std::string controller_path =
      request.controller.empty() ? files.path("controller") : resolve_config_file("controllers", request.controller);
  std::unique_ptr<control::Controller> controller =
      control::load_controller(controller_path, nominal, task, robot, config.dt);
  const core::Isometry3 T_base_cam =
      load_calibration(request.calibration.empty() ? files.path("calibration") : request.calibration);
  std::unique_ptr<vision::TagTracker> tracker;
  if (has_images) {
    tracker = std::make_unique<vision::TagTracker>(
        vision::load_camera(request.intrinsics.empty() ? files.path("intrinsics") : request.intrinsics),
        vision::load_bundle(request.bundle.empty() ? files.path("bundle") : resolve_config_file("bundles", request.bundle)),
        vision::load_detector_config(request.tracker.empty() ? files.path("tracker") : request.tracker));
  }
  const std::uint64_t ticks = validate_streams(request.dataset, has_images);

  control::SessionTickConfig tick_config;
  tick_config.dt = config.dt;
  tick_config.settle_time = config.cartesian_settle_s;
  control::SessionTick tick(task, std::move(controller), control::SafetySupervisor(nominal.model, config.supervisor),
                            adaptive::CameraFusion(config.fusion),
                            adaptive::EstimatedKinematics(nominal.model, T_base_cam.inverse()), tick_config);
  ReplayClock clock;
  ReplayDriver driver;
  core::MeasurementMailbox mailbox;
  control::SessionLog log;
  ReplayFigures figures;
  figures.stride = static_cast<std::size_t>(std::max(1L, std::lround(1.0 / (config.dt * config.log_rate_hz))));
  ReplayPacer pacer(request.dataset, config.dt, clock, driver, mailbox, tracker.get(), figures);
  pacer.start();
  ProgressBar bar(fmt::format("replay {}", fs::path(request.dataset).filename().string()), request.show_progress);
  const control::LoopStats stats = control::run_session_loop(tick, {clock, driver, mailbox, log, pacer},
                                                             static_cast<std::int64_t>(ticks),
                                                             [&bar](double f) { bar.update(f); });
  bar.finish();

  const double duration = static_cast<double>(figures.ticks) * config.dt;
  nlohmann::ordered_json replay;
  replay["mode"] = has_images ? "tracker on the recorded images" : "estimators on the recorded measurements";
  replay["open_loop"] = true;
  replay["recording_complete"] = meta.complete;
  replay["ticks"] = figures.ticks;
  replay["measurements"] = figures.measurements;
  replay["frames_tracked"] = figures.frames_tracked;
  // Of the frames tracked again (a blocked view's recorded "no tags" is replayed, not counted).
  replay["detection_rate"] =
      has_images ? (figures.frames_tracked > 0 ? static_cast<double>(figures.tracked_valid) / figures.frames_tracked : 0.0)
                 : (figures.measurements > 0 ? static_cast<double>(figures.valid) / figures.measurements : 0.0);
  replay["measurements_compared"] = figures.compared;
  replay["status_differences"] = figures.status_differences;
  replay["max_position_difference_m"] = figures.max_position_difference_m;
  replay["max_rotation_difference_deg"] = figures.max_rotation_difference_deg;
  replay["gamma_hat_max_difference_m"] = figures.gamma_max_difference_m;
  replay["torque_rms_difference_nm"] =
      figures.ticks > 0 ? std::sqrt(figures.torque_sq / static_cast<double>(figures.ticks)) : 0.0;
  replay["real_time_factor"] = stats.wall_seconds > 0 ? duration / stats.wall_seconds : 0.0;
  // The tick body's own wall time bounds the factor at dt / tick: the rest is the pacer's.
  replay["tick_us_median"] = median(stats.tick_us);
  if (figures.truth.any) {
    const ReplayFigures::AgainstTruth& t = figures.truth;
    nlohmann::ordered_json truth;
    truth["what"] = "valid measurements against the true hand pose in the true camera frame; final γ̂ minus the true parameters";
    truth["measurements_replayed"] = t.replayed;
    truth["position_error_rms_m"] = t.replayed > 0 ? std::sqrt(t.replayed_sq / static_cast<double>(t.replayed)) : 0.0;
    truth["position_error_max_m"] = t.replayed_max_m;
    truth["rotation_error_max_deg"] = t.replayed_rotation_max_deg;
    truth["recorded_position_error_rms_m"] =
        t.recorded > 0 ? std::sqrt(t.recorded_sq / static_cast<double>(t.recorded)) : 0.0;
    std::vector<double> replayed_error, recorded_error;
    for (std::size_t i = 0; i < 5; ++i) {
      replayed_error.push_back(figures.gamma_last[i] - t.gamma_true[i]);
      recorded_error.push_back(figures.gamma_last[i + 5] - t.gamma_true[i]);
    }
    truth["gamma_hat_final_error_m"] = replayed_error;
    truth["recorded_gamma_hat_final_error_m"] = recorded_error;
    replay["against_truth"] = truth;
  }
  nlohmann::ordered_json j;
  j["schema"] = "exoservo.metrics/1";
  j["dataset"] = request.dataset;
  j["duration_s"] = duration;
  j["replay"] = replay;
  if (figures.ticks > 0) {
    const auto& last = figures.gamma_last;
    j["gamma_hat_final"] = std::vector<double>(last.begin(), last.begin() + 5);
    j["gamma_hat_final_recorded"] = std::vector<double>(last.begin() + 5, last.end());
  }
  j["timing"] = {{"wall_s", stats.wall_seconds}};

  std::string csv =
      "t_s,gamma_d_e_m,gamma_d_w_m,gamma_tool_x_m,gamma_tool_y_m,gamma_tool_z_m,recorded_gamma_d_e_m,"
      "recorded_gamma_d_w_m,recorded_gamma_tool_x_m,recorded_gamma_tool_y_m,recorded_gamma_tool_z_m,tau_sent_difference_nm\n";
  report::prepare_output_dir(request.out_dir);  // only now: a replay that failed left nothing there
  for (std::size_t k = 0; k < figures.t.size(); ++k) {
    csv += fmt::format("{:.6f}", figures.t[k]);
    for (double g : figures.gamma[k]) {
      csv += fmt::format(",{:.17g}", g);
    }
    csv += fmt::format(",{:.9g}\n", figures.torque_diff[k]);
  }
  report::write_file_atomically(request.out_dir + "/log.csv", csv);
  report::write_file_atomically(request.out_dir + "/report.html", replay_html(request.dataset, figures, replay));
  report::write_file_atomically(request.out_dir + "/metrics.json", j.dump(2) + "\n");

  return fmt::format(
      "replay of {} ({}) → {}\n  open loop: the recorded motion drove it{}\n  {} measurements ({} frames tracked), "
      "detection rate {:.1f} %, {} compared with the recording: position within {:.3g} mm, rotation within {:.3g}°, "
      "{} with another status\n  γ̂ within {:.3g} mm of the recorded trace; would-be torque against recorded RMS "
      "{:.4g} N·m\n{}  {:.1f} s replayed in {:.2f} s ({:.0f}× real time)\n",
      request.dataset, replay["mode"].get<std::string>(), request.out_dir,
      meta.complete ? "" : "\n  note: the recording did not close cleanly (complete: false): replayed up to its last whole tick",
      figures.measurements, figures.frames_tracked,
      100.0 * replay["detection_rate"].get<double>(), figures.compared, figures.max_position_difference_m * 1000.0,
      figures.max_rotation_difference_deg, figures.status_differences, figures.gamma_max_difference_m * 1000.0,
      replay["torque_rms_difference_nm"].get<double>(),
      figures.truth.any
          ? fmt::format("  against the truth: measured position RMS {:.3g} mm (recorded {:.3g} mm), final γ̂ − true d_e "
                        "{:+.2f} mm, d_w {:+.2f} mm\n",
                        replay["against_truth"]["position_error_rms_m"].get<double>() * 1000.0,
                        replay["against_truth"]["recorded_position_error_rms_m"].get<double>() * 1000.0,
                        replay["against_truth"]["gamma_hat_final_error_m"][0].get<double>() * 1000.0,
                        replay["against_truth"]["gamma_hat_final_error_m"][1].get<double>() * 1000.0)
          : std::string(),
      duration, stats.wall_seconds,
      replay["real_time_factor"].get<double>());
}

}  // namespace exoservo::apps
