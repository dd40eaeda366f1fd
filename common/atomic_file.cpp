#include "common/atomic_file.h"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <system_error>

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

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot read (missing or not readable)");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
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
