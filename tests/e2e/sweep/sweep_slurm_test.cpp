// siglab sweep slurm against a real Slurm: a one-node cluster on localhost (munged, slurmctld,
// slurmd from the Debian packages, run as root with a private slurm.conf and munge socket, no
// cgroups), a job array submitted, waited for, its result files merged and checked; and a task
// requeued mid-run (scontrol requeue) that resumes its cell from its checkpoint. Skipped,
// with the reason, only where the Slurm packages are not installed; .ci/run installs them through
// scripts/install-deps.sh. The daemons run as root (SlurmUser=root): elsewhere the test fails,
// saying so, rather than passing without having tested anything.
#include <catch2/catch.hpp>

#include "run_tables.hpp"
#include "sqlite_rows.hpp"
#include "sweep_support.hpp"

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <thread>

using namespace siglab::test;
namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kDaemons = {"/usr/sbin/munged", "/usr/sbin/slurmctld", "/usr/sbin/slurmd",
                                           "/usr/bin/sbatch", "/usr/bin/squeue", "/usr/bin/sinfo"};

std::string why_not_runnable() {
  for (const auto& d : kDaemons)
    if (!fs::exists(d)) return d + " is not installed (apt-get install munge slurmctld slurmd slurm-client)";
  return "";
}

std::string short_hostname() {
  char name[256] = {0};
  gethostname(name, sizeof name - 1);
  std::string h = name;
  return h.substr(0, h.find('.'));
}

// Starts the three daemons in `dir` and stops them (by their pid files) when destroyed, also
// when a REQUIRE fails in between.
class LocalCluster {
 public:
  explicit LocalCluster(const TempDir& dir) : dir_(dir) {
    fs::create_directories(dir.file("munge"));
    fs::create_directories(dir.file("state"));
    fs::create_directories(dir.file("spool"));
    // munged refuses a socket directory others may write to.
    fs::permissions(dir.file("munge"), fs::perms(0755));
    fs::permissions(dir.path(), fs::perms(0755));
    // Ports of our own, so a cluster of another test run (or a real one) is never reached.
    const int port = 20000 + int(getpid() % 20000);
    const std::string host = short_hostname();
    const std::string d = dir.path();
    write_file(dir.file("slurm.conf"),
               "ClusterName=siglabtest\nSlurmctldHost=" + host + "\n"
               "AuthType=auth/munge\nCredType=cred/munge\nAuthInfo=socket=" + d + "/munge/munge.socket,cred_expire=10\n"
               // A requeued job waits cred_expire seconds, and pending jobs are looked at every
               // sched_interval: kept short, so a requeue test takes seconds, not minutes.
               "SchedulerParameters=sched_interval=2\n"
               "ProctrackType=proctrack/linuxproc\nTaskPlugin=task/none\n"
               "SelectType=select/cons_tres\nSelectTypeParameters=CR_Core\n"
               "SlurmctldPort=" + std::to_string(port) + "\nSlurmdPort=" + std::to_string(port + 1) + "\n"
               "StateSaveLocation=" + d + "/state\nSlurmdSpoolDir=" + d + "/spool\n"
               "SlurmctldPidFile=" + d + "/slurmctld.pid\nSlurmdPidFile=" + d + "/slurmd.pid\n"
               "SlurmctldLogFile=" + d + "/slurmctld.log\nSlurmdLogFile=" + d + "/slurmd.log\n"
               "SlurmUser=root\nSlurmdUser=root\nReturnToService=2\nMpiDefault=none\n"
               "JobAcctGatherType=jobacct_gather/none\nAccountingStorageType=accounting_storage/none\n"
               "JobCompType=jobcomp/none\nMailProg=/bin/true\n"
               "NodeName=" + host + " CPUs=" + std::to_string(std::max(1u, std::thread::hardware_concurrency())) +
               " State=UNKNOWN\n"
               "PartitionName=test Nodes=" + host + " Default=YES MaxTime=INFINITE State=UP\n");
    setenv("SLURM_CONF", dir.file("slurm.conf").c_str(), 1);
    // Daemons fork away; their output goes to files, never to the pipe run() reads.
    start("/usr/sbin/munged --force --socket=" + d + "/munge/munge.socket --pid-file=" + d +
          "/munge/munged.pid --log-file=" + d + "/munge/munged.log --seed-file=" + d + "/munge/seed");
    start("/usr/sbin/slurmctld -f " + d + "/slurm.conf");
    start("/usr/sbin/slurmd -f " + d + "/slurm.conf");
  }
  ~LocalCluster() {
    for (const char* pidfile : {"slurmd.pid", "slurmctld.pid", "munge/munged.pid"}) stop(dir_.file(pidfile));
    unsetenv("SLURM_CONF");
  }

