#include "exoservo/control/supervisor.hpp"
#include "exoservo/core/config_node.hpp"

namespace exoservo::control {

SupervisorLimits parse_supervisor_limits(const core::ConfigNode& node) {
  node.allow_only({"workspace_margin_deg", "velocity_fraction", "torque_rate_nm_s", "torque_trip_factor",
                   "torque_trip_s", "hold_damping_nms_per_rad", "hold_s", "tracking_error_deg",
                   "tracking_error_m", "stall_reference_deg", "resistance_nm", "resistance_sustain_s",
                   "resistance_resume_s", "resistance_pause_budget_s"});
  SupervisorLimits l;
  l.workspace_margin = core::deg_to_rad(node.at("workspace_margin_deg").as_double_in(0.0, 20.0));
  l.velocity_fraction = node.at("velocity_fraction").as_double_in(0.05, 1.0);
  l.torque_rate = node.at("torque_rate_nm_s").as_double_in(1.0, 1e6);
  l.torque_trip_factor = node.at("torque_trip_factor").as_double_in(1.0, 10.0);
  l.torque_trip_time = node.at("torque_trip_s").as_double_in(0.0, 5.0);
  l.hold_damping = node.at("hold_damping_nms_per_rad").as_double_in(0.0, 100.0);
  l.hold_time = node.at("hold_s").as_double_in(0.0, 60.0);
  if (const auto e = node.find("tracking_error_deg")) {
    l.tracking_error_joint = core::deg_to_rad(e->as_double_in(0.5, 90.0));
  }
  if (const auto e = node.find("tracking_error_m")) {
    l.tracking_error_cartesian = e->as_double_in(0.005, 0.5);
  }
  if (const auto e = node.find("stall_reference_deg")) {
    l.stall_reference = e->as_vector7_in(0.2, 90.0) * (core::kPi / 180.0);
  }
  ResistanceLimits& r = l.resistance;
  if (const auto e = node.find("resistance_nm")) {
    r.threshold = e->as_vector7_in(0.1, 1000.0);
  }
  if (const auto e = node.find("resistance_sustain_s")) {
    r.sustain_time = e->as_double_in(0.01, 5.0);
  }
  if (const auto e = node.find("resistance_resume_s")) {
    r.resume_time = e->as_double_in(0.0, 30.0);
  }
  if (const auto e = node.find("resistance_pause_budget_s")) {
    r.pause_budget = e->as_double_in(0.0, 60.0);  // the loops reserve room for this many seconds more
  }
  return l;
}

}  // namespace exoservo::control
