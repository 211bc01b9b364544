#include <siglab/run/checkpoint.hpp>

#include <siglab/plugin/sha256.hpp>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace siglab::run {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr char kMagic[8] = {'S', 'I', 'G', 'L', 'A', 'B', 'C', 'K'};
constexpr size_t kHashChars = 64;

template <class T>
void append(std::vector<uint8_t>& out, const T& v) {
  const auto* p = reinterpret_cast<const uint8_t*>(&v);
  out.insert(out.end(), p, p + sizeof v);
}

json marks_json(const db::RowMarks& m) {
  return {{"event_id", m.event_id}, {"episode_id", m.episode_id}, {"timing_rowid", m.timing_rowid},
          {"scalars_through", m.scalars_through}};
}

// write(2) until done; EINTR (a signal arriving mid-write) is retried.
void write_all(int fd, const uint8_t* p, size_t n, const std::string& path) {
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) throw CheckpointError(path + ": cannot write the checkpoint: " + std::strerror(errno));
    p += w;
    n -= size_t(w);
  }
}

void fsync_or_throw(int fd, const std::string& path) {
  if (::fsync(fd) != 0) throw CheckpointError(path + ": fsync failed: " + std::strerror(errno));
}

// A bounded read of the framing: a length field larger than what is left means a cut file.
class Cursor {
 public:
  Cursor(const std::vector<uint8_t>& bytes, const std::string& path) : bytes_(bytes), path_(path) {}
  const uint8_t* take(size_t n, const char* what) {
    if (bytes_.size() - pos_ < n)
      throw CheckpointError(path_ + ": truncated checkpoint (the file ends inside its " + what + ")");
    const uint8_t* p = bytes_.data() + pos_;
    pos_ += n;
    return p;
  }
  template <class T>
  T get(const char* what) {
    T v;
    std::memcpy(&v, take(sizeof v, what), sizeof v);
    return v;
  }
  size_t pos() const { return pos_; }

 private:
  const std::vector<uint8_t>& bytes_;
  const std::string& path_;
  size_t pos_ = 0;
};

}  // namespace

std::string checkpoint_path(const std::string& db_path, int64_t run_id) {
  return db_path + "-checkpoints/run-" + std::to_string(run_id) + ".ckpt";
}

CheckpointIdentity checkpoint_identity(int64_t run_id, const std::string& host_build, const RunConfig& config,
                                       const std::string& plugins_json) {
  CheckpointIdentity id;
  id.run_id = run_id;
  id.host_build = host_build;
  const std::string text = config.resolved.dump();
  id.config_sha256 = plugin::sha256_bytes({reinterpret_cast<const uint8_t*>(text.data()), text.size()});
  for (const auto& p : json::parse(plugins_json))
    id.plugins.push_back({{"kind", p.at("kind")}, {"name", p.at("name")}, {"version", p.at("version")},
                          {"sha256", p.at("sha256")}});
  return id;
}

void write_checkpoint(const std::string& path, const Checkpoint& c) {
  const json header = {{"run_id", c.identity.run_id},
                       {"timestep", c.timestep},
                       {"env_steps", c.env_steps},
                       {"phase", int(c.phase)},
                       {"host_build", c.identity.host_build},
                       {"config_sha256", c.identity.config_sha256},
                       {"plugins", c.identity.plugins},
                       {"marks", marks_json(c.marks)}};
  const std::string h = header.dump();
  std::vector<uint8_t> head(kMagic, kMagic + sizeof kMagic);
  append(head, kCheckpointFormat);
  append(head, uint64_t(h.size()));
  head.insert(head.end(), h.begin(), h.end());
  append(head, uint64_t(c.body.size()));
  // The hash covers the framing and the body, streamed in the file's order.
  std::vector<uint8_t> all;
  all.reserve(head.size() + c.body.size());
  all.insert(all.end(), head.begin(), head.end());
  all.insert(all.end(), c.body.begin(), c.body.end());
  const std::string digest = plugin::sha256_bytes(all);

  const fs::path target(path);
  std::error_code ec;
  fs::create_directories(target.parent_path(), ec);
  if (ec) throw CheckpointError(target.parent_path().string() + ": cannot create the checkpoint directory: " + ec.message());
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw CheckpointError(tmp + ": cannot create the checkpoint: " + std::strerror(errno));
  try {
    write_all(fd, all.data(), all.size(), tmp);
    write_all(fd, reinterpret_cast<const uint8_t*>(digest.data()), digest.size(), tmp);
    fsync_or_throw(fd, tmp);
  } catch (...) {
    ::close(fd);
    ::unlink(tmp.c_str());
    throw;
  }
  ::close(fd);
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(tmp.c_str());
    throw CheckpointError(path + ": cannot move the new checkpoint into place: " + why);
  }
  // The rename itself is durable only once the directory is synced.
  const int dir = ::open(target.parent_path().c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
}

