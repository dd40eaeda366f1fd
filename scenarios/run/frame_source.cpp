#include "scenarios/run/frame_source.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/text.h"
#include "motchallenge/mot_file.h"
#include "motchallenge/mot_writer.h"
#include "motchallenge/seqinfo.h"
#include "motchallenge/sequence_folders.h"
#include "scenarios/generate/generate_dataset.h"
#include "scenarios/scenario/scenario_world.h"
#include "sim/dataset/mot_sequence_writer.h"

namespace ldt::scenarios {
namespace fs = std::filesystem;

namespace {

// ---------------------------------------------------------------------------------------------
// online: render the scenario, write ground truth with the dataset writer of `ldtrack generate`

class OnlineSource : public FrameSource {
 public:
  OnlineSource(const ScenarioSpec& spec, const fs::path& gt_root, bool keep_images)
      : spec_(spec), gt_root_(gt_root), keep_images_(keep_images) {
    simulation_ = MakeSimulation(spec_);
    for (const std::string& camera : spec_.cameras) {
      const robot::CameraSpec& cam = spec_.robot.Camera(camera);
      SequenceDesc d;
      d.name = SequenceName(spec_, camera);
      d.camera = camera;
      d.length = spec_.frames;
      d.fps = spec_.fps;
      d.width = cam.width;
      d.height = cam.height;
      sequences_.push_back(d);
      writers_.push_back(std::make_unique<sim::MotSequenceWriter>(
          gt_root_ / d.name, sim::SequenceInfo{d.name, d.fps, d.length, d.width, d.height},
          sim::GtRules{spec_.output.min_visibility, spec_.output.jpeg_quality}));
    }
  }

  const std::vector<SequenceDesc>& Sequences() const override { return sequences_; }
  std::string ScenarioName() const override { return spec_.name; }
  uint64_t Seed() const override { return spec_.seed; }
  std::string Description() const override { return "online"; }

  std::vector<SequenceFrame> Frame(int frame) override {
    simulation_->AdvanceTo(frame);
    const std::vector<sim::CameraFrame> cameras = simulation_->RenderCameras(true);
    LDT_CHECK(cameras.size() == sequences_.size(), "rendered " << cameras.size() << " cameras");
    std::vector<SequenceFrame> out(cameras.size());
    for (size_t c = 0; c < cameras.size(); ++c) {
      const sim::FrameRecord record =
          sim::MakeFrameRecord(frame, simulation_->time_s(), simulation_->lighting_level(),
                               cameras[c].view, cameras[c].people);
      writers_[c]->WriteFrame(cameras[c].images.bgr, record);
      SequenceFrame& f = out[c];
      f.image = cameras[c].images.bgr.clone();
      f.truth.frame_index = frame - 1;
      f.truth.camera = sequences_[c].camera;
      f.truth.image_width = sequences_[c].width;
      f.truth.image_height = sequences_[c].height;
      f.truth.lighting = std::clamp(mot::RoundAsWritten(record.lighting, 4), 0.0, 1.0);
      for (const sim::PersonTruth& p : record.people) {
        // values as gt.txt (%.2f boxes, %.4f visibility) and extra.csv (%.0f visible box) hold them
        tracker::GroundTruthObject o;
        o.id = p.id;
        o.full_box = {mot::RoundAsWritten(p.full_box.x1, 2), mot::RoundAsWritten(p.full_box.y1, 2),
                      mot::RoundAsWritten(p.full_box.Width(), 2),
                      mot::RoundAsWritten(p.full_box.Height(), 2)};
        o.visible_box = {mot::RoundAsWritten(p.visible_box.x1, 0),
                         mot::RoundAsWritten(p.visible_box.y1, 0),
                         mot::RoundAsWritten(p.visible_box.Width(), 0),
                         mot::RoundAsWritten(p.visible_box.Height(), 0)};
        o.visibility = mot::RoundAsWritten(p.visibility, 4);
        o.distance_m = mot::RoundAsWritten(p.distance_m, 3);
        // what the final image shows of the person, as extra.csv holds it (%.2f, noise %.3f)
        o.luminance = mot::RoundAsWritten(p.appearance.luminance, 2);
        o.background_luminance = mot::RoundAsWritten(p.appearance.background_luminance, 2);
        o.contrast = mot::RoundAsWritten(p.appearance.contrast, 2);
        o.noise = mot::RoundAsWritten(p.appearance.noise, 3);
        f.truth.objects.push_back(o);
        f.gt_class.push_back(mot::GroundTruthClass(p.visibility, spec_.output.min_visibility));
      }
    }
    return out;
  }

