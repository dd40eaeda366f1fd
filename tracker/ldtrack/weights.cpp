#include "tracker/ldtrack/weights.h"

#include <sstream>

#include "common/atomic_file.h"
#include "common/error.h"

namespace ldt::tracker::ldtrack {

std::filesystem::path ConfigPathFor(const std::filesystem::path& weights) {
  std::filesystem::path p = weights;
  return p.replace_extension(".json");
}

std::string ModuleToBytes(torch::nn::Module& module) {
  torch::serialize::OutputArchive archive;
  module.save(archive);
  std::ostringstream os;
  archive.save_to(os);
  return os.str();
}

void ModuleFromBytes(torch::nn::Module& module, const std::string& bytes,
                     const torch::Device& device) {
  std::istringstream is(bytes);
  torch::serialize::InputArchive archive;
  archive.load_from(is, device);
  module.load(archive);
}

void SaveWeights(LdTrackNet& net, const LdTrackConfig& config, const std::filesystem::path& weights) {
  WriteFileAtomic(weights, ModuleToBytes(*net));
  WriteFileAtomic(ConfigPathFor(weights), ToJson(config).dump(2) + "\n");
}

LoadedModel LoadWeights(const std::filesystem::path& weights, const torch::Device& device) {
  const std::filesystem::path json_path = ConfigPathFor(weights);
  if (!std::filesystem::exists(weights)) {
    throw InputError(weights.string() + ": LDTrack weights file not found");
  }
  if (!std::filesystem::exists(json_path)) {
    throw InputError(json_path.string() + ": LDTrack config (JSON beside the weights) not found");
  }
  LoadedModel model;
  try {
    model.config = ConfigFromJson(nlohmann::json::parse(ReadFile(json_path)));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(json_path.string() + ": invalid LDTrack config: " + e.what());
  }
  model.net = LdTrackNet(model.config.model);
  model.net->to(device);
  try {
    ModuleFromBytes(*model.net, ReadFile(weights), device);
  } catch (const c10::Error& e) {
    throw InputError(weights.string() + ": weights do not fit profile '" +
                     model.config.model.profile + "': " + e.what_without_backtrace());
  }
  model.net->eval();
  return model;
}

}  // namespace ldt::tracker::ldtrack
