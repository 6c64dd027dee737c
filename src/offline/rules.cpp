#include "prompts_to_pavement/offline/rules.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <optional>
#include <regex>
#include <sstream>

namespace p2p::offline {
namespace {

using nlohmann::json;

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

std::string fixed(double value, int decimals = 1) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(decimals);
  out << value;
  return out.str();
}

double round1(double value) {
  return std::round(value * 10.0) / 10.0;
}

std::string spokenType(const std::string& type) {
  std::string spoken = type;
  std::replace(spoken.begin(), spoken.end(), '_', ' ');
  return spoken;
}

char symbolLetter(const std::string& type) {
  static const std::map<std::string, char> kLetters = {
      {"fire_truck", 'F'}, {"car", 'C'},     {"truck", 'T'}, {"bus", 'B'},
      {"pedestrian", 'P'}, {"cyclist", 'Y'}, {"cone", 'K'},  {"barrier", 'R'}};
  const auto it = kLetters.find(type);
  return it != kLetters.end() ? it->second : 'O';
}

bool isVulnerable(const std::string& type) {
  return type == "pedestrian" || type == "cyclist";
}

// Typical length along the road, to know how far a pass must go beyond the visible rear.
double typicalLength(const std::string& type) {
  static const std::map<std::string, double> kLengths = {
      {"fire_truck", 10.0}, {"truck", 12.0},  {"bus", 12.0}, {"car", 4.5},
      {"pedestrian", 1.0},  {"cyclist", 2.0}, {"cone", 0.5}, {"barrier", 1.0}};
  const auto it = kLengths.find(type);
  return it != kLengths.end() ? it->second : 5.0;
}

}  // namespace

json describeScene(const SceneGeometry& scene, const RuleSettings& settings) {
  const double centre = scene.centre_line_lateral_m;
  const double lane_right = centre - settings.lane_width_m;
  json objects = json::array({{{"symbol", "E"},
                               {"type", "ego"},
                               {"lane", "ego"},
                               {"distance_m", 0},
                               {"lateral_m", 0},
                               {"description", "the ego car, camera position"}}});
  json relations = json::array();
  std::map<char, int> counters;
  std::vector<std::string> blockers;
  std::vector<std::string> near_path;
  std::vector<std::string> oncoming;
  std::string first_blocker_text;
  double first_blocker_distance = 0;
  std::ostringstream checks;
  for (const auto& obstacle : scene.obstacles) {
    const char letter = symbolLetter(obstacle.type);
    const std::string symbol = std::string(1, letter) + std::to_string(++counters[letter]);
    objects.push_back({{"symbol", symbol},
                       {"type", obstacle.type},
                       {"lane", obstacle.lane},
                       {"distance_m", round1(obstacle.distance_m)},
                       {"lateral_m", round1(obstacle.lateral_m)},
                       {"description", spokenType(obstacle.type) + ", " + fixed(obstacle.width_m) +
                                           " m wide, " + fixed(obstacle.height_m) + " m tall"}});
    relations.push_back({{"expression", symbol + " > E"},
                         {"meaning", symbol + " is " + fixed(obstacle.distance_m) + " m ahead"}});
    const bool overlaps_ego_lane = obstacle.right_m < centre && obstacle.left_m > lane_right;
    const bool within_6ft = obstacle.right_m < centre + settings.near_path_m &&
                            obstacle.left_m > lane_right - settings.near_path_m;
    const bool in_range = obstacle.distance_m <= settings.critical_range_m;
    if (overlaps_ego_lane) {
      relations.push_back(
          {{"expression", symbol + " = E"}, {"meaning", symbol + " is in the ego lane"}});
    }
    if (in_range && overlaps_ego_lane && !isVulnerable(obstacle.type)) {
      relations.push_back(
          {{"expression", symbol + " X E"}, {"meaning", symbol + " blocks the ego lane"}});
      blockers.push_back(symbol);
      if (blockers.size() == 1) {
        first_blocker_text = "a " + spokenType(obstacle.type) + " (" + symbol + ")";
        first_blocker_distance = obstacle.distance_m;
      }
    } else if (in_range && within_6ft && isVulnerable(obstacle.type)) {
      relations.push_back({{"expression", symbol + " ~ E"},
                           {"meaning", symbol + " is within 6 ft of the ego lane"}});
      near_path.push_back(symbol);
    }
    if (obstacle.lane == "oncoming") oncoming.push_back(symbol);
    checks << symbol << ": base row " << obstacle.box.y + obstacle.box.height << " maps to "
           << fixed(obstacle.distance_m) << " m; spans lateral " << fixed(obstacle.right_m)
           << " .. " << fixed(obstacle.left_m) << " m (" << obstacle.lane << " lane). ";
  }

  const bool is_critical = !blockers.empty() || !near_path.empty();
  int confidence = 90;
  if (!blockers.empty()) {
    confidence = static_cast<int>(std::lround(95.0 - 0.25 * first_blocker_distance));
  }
  if (!scene.centre_line_seen) confidence -= 15;
  confidence = std::clamp(confidence, 40, 95);

  std::ostringstream verification;
  verification << "Checked " << scene.obstacles.size() << " obstacle(s) against the lanes; "
               << "the yellow centre line lies " << fixed(centre) << " m to the "
               << (centre >= 0 ? "left" : "right")
               << (scene.centre_line_seen ? "" : " (assumed: centre line not seen)") << ". "
               << checks.str();

  const std::string oncoming_text =
      oncoming.empty()
          ? "the oncoming lane is clear"
          : "oncoming lane occupied by " + std::to_string(oncoming.size()) + " road user(s)";
  std::string explanation;
  if (!blockers.empty()) {
    explanation = "The ego lane is blocked by " + first_blocker_text + " " +
                  fixed(first_blocker_distance) +
                  " m ahead, standing still in the lane for an unknown time; no path exists "
                  "within the ego lane, so the behavior tree failed. In view, " +
                  oncoming_text + ".";
  } else if (!near_path.empty()) {
    explanation = "A vulnerable road user (" + near_path.front() +
                  ") is within 6 ft of the ego lane; its path may cross ours.";
  } else {
    explanation = "No road user or obstacle is on or within 6 ft of the ego lane within " +
                  fixed(settings.critical_range_m, 0) +
                  " m; the failure is not explained by the scene.";
  }
  std::ostringstream description;
  description << "Two-lane road, ego lane right of the yellow centre line. ";
  if (scene.obstacles.empty()) description << "No obstacles detected. ";
  for (size_t i = 1; i < objects.size(); ++i) {
    description << objects[i]["symbol"].get<std::string>() << " " << spokenType(objects[i]["type"])
                << " at " << fixed(objects[i]["distance_m"].get<double>()) << " m in the "
                << objects[i]["lane"].get<std::string>() << " lane. ";
  }
  description << "Seen by a rule-based reference backend (classical vision, no neural model).";

  return {{"objects", objects},
          {"relations", relations},
          {"verification", verification.str()},
          {"confidence", confidence},
          {"isCritical", is_critical},
          {"issueExplanation", explanation},
          {"sceneDescription", description.str()}};
}

