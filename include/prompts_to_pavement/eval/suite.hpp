#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "prompts_to_pavement/runner/run_record.hpp"
#include "prompts_to_pavement/world/result.hpp"

namespace p2p::eval {

/// One scenario in one mode ("baseline" or "agentic").
struct EvalJob {
  std::string scenario_file;
  std::string mode;
  /// "<file stem>-<mode>": the job's run folder under <out>/runs/.
  std::string name() const;
};

/// The scenario files a suite argument names, sorted: every *.yaml in a folder, a single
/// .yaml file, or a .txt list (one path per line, relative to the list; # starts a comment).
world::Result<std::vector<std::string>> listScenarioFiles(const std::string& suite);

/// Every file in every mode, in file order.
std::vector<EvalJob> makeJobs(const std::vector<std::string>& files,
                              const std::vector<std::string>& modes);

/// The jobs of shard `index` of `count` (0 <= index < count): those of every count-th
/// scenario from the index-th, in both modes, so shards of one suite are disjoint, cover it,
/// and are about equally long.
world::Result<std::vector<EvalJob>> selectShard(const std::vector<EvalJob>& jobs, int index,
                                                int count);

struct WorkerOptions {
  /// The p2p_run_scenario executable each job runs in its own process.
  std::string runner_binary;
  /// Arguments added to every run (e.g. --agents-config FILE).
  std::vector<std::string> runner_args;
  std::string out_dir;
  int jobs = 1;
  /// Wall seconds after which a job's process group is killed and the run recorded as
  /// wall_timeout.
  double timeout_s = 900.0;
};

/// Runs the jobs in up to `options.jobs` worker processes and returns one record per job in
/// job order. A run that cannot start, exits with unusable input, crashes or overruns is
/// recorded as such (outcome error, crashed or wall_timeout; never a pass). Writes a
/// progress line per finished job to `progress`.
std::vector<runner::RunRecord> runJobs(const std::vector<EvalJob>& jobs,
                                       const WorkerOptions& options, std::ostream& progress);

/// results.jsonl back into records; the error names the file and line.
world::Result<std::vector<runner::RunRecord>> readResults(const std::string& path);

/// The records of several result folders (each holding results.jsonl), as one suite. A run
/// (file and mode) present in two folders is an error: shards must not overlap.
world::Result<std::vector<runner::RunRecord>> mergeResults(const std::vector<std::string>& dirs);

/// results.jsonl, summary.md, summary.json, report.html (reportHtml), pass_rate.png and
/// agent_costs.png into `dir`; returns the paths written.
world::Result<std::vector<std::string>> writeSuiteOutputs(
    const std::vector<runner::RunRecord>& records, const std::string& dir);

}  // namespace p2p::eval
