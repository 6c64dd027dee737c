#include "prompts_to_pavement/agents/catalog_text.hpp"

#include <tinyxml2.h>

#include <regex>
#include <sstream>

namespace p2p::agents {
namespace {

const char* portDirection(const std::string& element) {
  if (element == "input_port") return "in";
  if (element == "output_port") return "out";
  if (element == "inout_port") return "inout";
  return nullptr;
}

std::string oneLine(const char* text) {
  std::string line = text != nullptr ? text : "";
  for (char& c : line) {
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  }
  const auto first = line.find_first_not_of(' ');
  if (first == std::string::npos) return "";
  return line.substr(first, line.find_last_not_of(' ') - first + 1);
}

// A node's description: a `description` attribute, else <MetadataFields><Metadata
// description=...>, else text directly inside the node element.
std::string nodeDescription(const tinyxml2::XMLElement& node) {
  if (const char* attribute = node.Attribute("description")) return oneLine(attribute);
  if (const auto* metadata = node.FirstChildElement("MetadataFields")) {
    for (auto* item = metadata->FirstChildElement("Metadata"); item != nullptr;
         item = item->NextSiblingElement("Metadata")) {
      if (const char* text = item->Attribute("description")) return oneLine(text);
    }
  }
  for (auto* child = node.FirstChild(); child != nullptr; child = child->NextSibling()) {
    if (child->ToText() != nullptr) return oneLine(child->Value());
  }
  return "";
}

}  // namespace

std::string CatalogPort::constraint(const std::string& key) const {
  for (const auto& [name, value] : constraints) {
    if (name == key) return value;
  }
  return "";
}

const CatalogPort* CatalogNode::port(const std::string& name) const {
  for (const auto& candidate : ports) {
    if (candidate.name == name) return &candidate;
  }
  return nullptr;
}

Result<std::vector<CatalogNode>> parseCatalogXml(const std::string& xml) {
  tinyxml2::XMLDocument document;
  if (document.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS) {
    return Error{ErrorKind::kConfig,
                 std::string("catalog is not well-formed XML: ") + document.ErrorStr()};
  }
  const tinyxml2::XMLElement* model = document.FirstChildElement("TreeNodesModel");
  if (model == nullptr && document.RootElement() != nullptr) {
    model = document.RootElement()->FirstChildElement("TreeNodesModel");
  }
  if (model == nullptr) {
    return Error{ErrorKind::kConfig, "catalog has no <TreeNodesModel> element"};
  }
  std::vector<CatalogNode> nodes;
  for (auto* element = model->FirstChildElement(); element != nullptr;
       element = element->NextSiblingElement()) {
    CatalogNode node;
    node.kind = element->Name();
    node.id = element->Attribute("ID") != nullptr ? element->Attribute("ID") : "";
    if (node.id.empty()) continue;
    node.description = nodeDescription(*element);
    for (auto* port_element = element->FirstChildElement(); port_element != nullptr;
         port_element = port_element->NextSiblingElement()) {
      const char* direction = portDirection(port_element->Name());
      if (direction == nullptr) continue;
      CatalogPort port;
      port.direction = direction;
      for (auto* attribute = port_element->FirstAttribute(); attribute != nullptr;
           attribute = attribute->Next()) {
        const std::string name = attribute->Name();
        if (name == "name") {
          port.name = attribute->Value();
        } else if (name == "type") {
          port.type = attribute->Value();
        } else if (name == "default") {
          port.default_value = attribute->Value();
          port.has_default = true;
        } else if (name == "description") {
          port.description = oneLine(attribute->Value());
        } else {
          port.constraints.emplace_back(name, attribute->Value());
        }
      }
      if (port.description.empty()) port.description = oneLine(port_element->GetText());
      node.ports.push_back(std::move(port));
    }
    nodes.push_back(std::move(node));
  }
  return nodes;
}

std::string renderCatalogText(const std::vector<CatalogNode>& nodes) {
  std::ostringstream out;
  for (const auto& node : nodes) {
    out << node.id << " (" << node.kind << ")";
    if (!node.description.empty()) out << ": " << node.description;
    out << '\n';
    for (const auto& port : node.ports) {
      out << "  " << port.direction << ' ' << port.name << ": "
          << (port.type.empty() ? "any" : port.type);
      if (port.has_default) out << " = " << port.default_value;
      if (!port.constraints.empty()) {
        out << " [";
        for (size_t i = 0; i < port.constraints.size(); ++i) {
          out << (i > 0 ? ", " : "") << port.constraints[i].first << '='
              << port.constraints[i].second;
        }
        out << ']';
      }
      if (!port.description.empty()) out << " - " << port.description;
      out << '\n';
    }
  }
  return out.str();
}

std::vector<CatalogNode> parseCatalogText(const std::string& text) {
  static const std::regex kNodeLine(
      R"(^(\w+) \((Action|Condition|Control|Decorator|SubTree)\)(?:: (.*))?$)");
  static const std::regex kPortLine(
      R"(^  (in|out|inout) (\w+): (\S+)(?: = (.*?))?(?: \[(.*)\])?(?: - (.*))?$)");
  static const std::regex kConstraint(R"(\s*([^=,]+)=([^,]*))");
  std::vector<CatalogNode> nodes;
  std::istringstream lines(text);
  std::string line;
  std::smatch match;
  while (std::getline(lines, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (std::regex_match(line, match, kNodeLine)) {
      nodes.push_back(CatalogNode{match[1], match[2], {}, match[3]});
    } else if (!nodes.empty() && std::regex_match(line, match, kPortLine)) {
      CatalogPort port;
      port.direction = match[1];
      port.name = match[2];
      port.type = match[3];
      port.has_default = match[4].matched;
      port.default_value = match[4];
      const std::string constraints = match[5];
      for (std::sregex_iterator it(constraints.begin(), constraints.end(), kConstraint), end;
           it != end; ++it) {
        port.constraints.emplace_back((*it)[1], (*it)[2]);
      }
      port.description = match[6];
      nodes.back().ports.push_back(std::move(port));
    }
  }
  return nodes;
}

}  // namespace p2p::agents
