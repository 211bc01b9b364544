// The Slurm job script's text: the array, the options, scratch and the move into results/.
#include <catch2/catch.hpp>

#include <siglab/sweep/slurm_script.hpp>

using namespace siglab::sweep;

TEST_CASE("array_spec folds runs of indices into ranges", "[sweep]") {
  CHECK(array_spec({0, 1, 2, 3}) == "0-3");
  CHECK(array_spec({0, 2, 3, 4, 7, 9, 10}) == "0,2-4,7,9-10");
  CHECK(array_spec({5}) == "5");
}

TEST_CASE("the job script runs one cell per task on scratch and moves its file", "[sweep]") {
  std::vector<Cell> cells(3);
  for (size_t i = 0; i < 3; ++i) {
    cells[i].index = i;
    cells[i].key = "k" + std::to_string(i);
  }
  SlurmOptions o;
  o.siglab = "/opt/siglab/bin/siglab";
  o.out_dir = "/shared/it's here";
  o.partition = "gpu";
  o.time = "01:00:00";
  o.cpus = 2;
  o.max_parallel = 8;
  o.run_args = {"--plugin-dir", "/p"};
  const std::string s = slurm_script(cells, {0, 2}, o);
  using Catch::Contains;
  CHECK_THAT(s, Contains("#SBATCH --array=0,2%8\n") && Contains("#SBATCH --partition=gpu\n") &&
                    Contains("#SBATCH --time=01:00:00\n") && Contains("#SBATCH --cpus-per-task=2\n"));
  CHECK_THAT(s, Contains("out='/shared/it'\\''s here'\n"));  // quoted for bash
  CHECK_THAT(s, Contains("keys=(\nk0\nk1\nk2\n)"));
  CHECK_THAT(s, Contains("${TMPDIR:-/tmp}"));
  CHECK_THAT(s, Contains("trap 'echo"));  // SIGTERM at the time limit: the file still moves
  // Requeueable, warned 300 s (the default) before the limit, and the warning passed on to siglab.
  CHECK_THAT(s, Contains("#SBATCH --requeue\n") && Contains("#SBATCH --signal=B:TERM@300\n") &&
                    Contains("kill -TERM \"$pid\""));
  // A task run again gets its cell's file and checkpoint back; the checkpoint moves after the file.
  CHECK_THAT(s, Contains("cp -r \"$res-checkpoints\" \"$db-checkpoints\""));
  CHECK(s.find("mv -f \"$part\" \"$res\"") < s.find("mv \"$part\" \"$res-checkpoints\""));
  CHECK_THAT(s, Contains("--index \"$i\" --db \"$db\" --quiet '--plugin-dir' '/p'"));
  CHECK_THAT(s, Contains("res=\"$out/results/$key.db\"") && Contains("mv -f \"$part\" \"$res\""));
  CHECK(slurm_result_path("/r", "abc") == "/r/results/abc.db");
  // No partition or time: the cluster's defaults, no empty #SBATCH lines.
  SlurmOptions bare = o;
  bare.partition.clear();
  bare.time.clear();
  bare.max_parallel = 0;
  bare.signal_grace = 0;
  const std::string b = slurm_script(cells, {0, 1, 2}, bare);
  CHECK_THAT(b, !Contains("--partition") && !Contains("--time") && Contains("#SBATCH --array=0-2\n"));
  CHECK_THAT(b, !Contains("--signal"));
}
