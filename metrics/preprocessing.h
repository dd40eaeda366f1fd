#pragma once
// TrackEval's MotChallenge2DBox.get_preprocessed_seq_data: distractor removal (MOT16/17/20), the
// ground-truth filter, and the relabelling of ids to contiguous indices.
#include <string>
#include <vector>

#include "motchallenge/mot_file.h"

namespace ldt::metrics {

/// Which MOTChallenge benchmark's rules apply. MOT15: no distractor removal, no class filter (gt
/// rows with conf == 0 are still dropped, as in TrackEval). MOT16/17: distractor classes 2, 7, 8,
/// 12; MOT20 adds class 6.
enum class Benchmark { kMOT15, kMOT16, kMOT17, kMOT20 };

/// Parses "MOT15", "MOT16", "MOT17", "MOT20"; throws ldt::InputError otherwise.
Benchmark ParseBenchmark(const std::string& name);

/// The benchmark's name ("MOT17").
std::string BenchmarkName(Benchmark benchmark);

/// One sequence after preprocessing, as TrackEval's metrics see it. Only the timesteps that hold a
/// row of either file are stored (memory follows the rows, not the sequence length or the largest
/// frame number: a timestep with neither gt nor tracker dets adds nothing to any metric, and
/// TrackEval's CLEAR carries its previous-timestep matches over such a timestep unchanged). Stored
/// timestep k is timestep timesteps[k] (0-based, frame timesteps[k] + 1): gt_ids[k] and
/// tracker_ids[k] are contiguous indices (0..num_gt_ids-1, 0..num_tracker_ids-1, in increasing
/// order of the original ids), in file order. The IoU of gt det i with tracker det j at stored
/// timestep k is kept sparse: only the nonzero IoUs are stored (memory follows the overlapping
/// pairs, not gt dets x tracker dets); DenseSimilarity rebuilds one timestep's full matrix.
struct SequenceData {
  /// One nonzero IoU at a timestep: gt det `gt` (index into gt_ids[t]) and tracker det `tracker`.
  struct Overlap {
    int gt = 0;
    int tracker = 0;
    double iou = 0.0;
  };

  std::string name;
  int num_timesteps = 0;  // the sequence length (seqinfo.ini seqLength), stored or not
  int num_gt_ids = 0;
  int num_tracker_ids = 0;
  int num_gt_dets = 0;
  int num_tracker_dets = 0;
  std::vector<int> timesteps;                 // [stored k] -> timestep (0-based), increasing
  std::vector<std::vector<int>> gt_ids;       // [stored k][det]
  std::vector<std::vector<int>> tracker_ids;  // [stored k][det]
  std::vector<Overlap> overlaps;              // nonzero IoUs, by timestep, row-major within one
  std::vector<size_t> overlap_begin;          // [stored k] -> first of its overlaps; size K + 1
  std::vector<std::vector<int>> gt_rows;   // [stored k][det] -> index into the gt mot::MotFile rows
  std::vector<long long> gt_original_ids;  // [gt index] -> id in the file
  std::vector<long long> tracker_original_ids;  // [tracker index] -> id in the file

  /// The number of stored timesteps K (<= num_timesteps).
  int NumStored() const { return static_cast<int>(timesteps.size()); }
};

/// Stored timestep t's IoU matrix, row-major gt_ids[t].size() x tracker_ids[t].size(), written into
/// *dense (resized; zero where the boxes do not overlap): the same values as the dense IoU.
void DenseSimilarity(const SequenceData& data, int t, std::vector<double>* dense);

/// Builds SequenceData from the raw files. `num_timesteps` is the sequence length (seqinfo.ini);
/// a row with a frame beyond it is an ldt::InputError, and so are a tracker class > 1 (TrackEval:
/// only pedestrians are evaluated) and, with distractor removal, a gt class outside 1..13.
SequenceData PreprocessSequence(const mot::MotFile& gt, const mot::MotFile& result,
                                int num_timesteps, Benchmark benchmark, const std::string& name);

}  // namespace ldt::metrics
