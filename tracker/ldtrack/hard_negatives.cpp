#include "tracker/ldtrack/hard_negatives.h"

#include <algorithm>
#include <array>
#include <utility>
#include <vector>

namespace ldt::tracker::ldtrack {
namespace {

using Xyxy = std::array<double, 4>;

double Area(const Xyxy& b) {
  return std::max(0.0, b[2] - b[0]) * std::max(0.0, b[3] - b[1]);
}

double Intersection(const Xyxy& a, const Xyxy& b) {
  return Area(
      {std::max(a[0], b[0]), std::max(a[1], b[1]), std::min(a[2], b[2]), std::min(a[3], b[3])});
}

double Iou(const Xyxy& a, const Xyxy& b) {
  const double inter = Intersection(a, b);
  const double uni = Area(a) + Area(b) - inter;
  return uni > 0.0 ? inter / uni : 0.0;
}

// true when `box` overlaps no person by IoU >= max_iou
bool FarFromEveryPerson(const Xyxy& box, const std::vector<Xyxy>& people, double max_iou) {
  if (Area(box) <= 0.0) return false;
  for (const Xyxy& p : people) {
    if (Iou(box, p) >= max_iou) return false;
  }
  return true;
}

// `b` widened by half its width on each side (two people this close can share one false box)
Xyxy Widened(const Xyxy& b) {
  const double w = b[2] - b[0];
  return {b[0] - 0.5 * w, b[1], b[2] + 0.5 * w, b[3]};
}

// the top, bottom, left or right part (side 0-3) of `b` covering `share` of it
Xyxy Fragment(const Xyxy& b, int side, double share) {
  const double w = b[2] - b[0], h = b[3] - b[1];
  switch (side) {
    case 0:
      return {b[0], b[1], b[2], b[1] + share * h};
    case 1:
      return {b[0], b[3] - share * h, b[2], b[3]};
    case 2:
      return {b[0], b[1], b[0] + share * w, b[3]};
    default:
      return {b[2] - share * w, b[1], b[2], b[3]};
  }
}

}  // namespace

torch::Tensor HardNegativeBoxes(const torch::Tensor& gt, int count, double max_iou,
                                std::mt19937_64& rng) {
  std::vector<Xyxy> people;
  const auto g = gt.to(torch::kCPU).to(torch::kDouble).contiguous().view({-1, 4});
  for (int64_t i = 0; i < g.size(0); ++i) {
    const double* v = g[i].data_ptr<double>();
    people.push_back({v[0] - 0.5 * v[2], v[1] - 0.5 * v[3], v[0] + 0.5 * v[2], v[1] + 0.5 * v[3]});
  }
  std::vector<Xyxy> chosen;
  if (count > 0 && !people.empty()) {
    std::vector<Xyxy> unions;
    for (size_t i = 0; i < people.size(); ++i) {
      for (size_t j = i + 1; j < people.size(); ++j) {
        const Xyxy& a = people[i];
        const Xyxy& b = people[j];
        if (Intersection(Widened(a), Widened(b)) <= 0.0) continue;  // not standing close
        const Xyxy u{std::min(a[0], b[0]), std::min(a[1], b[1]), std::max(a[2], b[2]),
                     std::max(a[3], b[3])};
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
      const Xyxy f = Fragment(people[person(rng)], side(rng), share(rng));
      if (FarFromEveryPerson(f, people, max_iou)) chosen.push_back(f);
    }
  }
  auto out = torch::empty({static_cast<int64_t>(chosen.size()), 4}, torch::kFloat);
  for (size_t k = 0; k < chosen.size(); ++k) {
    const Xyxy& b = chosen[k];
    const auto row = static_cast<int64_t>(k);
    out[row][0] = static_cast<float>(0.5 * (b[0] + b[2]));
    out[row][1] = static_cast<float>(0.5 * (b[1] + b[3]));
    out[row][2] = static_cast<float>(b[2] - b[0]);
    out[row][3] = static_cast<float>(b[3] - b[1]);
  }
  return out;
}

}  // namespace ldt::tracker::ldtrack
