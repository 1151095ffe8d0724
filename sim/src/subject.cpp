#include "exoservo/sim/subject.hpp"

#include "exoservo/core/config_node.hpp"

namespace exoservo::sim {
using core::ConfigNode;

Subject parse_subject(const ConfigNode& root) {
  root.allow_only({"name", "description", "age_years", "height_m", "mass_kg", "passive", "spasticity", "envelope"});
  Subject s;
  s.source = root.file();
  s.name = root.at("name").as_string();
  if (const auto d = root.find("description")) {
    s.description = d->as_string();
  }
  s.age_years = root.at("age_years").as_int_in(16, 110);
  s.height_m = root.at("height_m").as_double_in(1.2, 2.2);  // arm_segments' range
  s.mass_kg = root.at("mass_kg").as_double_in(30.0, 200.0);
  const ConfigNode passive = root.at("passive");
  passive.allow_only({"stiffness_nm_per_rad", "damping_nms_per_rad", "neutral_deg"});
  s.passive_stiffness = passive.at("stiffness_nm_per_rad").as_vector7_in(0.0, 100.0);
  s.passive_damping = passive.at("damping_nms_per_rad").as_vector7_in(0.0, 10.0);
  s.passive_neutral = passive.at("neutral_deg").as_vector7_in(-180.0, 180.0) * (core::kPi / 180.0);
  if (const auto sp = root.find("spasticity")) {
    sp->allow_only({"enabled", "threshold_deg_s", "gain_nms_per_rad", "catch_nm", "onset_s", "release_s"});
    s.spasticity.enabled = sp->at("enabled").as_bool();
    s.spasticity.threshold_speed = core::deg_to_rad(sp->at("threshold_deg_s").as_double_in(0.0, 500.0));
    s.spasticity.gain = sp->at("gain_nms_per_rad").as_double_in(0.0, 50.0);
    s.spasticity.catch_torque = sp->at("catch_nm").as_double_in(0.0, 30.0);
    s.spasticity.onset_s = sp->at("onset_s").as_double_in(1e-3, 5.0);
    s.spasticity.release_s = sp->at("release_s").as_double_in(1e-3, 5.0);
  }
  if (const auto envelope = root.find("envelope")) {
    s.envelope = control::parse_envelope(*envelope);
  }
  return s;
}

Subject load_subject(const std::string& path) { return parse_subject(ConfigNode::load_file(path)); }

}  // namespace exoservo::sim
