#include "common/atomic_file.h"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <system_error>
#include <vector>

#include "common/error.h"

namespace ldt {
namespace fs = std::filesystem;

fs::path TemporaryPathFor(const fs::path& path) {
  return fs::path(path.string() + ".tmp-" + std::to_string(::getpid()));
}

namespace {
void WriteBytes(const fs::path& path, const char* data, size_t size) {
  std::error_code ec;
  if (path.has_parent_path()) fs::create_directories(path.parent_path(), ec);
  if (ec) throw InputError(path.parent_path().string() + ": cannot create folder: " + ec.message());
  const fs::path tmp = TemporaryPathFor(path);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path.string() + ": cannot open for writing");
    out.write(data, static_cast<std::streamsize>(size));
    out.flush();
    if (!out) {
      out.close();
      fs::remove(tmp, ec);
      throw InputError(path.string() + ": write failed (disk full?)");
    }
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw InputError(path.string() + ": cannot rename temporary file into place: " + ec.message());
  }
}
}  // namespace

void WriteFileAtomic(const fs::path& path, const std::string& content) {
  WriteBytes(path, content.data(), content.size());
}

void WriteFileAtomic(const fs::path& path, const std::vector<unsigned char>& bytes) {
  WriteBytes(path, reinterpret_cast<const char*>(bytes.data()), bytes.size());
}

namespace {

// opens `path` for reading; InputError naming it when it is a folder, missing or unreadable
std::ifstream OpenForReading(const fs::path& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(path.string() + ": is a folder, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot read (missing or not readable)");
  return in;
}

}  // namespace

std::string ReadFile(const fs::path& path) {
  std::ifstream in = OpenForReading(path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string ReadTextFile(const fs::path& path, size_t max_line_bytes) {
  std::ifstream in = OpenForReading(path);
  std::string text;
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  if (!ec) text.reserve(static_cast<size_t>(size));
  std::vector<char> block(1 << 20);
  long long line = 1;
  size_t line_bytes = 0;  // bytes of the current line so far
  while (in) {
    in.read(block.data(), static_cast<std::streamsize>(block.size()));
    const size_t got = static_cast<size_t>(in.gcount());
    for (size_t k = 0; k < got; ++k) {
      const char c = block[k];
      if (c == '\n') {
        ++line;
        line_bytes = 0;
        continue;
      }
      if (c == '\0')
        throw InputError(path.string() + ":" + std::to_string(line) + ": a NUL byte (offset " +
                         std::to_string(text.size() + k) + "): not a text file");
      if (++line_bytes > max_line_bytes)
        throw InputError(path.string() + ":" + std::to_string(line) + ": line longer than " +
                         std::to_string(max_line_bytes) + " bytes: not a text file of rows");
    }
    text.append(block.data(), got);
  }
  if (in.bad()) throw InputError(path.string() + ": read error");
  return text;
}

int RemoveTemporaryFiles(const fs::path& folder) {
  int removed = 0;
  std::error_code ec;
  if (!fs::exists(folder, ec)) return 0;
  for (auto it = fs::recursive_directory_iterator(folder, ec);
       it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (ec) break;
    const std::string name = it->path().filename().string();
    if (it->is_regular_file() && name.find(".tmp-") != std::string::npos) {
      fs::remove(it->path(), ec);
      ++removed;
    }
  }
  return removed;
}

bool IsEmptyFolder(const std::filesystem::path& path) {
  namespace fs = std::filesystem;
  return !fs::exists(path) ||
         (fs::is_directory(path) && fs::directory_iterator(path) == fs::directory_iterator());
}

}  // namespace ldt
