// Golden scalars: a few numbers an algorithm computes at a fixed seed, pinned in its test so that a
// speed change which alters the arithmetic (not only its rounding) fails loudly. The tolerance
// admits what a different summation order gives (another GEMM kernel, SIGLAB_NATIVE=OFF), not a
// changed formula. Update the pinned values only when the math changes on purpose, and say so in
// the commit; a failure prints every actual value in the table's own syntax, ready to paste.
#pragma once

#include <siglab/abi/common.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace siglab::test {

// A host that keeps, per reported key, the last value and the sum over every report.
struct ScalarLog {
  std::map<std::string, double> last, sum;
  siglab_host host{};
  ScalarLog() {
    host.struct_size = sizeof(host);
    host.context = this;
    host.report_scalar = [](void* ctx, const char* key, double v) {
      auto* self = static_cast<ScalarLog*>(ctx);
      self->last[key] = v;
      self->sum[key] += v;
    };
  }
  // Every key as "<key>" (last value) and "sum <key>".
  void into(std::vector<std::pair<std::string, double>>& out) const {
    for (const auto& [k, v] : last) out.emplace_back(k, v);
    for (const auto& [k, v] : sum) out.emplace_back("sum " + k, v);
  }
};

inline constexpr double kGoldenRelative = 2e-3;
inline constexpr double kGoldenAbsolute = 1e-5;

// Checks actual against pinned: the same keys, each value within the tolerance.
inline void check_golden(const std::vector<std::pair<std::string, double>>& actual,
                         const std::vector<std::pair<std::string, double>>& pinned) {
  std::string table;
  for (const auto& [k, v] : actual) {
    char line[160];
    std::snprintf(line, sizeof line, "      {\"%s\", %.9g},\n", k.c_str(), v);
    table += line;
  }
  INFO("actual values:\n" << table);
  std::map<std::string, double> want(pinned.begin(), pinned.end());
  CHECK(actual.size() == want.size());
  for (const auto& [k, v] : actual) {
    INFO("key " << k);
    const auto it = want.find(k);
    REQUIRE(it != want.end());
    CHECK(std::isfinite(v));
    CHECK(std::abs(v - it->second) <= kGoldenAbsolute + kGoldenRelative * std::abs(it->second));
  }
}

}  // namespace siglab::test
