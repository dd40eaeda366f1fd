#include "metrics/preprocessing.h"

// PreprocessSequence follows TrackEval's MotChallenge2DBox.get_preprocessed_seq_data step by step
// and is kept as one function on purpose: reading it side by side with mot_challenge_2d_box.py is
// how its equality with TrackEval is checked.

#include <algorithm>
#include <iterator>
#include <limits>
#include <unordered_map>

#include "common/error.h"
#include "metrics/frame_assignment.h"

namespace ldt::metrics {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

// rows of a file grouped by timestep, in file order: group g holds timestep timesteps[g] and its
// row indices (into file.rows) are rows[begin[g]] .. rows[begin[g + 1] - 1]; only timesteps with
// rows have a group (memory follows the rows, not the largest frame number)
struct FrameGroups {
  std::vector<int> timesteps;  // increasing
  std::vector<int> begin;      // size timesteps.size() + 1
  std::vector<int> rows;
  // the rows of timestep t (*n = 0 when it has none); *cursor walks the groups in order, so calls
  // must come with increasing t
  const int* At(int t, size_t* cursor, int* n) const {
    if (*cursor < timesteps.size() && timesteps[*cursor] == t) {
      const size_t g = (*cursor)++;
      *n = begin[g + 1] - begin[g];
      return rows.data() + begin[g];
    }
    *n = 0;
    return nullptr;
  }
};

FrameGroups GroupByFrame(const mot::MotFile& file, int num_timesteps) {
  FrameGroups out;
  for (const mot::MotRow& row : file.rows) {
    if (row.frame > num_timesteps) {
      throw InputError(file.path + ":" + std::to_string(row.line) + ": frame " +
                       std::to_string(row.frame) + " is beyond the sequence length " +
                       std::to_string(num_timesteps));
    }
  }
  out.rows = mot::RowsInFrameOrder(file);
  for (size_t k = 0; k < out.rows.size(); ++k) {
    const int frame = file.rows[out.rows[k]].frame;
    if (k == 0 || frame != file.rows[out.rows[k - 1]].frame) {
      out.timesteps.push_back(frame - 1);
      out.begin.push_back(static_cast<int>(k));
    }
  }
  out.begin.push_back(static_cast<int>(out.rows.size()));
  return out;
}

// the distinct ids of `ids` in increasing order, and each id's index among them
std::unordered_map<long long, int> ContiguousIds(std::vector<long long>& ids) {
  std::unordered_map<long long, int> map;
  for (long long id : ids) map.emplace(id, 0);
  ids.clear();
  ids.reserve(map.size());
  for (const auto& [id, unused] : map) ids.push_back(id);
  std::sort(ids.begin(), ids.end());
  for (size_t k = 0; k < ids.size(); ++k) map[ids[k]] = static_cast<int>(k);
  return map;
}

}  // namespace

Benchmark ParseBenchmark(const std::string& name) {
  if (name == "MOT15") return Benchmark::kMOT15;
  if (name == "MOT16") return Benchmark::kMOT16;
  if (name == "MOT17") return Benchmark::kMOT17;
  if (name == "MOT20") return Benchmark::kMOT20;
  throw InputError("--benchmark '" + name + "' is not one of MOT15, MOT16, MOT17, MOT20");
}

std::string BenchmarkName(Benchmark benchmark) {
  switch (benchmark) {
    case Benchmark::kMOT15:
      return "MOT15";
    case Benchmark::kMOT16:
      return "MOT16";
    case Benchmark::kMOT17:
      return "MOT17";
    case Benchmark::kMOT20:
      return "MOT20";
  }
  return "MOT17";
}

void DenseSimilarity(const SequenceData& data, int t, std::vector<double>* dense) {
  const size_t nt = data.tracker_ids[t].size();
  dense->assign(data.gt_ids[t].size() * nt, 0.0);
  for (size_t k = data.overlap_begin[t]; k < data.overlap_begin[t + 1]; ++k) {
    const SequenceData::Overlap& o = data.overlaps[k];
    (*dense)[static_cast<size_t>(o.gt) * nt + o.tracker] = o.iou;
  }
}

