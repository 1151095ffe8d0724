#include "exoservo/kinematics/swivel_angle.hpp"

#include <cmath>

#include "exoservo/kinematics/regressor.hpp"

namespace exoservo::kinematics {

double swivel_angle(const Vector3& shoulder, const Vector3& elbow, const Vector3& wrist, const Vector3& gravity,
                    double tolerance_m) noexcept {
  const Vector3 line = wrist - shoulder;
  const double length = line.norm();
  const double g_norm = gravity.norm();
  if (!(length > 0.0) || !(g_norm > 0.0)) {
    return 0.0;
  }
  const Vector3 u = line / length;
  const Vector3 down = gravity / g_norm;
  const Vector3 b = elbow - shoulder;
  // With r and n the parts of `down` and b perpendicular to u: r·n = down·b − (down·u)(b·u) and
  // u·(r × n) = u·(down × b), so neither projection has to be formed.
  const double cosine_part = down.dot(b) - down.dot(u) * b.dot(u);
  const double sine_part = u.dot(down.cross(b));
  if (std::hypot(cosine_part, sine_part) < tolerance_m) {
    return 0.0;
  }
  return std::atan2(sine_part, cosine_part);
}

double swivel_angle(const Frames& frames, const Vector3& gravity) noexcept {
  return swivel_angle(frames.o_base[0], frames.o_base[kUpperArmJoint - 1], frames.o_base[kForearmJoint - 1], gravity);
}

}  // namespace exoservo::kinematics
