#include "prompts_to_pavement/agents/subtree.hpp"

#include <tinyxml2.h>

namespace p2p::agents {
namespace {

std::string printElement(const tinyxml2::XMLElement& element) {
  tinyxml2::XMLPrinter printer(nullptr, /*compact=*/true);
  element.Accept(&printer);
  return printer.CStr();
}

int countChildElements(const tinyxml2::XMLElement& element) {
  int count = 0;
  for (auto* child = element.FirstChildElement(); child != nullptr;
       child = child->NextSiblingElement()) {
    ++count;
  }
  return count;
}

}  // namespace

std::string ValidationProblem::describe() const {
  std::string text;
  if (line > 0) text += "line " + std::to_string(line);
  if (!node_path.empty()) text += (text.empty() ? "" : ", ") + node_path;
  return text.empty() ? message : text + ": " + message;
}

Result<std::string> extractSubtreeRoot(const std::string& xml,
                                       std::vector<ValidationProblem>& problems) {
  auto fail = [&problems](int line, std::string path, std::string message) {
    problems.push_back(ValidationProblem{line, std::move(path), message});
    return Error{ErrorKind::kInvalidTree, problems.back().describe()};
  };
  tinyxml2::XMLDocument document;
  if (document.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS) {
    return fail(document.ErrorLineNum(), "",
                std::string("subtree is not well-formed XML: ") + document.ErrorStr());
  }
  const tinyxml2::XMLElement* element = document.RootElement();
  if (element == nullptr) return fail(0, "", "subtree has no element");
  if (std::string(element->Name()) == "root") {
    if (countChildElements(*element) != 1 ||
        element->FirstChildElement("BehaviorTree") == nullptr) {
      return fail(element->GetLineNum(), "root",
                  "expected exactly one <BehaviorTree> inside <root>");
    }
    element = element->FirstChildElement("BehaviorTree");
  }
  if (std::string(element->Name()) == "BehaviorTree") {
    const std::string path = std::string("BehaviorTree[") +
                             (element->Attribute("ID") ? element->Attribute("ID") : "") + "]";
    if (countChildElements(*element) != 1) {
      return fail(element->GetLineNum(), path,
                  "a BehaviorTree must have exactly one root child, found " +
                      std::to_string(countChildElements(*element)));
    }
    element = element->FirstChildElement();
  }
  return printElement(*element);
}

std::string wrapTree(const std::string& tree_id, const std::string& root_xml) {
  return "<root BTCPP_format=\"4\" main_tree_to_execute=\"" + tree_id + "\">\n<BehaviorTree ID=\"" +
         tree_id + "\">\n" + root_xml + "\n</BehaviorTree>\n</root>\n";
}

std::string joinSubtrees(const std::vector<std::string>& root_xmls) {
  std::string sequence = "<Sequence name=\"agent_patch\">\n";
  for (const auto& root : root_xmls) sequence += root + "\n";
  sequence += "</Sequence>";
  return wrapTree(kAgentPatchTreeId, sequence);
}

}  // namespace p2p::agents
