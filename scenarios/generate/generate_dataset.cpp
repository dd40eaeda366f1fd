#include "scenarios/generate/generate_dataset.h"

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/progress_bar.h"
#include "motchallenge/sequence_folders.h"
#include "scenarios/scenario/scenario_world.h"
#include "sim/dataset/mot_sequence_writer.h"

namespace ldt::scenarios {
namespace fs = std::filesystem;
namespace {

// 64-bit FNV-1a of a text, as 16 hex digits
std::string Fnv1aHex(const std::string& text) {
  uint64_t h = 1469598103934665603ull;
  for (const unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  char hex[17];
  std::snprintf(hex, sizeof(hex), "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

// the scenario's content: its YAML text and its robot's URDF text (an edited file, a robot pose
// or a spawn region changed between runs, gives another hash)
std::string ScenarioContentHash(const ScenarioSpec& spec) {
  std::string text = spec.source_text;
  const std::string& urdf = spec.robot.source_name;
  text += "\n--- robot " + urdf + "\n";
  if (fs::is_regular_file(urdf)) text += ReadFile(urdf);
  return Fnv1aHex(text);
}

// what identifies a run, so --resume refuses to mix two different runs
nlohmann::json RunIdentity(const ScenarioSpec& spec) {
  return {{"scenario", spec.name},
          {"source", spec.source},
          {"seed", spec.seed},
          {"frames", spec.frames},
          {"fps", spec.fps},
          {"cameras", spec.cameras},
          {"content", ScenarioContentHash(spec)}};
}

// the keys of two run identities whose values differ, e.g. "content (the scenario or robot file
// was edited), frames"
std::string IdentityDifferences(const nlohmann::json& before, const nlohmann::json& now) {
  std::string diff;
  for (const auto& [key, value] : now.items()) {
    if (before.is_object() && before.contains(key) && before.at(key) == value) continue;
    diff += (diff.empty() ? "" : ", ") + key +
            (key == "content" ? std::string(" (the scenario or robot file was edited)") : "");
  }
  return diff;
}

}  // namespace

std::string SequenceName(const ScenarioSpec& spec, const std::string& camera) {
  return spec.name + "-" + camera;
}

namespace {

// existing output in OUT: refuse, resume a matching run (its generate.json names the same run), or
// start over (--force removes what a run of this tool writes and keeps anything else)
void PrepareOutput(const ScenarioSpec& spec, const GenerateOptions& options,
                   const nlohmann::json& identity) {
  const fs::path out = options.out;
  const fs::path run_file = out / "generate.json";
  if (IsEmptyFolder(out)) return;
  if (options.existing == ExistingOutput::kRefuse)
    throw InputError(out.string() +
                     ": folder is not empty; use --resume to continue an interrupted run "
                     "or --force to start over");
  if (options.existing == ExistingOutput::kResume) {
    if (!fs::exists(run_file))
      throw InputError(out.string() +
                       ": no generate.json, so nothing to resume (use --force to start over)");
    nlohmann::json previous;
    try {
      previous = nlohmann::json::parse(ReadFile(run_file));
    } catch (const nlohmann::json::exception& e) {
      throw InputError(run_file.string() + ": unreadable (" + e.what() + ")");
    }
    const nlohmann::json before = previous.value("run", nlohmann::json());
    if (before != identity)
      throw InputError(run_file.string() + ": the folder holds a different run (differs in " +
                       IdentityDifferences(before, identity) + ": " + before.dump() +
                       "); use --force to start over");
    return;
  }
  for (const auto& camera : spec.cameras) fs::remove_all(out / SequenceName(spec, camera));
  fs::remove(run_file);
  fs::remove(out / "scenario.yaml");
}

// one writer per camera, all restarted at the first frame some camera lacks (*done); returns no
// writers when every sequence is finished and the run resumes (nothing left to do)
std::vector<std::unique_ptr<sim::MotSequenceWriter>> OpenWriters(const ScenarioSpec& spec,
                                                                 const GenerateOptions& options,
                                                                 GenerateSummary* summary,
                                                                 int* done) {
  const fs::path out = options.out;
  summary->cameras = static_cast<int>(spec.cameras.size());
  std::vector<std::unique_ptr<sim::MotSequenceWriter>> writers;
  *done = spec.frames;
  for (const auto& camera : spec.cameras) {
    const robot::CameraSpec& cam = spec.robot.Camera(camera);
    sim::SequenceInfo info{SequenceName(spec, camera), spec.fps, spec.frames, cam.width,
                           cam.height};
    summary->sequences.push_back(info.name);
    const fs::path dir = out / info.name;
    auto writer = std::make_unique<sim::MotSequenceWriter>(
        dir, info, sim::GtRules{spec.output.min_visibility, spec.output.jpeg_quality});
    *done = std::min(*done, writer->Resume());
    writers.push_back(std::move(writer));
  }
  bool all_finished = true;
  for (const auto& s : summary->sequences)
    all_finished &= sim::MotSequenceWriter::IsFinished(out / s);
  if (all_finished && options.existing == ExistingOutput::kResume) return {};
  // every writer restarts from the common frame so the logs stay in step
  for (size_t c = 0; c < writers.size(); ++c) {
    std::error_code ec;
    fs::remove(mot::SeqInfoPath(out / summary->sequences[c]), ec);
    writers[c]->Resume(*done);
  }
  return writers;
}

}  // namespace

GenerateSummary GenerateDataset(const ScenarioSpec& spec, const GenerateOptions& options) {
  const fs::path out = options.out;
  if (fs::exists(out) && !fs::is_directory(out))
    throw InputError(out.string() + ": exists and is not a folder");
  const fs::path run_file = out / "generate.json";
  const nlohmann::json identity = RunIdentity(spec);
  PrepareOutput(spec, options, identity);
  fs::create_directories(out);
  WriteFileAtomic(run_file,
                  nlohmann::json{{"run", identity}, {"tool", "ldtrack generate"}}.dump(2) + "\n");
  RemoveTemporaryFiles(out);

  GenerateSummary summary;
  int done = 0;
  std::vector<std::unique_ptr<sim::MotSequenceWriter>> writers =
      OpenWriters(spec, options, &summary, &done);
  if (writers.empty()) {  // a resume of a finished run
    summary.frames_resumed = spec.frames;
    return summary;
  }
  summary.frames_resumed = done;

  auto simulation = MakeSimulation(spec);
  ldt::ProgressBar bar("generate " + spec.name, spec.frames, "frames/s");
  const auto start = std::chrono::steady_clock::now();
  for (int frame = 1; frame <= spec.frames; ++frame) {
    simulation->AdvanceTo(frame);
    if (frame <= done) continue;  // resumed: the crowd still advances, nothing is rendered
    const auto cameras = simulation->RenderCameras(true);
    for (size_t c = 0; c < cameras.size(); ++c) {
      const sim::FrameRecord record =
          sim::MakeFrameRecord(frame, simulation->time_s(), simulation->lighting_level(),
                               cameras[c].view, cameras[c].people);
      writers[c]->WriteFrame(cameras[c].images.bgr, record);
    }
    ++summary.frames_rendered;
    if (options.progress) bar.Update(frame);
    if (options.stop_after_frames > 0 && summary.frames_rendered >= options.stop_after_frames &&
        frame < spec.frames) {
      summary.seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      return summary;  // interrupted on purpose: no gt.txt, no seqinfo.ini, the log stays
    }
  }
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (auto& w : writers) w->Finish();
  for (auto& w : writers) w->RemoveProgressLog();
  if (options.progress) bar.Finish();
  return summary;
}

}  // namespace ldt::scenarios