SequenceData PreprocessSequence(const mot::MotFile& gt, const mot::MotFile& result,
                                int num_timesteps, Benchmark benchmark, const std::string& name) {
  LDT_CHECK(num_timesteps >= 0, "negative sequence length");
  const bool remove_distractors = benchmark != Benchmark::kMOT15;
  std::vector<int> distractor_classes = {2, 7, 8, 12};
  if (benchmark == Benchmark::kMOT20) distractor_classes.push_back(6);
  const auto is_distractor = [&](int c) {
    return std::find(distractor_classes.begin(), distractor_classes.end(), c) !=
           distractor_classes.end();
  };
  constexpr int kPedestrian = 1;

  const auto gt_by_t = GroupByFrame(gt, num_timesteps);
  const auto res_by_t = GroupByFrame(result, num_timesteps);

  SequenceData data;
  data.name = name;
  data.num_timesteps = num_timesteps;
  // the timesteps holding a row of either file; the others hold nothing to score
  std::set_union(gt_by_t.timesteps.begin(), gt_by_t.timesteps.end(), res_by_t.timesteps.begin(),
                 res_by_t.timesteps.end(), std::back_inserter(data.timesteps));
  const int num_stored = data.NumStored();
  data.gt_ids.resize(num_stored);
  data.tracker_ids.resize(num_stored);
  data.overlap_begin.assign(static_cast<size_t>(num_stored) + 1, 0);
  data.gt_rows.resize(num_stored);
  std::vector<std::vector<long long>> gt_raw_ids(num_stored), tr_raw_ids(num_stored);
  std::vector<long long> all_gt_ids, all_tr_ids;
  std::vector<tracker::Box> tracker_boxes;  // one frame's, contiguous

  std::vector<double> sim;  // scratch of one timestep
  std::vector<char> remove_tracker;
  std::vector<int> keep_gt, keep_tr;
  size_t gt_cursor = 0, res_cursor = 0;
  for (int t = 0; t < num_stored; ++t) {  // t: the stored timestep
    int ng = 0, nr = 0;
    const int* g = gt_by_t.At(data.timesteps[t], &gt_cursor, &ng);
    const int* r = res_by_t.At(data.timesteps[t], &res_cursor, &nr);

    // evaluation is only valid for the pedestrian class
    for (int j = 0; j < nr; ++j) {
      const mot::MotRow& row = result.rows[r[j]];
      if (row.object_class > 1) {
        throw InputError(result.path + ":" + std::to_string(row.line) + ": class " +
                         std::to_string(row.object_class) +
                         " in column 8: only pedestrians (class 1 or -1) can be evaluated");
      }
    }

    // IoU of every raw gt det with every raw tracker det
    sim.resize(static_cast<size_t>(ng) * nr);
    tracker_boxes.clear();
    for (int j = 0; j < nr; ++j) tracker_boxes.push_back(result.rows[r[j]].box);
    for (int i = 0; i < ng; ++i) {
      const tracker::Box& gt_box = gt.rows[g[i]].box;
      for (int j = 0; j < nr; ++j) sim[i * nr + j] = tracker::IoU(gt_box, tracker_boxes[j]);
    }

    // tracker dets matched to a distractor gt det are removed
    remove_tracker.assign(nr, 0);
    if (remove_distractors && ng > 0 && nr > 0) {
      for (int i = 0; i < ng; ++i) {
        const mot::MotRow& row = gt.rows[g[i]];
        if (row.object_class < 1 || row.object_class > 13) {
          throw InputError(gt.path + ":" + std::to_string(row.line) + ": gt class " +
                           std::to_string(row.object_class) +
                           " is not a MOTChallenge class (1..13); " +
                           "use --benchmark MOT15 for data without classes");
        }
      }
      std::vector<double> neg(sim.size());
      for (size_t k = 0; k < sim.size(); ++k) {
        const double s = sim[k] < 0.5 - kEps ? 0.0 : sim[k];
        neg[k] = -s;
      }
      for (const auto& [i, j] : AssignGainfulPairs(neg, ng, nr)) {
        if (-neg[static_cast<size_t>(i) * nr + j] > 0.0 + kEps &&
            is_distractor(gt.rows[g[i]].object_class))
          remove_tracker[j] = 1;
      }
    }

    // ground truth kept: conf != 0 (TrackEval's zero_marked, truncated to int) and, except MOT15,
    // the pedestrian class
    keep_gt.clear();
    keep_tr.clear();
    for (int i = 0; i < ng; ++i) {
      const mot::MotRow& row = gt.rows[g[i]];
      const bool zero_marked = static_cast<long long>(row.conf) == 0;
      const bool keep =
          remove_distractors ? (!zero_marked && row.object_class == kPedestrian) : !zero_marked;
      if (keep) keep_gt.push_back(i);
    }
    for (int j = 0; j < nr; ++j)
      if (!remove_tracker[j]) keep_tr.push_back(j);

    // the nonzero IoUs of the kept dets (NaN included: it is not zero)
    data.overlap_begin[t] = data.overlaps.size();
    for (size_t a = 0; a < keep_gt.size(); ++a) {
      for (size_t b = 0; b < keep_tr.size(); ++b) {
        const double iou = sim[static_cast<size_t>(keep_gt[a]) * nr + keep_tr[b]];
        if (!(iou == 0.0)) data.overlaps.push_back({static_cast<int>(a), static_cast<int>(b), iou});
      }
    }
    for (int i : keep_gt) {
      gt_raw_ids[t].push_back(gt.rows[g[i]].id);
      data.gt_rows[t].push_back(g[i]);
      all_gt_ids.push_back(gt.rows[g[i]].id);
    }
    for (int j : keep_tr) {
      tr_raw_ids[t].push_back(result.rows[r[j]].id);
      all_tr_ids.push_back(result.rows[r[j]].id);
    }
    data.num_gt_dets += static_cast<int>(keep_gt.size());
    data.num_tracker_dets += static_cast<int>(keep_tr.size());
  }

  data.overlap_begin[num_stored] = data.overlaps.size();
  data.overlaps.shrink_to_fit();

  // relabel ids so that there are no empty ids
  const auto gt_map = ContiguousIds(all_gt_ids);
  const auto tr_map = ContiguousIds(all_tr_ids);
  data.gt_original_ids = all_gt_ids;
  data.tracker_original_ids = all_tr_ids;
  data.num_gt_ids = static_cast<int>(all_gt_ids.size());
  data.num_tracker_ids = static_cast<int>(all_tr_ids.size());
  for (int t = 0; t < num_stored; ++t) {
    for (long long id : gt_raw_ids[t]) data.gt_ids[t].push_back(gt_map.at(id));
    for (long long id : tr_raw_ids[t]) data.tracker_ids[t].push_back(tr_map.at(id));
  }
  return data;
}

}  // namespace ldt::metrics
