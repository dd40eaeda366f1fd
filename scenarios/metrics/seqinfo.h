#pragma once
// MOTChallenge seqinfo.ini: the [Sequence] section with name, seqLength, frameRate, imWidth, imHeight.
#include <filesystem>
#include <string>

namespace ldt::metrics {

/// The fields of seqinfo.ini the evaluator uses (seq_length is required, the others optional).
struct SeqInfo {
  std::string name;
  int seq_length = 0;      // number of frames (timesteps 1..seq_length)
  double frame_rate = 0;   // frames/s, 0 when absent
  int image_width = 0;     // px, 0 when absent
  int image_height = 0;    // px, 0 when absent
};

/// Parses ini text; throws ldt::InputError naming `name` when [Sequence] seqLength is missing or
/// not a positive integer.
SeqInfo ParseSeqInfo(const std::string& text, const std::string& name);

/// Reads and parses a seqinfo.ini file.
SeqInfo ReadSeqInfo(const std::filesystem::path& path);

}  // namespace ldt::metrics
