#pragma once
// Weights files: MODEL (torch archive of the network's parameters and buffers) and MODEL with
// its extension replaced by ".json" (the full LdTrackConfig, profile included). Both are written
// atomically.
#include <torch/torch.h>

#include <filesystem>
#include <vector>

#include "tracker/ldtrack/config.h"
#include "tracker/ldtrack/network.h"

namespace ldt::tracker::ldtrack {

/// The JSON file that sits beside a weights file.
std::filesystem::path ConfigPathFor(const std::filesystem::path& weights);

/// How a weights file stores its floating-point tensors. Loading gives float32 either way.
enum class WeightsPrecision { kFloat32, kFloat16 };

/// "float32" / "float16" -> the precision; InputError naming the text otherwise.
WeightsPrecision WeightsPrecisionFromText(const std::string& text);

/// Writes the network's state to `weights` and the config to ConfigPathFor(weights). With
/// kFloat16 the floating-point tensors are stored rounded to half precision (half the file); the
/// network itself is not changed.
void SaveWeights(LdTrackNet& net, const LdTrackConfig& config, const std::filesystem::path& weights,
                 WeightsPrecision precision = WeightsPrecision::kFloat32);

/// A network and the config it was trained with.
struct LoadedModel {
  LdTrackConfig config;
  LdTrackNet net{nullptr};
};

/// Reads the JSON beside `weights`, builds the network of its profile on `device` and loads the
/// state as float32 (from a float32 or a float16 file). InputError naming the file if either file
/// is missing, does not fit the config, or stores its tensors in another or a mixed precision.
LoadedModel LoadWeights(const std::filesystem::path& weights, const torch::Device& device);

/// Checkpoint averaging (as in Polyak averaging / SWA): loads every file of `inputs` (all of the
/// same model config), averages each parameter and buffer element-wise with equal weights and
/// writes the result to `output` with the first input's config. The box-query counts (model
/// num_boxes, inference_boxes) may differ, as no tensor depends on them. InputError naming the file
/// (and the differing model keys) when one is missing or was trained with another model config;
/// fewer than two inputs is an error.
void AverageWeights(const std::vector<std::filesystem::path>& inputs,
                    const std::filesystem::path& output,
                    WeightsPrecision precision = WeightsPrecision::kFloat32);

/// Rewrites the weights file `input` (and its JSON) as `output` in `precision`; InputError as
/// LoadWeights for a bad input.
void ConvertWeights(const std::filesystem::path& input, const std::filesystem::path& output,
                    WeightsPrecision precision);

/// Serialises a module's parameters and buffers into bytes / restores them (exact round trip).
std::string ModuleToBytes(torch::nn::Module& module);
void ModuleFromBytes(torch::nn::Module& module, const std::string& bytes,
                     const torch::Device& device);

}  // namespace ldt::tracker::ldtrack
