// The perturbed copies of the perceived world that a patch is rolled out in.
#include <cmath>
#include <random>

#include "prompts_to_pavement/verify/verifier.hpp"
#include "random_draws.hpp"
#include "unseen_traffic.hpp"

namespace p2p::verify {
namespace {

using geometry::Vec2;

/// Copy seeds from the verification's seed (splitmix64), so each copy draws the same
/// numbers whichever thread runs it and however many copies there are.
std::uint64_t copySeed(std::uint64_t seed, int index) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * static_cast<std::uint64_t>(index + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

/// The unit vector to the left of `heading_rad`.
Vec2 across(double heading_rad) {
  return {-std::sin(heading_rad), std::cos(heading_rad)};
}

/// Varies what perception is unsure of in `object`, seen from `viewpoint` (where the car
/// stood at the failure). A LiDAR return bounds the face it hits, so every face turned toward
/// the car stays where it was seen and only the hidden sides of the box reach further: the
/// far end by up to `unseen_extra_length_m` when it was not seen, else by the station
/// uncertainty of the track; the far side of an object beside the car by up to
/// `max_width_growth` of its width. An object ahead of or behind the car shows its end face
/// with both lateral edges, so its width is as seen. A moving object's speed varies both
/// ways: it is a prediction, not a seen face.
void perturbHiddenSides(PerceivedObject& object, const Vec2& viewpoint,
                        const CopySettings& settings, std::mt19937_64& rng) {
  const Vec2 a = geometry::headingVector(object.heading_rad);
  const Vec2 n = across(object.heading_rad);
  const Vec2 to_car = viewpoint - object.position;
  const double car_along = to_car.dot(a);
  const double car_across = to_car.dot(n);
  const bool beside = std::abs(car_along) < 0.5 * object.length_m;
  const double extra_length = object.far_end_seen
                                  ? std::abs(detail::normal(rng, object.station_std_m))
                                  : detail::uniform(rng, 0.0, settings.unseen_extra_length_m);
  const double away_along = car_along <= 0.0 ? 1.0 : -1.0;
  object.position += away_along * 0.5 * extra_length * a;
  object.length_m += extra_length;
  if (beside) {
    const double extra_width =
        detail::uniform(rng, 0.0, settings.max_width_growth) * object.width_m;
    const double away_across = car_across <= 0.0 ? 1.0 : -1.0;
    object.position += away_across * 0.5 * extra_width * n;
    object.width_m += extra_width;
  }
  if (object.velocity.norm() > 0.0) {
    object.velocity += detail::normal(rng, object.speed_std_m_s) * a;
  }
}

}  // namespace

std::vector<WorldCopy> makeCopies(const PerceivedWorld& world,
                                  const std::vector<std::string>& lanes,
                                  const CopySettings& settings) {
  std::vector<WorldCopy> copies;
  for (int index = 0; index < settings.copies; ++index) {
    WorldCopy copy;
    copy.index = index;
    copy.seed = copySeed(settings.seed, index);
    copy.objects = world.objects;
    if (index == 0) {
      copy.reaction_delay_s = settings.nominal_reaction_delay_s;
      copies.push_back(std::move(copy));
      continue;
    }
    std::mt19937_64 rng(copy.seed);
    copy.reaction_delay_s =
        detail::uniform(rng, settings.min_reaction_delay_s, settings.max_reaction_delay_s);
    for (PerceivedObject& object : copy.objects) {
      perturbHiddenSides(object, geometry::position(world.ego), settings, rng);
    }
    if (settings.unseen_traffic) detail::addUnseenTraffic(copy, world, lanes, settings, rng);
    copies.push_back(std::move(copy));
  }
  return copies;
}

}  // namespace p2p::verify
