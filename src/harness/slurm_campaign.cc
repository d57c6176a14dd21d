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

json read_campaign(const std::string& dir) {
  const std::string path = dir + "/slurm/campaign.json";
  std::ifstream in(path);
  if (!in)
    throw std::invalid_argument(path +
                                ": no Slurm campaign here (fix: give the --out folder of "
                                "`snav regress ... --slurm`)");
  json j = json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.contains("attempts"))
    throw std::invalid_argument(path + ": not a campaign file (fix: submit the campaign again)");
  return j;
}

void write_campaign(const json& c) {
  os::write_file_atomic(c["out"].get<std::string>() + "/slurm/campaign.json", c.dump(2) + "\n");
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

std::vector<std::string> sbatch_common(const json& c, const std::string& name,
                                       const std::string& output) {
  std::vector<std::string> a = {"sbatch", "--parsable", "--job-name=" + name, "--output=" + output};
  const json& o = c["sbatch"];
  if (!o["partition"].get<std::string>().empty())
    a.push_back("--partition=" + o["partition"].get<std::string>());
  if (!o["time_limit"].get<std::string>().empty())
    a.push_back("--time=" + o["time_limit"].get<std::string>());
  for (const json& x : o["args"]) a.push_back(x.get<std::string>());
  return a;
}

/// "0,2,5": the --array list of the shards.
std::string array_list(const std::vector<int>& shards) {
  std::string s;
  for (int i : shards) s += (s.empty() ? "" : ",") + std::to_string(i);
  return s;
}

/// Submits one attempt: the array of `shards` and a finish job after it; records both.
void submit_attempt(json& c, const std::vector<int>& shards) {
  const std::string out = c["out"].get<std::string>(), slurm = out + "/slurm";
  const std::string name = "snav-" + c["name"].get<std::string>();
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
  c["attempts"].push_back({{"array_job", array_job},
                           {"finish_job", finish_job},
                           {"shards", shards},
                           {"submitted_at", at}});
  write_campaign(c);
  std::cout << "submitted attempt " << c["attempts"].size() << ": array job " << array_job
            << " (shards " << array_list(shards) << "), finish job " << finish_job << "\n";
}

struct ShardState {
  std::size_t results = 0;  // result lines written
  bool complete = false;    // its task's snav ended having run every case
};

std::vector<ShardState> shard_states(const json& c) {
  std::vector<ShardState> out;
  for (int i = 0; i < c["shards"].get<int>(); ++i) {
    const std::string d = c["out"].get<std::string>() + "/shards/" + std::to_string(i);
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
  json c = {{"kind", spec.kind},
            {"name", spec.name},
            {"out", out.string()},
            {"shards", o.shards},
            {"task_args", spec.task_args},
            {"merge_args", spec.merge_args},
            {"suite", spec.suite},
            {"baseline", spec.baseline},
            {"update_baseline", spec.update_baseline},
            {"snav", snav},
            {"retries", o.retries},
            {"sbatch",
             {{"partition", o.partition}, {"time_limit", o.time_limit}, {"args", o.sbatch_args}}},
            {"attempts", json::array()}};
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
  json c = read_campaign(dir);
  const std::vector<ShardState> states = shard_states(c);
  std::vector<int> incomplete;
  for (std::size_t i = 0; i < states.size(); ++i)
    if (!states[i].complete) incomplete.push_back(static_cast<int>(i));
  const int attempts = static_cast<int>(c["attempts"].size());
  if (!incomplete.empty() && attempts <= c["retries"].get<int>()) {
    std::cout << "finish: " << incomplete.size() << " shard(s) incomplete ("
              << array_list(incomplete) << "): resubmitting them, attempt " << attempts + 1
              << std::endl;
    submit_attempt(c, incomplete);
    return 0;
  }
  if (!incomplete.empty())
    std::cout << "finish: shard(s) " << array_list(incomplete) << " still incomplete after "
              << attempts << " attempt(s): merging what there is" << std::endl;
  const std::string out = c["out"].get<std::string>();
  int rc = 0;
  if (c["kind"] == "stress") {
    // The stress command regenerates its cases from its arguments and finishes there.
    std::vector<std::string> argv = {c["snav"].get<std::string>()};
    for (const json& a : c["merge_args"]) argv.push_back(a.get<std::string>());
    argv.insert(argv.end(), {"--out", out, "--merge-shards", out + "/shards"});
    const os::ProcessResult r = os::run_process(argv);
    std::cout << r.output;
    rc = r.status;
  } else {
    MergeSpec m;
    m.suite = c["suite"].get<std::string>();
    m.out = out;
    m.baseline = c["baseline"].get<std::string>();
    m.update_baseline = c["update_baseline"].get<bool>();
    for (int i = 0; i < c["shards"].get<int>(); ++i) {
      const std::string s = out + "/shards/" + std::to_string(i);
      if (fs::exists(s + "/results.jsonl")) m.shards.push_back(s);
    }
    // The exit status `snav merge` gives: 0 all passed, 1 failures or missing cases.
    rc = merge_shards(m).clean() ? 0 : 1;
  }
  c["merged"] = {{"exit_status", rc}, {"attempts", attempts}};
  write_campaign(c);
  return rc;
}

int print_slurm_status(const std::string& dir, std::ostream& out) {
  const json c = read_campaign(dir);
  const std::vector<ShardState> states = shard_states(c);
  std::size_t results = 0, complete = 0;
  for (const ShardState& st : states) {
    results += st.results;
    complete += st.complete;
  }
  out << "campaign " << c["out"].get<std::string>() << ": " << c["kind"].get<std::string>() << " "
      << c["name"].get<std::string>() << ", " << states.size() << " shards, "
      << c["attempts"].size() << " attempt(s)\n";
  std::string ids;
  for (const json& a : c["attempts"]) {
    out << "  array job " << a["array_job"].get<std::string>() << " (shards "
        << array_list(a["shards"].get<std::vector<int>>()) << "), finish job "
        << a["finish_job"].get<std::string>() << "\n";
    ids += (ids.empty() ? "" : ",") + a["array_job"].get<std::string>() + "," +
           a["finish_job"].get<std::string>();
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
  if (c.contains("merged"))
    out << "merged into " << c["out"].get<std::string>() << " (exit status "
        << c["merged"]["exit_status"].get<int>() << ")\n";
  else
    out << "not merged yet\n";
  return 0;
}

}  // namespace snav::harness
