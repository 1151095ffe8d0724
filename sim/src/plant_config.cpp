#include "exoservo/sim/plant_config.hpp"

#include "exoservo/core/config_node.hpp"

namespace exoservo::sim {
using core::ConfigNode;

PlantConfig parse_plant_config(const ConfigNode& node) {
  node.allow_only({"full_inertia", "mass_perturbation", "com_perturbation_m", "subject_arm", "friction",
                   "torque_saturation", "command_delay_ticks", "actuator_time_constant_s", "encoder", "human_passive",
                   "spasticity", "disturbance", "end_stop_margin_deg", "dh_twist_error_deg", "cuff",
                   "transmission"});
  PlantConfig c;
  c.full_inertia = node.at("full_inertia").as_bool();
  c.mass_perturbation = node.at("mass_perturbation").as_double_in(0.0, 0.5);
  c.com_perturbation_m = node.at("com_perturbation_m").as_double_in(0.0, 0.05);
  c.subject_arm = node.at("subject_arm").as_bool();
  const ConfigNode friction = node.at("friction");
  friction.allow_only({"coulomb_nm", "viscous_nms_per_rad"});
  c.coulomb = friction.at("coulomb_nm").as_vector7_in(0.0, 20.0);
  c.viscous = friction.at("viscous_nms_per_rad").as_vector7_in(0.0, 20.0);
  c.torque_saturation = node.at("torque_saturation").as_bool();
  c.command_delay_ticks = node.at("command_delay_ticks").as_int_in(0, 8);
  c.actuator_time_constant = node.at("actuator_time_constant_s").as_double_in(0.0, 0.05);
  const ConfigNode encoder = node.at("encoder");
  encoder.allow_only({"counts_per_rev", "velocity_filter_hz", "ideal_velocity", "zero_offset_deg"});
  c.encoder_counts_per_rev = encoder.at("counts_per_rev").as_vector7_in(0.0, 1e9);
  c.velocity_filter_hz = encoder.at("velocity_filter_hz").as_double_in(0.1, 1000.0);
  if (const auto ideal = encoder.find("ideal_velocity")) {
    c.ideal_velocity = ideal->as_bool();
  }
  // The less friendly plant (issue 14 item 7): optional, so that a session file written before it
  // (a dataset's meta.yaml) still reads, as the plant it described.
  if (const auto offset = encoder.find("zero_offset_deg")) {
    c.encoder_zero_offset = core::deg_to_rad(offset->as_double_in(0.0, 5.0));
  }
  if (const auto twist = node.find("dh_twist_error_deg")) {
    c.twist_error = core::deg_to_rad(twist->as_double_in(0.0, 5.0));
  }
  if (const auto cuff = node.find("cuff")) {
    cuff->allow_only({"enabled", "mass_kg", "stiffness_n_per_m", "damping_ratio"});
    c.cuff = cuff->at("enabled").as_bool();
    c.cuff_mass_kg = cuff->at("mass_kg").as_double_in(0.01, 2.0);
    c.cuff_stiffness_n_per_m = cuff->at("stiffness_n_per_m").as_double_in(100.0, 1e6);
    c.cuff_damping_ratio = cuff->at("damping_ratio").as_double_in(0.0, 5.0);
  }
  if (const auto drives = node.find("transmission")) {
    drives->allow_only({"enabled", "stiffness_nm_per_rad", "lost_motion_arcmin", "damping_ratio"});
    c.transmission = drives->at("enabled").as_bool();
    c.transmission_stiffness = drives->at("stiffness_nm_per_rad").as_vector7_in(100.0, 1e7);
    c.transmission_lost_motion = core::deg_to_rad(drives->at("lost_motion_arcmin").as_double_in(0.0, 60.0) / 60.0);
    c.transmission_damping_ratio = drives->at("damping_ratio").as_double_in(0.0, 2.0);
  }
  c.human_passive = node.at("human_passive").as_bool();
  c.spasticity = node.at("spasticity").as_bool();
  const ConfigNode disturbance = node.at("disturbance");
  disturbance.allow_only({"enabled", "std_nm", "bandwidth_hz"});
  c.disturbance = disturbance.at("enabled").as_bool();
  c.disturbance_std = disturbance.at("std_nm").as_vector7_in(0.0, 50.0);
  c.disturbance_bandwidth_hz = disturbance.at("bandwidth_hz").as_double_in(0.01, 500.0);
  c.end_stop_margin = core::deg_to_rad(node.at("end_stop_margin_deg").as_double_in(0.0, 45.0));
  return c;
}

}  // namespace exoservo::sim
