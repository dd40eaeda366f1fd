#include "motchallenge/sequence_folders.h"

#include <algorithm>

#include "common/error.h"

namespace ldt::mot {
namespace fs = std::filesystem;

fs::path GroundTruthPath(const fs::path& sequence) {
  return sequence / "gt" / "gt.txt";
}
fs::path SeqInfoPath(const fs::path& sequence) {
  return sequence / "seqinfo.ini";
}
fs::path DetectionsPath(const fs::path& sequence) {
  return sequence / "det" / "det.txt";
}

std::vector<fs::path> FindSequenceFolders(const fs::path& root,
                                          const std::vector<std::string>& markers) {
  LDT_CHECK(!markers.empty(), "no sequence marker");
  if (!fs::is_directory(root)) throw InputError(root.string() + ": no such data folder");
  const auto is_sequence = [&](const fs::path& dir) {
    return std::any_of(markers.begin(), markers.end(),
                       [&](const std::string& m) { return fs::exists(dir / m); });
  };
  if (is_sequence(root)) return {root};
  std::vector<fs::path> found;
  for (const auto& entry : fs::directory_iterator(root)) {
    if (entry.is_directory() && is_sequence(entry.path())) found.push_back(entry.path());
  }
  std::sort(found.begin(), found.end());
  if (found.empty()) {
    std::string list;
    for (const std::string& m : markers) list += (list.empty() ? "<seq>/" : " or <seq>/") + m;
    throw InputError(root.string() + ": no MOTChallenge sequence (" + list + ") found");
  }
  return found;
}

}  // namespace ldt::mot
