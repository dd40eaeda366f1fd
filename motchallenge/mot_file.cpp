#include "motchallenge/mot_file.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <optional>
#include <string_view>

#include "common/atomic_file.h"
#include "common/error.h"

namespace ldt::mot {
namespace {

constexpr size_t kMaxColumns = 10;
const char* const kColumnNames[] = {"frame",  "id",   "left",  "top",        "width",
                                    "height", "conf", "class", "visibility", "z"};

bool IsSpace(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

std::string_view TrimView(std::string_view v) {
  while (!v.empty() && IsSpace(v.front())) v.remove_prefix(1);
  while (!v.empty() && IsSpace(v.back())) v.remove_suffix(1);
  return v;
}

// splits a trimmed row at commas, or at runs of whitespace when the row has no comma; a trailing
// empty field is dropped (TrackEval's reader). Returns the field count (which may exceed
// kMaxColumns; only the first kMaxColumns are stored).
size_t SplitRow(std::string_view line, std::string_view* fields) {
  size_t n = 0;
  auto add = [&](std::string_view f) {
    if (n < kMaxColumns) fields[n] = f;
    ++n;
  };
  if (line.find(',') != std::string_view::npos) {
    size_t begin = 0;
    while (true) {
      const size_t comma = line.find(',', begin);
      add(TrimView(line.substr(
          begin, comma == std::string_view::npos ? std::string_view::npos : comma - begin)));
      if (comma == std::string_view::npos) break;
      begin = comma + 1;
    }
    if (n > 0 && n <= kMaxColumns && fields[n - 1].empty())
      --n;
    else if (n > kMaxColumns && line.back() == ',')
      --n;
  } else {
    size_t k = 0;
    while (k < line.size()) {
      while (k < line.size() && IsSpace(line[k])) ++k;
      const size_t begin = k;
      while (k < line.size() && !IsSpace(line[k])) ++k;
      if (k > begin) add(line.substr(begin, k - begin));
    }
  }
  return n;
}

// Clinger's fast path: a plain decimal ("-12.375": at most 15 digits, no exponent) is its digits
// as an exact integer divided by an exact power of ten, one correctly rounded division, so the
// value equals strtod's. False for anything else (the caller falls back to from_chars).
bool ParsePlainDecimal(std::string_view f, double* out) {
  static constexpr double kPow10[] = {1e0, 1e1, 1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                      1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};
  size_t k = 0;
  const bool negative = k < f.size() && f[k] == '-';
  if (negative) ++k;
  int64_t mantissa = 0;
  int digits = 0, fraction = -1;  // digits after the point (-1: no point yet)
  for (; k < f.size(); ++k) {
    const char c = f[k];
    if (c >= '0' && c <= '9') {
      mantissa = mantissa * 10 + (c - '0');
      if (++digits > 15) return false;
      if (fraction >= 0) ++fraction;
    } else if (c == '.' && fraction < 0) {
      fraction = 0;
    } else {
      return false;
    }
  }
  if (digits == 0) return false;
  double v = static_cast<double>(mantissa);
  if (fraction > 0) v /= kPow10[fraction];
  *out = negative ? -v : v;
  return true;
}

// the number in `f`, as strtod reads it (a leading '+' allowed); nullopt unless all of f is used
std::optional<double> ToDouble(std::string_view f) {
  if (!f.empty() && f.front() == '+') f.remove_prefix(1);
  if (f.empty()) return std::nullopt;
  double v = 0.0;
  if (ParsePlainDecimal(f, &v)) return v;
  const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
  if (ec == std::errc::result_out_of_range) return f.front() == '-' ? -HUGE_VAL : HUGE_VAL;
  if (ec != std::errc() || end != f.data() + f.size()) return std::nullopt;
  return v;
}

[[noreturn]] void Fail(const std::string& name, int line, const std::string& why) {
  throw InputError(name + ":" + std::to_string(line) + ": " + why);
}

// a value that must be a whole number (written as "3" or "3.0"); `value` is its double
long long ToWhole(std::string_view text, double value, const char* what, const std::string& name,
                  int line) {
  long long i = 0;
  std::string_view t = !text.empty() && text.front() == '+' ? text.substr(1) : text;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), i);
  if (ec == std::errc() && end == t.data() + t.size()) return i;
  if (std::floor(value) != value || std::fabs(value) > 9e15)
    Fail(name, line, std::string(what) + " '" + std::string(text) + "' is not an integer");
  return static_cast<long long>(value);
}

// ids are unique within one frame: the first row (in file order) whose (frame, id) came before
void CheckUniqueIds(const MotFile& file) {
  const std::vector<MotRow>& rows = file.rows;
  // row indices grouped by frame, file order within a frame: the rows themselves when the file is
  // in frame order (as written by every tool), RowsInFrameOrder otherwise
  std::vector<int> order;
  std::vector<size_t> start;  // unsorted: where each frame's run of `order` begins, and the end
  const bool sorted = std::is_sorted(
      rows.begin(), rows.end(), [](const MotRow& a, const MotRow& b) { return a.frame < b.frame; });
  if (!sorted) {
    order = RowsInFrameOrder(file);
    for (size_t k = 0; k < order.size(); ++k)
      if (k == 0 || rows[order[k]].frame != rows[order[k - 1]].frame) start.push_back(k);
    start.push_back(order.size());
  }
  int worst = -1, first = -1;  // the offending row with the smallest line, and its first occurrence
  std::vector<std::pair<long long, int>> group;  // (id, row index)
  auto check = [&](size_t b, size_t e) {
    if (e - b < 2) return;
    group.clear();
    for (size_t k = b; k < e; ++k) {
      const int r = sorted ? static_cast<int>(k) : order[k];
      group.emplace_back(rows[r].id, r);
    }
    std::sort(group.begin(), group.end());
    for (size_t k = 1; k < group.size(); ++k) {
      if (group[k].first != group[k - 1].first) continue;
      size_t g = k - 1;
      while (g > 0 && group[g - 1].first == group[k].first) --g;
      if (worst < 0 || group[k].second < worst) {
        worst = group[k].second;
        first = group[g].second;
      }
    }
  };
  if (sorted) {
    for (size_t b = 0; b < rows.size();) {
      size_t e = b + 1;
      while (e < rows.size() && rows[e].frame == rows[b].frame) ++e;
      check(b, e);
      b = e;
    }
  } else {
    for (size_t g = 0; g + 1 < start.size(); ++g) check(start[g], start[g + 1]);
  }
  if (worst >= 0) {
    const MotRow& r = rows[worst];
    Fail(file.path, r.line,
         "duplicate id " + std::to_string(r.id) + " in frame " + std::to_string(r.frame) +
             " (first at line " + std::to_string(rows[first].line) + ")");
  }
}

}  // namespace

