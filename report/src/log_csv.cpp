// log.csv: one row every stride ticks, the loop's record beside the truth (report/README.md lists
// the columns).
#include <cstdio>
#include <string>

#include "exoservo/report/metrics.hpp"

namespace exoservo::report {
namespace {

constexpr double kCsvDegreesPerRadian = 180.0 / core::kPi;  // the same factor as metrics.cpp's

}  // namespace

std::string log_csv(const SessionView& log, int stride) {
  std::string out = "t_s";
  const auto add_columns = [&out](const char* prefix, const char* unit) {
    for (int j = 1; j <= core::kDof; ++j) {
      out += std::string(",") + prefix + std::to_string(j) + "_" + unit;
    }
  };
  add_columns("q_ref", "rad");
  add_columns("q", "rad");
  add_columns("q_true", "rad");
  add_columns("dq_ref", "rad_s");
  add_columns("dq", "rad_s");
  add_columns("dq_true", "rad_s");
  add_columns("tau_cmd", "nm");
  add_columns("tau_sent", "nm");
  add_columns("tau_joint", "nm");
  out += ",x_ref_m,y_ref_m,z_ref_m,x_true_m,y_true_m,z_true_m,x_meas_m,y_meas_m,z_meas_m,safety";
  out += ",phase,fusion,gamma_d_e_m,gamma_d_w_m,gamma_tool_x_m,gamma_tool_y_m,gamma_tool_z_m";
  add_columns("H_hat", "rad_s2");
  add_columns("eps_hat", "rad_s2");
  out += ",prediction_error_m_s,orientation_error_deg,swivel_deg";
  add_columns("resistance", "nm");
  out += ",task_rate\n";
  char buf[32];
  const auto put = [&](double v) {
    std::snprintf(buf, sizeof buf, ",%.9g", v);
    out += buf;
  };
  const auto& samples = log;
  for (std::size_t k = 0; k < samples.size(); k += static_cast<std::size_t>(std::max(1, stride))) {
    const Row s = samples[k];
    std::snprintf(buf, sizeof buf, "%.6f", s.rec.t);
    out += buf;
    for (const core::Vector7* v :
         {&s.rec.q_ref, &s.rec.q, &s.truth.q, &s.rec.dq_ref, &s.rec.dq, &s.truth.dq, &s.rec.tau_command, &s.rec.tau_sent, &s.truth.tau_joint}) {
      for (int j = 0; j < core::kDof; ++j) {
        put((*v)[j]);
      }
    }
    for (const core::Vector3* v : {&s.truth.x_ref, &s.truth.x, &s.rec.x_measured}) {
      for (int j = 0; j < 3; ++j) {
        put((*v)[j]);
      }
    }
    // The enums as their numbers (report/README.md lists them).
    out += "," + std::to_string(static_cast<int>(s.rec.safety)) + "," + std::to_string(static_cast<int>(s.rec.phase)) +
           "," + std::to_string(static_cast<int>(s.rec.fusion));
    for (int i = 0; i < 5; ++i) {
      put(s.rec.gamma_hat[i]);
    }
    for (const core::Vector7* v : {&s.rec.H_hat, &s.rec.eps_hat}) {
      for (int j = 0; j < core::kDof; ++j) {
        put((*v)[j]);
      }
    }
    put(s.rec.prediction_error);
    put(s.truth.orientation_error_rad * kCsvDegreesPerRadian);
    put(s.truth.swivel_rad * kCsvDegreesPerRadian);
    for (int j = 0; j < core::kDof; ++j) {
      put(s.rec.resistance[j]);
    }
    put(s.rec.task_rate);
    out += "\n";
  }
  return out;
}

}  // namespace exoservo::report
