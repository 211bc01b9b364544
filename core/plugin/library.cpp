#include <siglab/plugin/library.hpp>

#include <siglab/plugin/sha256.hpp>

#define BOOST_DLL_USE_STD_FS
#include <vector>  // Boost 1.74's library_info.hpp needs it before itself with BOOST_DLL_USE_STD_FS
#include <boost/dll/library_info.hpp>
#include <boost/dll/shared_library.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace siglab::plugin {
namespace {

std::string version_string(uint32_t v) {
  return std::to_string(SIGLAB_ABI_MAJOR(v)) + "." + std::to_string(SIGLAB_ABI_MINOR(v));
}

[[noreturn]] void refuse(const std::string& path, const std::string& reason) {
  throw PluginError(path + ": " + reason);
}

void check_abi(const std::string& path, const std::string& what, uint32_t struct_size, size_t needed,
               uint32_t abi_version) {
  if (SIGLAB_ABI_MAJOR(abi_version) != SIGLAB_ABI_VERSION_MAJOR)
    refuse(path, what + " has ABI version " + version_string(abi_version) + ", this siglab needs " +
                     std::to_string(SIGLAB_ABI_VERSION_MAJOR) + ".x (it is " + version_string(SIGLAB_ABI_VERSION) +
                     ")" + (SIGLAB_ABI_MAJOR(abi_version) > SIGLAB_ABI_VERSION_MAJOR
                                                                ? " (the plugin is newer: upgrade siglab)"
                                                                : " (the plugin is older: rebuild it)"));
  if (struct_size < needed)
    refuse(path, what + " is " + std::to_string(struct_size) + " bytes, ABI " + version_string(abi_version) +
                     " needs at least " + std::to_string(needed));
}

bool valid_name(const char* name) {
  if (name == nullptr || *name == '\0' || std::strlen(name) > 64) return false;
  for (const char* p = name; *p; ++p)
    if (!((*p >= 'a' && *p <= 'z') || (*p >= '0' && *p <= '9') || *p == '_' || *p == '-')) return false;
  return true;
}

}  // namespace

const char* kind_name(int32_t kind) {
  switch (kind) {
    case SIGLAB_KIND_ENV: return "env";
    case SIGLAB_KIND_ALGORITHM: return "algorithm";
    case SIGLAB_KIND_GENERATOR: return "generator";
    default: return "unknown";
  }
}

namespace {

// Boost.DLL's reader fails on a short or foreign file with "basic_ios::clear: iostream error";
// the ELF header says what is wrong in words: not ELF at all, or cut short (a copy that did not
// finish, a full disk).
std::string elf_problem(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char h[64] = {0};
  in.read(reinterpret_cast<char*>(h), sizeof h);
  const auto got = in.gcount();
  if (got < 4 || h[0] != 0x7f || h[1] != 'E' || h[2] != 'L' || h[3] != 'F') return "not an ELF file";
  if (got < 64 || h[4] != 2 || h[5] != 1) return "not a 64-bit little-endian ELF file, or cut short in its header";
  uint64_t shoff = 0;
  std::memcpy(&shoff, h + 0x28, 8);
  uint16_t shentsize = 0, shnum = 0;
  std::memcpy(&shentsize, h + 0x3a, 2);
  std::memcpy(&shnum, h + 0x3c, 2);
  std::error_code ec;
  const uint64_t size = std::filesystem::file_size(path, ec);
  const uint64_t needed = shoff + uint64_t(shentsize) * shnum;
  if (!ec && size < needed)
    return "truncated: the file has " + std::to_string(size) + " bytes, its ELF header says " + std::to_string(needed);
  return {};
}

}  // namespace

std::shared_ptr<Library> Library::load(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) refuse(path, "no such file");

  // Read the symbol table without running any of the library's code (no constructors yet).
  try {
    boost::dll::library_info info(fs::path(path), /*throw_if_not_native=*/true);
    const std::vector<std::string> symbols = info.symbols();
    if (std::find(symbols.begin(), symbols.end(), SIGLAB_PLUGIN_ENTRY_SYMBOL) == symbols.end())
      refuse(path, "not a siglab plugin: it does not export " SIGLAB_PLUGIN_ENTRY_SYMBOL);
  } catch (const PluginError&) {
    throw;
  } catch (const std::exception& e) {
    const std::string problem = elf_problem(path);
    refuse(path, "not a loadable shared library (" + (problem.empty() ? std::string(e.what()) : problem) + ")");
  }

  std::shared_ptr<Library> lib(new Library());
  lib->path_ = path;
  lib->sha256_ = sha256_file(path);
  try {
    lib->handle_ = std::make_unique<boost::dll::shared_library>(
        fs::path(path), boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local);
  } catch (const std::exception& e) {
    refuse(path, std::string("cannot be loaded: ") + e.what());
  }
  auto entry = lib->handle_->get<const siglab_plugin_descriptor*(uint32_t)>(SIGLAB_PLUGIN_ENTRY_SYMBOL);
  const siglab_plugin_descriptor* d = entry(SIGLAB_ABI_VERSION);
  if (d == nullptr)
    refuse(path, "the plugin declined this siglab's ABI version " + version_string(SIGLAB_ABI_VERSION));
  check_abi(path, "the plugin descriptor", d->struct_size, sizeof(siglab_plugin_descriptor), d->abi_version);
  if (d->component_count > 0 && d->components == nullptr) refuse(path, "descriptor lists components but gives none");
  lib->descriptor_ = d;
  return lib;
}

Library::~Library() = default;

Component check_component(const std::shared_ptr<Library>& library, const siglab_component* c) {
  const std::string& path = library->path();
  if (c == nullptr) refuse(path, "a NULL component in the descriptor");
  check_abi(path, "a component descriptor", c->struct_size, sizeof(siglab_component), c->abi_version);
  const std::string label = std::string("component '") + (c->name ? c->name : "?") + "'";
  if (!valid_name(c->name)) refuse(path, label + ": name must be 1-64 of [a-z0-9_-]");
  if (c->api == nullptr) refuse(path, label + ": no function table");
  // Every kind's table starts with struct_size and abi_version.
  const auto* head = static_cast<const uint32_t*>(c->api);
  size_t needed = 0;
  switch (c->kind) {
    case SIGLAB_KIND_ENV: needed = sizeof(siglab_env_api); break;
    case SIGLAB_KIND_ALGORITHM: needed = sizeof(siglab_algorithm_api); break;
    case SIGLAB_KIND_GENERATOR: needed = sizeof(siglab_generator_api); break;
    default: refuse(path, label + ": unknown kind " + std::to_string(c->kind));
  }
  check_abi(path, label + "'s " + kind_name(c->kind) + " table", head[0], needed, head[1]);
  // Every function of the v1.0 table is required (the SDK fills them all).
  const auto* fns = reinterpret_cast<void* const*>(static_cast<const char*>(c->api) + 2 * sizeof(uint32_t));
  for (size_t i = 0; i < (needed - 2 * sizeof(uint32_t)) / sizeof(void*); ++i)
    if (fns[i] == nullptr) refuse(path, label + ": function " + std::to_string(i) + " of its table is NULL");
  const char* schema = c->config_schema_json ? c->config_schema_json : "{}";
  if (!nlohmann::json::accept(schema)) refuse(path, label + ": its config schema is not valid JSON");
  return Component{library, c};
}

}  // namespace siglab::plugin
