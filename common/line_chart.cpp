#include "common/line_chart.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/error.h"
#include "common/text.h"

namespace ldt {
namespace {

void Text(cv::Mat& img, const std::string& s, cv::Point at, double scale = 0.4) {
  cv::putText(img, s, at, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
}

std::string Tick(double v) {
  return std::abs(v - std::round(v)) < 1e-9
             ? std::to_string(static_cast<long long>(std::llround(v)))
             : FormatFixed(v, 3);
}

}  // namespace

cv::Mat DrawLineChart(const LineChartSpec& spec, const std::vector<LineSeries>& series) {
  const bool legend = series.size() > 1;
  const int w = spec.width, h = spec.height, left = 70, right = legend ? 150 : 20, top = 40,
            bottom = 60;
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
  double lo = 1e300, hi = -1e300, x0 = 1e300, x1 = -1e300;
  for (const LineSeries& s : series) {
    LDT_CHECK(s.x.size() == s.y.size(),
              "series '" << s.name << "': " << s.x.size() << " x, " << s.y.size() << " y");
    for (size_t i = 0; i < s.y.size(); ++i) {
      lo = std::min(lo, s.y[i]);
      hi = std::max(hi, s.y[i]);
      x0 = std::min(x0, s.x[i]);
      x1 = std::max(x1, s.x[i]);
    }
  }
  if (!spec.x_categories.empty()) {
    x0 = 0;
    x1 = static_cast<double>(spec.x_categories.size() - 1);
  }
  if (!(hi - lo >= 1e-9)) {  // flat or empty
    lo = (lo > hi ? 0.0 : lo) - 0.5;
    hi = lo + 1.0;
  }
  const bool one_x = !(x1 - x0 > 0);
  const auto px = [&](double x) {
    return one_x ? (left + w - right) / 2
                 : left + static_cast<int>(std::lround((x - x0) / (x1 - x0) * (w - left - right)));
  };
  const auto py = [&](double y) {
    return top + static_cast<int>(std::lround((hi - y) / (hi - lo) * (h - top - bottom)));
  };
  cv::rectangle(img, {left, top}, {w - right, h - bottom}, cv::Scalar(180, 180, 180));
  const cv::Scalar palette[] = {{180, 119, 31}, {14, 127, 255},  {44, 160, 44},
                                {40, 39, 214},  {189, 103, 148}, {75, 86, 140}};
  for (size_t k = 0; k < series.size(); ++k) {
    const cv::Scalar c = palette[k % 6];
    const LineSeries& s = series[k];
    std::vector<cv::Point> line;
    for (size_t i = 0; i < s.y.size(); ++i) line.emplace_back(px(s.x[i]), py(s.y[i]));
    cv::polylines(img, line, false, c, 2, cv::LINE_AA);
    if (spec.markers) {
      for (const cv::Point& p : line) cv::circle(img, p, 3, c, cv::FILLED, cv::LINE_AA);
    }
    if (legend) {
      const int y = top + 15 + 20 * static_cast<int>(k);
      cv::line(img, {w - right + 10, y}, {w - right + 30, y}, c, 2);
      Text(img, s.name, {w - right + 35, y + 5});
    }
  }
  if (!spec.x_categories.empty()) {
    for (size_t i = 0; i < spec.x_categories.size(); ++i) {
      Text(img, spec.x_categories[i], {px(static_cast<double>(i)) - 8, h - bottom + 18});
    }
  } else if (x0 <= x1) {
    Text(img, Tick(x0), {left, h - bottom + 18});
    Text(img, Tick(x1), {w - right - 60, h - bottom + 18});
  }
  Text(img, FormatFixed(hi, 3), {5, top + 5});
  Text(img, FormatFixed(lo, 3), {5, h - bottom});
  Text(img, spec.title, {10, 22}, 0.5);
  if (!spec.x_label.empty()) Text(img, spec.x_label, {w / 2 - 20, h - 15}, 0.5);
  return img;
}

std::vector<unsigned char> LineChartPng(const LineChartSpec& spec,
                                        const std::vector<LineSeries>& series) {
  std::vector<unsigned char> png;
  LDT_CHECK(cv::imencode(".png", DrawLineChart(spec, series), png), "PNG encoding failed");
  return png;
}

}  // namespace ldt
