// Recording a session as a dataset (datasets/README.md): the loop's records, the measurements as
// the loop received them, the events (phase, supervisor, camera changes), the simulator's truth
// and the rendered images, each into the dataset writer's streams.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "exoservo/control/tick_record.hpp"
#include "exoservo/datasets/writer.hpp"
#include "exoservo/core/truth_sample.hpp"
#include "exoservo/vision/image.hpp"

namespace exoservo::session {

/// What a recording needs from the session it records.
struct RecordingSource {
  std::string producer = "sim";
  std::uint64_t seed = 0;
  std::string camera;  ///< the camera mode the command line chose ("" the session file's)
  std::vector<std::pair<std::string, std::string>> files;  ///< role → path, copied into meta.yaml
  std::vector<std::pair<std::string, std::string>> texts;  ///< role → content, for what is no file
  std::string calibration_yaml;                           ///< the calibration the loop used
  kinematics::Vector5 gamma_true = kinematics::Vector5::Zero();
  bool truth = true;
  bool images = false;
};

class Recording {
 public:
  /// Creates the dataset (DIR new or empty) and its writer. Throws DatasetError / InputError.
  Recording(const std::string& dir, const RecordingSource& source);
  ~Recording();
  /// What the loop feeds: its records and measurements (real-time safe).
  control::Recorder* recorder() noexcept;
  /// What a simulator feeds: each tick's truth, each rendered frame; a live camera its frames.
  std::function<void(const core::TruthSample&)> truth_sink();
  std::function<void(const vision::Frame&)> frame_sink();
  /// Closes the dataset (meta.yaml complete: true, with a live run's robot clock offset); its counts.
  datasets::WriterStats close(std::optional<std::int64_t> robot_clock_offset_ns = std::nullopt);

 private:
  class LoopRecorder;
  std::unique_ptr<datasets::DatasetWriter> writer_;
  std::unique_ptr<LoopRecorder> recorder_;
  kinematics::Vector5 gamma_true_;
};

/// metrics.json's `recording` counts of a closed recording: rows and megabytes, and for a
/// simulated one (truth and rendered images) those streams and the size per recorded minute.
std::vector<std::pair<std::string, double>> recording_counts(const datasets::WriterStats& w, bool simulated,
                                                             double recorded_seconds);

}  // namespace exoservo::session
