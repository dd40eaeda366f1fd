#pragma once
// Writing MOTChallenge rows: the one print precision of every file this project writes (boxes
// %.2f px, scores %.4f, visibility %.4f) and the ground-truth class rule.
#include <string>

#include "tracker/core/box.h"

namespace ldt::mot {

/// MOTChallenge class of a pedestrian row, and of a distractor (a person too occluded to count:
/// TrackEval removes tracker boxes matched to it and scores neither hit nor miss).
constexpr int kPedestrianClass = 1;
constexpr int kDistractorClass = 8;

/// The ground-truth class of a person seen with `visibility` (0..1): a distractor below
/// `min_visibility`, a pedestrian otherwise. Distractor rows are written with conf 0.
inline int GroundTruthClass(double visibility, double min_visibility) {
  return visibility < min_visibility ? kDistractorClass : kPedestrianClass;
}

/// Appends a tracker result / detection row "frame,id,left,top,width,height,score,-1,-1,-1\n"
/// (frame 1-based, box in px).
void AppendResultRow(std::string* out, int frame, long long id, const tracker::Box& box,
                     double score);

/// Appends a ground-truth row "frame,id,left,top,width,height,conf,class,visibility\n" with conf 0
/// for distractors and 1 otherwise.
void AppendGroundTruthRow(std::string* out, int frame, long long id, const tracker::Box& box,
                          int object_class, double visibility);

/// A value printed with `decimals` and read back, as the writers store it (so online runs and
/// runs from written files agree to the bit).
double RoundAsWritten(double value, int decimals);

}  // namespace ldt::mot
