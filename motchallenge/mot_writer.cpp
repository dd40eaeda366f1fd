#include "motchallenge/mot_writer.h"

#include <cstdio>
#include <cstdlib>

namespace ldt::mot {

void AppendResultRow(std::string* out, int frame, long long id, const tracker::Box& box,
                     double score) {
  char buf[192];
  std::snprintf(buf, sizeof(buf), "%d,%lld,%.2f,%.2f,%.2f,%.2f,%.4f,-1,-1,-1\n", frame, id,
                box.left, box.top, box.width, box.height, score);
  *out += buf;
}

void AppendGroundTruthRow(std::string* out, int frame, long long id, const tracker::Box& box,
                          int object_class, double visibility) {
  char buf[192];
  std::snprintf(buf, sizeof(buf), "%d,%lld,%.2f,%.2f,%.2f,%.2f,%d,%d,%.4f\n", frame, id, box.left,
                box.top, box.width, box.height, object_class == kDistractorClass ? 0 : 1,
                object_class, visibility);
  *out += buf;
}

double RoundAsWritten(double value, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, value);
  return std::strtod(buf, nullptr);
}

}  // namespace ldt::mot
