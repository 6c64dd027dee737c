#include "prompts_to_pavement/agents/catalog_text.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <regex>
#include <set>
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

// "IsLaneClear" -> "Is Lane Clear".
std::string splitCamelCase(const std::string& id) {
  std::string out;
  for (size_t i = 0; i < id.size(); ++i) {
    if (i > 0 && std::isupper(static_cast<unsigned char>(id[i])) != 0) out += ' ';
    out += id[i];
  }
  return out;
}

// Lower-case content words: four letters or more, common function words left out.
std::set<std::string> words(const std::string& text) {
  static const std::set<std::string> kFunctionWords = {"that", "when",  "with",  "from",  "into",
                                                       "then", "this",  "than",  "until", "once",
                                                       "each", "every", "after", "before"};
  std::set<std::string> found;
  std::string word;
  for (const char c : text + " ") {
    if (std::isalpha(static_cast<unsigned char>(c)) != 0) {
      word += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    } else {
      if (word.size() >= 4 && kFunctionWords.count(word) == 0) found.insert(word);
      word.clear();
    }
  }
  return found;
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

std::string renderCatalogText(const std::vector<CatalogNode>& nodes, const std::string& focus,
                              std::size_t detailed_count) {
  std::ostringstream actions;
  std::ostringstream conditions;
  std::vector<std::pair<int, const CatalogNode*>> ranked;
  const auto focus_words = words(focus);
  for (const auto& node : nodes) {
    if (node.kind != "Action" && node.kind != "Condition") continue;
    std::ostringstream& out = node.kind == "Action" ? actions : conditions;
    out << node.id << '(';
    bool first = true;
    for (const auto& port : node.ports) {
      if (port.direction == "out") continue;
      out << (first ? "" : ", ") << port.name << (port.has_default ? "" : "*") << ':'
          << (port.type.empty() ? "any" : port.type);
      if (port.has_default) out << '=' << port.default_value;
      const std::string min = port.constraint("min");
      const std::string max = port.constraint("max");
      if (!min.empty() || !max.empty()) out << '[' << min << ".." << max << ']';
      for (const auto& [key, value] : port.constraints) {
        if (key != "min" && key != "max") out << '[' << value << ']';
      }
      first = false;
    }
    out << ")\n";
    int score = 0;
    for (const auto& word : words(splitCamelCase(node.id) + " " + node.description)) {
      score += static_cast<int>(focus_words.count(word));
    }
    if (score > 0) ranked.emplace_back(score, &node);
  }
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  std::string text = "Actions:\n" + actions.str() + "Conditions:\n" + conditions.str();
  if (!ranked.empty() && detailed_count > 0) {
    text += "Details:\n";
    for (std::size_t i = 0; i < ranked.size() && i < detailed_count; ++i) {
      const CatalogNode& node = *ranked[i].second;
      text += node.id + ":" + (node.description.empty() ? "" : " " + node.description);
      bool first_port = true;
      for (const auto& port : node.ports) {
        if (port.direction == "out" || port.description.empty()) continue;
        text += (first_port ? " " : "; ") + port.name + ": " + port.description;
        first_port = false;
      }
      text += '\n';
    }
  }
  return text;
}

std::vector<CatalogNode> parseCatalogText(const std::string& text) {
  static const std::regex kSignature(R"(^(\w+)\((.*)\)$)");
  static const std::regex kPort(R"(^(\w+)(\*?):([^=\[]+)(?:=([^\[]*))?((?:\[[^\]]*\])*)$)");
  static const std::regex kConstraint(R"(\[([^\]]*)\])");
  std::vector<CatalogNode> nodes;
  std::istringstream lines(text);
  std::string line;
  std::string kind;
  std::smatch match;
  while (std::getline(lines, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line == "Actions:" || line == "Conditions:") {
      kind = line == "Actions:" ? "Action" : "Condition";
      continue;
    }
    if (kind.empty() || !std::regex_match(line, match, kSignature)) continue;
    CatalogNode node;
    node.id = match[1];
    node.kind = kind;
    const std::string ports = match[2];
    std::istringstream items(ports);
    std::string item;
    while (std::getline(items, item, ',')) {
      if (!item.empty() && item.front() == ' ') item.erase(0, 1);
      std::smatch port_match;
      if (!std::regex_match(item, port_match, kPort)) continue;
      CatalogPort port;
      port.direction = "in";
      port.name = port_match[1];
      port.has_default = port_match[2].length() == 0;
      port.type = port_match[3];
      port.default_value = port_match[4];
      const std::string constraints = port_match[5];
      for (std::sregex_iterator it(constraints.begin(), constraints.end(), kConstraint), end;
           it != end; ++it) {
        const std::string value = (*it)[1];
        const auto dots = value.find("..");
        if (dots != std::string::npos) {
          if (dots > 0) port.constraints.emplace_back("min", value.substr(0, dots));
          if (dots + 2 < value.size()) port.constraints.emplace_back("max", value.substr(dots + 2));
        } else {
          port.constraints.emplace_back("values", value);
        }
      }
      node.ports.push_back(std::move(port));
    }
    nodes.push_back(std::move(node));
  }
  return nodes;
}

}  // namespace p2p::agents
