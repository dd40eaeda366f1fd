#include "common/config_fields.h"

namespace ldt {
namespace {

std::string Number(double v) {
  return FieldValueText(v);
}

}  // namespace

bool Limits::Contains(double v) const {
  if (std::isnan(v)) return false;
  if (lo && (lo_open ? !(v > *lo) : !(v >= *lo))) return false;
  if (hi && (hi_open ? !(v < *hi) : !(v <= *hi))) return false;
  return std::isfinite(v) || (!lo && !hi);
}

std::string Limits::Describe() const {
  if (lo && hi) {
    return "in " + std::string(lo_open ? "(" : "[") + Number(*lo) + ", " + Number(*hi) +
           (hi_open ? ")" : "]");
  }
  if (lo) return (lo_open ? "> " : ">= ") + Number(*lo);
  if (hi) return (hi_open ? "< " : "<= ") + Number(*hi);
  return "";
}

Limits AnyValue() {
  return {};
}
Limits AtLeast(double lo) {
  return {lo, std::nullopt, false, false};
}
Limits Above(double lo) {
  return {lo, std::nullopt, true, false};
}
Limits Closed(double lo, double hi) {
  return {lo, hi, false, false};
}
Limits OpenClosed(double lo, double hi) {
  return {lo, hi, true, false};
}
Limits ClosedOpen(double lo, double hi) {
  return {lo, hi, false, true};
}
Limits Open(double lo, double hi) {
  return {lo, hi, true, true};
}

void FieldValidator::Check(const char* name, double value, const std::string& text,
                           const Limits& limits) const {
  if (limits.Contains(value)) return;
  const std::string range = limits.Describe();
  throw InputError(section_ + "." + name + ": must be " + (range.empty() ? "finite" : range) +
                   ", got " + text);
}

}  // namespace ldt
