// Checkpoint files: everything a run needs to continue bit for bit, in one file beside the
// database (docs/database.md says why not in it). The file is written atomically (a temporary
// file, fsync, rename, fsync of the directory), so a process killed while writing leaves the
// previous checkpoint whole. Its header says which run, build, plugins and config it belongs to;
// loading it into anything else is refused with a message naming each difference.
//
// Layout: "SIGLABCK", u32 format version, u64 length + header JSON, u64 length + body, then the
// SHA-256 (64 hex characters) of everything before it. The body is the trainer's (trainer.cpp).
#pragma once

#include <siglab/db/experiment_db.hpp>
#include <siglab/run/run_config.hpp>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace siglab::run {

// 2: the trainer's body holds the ABI 1.3 advice fields and the imagined buffer's capacity.
inline constexpr uint32_t kCheckpointFormat = 2;

// A missing, truncated, corrupt or foreign checkpoint; the message names the file.
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What a checkpoint must match to be loaded.
struct CheckpointIdentity {
  int64_t run_id = 0;
  std::string host_build;     // SHA-256 of the host executable that wrote it
  std::string config_sha256;  // of the resolved config's JSON text
  nlohmann::json plugins = nlohmann::json::array();  // [{kind, name, version, sha256}]
};

// Where the trainer stood: resume continues from `phase` of `timestep`.
enum class ResumePhase : uint8_t {
  AfterTimestep = 0,  // timestep done; continue with the next
  BeforeEval = 1,     // the timestep's training done, its evaluation round not (a stop cut it)
  FinalEval = 2,      // every timestep done, the final evaluation round not
};

struct Checkpoint {
  CheckpointIdentity identity;
  int64_t timestep = 0, env_steps = 0;
  ResumePhase phase = ResumePhase::AfterTimestep;
  db::RowMarks marks;
  std::vector<uint8_t> body;
};

// DB_PATH-checkpoints/run-<run_id>.ckpt (beside the database, like SQLite's -wal file).
std::string checkpoint_path(const std::string& db_path, int64_t run_id);

// The identity of a run about to be written or resumed. plugins_json: Session::plugins_json().
CheckpointIdentity checkpoint_identity(int64_t run_id, const std::string& host_build, const RunConfig& config,
                                       const std::string& plugins_json);

// Atomic: the file at path is the old checkpoint or the new one, never a part. Throws
// CheckpointError naming the file.
void write_checkpoint(const std::string& path, const Checkpoint& c);

// Reads and checks the file's framing and hash; CheckpointError naming the file.
Checkpoint read_checkpoint(const std::string& path);

// Throws CheckpointError naming the file and every field where found differs from expected.
void check_identity(const std::string& path, const CheckpointIdentity& found, const CheckpointIdentity& expected);

}  // namespace siglab::run
