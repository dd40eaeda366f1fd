// Save / load give identical outputs; LdTracker is deterministic for a seed; file errors; warm
// start from weights of another config.
#include <gtest/gtest.h>

#include <torch/torch.h>

#include <algorithm>
#include <filesystem>

#include <opencv2/imgproc.hpp>

#include "common/atomic_file.h"
#include "common/error.h"
#include "tracker/ldtrack/ld_tracker.h"
#include "tracker/ldtrack/trainer.h"
#include "tracker/ldtrack/training_run.h"
#include "tracker/ldtrack/weights.h"

namespace ldt::tracker::ldtrack {
namespace {
namespace fs = std::filesystem;

cv::Mat TestImage(int shift) {
  cv::Mat img(96, 128, CV_8UC3, cv::Scalar(30, 30, 30));
  cv::rectangle(img, cv::Rect(20 + shift, 20, 20, 50), cv::Scalar(220, 200, 180), cv::FILLED);
  cv::rectangle(img, cv::Rect(80 - shift, 30, 18, 45), cv::Scalar(180, 220, 200), cv::FILLED);
  return img;
}

LdTrackConfig TinyConfig() {
  LdTrackConfig c = LdTrackConfig::Profile("tiny");
  c.tracking.sigma_cls = 0.005;  // an untrained network scores about 0.01 (focal prior)
  return c;
}

TEST(LdTrackWeights, SaveAndLoadGiveIdenticalOutputs) {
  const fs::path dir = fs::temp_directory_path() / ("ldtrack_w_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const LdTrackConfig c = TinyConfig();
  torch::manual_seed(7);
  LdTrackNet net(c.model);
  net->eval();
  SaveWeights(net, c, dir / "tiny.pt");
  EXPECT_TRUE(fs::exists(dir / "tiny.json"));
  LoadedModel loaded = LoadWeights(dir / "tiny.pt", torch::kCPU);
  EXPECT_EQ(loaded.config.model.profile, "tiny");
  EXPECT_DOUBLE_EQ(loaded.config.tracking.sigma_cls, 0.005);
  const cv::Mat img = TestImage(0);
  std::mt19937_64 r1(3), r2(3);
  auto input = net->Preprocess(img, torch::kCPU);
  FramePrediction a = net->Infer(input, net->NoTracks(torch::kCPU), r1);
  FramePrediction b = loaded.net->Infer(input, loaded.net->NoTracks(torch::kCPU), r2);
  EXPECT_TRUE(torch::equal(a.boxes, b.boxes));
  EXPECT_TRUE(torch::equal(a.box_scores, b.box_scores));
  EXPECT_TRUE(torch::equal(a.box_embeddings, b.box_embeddings));
  // the tracker built from the file gives the same tracks as the one built from the network
  LdTracker from_file(dir / "tiny.pt", torch::kCPU, 11);
  LdTracker from_net(net, c, torch::kCPU, 11);
  for (int f = 0; f < 3; ++f) {
    const cv::Mat frame = TestImage(2 * f);
    FrameInput in{&frame, {}, f};
    const auto ta = from_file.Update(in), tb = from_net.Update(in);
    ASSERT_EQ(ta.size(), tb.size());
    for (size_t i = 0; i < ta.size(); ++i) {
      EXPECT_EQ(ta[i].id, tb[i].id);
      EXPECT_DOUBLE_EQ(ta[i].box.left, tb[i].box.left);
    }
  }
  fs::remove_all(dir);
}

TEST(LdTrackWeights, MissingFilesNameThePath) {
  try {
    LoadWeights("/nonexistent/model.pt", torch::kCPU);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/model.pt: LDTrack weights file not found");
  }
}

// issue 13, unclear messages: an empty .pt said "weights do not fit ...: istream reader failed"
TEST(LdTrackWeights, AnEmptyWeightsFileIsNamedAsEmpty) {
  const fs::path dir = fs::temp_directory_path() / ("ldtrack_empty_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const LdTrackConfig c = TinyConfig();
  LdTrackNet net(c.model);
  SaveWeights(net, c, dir / "w.pt");
  WriteFileAtomic(dir / "w.pt", std::string());
  try {
    LoadWeights(dir / "w.pt", torch::kCPU);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              (dir / "w.pt").string() + ": an empty file (0 bytes), not LDTrack weights");
  }
  fs::remove_all(dir);
}

// issue 13, case 7: a JSON that does not fit its .pt loaded (Module::load takes the file's shapes)
// and failed deep in LibTorch; absurd sizes tried to allocate tens of GB
TEST(LdTrackWeights, JsonThatDoesNotFitThePtIsRefusedNamingTheTensor) {
  const fs::path dir = fs::temp_directory_path() / ("ldtrack_fit_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const LdTrackConfig c = TinyConfig();
  torch::manual_seed(0);
  LdTrackNet net(c.model);
  SaveWeights(net, c, dir / "w.pt");
  EXPECT_NO_THROW(LoadWeights(dir / "w.pt", torch::kCPU));
  const auto load_error = [&](const std::string& key, const nlohmann::json& value) {
    nlohmann::json j = nlohmann::json::parse(ReadFile(dir / "w.json"));
    j["model"][key] = value;
    WriteFileAtomic(dir / "w2.json", j.dump(2));
    fs::copy_file(dir / "w.pt", dir / "w2.pt", fs::copy_options::overwrite_existing);
    try {
      LoadWeights(dir / "w2.pt", torch::kCPU);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("loaded");
  };
  for (const auto& [key, value] : std::vector<std::pair<std::string, int>>{
           {"num_points", 3}, {"num_heads", 8}, {"hidden_dim", 64}}) {
    const std::string message = load_error(key, value);
    SCOPED_TRACE(key + ": " + message);
    EXPECT_EQ(message.rfind((dir / "w2.pt").string() + ": ", 0), 0u);
    EXPECT_NE(message.find("w2.json"), std::string::npos);
    EXPECT_EQ(message.find("Exception raised from"), std::string::npos);  // no C++ backtrace
  }
  EXPECT_EQ(load_error("num_boxes", 2000000000),
            (dir / "w2.json").string() +
                ": ldtrack config: model.num_boxes: must be in [1, 5000], got 2000000000");
  EXPECT_EQ(load_error("input_width", 100000),
            (dir / "w2.json").string() +
                ": ldtrack config: model.input_width: must be in [32, 4096], got 100000");
  fs::remove_all(dir);
}

TEST(LdTrackWeights, AverageIsTheElementwiseMeanOfSameConfigFiles) {
  const fs::path dir = fs::temp_directory_path() / ("ldtrack_avg_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const LdTrackConfig c = TinyConfig();
  torch::manual_seed(1);
  LdTrackNet a(c.model);
  torch::manual_seed(2);
  LdTrackNet b(c.model);
  SaveWeights(a, c, dir / "a.pt");
  SaveWeights(b, c, dir / "b.pt");
  AverageWeights({dir / "a.pt", dir / "b.pt"}, dir / "mean.pt");
  LoadedModel mean = LoadWeights(dir / "mean.pt", torch::kCPU);
  EXPECT_DOUBLE_EQ(mean.config.tracking.sigma_cls, c.tracking.sigma_cls);
  auto pa = a->named_parameters(), pb = b->named_parameters(), pm = mean.net->named_parameters();
  ASSERT_EQ(pa.size(), pm.size());
  for (const auto& item : pm) {
    const torch::Tensor expected = (pa[item.key()] + pb[item.key()]) / 2;
    EXPECT_TRUE(torch::allclose(item.value(), expected, 1e-6, 1e-7)) << item.key();
  }
  // another model config is refused, naming the file; one input is refused
  LdTrackConfig wider = c;
  wider.model.hidden_dim *= 2;
  LdTrackNet w(wider.model);
  SaveWeights(w, wider, dir / "wider.pt");
  try {
    AverageWeights({dir / "a.pt", dir / "wider.pt"}, dir / "bad.pt");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("wider.pt: trained with another model config"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("hidden_dim"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir / "bad.pt"));
  EXPECT_THROW(AverageWeights({dir / "a.pt"}, dir / "one.pt"), InputError);
  // the box-query counts shape no tensor: another N_bx averages, the first file's config is kept
  LdTrackConfig more_boxes = c;
  more_boxes.model.num_boxes = c.model.num_boxes * 2;
  more_boxes.model.inference_boxes = c.model.num_boxes * 3;
  SaveWeights(b, more_boxes, dir / "b_more_boxes.pt");
  AverageWeights({dir / "a.pt", dir / "b_more_boxes.pt"}, dir / "mean_boxes.pt");
  LoadedModel mean_boxes = LoadWeights(dir / "mean_boxes.pt", torch::kCPU);
  EXPECT_EQ(mean_boxes.config.model.num_boxes, c.model.num_boxes);
  EXPECT_EQ(mean_boxes.config.model.inference_boxes, c.model.inference_boxes);
  for (const auto& item : mean_boxes.net->named_parameters()) {
    const torch::Tensor expected = (pa[item.key()] + pb[item.key()]) / 2;
    EXPECT_TRUE(torch::allclose(item.value(), expected, 1e-6, 1e-7)) << item.key();
  }
  fs::remove_all(dir);
}

// a float16 file loads as float32 parameters equal to the rounded originals (a plain Module::load
// would copy its bytes into float32 parameters unconverted); the network that was saved keeps its
// float32 values; a mixed-precision file is refused, naming the tensors
TEST(LdTrackWeights, Float16FilesLoadAsTheRoundedFloat32Weights) {
  const fs::path dir = fs::temp_directory_path() / ("ldtrack_half_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const LdTrackConfig c = TinyConfig();
  torch::manual_seed(5);
  LdTrackNet net(c.model);
  auto before = net->named_parameters();
  const torch::Tensor probe = before[before.keys().front()].clone();
  SaveWeights(net, c, dir / "full.pt");
  SaveWeights(net, c, dir / "half.pt", WeightsPrecision::kFloat16);
  EXPECT_TRUE(torch::equal(net->named_parameters()[before.keys().front()], probe));
  // (the tiny profile's file is mostly archive overhead; the small profile's halves, 20.9 -> 10.5
  // MB, see the model card)
  LoadedModel half = LoadWeights(dir / "half.pt", torch::kCPU);
  size_t compared = 0, changed_by_rounding = 0;
  for (const auto& item : half.net->named_parameters()) {
    EXPECT_EQ(item.value().scalar_type(), torch::kFloat) << item.key();
    const torch::Tensor rounded = before[item.key()].to(torch::kHalf).to(torch::kFloat);
    EXPECT_TRUE(torch::equal(item.value(), rounded)) << item.key();
    if (!torch::equal(item.value(), before[item.key()])) ++changed_by_rounding;
    ++compared;
  }
  EXPECT_EQ(compared, before.size());
  // the file holds the rounded values (norm weights 1 and zero biases round to themselves)
  EXPECT_GT(changed_by_rounding, compared / 4);
  // converting back and forth: float16 -> float32 file keeps the rounded values exactly
  ConvertWeights(dir / "half.pt", dir / "back.pt", WeightsPrecision::kFloat32);
  LoadedModel back = LoadWeights(dir / "back.pt", torch::kCPU);
  for (const auto& item : back.net->named_parameters())
    EXPECT_TRUE(torch::equal(item.value(), half.net->named_parameters()[item.key()])) << item.key();
  // a file with one tensor in float16 and the rest in float32
  LdTrackNet mixed(c.model);
  {
    torch::NoGradGuard no_grad;
    auto p = mixed->named_parameters();
    p[p.keys().back()].set_data(p[p.keys().back()].to(torch::kHalf));
  }
  WriteFileAtomic(dir / "mixed.pt", ModuleToBytes(*mixed));
  fs::copy_file(dir / "full.json", dir / "mixed.json");
  try {
    LoadWeights(dir / "mixed.pt", torch::kCPU);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("mixed.pt: mixed precision"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(WeightsPrecisionFromText("float16"), WeightsPrecision::kFloat16);
  EXPECT_THROW(WeightsPrecisionFromText("fp16"), InputError);
  fs::remove_all(dir);
}

TEST(LdTracker, SameFramesAndSeedGiveTheSameTracks) {
  const LdTrackConfig c = TinyConfig();
  torch::manual_seed(1);
  LdTrackNet net(c.model);
  auto run = [&](uint64_t seed) {
    LdTracker tracker(net, c, torch::kCPU, seed);
    std::vector<std::vector<Track>> all;
    for (int f = 0; f < 3; ++f) {
      const cv::Mat frame = TestImage(3 * f);
      all.push_back(tracker.Update(FrameInput{&frame, {}, f}));
    }
    return all;
  };
  const auto a = run(4), b = run(4), other = run(5);
  ASSERT_EQ(a.size(), b.size());
  bool any_difference = false;
  for (size_t f = 0; f < a.size(); ++f) {
    ASSERT_EQ(a[f].size(), b[f].size());
    ASSERT_FALSE(a[f].empty());
    for (size_t i = 0; i < a[f].size(); ++i) {
      EXPECT_EQ(a[f][i].id, b[f][i].id);
      EXPECT_DOUBLE_EQ(a[f][i].box.left, b[f][i].box.left);
      EXPECT_DOUBLE_EQ(a[f][i].score, b[f][i].score);
    }
    if (other[f].size() != a[f].size() || other[f][0].box.left != a[f][0].box.left)
      any_difference = true;
  }
  EXPECT_TRUE(any_difference) << "another seed should draw other box queries";
  // Reset restarts ids and the noise
  LdTracker tracker(net, c, torch::kCPU, 4);
  const cv::Mat frame = TestImage(0);
  const auto first = tracker.Update(FrameInput{&frame, {}, 0});
  tracker.Reset();
  const auto again = tracker.Update(FrameInput{&frame, {}, 0});
  ASSERT_EQ(first.size(), again.size());
  EXPECT_EQ(again[0].id, 1);
  EXPECT_DOUBLE_EQ(first[0].box.left, again[0].box.left);
}

TEST(LdTracker, DetectReturnsScoredBoxesAndNeedsNoTracks) {
  const LdTrackConfig c = TinyConfig();
  torch::manual_seed(2);
  LdTracker tracker(LdTrackNet(c.model), c, torch::kCPU, 1);
  const cv::Mat frame = TestImage(0);
  const auto dets = tracker.Detect(frame);
  ASSERT_FALSE(dets.empty());
  for (size_t i = 1; i < dets.size(); ++i) EXPECT_GE(dets[i - 1].score, dets[i].score);
  for (const Detection& d : dets) {
    EXPECT_GT(d.score, c.tracking.sigma_cls);
    EXPECT_GE(d.box.left, -1e-6);
    EXPECT_LE(d.box.Right(), 128 + 1e-6);
  }
  EXPECT_TRUE(tracker.Manager().Queries().empty());
  // the raw outputs say how many frame px one px of the network's input is (match_min_px's unit)
  EXPECT_DOUBLE_EQ(tracker.Infer(frame, {}).input_px,
                   static_cast<double>(frame.cols) / c.model.input_width);
  FrameInput no_image;
  try {
    tracker.Update(no_image);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "ldtrack tracker: frame 0 has no image (LDTrack tracks from RGB images)");
  }
}

// tracking.zoom_crop adds the boxes of a pass over the frame's centre to the frame's own: the
// first pass draws the same noise, so every box of the plain detector is there, and each added box
// lies inside the crop, clear of its edges
TEST(LdTracker, ZoomCropAddsBoxesFromInsideTheCentredCrop) {
  LdTrackConfig c = TinyConfig();
  c.tracking.detect_nms_iou = 1.0;  // only identical boxes suppress each other
  torch::manual_seed(3);
  LdTrackNet net(c.model);
  LdTrackConfig zoomed = c;
  zoomed.tracking.zoom_crop = 0.5;
  LdTracker plain(net, c, torch::kCPU, 1), zoom(net, zoomed, torch::kCPU, 1);
  const cv::Mat frame = TestImage(0);  // 128 x 96: the crop is [32, 96) x [24, 72)
  const auto a = plain.Detect(frame), b = zoom.Detect(frame);
  ASSERT_FALSE(a.empty());
  size_t found = 0, added = 0;
  for (const Detection& d : b) {
    const bool plain_box = std::any_of(a.begin(), a.end(), [&](const Detection& p) {
      return p.box.left == d.box.left && p.box.top == d.box.top && p.score == d.score;
    });
    if (plain_box) {
      ++found;
      continue;
    }
    ++added;
    EXPECT_GE(d.box.left, 32 + 2 - 1e-6);
    EXPECT_GE(d.box.top, 24 + 2 - 1e-6);
    EXPECT_LE(d.box.Right(), 96 - 2 + 1e-6);
    EXPECT_LE(d.box.Bottom(), 72 - 2 + 1e-6);
  }
  EXPECT_EQ(found, a.size());
  EXPECT_GT(added, 0u);
  // tracking with it runs from the images; an encoded frame holds no crop and is refused
  const auto tracks = zoom.Update(FrameInput{&frame, {}, 0});
  EXPECT_FALSE(tracks.empty());
  EXPECT_THROW(zoom.UpdateFromMemory(zoom.Encode(frame), frame.cols, frame.rows), InputError);
}

// Two tracks lists are equal: ids, boxes and scores.
void ExpectSameTracks(const std::vector<Track>& a, const std::vector<Track>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].id, b[i].id);
    EXPECT_EQ(a[i].box.left, b[i].box.left);
    EXPECT_EQ(a[i].box.top, b[i].box.top);
    EXPECT_EQ(a[i].score, b[i].score);
  }
}

// tracking.support_iou runs a detection pass beside the tracking pass, from the same encoding
// (with support_every 2, in the even frames only): tracking from images and from encoded frames
// gives the same tracks
TEST(LdTracker, SupportPassTracksTheSameFromImagesAndFromEncodings) {
  for (const int every : {1, 2}) {
    LdTrackConfig c = TinyConfig();
    c.tracking.support_iou = 0.5;
    c.tracking.support_frames = 2;
    c.tracking.support_every = every;
    torch::manual_seed(3);
    LdTrackNet net(c.model);
    LdTracker a(net, c, torch::kCPU, 1), b(net, c, torch::kCPU, 1);
    EXPECT_TRUE(b.SupportsFrame(0));
    EXPECT_EQ(b.SupportsFrame(1), every == 1);
    for (int f = 0; f < 4; ++f) {
      const cv::Mat frame = TestImage(f);
      ExpectSameTracks(a.Update(FrameInput{&frame, {}, f}),
                       b.UpdateFromMemory(b.Encode(frame), frame.cols, frame.rows, f));
    }
  }
}

// tracking.zoom_crop from encodings: the frame's and its crop's (EncodeZoomedCrop, in the frames
// that are zoomed) give the same tracks as Update on the images; a zoomed frame without its crop's
// encoding is refused before any state changes
TEST(LdTracker, ZoomCropTracksTheSameFromImagesAndFromEncodings) {
  LdTrackConfig c = TinyConfig();
  c.tracking.zoom_crop = 0.5;
  c.tracking.zoom_every = 2;
  c.tracking.support_iou = 0.5;
  torch::manual_seed(3);
  LdTrackNet net(c.model);
  LdTracker a(net, c, torch::kCPU, 1), b(net, c, torch::kCPU, 1);
  EXPECT_TRUE(b.ZoomsFrame(0));
  EXPECT_FALSE(b.ZoomsFrame(1));
  size_t tracks = 0;
  for (int f = 0; f < 4; ++f) {
    const cv::Mat frame = TestImage(f);
    const Memory crop = b.EncodeZoomedCrop(frame);
    EXPECT_THROW(b.UpdateFromMemory(b.Encode(frame), frame.cols, frame.rows, 0), InputError);
    const auto from_images = a.Update(FrameInput{&frame, {}, f});
    tracks += from_images.size();
    ExpectSameTracks(from_images, b.UpdateFromMemory(b.Encode(frame), frame.cols, frame.rows, f,
                                                     b.ZoomsFrame(f) ? &crop : nullptr));
  }
  EXPECT_GT(tracks, 0u);
}

// tracking.motion_compensation from encodings and prepared motion frames gives the same tracks as
// Update on the images (so ldtrack tune scores what ldtrack run tracks), a frame without its
// motion frame is refused, and on a textured scene that the camera pans across, the compensation
// changes where the tracks' queries look
TEST(LdTracker, MotionCompensationTracksTheSameFromImagesAndFromEncodings) {
  LdTrackConfig c = TinyConfig();
  c.tracking.motion_compensation = 1;
  LdTrackConfig off = c;
  off.tracking.motion_compensation = 0;
  torch::manual_seed(3);
  LdTrackNet net(c.model);
  LdTracker a(net, c, torch::kCPU, 1), b(net, c, torch::kCPU, 1), plain(net, off, torch::kCPU, 1);
  cv::Mat noise(24, 32, CV_8UC3);
  cv::RNG rng(5);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 255);
  cv::Mat scene;
  cv::resize(noise, scene, cv::Size(256, 96), 0, 0, cv::INTER_NEAREST);
  cv::GaussianBlur(scene, scene, cv::Size(5, 5), 1.5);
  size_t tracks = 0, moved = 0;
  for (int f = 0; f < 4; ++f) {
    const cv::Mat frame = scene(cv::Rect(8 * f, 0, 128, 96)).clone();  // the camera pans 8 px
    EXPECT_THROW(b.UpdateFromMemory(b.Encode(frame), frame.cols, frame.rows, f), InputError);
    const MotionFrame motion = b.PrepareMotionFrame(frame);
    const auto from_images = a.Update(FrameInput{&frame, {}, f});
    tracks += from_images.size();
    ExpectSameTracks(from_images, b.UpdateFromMemory(b.Encode(frame), frame.cols, frame.rows, f,
                                                     nullptr, &motion));
    const auto without = plain.Update(FrameInput{&frame, {}, f});
    for (size_t i = 0; i < std::min(without.size(), from_images.size()); ++i)
      moved += without[i].box.left != from_images[i].box.left;
  }
  EXPECT_GT(tracks, 0u);
  EXPECT_GT(moved, 0u);
}

// tracking.zoom_every skips the crop in frames whose index is no multiple of it, and
// tracking.zoom_sigma drops the crop's boxes at or below it: with every box dropped, the zoomed
// tracker detects what the plain one does
TEST(LdTracker, ZoomEveryAndZoomSigmaLimitTheCropsBoxes) {
  LdTrackConfig c = TinyConfig();
  c.tracking.detect_nms_iou = 1.0;
  torch::manual_seed(3);
  LdTrackNet net(c.model);
  LdTrackConfig every1 = c, every2 = c, strict = c;
  every1.tracking.zoom_crop = every2.tracking.zoom_crop = strict.tracking.zoom_crop = 0.5;
  every2.tracking.zoom_every = 2;
  strict.tracking.zoom_sigma = 0.999;
  const cv::Mat frame = TestImage(0);
  for (int index : {1, 2}) {  // each on fresh trackers: frame `index` is the first they see
    LdTracker plain(net, c, torch::kCPU, 1), a(net, every1, torch::kCPU, 1),
        b(net, every2, torch::kCPU, 1);
    const auto zoomed = a.Update(FrameInput{&frame, {}, index});
    const auto skipped = b.Update(FrameInput{&frame, {}, index});
    if (index == 1) {
      const auto unzoomed = plain.Update(FrameInput{&frame, {}, index});
      EXPECT_GT(zoomed.size(), unzoomed.size());  // so skipping the crop shows
      ExpectSameTracks(skipped, unzoomed);
    }
    if (index == 2) ExpectSameTracks(skipped, zoomed);
  }
  LdTracker plain(net, c, torch::kCPU, 1), zoom(net, every1, torch::kCPU, 1),
      none(net, strict, torch::kCPU, 1);
  const auto a = plain.Detect(frame), b = none.Detect(frame);
  EXPECT_GT(zoom.Detect(frame).size(), a.size());  // the crop adds boxes, unless all are dropped
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].box.left, b[i].box.left);
}

}  // namespace
}  // namespace ldt::tracker::ldtrack

namespace ldt::tracker::ldtrack {
namespace {

TEST(LdTrackWarmStart, CopiesTensorsOfMatchingNameAndShapeOnly) {
  const fs::path dir = fs::temp_directory_path() / ("ldtrack_warm_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  LdTrackConfig one_level = TinyConfig();
  one_level.model.feature_levels = 1;
  torch::manual_seed(5);
  LdTrackNet source(one_level.model);
  SaveWeights(source, one_level, dir / "one.pt");

  // the same config: every tensor is copied and the networks agree
  Trainer same(one_level, torch::kCPU);
  const auto [copied_all, total_all] = same.InitFrom(dir / "one.pt");
  EXPECT_EQ(copied_all, total_all);
  for (const auto& p : source->named_parameters())
    EXPECT_TRUE(torch::equal(p.value(), same.Net()->named_parameters()[p.key()])) << p.key();

  // two feature levels: the backbone and decoder carry over, the level-shaped tensors start fresh
  LdTrackConfig two_levels = TinyConfig();
  Trainer other(two_levels, torch::kCPU);
  const auto [copied, total] = other.InitFrom(dir / "one.pt");
  EXPECT_GT(copied, total / 2);
  EXPECT_LT(copied, total);
  auto params = other.Net()->named_parameters();
  int backbone = 0;
  for (const auto& p : source->named_parameters()) {
    if (p.key().rfind("sfen.backbone.", 0) != 0) continue;
    ++backbone;
    EXPECT_TRUE(torch::equal(params[p.key()], p.value())) << p.key();
  }
  EXPECT_GT(backbone, 10);
  EXPECT_FALSE(params["sfen.level_embed"].sizes().equals(
      source->named_parameters()["sfen.level_embed"].sizes()));
  EXPECT_THROW(other.InitFrom(dir / "missing.pt"), InputError);
  fs::remove_all(dir);
}

// A small.json written before the training options were recorded (the committed one until
// 2026-12-16, kept in tests/data/ldtrack) loads unchanged: its inference and tracking values as in
// the file, the missing training options at defaults.
TEST(LdTrackWeights, OlderJsonLoadsWithItsValuesAndDefaultTrainingOptions) {
  const fs::path json_path =
      fs::path(LDTRACK_TEST_DATA_DIR) / "ldtrack" / "small_before_training_options.json";
  const nlohmann::json file = nlohmann::json::parse(ReadFile(json_path));
  EXPECT_FALSE(file["train"].contains("contrast_jitter")) << "the file is meant to stay as it was";
  const LdTrackConfig c = ConfigFromJson(file);
  const nlohmann::json back = ToJson(c);
  for (const auto& item : file["model"].items())
    EXPECT_EQ(back["model"][item.key()], item.value()) << item.key();
  EXPECT_EQ(back["model"]["encoded_levels"], 0) << "a file without the key encodes every level";
  for (const auto& item : file["tracking"].items())
    EXPECT_EQ(back["tracking"][item.key()], item.value()) << item.key();
  EXPECT_EQ(back["tracking"]["birth_frames"], 1) << "the birth rule the file predates: the paper's";
  EXPECT_EQ(back["tracking"]["sigma_birth"], 0.0);
  for (const auto& item : file["train"].items())
    EXPECT_EQ(back["train"][item.key()], item.value()) << item.key();
  EXPECT_EQ(c.model.inference_boxes, 200);
  EXPECT_DOUBLE_EQ(c.tracking.sigma_cls, 0.4);
  EXPECT_DOUBLE_EQ(c.tracking.sigma_iou, 0.5);
  EXPECT_EQ(c.train.lr_drop_step, 17600);
  const TrainConfig defaults;
  EXPECT_DOUBLE_EQ(c.train.contrast_jitter, defaults.contrast_jitter);
  EXPECT_EQ(c.train.aux_loss, defaults.aux_loss);
  EXPECT_EQ(c.train.horizontal_flip, defaults.horizontal_flip);
}

// The committed small.json loads with every value it holds.
TEST(LdTrackWeights, CommittedJsonLoadsWithEveryValueItHolds) {
  const nlohmann::json file = nlohmann::json::parse(ReadFile(ConfigPathFor(DefaultWeightsPath())));
  const nlohmann::json back = ToJson(ConfigFromJson(file));
  for (const char* section : {"model", "tracking", "train"}) {
    ASSERT_TRUE(file.contains(section)) << section;
    for (const auto& item : file[section].items())
      EXPECT_EQ(back[section][item.key()], item.value()) << section << "." << item.key();
  }
}

TEST(LdTrackConfigTest, HighNoiseFractionMustBeAShare) {
  LdTrackConfig c = TinyConfig();
  c.train.high_noise_fraction = 1.5;
  try {
    c.Validate();
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("train.high_noise_fraction"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace ldt::tracker::ldtrack
