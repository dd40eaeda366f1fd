#include "metrics/report.h"

#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

namespace ldt::metrics {
namespace {

// fields written as integers (TrackEval's integer fields; Frag is a float there)
const std::set<std::string> kIntegerFields = {"CLR_TP", "CLR_FN", "CLR_FP",     "IDSW", "MT",
                                              "PT",     "ML",     "CLR_Frames", "IDTP", "IDFN",
                                              "IDFP",   "Dets",   "GT_Dets",    "IDs",  "GT_IDs"};

std::string Full(double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

std::string Cell(double v, int width, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%*.*f", width, digits, v);
  return buf;
}

nlohmann::json BinsToJson(const std::vector<BinStats>& bins) {
  nlohmann::json arr = nlohmann::json::array();
  for (const auto& b : bins) {
    arr.push_back({{"group", b.group},
                   {"bin", b.bin},
                   {"gt_rows", static_cast<long long>(b.gt_rows)},
                   {"TP", static_cast<long long>(b.TP)},
                   {"FN", static_cast<long long>(b.FN)},
                   {"IDSW", static_cast<long long>(b.IDSW)},
                   {"recall", b.Recall()},
                   {"MOTP", b.Motp()},
                   {"MOTP*", b.MotpStar()}});
  }
  return arr;
}

}  // namespace

std::vector<std::pair<std::string, double>> ScalarFields(const SequenceMetrics& m) {
  const ClearResult& c = m.clear;
  const IdentityResult& i = m.identity;
  const HotaResult& h = m.hota;
  return {
      {"MOTA", c.MOTA},
      {"MOTP", c.MOTP},
      {"MODA", c.MODA},
      {"CLR_Re", c.CLR_Re},
      {"CLR_Pr", c.CLR_Pr},
      {"MTR", c.MTR},
      {"PTR", c.PTR},
      {"MLR", c.MLR},
      {"sMOTA", c.sMOTA},
      {"CLR_F1", c.CLR_F1},
      {"FP_per_frame", c.FP_per_frame},
      {"MOTAL", c.MOTAL},
      {"MOTP_sum", c.MOTP_sum},
      {"CLR_TP", c.CLR_TP},
      {"CLR_FN", c.CLR_FN},
      {"CLR_FP", c.CLR_FP},
      {"IDSW", c.IDSW},
      {"MT", c.MT},
      {"PT", c.PT},
      {"ML", c.ML},
      {"Frag", c.Frag},
      {"CLR_Frames", c.CLR_Frames},
      {"MOTP_dist", 1.0 - c.MOTP},
      {"MOTP*", MotpStar(c)},
      {"IDF1", i.IDF1},
      {"IDR", i.IDR},
      {"IDP", i.IDP},
      {"IDTP", i.IDTP},
      {"IDFN", i.IDFN},
      {"IDFP", i.IDFP},
      {"HOTA", AlphaMean(h.HOTA)},
      {"DetA", AlphaMean(h.DetA)},
      {"AssA", AlphaMean(h.AssA)},
      {"DetRe", AlphaMean(h.DetRe)},
      {"DetPr", AlphaMean(h.DetPr)},
      {"AssRe", AlphaMean(h.AssRe)},
      {"AssPr", AlphaMean(h.AssPr)},
      {"LocA", AlphaMean(h.LocA)},
      {"OWTA", AlphaMean(h.OWTA)},
      {"HOTA(0)", h.HOTA0},
      {"LocA(0)", h.LocA0},
      {"HOTALocA(0)", h.HOTALocA0},
      {"HOTA_alpha0.5", h.HOTA[9]},
      {"Dets", m.count.Dets},
      {"GT_Dets", m.count.GT_Dets},
      {"IDs", m.count.IDs},
      {"GT_IDs", m.count.GT_IDs},
  };
}

nlohmann::json SequenceToJson(const SequenceMetrics& m, Benchmark benchmark) {
  nlohmann::json j;
  j["seq_length"] = m.seq_length;
  j["benchmark"] = BenchmarkName(benchmark);
  j["preproc"] = true;
  j["threshold"] = 0.5;
  for (const auto& [name, value] : ScalarFields(m)) {
    if (kIntegerFields.count(name))
      j[name] = static_cast<long long>(std::llround(value));
    else
      j[name] = value;
  }
  const HotaResult& h = m.hota;
  nlohmann::json per_alpha;
  per_alpha["alpha"] = HotaAlphas();
  per_alpha["HOTA"] = h.HOTA;
  per_alpha["DetA"] = h.DetA;
  per_alpha["AssA"] = h.AssA;
  per_alpha["DetRe"] = h.DetRe;
  per_alpha["DetPr"] = h.DetPr;
  per_alpha["AssRe"] = h.AssRe;
  per_alpha["AssPr"] = h.AssPr;
  per_alpha["LocA"] = h.LocA;
  per_alpha["OWTA"] = h.OWTA;
  per_alpha["HOTA_TP"] = h.HOTA_TP;
  per_alpha["HOTA_FN"] = h.HOTA_FN;
  per_alpha["HOTA_FP"] = h.HOTA_FP;
  j["HOTA_per_alpha"] = per_alpha;
  return j;
}

nlohmann::json ReportToJson(const EvaluationReport& r) {
  nlohmann::json j;
  j["benchmark"] = BenchmarkName(r.benchmark);
  j["tracker"] = r.tracker;
  nlohmann::json seqs = nlohmann::json::object();
  for (const auto& s : r.sequences) seqs[s.metrics.name] = SequenceToJson(s.metrics, r.benchmark);
  seqs[kCombinedName] = SequenceToJson(r.combined, r.benchmark);
  j["sequences"] = seqs;
  if (r.breakdown) {
    nlohmann::json b = nlohmann::json::object();
    for (const auto& s : r.sequences) b[s.metrics.name] = BinsToJson(s.bins);
    b[kCombinedName] = BinsToJson(r.combined_bins);
    j["breakdown"] = b;
  }
  return j;
}

std::string ReportToCsv(const EvaluationReport& r) {
  std::ostringstream out;
  out << "seq";
  for (const auto& [name, v] : ScalarFields(r.combined)) out << "," << name;
  out << "\n";
  const auto row = [&](const SequenceMetrics& m) {
    out << m.name;
    for (const auto& [name, v] : ScalarFields(m)) out << "," << Full(v);
    out << "\n";
  };
  for (const auto& s : r.sequences) row(s.metrics);
  row(r.combined);
  return out.str();
}

std::string BreakdownToCsv(const EvaluationReport& r) {
  std::ostringstream out;
  out << "seq,group,bin,gt_rows,TP,FN,IDSW,recall,MOTP,MOTP*\n";
  const auto rows = [&](const std::string& seq, const std::vector<BinStats>& bins) {
    for (const auto& b : bins)
      out << seq << "," << b.group << "," << b.bin << "," << b.gt_rows << "," << b.TP << "," << b.FN
          << "," << b.IDSW << "," << Full(b.Recall()) << "," << Full(b.Motp()) << ","
          << Full(b.MotpStar()) << "\n";
  };
  for (const auto& s : r.sequences) rows(s.metrics.name, s.bins);
  rows(kCombinedName, r.combined_bins);
  return out.str();
}

std::string FormatReportTable(const EvaluationReport& r) {
  std::ostringstream out;
  size_t name_w = 12;
  for (const auto& s : r.sequences) name_w = std::max(name_w, s.metrics.name.size() + 1);
  const std::vector<std::string> pct = {"HOTA",  "DetA", "AssA", "LocA", "MOTA",   "MOTP",
                                        "MOTP*", "IDF1", "IDP",  "IDR",  "CLR_Re", "CLR_Pr"};
  const std::vector<std::string> cnt = {"CLR_TP", "CLR_FN", "CLR_FP", "IDSW",   "Frag",
                                        "MT",     "PT",     "ML",     "GT_IDs", "IDs"};
  out << "benchmark " << BenchmarkName(r.benchmark)
      << (r.tracker.empty() ? "" : ", tracker " + r.tracker) << " (ratios in %)\n";
  out << std::string(name_w, ' ').replace(0, 3, "seq");
  for (const auto& f : pct) out << std::string(f.size() < 7 ? 7 - f.size() : 0, ' ') << f << " ";
  for (const auto& f : cnt) out << std::string(f.size() < 7 ? 7 - f.size() : 0, ' ') << f << " ";
  out << "\n";
  const auto row = [&](const SequenceMetrics& m) {
    std::string name = m.name;
    name.resize(std::max(name.size(), name_w), ' ');
    out << name;
    const auto fields = ScalarFields(m);
    const auto get = [&](const std::string& key) {
      for (const auto& [n, v] : fields)
        if (n == key) return v;
      return 0.0;
    };
    for (const auto& f : pct) out << Cell(100.0 * get(f), std::max<int>(7, f.size()), 2) << " ";
    for (const auto& f : cnt) out << Cell(get(f), std::max<int>(7, f.size()), 0) << " ";
    out << "\n";
  };
  for (const auto& s : r.sequences) row(s.metrics);
  row(r.combined);
  if (r.breakdown) {
    out << "\nbreakdown (COMBINED_SEQ, CLEAR matching of the full sequences)\n";
    out << "group       bin          gt_rows      TP      FN    IDSW  recall%   MOTP%  MOTP*%\n";
    for (const auto& b : r.combined_bins) {
      std::string g = b.group, n = b.bin;
      g.resize(std::max<size_t>(g.size() + 1, 12), ' ');
      n.resize(std::max<size_t>(n.size() + 1, 11), ' ');
      out << g << n << Cell(b.gt_rows, 9, 0) << Cell(b.TP, 8, 0) << Cell(b.FN, 8, 0)
          << Cell(b.IDSW, 8, 0) << Cell(100 * b.Recall(), 9, 2) << Cell(100 * b.Motp(), 8, 2)
          << Cell(100 * b.MotpStar(), 8, 2) << "\n";
    }
  }
  return out.str();
}

}  // namespace ldt::metrics
