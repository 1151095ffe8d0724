// A fisheye test camera (OpenCV's equidistant model): 640×480, about 120° across, coefficients of
// the size cv::fisheye::calibrate finds for such lenses. Not shipped: the Kinect v1 is not one.
#pragma once

#include "exoservo/vision/camera_model.hpp"

namespace exoservo::testing {

inline vision::CameraModel fisheye_camera() {
  vision::CameraModel c;
  c.lens = vision::Lens::kFisheye;
  c.width = 640;
  c.height = 480;
  c.fx = 285.0;
  c.fy = 284.0;
  c.cx = 322.5;
  c.cy = 238.0;
  c.k1 = 0.05;
  c.k2 = -0.02;
  c.k3 = 0.006;
  c.k4 = -0.001;
  c.name = "fisheye test camera";
  return c;
}

}  // namespace exoservo::testing
