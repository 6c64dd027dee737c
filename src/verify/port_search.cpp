#include "port_search.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <tinyxml2.h>

#include "text_format.hpp"

namespace p2p::verify {

std::vector<TunablePort> tunablePorts(const std::string& patch_xml,
                                      const bt::BehaviorTreeFactory& factory) {
  tinyxml2::XMLDocument document;
  if (document.Parse(patch_xml.c_str()) != tinyxml2::XML_SUCCESS) return {};
  std::vector<TunablePort> actions;
  std::vector<TunablePort> conditions;
  int index = 0;
  const auto visit = [&](const auto& self, const tinyxml2::XMLElement* element) -> void {
    const int element_index = index++;
    const bt::NodeManifest* manifest = factory.manifest(element->Name());
    if (manifest && !manifest->builtin &&
        (manifest->type == bt::NodeType::Action || manifest->type == bt::NodeType::Condition)) {
      for (const bt::PortInfo& port : manifest->ports) {
        if (port.direction() == bt::PortDirection::OUTPUT || port.type().name != "double" ||
            !port.numericRange()) {
          continue;
        }
        const char* written = element->Attribute(port.name().c_str());
        const std::string text = written ? written : port.defaultValue().value_or("");
        char* end = nullptr;
        const double value = std::strtod(text.c_str(), &end);
        if (text.empty() || end == text.c_str() || *end != '\0') continue;  // a {key}
        TunablePort tunable{element_index, element->Name(),          port.name(),
                            value,         port.numericRange()->min, port.numericRange()->max};
        (manifest->type == bt::NodeType::Action ? actions : conditions).push_back(tunable);
      }
    }
    for (const auto* child = element->FirstChildElement(); child;
         child = child->NextSiblingElement()) {
      self(self, child);
    }
  };
  if (document.RootElement()) visit(visit, document.RootElement());
  actions.insert(actions.end(), conditions.begin(), conditions.end());
  return actions;
}

std::string withPortValue(const std::string& patch_xml, const TunablePort& port, double value) {
  tinyxml2::XMLDocument document;
  if (document.Parse(patch_xml.c_str()) != tinyxml2::XML_SUCCESS) return patch_xml;
  int index = 0;
  const auto visit = [&](const auto& self, tinyxml2::XMLElement* element) -> void {
    if (index++ == port.element_index) {
      element->SetAttribute(port.port.c_str(), detail::portValueText(value).c_str());
    }
    for (auto* child = element->FirstChildElement(); child; child = child->NextSiblingElement()) {
      self(self, child);
    }
  };
  if (document.RootElement()) visit(visit, document.RootElement());
  tinyxml2::XMLPrinter printer;
  document.Print(&printer);
  return printer.CStr();
}

std::vector<TunablePort> failingLeavesFirst(std::vector<TunablePort> ports,
                                            const Verdict& verdict) {
  std::vector<std::string> leaves;
  for (const CopyOutcome& copy : verdict.copies) {
    if (copy.ran() && !copy.passed && !copy.leaf.empty() &&
        std::find(leaves.begin(), leaves.end(), copy.leaf) == leaves.end()) {
      leaves.push_back(copy.leaf);
    }
  }
  const auto rank = [&](const TunablePort& port) {
    return std::find(leaves.begin(), leaves.end(), port.node_id) - leaves.begin();
  };
  std::stable_sort(ports.begin(), ports.end(),
                   [&](const TunablePort& a, const TunablePort& b) { return rank(a) < rank(b); });
  return ports;
}

namespace detail {

std::vector<double> candidateValues(const TunablePort& port) {
  std::vector<double> candidates;
  if (port.value > 0.0) {
    for (double factor : {1.5, 2.0, 3.0, 0.5}) candidates.push_back(port.value * factor);
  } else if (!std::isnan(port.value)) {
    candidates = {port.min + 0.25 * (port.max - port.min), port.min + 0.5 * (port.max - port.min)};
  }
  std::vector<double> values;
  for (double candidate : candidates) {
    const double value = std::round(std::clamp(candidate, port.min, port.max) * 10.0) / 10.0;
    if (std::abs(value - port.value) < 1e-6 ||
        std::find(values.begin(), values.end(), value) != values.end()) {
      continue;
    }
    values.push_back(value);
  }
  return values;
}

std::string settingText(const TunablePort& port, double value) {
  return port.label() + " " + portValueText(port.value) + " -> " + portValueText(value);
}

}  // namespace detail
}  // namespace p2p::verify