json planFromScene(const json& descriptor_answer, const std::string& operator_instruction,
                   const RuleSettings& settings) {
  const std::string instruction = lower(operator_instruction);
  const json objects = descriptor_answer.value("objects", json::array());
  std::optional<json> blocker;
  for (const auto& object : objects) {
    if (!object.is_object() || object.value("symbol", "") == "E") continue;
    const std::string lane = object.value("lane", "");
    if (lane == "ego" && !blocker) blocker = object;
  }
  auto stop_plan = [](const std::string& why) {
    return json{{"reasoning", why}, {"subgoals", {"Stop the car.", "Request an operator: " + why}}};
  };
  if (instruction.find("pull over") != std::string::npos) {
    return json{{"reasoning",
                 "the operator asked to pull over: leave the lane onto the shoulder "
                 "and stop there."},
                {"subgoals",
                 {"Set the lane policy to allow_shoulder.", "Pull over onto the shoulder.",
                  "Stop the car."}}};
  }
  if (instruction.find("stop") != std::string::npos ||
      instruction.find("operator") != std::string::npos) {
    return stop_plan("the operator asked to stop.");
  }
  if (!blocker) {
    return stop_plan("the scene is critical but no obstacle blocks the ego lane.");
  }

  const std::string type = spokenType(blocker->value("type", "obstacle"));
  const double distance = blocker->value("distance_m", 0.0);
  const int backup_m = distance < settings.maneuver_room_m
                           ? static_cast<int>(std::ceil(settings.maneuver_room_m - distance))
                           : 0;
  const int pass_m = static_cast<int>(std::lround(
      distance + backup_m + typicalLength(blocker->value("type", "")) + settings.pass_margin_m));
  const int check_m = static_cast<int>(pass_m + settings.clear_check_extra_m);
  const bool use_shoulder = instruction.find("shoulder") != std::string::npos;
  const std::string policy = use_shoulder ? "allow_shoulder" : "allow_oncoming";
  const std::string target = use_shoulder ? "shoulder" : "oncoming lane";
  // One forward frame cannot tell what comes from behind or beyond the view: always wait
  // for the target lane to be clear instead of failing on the first look.
  const std::string check =
      "Wait until the " + target + " is clear for " + std::to_string(check_m) + " m.";
  json subgoals = json::array();
  std::string reasoning = "The " + type + " blocks the ego lane " + fixed(distance) + " m ahead; ";
  if (backup_m > 0) {
    subgoals.push_back("Back up " + std::to_string(backup_m) + " m at " +
                       fixed(settings.backup_speed_mps) + " m/s to make room to steer around the " +
                       type + ".");
    reasoning += "it is too close to steer around, so back up first, then ";
  }
  subgoals.push_back("Set the lane policy to " + policy + ".");
  subgoals.push_back(check);
  subgoals.push_back("Change to the " + target + " and drive " + std::to_string(pass_m) + " m at " +
                     fixed(settings.pass_speed_mps, 0) + " m/s to pass the " + type + ".");
  subgoals.push_back("Return to the ego lane.");
  subgoals.push_back("Restore the keep_lane lane policy.");
  reasoning += "pass it in the " + target + " once that is clear, then return.";
  return json{{"reasoning", reasoning}, {"subgoals", subgoals}};
}

