#pragma once
// The one line chart of the project (training loss curves, tuning curves, occlusion studies):
// one or more series over a numeric or a categorical x axis, drawn with OpenCV into a BGR image.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace ldt {

/// One line of a chart: points (x[i], y[i]); `name` labels it in the legend (shown when a chart
/// has more than one series).
struct LineSeries {
  std::string name;
  std::vector<double> x, y;
};

/// What a chart shows besides its series.
struct LineChartSpec {
  std::string title;
  std::string x_label;  // under the x axis; may be empty
  std::vector<std::string>
      x_categories;               // non-empty: x is the category index 0..n-1, each labelled
  int width = 640, height = 400;  // px
  bool markers = true;            // a dot on each point
};

/// The chart as an 8-bit BGR image of spec.width x spec.height: white background, a frame, the y
/// range (min and max over all series, padded when flat) written at the top and bottom left, the
/// x range (numeric) or every category under the axis, a legend on the right for several series.
cv::Mat DrawLineChart(const LineChartSpec& spec, const std::vector<LineSeries>& series);

/// PNG bytes of DrawLineChart.
std::vector<unsigned char> LineChartPng(const LineChartSpec& spec,
                                        const std::vector<LineSeries>& series);

}  // namespace ldt
