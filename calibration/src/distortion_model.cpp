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
  throw InputError("--model: unknown camera model '" + name + "' (known: pinhole-radtan, pinhole-radtan-k3)");
}

const char* to_string(DistortionModel model) noexcept {
  return model == DistortionModel::kPinholeRadtanK3 ? "pinhole-radtan-k3" : "pinhole-radtan";
}

}  // namespace exoservo::calibration
