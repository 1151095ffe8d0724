#include "exoservo/datasets/meta.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "exoservo/core/config_node.hpp"
#include "exoservo/core/error.hpp"
#include "exoservo/datasets/format.hpp"

namespace exoservo::datasets {

const StreamCount* stream_count(const DatasetMeta& meta, const std::string& stream) {
  for (const StreamCount& c : meta.streams) {
    if (c.stream == stream) {
      return &c;
    }
  }
  return nullptr;
}

const std::vector<std::string>& file_roles() {
  static const std::vector<std::string> roles = {"robot",      "intrinsics", "calibration", "bundle",
                                                 "subject",    "exercise",   "controller",  "session",
                                                 "tracker",    "simulated_camera"};
  return roles;
}

std::string file_copy(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw DatasetError(path + ": cannot be read to keep a copy in the dataset");
  }
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<const char*> required_streams(const std::string& producer) {
  if (producer == "import") {
    return {kCamera};
  }
  if (producer == "robot-server") {
    return {kTruth};
  }
  return {kJoints, kMeasurements, kEvents, kEstimates};
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return buf;
}

void write_meta(const std::string& dir, const DatasetMeta& meta) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  // A new dataset's is this build's; one read and written back (add-truth) keeps the version its
  // streams were written in.
  out << YAML::Key << "format" << YAML::Value << (meta.format.empty() ? std::string(kFormat) : meta.format);
  out << YAML::Key << "exoservo_version" << YAML::Value << meta.exoservo_version;
  out << YAML::Key << "created_utc" << YAML::Value << meta.created_utc;
  out << YAML::Key << "producer" << YAML::Value << meta.producer;
  out << YAML::Key << "seed" << YAML::Value << meta.seed;
  out << YAML::Key << "camera" << YAML::Value << meta.camera;
  out << YAML::Key << "complete" << YAML::Value << meta.complete;
  if (meta.robot_clock_offset_ns) {
    out << YAML::Key << "robot_clock_offset_ns" << YAML::Value << *meta.robot_clock_offset_ns;
  }
  out << YAML::Key << "streams" << YAML::Value << YAML::BeginMap;
  for (const StreamCount& s : meta.streams) {
    out << YAML::Key << s.stream << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "rows"
        << YAML::Value << s.rows << YAML::Key << "dropped" << YAML::Value << s.dropped << YAML::EndMap;
  }
  out << YAML::EndMap;
  out << YAML::Key << "files" << YAML::Value << YAML::BeginMap;
  for (const auto& [role, text] : meta.files) {
    out << YAML::Key << role << YAML::Value << YAML::Literal << text;
  }
  out << YAML::EndMap << YAML::EndMap;
  const std::string path = dir + "/meta.yaml";
  const std::string temp = path + ".tmp";
  {
    std::ofstream f(temp, std::ios::trunc);
    f << "# exoservo dataset (datasets/README.md)\n" << out.c_str() << "\n";
    if (!f) {
      throw DatasetError(temp + ": cannot be written");
    }
  }
  std::error_code ec;
  std::filesystem::rename(temp, path, ec);
  if (ec) {
    throw DatasetError(path + ": cannot be written (" + ec.message() + ")");
  }
}

DatasetMeta read_meta(const std::string& dir) {
  const std::string path = dir + "/meta.yaml";
  if (!std::filesystem::exists(path)) {
    throw DatasetError(dir + ": not a dataset (no meta.yaml)");
  }
  core::ConfigNode root = [&] {
    try {
      return core::ConfigNode::load_file(path);
    } catch (const ConfigError& e) {
      throw DatasetError(e.what());
    }
  }();
  try {
    root.allow_only(
        {"format", "exoservo_version", "created_utc", "producer", "seed", "camera", "complete", "robot_clock_offset_ns",
         "streams", "files"});
    const core::ConfigNode format = root.at("format");
    if (format.as_string() != kFormat && format.as_string() != kFormatV1) {
      format.fail(std::string("this build reads ") + kFormat + " and " + kFormatV1 + " only");
    }
    DatasetMeta meta;
    meta.format = format.as_string();
    meta.exoservo_version = root.at("exoservo_version").as_string();
    meta.created_utc = root.at("created_utc").as_string();
    const core::ConfigNode producer = root.at("producer");
    meta.producer = producer.as_string();
    if (meta.producer != "sim" && meta.producer != "run" && meta.producer != "import" &&
        meta.producer != "robot-server") {
      producer.fail("expected sim, run, import or robot-server");
    }
    meta.seed = static_cast<std::uint64_t>(root.at("seed").as_double_in(0, 1.8e19));
    meta.camera = root.at("camera").as_string();
    meta.complete = root.at("complete").as_bool();
    if (root.has("robot_clock_offset_ns")) {
      const core::ConfigNode offset = root.at("robot_clock_offset_ns");
      if (meta.producer != "run") {
        offset.fail("only a live run's recording (producer: run) has a robot clock");
      }
      // Whole nanoseconds within ±100 days: a double holds them exactly.
      const double ns = offset.as_double_in(-8.64e15, 8.64e15);
      if (ns != std::floor(ns)) {
        offset.fail("expected whole nanoseconds");
      }
      meta.robot_clock_offset_ns = static_cast<std::int64_t>(ns);
    }
    const core::ConfigNode streams = root.at("streams");
    streams.allow_only({kJoints, kMeasurements, kEvents, kTruth, kEstimates, kCamera});
    for (const std::string& key : streams.keys()) {
      const core::ConfigNode s = streams.at(key);
      s.allow_only({"rows", "dropped"});
      const auto count = [&s](const char* field) {
        const core::ConfigNode n = s.at(field);
        const double v = n.as_double_in(0, 1e18);
        if (v != std::floor(v)) {
          n.fail("expected a whole number of rows");
        }
        return static_cast<std::uint64_t>(v);
      };
      meta.streams.push_back({key, count("rows"), count("dropped")});
    }
    const core::ConfigNode files = root.at("files");
    for (const std::string& role : files.keys()) {
      const core::ConfigNode text = files.at(role);
      if (std::find(file_roles().begin(), file_roles().end(), role) == file_roles().end()) {
        text.fail("unknown file role '" + role + "' (known: robot, intrinsics, calibration, bundle, subject, "
                  "exercise, controller, session, tracker, simulated_camera)");
      }
      meta.files.emplace_back(role, text.as_string());
    }
    return meta;
  } catch (const ConfigError& e) {
    throw DatasetError(e.what());
  }
}

}  // namespace exoservo::datasets
