#include "text_format.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace p2p::verify::detail {

std::string fixed1(double value) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(1) << value;
  return out.str();
}

std::string place(const geometry::Vec2& point) {
  return "(" + fixed1(point.x()) + ", " + fixed1(point.y()) + ")";
}

std::string portValueText(double value) {
  std::ostringstream out;
  out << std::setprecision(4) << std::round(value * 100.0) / 100.0;
  return out.str();
}

}  // namespace p2p::verify::detail
