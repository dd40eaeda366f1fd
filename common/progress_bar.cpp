#include "common/progress_bar.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>

namespace ldt {

ProgressBar::ProgressBar(std::string label, int64_t total, std::string unit)
    : label_(std::move(label)), total_(total), unit_(std::move(unit)) {
  // a bar on a terminal; plain periodic lines when LDTRACK_PROGRESS=1 (logs, CI)
  enabled_ = ::isatty(STDERR_FILENO) || std::getenv("LDTRACK_PROGRESS") != nullptr;
  start_ = std::chrono::steady_clock::now();
  last_draw_ = start_ - std::chrono::seconds(1);
}

ProgressBar::~ProgressBar() {
  if (!finished_ && enabled_ && done_ > 0) std::fputc('\n', stderr);
}

double ProgressBar::Rate() const {
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const int64_t counted = done_ - (start_done_ < 0 ? 0 : start_done_);
  return seconds > 0 ? counted / seconds : 0.0;
}

void ProgressBar::Update(int64_t done, const std::string& status) {
  if (start_done_ < 0) start_done_ = done;
  done_ = done;
  status_ = status;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  Draw(false);
}

void ProgressBar::Finish(const std::string& status) {
  if (!status.empty()) status_ = status;
  Draw(true);
  finished_ = true;
}

void ProgressBar::Draw(bool final_draw) {
  if (!enabled_) return;
  const int width = 30;
  const double fraction = total_ > 0 ? static_cast<double>(done_) / total_ : 0.0;
  const int filled = static_cast<int>(fraction * width);
  std::string bar(width, ' ');
  for (int i = 0; i < filled && i < width; ++i) bar[i] = '=';
  if (filled < width && total_ > 0) bar[filled] = '>';
  const double rate = Rate();
  std::string eta = "--:--";
  if (rate > 0 && total_ > 0) {
    const int seconds = static_cast<int>((total_ - done_) / rate);
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%d:%02d", seconds / 60, seconds % 60);
    eta = buf;
  }
  std::fprintf(stderr, "\r%s [%s] %lld/%lld  %.1f %s  ETA %s  %s\033[K", label_.c_str(),
               bar.c_str(), static_cast<long long>(done_), static_cast<long long>(total_), rate,
               unit_.c_str(), eta.c_str(), status_.c_str());
  if (final_draw) std::fputc('\n', stderr);
  std::fflush(stderr);
}

}  // namespace ldt
