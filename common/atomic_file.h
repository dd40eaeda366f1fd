#pragma once
// Atomic file output: content goes to "<path>.tmp-<pid>" and is renamed over <path> only when
// complete, so an interrupted run never leaves a file that looks finished.
#include <filesystem>
#include <string>
#include <vector>

namespace ldt {

/// Writes `content` to `path` atomically (temporary file in the same folder, fsync-free rename).
/// Creates missing parent folders. Throws ldt::InputError naming the path on failure.
void WriteFileAtomic(const std::filesystem::path& path, const std::string& content);

/// Same as WriteFileAtomic for binary data.
void WriteFileAtomic(const std::filesystem::path& path, const std::vector<unsigned char>& bytes);

/// Reads a whole file; throws ldt::InputError("<path>: cannot read ...") if it cannot, and
/// "<path>: is a folder, not a file" for a folder.
std::string ReadFile(const std::filesystem::path& path);

/// The longest line ReadTextFile accepts by default, bytes.
inline constexpr size_t kMaxTextLineBytes = 1 << 20;

/// Reads a text file in blocks, and stops at the first sign that it is not text: a NUL byte or a
/// line longer than `max_line_bytes` is ldt::InputError "<path>:<line>: ..." as soon as the block
/// holding it is read (a gigabyte of junk fails after one block, not after reading it all).
std::string ReadTextFile(const std::filesystem::path& path,
                         size_t max_line_bytes = kMaxTextLineBytes);

/// The temporary name WriteFileAtomic uses for `path` (exposed so cleanup code can remove
/// leftovers).
std::filesystem::path TemporaryPathFor(const std::filesystem::path& path);

/// True when `path` does not exist or is a folder with no entries.
bool IsEmptyFolder(const std::filesystem::path& path);

/// Removes leftover temporary files ("*.tmp-*") under `folder`, recursively. Returns how many.
int RemoveTemporaryFiles(const std::filesystem::path& folder);

}  // namespace ldt
