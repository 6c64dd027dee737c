#include "prompts_to_pavement/bt/catalog.hpp"

#include <tinyxml2.h>

#include "node_model_xml.hpp"
#include "prompts_to_pavement/bt/factory.hpp"

namespace p2p::bt {

namespace detail {

void appendNodeModel(tinyxml2::XMLDocument& xml, tinyxml2::XMLElement& models,
                     const NodeManifest& manifest) {
  tinyxml2::XMLElement* model = xml.NewElement(std::string(toString(manifest.type)).c_str());
  model->SetAttribute("ID", manifest.id.c_str());
  if (!manifest.description.empty()) {
    model->SetAttribute("description", manifest.description.c_str());
  }
  for (const PortInfo& port : manifest.ports) {
    tinyxml2::XMLElement* element = xml.NewElement(std::string(toString(port.direction())).c_str());
    element->SetAttribute("name", port.name().c_str());
    element->SetAttribute("type", port.type().name.c_str());
    if (port.defaultValue()) element->SetAttribute("default", port.defaultValue()->c_str());
    if (const auto& range = port.numericRange()) {
      element->SetAttribute("min", detail::formatDouble(range->min).c_str());
      element->SetAttribute("max", detail::formatDouble(range->max).c_str());
    }
    if (!port.type().enum_values.empty()) {
      std::string values;
      for (const auto& [name, value] : port.type().enum_values) {
        values += (values.empty() ? "" : "|") + name;
      }
      element->SetAttribute("values", values.c_str());
    }
    if (!port.description().empty()) element->SetText(port.description().c_str());
    model->InsertEndChild(element);
  }
  models.InsertEndChild(model);
}

}  // namespace detail

std::string exportNodeModels(const BehaviorTreeFactory& factory, const CatalogOptions& options) {
  tinyxml2::XMLDocument xml;
  tinyxml2::XMLElement* root = xml.NewElement("root");
  root->SetAttribute("BTCPP_format", "4");
  xml.InsertEndChild(root);
  tinyxml2::XMLElement* models = xml.NewElement("TreeNodesModel");
  root->InsertEndChild(models);
  for (const NodeManifest* manifest : factory.manifests()) {
    if (!manifest->in_catalog || (manifest->builtin && !options.include_builtin_nodes)) continue;
    detail::appendNodeModel(xml, *models, *manifest);
  }
  tinyxml2::XMLPrinter printer;
  xml.Print(&printer);
  return printer.CStr();
}

}  // namespace p2p::bt
