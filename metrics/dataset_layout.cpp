#include "metrics/dataset_layout.h"

#include <algorithm>
#include <map>

#include "common/error.h"
#include "common/text.h"
#include "motchallenge/sequence_folders.h"

namespace fs = std::filesystem;

namespace ldt::metrics {
namespace {

// a sequence folder is one with gt/gt.txt inside; searched `depth` levels down, as TrackEval's
// layouts nest them (gt/mot_challenge/<benchmark>-<split>/<seq>/gt/gt.txt)
void FindGtSequences(const fs::path& dir, int depth, std::map<std::string, fs::path>& out) {
  const fs::path gt = mot::GroundTruthPath(dir);
  if (fs::is_regular_file(gt)) {
    const std::string name = dir.filename().string();
    if (out.count(name))
      throw InputError("ground truth: sequence '" + name + "' found twice: " + out[name].string() +
                       " and " + gt.string());
    out[name] = gt;
  }
  if (depth == 0) return;
  std::vector<fs::path> children;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_directory()) children.push_back(e.path());
  std::sort(children.begin(), children.end());
  for (const auto& c : children) FindGtSequences(c, depth - 1, out);
}

// the sequence name of a gt file given directly: <seq>/gt/gt.txt -> seq, <seq>/gt.txt -> seq,
// otherwise the file stem (<seq>.txt)
std::string NameOfGtFile(const fs::path& file) {
  const fs::path parent = fs::absolute(file).lexically_normal().parent_path();
  if (file.filename() != "gt.txt" || parent.filename().empty()) return file.stem().string();
  if (parent.filename() == "gt" && !parent.parent_path().filename().empty())
    return parent.parent_path().filename().string();
  return parent.filename().string();
}

// the folder that holds <seq>.txt for the results
fs::path ResultDataFolder(const fs::path& res, const std::vector<std::string>& seqs,
                          const std::string& tracker, std::string* tracker_name) {
  const auto holds_sequences = [&](const fs::path& d) {
    for (const auto& s : seqs)
      if (fs::is_regular_file(d / (s + ".txt"))) return true;
    return false;
  };
  if (tracker.empty() && holds_sequences(res)) return res;
  if (tracker.empty() && fs::is_directory(res / "data")) {
    if (tracker_name) *tracker_name = fs::absolute(res).lexically_normal().filename().string();
    return res / "data";
  }
  fs::path base = fs::is_directory(res / "trackers") ? res / "trackers" : res;
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(base))
    if (e.is_directory() && fs::is_directory(e.path() / "data"))
      names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  if (!tracker.empty()) {
    if (std::find(names.begin(), names.end(), tracker) == names.end())
      throw InputError("results: no tracker '" + tracker + "' under " + base.string());
    if (tracker_name) *tracker_name = tracker;
    return base / tracker / "data";
  }
  if (names.empty())
    throw InputError("results: " + res.string() +
                     " holds no <seq>.txt, data/ or <tracker>/data/ folder");
  if (names.size() > 1) {
    const std::string list = Join(names, ", ");
    throw InputError("results: " + base.string() + " holds several trackers (" + list +
                     "); pick one with --tracker");
  }
  if (tracker_name) *tracker_name = names[0];
  return base / names[0] / "data";
}

}  // namespace

std::vector<SequenceInput> ResolveSequences(const fs::path& gt, const fs::path& res,
                                            const std::string& tracker, std::string* tracker_name) {
  if (!fs::exists(gt)) throw InputError("ground truth: " + gt.string() + " does not exist");
  if (!fs::exists(res)) throw InputError("results: " + res.string() + " does not exist");
  std::map<std::string, fs::path> gt_files;
  if (fs::is_regular_file(gt)) {
    gt_files[NameOfGtFile(gt)] = gt;
  } else {
    FindGtSequences(gt, 3, gt_files);
    if (gt_files.empty()) throw InputError("ground truth: no <seq>/gt/gt.txt under " + gt.string());
  }
  std::vector<std::string> names;
  for (const auto& [n, p] : gt_files) names.push_back(n);

  std::vector<SequenceInput> out;
  if (tracker_name) tracker_name->clear();
  if (fs::is_regular_file(res)) {
    if (gt_files.size() != 1)
      throw InputError("results: " + res.string() + " is one file but the ground truth has " +
                       std::to_string(gt_files.size()) + " sequences; give a results folder");
    SequenceInput s;
    s.name = names[0];
    s.gt_file = gt_files.begin()->second;
    s.result_file = res;
    out.push_back(s);
  } else {
    const fs::path data = ResultDataFolder(res, names, tracker, tracker_name);
    for (const auto& n : names) {
      SequenceInput s;
      s.name = n;
      s.gt_file = gt_files[n];
      s.result_file = data / (n + ".txt");
      if (!fs::is_regular_file(s.result_file))
        throw InputError("results: tracker file not found for sequence '" + n +
                         "': " + s.result_file.string());
      out.push_back(s);
    }
  }
  // seqinfo.ini in the sequence folder, extra.csv beside gt.txt
  for (auto& s : out) {
    const fs::path gt_dir = fs::absolute(s.gt_file).parent_path();
    const fs::path seq_dir = gt_dir.filename() == "gt" ? gt_dir.parent_path() : gt_dir;
    if (fs::is_regular_file(mot::SeqInfoPath(seq_dir))) s.seqinfo = mot::SeqInfoPath(seq_dir);
    if (fs::is_regular_file(gt_dir / "extra.csv")) s.extra_csv = gt_dir / "extra.csv";
  }
  return out;
}

}  // namespace ldt::metrics
