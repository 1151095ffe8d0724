#include "exoservo/core/config_node.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "exoservo/core/error.hpp"

namespace exoservo::core {

struct ConfigNode::State {
  YAML::Node node;
  std::string key;
  std::shared_ptr<const std::string> file;
  int fallback_line = 0;  // where a missing key would have been (the parent's line)
};

namespace {

int line_of(const YAML::Node& node, int fallback) {
  const YAML::Mark mark = node.Mark();
  return mark.line >= 0 ? mark.line + 1 : fallback;
}

std::string join_key(const std::string& parent, std::string_view child) {
  return parent.empty() ? std::string(child) : parent + "." + std::string(child);
}

}  // namespace

ConfigNode::ConfigNode(std::shared_ptr<const State> state) : state_(std::move(state)) {}

ConfigNode ConfigNode::parse(const std::string& text, const std::string& source_name) {
  auto state = std::make_shared<State>();
  state->file = std::make_shared<const std::string>(source_name);
  try {
    state->node = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(source_name, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "", "not valid YAML: " + e.msg);
  }
  if (!state->node || state->node.IsNull()) {
    throw ConfigError(source_name, 0, "", "", "the file is empty");
  }
  state->fallback_line = 1;
  return ConfigNode(state);
}

ConfigNode ConfigNode::load_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw ConfigError(path, 0, "", "", "cannot open the file for reading");
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) {
    throw ConfigError(path, 0, "", "", "read error");
  }
  return parse(text.str(), path);
}

bool ConfigNode::is_map() const { return state_->node.IsMap(); }
bool ConfigNode::is_sequence() const { return state_->node.IsSequence(); }
bool ConfigNode::is_scalar() const { return state_->node.IsScalar(); }

bool ConfigNode::has(std::string_view key) const {
  return is_map() && static_cast<bool>(state_->node[std::string(key)]);
}

std::optional<ConfigNode> ConfigNode::find(std::string_view key) const {
  if (!is_map()) {
    fail("expected a mapping of keys to values");
  }
  const std::string k(key);
  YAML::Node child = state_->node[k];
  if (!child) {
    return std::nullopt;
  }
  auto state = std::make_shared<State>();
  state->node = child;
  state->key = join_key(state_->key, key);
  state->file = state_->file;
  state->fallback_line = line();
  return ConfigNode(state);
}

ConfigNode ConfigNode::at(std::string_view key) const {
  std::optional<ConfigNode> child = find(key);
  if (!child) {
    throw ConfigError(file(), line(), join_key(state_->key, key), "", "missing key");
  }
  return *child;
}

std::vector<std::string> ConfigNode::keys() const {
  if (!is_map()) {
    fail("expected a mapping of keys to values");
  }
  std::vector<std::string> out;
  for (const auto& entry : state_->node) {
    out.push_back(entry.first.Scalar());
  }
  return out;
}

void ConfigNode::allow_only(std::initializer_list<std::string_view> allowed) const {
  if (!is_map()) {
    fail("expected a mapping of keys to values");
  }
  std::vector<std::string> seen;
  for (const auto& entry : state_->node) {
    const std::string name = entry.first.Scalar();
    const int at_line = line_of(entry.first, line());
    if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
      std::string list;
      for (std::string_view a : allowed) {
        list += (list.empty() ? "" : ", ") + std::string(a);
      }
      throw ConfigError(file(), at_line, join_key(state_->key, name), "", "unknown key (allowed here: " + list + ")");
    }
    if (std::find(seen.begin(), seen.end(), name) != seen.end()) {
      throw ConfigError(file(), at_line, join_key(state_->key, name), "", "duplicate key");
    }
    seen.push_back(name);
  }
}

std::size_t ConfigNode::size() const {
  if (!is_sequence()) {
    fail("expected a list");
  }
  return state_->node.size();
}

ConfigNode ConfigNode::operator[](std::size_t index) const {
  if (index >= size()) {
    fail("list has no item " + std::to_string(index));
  }
  auto state = std::make_shared<State>();
  state->node = state_->node[index];
  state->key = state_->key + "[" + std::to_string(index) + "]";
  state->file = state_->file;
  state->fallback_line = line();
  return ConfigNode(state);
}

void ConfigNode::expect_size(std::size_t n) const {
  if (size() != n) {
    fail("expected a list of " + std::to_string(n) + " items, found " + std::to_string(size()));
  }
}

double ConfigNode::as_double() const {
  if (!is_scalar()) {
    fail("expected a number");
  }
  double value = 0.0;
  try {
    value = state_->node.as<double>();
  } catch (const YAML::Exception&) {
    fail("expected a number");
  }
  if (!std::isfinite(value)) {
    fail("expected a finite number");
  }
  return value;
}

double ConfigNode::as_double_in(double lo, double hi) const {
  const double value = as_double();
  if (value < lo || value > hi) {
    std::ostringstream range;
    range << "out of range [" << lo << ", " << hi << "]";
    fail(range.str());
  }
  return value;
}

int ConfigNode::as_int_in(int lo, int hi) const {
  if (!is_scalar()) {
    fail("expected an integer");
  }
  long long value = 0;
  try {
    value = state_->node.as<long long>();
  } catch (const YAML::Exception&) {
    fail("expected an integer");
  }
  if (value < lo || value > hi) {
    fail("out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return static_cast<int>(value);
}

bool ConfigNode::as_bool() const {
  if (!is_scalar()) {
    fail("expected true or false");
  }
  try {
    return state_->node.as<bool>();
  } catch (const YAML::Exception&) {
    fail("expected true or false");
  }
}

std::string ConfigNode::as_string() const {
  if (!is_scalar()) {
    fail("expected a text value");
  }
  return state_->node.Scalar();
}

std::vector<double> ConfigNode::as_doubles(std::size_t n) const {
  if (!is_sequence()) {
    fail("expected a list of " + std::to_string(n) + " numbers");
  }
  expect_size(n);
  std::vector<double> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    out.push_back((*this)[i].as_double());
  }
  return out;
}

Vector3 ConfigNode::as_vector3() const {
  const std::vector<double> v = as_doubles(3);
  return {v[0], v[1], v[2]};
}

Vector7 ConfigNode::as_vector7_in(double lo, double hi) const {
  expect_size(static_cast<std::size_t>(kDof));
  Vector7 v;
  for (int i = 0; i < kDof; ++i) {
    v[i] = (*this)[static_cast<std::size_t>(i)].as_double_in(lo, hi);
  }
  return v;
}

const std::string& ConfigNode::file() const { return *state_->file; }
int ConfigNode::line() const { return line_of(state_->node, state_->fallback_line); }
const std::string& ConfigNode::key() const { return state_->key; }

std::string ConfigNode::value_text() const {
  if (is_scalar()) {
    return state_->node.Scalar();
  }
  if (is_sequence()) {
    return "a list of " + std::to_string(state_->node.size()) + " items";
  }
  if (is_map()) {
    return "a mapping";
  }
  return "null";
}

void ConfigNode::fail(const std::string& problem) const {
  throw ConfigError(file(), line(), key(), value_text(), problem);
}

}  // namespace exoservo::core
