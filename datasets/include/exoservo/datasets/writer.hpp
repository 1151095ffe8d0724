// Records a session as a dataset while it runs. Streaming and crash-safe:
//   - the producers' side (the control tick, the camera) never blocks, locks, allocates or does
//     I/O: rows are copied into preallocated single-producer rings, images into preallocated
//     slots; a row or image that finds no room is counted (stats(), meta.yaml), never waited for;
//   - a writer thread appends complete lines with write(2) every few milliseconds, an image
//     thread writes each PNG under a temporary name, renames it, and only then appends its row;
//   - so a recording killed at any moment leaves every complete row and image readable (a last
//     half-written line is reported and skipped by the reader), and meta.yaml says complete:
//     true only after close().
// One producer thread per stream (the loop for joints, measurements and events; the simulator
// for truth; the camera for frames).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "exoservo/datasets/format.hpp"
#include "exoservo/datasets/meta.hpp"
#include "exoservo/vision/image.hpp"

namespace exoservo::datasets {

struct WriterConfig {
  std::size_t ring_rows = std::size_t{1} << 15;  ///< rows each stream's ring holds (16 s of 2 kHz)
  std::size_t image_slots = 8;                   ///< frames waiting for the PNG encoder
  bool truth = false;                            ///< the producer is a simulator: truth/ is written
  bool images = false;                           ///< cam0/ has images (else only measurements)
  /// The loop's streams (joints, measurements, events, estimates) are written; false for a
  /// camera-only dataset (`dataset import`), whose rows of those kinds are counted as dropped.
  bool loop = true;
  /// Producers in virtual time (`sim`) wait for room instead of dropping: nothing is lost and the
  /// simulation runs at the writer's pace. A live run never waits (false).
  bool wait_when_full = false;
};

struct WriterStats {
  std::uint64_t joints = 0, measurements = 0, events = 0, truth = 0, estimates = 0, images = 0;  ///< written
  std::uint64_t joints_dropped = 0, measurements_dropped = 0, events_dropped = 0, truth_dropped = 0,
                estimates_dropped = 0, images_dropped = 0;  ///< lost to a full ring or no free image slot
  std::uint64_t bytes = 0;           ///< written to disk so far (rows and images)
};

class DatasetWriter {
 public:
  /// Creates DIR (which must not exist or be empty: nothing is overwritten), writes meta.yaml with
  /// complete: false and each stream's header, and starts the writer threads. Throws DatasetError.
  DatasetWriter(const std::string& dir, DatasetMeta meta, WriterConfig config);
  /// Without close() (an exception unwound the session): stops, keeps what was written, and
  /// leaves meta.yaml at complete: false.
  ~DatasetWriter();
  DatasetWriter(const DatasetWriter&) = delete;
  DatasetWriter& operator=(const DatasetWriter&) = delete;

  // The producers' side: real-time safe (unless wait_when_full); false when the row was dropped
  // (and counted).
  bool joints(const JointRow& row) noexcept;
  bool measurement(const MeasurementRow& row) noexcept;
  bool event(const EventRow& row) noexcept;
  bool truth(const TruthRow& row) noexcept;
  bool estimate(const EstimateRow& row) noexcept;
  /// Copies the image into a free slot (no allocation once a slot has held an image that size).
  bool frame(std::int64_t t_capture_ns, std::uint64_t sequence, const vision::Image& image) noexcept;

  /// Drains every ring, writes meta.yaml with complete: true and the counts (and a live run's
  /// robot clock offset, which only its end knows). Throws DatasetError if a write failed on the
  /// way (the disk full, the folder removed).
  void close(std::optional<std::int64_t> robot_clock_offset_ns = std::nullopt);
  WriterStats stats() const noexcept;
  const std::string& dir() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace exoservo::datasets