Checkpoint read_checkpoint(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CheckpointError(path + ": no checkpoint (cannot open the file)");
  const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  Cursor cur(bytes, path);
  if (std::memcmp(cur.take(sizeof kMagic, "magic number"), kMagic, sizeof kMagic) != 0)
    throw CheckpointError(path + ": not a siglab checkpoint (wrong magic number)");
  const auto format = cur.get<uint32_t>("format version");
  // An older format comes from an older build, which the identity check would refuse anyway: the
  // build that wrote it resumes it.
  if (format != kCheckpointFormat)
    throw CheckpointError(path + ": checkpoint format version " + std::to_string(format) + "; this build reads version " +
                          std::to_string(kCheckpointFormat) +
                          (format < kCheckpointFormat ? " (an older siglab wrote it: resume it with that build)" : ""));
  const auto header_len = cur.get<uint64_t>("header length");
  const auto* header_bytes = cur.take(header_len, "header");
  const auto body_len = cur.get<uint64_t>("body length");
  const auto* body = cur.take(body_len, "body");
  const size_t hashed = cur.pos();
  const std::string stored(reinterpret_cast<const char*>(cur.take(kHashChars, "checksum")), kHashChars);
  if (cur.pos() != bytes.size()) throw CheckpointError(path + ": corrupt checkpoint (bytes after its checksum)");
  if (plugin::sha256_bytes({bytes.data(), hashed}) != stored)
    throw CheckpointError(path + ": corrupt checkpoint (its SHA-256 does not match its contents)");

  Checkpoint c;
  try {
    const json h = json::parse(header_bytes, header_bytes + header_len);
    c.identity.run_id = h.at("run_id").get<int64_t>();
    c.identity.host_build = h.at("host_build").get<std::string>();
    c.identity.config_sha256 = h.at("config_sha256").get<std::string>();
    c.identity.plugins = h.at("plugins");
    c.timestep = h.at("timestep").get<int64_t>();
    c.env_steps = h.at("env_steps").get<int64_t>();
    const int phase = h.at("phase").get<int>();
    if (phase < 0 || phase > int(ResumePhase::FinalEval)) throw std::runtime_error("unknown phase " + std::to_string(phase));
    c.phase = ResumePhase(phase);
    const json& m = h.at("marks");
    c.marks = {m.at("event_id").get<int64_t>(), m.at("episode_id").get<int64_t>(), m.at("timing_rowid").get<int64_t>(),
               m.at("scalars_through").get<int64_t>()};
  } catch (const std::exception& e) {
    throw CheckpointError(path + ": corrupt checkpoint header: " + e.what());
  }
  c.body.assign(body, body + body_len);
  return c;
}

void check_identity(const std::string& path, const CheckpointIdentity& found, const CheckpointIdentity& expected) {
  std::string diff;
  auto differs = [&](const std::string& what, const std::string& a, const std::string& b) {
    if (a == b) return;
    diff += (diff.empty() ? "" : "; ") + what + ": the checkpoint has " + a + ", this run " + b;
  };
  differs("run_id", std::to_string(found.run_id), std::to_string(expected.run_id));
  differs("host build (sha256 of the siglab executable)", found.host_build, expected.host_build);
  differs("resolved config (sha256)", found.config_sha256, expected.config_sha256);
  auto plugin_label = [](const json& p) {
    return p.value("kind", "?") + " '" + p.value("name", "?") + "' " + p.value("version", "?") + " (sha256 " +
           p.value("sha256", "?").substr(0, 12) + ")";
  };
  const size_t n = std::max(found.plugins.size(), expected.plugins.size());
  for (size_t i = 0; i < n; ++i) {
    const std::string a = i < found.plugins.size() ? plugin_label(found.plugins[i]) : "no plugin";
    const std::string b = i < expected.plugins.size() ? plugin_label(expected.plugins[i]) : "no plugin";
    differs("plugin " + std::to_string(i + 1), a, b);
  }
  if (!diff.empty()) throw CheckpointError(path + ": checkpoint of another run, build, plugin or config (" + diff + ")");
}

}  // namespace siglab::run
