#include "platform_info.hpp"

#include "cli_common.hpp"

#include <unistd.h>

#include <fstream>

namespace siglab::cli {

std::string hostname() {
  char name[256] = {0};
  return gethostname(name, sizeof name - 1) == 0 ? name : "unknown";
}

namespace {

// The first processor's "key : value" fields of /proc/cpuinfo.
std::string cpuinfo_field(const std::string& key) {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) break;  // the end of the first processor's block
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    // The name is padded with tabs before the colon ("model name\t: ...").
    const auto name_end = line.find_last_not_of(" \t", colon - 1);
    if (name_end == std::string::npos || line.substr(0, name_end + 1) != key) continue;
    const auto start = line.find_first_not_of(" \t", colon + 1);
    return start == std::string::npos ? "" : line.substr(start);
  }
  return "";
}

}  // namespace

std::string cpu_model() {
  const std::string name = cpuinfo_field("model name");
  if (name.empty()) return "unknown";
  // Virtual machines often hide the model behind a generic name ("Intel(R) Xeon(R) Processor"):
  // family, model and stepping still tell the core apart.
  return name + " (" + cpuinfo_field("vendor_id") + " family " + cpuinfo_field("cpu family") + " model " +
         cpuinfo_field("model") + " stepping " + cpuinfo_field("stepping") + ")";
}

// The vector extensions this build was compiled for, widest first. -march=native's name does not
// tell them: GCC 12 names a Zen 5 "znver3" as it does a Zen 3 and still enables AVX-512, and the
// products' kernels, so their bits, follow the extensions (docs/results.md).
namespace {
std::string compiled_isa() {
  std::string isa;
#if defined(__AVX512F__)
  isa += " avx512f";
#endif
#if defined(__AVX2__)
  isa += " avx2";
#endif
#if defined(__FMA__)
  isa += " fma";
#endif
#if defined(__SSE2__)
  isa += " sse2";
#endif
  return isa.empty() ? isa : isa.substr(1);
}
}  // namespace

nlohmann::json platform_payload() {
  return {{"host", hostname()},         {"cpu", cpu_model()},
          {"compiler", kCompiler},      {"build_type", kBuildType},
          {"native", kNativeBuild},     {"march_native", kNativeArch},
          {"flags", kBuildFlags},       {"isa", compiled_isa()},
          {"git_revision", kGitRevision}};
}

}  // namespace siglab::cli
