#include "sim/dataset/mot_sequence_writer.h"

#include <cstdio>
#include <fstream>
#include <sstream>

#include <opencv2/imgcodecs.hpp>

#include "common/atomic_file.h"
#include "common/error.h"
#include "motchallenge/mot_writer.h"
#include "motchallenge/seqinfo.h"
#include "motchallenge/sequence_folders.h"

namespace ldt::sim {
namespace fs = std::filesystem;
namespace {

std::string FrameName(int frame) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%06d.jpg", frame);
  return buf;
}

std::string Fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), format, v);
  return buf;
}

}  // namespace

std::string AppearanceColumns(const ImageAppearance& a) {
  // grey levels; zeros when the person has no visible pixels
  return Fmt("%.2f", a.luminance) + "," + Fmt("%.2f", a.background_luminance) + "," +
         Fmt("%.2f", a.contrast) + "," + Fmt("%.3f", a.noise);
}

namespace {

bool IsDistractor(const PersonTruth& p, const GtRules& rules) {
  return mot::GroundTruthClass(p.visibility, rules.min_visibility) == mot::kDistractorClass;
}

}  // namespace

MotSequenceWriter::MotSequenceWriter(fs::path dir, SequenceInfo info, GtRules rules)
    : dir_(std::move(dir)), info_(std::move(info)), rules_(rules) {
  fs::create_directories(dir_ / "img1");
  fs::create_directories(dir_ / "gt");
}

bool MotSequenceWriter::IsFinished(const fs::path& dir) {
  return fs::exists(mot::SeqInfoPath(dir));
}

int MotSequenceWriter::Resume(int max_frames) {
  records_.clear();
  std::ifstream in(dir_ / ".progress.jsonl");
  std::string line;
  while (static_cast<int>(records_.size()) < max_frames && std::getline(in, line)) {
    FrameRecord r;
    try {
      r = FrameRecordFromJson(nlohmann::json::parse(line));
    } catch (const std::exception&) {
      break;  // a torn last line: stop here
    }
    if (r.frame != static_cast<int>(records_.size()) + 1) break;
    if (!fs::exists(dir_ / "img1" / FrameName(r.frame))) break;
    records_.push_back(std::move(r));
  }
  // rewrite the log with the entries kept, so appends continue cleanly
  std::string kept;
  for (const auto& r : records_) kept += ToJson(r).dump() + "\n";
  WriteFileAtomic(dir_ / ".progress.jsonl", kept);
  return static_cast<int>(records_.size());
}

void MotSequenceWriter::WriteFrame(const cv::Mat& bgr, const FrameRecord& record) {
  LDT_CHECK(record.frame == static_cast<int>(records_.size()) + 1,
            "frames must be written in order; expected " << records_.size() + 1 << ", got "
                                                         << record.frame);
  std::vector<unsigned char> jpeg;
  cv::imencode(".jpg", bgr, jpeg, {cv::IMWRITE_JPEG_QUALITY, rules_.jpeg_quality});
  WriteFileAtomic(dir_ / "img1" / FrameName(record.frame), jpeg);
  // the progress entry follows the image: an entry always has its image
  std::ofstream log(dir_ / ".progress.jsonl", std::ios::app);
  log << ToJson(record).dump() << "\n";
  log.flush();
  if (!log) throw InputError((dir_ / ".progress.jsonl").string() + ": write failed (disk full?)");
  records_.push_back(record);
}

std::string MotSequenceWriter::GtText(const std::vector<FrameRecord>& records,
                                      const GtRules& rules) {
  std::string gt;
  for (const auto& r : records) {
    for (const auto& p : r.people) {
      mot::AppendGroundTruthRow(
          &gt, r.frame, p.id,
          tracker::Box{p.full_box.x1, p.full_box.y1, p.full_box.Width(), p.full_box.Height()},
          mot::GroundTruthClass(p.visibility, rules.min_visibility), p.visibility);
    }
  }
  return gt;
}

