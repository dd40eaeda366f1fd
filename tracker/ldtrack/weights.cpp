#include "tracker/ldtrack/weights.h"

#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/text.h"

namespace ldt::tracker::ldtrack {

namespace {

// "[2, 3]"
std::string ShapeText(const std::vector<int64_t>& shape) {
  std::string s = "[";
  for (size_t i = 0; i < shape.size(); ++i) s += (i ? ", " : "") + std::to_string(shape[i]);
  return s + "]";
}

// the shape of every parameter and buffer of `module`, by name
std::map<std::string, std::vector<int64_t>> TensorShapes(torch::nn::Module& module) {
  std::map<std::string, std::vector<int64_t>> shapes;
  for (const auto& p : module.named_parameters()) shapes[p.key()] = p.value().sizes().vec();
  for (const auto& b : module.named_buffers()) shapes[b.key()] = b.value().sizes().vec();
  return shapes;
}

std::string FirstLine(const std::string& text) {
  return text.substr(0, text.find('\n'));
}

// The dtype in which the archive stores the tensor `name` ("sfen.backbone.stem.weight": one nested
// archive per module, as Module::save writes them); nullopt if it holds no such tensor.
std::optional<torch::Dtype> StoredDtype(torch::serialize::InputArchive& archive,
                                        const std::string& name) {
  const size_t dot = name.find('.');
  if (dot == std::string::npos) {
    torch::Tensor t;
    if (!archive.try_read(name, t)) return std::nullopt;
    return t.scalar_type();
  }
  torch::serialize::InputArchive child;
  if (!archive.try_read(name.substr(0, dot), child)) return std::nullopt;
  return StoredDtype(child, name.substr(dot + 1));
}

// The one floating-point dtype `archive` stores the floating-point tensors of `module` in.
// Module::load copies a tensor's bytes into a parameter of another dtype without converting them
// (a float16 file would load as garbage into float32 parameters), so the precision has to be known
// before loading. InputError (naming `file`) for mixed or other dtypes.
torch::Dtype StoredFloatDtype(torch::nn::Module& module, torch::serialize::InputArchive& archive,
                              const std::string& file) {
  std::optional<torch::Dtype> found;
  std::string first;
  auto check = [&](const std::string& name, const torch::Tensor& t) {
    if (!t.is_floating_point()) return;
    const std::optional<torch::Dtype> stored = StoredDtype(archive, name);
    if (!stored) return;  // missing: Module::load reports it
    if (*stored != torch::kFloat && *stored != torch::kHalf) {
      throw InputError(file + ": tensor " + name + " is stored as " +
                       std::string(c10::toString(*stored)) + "; LDTrack weights are float32 or " +
                       "float16");
    }
    if (!found) {
      found = stored;
      first = name;
    } else if (*found != *stored) {
      throw InputError(file + ": mixed precision: tensor " + first + " is stored as " +
                       c10::toString(*found) + " and " + name + " as " + c10::toString(*stored));
    }
  };
  for (const auto& p : module.named_parameters()) check(p.key(), p.value());
  for (const auto& b : module.named_buffers()) check(b.key(), b.value());
  return found.value_or(torch::kFloat);
}

}  // namespace

WeightsPrecision WeightsPrecisionFromText(const std::string& text) {
  if (text == "float32") return WeightsPrecision::kFloat32;
  if (text == "float16") return WeightsPrecision::kFloat16;
  throw InputError("precision '" + text + "': expected float32 or float16");
}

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

namespace {

// The archive a serialised module state parses to, its tensors on `device`.
torch::serialize::InputArchive ArchiveFromBytes(const std::string& bytes,
                                                const torch::Device& device) {
  std::istringstream is(bytes);
  torch::serialize::InputArchive archive;
  archive.load_from(is, device);
  return archive;
}

}  // namespace

void ModuleFromBytes(torch::nn::Module& module, const std::string& bytes,
                     const torch::Device& device) {
  torch::serialize::InputArchive archive = ArchiveFromBytes(bytes, device);
  module.load(archive);
}

void SaveWeights(LdTrackNet& net, const LdTrackConfig& config, const std::filesystem::path& weights,
                 WeightsPrecision precision) {
  std::string bytes = ModuleToBytes(*net);
  if (precision == WeightsPrecision::kFloat16) {
    // a copy of the network, rounded: `net` keeps its float32 values
    LdTrackNet half(config.model);
    ModuleFromBytes(*half, bytes, torch::Device(torch::kCPU));
    half->to(torch::kHalf);
    bytes = ModuleToBytes(*half);
  }
  WriteFileAtomic(weights, bytes);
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
  } catch (const InputError& e) {
    throw InputError(json_path.string() + ": " + e.what());
  }
  model.net = LdTrackNet(model.config.model);
  model.net->to(device);
  // the shapes the JSON's model section gives: Module::load replaces each tensor by the file's,
  // whatever its shape, so a JSON that does not belong to the .pt would load and fail later
  const std::map<std::string, std::vector<int64_t>> expected = TensorShapes(*model.net);
  const std::string bytes = ReadFile(weights);
  if (bytes.empty())
    throw InputError(weights.string() + ": an empty file (0 bytes), not LDTrack weights");
  try {
    // one parse of the file serves the dtype check and the load
    torch::serialize::InputArchive archive = ArchiveFromBytes(bytes, device);
    const bool half = StoredFloatDtype(*model.net, archive, weights.string()) == torch::kHalf;
    if (half) model.net->to(torch::kHalf);
    model.net->load(archive);
    if (half) model.net->to(torch::kFloat);
  } catch (const c10::Error& e) {
    throw InputError(weights.string() + ": weights do not fit " + json_path.string() +
                     " (profile '" + model.config.model.profile +
                     "'): " + FirstLine(e.what_without_backtrace()));
  }
  const std::map<std::string, std::vector<int64_t>> loaded = TensorShapes(*model.net);
  for (const auto& [name, shape] : expected) {
    if (loaded.at(name) != shape) {
      throw InputError(weights.string() + ": tensor " + name + " has shape " +
                       ShapeText(loaded.at(name)) + " but the model section of " +
                       json_path.string() + " makes it " + ShapeText(shape) +
                       " (hidden_dim, num_heads, num_points, widths or levels differ from "
                       "the weights')");
    }
  }
  model.net->eval();
  return model;
}

