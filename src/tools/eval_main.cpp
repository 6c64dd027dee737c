// p2p_eval: runs a scenario suite (or generated scenes) in both modes in worker processes and
// writes results.jsonl, summary.md/json (pass rates, Table I, driving scores) and plots.
#include <unistd.h>

#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "prompts_to_pavement/eval/diff.hpp"
#include "prompts_to_pavement/eval/scene_generator.hpp"
#include "prompts_to_pavement/eval/suite.hpp"
#include "prompts_to_pavement/eval/summary.hpp"
#include "prompts_to_pavement/package/package_root.hpp"
#include "prompts_to_pavement/world/scenario.hpp"

namespace {

namespace fs = std::filesystem;
using namespace p2p;

constexpr int kAllPassed = 0;
constexpr int kSomeNotPassed = 1;
constexpr int kUnusableInput = 2;

int usage() {
  std::cerr << "usage: p2p_eval SUITE [options]          run a folder of scenarios, a .yaml or a "
               ".txt list\n"
               "       p2p_eval --generate N --seed S [--family F[,F...]] [--no-run] [options]\n"
               "       p2p_eval merge DIR... [--out DIR]  combine shards into one summary\n"
               "       p2p_eval diff BEFORE AFTER       compare two result folders run for run\n"
               "options:\n"
               "  --modes baseline,agentic   modes to run (default both)\n"
               "  --jobs N                   worker processes (default: the number of cores)\n"
               "  --shard i/n                run every n-th job from the i-th (0 <= i < n)\n"
               "  --out DIR                  results folder (default runs/eval-<UTC time>)\n"
               "  --timeout S                wall seconds per scenario before it is killed (900)\n"
               "  --agents-config FILE       agents configuration for the agentic runs\n"
               "                             (default: config/agents.yaml of the package root)\n"
               "  --package-root DIR         where config/, prompts/ and trees/ are (default:\n"
               "                             the package's source folder, from any folder)\n"
               "  --verify, --no-verify      verify patches before the swap, or not, whatever the\n"
               "                             agents configuration says\n"
               "  --sensing-noise, --no-sensing-noise  LiDAR and localisation noise on or off,\n"
               "                             whatever config/perception.yaml says\n"
               "  --audit-screen             also verify each patch without the screen; a run\n"
               "                             fails where that decides otherwise\n"
               "  --patch-library FILE       every run looks failures up in this library of\n"
               "                             verified patches first and adds to it (off by\n"
               "                             default, so the suite's figures stay comparable)\n"
               "  --junit FILE               also write a JUnit XML report\n"
               "  --compare DIR              then print what changed against DIR's results,\n"
               "                             run for run (as p2p_eval diff DIR OUT)\n"
               "exit code: 0 every run matched its expect, 1 some did not, 2 unusable input (bad\n"
               "options, or a scenario that does not load or starts the car in an obstacle);\n"
               "diff: 0 no run that passed before fails now, 1 some does, 2 unreadable folders\n";
  return kUnusableInput;
}

std::string defaultOutDir() {
  const std::time_t now = std::time(nullptr);
  std::ostringstream name;
  name << "runs/eval-" << std::put_time(std::gmtime(&now), "%Y%m%dT%H%M%SZ");
  return name.str();
}

std::vector<std::string> splitCommas(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    if (!item.empty()) items.push_back(item);
  }
  return items;
}

/// p2p_run_scenario sits beside this executable.
std::string runnerBinary() {
  const fs::path self = fs::read_symlink("/proc/self/exe");
  return (self.parent_path() / "p2p_run_scenario").string();
}

void printOverview(const eval::SuiteSummary& summary, const std::vector<std::string>& written) {
  std::cout << "\n";
  for (const auto& [mode, result] : summary.modes) {
    std::cout << std::fixed << std::setprecision(3) << mode << ": " << result.overall.passed << '/'
              << result.overall.total << " pass, DS " << result.driving_score << ", RC "
              << result.route_completion << ", IS " << result.infraction_score << ", "
              << result.collisions << " collisions\n";
  }
  for (const auto& line : summary.not_passed) std::cout << "  not passed: " << line << '\n';
  for (const auto& line : summary.unusable) std::cout << "  unusable input: " << line << '\n';
  std::cout << "written:\n";
  for (const auto& path : written) std::cout << "  " << fs::absolute(path).string() << '\n';
}

