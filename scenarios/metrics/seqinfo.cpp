#include "scenarios/metrics/seqinfo.h"

#include <sstream>

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/text.h"

namespace ldt::metrics {

SeqInfo ParseSeqInfo(const std::string& text, const std::string& name) {
  SeqInfo info;
  bool in_sequence = false, have_length = false;
  std::istringstream in(text);
  std::string raw;
  int line_no = 0;
  while (std::getline(in, raw)) {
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
    if (key == "name") {
      info.name = value;
    } else if (key == "seqLength") {
      const auto n = ParseInt(value);
      if (!n || *n < 1)
        throw InputError(name + ":" + std::to_string(line_no) + ": seqLength '" + value +
                         "' is not a positive integer");
      info.seq_length = static_cast<int>(*n);
      have_length = true;
    } else if (key == "frameRate") {
      info.frame_rate = ParseDouble(value).value_or(0.0);
    } else if (key == "imWidth") {
      info.image_width = static_cast<int>(ParseInt(value).value_or(0));
    } else if (key == "imHeight") {
      info.image_height = static_cast<int>(ParseInt(value).value_or(0));
    }
  }
  if (!have_length) throw InputError(name + ": no seqLength in a [Sequence] section");
  return info;
}

SeqInfo ReadSeqInfo(const std::filesystem::path& path) { return ParseSeqInfo(ReadFile(path), path.string()); }

}  // namespace ldt::metrics
