#include "exoservo/calibration/calibration_file.hpp"

#include <cmath>

#include "exoservo/calibration/extrinsics.hpp"
#include "exoservo/core/config_node.hpp"
#include "exoservo/core/error.hpp"
#include "exoservo/core/number_text.hpp"
#include "exoservo/kinematics/regressor.hpp"

namespace exoservo::calibration {
namespace {

constexpr const char* kSchema = "exoservo.calibration/1";

std::string numbers(const double* v, int n) {
  std::string s = "[";
  for (int i = 0; i < n; ++i) {
    if (i > 0) {
      s += ", ";
    }
    core::append_number(s, v[i]);
  }
  return s + "]";
}

std::string matrix_text(const core::Isometry3& T) {
  double v[16];
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      v[r * 4 + c] = T.matrix()(r, c);
    }
  }
  return numbers(v, 16);
}

std::string number(double v) {
  std::string s;
  core::append_number(s, v);
  return s;
}

std::string quoted(std::string s) {
  for (char& ch : s) {
    if (ch == '"' || ch == '\\' || ch == '\n') {
      ch = '_';
    }
  }
  return "\"" + s + "\"";
}

// A row-major 4×4 rigid transform: last row 0 0 0 1, an orthonormal rotation with det +1.
core::Isometry3 read_rigid(const core::ConfigNode& node) {
  const std::vector<double> v = node.as_doubles(16);
  Eigen::Matrix4d M;
  for (int i = 0; i < 16; ++i) {
    M(i / 4, i % 4) = v[static_cast<std::size_t>(i)];
  }
  const Eigen::Matrix3d R = M.topLeftCorner<3, 3>();
  if ((R * R.transpose() - Eigen::Matrix3d::Identity()).norm() > 1e-6 || R.determinant() < 0.0 ||
      (M.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() > 1e-12) {
    node.fail("not a rigid transform (row-major 4×4: an orthonormal rotation, the last row 0 0 0 1)");
  }
  core::Isometry3 T = core::Isometry3::Identity();
  T.matrix() = M;
  return T;
}

}  // namespace

CalibrationFile calibration_from(const ExtrinsicsResult& r, const vision::CameraModel& camera,
                                 const std::string& intrinsics, const std::string& dataset, const std::string& created) {
  CalibrationFile c;
  c.camera = camera;
  c.T_base_cam = r.T_cam_base.inverse();
  c.T_tool_bundle = r.T_tool_bundle;
  c.kinematics = r.parameters.size() > 12;
  c.d_e_correction_m = r.d_e_correction;
  c.d_w_correction_m = r.d_w_correction;
  c.joint_offsets_rad = r.joint_offsets;
  for (const EstimatedParameter& p : r.parameters) {
    if (!p.determined) {
      c.held.push_back(p.name);
    }
  }
  c.intrinsics = intrinsics;
  c.dataset = dataset;
  c.created = created;
  c.rms_px = r.rms_px;
  c.holdout_rms_px = r.holdout_rms_px;
  c.frames = r.frames;
  c.dwells = r.dwells;
  return c;
}

std::string calibration_yaml(const CalibrationFile& c) {
  std::string s = "# exoservo calibration (docs/calibration.md). Transforms are row-major 4x4, metres.\n";
  s += std::string("schema: ") + kSchema + "\n";
  s += "created: " + quoted(c.created) + "\n";
  s += "dataset: " + quoted(c.dataset) + "\n";
  if (!c.robot.empty()) {
    s += "robot: " + quoted(c.robot) + "\n";
  }
  s += "intrinsics: " + quoted(c.intrinsics) + "\n";
  if (c.camera) {
    const vision::CameraModel& k = *c.camera;
    s += "# the lens the placement was solved with (radial-tangential: k1 k2 p1 p2 k3; fisheye: k1 k2 k3 k4)\n";
    s += std::string("camera: {lens: ") + (k.lens == vision::Lens::kFisheye ? "fisheye" : "radial-tangential") +
         ", width: " + std::to_string(k.width) + ", height: " + std::to_string(k.height) + ", fx: " + number(k.fx) +
         ", fy: " + number(k.fy) + ", cx: " + number(k.cx) + ", cy: " + number(k.cy) + ", k1: " + number(k.k1) +
         ", k2: " + number(k.k2) + ", p1: " + number(k.p1) + ", p2: " + number(k.p2) + ", k3: " + number(k.k3) +
         ", k4: " + number(k.k4) + ", rate_hz: " + number(k.rate_hz) + "}\n";
  }
  s += "# the camera in the base frame, as the loop uses it\n";
  s += "T_base_cam: " + matrix_text(c.T_base_cam) + "\n";
  s += "# the cuff's tag bundle in the tool frame\n";
  s += "T_tool_bundle: " + matrix_text(c.T_tool_bundle) + "\n";
  s += "kinematics:\n";
  s += std::string("  solved: ") + (c.kinematics ? "true" : "false") + "\n";
  s += "  d_e_correction_m: " + number(c.d_e_correction_m) + "\n";
  s += "  d_w_correction_m: " + number(c.d_w_correction_m) + "\n";
  s += "  joint_offsets_rad: " + numbers(c.joint_offsets_rad.data(), core::kDof) + "\n";
  s += "  held: [";
  for (std::size_t i = 0; i < c.held.size(); ++i) {
    s += (i > 0 ? ", " : "") + quoted(c.held[i]);
  }
  s += "]\n";
  s += "residuals:\n";
  s += "  rms_px: " + number(c.rms_px) + "\n";
  s += "  holdout_rms_px: " + number(c.holdout_rms_px) + "\n";
  s += "  frames: " + std::to_string(c.frames) + "\n";
  s += "  dwells: " + std::to_string(c.dwells) + "\n";
  return s;
}

