#include "scenarios/scenario/yaml_fields.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "common/error.h"
#include "common/text.h"

namespace ldt::scenarios {

std::string Describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a mapping";
  return "\"" + node.Scalar() + "\"";
}

YamlFields::YamlFields(const YAML::Node& node, std::string file, std::string path,
                       std::vector<std::string> known)
    : node_(node), file_(std::move(file)), path_(std::move(path)) {
  if (!node_.IsMap()) {
    const int line = node_.Mark().line >= 0 ? node_.Mark().line + 1 : 0;
    throw InputError(file_ + ":" + std::to_string(line) + ": " +
                     (path_.empty() ? "document" : path_) + ": expected a mapping of keys, got " +
                     Describe(node_));
  }
  std::map<std::string, int> first_line;  // key -> the line it was first given on
  for (const auto& kv : node_) {
    const int line = kv.first.Mark().line + 1;
    if (!kv.first.IsScalar()) {
      throw InputError(file_ + ":" + std::to_string(line) + ": " +
                       (path_.empty() ? "document" : path_) + ": a key must be a name, got " +
                       Describe(kv.first));
    }
    const std::string key = kv.first.Scalar();
    if (std::find(known.begin(), known.end(), key) == known.end()) {
      const std::string list = Join(known, ", ");
      throw InputError(file_ + ":" + std::to_string(line) + ": " + PathOf(key) +
                       ": unknown key (known keys: " + list + ")");
    }
    // yaml-cpp keeps the first of two equal keys and drops the other without a word
    const auto [it, inserted] = first_line.emplace(key, line);
    if (!inserted) {
      throw InputError(file_ + ":" + std::to_string(line) + ": " + PathOf(key) +
                       ": given twice (first on line " + std::to_string(it->second) + ")");
    }
  }
}

bool YamlFields::Has(const std::string& key) const {
  return node_[key].IsDefined() && !node_[key].IsNull();
}

std::string YamlFields::PathOf(const std::string& key) const {
  if (key.empty()) return path_;
  return path_.empty() ? key : path_ + "." + key;
}

std::string YamlFields::Where(const std::string& key) const {
  const YAML::Node n = key.empty() ? node_ : node_[key];
  int line = n.IsDefined() ? n.Mark().line + 1 : node_.Mark().line + 1;
  if (line <= 0) line = 1;
  const std::string p = PathOf(key);
  return file_ + ":" + std::to_string(line) + ": " + (p.empty() ? "document" : p);
}

void YamlFields::Fail(const std::string& key, const std::string& message) const {
  throw InputError(Where(key) + ": " + message);
}

YAML::Node YamlFields::Node(const std::string& key) const {
  return node_[key];
}

std::optional<double> YamlFields::OptionalNumber(const std::string& key) const {
  if (!Has(key)) return std::nullopt;
  const YAML::Node n = node_[key];
  if (!n.IsScalar()) Fail(key, "expected a number, got " + Describe(n));
  const auto v = ParseDouble(n.Scalar());
  if (!v) Fail(key, "expected a number, got " + Describe(n));
  if (!std::isfinite(*v)) Fail(key, "expected a finite number, got " + Describe(n));
  return v;
}

double YamlFields::Number(const std::string& key, double fallback) const {
  return OptionalNumber(key).value_or(fallback);
}

double YamlFields::RequiredNumber(const std::string& key) const {
  if (!Has(key)) Fail(key, "required number is missing");
  return *OptionalNumber(key);
}

std::optional<long long> YamlFields::OptionalInteger(const std::string& key) const {
  if (!Has(key)) return std::nullopt;
  const YAML::Node n = node_[key];
  if (!n.IsScalar()) Fail(key, "expected an integer, got " + Describe(n));
  const auto v = ParseInt(n.Scalar());
  if (!v) Fail(key, "expected an integer, got " + Describe(n));
  return v;
}

int YamlFields::Integer(const std::string& key, int fallback) const {
  const auto v = OptionalInteger(key);
  if (!v) return fallback;
  if (*v < -2147483647LL || *v > 2147483647LL) Fail(key, "integer out of range");
  return static_cast<int>(*v);
}

