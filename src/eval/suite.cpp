#include "prompts_to_pavement/eval/suite.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <ostream>
#include <set>
#include <sstream>
#include <thread>

#include <opencv2/imgcodecs.hpp>

#include "prompts_to_pavement/eval/plots.hpp"
#include "prompts_to_pavement/eval/report_html.hpp"
#include "prompts_to_pavement/eval/summary.hpp"
#include "prompts_to_pavement/world/scenario.hpp"

extern char** environ;

namespace p2p::eval {
namespace fs = std::filesystem;
using runner::RunRecord;

std::string EvalJob::name() const {
  return fs::path(scenario_file).stem().string() + "-" + mode;
}

world::Result<std::vector<std::string>> listScenarioFiles(const std::string& suite) {
  std::error_code error;
  std::vector<std::string> files;
  if (fs::is_directory(suite, error)) {
    for (const auto& entry : fs::directory_iterator(suite, error)) {
      if (entry.is_regular_file() && entry.path().extension() == ".yaml") {
        files.push_back(entry.path().string());
      }
    }
    if (files.empty()) return world::Error{suite + ": no *.yaml scenario files in this folder"};
  } else if (fs::path(suite).extension() == ".txt") {
    std::ifstream list(suite);
    if (!list) return world::Error{suite + ": cannot open the scenario list"};
    std::string line;
    for (int number = 1; std::getline(list, line); ++number) {
      line = line.substr(0, line.find('#'));
      line.erase(0, line.find_first_not_of(" \t"));
      line.erase(line.find_last_not_of(" \t\r") + 1);
      if (line.empty()) continue;
      const fs::path path = fs::path(suite).parent_path() / line;
      if (!fs::is_regular_file(path, error)) {
        return world::Error{suite + ":" + std::to_string(number) + ": no scenario file " +
                            path.string()};
      }
      files.push_back(path.lexically_normal().string());
    }
    if (files.empty()) return world::Error{suite + ": the list names no scenario files"};
  } else if (fs::is_regular_file(suite, error)) {
    files.push_back(suite);
  } else {
    return world::Error{suite + ": expected a folder of scenarios, a .yaml file or a .txt list"};
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<EvalJob> makeJobs(const std::vector<std::string>& files,
                              const std::vector<std::string>& modes) {
  std::vector<EvalJob> jobs;
  for (const auto& file : files) {
    for (const auto& mode : modes) jobs.push_back({file, mode});
  }
  return jobs;
}

world::Result<std::vector<EvalJob>> selectShard(const std::vector<EvalJob>& jobs, int index,
                                                int count) {
  if (count < 1 || index < 0 || index >= count) {
    return world::Error{"--shard " + std::to_string(index) + "/" + std::to_string(count) +
                        ": expected i/n with n >= 1 and 0 <= i < n"};
  }
  // By scenario, not by job: both modes of a scene land in one shard, so shards hold a mix
  // of fast baseline and slower agentic runs.
  std::vector<std::string> files;
  for (const EvalJob& job : jobs) {
    if (std::find(files.begin(), files.end(), job.scenario_file) == files.end()) {
      files.push_back(job.scenario_file);
    }
  }
  std::vector<EvalJob> selected;
  for (const EvalJob& job : jobs) {
    const auto position = std::find(files.begin(), files.end(), job.scenario_file) - files.begin();
    if (position % count == index) selected.push_back(job);
  }
  return selected;
}

namespace {

/// The record of a job that produced none of its own.
RunRecord unfinishedRecord(const EvalJob& job, const std::string& outcome,
                           const std::string& verdict, const std::string& run_dir) {
  RunRecord record;
  record.file = job.scenario_file;
  record.scenario = fs::path(job.scenario_file).stem().string();
  record.mode = job.mode;
  if (const auto scenario = world::loadScenario(job.scenario_file)) {
    record.scenario = scenario->name;
    record.family = scenario->family;
    record.expected = world::toString(job.mode == "baseline" ? scenario->expect.baseline
                                                             : scenario->expect.agentic);
  }
  record.outcome = outcome;
  record.verdict = verdict;
  record.run_dir = run_dir;
  return record;
}

/// Why p2p_run_scenario refused its input: its "p2p_run_scenario: ..." message with the lines
/// after it, joined, or the log's last line.
std::string refusalOf(const fs::path& log) {
  std::ifstream in(log);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) lines.push_back(line);
  }
  if (lines.empty()) return "";
  std::size_t from = lines.size() - 1;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].rfind("p2p_run_scenario: ", 0) == 0) from = i;
  }
  std::string text;
  for (std::size_t i = from; i < lines.size() && i < from + 4; ++i) {
    text += (text.empty() ? "" : " ") + lines[i];
  }
  return text;
}

