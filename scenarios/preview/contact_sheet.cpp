#include "scenarios/preview/contact_sheet.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/atomic_file.h"
#include "common/error.h"
#include "scenarios/scenario/scenario_world.h"

namespace ldt::scenarios {
namespace {

constexpr int kHeaderHeight = 22;  // px of the text line above each row
constexpr int kTitleHeight = 26;   // px of the sheet's title (camera names)

// a distinct colour per person id (golden-angle hues)
cv::Scalar IdColour(int id) {
  cv::Mat hsv(1, 1, CV_8UC3,
              cv::Scalar(static_cast<int>(std::fmod(id * 137.508, 360.0) / 2), 220, 255));
  cv::Mat bgr;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  const cv::Vec3b c = bgr.at<cv::Vec3b>(0, 0);
  return cv::Scalar(c[0], c[1], c[2]);
}

void DashedLine(cv::Mat& img, cv::Point a, cv::Point b, const cv::Scalar& colour) {
  const double length = std::hypot(b.x - a.x, b.y - a.y);
  const int dashes = std::max(1, static_cast<int>(length / 6));
  for (int k = 0; k < dashes; k += 2) {
    const double u0 = static_cast<double>(k) / dashes, u1 = std::min(1.0, (k + 1.0) / dashes);
    cv::line(img, a + (b - a) * u0, a + (b - a) * u1, colour, 1);
  }
}

void DashedBox(cv::Mat& img, const cv::Rect& r, const cv::Scalar& colour) {
  const cv::Point tl = r.tl(), br(r.x + r.width, r.y + r.height);
  DashedLine(img, tl, {br.x, tl.y}, colour);
  DashedLine(img, {br.x, tl.y}, br, colour);
  DashedLine(img, br, {tl.x, br.y}, colour);
  DashedLine(img, {tl.x, br.y}, tl, colour);
}

// one camera cell: the image scaled to the cell, boxes and ids on top
cv::Mat Cell(const sim::CameraFrame& frame, double min_visibility, int width) {
  const double scale = static_cast<double>(width) / frame.images.bgr.cols;
  cv::Mat cell;
  cv::resize(frame.images.bgr, cell,
             cv::Size(width, static_cast<int>(std::lround(frame.images.bgr.rows * scale))), 0, 0,
             cv::INTER_AREA);
  for (const sim::PersonTruth& p : frame.people) {
    if (p.full_box.Empty()) continue;
    const cv::Rect r(static_cast<int>(std::lround(p.full_box.x1 * scale)),
                     static_cast<int>(std::lround(p.full_box.y1 * scale)),
                     static_cast<int>(std::lround(p.full_box.Width() * scale)),
                     static_cast<int>(std::lround(p.full_box.Height() * scale)));
    const bool distractor = p.visibility < min_visibility;
    const cv::Scalar colour = distractor ? cv::Scalar(150, 150, 150) : IdColour(p.id);
    if (distractor) {
      DashedBox(cell, r, colour);
    } else {
      cv::rectangle(cell, r, colour, 1);
    }
    const std::string label = std::to_string(p.id);
    const cv::Point at(r.x + 1, std::max(10, r.y - 2));
    cv::putText(cell, label, at, cv::FONT_HERSHEY_SIMPLEX, 0.38, cv::Scalar(0, 0, 0), 3,
                cv::LINE_AA);
    cv::putText(cell, label, at, cv::FONT_HERSHEY_SIMPLEX, 0.38, colour, 1, cv::LINE_AA);
  }
  return cell;
}

}  // namespace

void ContactSheetOptions::Validate(const ScenarioSpec& spec) const {
  if (times_s.empty() && rows < 1)
    throw InputError("--rows: must be >= 1, got " + std::to_string(rows));
  if (cell_width < 64 || cell_width > 2048)
    throw InputError("--cell-width: must be in [64, 2048] px, got " + std::to_string(cell_width));
  const double end = (spec.frames - 1) / spec.fps;
  for (size_t i = 0; i < times_s.size(); ++i) {
    char text[64];
    std::snprintf(text, sizeof text, "%g", times_s[i]);
    if (!(times_s[i] >= 0) || times_s[i] > end + 1e-9) {
      char range[64];
      std::snprintf(range, sizeof range, "%g", end);
      throw InputError(std::string("--times: ") + text + " s is outside the scenario (0 .. " +
                       range + " s)");
    }
    if (i > 0 && times_s[i] < times_s[i - 1])
      throw InputError(std::string("--times: must be in increasing order, got ") + text +
                       " after a later time");
  }
}

std::vector<double> ContactSheetTimes(const ScenarioSpec& spec,
                                      const ContactSheetOptions& options) {
  if (!options.times_s.empty()) return options.times_s;
  std::vector<double> times;
  const double end = (spec.frames - 1) / spec.fps;
  for (int k = 0; k < options.rows; ++k)
    times.push_back(options.rows == 1 ? 0.0 : end * k / (options.rows - 1));
  return times;
}

cv::Mat RenderContactSheet(const ScenarioSpec& spec, const ContactSheetOptions& options) {
  options.Validate(spec);
  const std::vector<double> times = ContactSheetTimes(spec, options);
  auto simulation = MakeSimulation(spec);
  const int columns = static_cast<int>(spec.cameras.size());
  const robot::CameraSpec& cam = spec.robot.Camera(spec.cameras.front());
  const int cell_h = static_cast<int>(
      std::lround(static_cast<double>(cam.height) * options.cell_width / cam.width));
  const int row_h = kHeaderHeight + cell_h;
  cv::Mat sheet(kTitleHeight + row_h * static_cast<int>(times.size()), options.cell_width * columns,
                CV_8UC3, cv::Scalar(32, 32, 32));
  // title: the camera names over their columns
  for (int c = 0; c < columns; ++c) {
    cv::putText(sheet, spec.cameras[c], {c * options.cell_width + 6, 18}, cv::FONT_HERSHEY_SIMPLEX,
                0.55, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  }
  for (size_t row = 0; row < times.size(); ++row) {
    const int frame =
        std::clamp(static_cast<int>(std::lround(times[row] * spec.fps)) + 1, 1, spec.frames);
    simulation->AdvanceTo(std::max(frame, simulation->frame()));
    const auto frames = simulation->RenderCameras(true);
    const int y0 = kTitleHeight + static_cast<int>(row) * row_h;
    char header[256];
    std::snprintf(header, sizeof header, "%s   t = %.2f s   frame %d   lighting %.2f",
                  spec.name.c_str(), simulation->time_s(), simulation->frame(),
                  simulation->lighting_level());
    cv::putText(sheet, header, {6, y0 + 16}, cv::FONT_HERSHEY_SIMPLEX, 0.5,
                cv::Scalar(230, 230, 230), 1, cv::LINE_AA);
    for (int c = 0; c < columns; ++c) {
      const cv::Mat cell = Cell(frames[c], spec.output.min_visibility, options.cell_width);
      const int h = std::min(cell.rows, cell_h);
      cell(cv::Rect(0, 0, cell.cols, h))
          .copyTo(sheet(cv::Rect(c * options.cell_width, y0 + kHeaderHeight, cell.cols, h)));
    }
  }
  return sheet;
}

void WriteContactSheet(const cv::Mat& sheet, const std::filesystem::path& path) {
  if (path.extension() != ".png")
    throw InputError("-o: the contact sheet is a PNG file, got \"" + path.string() + "\"");
  std::vector<unsigned char> bytes;
  LDT_CHECK(cv::imencode(".png", sheet, bytes), "PNG encoding failed");
  WriteFileAtomic(path, bytes);
}

}  // namespace ldt::scenarios