  void FinishGroundTruth() override {
    for (size_t c = 0; c < writers_.size(); ++c) {
      writers_[c]->Finish();
      writers_[c]->RemoveProgressLog();
      if (!keep_images_) {
        // the images are in the overlay video; without them the COCO file points at nothing
        fs::remove_all(gt_root_ / sequences_[c].name / "img1");
        fs::remove(gt_root_ / sequences_[c].name / "annotations.coco.json");
      }
    }
  }

 private:
  ScenarioSpec spec_;
  fs::path gt_root_;
  bool keep_images_;
  std::unique_ptr<sim::Simulation> simulation_;
  std::vector<SequenceDesc> sequences_;
  std::vector<std::unique_ptr<sim::MotSequenceWriter>> writers_;
};

// ---------------------------------------------------------------------------------------------
// dataset: a folder written by `ldtrack generate`

struct GtRow {
  int id = 0;
  tracker::Box box;
  int cls = 1;
  double visibility = 1;
};

struct ExtraRow {
  tracker::Box visible_box;
  double distance = 0;
  // image appearance (grey levels); -1: the file has no such columns
  double luminance = -1, background_luminance = -1, contrast = -1, noise = -1;
};

struct DatasetSequence {
  SequenceDesc desc;
  fs::path dir;
  std::string image_dir = "img1", image_ext = ".jpg";
  std::string seqinfo_text;
  std::vector<std::string> gt_lines;  // the file's lines: kept rows as read, the others blank
  std::string extra_header;
  std::vector<std::string> extra_lines;  // kept rows, as read (empty without extra.csv)
  bool has_extra = false;
  std::map<int, std::vector<GtRow>> gt;                       // frame -> rows
  std::map<std::pair<int, int>, ExtraRow> extra;              // (frame, id) -> attributes
  std::map<int, double> lighting;                             // frame -> lighting
  std::map<int, std::vector<tracker::Detection>> detections;  // frame -> det/det.txt rows
};

double Field(const std::vector<std::string>& f, size_t k, const std::string& name,
             const std::string& where) {
  const auto v = k < f.size() ? ParseDouble(f[k]) : std::nullopt;
  if (!v || !std::isfinite(*v))
    throw InputError(where + ": field '" + name + "' is not a number: '" +
                     (k < f.size() ? f[k] : "") + "'");
  return *v;
}

// seqinfo.ini (required): length, image size, frame rate and image folder; max_frames > 0
// truncates the sequence
void ReadSequenceInfo(DatasetSequence* s, int max_frames) {
  const fs::path seqinfo = mot::SeqInfoPath(s->dir);
  if (!fs::is_regular_file(seqinfo))
    throw InputError(
        s->dir.string() +
        ": malformed sequence folder: seqinfo.ini missing (an unfinished `ldtrack generate` run?)");
  mot::SeqInfo info = mot::ReadSeqInfo(seqinfo);
  s->desc.length = info.seq_length;
  s->desc.width = info.RequireWidth();
  s->desc.height = info.RequireHeight();
  if (info.frame_rate > 0) s->desc.fps = info.frame_rate;
  s->image_dir = info.image_dir;
  s->image_ext = info.image_ext;
  s->desc.has_images = fs::is_directory(s->dir / s->image_dir);
  if (max_frames > 0 && max_frames < s->desc.length) {
    s->desc.length = max_frames;  // the truncated sequence's seqinfo.ini says its new length
    info.seq_length = max_frames;
  }
  if (info.name.empty()) info.name = s->dir.filename().string();
  s->seqinfo_text = mot::FormatSeqInfo(info);
}

// det/det.txt (optional, MOTChallenge public detections): frame,id,left,top,width,height,score
void ReadPublicDetections(DatasetSequence* s) {
  const fs::path det_path = mot::DetectionsPath(s->dir);
  s->desc.has_detections = fs::is_regular_file(det_path);
  if (s->desc.has_detections) {
    const mot::MotFile det = mot::ReadMotFile(det_path, mot::MotFileKind::kDetections);
    for (const mot::MotRow& row : det.rows) {
      if (row.frame > s->desc.length) continue;
      s->detections[row.frame].push_back(tracker::Detection{row.box, row.conf, 1, {}});
    }
  }
}

// gt.txt (optional): frame,id,left,top,width,height,conf,class[,visibility]
void ReadGroundTruthRows(DatasetSequence* s) {
  const fs::path gt_path = mot::GroundTruthPath(s->dir);
  s->desc.has_ground_truth = fs::is_regular_file(gt_path);
  if (!s->desc.has_ground_truth) return;
  const std::string gt_text = ReadFile(gt_path);
  const mot::MotFile gt =
      mot::ParseMotText(gt_text, gt_path.string(), mot::MotFileKind::kGroundTruth);
  const std::vector<std::string> lines = Split(gt_text, '\n');
  // the copy keeps the file's line numbers (dropped rows become blank lines), so that an error
  // found when scoring the copy names the line of the user's file
  s->gt_lines.assign(lines.size(), "");
  for (const mot::MotRow& row : gt.rows) {
    if (row.frame > s->desc.length) continue;
    s->gt_lines[row.line - 1] = Trim(lines[row.line - 1]);
    s->gt[row.frame].push_back(GtRow{static_cast<int>(row.id), row.box, row.object_class,
                                     row.visibility < 0 ? 1.0 : row.visibility});
  }
}

// extra.csv (optional): visible boxes, lighting and distance by column name
void ReadExtraColumns(DatasetSequence* s) {
  const fs::path extra_path = s->dir / "gt" / "extra.csv";
  if (!fs::is_regular_file(extra_path)) return;
  s->has_extra = true;
  const std::vector<std::string> extra = Split(ReadFile(extra_path), '\n');
  if (extra.empty() || Trim(extra[0]).empty())
    throw InputError(extra_path.string() + ":1: header missing");
  s->extra_header = Trim(extra[0]);
  const std::vector<std::string> header = Split(s->extra_header, ',');
  std::map<std::string, size_t> col;
  for (size_t k = 0; k < header.size(); ++k) col[Trim(header[k])] = k;
  for (const char* name : {"frame", "id", "lighting", "distance", "visible_left", "visible_top",
                           "visible_width", "visible_height"})
    if (!col.count(name))
      throw InputError(extra_path.string() + ":1: column '" + name + "' missing");
  // the image appearance columns (ldtrack generate writes them since the sim detector's image
  // model); an older dataset lacks them: its people fall back to the frame-lighting model
  bool has_appearance = true;
  for (const char* name : {"luminance", "background_luminance", "contrast", "noise"}) {
    if (col.count(name)) continue;
    has_appearance = false;
    static bool noted = false;
    if (!noted)
      std::cerr
          << "note: " << extra_path.string() << " has no column '" << name
          << "' (written before the image appearance was recorded); the sim detector uses the "
             "frame "
             "lighting level for its people (generate the dataset again for the image model)\n";
    noted = true;
    break;
  }
  for (size_t n = 1; n < extra.size(); ++n) {
    const std::string line = Trim(extra[n]);
    if (line.empty()) continue;
    const std::string where = extra_path.string() + ":" + std::to_string(n + 1);
    const std::vector<std::string> f = Split(line, ',');
    const int frame = static_cast<int>(Field(f, col["frame"], "frame", where));
    if (frame > s->desc.length) continue;
    s->extra_lines.push_back(line);
    const int id = static_cast<int>(Field(f, col["id"], "id", where));
    s->extra[{frame, id}] = ExtraRow{{Field(f, col["visible_left"], "visible_left", where),
                                      Field(f, col["visible_top"], "visible_top", where),
                                      Field(f, col["visible_width"], "visible_width", where),
                                      Field(f, col["visible_height"], "visible_height", where)},
                                     Field(f, col["distance"], "distance", where)};
    if (has_appearance) {
      ExtraRow& row = s->extra[{frame, id}];
      row.luminance = Field(f, col["luminance"], "luminance", where);
      row.background_luminance =
          Field(f, col["background_luminance"], "background_luminance", where);
      row.contrast = Field(f, col["contrast"], "contrast", where);
      row.noise = Field(f, col["noise"], "noise", where);
    }
    s->lighting[frame] = Field(f, col["lighting"], "lighting", where);
  }
}

void ReadSequence(DatasetSequence* s, int max_frames) {
  ReadSequenceInfo(s, max_frames);
  ReadPublicDetections(s);
  ReadGroundTruthRows(s);
  if (s->desc.has_ground_truth) ReadExtraColumns(s);
}

// True for a .jpg/.jpeg file that does not end with the JPEG end-of-image marker FF D9 (libjpeg
// decodes such a file with a warning and grey rows); false for other files and unreadable ones.
bool IsTruncatedJpeg(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (ext != ".jpg" && ext != ".jpeg") return false;
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return false;
  const std::streamoff size = in.tellg();
  if (size < 2) return true;
  in.seekg(size - 2);
  unsigned char tail[2] = {0, 0};
  in.read(reinterpret_cast<char*>(tail), 2);
  return !(tail[0] == 0xFF && tail[1] == 0xD9);
}

class DatasetSource : public FrameSource {
 public:
  DatasetSource(const fs::path& dir, int max_frames, const std::vector<std::string>& cameras,
                std::optional<uint64_t> seed, const fs::path& gt_root)
      : dir_(dir), gt_root_(gt_root) {
    if (!fs::exists(dir))
      throw InputError("--data " + dir.string() + ": dataset folder does not exist");
    if (!fs::is_directory(dir)) throw InputError("--data " + dir.string() + ": not a folder");
    // the run record of `ldtrack generate` names the scenario and its seed
    std::string scenario;
    std::optional<uint64_t> recorded_seed;
    for (const fs::path& run_file : {dir / "generate.json", dir.parent_path() / "generate.json"}) {
      if (!fs::is_regular_file(run_file)) continue;
      try {
        const nlohmann::json j = nlohmann::json::parse(ReadFile(run_file)).at("run");
        scenario = j.at("scenario").get<std::string>();
        recorded_seed = j.at("seed").get<uint64_t>();
      } catch (const nlohmann::json::exception& e) {
        throw InputError(run_file.string() + ": malformed run record (" + e.what() + ")");
      }
      break;
    }
    // one sequence folder, or a folder of them
    std::vector<fs::path> dirs;
    try {
      dirs = mot::FindSequenceFolders(dir, {"seqinfo.ini", "gt"});
    } catch (const InputError&) {
      throw InputError(
          "--data " + dir.string() +
          ": malformed dataset folder: no sequence (<seq>/seqinfo.ini, with gt/gt.txt, "
          "det/det.txt or img1/) in it");
    }
    scenario_ = scenario.empty() ? dir.filename().string() : scenario;
    seed_ = seed ? *seed : recorded_seed ? *recorded_seed : 1;
    if (!seed && !recorded_seed)
      std::cerr << "note: " << dir.string()
                << " has no generate.json; the detector seed is 1 (used by --detector sim and "
                   "ldtrack; set --seed)\n";
    for (const fs::path& d : dirs) {
      DatasetSequence s;
      s.dir = d;
      s.desc.dir = d;
      s.desc.name = d.filename().string();
      const std::string prefix = scenario + "-";
      const size_t dash = s.desc.name.rfind('-');
      s.desc.camera = !scenario.empty() && s.desc.name.rfind(prefix, 0) == 0
                          ? s.desc.name.substr(prefix.size())
                      : dash != std::string::npos ? s.desc.name.substr(dash + 1)
                                                  : s.desc.name;
      if (!cameras.empty() &&
          std::find(cameras.begin(), cameras.end(), s.desc.camera) == cameras.end())
        continue;
      ReadSequence(&s, max_frames);
      sequences_.push_back(std::move(s));
    }
    for (const std::string& camera : cameras) {
      const bool found =
          std::any_of(sequences_.begin(), sequences_.end(),
                      [&](const DatasetSequence& s) { return s.desc.camera == camera; });
      if (!found) {
        std::string have;
        for (const fs::path& d : dirs) have += (have.empty() ? "" : ", ") + d.filename().string();
        throw InputError("--data " + dir.string() + ": no sequence of camera '" + camera +
                         "' (sequences: " + have + ")");
      }
    }
    for (const auto& s : sequences_) descs_.push_back(s.desc);
  }

