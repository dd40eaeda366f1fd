// The line chart: size, where a series is drawn, legend only for several series, degenerate input.
#include "common/line_chart.h"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

namespace ldt {
namespace {

// pixels of `img` that are neither white, black, nor the grey frame
int Coloured(const cv::Mat& img, cv::Rect area) {
  int n = 0;
  for (int y = area.y; y < area.y + area.height; ++y)
    for (int x = area.x; x < area.x + area.width; ++x) {
      const cv::Vec3b p = img.at<cv::Vec3b>(y, x);
      if (!(p[0] == p[1] && p[1] == p[2])) ++n;
    }
  return n;
}

TEST(LineChart, DrawsARisingSeriesFromBottomLeftToTopRight) {
  LineChartSpec spec;
  spec.title = "rising";
  spec.markers = false;
  const cv::Mat img = DrawLineChart(spec, {{"a", {0, 1, 2}, {0.0, 0.5, 1.0}}});
  ASSERT_EQ(img.cols, 640);
  ASSERT_EQ(img.rows, 400);
  // plot area x in [70, 620], y in [40, 340]: the line starts bottom left and ends top right
  EXPECT_GT(Coloured(img, {68, 330, 12, 12}), 0);
  EXPECT_GT(Coloured(img, {610, 36, 12, 12}), 0);
  EXPECT_EQ(Coloured(img, {68, 36, 20, 20}), 0);   // top left stays empty
  EXPECT_EQ(Coloured(img, {626, 0, 14, 400}), 0);  // no legend for one series
}

TEST(LineChart, SeveralSeriesGetALegendAndCategoriesTheirLabels) {
  LineChartSpec spec;
  spec.x_categories = {"low", "high"};
  const cv::Mat img = DrawLineChart(spec, {{"a", {0, 1}, {1, 2}}, {"b", {0, 1}, {2, 1}}});
  EXPECT_GT(Coloured(img, {500, 40, 40, 40}), 0);  // legend swatches right of the plot area
}

TEST(LineChart, FlatEmptyAndSinglePointSeriesStillDraw) {
  LineChartSpec spec;
  EXPECT_EQ(DrawLineChart(spec, {{"flat", {0, 1}, {3, 3}}}).rows, 400);
  EXPECT_EQ(DrawLineChart(spec, {}).rows, 400);
  EXPECT_EQ(DrawLineChart(spec, {{"one", {5}, {1}}}).rows, 400);
  const std::vector<unsigned char> png = LineChartPng(spec, {{"one", {5}, {1}}});
  EXPECT_EQ(cv::imdecode(png, cv::IMREAD_COLOR).cols, 640);
}

}  // namespace
}  // namespace ldt