bool YamlFields::Bool(const std::string& key, bool fallback) const {
  if (!Has(key)) return fallback;
  const YAML::Node n = node_[key];
  if (n.IsScalar()) {
    const std::string s = n.Scalar();
    if (s == "true" || s == "yes" || s == "on") return true;
    if (s == "false" || s == "no" || s == "off") return false;
  }
  Fail(key, "expected true or false, got " + Describe(n));
}

std::optional<std::string> YamlFields::OptionalString(const std::string& key) const {
  if (!Has(key)) return std::nullopt;
  const YAML::Node n = node_[key];
  if (!n.IsScalar()) Fail(key, "expected a string, got " + Describe(n));
  return n.Scalar();
}

std::string YamlFields::String(const std::string& key, const std::string& fallback) const {
  return OptionalString(key).value_or(fallback);
}

std::string YamlFields::RequiredString(const std::string& key) const {
  if (!Has(key)) Fail(key, "required string is missing");
  return *OptionalString(key);
}

std::vector<double> YamlFields::NumberList(const std::string& key, size_t length) const {
  // an absent key is an invalid node, whose IsSequence() throws (found by tests/fuzz)
  if (!Has(key)) Fail(key, "required list of numbers is missing");
  const YAML::Node n = node_[key];
  if (!n.IsSequence() || n.size() != length)
    Fail(key, "expected a list of " + std::to_string(length) + " numbers, got " + Describe(n));
  std::vector<double> out;
  for (size_t i = 0; i < n.size(); ++i) {
    const auto v = n[i].IsScalar() ? ParseDouble(n[i].Scalar()) : std::nullopt;
    if (!v || !std::isfinite(*v))
      Fail(key, "element " + std::to_string(i) + ": expected a number, got " + Describe(n[i]));
    out.push_back(*v);
  }
  return out;
}

std::vector<std::vector<double>> YamlFields::PointList(const std::string& key, size_t dims) const {
  // an absent key is an invalid node, whose IsSequence() throws (found by tests/fuzz)
  if (!Has(key)) Fail(key, "required list of points is missing");
  const YAML::Node n = node_[key];
  if (!n.IsSequence()) Fail(key, "expected a list of points, got " + Describe(n));
  std::vector<std::vector<double>> out;
  for (size_t i = 0; i < n.size(); ++i) {
    const YAML::Node p = n[i];
    if (!p.IsSequence() || p.size() != dims)
      Fail(key, "point " + std::to_string(i) + ": expected [" + (dims == 2 ? "x, y" : "x, y, z") +
                    "], got " + Describe(p));
    std::vector<double> pt;
    for (size_t k = 0; k < dims; ++k) {
      const auto v = p[k].IsScalar() ? ParseDouble(p[k].Scalar()) : std::nullopt;
      if (!v || !std::isfinite(*v))
        Fail(key, "point " + std::to_string(i) + ": expected a number, got " + Describe(p[k]));
      pt.push_back(*v);
    }
    out.push_back(pt);
  }
  return out;
}

std::vector<std::string> YamlFields::StringList(const std::string& key) const {
  // an absent key is an invalid node, whose IsSequence() throws (found by tests/fuzz)
  if (!Has(key)) Fail(key, "required list of names is missing");
  const YAML::Node n = node_[key];
  if (!n.IsSequence()) Fail(key, "expected a list of names, got " + Describe(n));
  std::vector<std::string> out;
  for (size_t i = 0; i < n.size(); ++i) {
    if (!n[i].IsScalar()) Fail(key, "element " + std::to_string(i) + ": expected a name");
    out.push_back(n[i].Scalar());
  }
  return out;
}

YamlFields YamlFields::Child(const std::string& key, std::vector<std::string> known) const {
  if (!Has(key)) Fail(key, "required section is missing");
  return YamlFields(node_[key], file_, PathOf(key), std::move(known));
}

std::string YamlFields::Choice(const std::string& key, const std::vector<std::string>& allowed,
                               const std::string& fallback) const {
  const std::string v = String(key, fallback);
  if (std::find(allowed.begin(), allowed.end(), v) == allowed.end()) {
    const std::string list = Join(allowed, ", ");
    Fail(key, "expected one of " + list + ", got \"" + v + "\"");
  }
  return v;
}

}  // namespace ldt::scenarios
