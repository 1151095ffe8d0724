#include "exoservo/kinematics/anthropometrics.hpp"

#include <string>

#include "exoservo/core/error.hpp"
#include "exoservo/kinematics/regressor.hpp"

namespace exoservo::kinematics {
namespace {

struct SegmentRatios {
  double length_per_height;    // Drillis & Contini (1966), Winter (2009) Fig. 4.1
  double mass_fraction;        // Dempster (1955), Winter (2009) Table 4.1
  double com_fraction;         // from the proximal end, Winter (2009) Table 4.1
  double gyration_fraction;    // about the centre of mass, Winter (2009) Table 4.1
  double axial_to_transverse;  // de Leva (1996) Table 4 (males): r_long / mean(r_sag, r_trans)
};

constexpr SegmentRatios kUpperArmRatios{0.186, 0.028, 0.436, 0.322, 15.8 / ((28.5 + 26.9) / 2.0)};
constexpr SegmentRatios kForearmRatios{0.146, 0.016, 0.430, 0.303, 12.1 / ((27.6 + 26.5) / 2.0)};
constexpr SegmentRatios kHandRatios{0.108, 0.006, 0.506, 0.297, 40.1 / ((62.8 + 51.3) / 2.0)};

SegmentParameters scale(const SegmentRatios& r, double height, double body_mass) {
  SegmentParameters s;
  s.length = r.length_per_height * height;
  s.mass = r.mass_fraction * body_mass;
  s.com_from_proximal = r.com_fraction * s.length;
  s.gyration_transverse = r.gyration_fraction * s.length;
  s.gyration_axial = r.axial_to_transverse * s.gyration_transverse;
  return s;
}

}  // namespace

ArmSegments arm_segments(double height_m, double body_mass_kg) {
  if (!(height_m >= 1.2 && height_m <= 2.2)) {
    throw InputError("arm_segments: height must be 1.2–2.2 m (an adult), got " + std::to_string(height_m));
  }
  if (!(body_mass_kg >= 30.0 && body_mass_kg <= 200.0)) {
    throw InputError("arm_segments: body mass must be 30–200 kg, got " + std::to_string(body_mass_kg));
  }
  return {scale(kUpperArmRatios, height_m, body_mass_kg), scale(kForearmRatios, height_m, body_mass_kg),
          scale(kHandRatios, height_m, body_mass_kg)};
}

RigidBody segment_body(const SegmentParameters& segment, const Vector3& proximal, int axis) {
  RigidBody body;
  body.mass = segment.mass;
  body.com = proximal + segment.com_from_proximal * Vector3::Unit(axis);
  const double transverse = segment.mass * segment.gyration_transverse * segment.gyration_transverse;
  body.inertia = transverse * Matrix3::Identity();
  body.inertia(axis, axis) = segment.mass * segment.gyration_axial * segment.gyration_axial;
  return body;
}

RobotModel with_subject_arm(const RobotModel& model, const ArmSegments& arm) {
  constexpr int kX = 0;
  constexpr int kZ = 2;
  const double d_e = model.joints[kUpperArmJoint - 1].dh.d;
  const double d_w = model.joints[kForearmJoint - 1].dh.d;
  RobotModel out = with_attached_body(model, kUpperArmJoint, segment_body(arm.upper_arm, Vector3(0, 0, -d_e), kZ));
  out = with_attached_body(out, kForearmJoint, segment_body(arm.forearm, Vector3(0, 0, -d_w), kZ));
  out = with_attached_body(out, kDof, segment_body(arm.hand, Vector3::Zero(), kX));
  return out;
}

}  // namespace exoservo::kinematics
