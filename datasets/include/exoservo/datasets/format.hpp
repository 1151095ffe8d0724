// The dataset format exoservo.dataset/2 (datasets/README.md specifies it column by column): a
// folder in the EuRoC/ASL convention, one sub-folder per stream with its data.csv, whose first
// column is `#timestamp [ns]` on the loop's clock. These are the rows, as plain fixed-size values
// (a writer's real-time side copies them into a ring; nothing here allocates).
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "exoservo/core/pose_measurement.hpp"
#include "exoservo/core/types.hpp"

namespace exoservo::datasets {

using core::Isometry3;
using core::Vector7;

inline constexpr const char* kFormat = "exoservo.dataset/2";
/// The earlier version, still read: the same but for joints/data.csv's `fresh` column.
inline constexpr const char* kFormatV1 = "exoservo.dataset/1";

/// Streams, each a sub-folder with its data.csv.
inline constexpr const char* kJoints = "joints";
inline constexpr const char* kMeasurements = "measurements";
inline constexpr const char* kEvents = "events";
inline constexpr const char* kTruth = "truth";
inline constexpr const char* kEstimates = "estimates";
inline constexpr const char* kCamera = "cam0";

/// Loop time (s) ↔ the format's nanoseconds.
std::int64_t to_ns(double t) noexcept;
double from_ns(std::int64_t ns) noexcept;

/// The supervisor's state as the format writes it (its own words, not a module's enum).
enum class SupervisorState : std::uint8_t { kRunning, kHolding, kBraking, kStopped };
const char* to_string(SupervisorState s) noexcept;

/// A tracker status as the format writes it (`valid`, `no_tags`, `ambiguous`, ...).
const char* status_word(core::MeasurementStatus s) noexcept;

/// One control tick: what the encoders gave and what was commanded and sent.
struct JointRow {
  std::int64_t t_ns = 0;
  Vector7 q = Vector7::Zero();
  Vector7 dq = Vector7::Zero();
  Vector7 tau_command = Vector7::Zero();
  Vector7 tau_sent = Vector7::Zero();
  SupervisorState supervisor = SupervisorState::kRunning;
  /// A new state arrived for the tick (false: the driver repeated the last one). Format /2; a /1
  /// recording has no such column and reads as every tick fresh.
  bool fresh = true;
};

/// A tracker output as the loop received it.
struct MeasurementRow {
  std::int64_t t_arrival_ns = 0;
  core::PoseMeasurement measurement;  ///< its t_capture on the loop's clock
};

/// Something that happened: a phase, a supervisor trip, the camera lost or back, a user's stop.
struct EventRow {
  std::int64_t t_ns = 0;
  std::array<char, 24> kind{};     ///< e.g. "phase", "supervisor", "camera", "stop"
  std::array<char, 104> detail{};  ///< free text, no comma or newline
};
/// An event with its kind and detail truncated to fit (commas and newlines replaced by ';' and ' ').
EventRow make_event(std::int64_t t_ns, const char* kind, const char* detail) noexcept;

/// What the loop's estimators held after the tick (what a replay is compared with).
struct EstimateRow {
  std::int64_t t_ns = 0;
  std::array<double, 5> gamma{};  ///< γ̂ after the tick's adaptation (d_e, d_w, tool x, y, z), m
};

/// What only a simulator knows (used for scoring only; a replay never reads it).
struct TruthRow {
  std::int64_t t_ns = 0;
  Vector7 q = Vector7::Zero();
  Isometry3 T_cam_tool = Isometry3::Identity();  ///< the true hand pose in the true camera frame
  std::array<double, 5> gamma{};                  ///< the true kinematic parameters (d_e, d_w, tool)
};

/// The columns of each stream's data.csv, in order (the header row is these joined by commas).
std::string joints_header();
std::string joints_header_v1();  ///< /1's, without `fresh`
std::string measurements_header();
std::string events_header();
std::string truth_header();
std::string estimates_header();
std::string camera_header();

}  // namespace exoservo::datasets
