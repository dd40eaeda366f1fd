#pragma once
// MOTChallenge text files (ground truth gt.txt and tracker results <seq>.txt), read with
// validation. Row: frame, id, left, top, width, height, conf, class|x, visibility|y, z  (px,
// 1-based frames).
#include <filesystem>
#include <string>
#include <vector>

#include "tracker/core/box.h"

namespace ldt::mot {

/// Which kind of file is read: ground truth needs 8..10 columns, results 6..10, detections
/// (MOTChallenge det/det.txt: frame,id,left,top,width,height,score[,x,y,z], ids usually -1, so
/// repeated ids are allowed) 7..10.
enum class MotFileKind { kGroundTruth, kResult, kDetections };

/// One row of a MOTChallenge file, as TrackEval reads it.
struct MotRow {
  long long id = 0;          // object / track id as written
  tracker::Box box;          // px
  double conf = 1.0;         // column 7 (gt: 0 = ignore); results with 6 columns get 1
  double visibility = -1.0;  // column 9 when present (gt visibility ratio), else -1
  int frame = 0;             // 1-based timestep
  int object_class =
      1;         // column 8 truncated to int (TrackEval's class); results with < 8 columns get 1
  int line = 0;  // 1-based line number in the file
};

/// All rows of one file, in file order.
struct MotFile {
  std::string path;  // for messages
  std::vector<MotRow> rows;
  int max_frame = 0;  // largest frame seen (0 when empty)
};

/// Parses MOTChallenge text. `name` is used in messages ("<name>:<line>: ..."). Comma-separated
/// (whitespace-separated rows are accepted too); blank lines are skipped; a trailing empty field is
/// dropped like TrackEval's reader. Throws ldt::InputError for a malformed row, a frame < 1, a
/// negative width/height, a NaN/inf value, a non-integer frame or id, or (not for detections) an id
/// repeated in one frame.
MotFile ParseMotText(const std::string& text, const std::string& name, MotFileKind kind);

/// The indices of file.rows in frame order, file order within a frame. A counting sort when the
/// frames are dense (the largest frame at most 4 x the rows), else a stable sort: memory follows
/// the rows either way, never the largest frame number alone.
std::vector<int> RowsInFrameOrder(const MotFile& file);

/// Reads and parses a file (see ParseMotText). An empty file is valid (no rows).
MotFile ReadMotFile(const std::filesystem::path& path, MotFileKind kind);

}  // namespace ldt::mot
