// The shipped camera and tag bundle, as the vision tests load them.
#pragma once

#include "exoservo/vision/camera_file.hpp"
#include "exoservo/vision/tag_bundle.hpp"
#include "models.hpp"

namespace exoservo::testing {

/// config/cameras/kinect-v1.yaml
inline vision::CameraModel shipped_kinect() { return vision::load_camera(shipped_file("cameras", "kinect-v1")); }

/// config/bundles/hand-cuff.yaml
inline vision::TagBundle shipped_cuff() { return vision::load_bundle(shipped_file("bundles", "hand-cuff")); }

}  // namespace exoservo::testing
