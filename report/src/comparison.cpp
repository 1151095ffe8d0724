#include "exoservo/report/comparison.hpp"

#include <fmt/core.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "exoservo/report/html_report.hpp"
#include "exoservo/report/svg_plot.hpp"

namespace exoservo::report {
namespace {

const char* const kColors[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};

}  // namespace

std::string comparison_markdown(const std::vector<ComparedRun>& runs) {
  std::string md =
      "| exercise | subject | controller | max \\|error\\| deg (joint) | RMS error deg (same joint) | "
      "measured max \\|error\\| deg (joint) | tool RMS mm | tool RMS mm, tracking | RMS ‖τ‖ N·m | chattering N·m/tick | "
      "stopped |\n|---|---|---|---:|---:|---:|---:|---:|---:|---:|---|\n";
  for (const ComparedRun& r : runs) {
    const Metrics& m = r.metrics;
    const int j = m.worst_moving_joint;
    if (r.info.cartesian) {  // no joint reference: the joint columns do not apply
      md += fmt::format("| {} | {} | {} | - | - | - | {:.2f} | {:.2f} | {:.3f} | {:.4f} | {} |\n", r.info.exercise,
                        r.info.subject, r.info.controller, m.cartesian_rms_m * 1000.0, m.tracking.rms_m * 1000.0,
                        m.torque_rms_norm_nm, m.chattering_nm, r.info.stopped ? "yes" : "no");
      continue;
    }
    const int jm = m.worst_moving_measured_joint;
    md += fmt::format("| {} | {} | {} | {:.3f} ({}) | {:.3f} | {:.3f} ({}) | {:.2f} | {:.2f} | {:.3f} | {:.4f} | {} |\n",
                      r.info.exercise, r.info.subject, r.info.controller, m.worst_moving_max_abs_error_deg,
                      j >= 0 ? r.info.joint_names[static_cast<std::size_t>(j)] : "-", j >= 0 ? m.rms_error_deg[j] : 0.0,
                      m.worst_moving_measured_max_abs_error_deg,
                      jm >= 0 ? r.info.joint_names[static_cast<std::size_t>(jm)] : "-", m.cartesian_rms_m * 1000.0, m.tracking.rms_m * 1000.0, m.torque_rms_norm_nm, m.chattering_nm,
                      r.info.stopped ? "yes" : "no");
  }
  return md;
}

// Seed 001 Table 4's layout for each Cartesian exercise: one row per subject, RMS position error
// (m) and RMS torque norm (N·m) per controller, plus figures the paper does not give: the error
// in the base (patient's) frame, the torque above 10 Hz and the chattering. The errors are taken
// while the path runs (Metrics::tracking), not over the settle before it and the dwell after.
std::string table4_markdown(const std::vector<ComparedRun>& runs, const std::vector<std::string>& exercises,
                   const std::vector<std::string>& controllers, const std::vector<std::string>& subjects) {
  std::string md;
  for (const std::string& exercise : exercises) {
    std::vector<const ComparedRun*> block;
    for (const ComparedRun& r : runs) {
      if (r.exercise == exercise && r.info.cartesian) {
        block.push_back(&r);
      }
    }
    if (block.empty()) {
      continue;
    }
    md += fmt::format(
        "\n{} (seed 001 Table 4 layout: true RMS position error while the path runs, RMS ‖τ‖; and the same error "
        "in the base frame, ‖τ‖ above 10 Hz, chattering)\n\n| subject |",
        block.front()->info.exercise);
    std::string rule = "|---|";
    for (const ComparedRun* r : block) {
      if (r->subject != block.front()->subject) {
        break;
      }
      md += fmt::format(" {0} error m | {0} τ N·m | {0} base-frame error m | {0} τ > 10 Hz N·m | {0} chattering N·m/tick |",
                        r->info.controller);
      rule += "---:|---:|---:|---:|---:|";
    }
    md += "\n" + rule + "\n";
    for (const std::string& subject : subjects) {
      std::string row = "| " + subject + " |";
      for (const std::string& controller : controllers) {
        for (const ComparedRun* r : block) {
          if (r->subject == subject && r->controller == controller) {
            row += fmt::format(" {:.4f}{} | {:.3f} | {:.4f} | {:.3f} | {:.3f} |", r->metrics.tracking.rms_m,
                               r->info.stopped ? " (stopped)" : "", r->metrics.torque_rms_norm_nm,
                               r->metrics.base_frame_tracking.rms_m, r->metrics.torque_high_frequency_rms_nm,
                               r->metrics.chattering_nm);
          }
        }
      }
      md += row + "\n";
    }
  }
  return md;
}

std::string comparison_json(const std::vector<ComparedRun>& runs) {
  nlohmann::ordered_json all = nlohmann::ordered_json::array();
  for (const ComparedRun& r : runs) {
    const Metrics& m = r.metrics;
    nlohmann::ordered_json max_abs = nlohmann::ordered_json::array();
    nlohmann::ordered_json rms = nlohmann::ordered_json::array();
    for (int j = 0; j < core::kDof; ++j) {
      max_abs.push_back(m.max_abs_error_deg[j]);
      rms.push_back(m.rms_error_deg[j]);
    }
    nlohmann::ordered_json run = {{"exercise", r.info.exercise},
                                  {"subject", r.info.subject},
                                  {"controller", r.info.controller},
                                  {"run", r.out_dir}};
    if (!r.info.cartesian) {  // a Cartesian task has no joint reference (report/README.md)
      run["worst_moving_joint"] = m.worst_moving_joint + 1;
      run["worst_moving_max_abs_error_deg"] = m.worst_moving_max_abs_error_deg;
      run["worst_moving_measured_joint"] = m.worst_moving_measured_joint + 1;
      run["worst_moving_measured_max_abs_error_deg"] = m.worst_moving_measured_max_abs_error_deg;
      run["max_abs_error_deg"] = max_abs;
      run["rms_error_deg"] = rms;
    }
    run["cartesian_rms_error_m"] = m.cartesian_rms_m;
    run["cartesian_tracking_rms_error_m"] = m.tracking.rms_m;
    if (r.info.cartesian) {
      run["base_frame_tracking_rms_error_m"] = m.base_frame_tracking.rms_m;
    }
    run["cartesian_rms_error_measured_m"] = m.cartesian_rms_measured_m;
    run["torque_rms_norm_nm"] = m.torque_rms_norm_nm;
    run["chattering"] = m.chattering_nm;
    run["torque_high_frequency_rms_nm"] = m.torque_high_frequency_rms_nm;
    run["stopped"] = r.info.stopped;
    all.push_back(run);
  }
  return nlohmann::ordered_json{{"schema", "exoservo.comparison/1"}, {"runs", all}}.dump(2) + "\n";
}

std::string comparison_html(const std::vector<ComparedRun>& runs, const std::vector<std::string>& exercises,
                          const std::vector<std::string>& subjects, const std::string& markdown) {
  std::string html =
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>exoservo comparison</title>\n"
      "<style>body{font-family:sans-serif;margin:24px}table{border-collapse:collapse}"
      "td,th{border:1px solid #ccc;padding:3px 8px}</style></head><body>\n<h1>Comparison</h1>\n<table>\n";
  std::istringstream lines(markdown);
  std::string line;
  int row = 0;
  while (std::getline(lines, line)) {
    if (row++ == 1) {
      continue;  // the markdown alignment row
    }
    html += "<tr>";
    std::stringstream cells(line.substr(1));
    std::string cell;
    while (std::getline(cells, cell, '|')) {
      html += (row == 1 ? "<th>" : "<td>") + html_escape(cell) + (row == 1 ? "</th>" : "</td>");
    }
    html += "</tr>\n";
  }
  html += "</table>\n<p>Each run's own report: ";
  for (const ComparedRun& r : runs) {
    const std::string rel = r.out_dir.substr(r.out_dir.find_last_of('/') + 1) + "/report.html";
    html += "<a href=\"" + html_escape(rel) + "\">" + html_escape(rel) + "</a> ";
  }
  html += "</p>\n";
  for (const std::string& exercise : exercises) {
    for (const std::string& subject : subjects) {
      std::vector<Series> series;
      std::size_t color = 0;
      std::string joint_label;
      std::vector<Series> cartesian;
      for (const ComparedRun& r : runs) {
        if (r.exercise != exercise || r.subject != subject) {
          continue;
        }
        if (r.info.cartesian) {
          cartesian.push_back({r.info.controller, r.t, r.cartesian_error_mm, kColors[cartesian.size() % 6], false});
          continue;
        }
        if (r.moving_error_deg.empty()) {
          continue;
        }
        // The joint with the largest error in this run.
        std::size_t worst = 0;
        for (std::size_t i = 0; i < r.info.moving_joints.size(); ++i) {
          if (r.info.moving_joints[i] == r.metrics.worst_moving_joint) {
            worst = i;
          }
        }
        joint_label = r.info.joint_names[static_cast<std::size_t>(r.info.moving_joints[worst])];
        series.push_back({r.info.controller + " (" + joint_label + ")", r.t, r.moving_error_deg[worst],
                          kColors[color++ % 6], false});
      }
      if (!series.empty()) {
        html +=
            "<h2>" + html_escape(exercise + " · " + subject) + "</h2>\n" +
            line_plot(series, {"Tracking error of each run's worst moving joint", "t (s)", "deg", 1100, 300});
      }
      if (!cartesian.empty()) {
        html += "<h2>" + html_escape(exercise + " · " + subject) + "</h2>\n" +
                line_plot(cartesian, {"True position error ‖x − x_d‖", "t (s)", "mm", 1100, 300});
      }
    }
  }
  html += "</body></html>\n";
  return html;
}

}  // namespace exoservo::report
