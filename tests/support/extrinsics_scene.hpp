// A synthetic eye-to-hand scene for the extrinsics tests and benchmark: a true arm and camera that
// differ from the nominal ones as a real exoskeleton on a patient would, and frames at random
// dwells seen through the shipped camera with corner noise (projected exactly by the camera
// model, independent of the renderer and the detector).
#pragma once

#include <random>
#include <string>
#include <vector>

#include "exoservo/calibration/extrinsics.hpp"
#include "exoservo/kinematics/forward_kinematics.hpp"
#include "exoservo/kinematics/regressor.hpp"
#include "exoservo/sim/camera_rig.hpp"
#include "vision_defaults.hpp"

namespace exoservo::testing {

struct ExtrinsicsScene {
  kinematics::RobotModel nominal = shipped_robot();
  kinematics::RobotModel arm = nominal;
  vision::CameraModel camera = shipped_kinect();
  vision::TagBundle bundle = shipped_cuff();
  core::Isometry3 T_cam_base;
  core::Isometry3 T_tool_bundle = core::Isometry3::Identity();

  ExtrinsicsScene() {
    arm.joints[kinematics::kUpperArmJoint - 1].dh.d += 0.012;
    arm.joints[kinematics::kForearmJoint - 1].dh.d -= 0.008;
    arm.joints[1].dh.theta_offset += 0.005;
    arm.joints[3].dh.theta_offset -= 0.004;
    T_cam_base = vision::look_at(core::Vector3(0.45, 0.25, -0.55), core::Vector3(0.30, 0.17, 0.40), core::Vector3::UnitX()).inverse();
    T_tool_bundle.linear() = Eigen::AngleAxisd(core::deg_to_rad(2.0), core::Vector3(0.3, -0.5, 0.8).normalized()).toRotationMatrix();
    T_tool_bundle.translation() = core::Vector3(0.005, -0.003, 0.004);
  }

  // The frame at q: every tag facing the camera with its corners inside the image.
  calibration::ExtrinsicsFrame see(const core::Vector7& q, int dwell, double noise_px, std::mt19937_64& rng) const {
    kinematics::Frames f;
    kinematics::forward_kinematics(arm, q, f);
    std::normal_distribution<double> noise(0.0, noise_px);
    calibration::ExtrinsicsFrame frame;
    frame.q = q;
    frame.dwell = dwell;
    frame.name = "dwell " + std::to_string(dwell);
    for (const vision::BundleTag& tag : bundle.tags) {
      const core::Isometry3 T_cam_tag = T_cam_base * f.T_base_tool * T_tool_bundle * tag.T_ee_tag;
      const core::Vector3 normal = T_cam_tag.linear().col(2);
      if (normal.dot(T_cam_tag.translation().normalized()) < 0.4) {
        continue;
      }
      calibration::SeenTag seen;
      seen.id = tag.id;
      bool inside = true;
      const auto corners = tag.corners_tag();
      for (int k = 0; k < 4; ++k) {
        const core::Vector2 px = camera.project(T_cam_tag * corners[static_cast<std::size_t>(k)]);
        inside = inside && px.x() > 5 && px.y() > 5 && px.x() < camera.width - 5 && px.y() < camera.height - 5;
        seen.corners[static_cast<std::size_t>(k)] = px + core::Vector2(noise(rng), noise(rng));
      }
      if (inside) {
        frame.tags.push_back(seen);
      }
    }
    return frame;
  }

  std::vector<calibration::ExtrinsicsFrame> dwells(int count, double noise_px, std::uint64_t seed, double spread = 0.35) const {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<calibration::ExtrinsicsFrame> frames;
    int dwell = 0;
    while (dwell < count) {
      core::Vector7 q;
      for (int j = 0; j < core::kDof; ++j) {
        const kinematics::JointLimits& l = nominal.joints[static_cast<std::size_t>(j)].limits;
        q[j] = 0.5 * (l.lower + l.upper) + spread * 0.5 * (l.upper - l.lower) * u(rng);
      }
      if (see(q, dwell, 0.0, rng).tags.empty()) {
        continue;
      }
      for (int k = 0; k < 3; ++k) {
        frames.push_back(see(q, dwell, noise_px, rng));
      }
      ++dwell;
    }
    return frames;
  }
};

}  // namespace exoservo::testing
