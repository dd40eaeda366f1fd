// The zoomed-crop pass's geometry: the centred crop and its boxes in the frame.
#include <gtest/gtest.h>

#include "common/error.h"
#include "tracker/ldtrack/zoom_crop.h"

namespace ldt::tracker::ldtrack {
namespace {

TEST(ZoomCrop, CentredCropHalvesAFrameAroundItsCentre) {
  const CropRect c = CentredCrop(640, 480, 0.5);
  EXPECT_EQ(c.left, 160);
  EXPECT_EQ(c.top, 120);
  EXPECT_EQ(c.width, 320);
  EXPECT_EQ(c.height, 240);
  const CropRect odd = CentredCrop(641, 481, 0.6);  // 384.6 -> 385, 288.6 -> 289
  EXPECT_EQ(odd.width, 385);
  EXPECT_EQ(odd.height, 289);
  EXPECT_EQ(odd.left, 128);
  EXPECT_EQ(odd.top, 96);
}

TEST(ZoomCrop, CentredCropRefusesAShareOutsideZeroToOne) {
  EXPECT_THROW(CentredCrop(640, 480, 0.0), InternalError);
  EXPECT_THROW(CentredCrop(640, 480, 1.0), InternalError);
  EXPECT_THROW(CentredCrop(0, 480, 0.5), InternalError);
}

TEST(ZoomCrop, BoxesMoveIntoTheFrameAndThoseAtTheCropsEdgeAreDropped) {
  const CropRect c = CentredCrop(640, 480, 0.5);
  std::vector<QueryOutput> boxes = {
      {Box{10, 20, 30, 60}, 0.8, {1.0f}},    // inside
      {Box{0, 20, 30, 60}, 0.9, {2.0f}},     // at the left edge
      {Box{300, 20, 20, 60}, 0.9, {3.0f}},   // right edge at 320
      {Box{10, 179, 30, 60}, 0.9, {4.0f}},   // bottom 239: within 2 px of 240
      {Box{200, 2, 30, 100}, 0.7, {5.0f}}};  // top exactly 2 px in: kept
  const std::vector<QueryOutput> kept = CropBoxesInFrame(boxes, c, 2.0);
  ASSERT_EQ(kept.size(), 2u);
  EXPECT_DOUBLE_EQ(kept[0].box.left, 170.0);
  EXPECT_DOUBLE_EQ(kept[0].box.top, 140.0);
  EXPECT_DOUBLE_EQ(kept[0].box.width, 30.0);
  EXPECT_DOUBLE_EQ(kept[0].score, 0.8);
  EXPECT_EQ(kept[0].embedding, std::vector<float>{1.0f});
  EXPECT_DOUBLE_EQ(kept[1].box.left, 360.0);
  EXPECT_DOUBLE_EQ(kept[1].box.top, 122.0);
}

TEST(ZoomCrop, BoxesAtOrBelowTheCropsOwnScoreThresholdAreDropped) {
  const CropRect c = CentredCrop(640, 480, 0.5);
  std::vector<QueryOutput> boxes = {{Box{10, 20, 30, 60}, 0.5, {1.0f}},   // above
                                    {Box{50, 20, 30, 60}, 0.45, {2.0f}},  // at the threshold
                                    {Box{90, 20, 30, 60}, 0.3, {3.0f}}};  // below
  const std::vector<QueryOutput> kept = CropBoxesInFrame(boxes, c, 2.0, 0.45);
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_DOUBLE_EQ(kept[0].score, 0.5);
  EXPECT_EQ(CropBoxesInFrame(boxes, c, 2.0).size(), 3u);  // 0: every score kept
}

}  // namespace
}  // namespace ldt::tracker::ldtrack
