#include "tracker/ldtrack/mot_data.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <tuple>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/error.h"
#include "motchallenge/mot_file.h"
#include "motchallenge/mot_writer.h"
#include "motchallenge/seqinfo.h"
#include "motchallenge/sequence_folders.h"
#include "tracker/ldtrack/image_input.h"

namespace ldt::tracker::ldtrack {
namespace fs = std::filesystem;

fs::path MotSequence::ImagePath(int frame) const {
  char name[32];
  std::snprintf(name, sizeof(name), "%06d", frame);
  return image_dir / (std::string(name) + image_ext);
}

MotSequence LoadMotSequence(const fs::path& folder) {
  MotSequence seq;
  const mot::SeqInfo info = mot::ReadSeqInfo(mot::SeqInfoPath(folder));
  seq.name = info.name.empty() ? folder.filename().string() : info.name;
  seq.image_dir = folder / info.image_dir;
  seq.image_ext = info.image_ext;
  seq.width = info.RequireWidth();
  seq.height = info.RequireHeight();
  seq.length = info.seq_length;
  // the persons to learn: class 1 rows with conf != 0 (distractors and ignored rows left out)
  const mot::MotFile gt =
      mot::ReadMotFile(mot::GroundTruthPath(folder), mot::MotFileKind::kGroundTruth);
  for (const mot::MotRow& row : gt.rows) {
    if (row.conf == 0.0 || row.object_class != mot::kPedestrianClass) continue;
    GtPerson p;
    p.id = static_cast<int>(row.id);
    p.box = row.box;
    p.visibility = row.visibility < 0 ? 1.0 : row.visibility;
    seq.frames[row.frame].push_back(p);
  }
  if (seq.length < 2) throw InputError(folder.string() + ": sequence has fewer than 2 frames");
  return seq;
}

std::vector<MotSequence> FindMotSequences(const std::vector<fs::path>& roots) {
  std::vector<MotSequence> out;
  for (const fs::path& root : roots) {
    for (const fs::path& dir : mot::FindSequenceFolders(root, {"gt/gt.txt"}))
      out.push_back(LoadMotSequence(dir));
  }
  return out;
}

TrainingFrame MakeTrainingFrame(const cv::Mat& bgr, const std::vector<GtPerson>& people,
                                const LdTrackConfig& config, bool flip, double brightness,
                                double contrast) {
  const ModelConfig& m = config.model;
  TrainingFrame frame;
  frame.image = ImageToInput(bgr, m.input_width, m.input_height,
                             ImageAugmentation{flip, brightness, contrast});
  std::vector<float> boxes;
  const double w = bgr.cols, h = bgr.rows;
  for (const GtPerson& p : people) {
    if (p.visibility < config.train.min_visibility) continue;
    double x1 = std::clamp(p.box.left / w, 0.0, 1.0), x2 = std::clamp(p.box.Right() / w, 0.0, 1.0);
    const double y1 = std::clamp(p.box.top / h, 0.0, 1.0),
                 y2 = std::clamp(p.box.Bottom() / h, 0.0, 1.0);
    if (x2 - x1 < 1e-3 || y2 - y1 < 1e-3) continue;
    if (flip) {
      const double nx1 = 1.0 - x2, nx2 = 1.0 - x1;
      x1 = nx1;
      x2 = nx2;
    }
    boxes.insert(boxes.end(), {static_cast<float>((x1 + x2) / 2), static_cast<float>((y1 + y2) / 2),
                               static_cast<float>(x2 - x1), static_cast<float>(y2 - y1)});
    frame.targets.ids.push_back(p.id);
  }
  frame.targets.boxes = torch::tensor(boxes).view({-1, 4});
  return frame;
}

std::pair<cv::Mat, std::vector<GtPerson>> CropToWindow(const cv::Mat& bgr,
                                                       const std::vector<GtPerson>& people,
                                                       const CropWindow& window) {
  const int w = std::clamp(static_cast<int>(std::lround(window.scale * bgr.cols)), 2, bgr.cols);
  const int h = std::clamp(static_cast<int>(std::lround(window.scale * bgr.rows)), 2, bgr.rows);
  const int x0 = std::clamp(static_cast<int>(std::lround(window.left * bgr.cols)), 0, bgr.cols - w);
  const int y0 = std::clamp(static_cast<int>(std::lround(window.top * bgr.rows)), 0, bgr.rows - h);
  std::vector<GtPerson> moved;
  moved.reserve(people.size());
  for (const GtPerson& p : people) {
    GtPerson q = p;
    q.box.left -= x0;
    q.box.top -= y0;
    q.visibility *= ShareInside(q.box, Box{0.0, 0.0, double(w), double(h)});
    moved.push_back(q);
  }
  return {bgr(cv::Rect(x0, y0, w, h)), std::move(moved)};
}

bool HasOverlappingPeople(const std::vector<GtPerson>& people, double min_visibility,
                          double min_iou) {
  for (size_t i = 0; i < people.size(); ++i) {
    if (people[i].visibility < min_visibility) continue;
    for (size_t j = 0; j < i; ++j) {
      if (people[j].visibility >= min_visibility && IoU(people[i].box, people[j].box) >= min_iou)
        return true;
    }
  }
  return false;
}

MotPairSource::MotPairSource(std::vector<MotSequence> sequences, const LdTrackConfig& config)
    : sequences_(std::move(sequences)), config_(config) {
  LDT_CHECK(!sequences_.empty(), "no sequences");
  for (const MotSequence& s : sequences_) total_frames_ += s.length;
  const TrainConfig& c = config_.train;
  if (c.overlap_weight <= 0.0) return;
  double sum = 0.0;
  for (size_t si = 0; si < sequences_.size(); ++si) {
    const MotSequence& seq = sequences_[si];
    for (int f = 2; f <= seq.length; ++f) {
      auto it = seq.frames.find(f);
      const bool overlap = it != seq.frames.end() &&
                           HasOverlappingPeople(it->second, c.min_visibility, c.overlap_iou);
      overlap_frames_ += overlap ? 1 : 0;
      sum += overlap ? 1.0 + c.overlap_weight : 1.0;
      weighted_frames_.emplace_back(si, f);
      cumulative_weight_.push_back(sum);
    }
  }
}

TrainingPair MotPairSource::Sample(std::mt19937_64& rng) {
  const TrainConfig& c = config_.train;
  size_t si = 0;
  int gap = 0, frame = 0;
  // a gap in [min_frame_gap, max_frame_gap], both capped at `before` (the frames that precede T)
  auto draw_gap = [&](int before) {
    const int max_gap = std::min(c.max_frame_gap, before);
    const int min_gap = std::min(c.min_frame_gap, max_gap);
    return std::uniform_int_distribution<int>(min_gap, max_gap)(rng);
  };
  if (cumulative_weight_.empty()) {
    // a sequence chosen proportionally to its length, then the gap, then frame T
    std::uniform_int_distribution<int64_t> pick(0, total_frames_ - 1);
    int64_t k = pick(rng);
    while (k >= sequences_[si].length) k -= sequences_[si++].length;
    gap = draw_gap(sequences_[si].length - 1);
    frame = std::uniform_int_distribution<int>(1 + gap, sequences_[si].length)(rng);
  } else {
    // frame T by its overlap weight, then a gap that fits before it
    const double x = std::uniform_real_distribution<double>(0.0, cumulative_weight_.back())(rng);
    const size_t k =
        std::min<size_t>(std::upper_bound(cumulative_weight_.begin(), cumulative_weight_.end(), x) -
                             cumulative_weight_.begin(),
                         cumulative_weight_.size() - 1);
    std::tie(si, frame) = weighted_frames_[k];
    gap = draw_gap(frame - 1);
  }
  const MotSequence& seq = sequences_[si];
  const bool flip = c.horizontal_flip && std::uniform_int_distribution<int>(0, 1)(rng) == 1;
  std::uniform_real_distribution<double> bright(1.0 - c.brightness_jitter,
                                                1.0 + c.brightness_jitter);
  std::uniform_real_distribution<double> contrast(1.0 - c.contrast_jitter, 1.0 + c.contrast_jitter);
  std::optional<CropWindow> crop;
  if (c.crop_prob > 0.0 && std::uniform_real_distribution<double>(0.0, 1.0)(rng) < c.crop_prob) {
    const double scale = std::uniform_real_distribution<double>(c.crop_min_scale, 1.0)(rng);
    std::uniform_real_distribution<double> place(0.0, 1.0 - scale);
    const double left = place(rng);
    crop = CropWindow{left, place(rng), scale};
  }
  auto load = [&](int f) {
    cv::Mat img = cv::imread(seq.ImagePath(f).string(), cv::IMREAD_COLOR);
    if (img.empty()) throw InputError(seq.ImagePath(f).string() + ": cannot read image");
    auto it = seq.frames.find(f);
    static const std::vector<GtPerson> kNone;
    const std::vector<GtPerson>& people = it == seq.frames.end() ? kNone : it->second;
    const double b = bright(rng), ct = contrast(rng);
    if (!crop) return MakeTrainingFrame(img, people, config_, flip, b, ct);
    auto [window, moved] = CropToWindow(img, people, *crop);
    return MakeTrainingFrame(window, moved, config_, flip, b, ct);
  };
  TrainingPair pair;
  pair.previous = load(frame - gap);
  pair.current = load(frame);
  return pair;
}

SyntheticPairSource::SyntheticPairSource(const LdTrackConfig& config) : config_(config) {}

TrainingPair SyntheticPairSource::Sample(std::mt19937_64& rng) {
  const int w = config_.model.input_width, h = config_.model.input_height;
  std::uniform_int_distribution<int> count(1, 4);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int n = count(rng);
  std::vector<GtPerson> prev, cur;
  for (int i = 0; i < n; ++i) {
    const double bw = (0.1 + 0.15 * u(rng)) * w, bh = (0.3 + 0.4 * u(rng)) * h;
    const double x = u(rng) * (w - bw), y = u(rng) * (h - bh);
    const double dx = (u(rng) - 0.5) * 0.08 * w, dy = (u(rng) - 0.5) * 0.04 * h;
    prev.push_back({i + 1, Box{x, y, bw, bh}, 1.0});
    cur.push_back({i + 1,
                   Box{std::clamp(x + dx, 0.0, w - bw), std::clamp(y + dy, 0.0, h - bh), bw, bh},
                   1.0});
  }
  auto render = [&](const std::vector<GtPerson>& people) {
    cv::Mat img(h, w, CV_8UC3, cv::Scalar(30, 30, 30));
    cv::Mat noise(h, w, CV_8UC3);
    cv::randu(noise, cv::Scalar::all(0), cv::Scalar::all(40));
    img += noise;
    for (const GtPerson& p : people) {
      const cv::Scalar colour(150 + 100 * u(rng), 150 + 100 * u(rng), 150 + 100 * u(rng));
      cv::rectangle(img,
                    cv::Rect(static_cast<int>(p.box.left), static_cast<int>(p.box.top),
                             static_cast<int>(p.box.width), static_cast<int>(p.box.height)),
                    colour, cv::FILLED);
    }
    return img;
  };
  cv::theRNG().state = rng();
  const double b = 1.0 + config_.train.brightness_jitter * (u(rng) - 0.5);
  TrainingPair pair;
  pair.previous = MakeTrainingFrame(render(prev), prev, config_, false, b, 1.0);
  pair.current = MakeTrainingFrame(render(cur), cur, config_, false, b, 1.0);
  return pair;
}

}  // namespace ldt::tracker::ldtrack
