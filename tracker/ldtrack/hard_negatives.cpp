#include "tracker/ldtrack/hard_negatives.h"

#include <algorithm>
#include <vector>

#include "tracker/core/box.h"
#include "tracker/ldtrack/box_ops.h"

namespace ldt::tracker::ldtrack {
namespace {

// true when `box` overlaps no person by IoU >= max_iou
bool FarFromEveryPerson(const Box& box, const std::vector<Box>& people, double max_iou) {
  if (box.Area() <= 0.0) return false;
  for (const Box& p : people) {
    if (IoU(box, p) >= max_iou) return false;
  }
  return true;
}

// `b` widened by half its width on each side (two people this close can share one false box)
Box Widened(const Box& b) {
  return Box{b.left - 0.5 * b.width, b.top, 2.0 * b.width, b.height};
}

// the top, bottom, left or right part (side 0-3) of `b` covering `share` of it
Box Fragment(const Box& b, int side, double share) {
  switch (side) {
    case 0:
      return Box{b.left, b.top, b.width, share * b.height};
    case 1:
      return Box{b.left, b.Bottom() - share * b.height, b.width, share * b.height};
    case 2:
      return Box{b.left, b.top, share * b.width, b.height};
    default:
      return Box{b.Right() - share * b.width, b.top, share * b.width, b.height};
  }
}

}  // namespace

torch::Tensor HardNegativeBoxes(const torch::Tensor& gt, int count, double max_iou,
                                std::mt19937_64& rng) {
  std::vector<Box> people;
  const auto g = gt.to(torch::kCPU).to(torch::kDouble).contiguous().view({-1, 4});
  for (int64_t i = 0; i < g.size(0); ++i) people.push_back(CxcywhToBox(g[i]));
  std::vector<Box> chosen;
  if (count > 0 && !people.empty()) {
    std::vector<Box> unions;
    for (size_t i = 0; i < people.size(); ++i) {
      for (size_t j = i + 1; j < people.size(); ++j) {
        const Box& a = people[i];
        const Box& b = people[j];
        if (IoU(Widened(a), Widened(b)) <= 0.0) continue;  // not standing close
        const Box u =
            Box::FromCorners(std::min(a.left, b.left), std::min(a.top, b.top),
                             std::max(a.Right(), b.Right()), std::max(a.Bottom(), b.Bottom()));
        if (FarFromEveryPerson(u, people, max_iou)) unions.push_back(u);
      }
    }
    std::shuffle(unions.begin(), unions.end(), rng);
    const size_t want_unions = std::min(unions.size(), static_cast<size_t>((count + 1) / 2));
    chosen.assign(unions.begin(), unions.begin() + static_cast<std::ptrdiff_t>(want_unions));
    std::uniform_int_distribution<size_t> person(0, people.size() - 1);
    std::uniform_int_distribution<int> side(0, 3);
    std::uniform_real_distribution<double> share(0.25, 0.45);
    for (int attempt = 0; static_cast<int>(chosen.size()) < count && attempt < 4 * count;
         ++attempt) {
      const Box f = Fragment(people[person(rng)], side(rng), share(rng));
      if (FarFromEveryPerson(f, people, max_iou)) chosen.push_back(f);
    }
  }
  auto out = torch::empty({static_cast<int64_t>(chosen.size()), 4}, torch::kFloat);
  for (size_t k = 0; k < chosen.size(); ++k) {
    const Box& b = chosen[k];
    const auto row = static_cast<int64_t>(k);
    out[row][0] = static_cast<float>(b.CenterX());
    out[row][1] = static_cast<float>(b.CenterY());
    out[row][2] = static_cast<float>(b.width);
    out[row][3] = static_cast<float>(b.height);
  }
  return out;
}

}  // namespace ldt::tracker::ldtrack
