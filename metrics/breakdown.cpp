#include "metrics/breakdown.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/text.h"

namespace ldt::metrics {
namespace {

// every value the dataset writer produces (sim/dataset/frame_record.cpp)
const std::vector<std::string> kOccluders = {"none", "person", "scene", "robot", "border"};
const std::vector<std::string> kPoses = {"walk", "stand", "sit", "bend", "gesture"};
const std::vector<std::string> kVisibilityBins = {"[0,0.1)", "[0.1,0.4)", "[0.4,0.7)", "[0.7,1.0]"};
const std::vector<std::string> kLightingBins = {"dark", "dim", "bright"};  // < 0.35, < 0.65, rest

[[noreturn]] void Fail(const std::string& name, int line, const std::string& why) {
  throw InputError(name + ":" + std::to_string(line) + ": " + why);
}

int VisibilityBin(double v) {
  if (v < 0.0) return -1;
  if (v < 0.1) return 0;
  if (v < 0.4) return 1;
  if (v < 0.7) return 2;
  return 3;
}

int LightingBin(double l) {
  if (l < 0.0) return -1;
  if (l < 0.35) return 0;
  if (l < 0.65) return 1;
  return 2;
}

int IndexOf(const std::vector<std::string>& names, const std::string& value) {
  const auto it = std::find(names.begin(), names.end(), value);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

}  // namespace

AttributeTable ParseAttributeCsv(const std::string& text, const std::string& name) {
  AttributeTable table;
  std::istringstream in(text);
  std::string raw;
  int line_no = 0;
  std::vector<std::string> header;
  int c_frame = -1, c_id = -1, c_vis = -1, c_occ = -1, c_light = -1, c_pose = -1;
  while (std::getline(in, raw)) {
    ++line_no;
    const std::string line = Trim(raw);
    if (line.empty()) continue;
    std::vector<std::string> f = Split(line, ',');
    for (auto& s : f) s = Trim(s);
    if (header.empty()) {
      header = f;
      c_frame = IndexOf(header, "frame");
      c_id = IndexOf(header, "id");
      c_vis = IndexOf(header, "visibility");
      c_occ = IndexOf(header, "occluder");
      c_light = IndexOf(header, "lighting");
      c_pose = IndexOf(header, "pose");
      if (c_frame < 0 || c_id < 0) Fail(name, line_no, "header needs the columns frame and id");
      continue;
    }
    if (f.size() != header.size()) {
      Fail(name, line_no,
           "malformed row: " + std::to_string(f.size()) + " fields, header has " +
               std::to_string(header.size()));
    }
    const auto frame = ParseInt(f[c_frame]);
    const auto id = ParseInt(f[c_id]);
    if (!frame || *frame < 1)
      Fail(name, line_no, "frame '" + f[c_frame] + "' is not an integer >= 1");
    if (!id) Fail(name, line_no, "id '" + f[c_id] + "' is not an integer");
    GtAttributes a;
    const auto number = [&](int c, const char* what) {
      const auto v = ParseDouble(f[c]);
      if (!v || !std::isfinite(*v))
        Fail(name, line_no, std::string(what) + " '" + f[c] + "' is not a finite number");
      return *v;
    };
    if (c_vis >= 0) a.visibility = number(c_vis, "visibility");
    if (c_light >= 0) a.lighting = number(c_light, "lighting");
    if (c_occ >= 0) {
      a.occluder = f[c_occ];
      if (IndexOf(kOccluders, a.occluder) < 0)
        Fail(name, line_no,
             "occluder '" + a.occluder + "' is not one of " + Join(kOccluders, ", "));
    }
    if (c_pose >= 0) {
      a.pose = f[c_pose];
      if (IndexOf(kPoses, a.pose) < 0)
        Fail(name, line_no, "pose '" + a.pose + "' is not one of " + Join(kPoses, ", "));
    }
    if (!table.emplace(std::make_pair(static_cast<int>(*frame), *id), a).second)
      Fail(name, line_no, "duplicate row for frame " + f[c_frame] + " id " + f[c_id]);
  }
  if (header.empty()) throw InputError(name + ": empty file, expected a header line");
  return table;
}

AttributeTable ReadAttributeCsv(const std::filesystem::path& path) {
  return ParseAttributeCsv(ReadFile(path), path.string());
}

std::vector<BinStats> ComputeBreakdown(const SequenceData& data, const ClearDetail& detail,
                                       const mot::MotFile& gt, const AttributeTable* attributes) {
  // fixed layout: visibility (4), occluder (5), lighting (3), pose (5)
  std::vector<BinStats> bins;
  for (const auto& b : kVisibilityBins) bins.push_back({"visibility", b});
  const size_t occ0 = bins.size();
  for (const auto& b : kOccluders) bins.push_back({"occluder", b});
  const size_t light0 = bins.size();
  for (const auto& b : kLightingBins) bins.push_back({"lighting", b});
  const size_t pose0 = bins.size();
  for (const auto& b : kPoses) bins.push_back({"pose", b});

  const auto add = [&](BinStats& bin, int t, size_t i) {
    bin.gt_rows += 1;
    if (detail.matched_tracker[t][i] >= 0) {
      bin.TP += 1;
      bin.iou_sum += detail.matched_iou[t][i];
    } else {
      bin.FN += 1;
    }
    if (detail.is_switch[t][i]) bin.IDSW += 1;
  };

  for (int t = 0; t < data.NumStored(); ++t) {
    for (size_t i = 0; i < data.gt_ids[t].size(); ++i) {
      const mot::MotRow& row = gt.rows[data.gt_rows[t][i]];
      const GtAttributes* a = nullptr;
      if (attributes) {
        const auto it = attributes->find({row.frame, row.id});
        if (it != attributes->end()) a = &it->second;
      }
      const double visibility = attributes ? (a ? a->visibility : -1.0) : row.visibility;
      if (const int v = VisibilityBin(visibility); v >= 0) add(bins[v], t, i);
      if (!a) continue;
      if (const int o = IndexOf(kOccluders, a->occluder); o >= 0) add(bins[occ0 + o], t, i);
      if (const int l = LightingBin(a->lighting); l >= 0) add(bins[light0 + l], t, i);
      if (const int p = IndexOf(kPoses, a->pose); p >= 0) add(bins[pose0 + p], t, i);
    }
  }
  return bins;
}

std::vector<BinStats> CombineBreakdowns(const std::vector<std::vector<BinStats>>& per_sequence) {
  std::vector<BinStats> out;
  for (const auto& seq : per_sequence) {
    if (out.empty()) {
      out = seq;
      continue;
    }
    LDT_CHECK(seq.size() == out.size(), "breakdown layouts differ");
    for (size_t k = 0; k < seq.size(); ++k) {
      out[k].gt_rows += seq[k].gt_rows;
      out[k].TP += seq[k].TP;
      out[k].FN += seq[k].FN;
      out[k].IDSW += seq[k].IDSW;
      out[k].iou_sum += seq[k].iou_sum;
    }
  }
  return out;
}

}  // namespace ldt::metrics