struct Running {
  std::size_t index = 0;
  pid_t pid = -1;
  std::chrono::steady_clock::time_point started;
  fs::path dir;
};

std::string formatDuration(double seconds) {
  const long total = std::lround(std::max(0.0, seconds));
  std::ostringstream out;
  out << total / 60 << ':' << std::setw(2) << std::setfill('0') << total % 60;
  return out.str();
}

/// Starts p2p_run_scenario for the job in its own process group (so that a kill reaches the
/// offline backend it may start), with stdout and stderr to <dir>/log.txt.
pid_t spawnJob(const EvalJob& job, const WorkerOptions& options, const fs::path& dir) {
  std::vector<std::string> args = {
      options.runner_binary, job.scenario_file, "--out",
      dir.string(),          "--record",        (dir / "record.json").string()};
  if (job.mode == "baseline") args.push_back("--baseline-only");
  args.insert(args.end(), options.runner_args.begin(), options.runner_args.end());
  std::vector<char*> argv;
  for (auto& arg : args) argv.push_back(arg.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  const std::string log = (dir / "log.txt").string();
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attributes, 0);
  pid_t pid = -1;
  const int failed =
      posix_spawn(&pid, options.runner_binary.c_str(), &actions, &attributes, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  return failed ? -1 : pid;
}

/// What a finished process left: its record, or one that says why there is none.
RunRecord collect(const EvalJob& job, const Running& run, int status) {
  const fs::path record_path = run.dir / "record.json";
  const std::string log = (run.dir / "log.txt").string();
  if (WIFEXITED(status) && WEXITSTATUS(status) <= 1) {
    std::ifstream in(record_path);
    try {
      RunRecord record = runner::runRecordFromJson(nlohmann::json::parse(in));
      record.file = job.scenario_file;
      return record;
    } catch (const nlohmann::json::exception& error) {
      return unfinishedRecord(
          job, "error",
          "the run left no readable record (" + std::string(error.what()) + "); see " + log,
          run.dir.string());
    }
  }
  if (WIFEXITED(status)) {
    const std::string why = refusalOf(run.dir / "log.txt");
    return unfinishedRecord(job, "error",
                            "unusable input (exit " + std::to_string(WEXITSTATUS(status)) +
                                "): " + (why.empty() ? "see " + log : why),
                            run.dir.string());
  }
  return unfinishedRecord(job, "crashed",
                          "p2p_run_scenario died of signal " + std::to_string(WTERMSIG(status)) +
                              " (" + strsignal(WTERMSIG(status)) + "); see " + log,
                          run.dir.string());
}

}  // namespace

