// Human-arm segment parameters from a subject's height and body mass, and their attachment to the
// exoskeleton links they ride on.
//
// Sources (ratios in anthropometrics.cpp, one table):
//  - segment lengths as fractions of height: Drillis & Contini (1966), as reproduced in
//    D. A. Winter, Biomechanics and Motor Control of Human Movement, 4th ed., Wiley 2009, Fig. 4.1;
//  - segment mass fractions, centre of mass from the proximal joint and radius of gyration about
//    the centre of mass (transverse axes): Dempster (1955) via Winter (2009), Table 4.1;
//  - radius of gyration about the long axis (Winter gives none): de Leva (1996), "Adjustments to
//    Zatsiorsky–Seluyanov's segment inertia parameters", J. Biomech. 29(9), Table 4 (males), as the
//    ratio of longitudinal to transverse radius applied to Winter's transverse radius.
#pragma once

#include "exoservo/kinematics/robot_model.hpp"

namespace exoservo::kinematics {

struct SegmentParameters {
  double mass = 0.0;                 ///< kg
  double length = 0.0;               ///< proximal to distal joint (hand: wrist to knuckle III), m
  double com_from_proximal = 0.0;    ///< m, along the segment's long axis
  double gyration_transverse = 0.0;  ///< radius of gyration about the centre of mass, m
  double gyration_axial = 0.0;       ///< radius of gyration about the long axis, m
};

struct ArmSegments {
  SegmentParameters upper_arm;
  SegmentParameters forearm;
  SegmentParameters hand;
};

/// Segments of an adult of the given height (m, 1.2–2.2) and body mass (kg, 30–200); throws
/// InputError outside those ranges.
ArmSegments arm_segments(double height_m, double body_mass_kg);

/// Inertial body of a segment, centred on its long axis, for a long axis along `axis` (0 x, 1 y,
/// 2 z) with the proximal joint at `proximal` (link frame) and the segment pointing along +axis.
RigidBody segment_body(const SegmentParameters& segment, const Vector3& proximal, int axis);

/// The exoskeleton with the subject's arm attached: the upper arm to link 3 (it turns with the
/// internal/external rotation joint; frame 3 sits at the elbow, the shoulder at −d_e on z_3), the
/// forearm to link 5 (turns with pronation/supination; frame 5 sits at the wrist, the elbow at
/// −d_w on z_5), the hand to link 7 (frame 7 at the wrist, the hand along +x_7).
RobotModel with_subject_arm(const RobotModel& model, const ArmSegments& arm);

}  // namespace exoservo::kinematics
