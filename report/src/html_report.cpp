#include "exoservo/report/html_report.hpp"

#include <algorithm>
#include <cstdio>

#include "exoservo/report/svg_plot.hpp"
#include "html_parts.hpp"

namespace exoservo::report {
using html::column;
using html::kActual;
using html::kOther;
using html::kRadToDeg;
using html::kReference;
using html::num;

std::string html_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

namespace {

std::string safety_events(const RunInfo& info) {
  std::string html;
  if (!info.events.empty()) {
    html +=
        "<h2>Safety events</h2>\n<table><tr><th>t "
        "(s)</th><th>kind</th><th>joint</th><th>value</th><th>limit</th></tr>\n";
    for (const SafetyEventRecord& e : info.events) {
      html += "<tr><td>" + num(e.t) + "</td><td>" + html_escape(e.kind) + "</td><td>" + std::to_string(e.joint) +
              "</td><td>" + num(e.value, -4) + "</td><td>" + num(e.limit, -4) + "</td></tr>\n";
    }
    html += "</table>\n";
  }
  return html;
}

// Rahman et al. Figs. 5–11 for each moving joint, and the tool's Cartesian error.
std::string joint_sections(const SessionView& log, const RunInfo& info, const Metrics& m,
                           const std::vector<double>& t) {
  std::string html =
      "<h2>Summary</h2>\n<table><tr><th>joint</th><th>name</th><th>RMS error (deg)</th>"
      "<th>max |error| (deg)</th><th>max |&tau;| (N&middot;m)</th></tr>\n";
  for (int j = 0; j < core::kDof; ++j) {
    const bool moving = std::find(info.moving_joints.begin(), info.moving_joints.end(), j) != info.moving_joints.end();
    html += std::string("<tr") + (moving ? " style=\"font-weight:bold\"" : "") + "><td>" + std::to_string(j + 1) +
            "</td><td>" + html_escape(info.joint_names.at(static_cast<std::size_t>(j))) + "</td><td>" +
            num(m.rms_error_deg[j]) + "</td><td>" + num(m.max_abs_error_deg[j]) + "</td><td>" +
            num(m.torque_max_abs_nm[j], 2) + "</td></tr>\n";
  }
  html += "</table>\n<p>Moving joints in bold. Tool position error: RMS " + num(m.cartesian_rms_m * 1000, 2) +
          " mm, max " + num(m.cartesian_max_m * 1000, 2) + " mm. Torque: RMS of &#8214;&tau;&#8214; " +
          num(m.torque_rms_norm_nm, 3) + " N&middot;m, chattering " + num(m.chattering_nm, 4) +
          " N&middot;m per tick.</p>\n";
  for (int j : info.moving_joints) {
    const std::string name =
        "joint " + std::to_string(j + 1) + " (" + info.joint_names.at(static_cast<std::size_t>(j)) + ")";
    html += "<h2>" + html_escape(name) + "</h2>\n<div class=\"panels\">\n";
    html += line_plot({{"reference", t, column(log, [j](const Row s) { return s.rec.q_ref[j] * kRadToDeg; }),
                        kReference, true},
                       {"actual", t, column(log, [j](const Row s) { return s.truth.q[j] * kRadToDeg; }),
                        kActual, false}},
                      {"Position", "t (s)", "deg"});
    html += line_plot({{"reference − actual", t,
                        column(log, [j](const Row s) { return (s.rec.q_ref[j] - s.truth.q[j]) * kRadToDeg; }),
                        kOther, false}},
                      {"Tracking error", "t (s)", "deg"});
    html += line_plot(
        {{"reference", t, column(log, [j](const Row s) { return s.rec.dq_ref[j] * kRadToDeg; }), kReference,
          true},
         {"measured", t, column(log, [j](const Row s) { return s.rec.dq[j] * kRadToDeg; }), kOther, false},
         {"actual", t, column(log, [j](const Row s) { return s.truth.dq[j] * kRadToDeg; }), kActual,
          false}},
        {"Velocity", "t (s)", "deg/s"});
    html += line_plot(
        {{"sent", t, column(log, [j](const Row s) { return s.rec.tau_sent[j]; }), kOther, false},
         {"applied by the motor", t, column(log, [j](const Row s) { return s.truth.tau_joint[j]; }), kActual, false}},
        {"Torque", "t (s)", "N·m"});
    html += "</div>\n";
  }
  html += "<h2>Tool position</h2>\n<div class=\"panels\">\n";
  html += line_plot(
      {{"‖x_ref − x_true‖", t,
        column(log, [](const Row s) { return (s.truth.x_ref - s.truth.x).norm() * 1000.0; }), kOther, false}},
      {"Cartesian error of the tool", "t (s)", "mm"});
  html += "</div>\n";
  return html;
}

}  // namespace

std::string html_report(const SessionView& log, const RunInfo& info, const Metrics& m) {
  const std::vector<double> t = column(log, [](const Row s) { return s.rec.t; });
  std::string html = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>exoservo: " +
                     html_escape(info.exercise + " / " + info.controller + " / " + info.subject) +
                     "</title>\n<style>body{font-family:sans-serif;margin:24px;max-width:1600px}"
                     "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:3px 8px;text-align:right}"
                     "th{background:#f4f4f4}.panels{display:flex;flex-wrap:wrap;gap:8px}h2{margin-top:28px}"
                     ".stop{color:#b00;font-weight:bold}</style></head><body>\n";
  html += "<h1>" + html_escape(info.exercise) + " &middot; " + html_escape(info.controller) + " &middot; subject " +
          html_escape(info.subject) + "</h1>\n";
  html += "<p>seed " + std::to_string(info.seed) + ", " + num(m.duration_s, 2) + (info.live ? " s live at " : " s simulated at ") +
          num(1.0 / info.dt, 0) + " Hz (" + std::to_string(m.ticks) + " ticks), " + num(m.real_time_factor, 1) +
          "&times; real time; controller tick " + num(m.tick_us_p50, 2) + " &micro;s median, " + num(m.tick_us_p99, 2) +
          " &micro;s p99.</p>\n";
  if (info.live) {
    html += "<p>A live run: the errors are taken against " + html_escape(info.scored_against) + ".</p>\n";
  }
  if (info.stopped) {
    html += "<p class=\"stop\">The safety supervisor stopped the exercise.</p>\n";
  }

  html += safety_events(info);
  html += info.cartesian ? html::cartesian_sections(log, info, m) : joint_sections(log, info, m, t);
  html += "<p>Generated by exoservo. Every number above comes from the same log as log.csv.</p>\n</body></html>\n";
  return html;
}

}  // namespace exoservo::report