void MotSequenceWriter::Finish() {
  LDT_CHECK(static_cast<int>(records_.size()) == info_.length,
            "sequence " << info_.name << " has " << records_.size() << " of " << info_.length
                        << " frames");
  WriteFileAtomic(mot::GroundTruthPath(dir_), GtText(records_, rules_));

  // breakdown attributes (first columns as the evaluator reads them)
  std::ostringstream extra;
  extra << "frame,id,visibility,occluder,lighting,pose,distance,visible_left,visible_top,"
           "visible_width,visible_height,visible_pixels,occluder_id,occluded_by_person,"
           "occluded_by_scene,truncated,class,luminance,background_luminance,contrast,noise\n";
  std::ostringstream camera;
  camera << "frame,time,fx,fy,cx,cy,x,y,z,qw,qx,qy,qz\n";
  nlohmann::json images = nlohmann::json::array(), annotations = nlohmann::json::array();
  int annotation_id = 1;
  for (const auto& r : records_) {
    camera << r.frame << "," << Fmt("%.6f", r.time_s) << "," << Fmt("%.4f", r.fx) << ","
           << Fmt("%.4f", r.fy) << "," << Fmt("%.4f", r.cx) << "," << Fmt("%.4f", r.cy);
    for (double v : r.cam_pos) camera << "," << Fmt("%.6f", v);
    for (double v : r.cam_quat_wxyz) camera << "," << Fmt("%.6f", v);
    camera << "\n";
    images.push_back({{"id", r.frame},
                      {"file_name", "img1/" + FrameName(r.frame)},
                      {"frame_id", r.frame},
                      {"width", info_.width},
                      {"height", info_.height},
                      {"lighting", r.lighting}});
    for (const auto& p : r.people) {
      const bool distractor = IsDistractor(p, rules_);
      extra << r.frame << "," << p.id << "," << Fmt("%.4f", p.visibility) << ","
            << OccluderName(p.occluder) << "," << Fmt("%.4f", r.lighting) << ","
            << PoseStateName(p.pose) << "," << Fmt("%.3f", p.distance_m) << ","
            << Fmt("%.0f", p.visible_box.x1) << "," << Fmt("%.0f", p.visible_box.y1) << ","
            << Fmt("%.0f", p.visible_box.Width()) << "," << Fmt("%.0f", p.visible_box.Height())
            << "," << p.visible_pixels << "," << p.occluder_person << ","
            << Fmt("%.4f", p.occluded_by_person) << "," << Fmt("%.4f", p.occluded_by_scene) << ","
            << Fmt("%.4f", p.truncated) << "," << (distractor ? 8 : 1) << ","
            << AppearanceColumns(p.appearance) << "\n";
      annotations.push_back(
          {{"id", annotation_id++},
           {"image_id", r.frame},
           {"category_id", 1},
           {"track_id", p.id},
           {"bbox", {p.full_box.x1, p.full_box.y1, p.full_box.Width(), p.full_box.Height()}},
           {"visible_bbox",
            {p.visible_box.x1, p.visible_box.y1, p.visible_box.Width(), p.visible_box.Height()}},
           {"area", p.full_box.Width() * p.full_box.Height()},
           {"iscrowd", 0},
           {"ignore", distractor ? 1 : 0},
           {"visibility", p.visibility}});
    }
  }
  WriteFileAtomic(dir_ / "gt" / "extra.csv", extra.str());
  WriteFileAtomic(dir_ / "gt" / "camera.csv", camera.str());
  const nlohmann::json coco = {
      {"info", {{"description", "LDTrack test bed sequence " + info_.name}}},
      {"images", images},
      {"annotations", annotations},
      {"categories", {{{"id", 1}, {"name", "person"}}}}};
  WriteFileAtomic(dir_ / "annotations.coco.json", coco.dump());

  mot::SeqInfo ini;
  ini.name = info_.name;
  ini.frame_rate = info_.frame_rate;
  ini.seq_length = info_.length;
  ini.image_width = info_.width;
  ini.image_height = info_.height;
  WriteFileAtomic(mot::SeqInfoPath(dir_), mot::FormatSeqInfo(ini));
}

void MotSequenceWriter::RemoveProgressLog() {
  std::error_code ec;
  fs::remove(dir_ / ".progress.jsonl", ec);
}

}  // namespace ldt::sim
