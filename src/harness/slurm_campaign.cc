#include "snav/harness/slurm_campaign.h"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "snav/harness/campaign_merge.h"
#include "snav/os/output_file.h"
#include "snav/eval/result_store.h"
#include "snav/os/child_process.h"

namespace snav::harness {

namespace fs = std::filesystem;
using nlohmann::json;

void SlurmOptions::validate() const {
  if (shards < 1 || shards > 100000) throw std::invalid_argument("--shards must be in [1, 100000]");
  if (retries < 0 || retries > 100) throw std::invalid_argument("--retries must be in [0, 100]");
}

namespace {

/// A word for a bash script, single-quoted.
std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string snav_binary() { return fs::read_symlink("/proc/self/exe").string(); }

}  // namespace

json SlurmCampaign::to_json() const {
  json j = {{"schema_version", schema_version},
            {"kind", spec.kind},
            {"name", spec.name},
            {"out", spec.out},
            {"shards", shards},
            {"task_args", spec.task_args},
            {"merge_args", spec.merge_args},
            {"suite", spec.suite},
            {"baseline", spec.baseline},
            {"update_baseline", spec.update_baseline},
            {"jobs", spec.jobs},
            {"snav", snav},
            {"retries", retries},
            {"sbatch", {{"partition", partition}, {"time_limit", time_limit}, {"args", sbatch_args}}},
            {"attempts", json::array()}};
  for (const SlurmAttempt& a : attempts)
    j["attempts"].push_back({{"array_job", a.array_job},
                             {"finish_job", a.finish_job},
                             {"shards", a.shards},
                             {"submitted_at", a.submitted_at}});
  if (merged_exit_status)
    j["merged"] = {{"exit_status", *merged_exit_status}, {"attempts", merged_attempts}};
  return j;
}

SlurmCampaign SlurmCampaign::from_json(const json& j) {
  try {
    SlurmCampaign c;
    if (j.at("schema_version").get<int>() != c.schema_version)
      throw std::invalid_argument("written by another version of snav");
    c.spec.kind = j.at("kind").get<std::string>();
    c.spec.name = j.at("name").get<std::string>();
    c.spec.out = j.at("out").get<std::string>();
    c.spec.task_args = j.at("task_args").get<std::vector<std::string>>();
    c.spec.merge_args = j.at("merge_args").get<std::vector<std::string>>();
    c.spec.suite = j.at("suite").get<std::string>();
    c.spec.baseline = j.at("baseline").get<std::string>();
    c.spec.update_baseline = j.at("update_baseline").get<bool>();
    c.spec.jobs = j.at("jobs").get<int>();
    c.shards = j.at("shards").get<int>();
    c.snav = j.at("snav").get<std::string>();
    c.retries = j.at("retries").get<int>();
    const json& o = j.at("sbatch");
    c.partition = o.at("partition").get<std::string>();
    c.time_limit = o.at("time_limit").get<std::string>();
    c.sbatch_args = o.at("args").get<std::vector<std::string>>();
    for (const json& a : j.at("attempts"))
      c.attempts.push_back({a.at("array_job").get<std::string>(),
                            a.at("finish_job").get<std::string>(),
                            a.at("shards").get<std::vector<int>>(),
                            a.at("submitted_at").get<double>()});
    if (const auto m = j.find("merged"); m != j.end()) {
      c.merged_exit_status = m->at("exit_status").get<int>();
      c.merged_attempts = m->at("attempts").get<int>();
    }
    return c;
  } catch (const json::exception& e) {
    throw std::invalid_argument(e.what());
  }
}

namespace {

SlurmCampaign read_campaign(const std::string& dir) {
  const std::string path = dir + "/slurm/campaign.json";
  std::ifstream in(path);
  if (!in)
    throw std::invalid_argument(path +
                                ": no Slurm campaign here (fix: give the --out folder of "
                                "`snav regress ... --slurm`)");
  const json j = json::parse(in, nullptr, false);
  try {
    if (j.is_discarded()) throw std::invalid_argument("not JSON");
    return SlurmCampaign::from_json(j);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(path + ": not a campaign file: " + e.what() +
                                " (fix: submit the campaign again)");
  }
}

void write_campaign(const SlurmCampaign& c) {
  os::write_file_atomic(c.spec.out + "/slurm/campaign.json", c.to_json().dump(2) + "\n");
}

/// The job id sbatch --parsable printed ("id" or "id;cluster").
std::string submit(const std::vector<std::string>& argv) {
  const os::ProcessResult r = os::run_process(argv);
  std::string id = r.output.substr(0, r.output.find_first_of(";\n"));
  if (r.status != 0 || id.empty() || id.find_first_not_of("0123456789") != std::string::npos) {
    std::string cmd;
    for (const std::string& a : argv) cmd += (cmd.empty() ? "" : " ") + a;
    throw std::runtime_error("sbatch failed (exit " + std::to_string(r.status) + "): " + cmd +
                             "\n" + r.output);
  }
  return id;
}

std::vector<std::string> sbatch_common(const SlurmCampaign& c, const std::string& name,
                                       const std::string& output) {
  std::vector<std::string> a = {"sbatch", "--parsable", "--job-name=" + name, "--output=" + output};
  if (!c.partition.empty()) a.push_back("--partition=" + c.partition);
  if (!c.time_limit.empty()) a.push_back("--time=" + c.time_limit);
  a.insert(a.end(), c.sbatch_args.begin(), c.sbatch_args.end());
  return a;
}

/// "0,2,5": the --array list of the shards.
std::string array_list(const std::vector<int>& shards) {
  std::string s;
  for (int i : shards) s += (s.empty() ? "" : ",") + std::to_string(i);
  return s;
}

/// Submits one attempt: the array of `shards` and a finish job after it; records both.
void submit_attempt(SlurmCampaign& c, const std::vector<int>& shards) {
  const std::string out = c.spec.out, slurm = out + "/slurm";
  const std::string name = "snav-" + c.spec.name;
  std::vector<std::string> task = sbatch_common(c, name, slurm + "/task-%A_%a.out");
  // --requeue: a preempted task starts again, and --resume skips what it had finished.
  task.insert(task.end(), {"--requeue", "--array=" + array_list(shards), slurm + "/task.sh"});
  // When the array was handed to Slurm (epoch s): a task's start minus this is its latency.
  const double at =
      std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  const std::string array_job = submit(task);
  std::vector<std::string> finish = sbatch_common(c, name + "-finish", slurm + "/finish-%j.out");
  finish.insert(finish.end(), {"--dependency=afterany:" + array_job, slurm + "/finish.sh"});
  const std::string finish_job = submit(finish);
  c.attempts.push_back({array_job, finish_job, shards, at});
  write_campaign(c);
  std::cout << "submitted attempt " << c.attempts.size() << ": array job " << array_job
            << " (shards " << array_list(shards) << "), finish job " << finish_job << "\n";
}

struct ShardState {
  std::size_t results = 0;  // result lines written
  bool complete = false;    // its task's snav ended having run every case
};

std::vector<ShardState> shard_states(const SlurmCampaign& c) {
  std::vector<ShardState> out;
  for (int i = 0; i < c.shards; ++i) {
    const std::string d = c.spec.out + "/shards/" + std::to_string(i);
    out.push_back(
        {eval::read_results(d + "/results.jsonl").size(), fs::exists(d + "/complete.json")});
  }
  return out;
}

}  // namespace

int submit_slurm_campaign(const CampaignSpec& spec, const SlurmOptions& o) {
  o.validate();
  if (os::run_process({"sbatch", "--version"}).status != 0)
    throw std::invalid_argument(
        "--slurm: sbatch is not on PATH (fix: run on a Slurm login "
        "node, or drop --slurm to run here)");
  const fs::path out = fs::absolute(spec.out).lexically_normal();
  if (fs::exists(out / "slurm" / "campaign.json"))
    throw std::invalid_argument(out.string() +
                                " already holds a Slurm campaign (fix: give a new "
                                "--out, or follow it with `snav regress --status " +
                                out.string() + "`)");
  const std::string snav = snav_binary();
  SlurmCampaign c;
  c.spec = spec;
  c.spec.out = out.string();
  c.shards = o.shards;
  c.retries = o.retries;
  c.snav = snav;
  c.partition = o.partition;
  c.time_limit = o.time_limit;
  c.sbatch_args = o.sbatch_args;
  fs::create_directories(out / "slurm");
  fs::create_directories(out / "shards");
  // Task i runs shard i into shards/<i>, resuming whatever an earlier try of it finished;
  // complete.json says its snav ended having run every case (exit 0 or 1), so that a task
  // killed or cancelled on the way leaves none.
  std::string cmd = quoted(snav);
  for (const std::string& arg : spec.task_args) cmd += " " + quoted(arg);
  const std::string shard_dir = quoted(out.string()) + "/shards/$i";
  cmd += " --out " + shard_dir + " --shard $i/" + std::to_string(o.shards) + " --resume --jobs " +
         (spec.jobs > 0 ? std::to_string(spec.jobs) : "\"${SLURM_CPUS_ON_NODE:-1}\"");
  const std::string task =
      "#!/bin/bash\n# Written by snav --slurm: shard $SLURM_ARRAY_TASK_ID of " +
      std::to_string(o.shards) +
      ".\nset -u\ni=$SLURM_ARRAY_TASK_ID\n"
      "echo \"snav-task-start $(date +%s.%N)\"  # scheduling latency, for bench\n"
      "rm -f " +
      shard_dir + "/complete.json\n" + cmd +
      "\nrc=$?\n"
      "if [[ $rc -le 1 ]]; then echo \"{\\\"exit_status\\\": $rc}\" > " +
      shard_dir + "/complete.json; fi\nexit $rc\n";
  os::write_file_atomic((out / "slurm" / "task.sh").string(), task);
  os::write_file_atomic((out / "slurm" / "finish.sh").string(),
                    "#!/bin/bash\n# Written by snav --slurm: resubmit or merge.\nexec " +
                        quoted(snav) + " regress --slurm-finish " + quoted(out.string()) + "\n");
  for (const char* f : {"task.sh", "finish.sh"})
    fs::permissions(out / "slurm" / f, fs::perms::owner_exec | fs::perms::group_exec,
                    fs::perm_options::add);
  std::vector<int> all;
  for (int i = 0; i < o.shards; ++i) all.push_back(i);
  write_campaign(c);
  submit_attempt(c, all);
  std::cout << "follow it with: snav regress --status " << out.string() << "\n";
  return 0;
}

int finish_slurm_campaign(const std::string& dir) {
  SlurmCampaign c = read_campaign(dir);
  const std::vector<ShardState> states = shard_states(c);
  std::vector<int> incomplete;
  for (std::size_t i = 0; i < states.size(); ++i)
    if (!states[i].complete) incomplete.push_back(static_cast<int>(i));
  const int attempts = static_cast<int>(c.attempts.size());
  if (!incomplete.empty() && attempts <= c.retries) {
    std::cout << "finish: " << incomplete.size() << " shard(s) incomplete ("
              << array_list(incomplete) << "): resubmitting them, attempt " << attempts + 1
              << std::endl;
    submit_attempt(c, incomplete);
    return 0;
  }
  if (!incomplete.empty())
    std::cout << "finish: shard(s) " << array_list(incomplete) << " still incomplete after "
              << attempts << " attempt(s): merging what there is" << std::endl;
  const std::string out = c.spec.out;
  int rc = 0;
  if (c.spec.kind == "stress") {
    // The stress command regenerates its cases from its arguments and finishes there.
    std::vector<std::string> argv = {c.snav};
    argv.insert(argv.end(), c.spec.merge_args.begin(), c.spec.merge_args.end());
    argv.insert(argv.end(), {"--out", out, "--merge-shards", out + "/shards"});
    const os::ProcessResult r = os::run_process(argv);
    std::cout << r.output;
    rc = r.status;
  } else {
    MergeSpec m;
    m.suite = c.spec.suite;
    m.out = out;
    m.baseline = c.spec.baseline;
    m.update_baseline = c.spec.update_baseline;
    for (int i = 0; i < c.shards; ++i) {
      const std::string s = out + "/shards/" + std::to_string(i);
      if (fs::exists(s + "/results.jsonl")) m.shards.push_back(s);
    }
    // The exit status `snav merge` gives: 0 all passed, 1 failures or missing cases.
    rc = merge_shards(m).clean() ? 0 : 1;
  }
  c.merged_exit_status = rc;
  c.merged_attempts = attempts;
  write_campaign(c);
  return rc;
}

int print_slurm_status(const std::string& dir, std::ostream& out) {
  const SlurmCampaign c = read_campaign(dir);
  const std::vector<ShardState> states = shard_states(c);
  std::size_t results = 0, complete = 0;
  for (const ShardState& st : states) {
    results += st.results;
    complete += st.complete;
  }
  out << "campaign " << c.spec.out << ": " << c.spec.kind << " " << c.spec.name << ", "
      << states.size() << " shards, " << c.attempts.size() << " attempt(s)\n";
  std::string ids;
  for (const SlurmAttempt& a : c.attempts) {
    out << "  array job " << a.array_job << " (shards " << array_list(a.shards)
        << "), finish job " << a.finish_job << "\n";
    ids += (ids.empty() ? "" : ",") + a.array_job + "," + a.finish_job;
  }
  const os::ProcessResult q = os::run_process({"squeue", "-h", "-o", "%i %T %R", "-j", ids});
  if (q.status == 0 && !q.output.empty()) {
    out << "  in Slurm's queue:\n";
    std::istringstream lines(q.output);
    for (std::string l; std::getline(lines, l);) out << "    " << l << "\n";
  } else {
    out << "  no job of it is queued or running\n";
  }
  for (std::size_t i = 0; i < states.size(); ++i)
    out << "  shard " << i << ": " << states[i].results << " result(s), "
        << (states[i].complete ? "complete" : "not complete") << "\n";
  out << results << " results, " << complete << "/" << states.size() << " shards complete; ";
  if (c.merged_exit_status)
    out << "merged into " << c.spec.out << " (exit status " << *c.merged_exit_status << ")\n";
  else
    out << "not merged yet\n";
  return 0;
}

}  // namespace snav::harness