void check_robot(const CalibrationFile& c, const kinematics::RobotModel& robot, const std::string& path) {
  if (!c.robot.empty() && c.robot != robot.name) {
    throw ConfigError(path, 0, "robot", c.robot,
                      "this calibration was solved for the robot '" + c.robot + "', the session's robot is '" +
                          robot.name + "' (" + (robot.source.empty() ? robot.name : robot.source) + ")");
  }
}

CalibrationFile load_calibration_file(const std::string& path) {
  const core::ConfigNode root = core::ConfigNode::load_file(path);
  CalibrationFile c;
  if (!root.has("schema")) {  // the minimal form a dataset's meta.yaml keeps
    root.allow_only({"T_base_cam"});
    c.T_base_cam = read_rigid(root.at("T_base_cam"));
    return c;
  }
  root.allow_only(
      {"schema", "created", "dataset", "robot", "intrinsics", "camera", "T_base_cam", "T_tool_bundle", "kinematics",
       "residuals"});
  const core::ConfigNode schema = root.at("schema");
  if (schema.as_string() != kSchema) {
    schema.fail(std::string("unknown calibration schema (this version reads ") + kSchema + ")");
  }
  c.created = root.at("created").as_string();
  c.dataset = root.at("dataset").as_string();
  if (const auto robot = root.find("robot")) {
    c.robot = robot->as_string();
  }
  c.intrinsics = root.at("intrinsics").as_string();
  if (const auto camera = root.find("camera")) {
    camera->allow_only({"lens", "width", "height", "fx", "fy", "cx", "cy", "k1", "k2", "p1", "p2", "k3", "k4", "rate_hz"});
    vision::CameraModel k;
    const core::ConfigNode lens = camera->at("lens");
    if (lens.as_string() != "fisheye" && lens.as_string() != "radial-tangential") {
      lens.fail("expected fisheye or radial-tangential");
    }
    k.lens = lens.as_string() == "fisheye" ? vision::Lens::kFisheye : vision::Lens::kRadialTangential;
    k.k4 = camera->at("k4").as_double();
    k.width = camera->at("width").as_int_in(1, 20000);
    k.height = camera->at("height").as_int_in(1, 20000);
    k.fx = camera->at("fx").as_double();
    k.fy = camera->at("fy").as_double();
    k.cx = camera->at("cx").as_double();
    k.cy = camera->at("cy").as_double();
    k.k1 = camera->at("k1").as_double();
    k.k2 = camera->at("k2").as_double();
    k.p1 = camera->at("p1").as_double();
    k.p2 = camera->at("p2").as_double();
    k.k3 = camera->at("k3").as_double();
    k.rate_hz = camera->at("rate_hz").as_double_in(0.1, 1000.0);
    k.name = path + " (camera)";
    if (const vision::CameraModel::Problem p = k.problem(); !p.message.empty()) {
      camera->fail(p.field + ": " + p.message);
    }
    c.camera = k;
  }
  c.T_base_cam = read_rigid(root.at("T_base_cam"));
  c.T_tool_bundle = read_rigid(root.at("T_tool_bundle"));
  const core::ConfigNode k = root.at("kinematics");
  k.allow_only({"solved", "d_e_correction_m", "d_w_correction_m", "joint_offsets_rad", "held"});
  c.kinematics = k.at("solved").as_bool();
  // A correction beyond a few centimetres or degrees is not a calibration of this arm.
  c.d_e_correction_m = k.at("d_e_correction_m").as_double_in(-0.1, 0.1);
  c.d_w_correction_m = k.at("d_w_correction_m").as_double_in(-0.1, 0.1);
  c.joint_offsets_rad = k.at("joint_offsets_rad").as_vector7_in(-0.2, 0.2);
  const core::ConfigNode held = k.at("held");
  for (std::size_t i = 0; i < held.size(); ++i) {
    c.held.push_back(held[i].as_string());
  }
  const core::ConfigNode r = root.at("residuals");
  r.allow_only({"rms_px", "holdout_rms_px", "frames", "dwells"});
  c.rms_px = r.at("rms_px").as_double_in(0, 1e6);
  c.holdout_rms_px = r.at("holdout_rms_px").as_double_in(0, 1e6);
  c.frames = r.at("frames").as_int_in(0, 100000000);
  c.dwells = r.at("dwells").as_int_in(0, 100000000);
  return c;
}

kinematics::RobotModel apply_corrections(const kinematics::RobotModel& model, const CalibrationFile& c) {
  kinematics::RobotModel m = model;
  m.joints[kinematics::kUpperArmJoint - 1].dh.d += c.d_e_correction_m;
  m.joints[kinematics::kForearmJoint - 1].dh.d += c.d_w_correction_m;
  for (int j = 0; j < core::kDof; ++j) {
    m.joints[static_cast<std::size_t>(j)].dh.theta_offset += c.joint_offsets_rad[j];
  }
  m.T_link7_tool = model.T_link7_tool * c.T_tool_bundle;
  return m;
}

}  // namespace exoservo::calibration
