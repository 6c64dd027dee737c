#include "prompts_to_pavement/planning/distance_transform.hpp"

#include <cmath>
#include <limits>

namespace p2p::planning {
namespace {

// 1-D squared distance transform of f (lower envelope of parabolas), written into d.
void transform1d(const std::vector<float>& f, int n, std::vector<float>& d, std::vector<int>& v,
                 std::vector<float>& z) {
  const float inf = std::numeric_limits<float>::infinity();
  int k = 0;
  v[0] = 0;
  z[0] = -inf;
  z[1] = inf;
  for (int q = 1; q < n; ++q) {
    if (f[q] == inf) continue;
    if (f[v[k]] == inf) {
      v[k] = q;
      continue;
    }
    float s = ((f[q] + q * q) - (f[v[k]] + v[k] * v[k])) / (2.0f * (q - v[k]));
    while (k > 0 && s <= z[k]) {
      --k;
      s = ((f[q] + q * q) - (f[v[k]] + v[k] * v[k])) / (2.0f * (q - v[k]));
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = inf;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    const float offset = static_cast<float>(q - v[k]);
    d[q] = f[v[k]] == inf ? inf : offset * offset + f[v[k]];
  }
}

}  // namespace

std::vector<float> distanceTransform(const std::vector<bool>& is_source, int width, int height,
                                     float unreachable) {
  const float inf = std::numeric_limits<float>::infinity();
  const int longest = width > height ? width : height;
  std::vector<float> squared(static_cast<size_t>(width) * height);
  std::vector<float> f(longest), d(longest), z(longest + 1);
  std::vector<int> v(longest);
  for (int x = 0; x < width; ++x) {
    for (int y = 0; y < height; ++y) f[y] = is_source[y * width + x] ? 0.0f : inf;
    transform1d(f, height, d, v, z);
    for (int y = 0; y < height; ++y) squared[y * width + x] = d[y];
  }
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) f[x] = squared[y * width + x];
    transform1d(f, width, d, v, z);
    for (int x = 0; x < width; ++x) {
      squared[y * width + x] = d[x] == inf ? unreachable : std::sqrt(d[x]);
    }
  }
  return squared;
}

}  // namespace p2p::planning
