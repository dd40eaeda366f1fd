#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "tracker/reid/color_histogram_embedder.h"
#include "tracker/reid/embedder_factory.h"

using namespace ldt::tracker;

namespace {

double Cosine(const std::vector<float>& a, const std::vector<float>& b) {
  double dot = 0;
  for (size_t k = 0; k < a.size(); ++k) dot += a[k] * b[k];
  return dot;
}

}  // namespace

TEST(ColorHistogram, DistinguishesRedFromBlue) {
  // three people on grey: red shirt / dark trousers, another red one (other shade), a blue one
  cv::Mat image(200, 300, CV_8UC3, cv::Scalar(120, 120, 120));
  cv::rectangle(image, cv::Rect(10, 10, 40, 50), cv::Scalar(30, 30, 220), cv::FILLED);
  cv::rectangle(image, cv::Rect(10, 60, 40, 50), cv::Scalar(40, 40, 40), cv::FILLED);
  cv::rectangle(image, cv::Rect(110, 10, 40, 50), cv::Scalar(45, 35, 200), cv::FILLED);
  cv::rectangle(image, cv::Rect(110, 60, 40, 50), cv::Scalar(35, 35, 35), cv::FILLED);
  cv::rectangle(image, cv::Rect(210, 10, 40, 50), cv::Scalar(220, 40, 30), cv::FILLED);
  cv::rectangle(image, cv::Rect(210, 60, 40, 50), cv::Scalar(40, 40, 40), cv::FILLED);
  ColorHistogramEmbedder embedder(ColorHistogramConfig{});
  const auto e = embedder.Embed(image, {Box{10, 10, 40, 100}, Box{110, 10, 40, 100},
                                        Box{210, 10, 40, 100}, Box{400, 10, 40, 100}});
  ASSERT_EQ(e.size(), 4u);
  EXPECT_EQ(static_cast<int>(e[0].size()), embedder.Dimension());
  EXPECT_EQ(embedder.Dimension(), 144);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(Cosine(e[k], e[k]), 1.0, 1e-6);
  const double same = 1.0 - Cosine(e[0], e[1]);
  const double different = 1.0 - Cosine(e[0], e[2]);
  EXPECT_LT(same, 0.2);       // within DeepSORT's max cosine distance
  EXPECT_GT(different, 0.4);  // only the trousers agree
  // a box outside the image has no pixels: all-zero vector
  for (float v : e[3]) EXPECT_EQ(v, 0.0f);
}

TEST(ColorHistogram, IsTheDefaultEmbedder) {
  EXPECT_EQ(MakeEmbedder("")->Name(), "color_histogram");
}
