#include "scenarios/run/run_report.h"

#include <map>
#include <sstream>

#include "common/text.h"
#include "metrics/report.h"

namespace ldt::scenarios {
namespace {

struct Column {
  const char* header;
  const char* field;  // ScalarFields name
  bool percent;
};

const std::vector<Column>& Columns() {
  static const std::vector<Column> columns = {
      {"HOTA", "HOTA", true},   {"MOTA", "MOTA", true},       {"MOTP", "MOTP", true},
      {"MOTP*", "MOTP*", true}, {"IDF1", "IDF1", true},       {"DetA", "DetA", true},
      {"AssA", "AssA", true},   {"IDSW", "IDSW", false},      {"Frag", "Frag", false},
      {"MT", "MT", false},      {"ML", "ML", false},          {"FP", "CLR_FP", false},
      {"FN", "CLR_FN", false},  {"GT dets", "GT_Dets", false}};
  return columns;
}

std::string Cells(const metrics::SequenceMetrics& m) {
  std::map<std::string, double> v;
  for (const auto& [name, value] : metrics::ScalarFields(m)) v[name] = value;
  std::string row;
  for (const Column& c : Columns())
    row +=
        " " + (c.percent ? FormatFixed(100.0 * v[c.field], 2) : FormatFixed(v[c.field], 0)) + " |";
  return row;
}

std::string Header(const std::string& first) {
  std::string h = "| " + first + " |", rule = "|---|";
  for (const Column& c : Columns()) {
    h += " " + std::string(c.header) + " |";
    rule += "---:|";
  }
  return h + "\n" + rule;
}

}  // namespace

std::string CombinedTable(const std::vector<TrackerResult>& results) {
  std::ostringstream os;
  os << Header("Tracker") << " ---:|\n";
  for (const TrackerResult& r : results)
    os << "| " << r.name << " |" << Cells(r.report.combined) << " "
       << FormatFixed(r.frames_per_second, 0) << " |\n";
  std::string text = os.str();
  // the frames/s column joins the header
  const size_t eol = text.find('\n');
  text.insert(eol, " frames/s |");
  return text;
}

std::string ReportMarkdown(const std::string& title, const std::vector<std::string>& header_lines,
                           const std::vector<TrackerResult>& results) {
  std::ostringstream os;
  os << "# " << title << "\n\n";
  for (const std::string& line : header_lines) os << line << "\n";
  if (results.empty()) {
    os << "\nNo sequence has ground truth (gt/gt.txt): the tracks are written under trackers/, "
          "nothing is scored.\n";
    return os.str();
  }
  os << "\nRatios in percent (TrackEval's console convention; report.json holds fractions). "
        "MOTP is TrackEval's mean IoU of matches; MOTP* is the paper's sum of matched IoU over the "
        "number of ground-truth boxes. frames/s: camera-frames per second of the tracker's update "
        "alone.\n\n## Combined over sequences (COMBINED_SEQ)\n\n"
     << CombinedTable(results) << "\n## Per sequence\n";
  for (const TrackerResult& r : results) {
    os << "\n### " << r.name << "\n\n" << Header("Sequence") << "\n";
    for (const auto& s : r.report.sequences)
      os << "| " << s.metrics.name << " |" << Cells(s.metrics) << "\n";
  }
  return os.str();
}

}  // namespace ldt::scenarios
