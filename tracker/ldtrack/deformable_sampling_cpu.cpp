#include "tracker/ldtrack/deformable_sampling_cpu.h"

#include <ATen/Parallel.h>

#include <cmath>
#include <initializer_list>

#include "common/error.h"

namespace ldt::tracker::ldtrack {
namespace {

/// Adds weight times the bilinear sample at pixel coordinates (x, y) (pixel centres at integers)
/// of one level's head slice to acc[0, dh). `base` is the level's (0, 0) token of this head;
/// `pixel_stride` is the float distance between neighbouring tokens. kDh > 0 fixes dh at compile
/// time (the inner loop unrolls and vectorises); 0 reads it from `dh`. Every element sees the same
/// additions in the same order either way, so both give identical floats.
template <int kDh>
inline void AccumulateBilinear(const float* __restrict base, int64_t height, int64_t width,
                               int64_t pixel_stride, int64_t dh, float x, float y, float weight,
                               float* __restrict acc) {
  // all four corners lie outside unless -1 < x < width and -1 < y < height (false for NaN)
  if (!(x > -1.0f && x < static_cast<float>(width) && y > -1.0f &&
        y < static_cast<float>(height))) {
    return;
  }
  const float x_floor = std::floor(x), y_floor = std::floor(y);
  const int64_t x0 = static_cast<int64_t>(x_floor), y0 = static_cast<int64_t>(y_floor);
  const float fx = x - x_floor, fy = y - y_floor;
  const float corner_weight[4] = {(1.0f - fx) * (1.0f - fy), fx * (1.0f - fy), (1.0f - fx) * fy,
                                  fx * fy};
  const int64_t corner_x[4] = {x0, x0 + 1, x0, x0 + 1};
  const int64_t corner_y[4] = {y0, y0, y0 + 1, y0 + 1};
  const int64_t n = kDh > 0 ? kDh : dh;
  for (int k = 0; k < 4; ++k) {
    if (corner_x[k] < 0 || corner_x[k] >= width || corner_y[k] < 0 || corner_y[k] >= height) {
      continue;
    }
    const float* __restrict src = base + (corner_y[k] * width + corner_x[k]) * pixel_stride;
    const float c = weight * corner_weight[k];
    for (int64_t d = 0; d < n; ++d) acc[d] += c * src[d];
  }
}

/// The per-row work of SampleAndSum for rows [begin, end) of (b * Lq + q). With a fixed width
/// (kDh > 0) each head's sum over levels and points is kept in a local array and stored once;
/// the generic width sums into the output row itself.
template <int kDh, typename LocationFn>
void SampleRows(int64_t begin, int64_t end, const float* v, const float* wt, float* o,
                const std::vector<LevelShape>& shapes, const std::vector<int64_t>& starts,
                int64_t queries, int64_t tokens, int64_t heads, int64_t dh, int64_t levels,
                int64_t points, LocationFn& location) {
  float local[kDh > 0 ? kDh : 1];
  const int64_t pixel_stride = heads * dh;
  for (int64_t bq = begin; bq < end; ++bq) {
    const int64_t b = bq / queries;
    for (int64_t m = 0; m < heads; ++m) {
      const int64_t row = bq * heads + m;
      const float* row_weight = wt + row * levels * points;
      float* row_out = o + row * dh;
      float* acc = kDh > 0 ? local : row_out;
      for (int64_t d = 0; d < dh; ++d) acc[d] = 0.0f;
      for (int64_t l = 0; l < levels; ++l) {
        const int64_t h = shapes[l].height, w = shapes[l].width;
        const float* base = v + ((b * tokens + starts[l]) * heads + m) * dh;
        for (int64_t p = 0; p < points; ++p) {
          float lx = 0.0f, ly = 0.0f;
          location(row, l, p, &lx, &ly);
          // grid_sample, align_corners = false: 0 is the left edge, pixel centres at i + 0.5
          const float x = lx * static_cast<float>(w) - 0.5f;
          const float y = ly * static_cast<float>(h) - 0.5f;
          AccumulateBilinear<kDh>(base, h, w, pixel_stride, dh, x, y, row_weight[l * points + p],
                                  acc);
        }
      }
      if constexpr (kDh > 0) {
        for (int64_t d = 0; d < kDh; ++d) row_out[d] = acc[d];
      }
    }
  }
}

/// The shared loop: for each query and head, sums weight times the bilinear sample over levels and
/// points; `location(row, l, p, &x, &y)` gives point p of level l of head row (b * Lq + q) * M + m
/// as (x, y) in [0, 1] of the level.
template <typename LocationFn>
torch::Tensor SampleAndSum(const torch::Tensor& value_in, const std::vector<LevelShape>& shapes,
                           int64_t queries, int64_t levels, int64_t points,
                           const torch::Tensor& weights_in, LocationFn location) {
  const torch::Tensor value = value_in.contiguous();
  const torch::Tensor weights = weights_in.contiguous();
  const int64_t batch = value.size(0), tokens = value.size(1), heads = value.size(2),
                dh = value.size(3);
  LDT_CHECK(levels == static_cast<int64_t>(shapes.size()),
            "levels " << levels << ", shapes " << shapes.size());
  LDT_CHECK(weights.sizes() == torch::IntArrayRef({batch, queries, heads, levels, points}),
            "weights " << weights.sizes());
  std::vector<int64_t> starts;
  int64_t start = 0;
  for (const LevelShape& s : shapes) {
    starts.push_back(start);
    start += s.height * s.width;
  }
  LDT_CHECK(start == tokens, "value has " << tokens << " tokens, shapes " << start);

  torch::Tensor out = torch::empty({batch, queries, heads * dh}, value.options());
  const float* v = value.data_ptr<float>();
  const float* wt = weights.data_ptr<float>();
  float* o = out.data_ptr<float>();
  at::parallel_for(0, batch * queries, 16, [&](int64_t begin, int64_t end) {
    // the small profile's head width (128 / 8) gets an unrolled inner loop; the paper's (288 / 8)
    // and the tiny test profile's (32 / 4) take the generic one
    if (dh == 16) {
      SampleRows<16>(begin, end, v, wt, o, shapes, starts, queries, tokens, heads, dh, levels,
                     points, location);
    } else {
      SampleRows<0>(begin, end, v, wt, o, shapes, starts, queries, tokens, heads, dh, levels,
                    points, location);
    }
  });
  return out;
}

// Both entry points' common checks: value [B, S, M, Dh] and the others, all float CPU tensors.
void CheckFloatCpu(const torch::Tensor& value, std::initializer_list<const torch::Tensor*> others) {
  LDT_CHECK(value.dim() == 4, "value needs 4 dimensions, got " << value.dim());
  auto check = [](const torch::Tensor& t) {
    LDT_CHECK(t.device().is_cpu() && t.scalar_type() == torch::kFloat,
              "the fused sampling core takes float CPU tensors");
  };
  check(value);
  for (const torch::Tensor* t : others) check(*t);
}

}  // namespace

torch::Tensor DeformableAttentionCoreCpu(const torch::Tensor& value,
                                         const std::vector<LevelShape>& shapes,
                                         const torch::Tensor& locations_in,
                                         const torch::Tensor& weights) {
  CheckFloatCpu(value, {&locations_in, &weights});
  LDT_CHECK(locations_in.dim() == 6 && locations_in.size(0) == value.size(0) &&
                locations_in.size(2) == value.size(2) && locations_in.size(5) == 2,
            "locations " << locations_in.sizes() << " for value " << value.sizes());
  const torch::Tensor locations = locations_in.contiguous();
  const float* loc = locations.data_ptr<float>();
  const int64_t levels = locations.size(3), points = locations.size(4);
  return SampleAndSum(value, shapes, locations.size(1), levels, points, weights,
                      [&](int64_t row, int64_t l, int64_t p, float* x, float* y) {
                        const float* xy = loc + ((row * levels + l) * points + p) * 2;
                        *x = xy[0];
                        *y = xy[1];
                      });
}

torch::Tensor DeformableAttentionSampleCpu(const torch::Tensor& value,
                                           const std::vector<LevelShape>& shapes,
                                           const torch::Tensor& reference_in,
                                           const torch::Tensor& offsets_in,
                                           const torch::Tensor& weights) {
  CheckFloatCpu(value, {&reference_in, &offsets_in, &weights});
  LDT_CHECK(offsets_in.dim() == 6 && offsets_in.size(0) == value.size(0) &&
                offsets_in.size(2) == value.size(2) && offsets_in.size(5) == 2,
            "offsets " << offsets_in.sizes() << " for value " << value.sizes());
  const int64_t queries = offsets_in.size(1), heads = offsets_in.size(2),
                levels = offsets_in.size(3), points = offsets_in.size(4);
  const int64_t ref_dim = reference_in.size(-1);
  LDT_CHECK(reference_in.dim() == 3 && reference_in.size(0) == value.size(0) &&
                reference_in.size(1) == queries && (ref_dim == 2 || ref_dim == 4),
            "reference " << reference_in.sizes() << " for " << queries << " queries");
  const torch::Tensor reference = reference_in.contiguous();
  const torch::Tensor offsets = offsets_in.contiguous();
  const float* ref = reference.data_ptr<float>();
  const float* off = offsets.data_ptr<float>();
  const float point_count = static_cast<float>(points);
  // the same float operations, in the same order, as DeformableAttentionImpl's tensor path
  return SampleAndSum(value, shapes, queries, levels, points, weights,
                      [&](int64_t row, int64_t l, int64_t p, float* x, float* y) {
                        const float* r = ref + (row / heads) * ref_dim;
                        const float* d = off + ((row * levels + l) * points + p) * 2;
                        if (ref_dim == 2) {  // offsets in tokens of the level
                          *x = r[0] + d[0] / static_cast<float>(shapes[l].width);
                          *y = r[1] + d[1] / static_cast<float>(shapes[l].height);
                        } else {  // offsets in fractions of half the box size
                          *x = r[0] + d[0] / point_count * r[2] * 0.5f;
                          *y = r[1] + d[1] / point_count * r[3] * 0.5f;
                        }
                      });
}

}  // namespace ldt::tracker::ldtrack
