#include "prompts_to_pavement/world/vehicle.hpp"

#include <cmath>

#include "prompts_to_pavement/world/yaml_reader.hpp"

namespace p2p::world {

double VehicleParams::minTurningRadius() const {
  return wheelbase_m / std::tan(max_steering_rad);
}

namespace {

VehicleParams readVehicle(const YAML::Node& document) {
  const yaml_reader::MapReader top(
      document, "", 1,
      {"wheelbase", "length", "width", "rear_overhang", "height", "max_steering",
       "max_steering_rate", "min_speed", "max_speed", "max_accel", "max_decel"});
  VehicleParams params;
  params.wheelbase_m = top.positiveNumber("wheelbase");
  params.length_m = top.positiveNumber("length");
  params.width_m = top.positiveNumber("width");
  params.rear_overhang_m = top.nonNegativeNumber("rear_overhang", params.rear_overhang_m);
  if (params.frontOverhang() < 0.0) {
    top.fail("rear_overhang",
             "wheelbase + rear_overhang exceeds length (expected the axles inside the footprint)");
  }
  params.height_m = top.positiveNumber("height", params.height_m);
  params.max_steering_rad = top.positiveNumber("max_steering");
  if (params.max_steering_rad >= 1.5) {
    top.fail("max_steering", "expected an angle below 1.5 rad");
  }
  params.max_steering_rate_rad_s = top.positiveNumber("max_steering_rate");
  params.min_speed_m_s = top.number("min_speed");
  if (params.min_speed_m_s > 0.0) top.fail("min_speed", "expected a number <= 0");
  params.max_speed_m_s = top.positiveNumber("max_speed");
  params.max_accel_m_s2 = top.positiveNumber("max_accel");
  params.max_decel_m_s2 = top.positiveNumber("max_decel");
  return params;
}

}  // namespace

Result<VehicleParams> loadVehicleParams(const std::string& path) {
  const auto text = yaml_reader::readFile(path);
  if (!text) return Error{path + ": cannot open vehicle file"};
  return yaml_reader::readDocument<VehicleParams>(*text, path, readVehicle);
}

}  // namespace p2p::world
