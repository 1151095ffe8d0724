// The elbow's swivel angle: the arm's one redundant degree once the hand's pose is fixed, and the
// quantity clinicians and the human-arm literature describe redundancy by (the elbow turning
// about the line from the shoulder to the wrist). Issue 5 asks the null space to keep it
// human-like; the sessions log it so that can be seen.
#pragma once

#include "exoservo/kinematics/forward_kinematics.hpp"

namespace exoservo::kinematics {

/// Swivel angle of the elbow E about the line from the shoulder S to the wrist W, rad in (−π, π]:
/// 0 when the elbow lies in the vertical plane through that line on gravity's side (the elbow
/// hanging below it), positive by the right-hand rule about S→W. Where it is undefined, the
/// elbow on the line (arm straight) or the line along gravity, within `tolerance_m` (the
/// distance of the elbow from the line times the line's horizontal extent over its length),
/// it returns 0.
double swivel_angle(const Vector3& shoulder, const Vector3& elbow, const Vector3& wrist, const Vector3& gravity,
                    double tolerance_m = 1e-4) noexcept;

/// The same for the arm in `frames`: the shoulder is frame 1's origin, the elbow frame 3's
/// (d_e along the upper arm), the wrist frame 5's (d_w along the forearm). Real-time safe.
double swivel_angle(const Frames& frames, const Vector3& gravity) noexcept;

}  // namespace exoservo::kinematics
