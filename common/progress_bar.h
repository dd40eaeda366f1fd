#pragma once
// A terminal progress bar on stderr: "label [=====>    ] 42/100  12.3 it/s  ETA 0:05  extra".
// Redraws at most 10 times a second; silent when stderr is not a terminal unless forced.
#include <chrono>
#include <cstdint>
#include <string>

namespace ldt {

class ProgressBar {
 public:
  /// `total` items of work (0 = unknown), `unit` as shown after the rate ("frames/s").
  ProgressBar(std::string label, int64_t total, std::string unit = "it/s");
  ~ProgressBar();

  /// Sets the number of finished items and an optional status text (for example "loss 0.52").
  void Update(int64_t done, const std::string& status = "");

  /// Draws the final state and a newline.
  void Finish(const std::string& status = "");

  /// Items per second since construction (wall clock; for display only).
  double Rate() const;

 private:
  void Draw(bool final_draw);
  std::string label_;
  int64_t total_;
  std::string unit_;
  int64_t done_ = 0;
  int64_t start_done_ = -1;
  std::string status_;
  bool enabled_;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
};

}  // namespace ldt
