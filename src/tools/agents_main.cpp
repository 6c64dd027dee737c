// p2p_agents --image FRAME --context FAILURE.json [--config FILE] [--package-root DIR]
//            [--base-url URL] [--model NAME] [--instruction TEXT] [--out DIR]
// Runs Descriptor -> Planner -> Generator on one camera frame and failure report against the
// configured OpenAI-compatible endpoint (by default the offline reference backend; --base-url
// and --model override the config), prints the report summary and writes
// DIR/agent_report.json and, when patched, DIR/agent_patch.xml. Exit code 0 with a patch, 3
// when the pipeline ended fail-safe (no patch), 1 on bad input, 2 on bad arguments.
// The config defaults to config/agents.yaml of the package root (package::builtInRoot(), or
// --package-root), whatever the working folder; relative prompt and catalog paths of the
// config resolve against the package root, as for p2p_run_scenario.

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include <opencv2/imgcodecs.hpp>

#include "prompts_to_pavement/agents/bt_validator.hpp"
#include "prompts_to_pavement/agents/pipeline.hpp"
#include "prompts_to_pavement/nav/register_nodes.hpp"
#include "prompts_to_pavement/package/package_root.hpp"

namespace {

namespace fs = std::filesystem;

int usage() {
  std::cerr
      << "usage: p2p_agents --image FRAME --context FAILURE.json [--config FILE]"
         " [--package-root DIR] [--base-url URL] [--model NAME] [--instruction TEXT]"
         " [--out DIR]\n"
         "  --config FILE       default: config/agents.yaml of the package root\n"
         "  --package-root DIR  where config/, prompts/ and trees/ are (default: the package's\n"
         "                      source folder, whatever the working folder)\n";
  return 2;
}

bool readText(const fs::path& path, std::string& text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream buffer;
  buffer << in.rdbuf();
  text = buffer.str();
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace p2p;
  std::string image_path, context_path, instruction, base_url, model;
  std::string config_path;
  std::string package_root = package::builtInRoot();
  fs::path out_dir = ".";
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--image")
      image_path = argv[i + 1];
    else if (flag == "--context")
      context_path = argv[i + 1];
    else if (flag == "--config")
      config_path = argv[i + 1];
    else if (flag == package::kPackageRootFlag)
      package_root = package::fromWorkingFolder(argv[i + 1]);
    else if (flag == "--base-url")
      base_url = argv[i + 1];
    else if (flag == "--model")
      model = argv[i + 1];
    else if (flag == "--instruction")
      instruction = argv[i + 1];
    else if (flag == "--out")
      out_dir = argv[i + 1];
    else
      return usage();
  }
  if (argc % 2 == 0 || image_path.empty() || context_path.empty()) return usage();

  if (config_path.empty()) config_path = package::underRoot(package_root, "config/agents.yaml");
  auto config = agents::loadAgentsConfig(config_path);
  if (!config.ok()) {
    std::cerr << "p2p_agents: " << config.error().describe() << "\n";
    return 1;
  }
  if (!base_url.empty()) config->endpoint.base_url = base_url;
  if (!model.empty()) config->endpoint.model = model;
  const auto prompts =
      agents::PromptLibrary::load(package::underRoot(package_root, config->pipeline.prompts_dir));
  if (!prompts.ok()) {
    std::cerr << "p2p_agents: " << prompts.error().describe() << "\n";
    return 1;
  }
  std::string catalog_xml;
  const fs::path catalog_path = package::underRoot(package_root, config->pipeline.catalog);
  if (!readText(catalog_path, catalog_xml)) {
    std::cerr << "p2p_agents: cannot read the catalog " << catalog_path
              << " (write it with: rosrun prompts_to_pavement p2p_catalog trees/catalog.xml)\n";
    return 1;
  }
  std::string context_text;
  if (!readText(context_path, context_text)) {
    std::cerr << "p2p_agents: cannot read the failure context " << context_path << "\n";
    return 1;
  }
  agents::PipelineInput input;
  input.failure_context = nlohmann::json::parse(context_text, nullptr, false);
  if (!input.failure_context.is_object()) {
    std::cerr << "p2p_agents: " << context_path << " is not a JSON object\n";
    return 1;
  }
  input.frame_bgr = cv::imread(image_path, cv::IMREAD_COLOR);
  if (input.frame_bgr.empty()) {
    std::cerr << "p2p_agents: cannot read the image " << image_path << "\n";
    return 1;
  }
  input.operator_instruction = instruction;

  // The validator checks against the models of the registered navigation leaves; no tree is
  // built, so the leaves need no services.
  bt::BehaviorTreeFactory factory;
  nav::registerNodes(factory, nullptr);
  const auto pipeline =
      agents::Pipeline::create(config.value(), prompts.value(), catalog_xml,
                               agents::makeBtValidator(factory, nav::patchValidatorOptions()));
  if (!pipeline.ok()) {
    std::cerr << "p2p_agents: " << pipeline.error().describe() << "\n";
    return 1;
  }
  std::cerr << "p2p_agents: " << config->endpoint.base_url << " model " << config->endpoint.model
            << "\n";
  const auto result = pipeline->run(input);
  std::cout << result.report.summary();

  fs::create_directories(out_dir);
  std::ofstream(out_dir / "agent_report.json") << result.report.toJson().dump(2) << "\n";
  std::cout << "report: " << (out_dir / "agent_report.json").string() << "\n";
  if (result.outcome == agents::PipelineOutcome::kPatched) {
    std::ofstream(out_dir / "agent_patch.xml") << result.xml;
    std::cout << "tree: " << (out_dir / "agent_patch.xml").string() << "\n";
  }
  return result.outcome == agents::PipelineOutcome::kFailSafe ? 3 : 0;
}
