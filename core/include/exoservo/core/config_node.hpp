// A strict, read-only view of a YAML configuration file. Every accessor validates as it reads and
// throws ConfigError naming the file, the line, the key path ("joints[3].dh.d_m") and the value.
// yaml-cpp stays behind this interface: no YAML type appears in a public header.
#pragma once

#include <cstddef>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "exoservo/core/types.hpp"

namespace exoservo::core {

class ConfigNode {
 public:
  /// Reads and parses a YAML file. Throws ConfigError if it cannot be read, is not valid YAML or is
  /// empty.
  static ConfigNode load_file(const std::string& path);
  /// Parses YAML text; `source_name` stands in for the file name in messages.
  static ConfigNode parse(const std::string& text, const std::string& source_name);

  // --- mappings ---
  bool is_map() const;
  bool has(std::string_view key) const;
  /// The value under a required key; throws "missing key" when absent.
  ConfigNode at(std::string_view key) const;
  std::optional<ConfigNode> find(std::string_view key) const;
  /// Throws on any key not in `allowed` (a typo must not be silently ignored) and on duplicates.
  void allow_only(std::initializer_list<std::string_view> allowed) const;
  std::vector<std::string> keys() const;

  // --- sequences ---
  bool is_sequence() const;
  std::size_t size() const;  ///< throws unless a sequence
  ConfigNode operator[](std::size_t index) const;
  /// Throws unless a sequence of exactly `n` items.
  void expect_size(std::size_t n) const;

  // --- scalars ---
  bool is_scalar() const;
  double as_double() const;                         ///< a finite number
  double as_double_in(double lo, double hi) const;  ///< finite and within [lo, hi]
  int as_int_in(int lo, int hi) const;
  bool as_bool() const;
  std::string as_string() const;
  /// A sequence of exactly n finite numbers.
  std::vector<double> as_doubles(std::size_t n) const;
  Vector3 as_vector3() const;
  /// A sequence of exactly seven numbers (one per joint), each within [lo, hi].
  Vector7 as_vector7_in(double lo, double hi) const;

  // --- where this node is, for messages ---
  const std::string& file() const;
  int line() const;  ///< 1-based
  const std::string& key() const;
  /// The value as written (scalars) or a short description (maps, sequences).
  std::string value_text() const;
  /// Throws ConfigError at this node.
  [[noreturn]] void fail(const std::string& problem) const;

 private:
  struct State;
  explicit ConfigNode(std::shared_ptr<const State> state);
  std::shared_ptr<const State> state_;
};

}  // namespace exoservo::core
