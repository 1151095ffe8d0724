#include "exoservo/datasets/format.hpp"

#include <cmath>
#include <cstring>

namespace exoservo::datasets {
namespace {

std::string seven(const char* prefix, const char* unit) {
  std::string s;
  for (int j = 1; j <= core::kDof; ++j) {
    s += std::string(",") + prefix + std::to_string(j) + "_" + unit;
  }
  return s;
}

template <std::size_t N>
void copy_clean(std::array<char, N>& out, const char* text) noexcept {
  std::size_t i = 0;
  for (; text != nullptr && text[i] != '\0' && i + 1 < N; ++i) {
    const char c = text[i];
    out[i] = c == ',' ? ';' : (c == '\n' || c == '\r') ? ' ' : c;
  }
  out[i] = '\0';
}

}  // namespace

std::int64_t to_ns(double t) noexcept { return std::llround(t * 1e9); }
double from_ns(std::int64_t ns) noexcept { return static_cast<double>(ns) * 1e-9; }

const char* to_string(SupervisorState s) noexcept {
  switch (s) {
    case SupervisorState::kRunning:
      return "running";
    case SupervisorState::kHolding:
      return "holding";
    case SupervisorState::kBraking:
      return "braking";
    case SupervisorState::kStopped:
      return "stopped";
  }
  return "unknown";
}

EventRow make_event(std::int64_t t_ns, const char* kind, const char* detail) noexcept {
  EventRow e;
  e.t_ns = t_ns;
  copy_clean(e.kind, kind);
  copy_clean(e.detail, detail);
  return e;
}

std::string joints_header_v1() {
  return "#timestamp [ns]" + seven("q", "rad") + seven("dq", "rad_s") + seven("tau_cmd", "nm") +
         seven("tau_sent", "nm") + ",supervisor";
}

std::string joints_header() { return joints_header_v1() + ",fresh"; }

std::string measurements_header() {
  return "#timestamp [ns],t_capture_ns,sequence,status,tx_m,ty_m,tz_m,qx,qy,qz,qw,reprojection_px,"
         "decision_margin,ambiguity_ratio,tag_count,roi";
}

std::string events_header() { return "#timestamp [ns],kind,detail"; }

std::string truth_header() {
  return "#timestamp [ns]" + seven("q", "rad") + ",tx_m,ty_m,tz_m,qx,qy,qz,qw,d_e_m,d_w_m,tool_x_m,tool_y_m,tool_z_m";
}

std::string estimates_header() { return "#timestamp [ns],gamma_d_e_m,gamma_d_w_m,gamma_tool_x_m,gamma_tool_y_m,gamma_tool_z_m"; }

std::string camera_header() { return "#timestamp [ns],filename,sequence"; }

const char* status_word(core::MeasurementStatus s) noexcept {
  switch (s) {
    case core::MeasurementStatus::kValid:
      return "valid";
    case core::MeasurementStatus::kNoTags:
      return "no_tags";
    case core::MeasurementStatus::kAmbiguous:
      return "ambiguous";
    case core::MeasurementStatus::kRotationJump:
      return "rotation_jump";
    case core::MeasurementStatus::kHighReprojection:
      return "high_reprojection";
    case core::MeasurementStatus::kBadFrame:
      return "bad_frame";
    case core::MeasurementStatus::kDropped:
      return "dropped";
  }
  return "unknown";
}

}  // namespace exoservo::datasets