  const std::vector<SequenceDesc>& Sequences() const override { return descs_; }
  std::string ScenarioName() const override { return scenario_; }
  uint64_t Seed() const override { return seed_; }
  std::string Description() const override { return "data " + dir_.string(); }

  std::vector<SequenceFrame> Frame(int frame) override {
    std::vector<SequenceFrame> out(sequences_.size());
    for (size_t k = 0; k < sequences_.size(); ++k) {
      const DatasetSequence& s = sequences_[k];
      if (frame > s.desc.length) continue;
      char name[32];
      std::snprintf(name, sizeof(name), "%06d", frame);
      const fs::path image_path = s.dir / s.image_dir / (name + s.image_ext);
      SequenceFrame& f = out[k];
      if (s.desc.has_images) {
        if (IsTruncatedJpeg(image_path))
          throw InputError(image_path.string() + ": truncated JPEG (no end-of-image marker)");
        f.image = cv::imread(image_path.string(), cv::IMREAD_COLOR);
        if (f.image.empty())
          throw InputError(image_path.string() + ": image missing or unreadable");
        if (f.image.cols != s.desc.width || f.image.rows != s.desc.height)
          throw InputError(image_path.string() + ": the image is " + std::to_string(f.image.cols) +
                           "x" + std::to_string(f.image.rows) + " px but " +
                           (s.dir / "seqinfo.ini").string() +
                           " says imWidth=" + std::to_string(s.desc.width) +
                           ", imHeight=" + std::to_string(s.desc.height));
      }
      const auto dets = s.detections.find(frame);
      if (dets != s.detections.end()) f.public_detections = dets->second;
      f.truth.frame_index = frame - 1;
      f.truth.camera = s.desc.camera;
      f.truth.image_width = s.desc.has_images ? f.image.cols : s.desc.width;
      f.truth.image_height = s.desc.has_images ? f.image.rows : s.desc.height;
      const auto light = s.lighting.find(frame);
      f.truth.lighting = light == s.lighting.end() ? 1.0 : std::clamp(light->second, 0.0, 1.0);
      const auto rows = s.gt.find(frame);
      if (rows == s.gt.end()) continue;
      for (const GtRow& r : rows->second) {
        tracker::GroundTruthObject o;
        o.id = r.id;
        o.full_box = r.box;
        o.visibility = r.visibility;
        const auto extra = s.extra.find({frame, r.id});
        o.visible_box = extra == s.extra.end() ? r.box : extra->second.visible_box;
        o.distance_m = extra == s.extra.end() ? 0.0 : extra->second.distance;
        if (extra != s.extra.end()) {
          o.luminance = extra->second.luminance;
          o.background_luminance = extra->second.background_luminance;
          o.contrast = extra->second.contrast;
          o.noise = extra->second.noise;
        }
        f.truth.objects.push_back(o);
        f.gt_class.push_back(r.cls);
      }
    }
    return out;
  }