  // Waits until the node takes jobs.
  bool wait_idle(int seconds) {
    for (int i = 0; i < seconds * 5; ++i) {
      if (shell("sinfo -h -o %t").out.find("idle") != std::string::npos) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
    return false;
  }
  std::string logs() const {
    return read_file(dir_.file("slurmctld.log")) + read_file(dir_.file("slurmd.log"));
  }

 private:
  void start(const std::string& command) {
    const auto r = shell(command + " </dev/null >>" + dir_.file("daemons.out") + " 2>&1");
    if (r.exit_code != 0) FAIL(command + " failed: " + read_file(dir_.file("daemons.out")));
  }
  static void stop(const std::string& pidfile) {
    if (!fs::exists(pidfile)) return;
    const pid_t pid = std::atoi(read_file(pidfile).c_str());
    if (pid <= 1 || kill(pid, SIGTERM) != 0) return;
    for (int i = 0; i < 100 && kill(pid, 0) == 0; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (kill(pid, 0) == 0) kill(pid, SIGKILL);
  }
  const TempDir& dir_;
};

}  // namespace

TEST_CASE("sweep slurm: a job array on a one-node cluster runs every cell into its own file", "[e2e][slurm]") {
  if (const auto why = why_not_runnable(); !why.empty()) {
    WARN("Slurm test skipped: " + why);
    SUCCEED("skipped: " + why);
    return;
  }
  INFO("the one-node cluster runs its daemons as root; this process has euid " << geteuid());
  TempDir dir("sweep-slurm");
  LocalCluster cluster(dir);
  const bool idle = cluster.wait_idle(60);
  INFO("slurm logs:\n" << cluster.logs());
  REQUIRE(idle);

  // 4 cells: three seeds of random, and one cell that fails mid-run (its file is moved too).
  const auto sweep = write_sweep(dir, {{"algorithm", {"random", {{"name", "failing"}, {"config", {{"fail_at", 1500}}}}}},
                                       {"seed", {1, 2, 3}}});
  // The sweep file above makes 6 cells; keep 4 by excluding failing seeds 2 and 3.
  {
    auto j = nlohmann::json::parse(read_file(sweep));
    j["exclude"] = {{{"algorithm", {{"name", "failing"}, {"config", {{"fail_at", 1500}}}}}, {"seed", 2}},
                    {{"algorithm", {{"name", "failing"}, {"config", {{"fail_at", 1500}}}}}, {"seed", 3}}};
    write_file(sweep, j.dump(2));
  }
  const std::string out = dir.file("slurm");
  const auto wrote = run_siglab({"sweep", "slurm", sweep, "--out", out, "--cpus", "1", "--time", "00:05:00",
                                 "--plugin-dir", kFailingPlugins});
  REQUIRE(wrote.exit_code == 0);
  CHECK_THAT(wrote.out, Catch::Contains("(4 of 4 cells)"));
  const auto keys = manifest_keys(out + "/manifest.jsonl");
  REQUIRE(keys.size() == 4);
  CHECK_THAT(read_file(out + "/sweep.sbatch"), Catch::Contains("#SBATCH --array=0-3\n"));

  const auto submitted = shell("sbatch --parsable " + out + "/sweep.sbatch");
  INFO("sbatch: " << submitted.out);
  REQUIRE(submitted.exit_code == 0);
  const std::string job = submitted.out.substr(0, submitted.out.find_first_of(";\n"));
  bool done = false;
  for (int i = 0; i < 90 * 5 && !done; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    done = shell("squeue -h -j " + job).out.find_first_not_of(" \n") == std::string::npos;
  }
  INFO("squeue: " << shell("squeue").out);
  REQUIRE(done);  // within 90 s

  // Every task left its cell's file in results/ (nothing half-copied), named by the cell's key.
  for (const auto& k : keys) CHECK(fs::exists(out + "/results/" + k + ".db"));
  size_t partial = 0;
  for (const auto& e : fs::directory_iterator(out + "/results"))
    if (e.path().filename().string().front() == '.') ++partial;
  CHECK(partial == 0);

  std::vector<std::string> merge = {"merge", dir.file("all.db")};
  for (const auto& k : keys) merge.push_back(out + "/results/" + k + ".db");
  const auto merged = run_siglab(merge);
  REQUIRE(merged.exit_code == 0);
  CHECK_THAT(merged.out, Catch::Contains("4 run(s) added") && Catch::Contains("integrity and foreign keys ok"));
  CHECK(query(dir.file("all.db"), "SELECT algorithm, seed, status FROM runs ORDER BY algorithm, seed") ==
        Rows{{"failing", "1", "failed"}, {"random", "1", "finished"}, {"random", "2", "finished"},
             {"random", "3", "finished"}});
  CHECK(query_one(dir.file("all.db"), "SELECT count(DISTINCT run_key) FROM runs WHERE run_key IN ('" + keys[0] +
                                          "','" + keys[1] + "','" + keys[2] + "','" + keys[3] + "')") == "4");
  CHECK(query_one(dir.file("all.db"), "SELECT count(*) FROM v_eval") != "0");
  // The failed cell's reason came along in its file.
  CHECK_THAT(query_one(dir.file("all.db"), "SELECT failure_reason FROM runs WHERE status = 'failed'"),
             Catch::Contains("diverged"));

  // Writing the script again resubmits only what did not finish: the failing cell (index 3).
  const auto again = run_siglab({"sweep", "slurm", sweep, "--out", out, "--plugin-dir", kFailingPlugins});
  REQUIRE(again.exit_code == 0);
  CHECK_THAT(again.out, Catch::Contains("(1 of 4 cells)"));
  CHECK_THAT(read_file(out + "/sweep.sbatch"), Catch::Contains("#SBATCH --array=3\n"));
}

TEST_CASE("sweep slurm: a task requeued mid-run checkpoints, and resumes its cell when it runs again",
          "[e2e][slurm]") {
  if (const auto why = why_not_runnable(); !why.empty()) {
    WARN("Slurm test skipped: " + why);
    SUCCEED("skipped: " + why);
    return;
  }
  TempDir dir("sweep-requeue");
  LocalCluster cluster(dir);
  const bool idle = cluster.wait_idle(60);
  INFO("slurm logs:\n" << cluster.logs());
  REQUIRE(idle);

  // One cell of some seconds, checkpointed every 10,000 timesteps.
  const auto sweep = write_sweep(dir, {{"seed", {4}}}, 150000);
  {
    auto j = nlohmann::json::parse(read_file(sweep));
    j["base"]["trainer"]["checkpoint_every"] = 10000;
    j["base"]["trainer"]["eval_every"] = 50000;
    write_file(sweep, j.dump(2));
  }
  const std::string out = dir.file("slurm");
  REQUIRE(run_siglab({"sweep", "slurm", sweep, "--out", out, "--signal-grace", "60"}).exit_code == 0);
  const std::string script = read_file(out + "/sweep.sbatch");
  CHECK_THAT(script, Catch::Contains("#SBATCH --requeue\n") && Catch::Contains("#SBATCH --signal=B:TERM@60\n"));
  const auto keys = manifest_keys(out + "/manifest.jsonl");
  REQUIRE(keys.size() == 1);

  // The cell's scratch lives under our TMPDIR (sbatch passes the environment on), so the test
  // sees when its first checkpoint is there.
  fs::create_directories(dir.file("scratch"));
  const auto submitted = shell("TMPDIR=" + dir.file("scratch") + " sbatch --parsable " + out + "/sweep.sbatch");
  INFO("sbatch: " << submitted.out);
  REQUIRE(submitted.exit_code == 0);
  const std::string job = submitted.out.substr(0, submitted.out.find_first_of(";\n"));
  auto checkpoint_on_scratch = [&] {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir.file("scratch"), ec))
      if (fs::exists(e.path() / (keys[0] + ".db-checkpoints") / "run-1.ckpt")) return true;
    return false;
  };
  bool started = false;
  for (int i = 0; i < 60 * 20 && !started; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    started = checkpoint_on_scratch();
  }
  REQUIRE(started);
  const auto requeue = shell("scontrol requeue " + job);
  INFO("scontrol requeue: " << requeue.out);
  REQUIRE(requeue.exit_code == 0);

  // The interrupted attempt's file and checkpoint come back to results/, then the task runs again.
  bool done = false;
  for (int i = 0; i < 180 * 5 && !done; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    done = shell("squeue -h -j " + job).out.find_first_not_of(" \n") == std::string::npos;
  }
  INFO("squeue: " << shell("squeue").out);
  INFO("task log: " << shell("cat " + out + "/logs/*.log").out);
  REQUIRE(done);  // within 180 s
  const std::string result = out + "/results/" + keys[0] + ".db";
  REQUIRE(fs::exists(result));
  CHECK(query(result, "SELECT run_id, status FROM runs") == Rows{{"1", "finished"}});
  CHECK(query_one(result, "SELECT count(*) FROM events WHERE kind = 'resume'") == "1");
  CHECK_FALSE(fs::exists(result + "-checkpoints"));  // finished: nothing left to resume from

  // The same cell run here, left alone: the same tables.
  const std::string reference = dir.file("reference.db");
  REQUIRE(run_siglab({"run", "--manifest", out + "/manifest.jsonl", "--index", "0", "--db", reference, "--quiet"})
              .exit_code == 0);
  require_same_tables(reference, result);
}
