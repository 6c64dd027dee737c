// p2p_run_scenario: one scenario headless, in process, faster than real time.
#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include "prompts_to_pavement/package/package_root.hpp"
#include "prompts_to_pavement/runner/scenario_runner.hpp"

namespace {

constexpr int kExpectedOutcome = 0;
constexpr int kOtherOutcome = 1;
constexpr int kUnusableInput = 2;

int usage(const char* program) {
  std::cerr << "usage: " << program
            << " <scenario.yaml> [--baseline-only] [--out DIR] [--agents-config FILE]"
               " [--verify | --no-verify] [--sensing-noise | --no-sensing-noise]"
               " [--audit-screen] [--record FILE]"
               " [--package-root DIR] [--patch-library FILE]\n"
               "  Runs the scenario with the baseline tree and, on its FAILURE, the agents.\n"
               "  --agents-config FILE  default: config/agents.yaml of the package root\n"
               "  --verify, --no-verify  verify patches before the swap, or not, whatever the\n"
               "                 agents configuration's verification.verify says\n"
               "  --sensing-noise, --no-sensing-noise  LiDAR and localisation noise on or off,\n"
               "                 whatever config/perception.yaml's sensing_noise.enabled says\n"
               "  --audit-screen also verify each patch without the screen; the run fails\n"
               "                 where that decides otherwise\n"
               "  --record FILE  writes the run's result as one JSON line (p2p_eval reads it)\n"
               "  --patch-library FILE  look failures up in this library of verified patches\n"
               "                 before the agents, and store the agents' patches that reach\n"
               "                 their goal (created when missing; docs/patch_library.md)\n"
               "  --package-root DIR  where config/, prompts/ and trees/ are (default: the\n"
               "                 package's source folder, whatever the working folder)\n"
               "  Exit code: 0 the outcome matches the scenario's `expect`, 1 another outcome,\n"
               "  2 unusable input (bad arguments, scenario, configuration or start pose).\n";
  return kUnusableInput;
}

}  // namespace

int main(int argc, char** argv) {
  p2p::runner::RunnerSettings settings;
  settings.package_root = p2p::package::builtInRoot();
  std::string scenario_path;
  std::string record_path;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--baseline-only") {
      settings.use_agents = false;
    } else if (arg == "--out" && i + 1 < argc) {
      settings.output_dir = argv[++i];
    } else if (arg == "--record" && i + 1 < argc) {
      record_path = argv[++i];
    } else if (arg == "--agents-config" && i + 1 < argc) {
      settings.agents_config = p2p::package::fromWorkingFolder(argv[++i]);
    } else if (arg == p2p::package::kPackageRootFlag && i + 1 < argc) {
      settings.package_root = p2p::package::fromWorkingFolder(argv[++i]);
    } else if (arg == "--verify" || arg == "--no-verify") {
      settings.verify = arg == "--verify";
    } else if (arg == "--sensing-noise" || arg == "--no-sensing-noise") {
      settings.sensing_noise = arg == "--sensing-noise";
    } else if (arg == "--audit-screen") {
      settings.audit_screen = true;
    } else if (arg == "--patch-library" && i + 1 < argc) {
      settings.patch_library = p2p::package::fromWorkingFolder(argv[++i]);
    } else if (arg == "-h" || arg == "--help" || !scenario_path.empty() || arg[0] == '-') {
      return usage(argv[0]);
    } else {
      scenario_path = arg;
    }
  }
  if (scenario_path.empty()) return usage(argv[0]);

  const auto run = p2p::runner::runScenario(scenario_path, settings, std::cout);
  if (!run) {
    std::cerr << "p2p_run_scenario: " << run.error() << '\n';
    return kUnusableInput;
  }
  const auto& summary = run.value();
  const auto& episode = summary.episode;
  std::cout << std::fixed << std::setprecision(2) << "\nresult: " << summary.outcome_label
            << " (expected " << p2p::world::toString(summary.expected) << ") -> "
            << (summary.matchesExpectation() ? "PASS" : "FAIL") << '\n'
            << "  " << summary.verdict << '\n'
            << "  scenario time " << episode.end_time_s << " s sim, " << summary.wall_time_s
            << " s wall (" << episode.end_time_s / summary.wall_time_s << "x real time)\n";
  const char* const agents_parts = summary.verifications.empty()
                                       ? "agents + validation + swap"
                                       : "agents + validation + verification + swap";
  for (std::size_t k = 0; k < summary.failure_to_swap_ms.size(); ++k) {
    const bool reused = k < summary.repairs.size() && summary.repairs[k].source == "library";
    std::cout << "  failure -> swap: " << summary.failure_to_swap_ms[k] << " ms wall ("
              << (reused ? "library lookup + validation + verification + swap" : agents_parts)
              << ")\n";
  }
  std::cout << "  agent pipeline runs: " << summary.pipeline_runs << ", swaps: " << summary.swaps
            << ", collisions: " << episode.collision_count << '\n';
  for (const auto& repair : summary.repairs) {
    if (repair.source != "library") continue;
    std::cout << "  swap from the patch library: " << repair.repair_ms << " ms, saved "
              << repair.tokens_saved << " tokens and " << repair.ms_saved << " ms of agents\n";
  }
  if (!summary.library_warning.empty()) {
    std::cout << "  warning: " << summary.library_warning << '\n';
  }
  if (summary.operator_cause) {
    std::cout << "  operator called (" << p2p::repair::toString(*summary.operator_cause)
              << "): " << episode.operator_message << '\n';
  }
  const p2p::runner::RunRecord record = p2p::runner::toRunRecord(summary);
  std::cout << "  collision monitor interventions: " << record.interventionCount();
  for (const auto& [kind, count] : record.interventions) std::cout << ", " << kind << " " << count;
  std::cout << '\n'
            << "run folder: " << std::filesystem::absolute(summary.run_dir).string() << '\n'
            << "  report.json  timeline.txt  trajectory.csv  baseline_tree.xml  final_tree.xml  "
               "top_down.png";
  for (int swap = 1; swap <= summary.swaps; ++swap) {
    std::cout << "  patched_tree_" << swap << ".xml";
  }
  for (const auto& frame : summary.frames) std::cout << "  " << frame;
  std::vector<std::string> btlogs;
  for (const auto& entry : std::filesystem::directory_iterator(summary.run_dir)) {
    if (entry.path().extension() == ".btlog") btlogs.push_back(entry.path().filename().string());
  }
  std::sort(btlogs.begin(), btlogs.end());
  for (const auto& btlog : btlogs) std::cout << "  " << btlog;
  std::cout << '\n';
  if (!record_path.empty()) {
    std::ofstream file(record_path);
    file << toJson(record).dump() << '\n';
    if (!file) {
      std::cerr << "p2p_run_scenario: cannot write the record " << record_path << '\n';
      return kUnusableInput;
    }
  }
  return summary.matchesExpectation() ? kExpectedOutcome : kOtherOutcome;
}