  void FinishGroundTruth() override {
    for (const DatasetSequence& s : sequences_) {
      const fs::path out = gt_root_ / s.desc.name;
      WriteFileAtomic(mot::SeqInfoPath(out), s.seqinfo_text);
      if (!s.desc.has_ground_truth) continue;
      std::string gt;
      size_t end = s.gt_lines.size();  // trailing dropped rows are left out, not written blank
      while (end > 0 && s.gt_lines[end - 1].empty()) --end;
      for (size_t k = 0; k < end; ++k) gt += s.gt_lines[k] + "\n";
      WriteFileAtomic(mot::GroundTruthPath(out), gt);
      if (s.has_extra) {
        std::string extra = s.extra_header + "\n";
        for (const std::string& line : s.extra_lines) extra += line + "\n";
        WriteFileAtomic(out / "gt" / "extra.csv", extra);
      }
    }
  }

 private:
  fs::path dir_, gt_root_;
  std::string scenario_;
  uint64_t seed_ = 1;
  std::vector<DatasetSequence> sequences_;
  std::vector<SequenceDesc> descs_;
};

}  // namespace

std::unique_ptr<FrameSource> MakeOnlineSource(const ScenarioSpec& spec, const fs::path& gt_root,
                                              bool keep_images) {
  return std::make_unique<OnlineSource>(spec, gt_root, keep_images);
}

std::unique_ptr<FrameSource> MakeDatasetSource(const fs::path& dir, int max_frames,
                                               const std::vector<std::string>& cameras,
                                               std::optional<uint64_t> seed,
                                               const fs::path& gt_root) {
  return std::make_unique<DatasetSource>(dir, max_frames, cameras, seed, gt_root);
}

}  // namespace ldt::scenarios
