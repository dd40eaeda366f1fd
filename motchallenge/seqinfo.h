#pragma once
// MOTChallenge seqinfo.ini: the [Sequence] section (name, imDir, frameRate, seqLength, imWidth,
// imHeight, imExt). One strictness for every command: seqLength is required; a key that is present
// must hold a valid value; a key a command needs (image size, frame rate) is required by it through
// the Require* accessors. Every error names the file (and line) and the key.
#include <filesystem>
#include <string>

namespace ldt::mot {

/// The [Sequence] section of seqinfo.ini.
struct SeqInfo {
  std::string path;                // the file, for messages
  std::string name;                // empty when absent
  std::string image_dir = "img1";  // imDir
  std::string image_ext = ".jpg";  // imExt
  int seq_length = 0;              // number of frames (timesteps 1..seq_length), required
  double frame_rate = 0;           // frames/s, 0 when absent
  int image_width = 0;             // px, 0 when absent
  int image_height = 0;            // px, 0 when absent

  /// image_width / image_height / frame_rate, or ldt::InputError "<path>: imWidth missing".
  int RequireWidth() const;
  int RequireHeight() const;
  double RequireFrameRate() const;
};

/// Parses ini text; throws ldt::InputError naming `name` (and the line) when [Sequence] seqLength
/// is missing, or seqLength, imWidth or imHeight is not a positive integer, or frameRate is not a
/// positive number.
SeqInfo ParseSeqInfo(const std::string& text, const std::string& name);

/// Reads and parses a seqinfo.ini file (ldt::InputError naming it when missing or unreadable).
SeqInfo ReadSeqInfo(const std::filesystem::path& path);

/// The file text as `ldtrack generate` writes it: [Sequence] with name, imDir, frameRate,
/// seqLength, imWidth, imHeight, imExt (frameRate as %g).
std::string FormatSeqInfo(const SeqInfo& info);

}  // namespace ldt::mot
