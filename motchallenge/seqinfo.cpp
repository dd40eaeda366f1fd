#include "motchallenge/seqinfo.h"

#include <cmath>
#include <cstdio>

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/text.h"

namespace ldt::mot {

SeqInfo ParseSeqInfo(const std::string& text, const std::string& name) {
  SeqInfo info;
  info.path = name;
  bool in_sequence = false, have_length = false;
  int line_no = 0;
  const bool bom = text.compare(0, 3, "\xEF\xBB\xBF") == 0;  // a UTF-8 byte order mark
  for (const std::string& raw : Split(bom ? text.substr(3) : text, '\n')) {
    ++line_no;
    const std::string line = Trim(raw);
    if (line.empty() || line[0] == ';' || line[0] == '#') continue;
    if (line.front() == '[') {
      in_sequence = line == "[Sequence]";
      continue;
    }
    if (!in_sequence) continue;
    const size_t eq = line.find('=');
    if (eq == std::string::npos) continue;
    const std::string key = Trim(line.substr(0, eq));
    const std::string value = Trim(line.substr(eq + 1));
    const std::string where = name + ":" + std::to_string(line_no) + ": ";
    auto positive_int = [&]() {
      const auto n = ParseInt(value);
      if (!n || *n < 1 || *n > 1000000000)
        throw InputError(where + key + " '" + value + "' is not a positive integer");
      return static_cast<int>(*n);
    };
    if (key == "name") {
      info.name = value;
    } else if (key == "imDir") {
      if (value.empty()) throw InputError(where + "imDir is empty");
      info.image_dir = value;
    } else if (key == "imExt") {
      if (value.empty()) throw InputError(where + "imExt is empty");
      info.image_ext = value;
    } else if (key == "seqLength") {
      info.seq_length = positive_int();
      have_length = true;
    } else if (key == "frameRate") {
      const auto fps = ParseDouble(value);
      if (!fps || !std::isfinite(*fps) || !(*fps > 0))
        throw InputError(where + "frameRate '" + value + "' is not a positive number");
      info.frame_rate = *fps;
    } else if (key == "imWidth") {
      info.image_width = positive_int();
    } else if (key == "imHeight") {
      info.image_height = positive_int();
    }
  }
  if (!have_length) throw InputError(name + ": no seqLength in a [Sequence] section");
  return info;
}

SeqInfo ReadSeqInfo(const std::filesystem::path& path) {
  if (!std::filesystem::is_regular_file(path))
    throw InputError(path.string() + ": seqinfo.ini missing");
  return ParseSeqInfo(ReadTextFile(path), path.string());
}

int SeqInfo::RequireWidth() const {
  if (image_width <= 0) throw InputError(path + ": imWidth missing");
  return image_width;
}
int SeqInfo::RequireHeight() const {
  if (image_height <= 0) throw InputError(path + ": imHeight missing");
  return image_height;
}
double SeqInfo::RequireFrameRate() const {
  if (!(frame_rate > 0)) throw InputError(path + ": frameRate missing");
  return frame_rate;
}

std::string FormatSeqInfo(const SeqInfo& info) {
  char fps[32];
  std::snprintf(fps, sizeof(fps), "%g", info.frame_rate);
  return "[Sequence]\nname=" + info.name + "\nimDir=" + info.image_dir + "\nframeRate=" + fps +
         "\nseqLength=" + std::to_string(info.seq_length) +
         "\nimWidth=" + std::to_string(info.image_width) +
         "\nimHeight=" + std::to_string(info.image_height) + "\nimExt=" + info.image_ext + "\n";
}

}  // namespace ldt::mot
