// meta.yaml: what a dataset is and how it was made. Self-contained: copies (not paths) of every
// file the session read, so a dataset replays without the checkout that made it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace exoservo::datasets {

struct StreamCount {
  std::string stream;        ///< "joints", "measurements", "events", "truth", "cam0"
  std::uint64_t rows = 0;    ///< rows (images for cam0) the writer wrote
  std::uint64_t dropped = 0; ///< rows it could not keep up with, counted, never written
};

struct DatasetMeta {
  /// The version read_meta found (format.hpp: kFormat or kFormatV1); write_meta writes it back,
  /// or kFormat when empty (a new dataset).
  std::string format;
  std::string exoservo_version;
  std::string created_utc;  ///< ISO 8601, e.g. 2026-12-15T07:00:00Z
  std::string producer;     ///< "sim", "run", "import" or "robot-server" (its truth log)
  /// What the command line changed from the copied session file: the seed, the camera mode ("" if
  /// the file's).
  std::uint64_t seed = 0;
  std::string camera;
  /// Copies of the files the session read, by role: robot, intrinsics, calibration, bundle,
  /// subject, exercise, controller, session (any that apply), as their text.
  std::vector<std::pair<std::string, std::string>> files;
  /// Set only when the session closed cleanly; a killed recording stays false.
  bool complete = false;
  std::vector<StreamCount> streams;  ///< filled on close
  /// `run` only: the robot time of the state each tick used minus the tick's time, the median
  /// over the session's ticks (the clocks' offset less the state's age at its tick; constant:
  /// two clocks that drift are not followed), so that a `robot-server --truth` log can be put on
  /// the loop's ticks (`dataset add-truth`). Set on close; absent from a killed recording.
  std::optional<std::int64_t> robot_clock_offset_ns;
};

/// The roles `files` may hold.
const std::vector<std::string>& file_roles();

/// `streams`' count of `stream`, or nullptr where meta.yaml has none (a killed recording's, or a
/// stream not written).
const StreamCount* stream_count(const DatasetMeta& meta, const std::string& stream);

/// A file's text, as `files` keeps it. Throws DatasetError naming the file when it cannot be read.
std::string file_copy(const std::string& path);

/// The streams a dataset from this producer must have: a session's (`sim`, `run`) the loop's
/// joints, measurements, events and estimates; an imported video's (`import`) only cam0; a robot
/// server's truth log (`robot-server`) only truth.
std::vector<const char*> required_streams(const std::string& producer);

/// Writes DIR/meta.yaml atomically (a temporary file renamed into place).
void write_meta(const std::string& dir, const DatasetMeta& meta);
/// Reads and validates DIR/meta.yaml: the format and version, no unknown key, the producer and
/// the roles known. Throws DatasetError naming the file, the line and the key.
DatasetMeta read_meta(const std::string& dir);

/// Now, as created_utc writes it.
std::string utc_now();

}  // namespace exoservo::datasets