std::vector<RunRecord> runJobs(const std::vector<EvalJob>& jobs, const WorkerOptions& options,
                               std::ostream& progress) {
  std::vector<RunRecord> records(jobs.size());
  std::vector<Running> running;
  std::size_t next = 0;
  std::size_t done = 0;
  int passed = 0;
  const auto start = std::chrono::steady_clock::now();
  const auto seconds = [](auto duration) {
    return std::chrono::duration<double>(duration).count();
  };
  const auto finished = [&](std::size_t index, RunRecord record) {
    ++done;
    passed += record.pass ? 1 : 0;
    const double elapsed = seconds(std::chrono::steady_clock::now() - start);
    const double eta =
        elapsed / static_cast<double>(done) * static_cast<double>(jobs.size() - done);
    progress << "[p2p_eval] " << done << '/' << jobs.size() << " done, " << passed << " pass, "
             << formatDuration(elapsed) << " elapsed, ETA " << formatDuration(eta) << "  "
             << record.scenario << " (" << record.mode << "): " << record.outcome
             << (record.pass ? " PASS" : " FAIL") << std::endl;
    records[index] = std::move(record);
  };

  while (done < jobs.size()) {
    while (running.size() < static_cast<std::size_t>(std::max(1, options.jobs)) &&
           next < jobs.size()) {
      const EvalJob& job = jobs[next];
      const fs::path dir = fs::path(options.out_dir) / "runs" / job.name();
      std::error_code error;
      fs::remove_all(dir, error);
      fs::create_directories(dir, error);
      const pid_t pid = error ? -1 : spawnJob(job, options, dir);
      if (pid < 0) {
        finished(next, unfinishedRecord(
                           job, "error",
                           "cannot start " + options.runner_binary + ": " + std::strerror(errno),
                           dir.string()));
      } else {
        running.push_back({next, pid, std::chrono::steady_clock::now(), dir});
      }
      ++next;
    }
    for (auto it = running.begin(); it != running.end();) {
      int status = 0;
      const pid_t result = waitpid(it->pid, &status, WNOHANG);
      if (result == it->pid) {
        finished(it->index, collect(jobs[it->index], *it, status));
        it = running.erase(it);
        continue;
      }
      if (seconds(std::chrono::steady_clock::now() - it->started) > options.timeout_s) {
        kill(-it->pid, SIGKILL);
        waitpid(it->pid, &status, 0);
        std::ostringstream why;
        why << "killed after " << options.timeout_s << " s of wall time (--timeout); see "
            << (it->dir / "log.txt").string();
        finished(it->index,
                 unfinishedRecord(jobs[it->index], "wall_timeout", why.str(), it->dir.string()));
        it = running.erase(it);
        continue;
      }
      ++it;
    }
    if (!running.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return records;
}

world::Result<std::vector<RunRecord>> readResults(const std::string& path) {
  std::ifstream in(path);
  if (!in) return world::Error{path + ": cannot open the results"};
  std::vector<RunRecord> records;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    try {
      records.push_back(runner::runRecordFromJson(nlohmann::json::parse(line)));
    } catch (const nlohmann::json::exception& error) {
      return world::Error{path + ":" + std::to_string(number) +
                          ": not a run record: " + error.what()};
    }
  }
  return records;
}

world::Result<std::vector<RunRecord>> mergeResults(const std::vector<std::string>& dirs) {
  std::vector<RunRecord> merged;
  std::map<std::pair<std::string, std::string>, std::string> seen;
  for (const auto& dir : dirs) {
    const auto records = readResults((fs::path(dir) / "results.jsonl").string());
    if (!records) return world::Error{records.error()};
    for (const RunRecord& record : records.value()) {
      const auto key = std::make_pair(record.file, record.mode);
      const auto [at, inserted] = seen.emplace(key, dir);
      if (!inserted) {
        return world::Error{record.file + " (" + record.mode + ") is in both " + at->second +
                            " and " + dir + ": shards must not overlap"};
      }
      merged.push_back(record);
    }
  }
  std::sort(merged.begin(), merged.end(), [](const RunRecord& a, const RunRecord& b) {
    return std::tie(a.file, a.mode) < std::tie(b.file, b.mode);
  });
  return merged;
}

world::Result<std::vector<std::string>> writeSuiteOutputs(const std::vector<RunRecord>& records,
                                                          const std::string& dir) {
  std::error_code error;
  fs::create_directories(dir, error);
  if (error) return world::Error{"cannot create " + dir + ": " + error.message()};
  const fs::path out(dir);
  std::vector<std::string> written;
  const auto text = [&](const std::string& name, const std::string& content) {
    std::ofstream file(out / name);
    file << content;
    written.push_back((out / name).string());
    return static_cast<bool>(file);
  };
  std::string lines;
  for (const RunRecord& record : records) lines += runner::toJson(record).dump() + "\n";
  const SuiteSummary summary = summarize(records);
  bool ok = text("results.jsonl", lines) && text("summary.md", toMarkdown(summary)) &&
            text("summary.json", toJson(summary).dump(2) + "\n") &&
            text("report.html", reportHtml(records, dir));
  for (const auto& [name, image] : {std::make_pair("pass_rate.png", plotPassRates(summary)),
                                    std::make_pair("agent_costs.png", plotAgentCosts(summary))}) {
    ok = ok && cv::imwrite((out / name).string(), image);
    written.push_back((out / name).string());
  }
  if (!ok) return world::Error{"cannot write the results into " + dir};
  return written;
}

}  // namespace p2p::eval
