#pragma once
// Finding sequences in MOTChallenge / TrackEval folder layouts.
//   ground truth: a gt file (named after its <seq>/gt/ or <seq>/ folder, or <seq>.txt), a sequence
//   folder (<seq>/gt/gt.txt), or a folder holding such
//                 sequence folders at any depth up to 3 (gt/<seq>/gt/gt.txt,
//                 MOT17-train/<seq>/...);
//   results:      a <seq>.txt file (one sequence), a folder of <seq>.txt, a folder with data/,
//                 a tracker folder <name>/data/<seq>.txt or trackers/<name>/data/<seq>.txt.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ldt::metrics {

/// The files of one sequence to evaluate.
struct SequenceInput {
  std::string name;
  std::filesystem::path gt_file;
  std::filesystem::path result_file;
  std::optional<std::filesystem::path> seqinfo;    // <seq>/seqinfo.ini when present
  std::optional<std::filesystem::path> extra_csv;  // gt/extra.csv beside gt.txt when present
};

/// Resolves the gt and result paths into sequences (sorted by name). `tracker` picks a tracker
/// folder when the results hold several (empty: the only one). Throws ldt::InputError naming the
/// path when nothing is found, a result file is missing, or the tracker choice is ambiguous.
std::vector<SequenceInput> ResolveSequences(const std::filesystem::path& gt,
                                            const std::filesystem::path& res,
                                            const std::string& tracker,
                                            std::string* tracker_name = nullptr);

}  // namespace ldt::metrics
