#include "exoservo/replay/replay_pacer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "exoservo/core/error.hpp"
#include "exoservo/core/measurement_mailbox.hpp"
#include "exoservo/vision/tag_tracker.hpp"

namespace exoservo::replay {

using datasets::to_ns;

double loop_time(std::int64_t ns, double dt) {
  const auto k = static_cast<std::int64_t>(std::llround(static_cast<double>(ns) * 1e-9 / dt));
  const double t = static_cast<double>(k) * dt;
  return to_ns(t) == ns ? t : datasets::from_ns(ns);
}

FramePrefetcher::FramePrefetcher(const std::string& dataset)
    : ahead_(8, [dataset](const ReadAhead<Decoded>::Push& push) {
        datasets::StreamReader<datasets::CameraRow> rows(dataset, datasets::kCamera);
        datasets::CameraRow row;
        while (rows.next(row)) {
          if (!push({row.t_ns, vision::load_image(dataset + "/" + datasets::kCamera + "/data/" + row.filename)})) {
            return;
          }
        }
      }) {}

std::optional<vision::Image> FramePrefetcher::at(std::int64_t capture_ns) {
  while (Decoded* front = ahead_.front()) {
    if (front->t_ns > capture_ns) {
      return std::nullopt;  // no image for this one (a blocked view): replay the record
    }
    Decoded taken = std::move(*front);
    ahead_.pop();
    if (taken.t_ns == capture_ns) {
      return std::move(taken.image);
    }
  }
  return std::nullopt;
}

TruthPrefetcher::TruthPrefetcher(const std::string& dataset, double dt)
    : ahead_(64, [dataset, dt](const ReadAhead<AtCapture>::Push& push) {
        datasets::StreamReader<datasets::MeasurementRow> measurements(dataset, datasets::kMeasurements);
        datasets::StreamReader<datasets::TruthRow> truth(dataset, datasets::kTruth);
        datasets::TruthRow row;
        bool ended = !truth.next(row);
        datasets::MeasurementRow m;
        while (measurements.next(m)) {
          // The first tick at or after the image's stamp: its capture, to the stamp's noise.
          const std::int64_t capture_ns = to_ns(m.measurement.t_capture);
          ended = ended || (row.t_ns < capture_ns && !truth.next_at_or_after(capture_ns, row));
          AtCapture at{capture_ns, std::nullopt};
          if (!ended && row.t_ns - capture_ns <= to_ns(dt)) {
            at.truth = row;
          }
          if (!push(std::move(at))) {
            return;
          }
        }
      }) {}

std::optional<datasets::TruthRow> TruthPrefetcher::next(std::int64_t capture_ns) {
  AtCapture* front = ahead_.front();
  if (front == nullptr || front->capture_ns != capture_ns) {
    // The reader and the pacer each read measurements/data.csv in order: out of step only if the
    // file changed under the replay.
    throw DatasetError("measurements/data.csv: changed while it was replayed (no truth lookup for the measurement "
                       "captured at " + std::to_string(capture_ns) + " ns)");
  }
  const std::optional<datasets::TruthRow> taken = front->truth;
  ahead_.pop();
  return taken;
}

namespace {

constexpr std::size_t kTicksPerBlock = 1024;  // half a second at 2 kHz
constexpr std::size_t kTicksInFirstBlock = 32;  // the replay waits for the first block: a short one

// The tick streams, read in step: joints and their estimates.
void read_ticks(const std::string& dataset, const ReadAhead<std::vector<RecordedTick>>::Push& push) {
  datasets::StreamReader<datasets::JointRow> joints(dataset, datasets::kJoints);
  datasets::StreamReader<datasets::EstimateRow> estimates(dataset, datasets::kEstimates);
  std::vector<RecordedTick> block;
  block.reserve(kTicksPerBlock);
  std::size_t block_size = kTicksInFirstBlock;
  RecordedTick t;
  // A recording killed mid-write may hold a few joint rows whose estimates it never wrote: the
  // replay ends at the last tick with both.
  while (joints.next(t.joints) && estimates.next(t.estimate)) {
    if (t.estimate.t_ns != t.joints.t_ns) {
      throw DatasetError(dataset + "/estimates/data.csv line " + std::to_string(estimates.line()) +
                         ": no estimate for the tick at " + std::to_string(t.joints.t_ns) +
                         " ns of joints/data.csv line " + std::to_string(joints.line()));
    }
    block.push_back(t);
    if (block.size() == block_size) {
      if (!push(std::move(block))) {
        return;
      }
      block = {};
      block.reserve(kTicksPerBlock);
      block_size = kTicksPerBlock;
    }
  }
  if (!block.empty()) {
    push(std::move(block));
  }
}

}  // namespace

TickPrefetcher::TickPrefetcher(const std::string& dataset)
    : ahead_(4, [dataset](const ReadAhead<std::vector<RecordedTick>>::Push& push) { read_ticks(dataset, push); }) {}

const RecordedTick* TickPrefetcher::next() {
  if (index_ == current_.size()) {
    std::vector<RecordedTick>* block = ahead_.front();
    if (block == nullptr) {
      return nullptr;
    }
    current_ = std::move(*block);
    ahead_.pop();
    index_ = 0;
  }
  return &current_[index_++];
}

ReplayPacer::ReplayPacer(const std::string& dataset, double dt, ReplayClock& clock, ReplayDriver& driver,
                         core::MeasurementMailbox& mailbox, vision::TagTracker* tracker, ReplayComparison& figures,
                         ReplayLog& log)
    : dataset_(dataset),
      dt_(dt),
      clock_(clock),
      driver_(driver),
      mailbox_(mailbox),
      tracker_(tracker),
      figures_(figures),
      log_(log),
      ticks_(dataset),
      measurements_(dataset, datasets::kMeasurements) {
  if (tracker_ != nullptr) {
    frames_ = std::make_unique<FramePrefetcher>(dataset);
  }
  // The truth is read only where it scores: at the capture ticks, and its (constant) true
  // parameters from the first row.
  if (datasets::has_stream(dataset, datasets::kTruth)) {
    datasets::StreamReader<datasets::TruthRow> truth(dataset, datasets::kTruth);
    datasets::TruthRow first;
    if (truth.next(first)) {
      figures_.truth.gamma_true = first.gamma;
      figures_.truth.any = true;
      truth_ = std::make_unique<TruthPrefetcher>(dataset, dt);
    }
  }
}

bool ReplayPacer::start() {
  if ((row_ = ticks_.next()) == nullptr) {
    return false;
  }
  clock_.set(loop_time(row_->joints.t_ns, dt_));
  driver_.set(row_->joints, clock_.now());
  return true;
}

bool ReplayPacer::await_next_tick(const control::TickRecord& done) {
  if (row_ == nullptr) {  // the loop went on: fewer whole ticks than counted (a row changed meanwhile)
    throw DatasetError(dataset_ + "/joints/data.csv: fewer complete ticks than meta.yaml's streams says were written "
                       "(or than counted before the replay)");
  }
  compare(done);
  if ((row_ = ticks_.next()) == nullptr) {
    return true;  // the recording ends: the loop's tick count (its rows) ends with it
  }
  clock_.set(loop_time(row_->joints.t_ns, dt_));
  driver_.set(row_->joints, clock_.now());
  deliver(row_->joints.t_ns);
  return true;
}

void ReplayPacer::compare(const control::TickRecord& done) {
  const datasets::EstimateRow& e = row_->estimate;
  double gamma_diff = 0.0;
  std::array<double, 10> g{};
  for (int i = 0; i < 5; ++i) {
    gamma_diff = std::max(gamma_diff, std::abs(done.gamma_hat[i] - e.gamma[static_cast<std::size_t>(i)]));
    g[static_cast<std::size_t>(i)] = done.gamma_hat[i];
    g[static_cast<std::size_t>(i) + 5] = e.gamma[static_cast<std::size_t>(i)];
  }
  const double torque_diff = (done.tau_sent - row_->joints.tau_sent).norm();
  figures_.gamma_max_difference_m = std::max(figures_.gamma_max_difference_m, gamma_diff);
  figures_.gamma_last = g;
  figures_.torque_sq += torque_diff * torque_diff;
  ++figures_.ticks;
  if (until_sample_-- == 0) {  // bounded memory: the series at the log's rate, every stride-th tick
    until_sample_ = figures_.stride - 1;
    figures_.t.push_back(done.t);
    figures_.gamma_diff_mm.push_back(gamma_diff * 1000.0);
    figures_.torque_diff.push_back(torque_diff);
    figures_.gamma.push_back(g);
    log_.add(done.t, g, torque_diff);
  }
}

// The recorded measurements that have arrived by this tick (they are stored by arrival), measured
// again with the loop's newest prediction as the tracker's prior, and posted, oldest first.
void ReplayPacer::deliver(std::int64_t now_ns) {
  while (!measurements_done_) {
    if (!next_) {
      datasets::MeasurementRow m;
      if (!measurements_.next(m)) {
        measurements_done_ = true;
        return;
      }
      next_ = m;
    }
    if (next_->t_arrival_ns > now_ns) {
      return;
    }
    mailbox_.post(measure(*next_));
    next_.reset();
  }
}

core::PoseMeasurement ReplayPacer::measure(const datasets::MeasurementRow& recorded) {
  const std::int64_t capture_ns = to_ns(recorded.measurement.t_capture);
  core::PoseMeasurement replayed = recorded.measurement;
  replayed.t_capture = loop_time(capture_ns, dt_);
  if (const std::optional<vision::Image> image = frames_ ? frames_->at(capture_ns) : std::nullopt) {
    vision::Frame frame;
    frame.image = *image;
    frame.t_capture = replayed.t_capture;
    frame.sequence = recorded.measurement.sequence;
    // As the rig and a live tracker do: the loop's newest prediction, unless the loop stopped
    // publishing (the loop's clock, not the stamp).
    replayed = tracker_->track(frame, core::fresh_prior(mailbox_.prior(), clock_.now()));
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
  if (truth_) {
    score_against_truth(replayed, recorded.measurement, capture_ns);
  }
  return replayed;
}

void ReplayPacer::score_against_truth(const core::PoseMeasurement& replayed, const core::PoseMeasurement& recorded,
                                      std::int64_t capture_ns) {
  const std::optional<datasets::TruthRow> truth = truth_->next(capture_ns);
  if (!truth) {
    return;
  }
  ReplayComparison::AgainstTruth& s = figures_.truth;
  const core::Isometry3& T_true = truth->T_cam_tool;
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

}  // namespace exoservo::replay
