#include "scenarios/tune/grid.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>

#include "common/error.h"
#include "common/text.h"

namespace ldt::scenarios {
namespace {

constexpr size_t kMaxAxisValues = 10000;
constexpr size_t kMaxGridPoints = 10000;

// digits after the point in a number's text ("0.05" -> 2)
int Decimals(const std::string& text) {
  const size_t dot = text.find('.');
  return dot == std::string::npos ? 0 : static_cast<int>(text.size() - dot - 1);
}

[[noreturn]] void Fail(const std::string& argument, const std::string& why) {
  throw InputError("--grid " + argument + ": " + why);
}

// the RunConfig with only `tracker.key: value` set, as `ldtrack run --config` would read it
RunConfig ParsePoint(const RunConfig& base, const std::string& yaml) {
  RunConfig parsed = ParseRunConfig(yaml, "<grid>");
  // ParseRunConfig starts from the defaults: carry over the sections the grid does not touch
  RunConfig merged = base;
  merged.trackers = parsed.trackers;
  merged.ldtrack.Merge(parsed.ldtrack);
  return merged;
}

}  // namespace

std::vector<std::string> TunableTrackers() {
  return {"ldtrack", "sort", "bytetrack", "deepsort"};
}

GridAxis ParseGridArg(const std::string& argument) {
  GridAxis axis;
  axis.argument = argument;
  const size_t eq = argument.find('=');
  if (eq == std::string::npos) Fail(argument, "expected NAME=V1,V2,... or NAME=START:STOP:STEP");
  axis.name = Trim(argument.substr(0, eq));
  const std::string rhs = Trim(argument.substr(eq + 1));
  if (axis.name.empty()) Fail(argument, "the parameter name before '=' is empty");
  for (const char c : axis.name) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_'))
      Fail(argument, "the parameter name may hold only letters, digits and '_'");
  }
  if (rhs.empty()) Fail(argument, "no values after '='");
  if (rhs.find(':') != std::string::npos) {
    // inclusive range START:STOP:STEP, values printed with the inputs' decimals
    const std::vector<std::string> p = Split(rhs, ':');
    if (p.size() != 3) Fail(argument, "a range is START:STOP:STEP, got \"" + rhs + "\"");
    std::optional<double> r[3];
    int decimals = 0;
    for (int i = 0; i < 3; ++i) {
      r[i] = ParseDouble(Trim(p[i]));
      if (!r[i] || !std::isfinite(*r[i])) Fail(argument, "\"" + Trim(p[i]) + "\" is not a number");
      decimals = std::max(decimals, Decimals(Trim(p[i])));
    }
    const double start = *r[0], stop = *r[1], step = *r[2];
    if (step <= 0) Fail(argument, "STEP must be > 0, got " + Trim(p[2]));
    if (stop < start) Fail(argument, "STOP must be >= START, got " + Trim(p[0]) + ":" + Trim(p[1]));
    const double span = (stop - start) / step;
    if (span + 1 > kMaxAxisValues)
      Fail(argument, "more than " + std::to_string(kMaxAxisValues) + " values");
    const long long n = static_cast<long long>(std::floor(span + 1e-9)) + 1;
    for (long long i = 0; i < n; ++i)
      axis.values.push_back(FormatFixed(start + static_cast<double>(i) * step, decimals));
  } else {
    for (const std::string& v : Split(rhs, ',')) {
      const std::string t = Trim(v);
      if (t.empty()) Fail(argument, "empty value in the list");
      if (!ParseDouble(t)) Fail(argument, "\"" + t + "\" is not a number");
      axis.values.push_back(t);
    }
    if (axis.values.size() > kMaxAxisValues)
      Fail(argument, "more than " + std::to_string(kMaxAxisValues) + " values");
  }
  for (size_t i = 0; i < axis.values.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (*ParseDouble(axis.values[i]) == *ParseDouble(axis.values[j]))
        Fail(argument, "value " + axis.values[i] + " is given twice");
  return axis;
}

void CheckGrid(const std::string& tracker, const std::vector<GridAxis>& axes,
               const RunConfig& base) {
  const auto trackers = TunableTrackers();
  if (std::find(trackers.begin(), trackers.end(), tracker) == trackers.end()) {
    const std::string list = Join(trackers, ", ");
    throw InputError("--tracker " + tracker + ": not a tunable tracker (valid: " + list + ")");
  }
  if (axes.empty()) throw InputError("give at least one --grid NAME=VALUES");
  if (GridSize(axes) > kMaxGridPoints) {
    std::string shape;
    for (const GridAxis& a : axes)
      shape += (shape.empty() ? "" : " x ") + std::to_string(a.values.size());
    throw InputError("the grid has " + shape + " points, more than " +
                     std::to_string(kMaxGridPoints) +
                     " in one tune (each point tracks every scenario): use fewer values");
  }
  for (size_t i = 0; i < axes.size(); ++i) {
    for (size_t j = 0; j < i; ++j)
      if (axes[j].name == axes[i].name)
        Fail(axes[i].argument, "parameter " + axes[i].name + " is already on the grid");
    for (const std::string& v : axes[i].values) {
      const std::string yaml = tracker + ":\n  " + axes[i].name + ": " + v + "\n";
      try {
        ParsePoint(base, yaml).Validate();
      } catch (const InputError& e) {
        std::string why = e.what();
        const std::string prefix = "<grid>:";
        if (why.rfind(prefix, 0) == 0) {
          // "<grid>:2: ldtrack.n_reid: ..." -> "ldtrack.n_reid: ..."
          const size_t colon = why.find(": ");
          why = colon == std::string::npos ? why : why.substr(colon + 2);
        }
        Fail(axes[i].argument, "value " + v + ": " + why);
      }
    }
  }
}

size_t GridSize(const std::vector<GridAxis>& axes) {
  size_t n = axes.empty() ? 0 : 1;
  for (const GridAxis& a : axes) {
    const size_t k = a.values.size();
    n = (k != 0 && n > SIZE_MAX / k) ? SIZE_MAX : n * k;  // saturates instead of wrapping
  }
  return n;
}

std::vector<std::string> GridPointValues(const std::vector<GridAxis>& axes, size_t index) {
  std::vector<std::string> values(axes.size());
  for (size_t k = axes.size(); k-- > 0;) {
    values[k] = axes[k].values[index % axes[k].values.size()];
    index /= axes[k].values.size();
  }
  return values;
}

std::string GridPointYaml(const std::string& tracker, const std::vector<GridAxis>& axes,
                          const std::vector<std::string>& values) {
  std::string yaml = tracker + ":\n";
  for (size_t k = 0; k < axes.size(); ++k) yaml += "  " + axes[k].name + ": " + values[k] + "\n";
  return yaml;
}

RunConfig ApplyGridPoint(const RunConfig& base, const std::string& tracker,
                         const std::vector<GridAxis>& axes,
                         const std::vector<std::string>& values) {
  RunConfig c = ParsePoint(base, GridPointYaml(tracker, axes, values));
  c.Validate();
  return c;
}

}  // namespace ldt::scenarios
