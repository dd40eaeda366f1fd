#include "scenarios/metrics/mot_file.h"

#include <cmath>
#include <sstream>
#include <unordered_map>

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/text.h"

namespace ldt::metrics {
namespace {

// splits a row at commas, or at runs of whitespace when the row has no comma
std::vector<std::string> SplitRow(const std::string& line) {
  std::vector<std::string> fields;
  if (line.find(',') != std::string::npos) {
    fields = Split(line, ',');
  } else {
    std::istringstream in(line);
    std::string f;
    while (in >> f) fields.push_back(f);
  }
  for (auto& f : fields) f = Trim(f);
  if (!fields.empty() && fields.back().empty()) fields.pop_back();  // trailing separator
  return fields;
}

[[noreturn]] void Fail(const std::string& name, int line, const std::string& why) {
  throw InputError(name + ":" + std::to_string(line) + ": " + why);
}

// a value that must be a whole number (written as "3" or "3.0")
long long ParseWhole(const std::string& text, const char* what, const std::string& name, int line) {
  if (auto v = ParseInt(text)) return *v;
  const auto d = ParseDouble(text);
  if (!d) Fail(name, line, std::string(what) + " '" + text + "' is not a number");
  if (!std::isfinite(*d)) Fail(name, line, std::string(what) + " is NaN or inf");
  if (std::floor(*d) != *d || std::fabs(*d) > 9e15)
    Fail(name, line, std::string(what) + " '" + text + "' is not an integer");
  return static_cast<long long>(*d);
}

}  // namespace

MotFile ParseMotText(const std::string& text, const std::string& name, MotFileKind kind) {
  static const char* kColumnNames[] = {"frame", "id",    "left",       "top", "width",
                                       "height", "conf", "class",      "visibility", "z"};
  const bool is_gt = kind == MotFileKind::kGroundTruth;
  const bool is_det = kind == MotFileKind::kDetections;
  const size_t min_cols = is_gt ? 8 : is_det ? 7 : 6;
  const size_t max_cols = 10;
  MotFile file;
  file.path = name;
  // (frame, id) -> line of first occurrence, for the duplicate check
  std::unordered_map<long long, std::unordered_map<long long, int>> seen;
  std::istringstream in(text);
  std::string raw;
  int line_no = 0;
  while (std::getline(in, raw)) {
    ++line_no;
    const std::string line = Trim(raw);
    if (line.empty()) continue;
    const std::vector<std::string> f = SplitRow(line);
    if (f.size() < min_cols || f.size() > max_cols) {
      Fail(name, line_no,
           "malformed row: " + std::to_string(f.size()) + " columns, expected " +
               std::to_string(min_cols) + " to " + std::to_string(max_cols) +
               (is_gt    ? " (frame,id,left,top,width,height,conf,class[,visibility[,z]])"
            : is_det ? " (frame,id,left,top,width,height,score[,x,y,z])"
                     : " (frame,id,left,top,width,height[,conf[,x,y,z]])"));
    }
    // every column must be a finite number (TrackEval converts the whole row to float)
    std::vector<double> v(f.size());
    for (size_t c = 0; c < f.size(); ++c) {
      const auto d = ParseDouble(f[c]);
      if (!d) Fail(name, line_no, std::string("malformed row: ") + kColumnNames[c] + " '" + f[c] + "' is not a number");
      if (!std::isfinite(*d)) Fail(name, line_no, std::string(kColumnNames[c]) + " is NaN or inf");
      v[c] = *d;
    }
    MotRow row;
    row.line = line_no;
    const long long frame = ParseWhole(f[0], "frame", name, line_no);
    if (frame < 1) Fail(name, line_no, "frame " + std::to_string(frame) + " is below 1 (frames are 1-based)");
    if (frame > 100000000) Fail(name, line_no, "frame " + std::to_string(frame) + " is implausibly large");
    row.frame = static_cast<int>(frame);
    row.id = ParseWhole(f[1], "id", name, line_no);
    row.box = tracker::Box{v[2], v[3], v[4], v[5]};
    if (v[4] < 0.0) Fail(name, line_no, "negative width " + f[4]);
    if (v[5] < 0.0) Fail(name, line_no, "negative height " + f[5]);
    if (f.size() >= 7) row.conf = v[6];
    if (f.size() >= 8) row.object_class = static_cast<int>(std::trunc(v[7]));
    if (f.size() >= 9) row.visibility = v[8];
    file.max_frame = std::max(file.max_frame, row.frame);
    if (is_det) {  // detections carry no identity (-1)
      file.rows.push_back(row);
      continue;
    }
    // ids are unique within one frame
    auto& ids = seen[row.frame];
    const auto [it, inserted] = ids.emplace(row.id, line_no);
    if (!inserted) {
      Fail(name, line_no,
           "duplicate id " + std::to_string(row.id) + " in frame " + std::to_string(row.frame) +
               " (first at line " + std::to_string(it->second) + ")");
    }
    file.max_frame = std::max(file.max_frame, row.frame);
    file.rows.push_back(row);
  }
  return file;
}

MotFile ReadMotFile(const std::filesystem::path& path, MotFileKind kind) {
  return ParseMotText(ReadFile(path), path.string(), kind);
}

}  // namespace ldt::metrics
