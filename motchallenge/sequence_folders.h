#pragma once
// Finding MOTChallenge sequences: a folder is a sequence when it holds the marker file (e.g.
// "gt/gt.txt" or "seqinfo.ini"); a data folder is one sequence or a folder of sequences.
#include <filesystem>
#include <string>
#include <vector>

namespace ldt::mot {

/// The ground-truth file of a sequence folder: SEQ/gt/gt.txt.
std::filesystem::path GroundTruthPath(const std::filesystem::path& sequence);
/// The seqinfo.ini of a sequence folder.
std::filesystem::path SeqInfoPath(const std::filesystem::path& sequence);
/// The public detections of a sequence folder: SEQ/det/det.txt.
std::filesystem::path DetectionsPath(const std::filesystem::path& sequence);

/// `root` itself when it holds any of `markers` (paths relative to a sequence folder), else its
/// sub-folders holding one, sorted by name. ldt::InputError naming `root` when it is not a folder
/// or holds no sequence ("<root>: no MOTChallenge sequence (<seq>/gt/gt.txt) found").
std::vector<std::filesystem::path> FindSequenceFolders(const std::filesystem::path& root,
                                                       const std::vector<std::string>& markers);

}  // namespace ldt::mot