void AverageWeights(const std::vector<std::filesystem::path>& inputs,
                    const std::filesystem::path& output, WeightsPrecision precision) {
  if (inputs.size() < 2) throw InputError("averaging weights needs at least two files");
  const torch::Device cpu(torch::kCPU);
  LoadedModel first = LoadWeights(inputs.front(), cpu);
  torch::NoGradGuard no_grad;
  auto state_tensors = [](LdTrackNet& net) {
    std::vector<torch::Tensor> t;
    for (auto& p : net->named_parameters()) t.push_back(p.value());
    for (auto& b : net->named_buffers()) t.push_back(b.value());
    return t;
  };
  std::vector<torch::Tensor> acc =
      state_tensors(first.net);  // integer buffers keep the first file's
  std::vector<torch::Tensor> total;
  for (const auto& t : acc)
    total.push_back(t.is_floating_point() ? t.to(torch::kDouble) : t.clone());
  for (size_t i = 1; i < inputs.size(); ++i) {
    LoadedModel next = LoadWeights(inputs[i], cpu);
    // the box-query counts shape no tensor, so they may differ
    const std::vector<std::string> differences = ModelConfigDifferences(
        first.config.model, next.config.model, {"num_boxes", "inference_boxes"});
    if (!differences.empty()) {
      throw InputError(inputs[i].string() + ": trained with another model config than " +
                       inputs.front().string() + " (" + Join(differences, "; ") +
                       "); only weights of one config can be averaged");
    }
    std::vector<torch::Tensor> t = state_tensors(next.net);
    for (size_t k = 0; k < t.size(); ++k) {
      if (total[k].is_floating_point()) total[k].add_(t[k].to(torch::kDouble));
    }
  }
  const double n = static_cast<double>(inputs.size());
  for (size_t k = 0; k < acc.size(); ++k) {
    if (acc[k].is_floating_point()) acc[k].copy_((total[k] / n).to(acc[k].scalar_type()));
  }
  SaveWeights(first.net, first.config, output, precision);
}

void ConvertWeights(const std::filesystem::path& input, const std::filesystem::path& output,
                    WeightsPrecision precision) {
  LoadedModel model = LoadWeights(input, torch::Device(torch::kCPU));
  SaveWeights(model.net, model.config, output, precision);
}

}  // namespace ldt::tracker::ldtrack
