#include "exoservo/calibration/intrinsics.hpp"
#include "exoservo/core/error.hpp"

namespace exoservo::calibration {

DistortionModel parse_distortion_model(const std::string& name) {
  if (name == "pinhole-radtan") {
    return DistortionModel::kPinholeRadtan;
  }
  if (name == "pinhole-radtan-k3") {
    return DistortionModel::kPinholeRadtanK3;
  }
  if (name == "fisheye") {
    return DistortionModel::kFisheye;
  }
  throw InputError("--model: unknown camera model '" + name + "' (known: pinhole-radtan, pinhole-radtan-k3, fisheye)");
}

std::array<double, 10> lens_parameters(const vision::CameraModel& c) noexcept {
  return {c.fx, c.fy, c.cx, c.cy, c.k1, c.k2, c.p1, c.p2, c.k3, c.k4};
}

const char* to_string(DistortionModel model) noexcept {
  return model == DistortionModel::kPinholeRadtanK3 ? "pinhole-radtan-k3"
         : model == DistortionModel::kFisheye       ? "fisheye"
                                                    : "pinhole-radtan";
}

}  // namespace exoservo::calibration
