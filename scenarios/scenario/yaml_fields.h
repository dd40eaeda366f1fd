#pragma once
// Checked reading of YAML mappings: every error names the file, the line and the key path, and
// says what was expected, e.g. `office.yaml:12: robot.motion.speed: expected a number, got "fast"`.
// Unknown keys are errors (a typo must not silently fall back to a default).
#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

namespace ldt::scenarios {

class YamlFields {
 public:
  /// Wraps mapping `node` found at key path `path` ("" for the document root) of `file`. Throws
  /// ldt::InputError if `node` is not a mapping or holds a key outside `known_keys`.
  YamlFields(const YAML::Node& node, std::string file, std::string path,
             std::vector<std::string> known_keys);

  bool Has(const std::string& key) const;
  /// The key path of `key` ("robot.motion.speed").
  std::string PathOf(const std::string& key) const;
  /// "file:line: path" prefix for an error about `key` (or about the mapping itself).
  std::string Where(const std::string& key = "") const;

  double Number(const std::string& key, double fallback) const;
  std::optional<double> OptionalNumber(const std::string& key) const;
  double RequiredNumber(const std::string& key) const;
  int Integer(const std::string& key, int fallback) const;
  std::optional<long long> OptionalInteger(const std::string& key) const;
  bool Bool(const std::string& key, bool fallback) const;
  std::string String(const std::string& key, const std::string& fallback) const;
  std::optional<std::string> OptionalString(const std::string& key) const;
  std::string RequiredString(const std::string& key) const;
  /// A fixed-length list of numbers ([x, y] or [x, y, yaw]).
  std::vector<double> NumberList(const std::string& key, size_t length) const;
  /// A list of points [[x, y], ...].
  std::vector<std::vector<double>> PointList(const std::string& key, size_t dims) const;
  /// A list of strings.
  std::vector<std::string> StringList(const std::string& key) const;
  /// A nested mapping (throws if absent).
  YamlFields Child(const std::string& key, std::vector<std::string> known_keys) const;
  /// The raw node of `key` (undefined node if absent).
  YAML::Node Node(const std::string& key) const;
  /// A string that must be one of `allowed`.
  std::string Choice(const std::string& key, const std::vector<std::string>& allowed,
                     const std::string& fallback) const;

  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }

  /// Throws an InputError "<file>:<line>: <path.key>: <message>".
  [[noreturn]] void Fail(const std::string& key, const std::string& message) const;

 private:
  YAML::Node node_;
  std::string file_, path_;
};

/// The scalar text of a node as a quoted string for messages (`"fast"`, or `a list`).
std::string Describe(const YAML::Node& node);

}  // namespace ldt::scenarios