namespace {

/// What a sub-goal says, by port meaning.
struct Hints {
  std::map<std::string, std::string> values;  ///< meaning -> value text
};

/// The meaning of a port, from its name.
std::string portMeaning(const std::string& port_name) {
  const std::string name = lower(port_name);
  if (name.find("policy") != std::string::npos) return "policy";
  if (name.find("lane") != std::string::npos) return "lane";
  if (name.find("speed") != std::string::npos || name.find("velocity") != std::string::npos) {
    return "speed";
  }
  // Look-behind stretches and time allowances keep their defaults.
  if (name.find("behind") != std::string::npos || name.find("allowance") != std::string::npos) {
    return "";
  }
  if (name.find("dist") != std::string::npos || name.find("range") != std::string::npos ||
      name.find("length") != std::string::npos) {
    return "distance";
  }
  if (name.find("duration") != std::string::npos || name.find("sec") != std::string::npos ||
      name.find("time") != std::string::npos) {
    return "duration";
  }
  if (name.find("reason") != std::string::npos || name.find("message") != std::string::npos ||
      name.find("text") != std::string::npos) {
    return "reason";
  }
  return "";
}

// Allowed values of an enumerated port ("a|b|c"), empty when it is not enumerated.
std::vector<std::string> allowedValues(const agents::CatalogPort& port) {
  std::vector<std::string> values;
  for (const auto& [key, text] : port.constraints) {
    if (key.find("value") == std::string::npos && key.find("enum") == std::string::npos) continue;
    std::stringstream items(text);
    std::string item;
    while (std::getline(items, item, '|')) values.push_back(item);
  }
  return values;
}

// Matches a lane word to a port's allowed values (ids, or left/right style names).
std::optional<std::string> laneValue(const std::string& lane,
                                     const std::vector<std::string>& allowed) {
  if (allowed.empty()) return lane;
  static const std::map<std::string, std::vector<std::string>> kSynonyms = {
      {"oncoming", {"oncoming", "left", "opposite"}},
      {"ego", {"ego", "right", "own", "original"}},
      {"shoulder", {"shoulder"}}};
  for (const auto& synonym : kSynonyms.at(lane)) {
    for (const auto& value : allowed) {
      if (lower(value) == synonym) return value;
    }
  }
  return std::nullopt;
}

std::string clampToRange(const agents::CatalogPort& port, double value) {
  const std::string min_text = port.constraint("min");
  const std::string max_text = port.constraint("max");
  if (!min_text.empty()) value = std::max(value, std::stod(min_text));
  if (!max_text.empty()) value = std::min(value, std::stod(max_text));
  const bool is_integer = port.type.find("int") != std::string::npos;
  return is_integer ? std::to_string(static_cast<long>(std::lround(value))) : fixed(value);
}

std::string escapeAttribute(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '"':
        out += "&quot;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

/// A leaf element `<ID port="value" .../>` using the catalog's port names; nullopt when the
/// catalog has no such node.
std::optional<std::string> leaf(const std::vector<agents::CatalogNode>& catalog,
                                const std::string& id, const Hints& hints) {
  const auto node = std::find_if(catalog.begin(), catalog.end(),
                                 [&](const agents::CatalogNode& n) { return n.id == id; });
  if (node == catalog.end()) return std::nullopt;
  std::string xml = "<" + id;
  for (const auto& port : node->ports) {
    if (port.direction == "out") continue;
    const auto hint = hints.values.find(portMeaning(port.name));
    if (hint == hints.values.end()) continue;
    std::optional<std::string> value = hint->second;
    if (hint->first == "lane") value = laneValue(hint->second, allowedValues(port));
    if (hint->first == "distance" || hint->first == "duration" || hint->first == "speed") {
      value = clampToRange(port, std::stod(hint->second));
    }
    if (hint->first == "policy") {
      const auto allowed = allowedValues(port);
      if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), *value) == allowed.end()) {
        value.reset();
      }
    }
    if (value) xml += " " + port.name + "=\"" + escapeAttribute(*value) + "\"";
  }
  return xml + "/>";
}

