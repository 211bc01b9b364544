// Scalars reported during a log period, averaged per key when the period closes. Plugins report
// through siglab_host.report_scalar; the trainer reports its own the same way.
#pragma once

#include <siglab/base/bytes.hpp>
#include <siglab/sdk/types.hpp>

#include <map>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace siglab::run {

class MetricAccumulator {
 public:
  void add(const std::string& key, double value) {
    auto& [sum, count] = sums_[key];
    sum += value;
    ++count;
  }
  // A plugin's scalar: a key that breaks the ABI's rule is not stored, and the period's end fails
  // the run naming it (a C callback cannot throw back into the plugin).
  void add_reported(const char* key, double value) {
    if (!siglab::sdk::valid_scalar_key(key)) {
      refuse(std::string("scalar key \"") + (key ? key : "(null)") + "\" breaks the rule: 1 to 63 bytes of [a-z0-9_/.]");
      return;
    }
    add(key, value);
  }
  // Remembers the first name refused in this period.
  void refuse(std::string why) {
    if (refused_.empty()) refused_ = "a plugin reported " + std::move(why);
  }
  // Events plugins report; the trainer writes them with the current timestep.
  void add_event(std::string kind, std::string payload) { events_.emplace_back(std::move(kind), std::move(payload)); }
  std::vector<std::pair<std::string, std::string>> take_events() { return std::exchange(events_, {}); }
  bool has_events() const { return !events_.empty(); }

  // Means of the period, in key order (deterministic), and a fresh period.
  std::vector<std::pair<std::string, double>> take_means() {
    if (!refused_.empty()) throw std::runtime_error(std::exchange(refused_, {}));
    std::vector<std::pair<std::string, double>> out;
    out.reserve(sums_.size());
    for (const auto& [key, sc] : sums_) out.emplace_back(key, sc.first / double(sc.second));
    sums_.clear();
    return out;
  }

 // Checkpoints: the period's sums and counts, and events not yet written.
  void save(nn::ByteWriter& w) const {
    w.put<uint64_t>(sums_.size());
    for (const auto& [key, sc] : sums_) {
      put_string(w, key);
      w.put(sc.first);
      w.put<int64_t>(sc.second);
    }
    w.put<uint64_t>(events_.size());
    for (const auto& [kind, payload] : events_) {
      put_string(w, kind);
      put_string(w, payload);
    }
  }
  void load(nn::ByteReader& r) {
    std::map<std::string, std::pair<double, long>> sums;
    for (uint64_t n = r.get<uint64_t>(); n > 0; --n) {
      std::string key = get_string(r);
      const double sum = r.get<double>();
      sums[std::move(key)] = {sum, long(r.get<int64_t>())};
    }
    std::vector<std::pair<std::string, std::string>> events;
    for (uint64_t n = r.get<uint64_t>(); n > 0; --n) {
      std::string kind = get_string(r);
      events.emplace_back(std::move(kind), get_string(r));
    }
    sums_ = std::move(sums);
    events_ = std::move(events);
  }

 private:
  static void put_string(nn::ByteWriter& w, const std::string& s) {
    w.put_array(std::span<const char>(s.data(), s.size()));
  }
  static std::string get_string(nn::ByteReader& r) {
    const uint64_t n = r.get<uint64_t>();
    if (n > (uint64_t(1) << 24)) throw std::runtime_error("state: a metric name longer than 16 MiB");
    std::string s(n, '\0');
    for (auto& c : s) c = r.get<char>();
    return s;
  }

  std::map<std::string, std::pair<double, long>> sums_;
  std::string refused_;  // why the first refused name of this period was refused
  std::vector<std::pair<std::string, std::string>> events_;
};

}  // namespace siglab::run