int finish(const std::vector<runner::RunRecord>& records, const std::string& out_dir,
           const std::string& junit_path, const std::string& compare_dir) {
  const auto written = eval::writeSuiteOutputs(records, out_dir);
  if (!written) {
    std::cerr << "p2p_eval: " << written.error() << '\n';
    return kUnusableInput;
  }
  std::vector<std::string> paths = written.value();
  if (!junit_path.empty()) {
    std::error_code ignored;
    fs::create_directories(fs::absolute(junit_path).parent_path(), ignored);
    std::ofstream junit(junit_path);
    junit << eval::toJUnitXml(records, "p2p_eval");
    if (!junit) {
      std::cerr << "p2p_eval: cannot write the JUnit report " << junit_path << '\n';
      return kUnusableInput;
    }
    paths.push_back(junit_path);
  }
  const eval::SuiteSummary summary = eval::summarize(records);
  printOverview(summary, paths);
  if (!compare_dir.empty()) {
    const auto before = eval::readResults((fs::path(compare_dir) / "results.jsonl").string());
    if (!before) {
      std::cerr << "p2p_eval: " << before.error() << '\n';
      return kUnusableInput;
    }
    std::cout << "against " << compare_dir << ":\n"
              << eval::formatDiff(eval::diffResults(before.value(), records));
  }
  if (!summary.unusable.empty()) return kUnusableInput;
  return summary.not_passed.empty() ? kAllPassed : kSomeNotPassed;
}

int merge(const std::vector<std::string>& args) {
  std::vector<std::string> dirs;
  std::string out_dir;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--out" && i + 1 < args.size()) {
      out_dir = args[++i];
    } else if (!args[i].empty() && args[i][0] == '-') {
      return usage();
    } else {
      dirs.push_back(args[i]);
    }
  }
  if (dirs.empty()) return usage();
  const auto records = eval::mergeResults(dirs);
  if (!records) {
    std::cerr << "p2p_eval merge: " << records.error() << '\n';
    return kUnusableInput;
  }
  std::cout << "merged " << records->size() << " runs from " << dirs.size() << " folders\n";
  return finish(records.value(), out_dir.empty() ? defaultOutDir() : out_dir, "", "");
}