std::vector<int> RowsInFrameOrder(const MotFile& file) {
  const std::vector<MotRow>& rows = file.rows;
  std::vector<int> order(rows.size());
  int max_frame = 0;
  for (const MotRow& r : rows) max_frame = std::max(max_frame, r.frame);
  if (static_cast<size_t>(max_frame) <= 4 * rows.size()) {  // dense: a counting sort, O(rows)
    std::vector<int> start(static_cast<size_t>(max_frame) + 2, 0);
    for (const MotRow& r : rows) ++start[r.frame + 1];
    for (size_t f = 1; f < start.size(); ++f) start[f] += start[f - 1];
    for (size_t k = 0; k < rows.size(); ++k) order[start[rows[k].frame]++] = static_cast<int>(k);
    return order;
  }
  for (size_t k = 0; k < rows.size(); ++k) order[k] = static_cast<int>(k);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return rows[a].frame < rows[b].frame; });
  return order;
}

MotFile ParseMotText(const std::string& text, const std::string& name, MotFileKind kind) {
  const bool is_gt = kind == MotFileKind::kGroundTruth;
  const bool is_det = kind == MotFileKind::kDetections;
  const size_t min_cols = is_gt ? 8 : is_det ? 7 : 6;
  MotFile file;
  file.path = name;
  {  // one row per line at most: reserve once (memchr counts far faster than a byte loop)
    size_t lines = 1;
    for (const char* p = text.data();
         (p = static_cast<const char*>(std::memchr(p, '\n', text.data() + text.size() - p))) !=
         nullptr;
         ++p)
      ++lines;
    file.rows.reserve(lines);
  }
  std::string_view f[kMaxColumns];
  double v[kMaxColumns];
  std::string_view all(text);
  if (all.substr(0, 3) == "\xEF\xBB\xBF") all.remove_prefix(3);  // a UTF-8 byte order mark
  int line_no = 0;
  for (size_t pos = 0; pos < all.size();) {
    const size_t nl = all.find('\n', pos);
    const std::string_view line =
        TrimView(all.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos));
    pos = nl == std::string_view::npos ? all.size() : nl + 1;
    ++line_no;
    if (line.empty()) continue;
    if (line.find('\0') != std::string_view::npos)
      Fail(name, line_no, "a NUL byte: not a text file");
    const size_t n = SplitRow(line, f);
    if (n < min_cols || n > kMaxColumns) {
      Fail(name, line_no,
           "malformed row: " + std::to_string(n) + " columns, expected " +
               std::to_string(min_cols) + " to " + std::to_string(kMaxColumns) +
               (is_gt    ? " (frame,id,left,top,width,height,conf,class[,visibility[,z]])"
                : is_det ? " (frame,id,left,top,width,height,score[,x,y,z])"
                         : " (frame,id,left,top,width,height[,conf[,x,y,z]])"));
    }
    // every column must be a finite number (TrackEval converts the whole row to float)
    for (size_t c = 0; c < n; ++c) {
      const auto d = ToDouble(f[c]);
      if (!d)
        Fail(name, line_no,
             std::string("malformed row: ") + kColumnNames[c] + " '" + std::string(f[c]) +
                 "' is not a number");
      if (!std::isfinite(*d)) Fail(name, line_no, std::string(kColumnNames[c]) + " is NaN or inf");
      v[c] = *d;
    }
    MotRow row;
    row.line = line_no;
    const long long frame = ToWhole(f[0], v[0], "frame", name, line_no);
    if (frame < 1)
      Fail(name, line_no, "frame " + std::to_string(frame) + " is below 1 (frames are 1-based)");
    if (frame > 100000000)
      Fail(name, line_no, "frame " + std::to_string(frame) + " is implausibly large");
    row.frame = static_cast<int>(frame);
    row.id = ToWhole(f[1], v[1], "id", name, line_no);
    row.box = tracker::Box{v[2], v[3], v[4], v[5]};
    if (v[4] < 0.0) Fail(name, line_no, "negative width " + std::string(f[4]));
    if (v[5] < 0.0) Fail(name, line_no, "negative height " + std::string(f[5]));
    if (n >= 7) row.conf = v[6];
    if (n >= 8) {
      // TrackEval truncates the class to int; beyond int the cast is undefined (found by fuzzing)
      if (std::fabs(v[7]) > 1e9)
        Fail(name, line_no, "class " + std::string(f[7]) + " is not a class number");
      row.object_class = static_cast<int>(std::trunc(v[7]));
    }
    if (n >= 9) row.visibility = v[8];
    file.max_frame = std::max(file.max_frame, row.frame);
    file.rows.push_back(row);
  }
  if (!is_det) CheckUniqueIds(file);  // detections carry no identity (-1)
  return file;
}

MotFile ReadMotFile(const std::filesystem::path& path, MotFileKind kind) {
  return ParseMotText(ReadTextFile(path), path.string(), kind);
}

}  // namespace ldt::mot
