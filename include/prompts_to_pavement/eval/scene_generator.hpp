#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "prompts_to_pavement/world/result.hpp"
#include "prompts_to_pavement/world/scenario.hpp"

namespace p2p::eval {

/// The scene families `generateScenes` draws from:
///   static_blocker  one vehicle or barrier fully in the lane or half on the shoulder;
///   shoulder_parked a vehicle parked on the shoulder (the baseline passes, no agents);
///   closure         a taper of cones or barriers, or two blockers in a row;
///   oncoming        a blocker with an oncoming car timed to meet the car at it;
///   pedestrian      a pedestrian standing in the lane who walks off after a while;
///   slow_traffic    a cyclist or car ahead in the lane, driving on;
///   curve           a bend of 10–45° or an S-curve, with or without a blocker on it;
///   three_lane      two lanes of the car's direction, one or both blocked;
///   closed          every lane blocked, shoulders too (the operator's case);
///   traffic_side    a static_blocker, oncoming, closure or shoulder_parked scene in left-hand
///                   traffic, with our lane as the map's backward lane, or both;
///   four_lane       2+2 (or 1+2) lanes: our lane blocked with the lane of ours on its right
///                   or left free, or every lane of ours blocked; sometimes oncoming traffic
///                   timed to meet the car there, sometimes left-hand traffic;
///   moving_blocker  a vehicle in the lane that drives off at a random time (perhaps while
///                   the car passes it), or one ahead that breaks down in the lane;
///   invading_oncoming one or two oncoming cars cutting 0.5–0.8 m into our lane on a right
///                   bend of 25–40°, timed to meet the car there;
///   cyclist_group   two to four cyclists a few metres apart at 2–4 m/s in our lane,
///                   sometimes with oncoming cars;
///   end_on_vehicles a car standing in our lane and one or two more beyond it, turned up to
///                   15°, seen end-on, with the oncoming lane free;
///   sharp_bend      one bend of 20–90°, as an arc or a sharp vertex the road rounds, clear or
///                   with a vehicle parked in our lane on it or after it;
///   staggered_closure our lane closed, then the oncoming lane 24–45 m on (the car returns
///                   between: a pass) or 2–8 m on (no room to return: the operator);
///   lane_width      lanes 2.75 to 3.75 m wide: a blocker anywhere across our lane, or a car
///                   parked on a wide shoulder;
///   angled_blocker  a blocker in our lane turned up to 0.4 rad from the road, its corner
///                   leaving room to pass beside it, or (a fifth) a long vehicle turned
///                   across the road leaving none (the operator's case).
const std::vector<std::string>& sceneFamilies();

/// `count` scenes from `seed`, deterministic: scene i depends only on (seed, i, family), so
/// a longer run starts with the scenes of a shorter one. With an empty family the families
/// take turns, as do those of a comma-separated `family` list. Each scene's `expect` follows
/// from its geometry: the baseline passes when
/// the lanes of its direction leave room for the car beside every obstacle that stays, or
/// a standing pedestrian leaves before the car has waited long; the agents succeed when
/// some lane or shoulder leaves room, and call the operator when none does.
world::Result<std::vector<world::Scenario>> generateScenes(int count, std::uint64_t seed,
                                                           const std::string& family = "");

}  // namespace p2p::eval