int diff(const std::vector<std::string>& args) {
  if (args.size() != 2) return usage();
  std::vector<std::vector<runner::RunRecord>> sets;
  for (const std::string& dir : args) {
    const auto records = eval::readResults((fs::path(dir) / "results.jsonl").string());
    if (!records) {
      std::cerr << "p2p_eval diff: " << records.error() << '\n';
      return kUnusableInput;
    }
    sets.push_back(records.value());
  }
  const eval::ResultsDiff changes = eval::diffResults(sets[0], sets[1]);
  std::cout << eval::formatDiff(changes);
  return changes.regressed() ? kSomeNotPassed : kAllPassed;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (!args.empty() && args[0] == "merge") return merge({args.begin() + 1, args.end()});
  if (!args.empty() && args[0] == "diff") return diff({args.begin() + 1, args.end()});

  std::string suite;
  std::vector<std::string> modes = {"baseline", "agentic"};
  eval::WorkerOptions options;
  options.jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  int shard_index = 0;
  int shard_count = 1;
  int generate = 0;
  std::uint64_t seed = 1;
  std::string family;
  std::string junit_path;
  std::string compare_dir;
  bool run = true;
  try {
    for (std::size_t i = 0; i < args.size(); ++i) {
      const std::string& arg = args[i];
      const bool has_value = i + 1 < args.size();
      if (arg == "--modes" && has_value) {
        modes = splitCommas(args[++i]);
      } else if (arg == "--jobs" && has_value) {
        options.jobs = std::stoi(args[++i]);
      } else if (arg == "--shard" && has_value) {
        const std::string shard = args[++i];
        const auto slash = shard.find('/');
        if (slash == std::string::npos) return usage();
        shard_index = std::stoi(shard.substr(0, slash));
        shard_count = std::stoi(shard.substr(slash + 1));
      } else if (arg == "--out" && has_value) {
        options.out_dir = args[++i];
      } else if (arg == "--timeout" && has_value) {
        options.timeout_s = std::stod(args[++i]);
      } else if (arg == "--agents-config" && has_value) {
        options.runner_args.push_back("--agents-config");
        options.runner_args.push_back(package::fromWorkingFolder(args[++i]));
      } else if (arg == package::kPackageRootFlag && has_value) {
        options.runner_args.push_back(package::kPackageRootFlag);
        options.runner_args.push_back(package::fromWorkingFolder(args[++i]));
      } else if (arg == "--patch-library" && has_value) {
        options.runner_args.push_back("--patch-library");
        options.runner_args.push_back(package::fromWorkingFolder(args[++i]));
      } else if (arg == "--verify" || arg == "--no-verify" || arg == "--audit-screen" ||
                 arg == "--sensing-noise" || arg == "--no-sensing-noise") {
        options.runner_args.push_back(arg);
      } else if (arg == "--junit" && has_value) {
        junit_path = args[++i];
      } else if (arg == "--compare" && has_value) {
        compare_dir = args[++i];
      } else if (arg == "--generate" && has_value) {
        generate = std::stoi(args[++i]);
      } else if (arg == "--seed" && has_value) {
        seed = std::stoull(args[++i]);
      } else if (arg == "--family" && has_value) {
        family = args[++i];
      } else if (arg == "--no-run") {
        run = false;
      } else if (arg[0] == '-' || !suite.empty()) {
        return usage();
      } else {
        suite = arg;
      }
    }
  } catch (const std::exception&) {
    std::cerr << "p2p_eval: a numeric option has a value that is not a number\n";
    return usage();
  }
  if (suite.empty() && generate == 0) return usage();
  for (const auto& mode : modes) {
    if (mode != "baseline" && mode != "agentic") {
      std::cerr << "p2p_eval: unknown mode '" << mode << "' (expected baseline, agentic)\n";
      return kUnusableInput;
    }
  }
  if (options.out_dir.empty()) options.out_dir = defaultOutDir();

  std::vector<std::string> files;
  if (!suite.empty()) {
    const auto listed = eval::listScenarioFiles(suite);
    if (!listed) {
      std::cerr << "p2p_eval: " << listed.error() << '\n';
      return kUnusableInput;
    }
    files = listed.value();
  }
  if (generate > 0) {
    const auto scenes = eval::generateScenes(generate, seed, family);
    if (!scenes) {
      std::cerr << "p2p_eval: " << scenes.error() << '\n';
      return kUnusableInput;
    }
    const fs::path scene_dir = fs::path(options.out_dir) / "scenarios";
    fs::create_directories(scene_dir);
    for (const auto& scene : scenes.value()) {
      const fs::path path = scene_dir / (scene.name + ".yaml");
      std::ofstream(path) << world::formatScenarioYaml(scene);
      files.push_back(path.string());
    }
    std::cout << "generated " << scenes->size() << " scenes (seed " << seed << ") in "
              << fs::absolute(scene_dir).string() << '\n';
    if (!run) return kAllPassed;
  }

  const auto jobs = eval::selectShard(eval::makeJobs(files, modes), shard_index, shard_count);
  if (!jobs) {
    std::cerr << "p2p_eval: " << jobs.error() << '\n';
    return kUnusableInput;
  }
  options.runner_binary = runnerBinary();
  if (access(options.runner_binary.c_str(), X_OK) != 0) {
    std::cerr << "p2p_eval: cannot run " << options.runner_binary
              << " (build the package's p2p_run_scenario)\n";
    return kUnusableInput;
  }
  std::cout << "running " << jobs->size() << " runs (" << files.size() << " scenarios, modes";
  for (const auto& mode : modes) std::cout << ' ' << mode;
  std::cout << ", shard " << shard_index << '/' << shard_count << ") on " << options.jobs
            << " workers; run folders under " << fs::absolute(options.out_dir).string() << "/runs"
            << std::endl;
  const auto records = eval::runJobs(jobs.value(), options, std::cout);
  return finish(records, options.out_dir, junit_path, compare_dir);
}
