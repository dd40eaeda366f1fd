#pragma once
// One declaration of a config struct's fields (the idea of Drake's Serialize): a struct lists each
// field once, with its accepted range and a doc line, in
//
//   template <class Visitor> void VisitFields(Visitor& v) {
//     v("max_age", &max_age, AtLeast(0), "frames a track survives without a matched detection");
//   }
//
// and every use walks that list: Validate() (ValidateFields, one message style:
// "<section>.<name>: must be <range>, got <value>"), the run-config reader
// (scenarios/run/run_config.cpp) and the generated reference (FieldDocs, `ldtrack run
// --print-config`). Field types: int, double, bool, std::string and std::optional of int or
// double (unset: the value comes from elsewhere, e.g. the LDTrack weights' JSON).
#include <cmath>
#include <optional>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "common/error.h"

namespace ldt {

/// The range a numeric field accepts: lower and upper ends, each closed, open or absent.
struct Limits {
  std::optional<double> lo, hi;
  bool lo_open = false, hi_open = false;
  /// True when `v` lies in the range (never for NaN; infinities only where an end is absent).
  bool Contains(double v) const;
  /// "in [0, 1]", "in (0, 1]", ">= 0", "> 0" or "" (any value).
  std::string Describe() const;
};

/// Any finite value.
Limits AnyValue();
/// v >= lo.
Limits AtLeast(double lo);
/// v > lo.
Limits Above(double lo);
/// lo <= v <= hi.
Limits Closed(double lo, double hi);
/// lo < v <= hi.
Limits OpenClosed(double lo, double hi);
/// lo <= v < hi.
Limits ClosedOpen(double lo, double hi);
/// lo < v < hi.
Limits Open(double lo, double hi);

/// A value as messages and docs write it: shortest round-trip text of numbers, "true"/"false",
/// quoted strings, "unset" for an empty optional.
template <class T>
std::string FieldValueText(const T& value) {
  std::ostringstream out;
  if constexpr (std::is_same_v<T, bool>) {
    out << (value ? "true" : "false");
  } else if constexpr (std::is_same_v<T, std::string>) {
    out << '"' << value << '"';
  } else if constexpr (std::is_arithmetic_v<T>) {
    out.precision(12);
    out << value;
  } else {  // std::optional
    return value ? FieldValueText(*value) : "unset";
  }
  return out.str();
}

/// The visitor of ValidateFields: InputError "<section>.<name>: must be <range>, got <value>" for
/// the first numeric field (or set optional) outside its range or not finite.
class FieldValidator {
 public:
  explicit FieldValidator(std::string section) : section_(std::move(section)) {}
  template <class T>
  void operator()(const char* name, const T* field, const Limits& limits, const char* /*doc*/) {
    if constexpr (std::is_same_v<T, std::optional<double>> ||
                  std::is_same_v<T, std::optional<int>>) {
      if (*field) Check(name, static_cast<double>(**field), FieldValueText(**field), limits);
    } else if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) {
      Check(name, static_cast<double>(*field), FieldValueText(*field), limits);
    }
  }

 private:
  void Check(const char* name, double value, const std::string& text, const Limits& limits) const;
  std::string section_;
};

/// One line of FieldDocs: the field's name, its value in the visited config, range and doc.
struct FieldDoc {
  std::string name, value, range, doc;
};

/// The visitor of FieldDocs.
class FieldDocCollector {
 public:
  template <class T>
  void operator()(const char* name, const T* field, const Limits& limits, const char* doc) {
    docs.push_back({name, FieldValueText(*field), limits.Describe(), doc});
  }
  std::vector<FieldDoc> docs;
};

/// Checks every field of `config` against its declared range (see FieldValidator).
template <class Config>
void ValidateFields(const Config& config, const std::string& section) {
  FieldValidator validator(section);
  const_cast<Config&>(config).VisitFields(validator);  // the validator only reads
}

/// The declared fields of `config`, in declaration order, with its values.
template <class Config>
std::vector<FieldDoc> FieldDocs(const Config& config) {
  FieldDocCollector collector;
  const_cast<Config&>(config).VisitFields(collector);  // the collector only reads
  return collector.docs;
}

}  // namespace ldt