std::optional<std::string> firstMatch(const std::string& text, const std::regex& pattern,
                                      int group = 1) {
  std::smatch match;
  if (!std::regex_search(text, match, pattern)) return std::nullopt;
  return match[group].str();
}

bool contains(const std::string& text, const char* word) {
  return text.find(word) != std::string::npos;
}

}  // namespace

json generateSubtree(const std::string& subgoal, const std::vector<agents::CatalogNode>& catalog) {
  const std::string text = lower(subgoal);
  static const std::regex kPolicy(R"((keep_lane|allow_oncoming|allow_shoulder))");
  static const std::regex kLaneWord(R"((oncoming|ego|shoulder))");
  static const std::regex kLaneChange(
      R"((?:change|return|move|merge|go back|switch)\w*(?: back)? (?:in)?to the (oncoming|ego|shoulder))");
  static const std::regex kDistance(R"((\d+(?:\.\d+)?) ?m(?![/\w]))");
  static const std::regex kDuration(R"((\d+(?:\.\d+)?) ?(?:s|sec|seconds)\b)");
  static const std::regex kSpeed(R"((\d+(?:\.\d+)?) ?m/s)");

  Hints hints;
  if (auto policy = firstMatch(text, kPolicy)) hints.values["policy"] = *policy;
  if (auto lane = firstMatch(text, kLaneWord)) hints.values["lane"] = *lane;
  if (auto distance = firstMatch(text, kDistance)) hints.values["distance"] = *distance;
  if (auto duration = firstMatch(text, kDuration)) hints.values["duration"] = *duration;
  if (auto speed = firstMatch(text, kSpeed)) hints.values["speed"] = *speed;
  hints.values["reason"] = subgoal;

  std::vector<std::string> steps;
  auto add = [&](const std::string& id, const Hints& with) {
    if (auto element = leaf(catalog, id, with)) steps.push_back(*element);
  };
  if (hints.values.count("policy") != 0 && contains(text, "policy")) add("SetLanePolicy", hints);
  if (contains(text, "clear") && contains(text, "wait until")) {
    Hints wait_hints;
    wait_hints.values["duration"] = "1.0";
    const auto check = leaf(catalog, "IsLaneClear", hints);
    const auto wait = leaf(catalog, "Wait", wait_hints);
    if (check && wait) {
      steps.push_back("<RetryUntilSuccessful num_attempts=\"60\"><Fallback>" + *check +
                      "<ForceFailure>" + *wait +
                      "</ForceFailure></Fallback></RetryUntilSuccessful>");
    }
  } else if (contains(text, "clear") &&
             (contains(text, "check") || contains(text, "verify") || contains(text, "ensure"))) {
    add("IsLaneClear", hints);
  }
  if (contains(text, "stop")) add("Stop", hints);
  if (auto target = firstMatch(text, kLaneChange)) {
    // The lane change keeps its own manoeuvre length; a distance in the sub-goal is the
    // drive that follows.
    Hints lane_hints;
    lane_hints.values["lane"] = *target;
    add("ChangeLane", lane_hints);
  }
  if (contains(text, "drive") && hints.values.count("distance") != 0) {
    add("DriveOnHeading", hints);
  }
  if (contains(text, "back up") || contains(text, "reverse")) add("BackUp", hints);
  if (contains(text, "pull over")) add("PullOver", hints);
  if (contains(text, "speed limit") || contains(text, "slow down")) add("SetSpeedLimit", hints);
  if (contains(text, "wait") && !contains(text, "wait until") &&
      hints.values.count("duration") != 0) {
    add("Wait", hints);
  }
  if (contains(text, "operator")) add("RequestOperator", hints);

  if (steps.empty()) {
    // No rule understands the sub-goal: the safe reading is to stop and ask for help.
    Hints help;
    help.values["reason"] = "no rule of the reference backend matches the sub-goal: " + subgoal;
    add("RequestOperator", help);
    if (steps.empty()) add("Stop", help);
  }
  std::string body = steps.size() == 1 ? steps.front() : "";
  if (steps.size() > 1) {
    body = "<Sequence>";
    for (const auto& step : steps) body += step;
    body += "</Sequence>";
  }
  return json{{"xml", "<BehaviorTree ID=\"SubGoal\">" + body + "</BehaviorTree>"}};
}

}  // namespace p2p::offline
