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

/// One sequence after preprocessing, as TrackEval's metrics see it. Per timestep t (0-based, frame
/// t+1): gt_ids[t] and tracker_ids[t] are contiguous indices (0..num_gt_ids-1,
/// 0..num_tracker_ids-1, in increasing order of the original ids), in file order. The IoU of gt det
/// i with tracker det j at timestep t is kept sparse: only the nonzero IoUs are stored (memory
/// follows the overlapping pairs, not gt dets x tracker dets); DenseSimilarity rebuilds one
/// timestep's full matrix.
struct SequenceData {
  /// One nonzero IoU at a timestep: gt det `gt` (index into gt_ids[t]) and tracker det `tracker`.
  struct Overlap {
    int gt = 0;
    int tracker = 0;
    double iou = 0.0;
  };

  std::string name;
  int num_timesteps = 0;
  int num_gt_ids = 0;
  int num_tracker_ids = 0;
  int num_gt_dets = 0;
  int num_tracker_dets = 0;
  std::vector<std::vector<int>> gt_ids;       // [timestep][det]
  std::vector<std::vector<int>> tracker_ids;  // [timestep][det]
  std::vector<Overlap> overlaps;              // nonzero IoUs, by timestep, row-major within one
  std::vector<size_t> overlap_begin;          // [timestep] -> first of its overlaps; size T + 1
  std::vector<std::vector<int>> gt_rows;   // [timestep][det] -> index into the gt mot::MotFile rows
  std::vector<long long> gt_original_ids;  // [gt index] -> id in the file
  std::vector<long long> tracker_original_ids;  // [tracker index] -> id in the file
};

/// Timestep t's IoU matrix, row-major gt_ids[t].size() x tracker_ids[t].size(), written into
/// *dense (resized; zero where the boxes do not overlap): the same values as the dense IoU.
void DenseSimilarity(const SequenceData& data, int t, std::vector<double>* dense);

/// Builds SequenceData from the raw files. `num_timesteps` is the sequence length (seqinfo.ini);
/// a row with a frame beyond it is an ldt::InputError, and so are a tracker class > 1 (TrackEval:
/// only pedestrians are evaluated) and, with distractor removal, a gt class outside 1..13.
SequenceData PreprocessSequence(const mot::MotFile& gt, const mot::MotFile& result,
                                int num_timesteps, Benchmark benchmark, const std::string& name);

}  // namespace ldt::metrics
