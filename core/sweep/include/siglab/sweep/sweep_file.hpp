// A sweep file and its expansion into grid cells (one run config each).
//
// {
//   "experiment": "table2",                        optional; sets the base config's experiment
//   "base": "../quickstart.json" | { ...run config... },   a path is relative to the sweep file
//   "axes": {                                      the cartesian product of every axis
//     "algorithm": ["sac", {"name": "td3", "config": {...}}],
//     "task":      ["lift", "door"],               env names
//     "generator": ["none", "sig"],
//     "switch":    ["never", "adaptive", {"mode": "fixed", "switch_at": 5000}],
//     "avm":       [true, false],                  generator.config.avm; ignored where generator is none
//     "algorithm.config.mcac": [false, true],      any dotted config key
//     "seed":      [1, 2, 3]
//   },
//   "exclude": [{"generator": "none", "switch": "adaptive"}],  cells matching every listed axis value
//   "rules": [{"when": {"task": "lift", "algorithm": ["sac", "td3"]},    after the axes, in order:
//              "set": {"trainer.total_timesteps": 200000}}]            per-cell settings (or a path
// }                                                                      to a JSON file of rules)
// In "exclude" and "when", a list of values means any of them.
// Axes apply in a fixed order (algorithm, task, generator, switch, avm, dotted keys sorted, seed
// last), so a dotted key under algorithm.config lands on the algorithm the algorithm axis chose.
// A component named by a string keeps the base's config for it only if the base names the same
// component (another plugin's config would be refused). Cells whose resolved configs are equal
// (avm on a cell without generator) are kept once.
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace siglab::sweep {

struct Cell {
  size_t index = 0;                    // 0-based position in the manifest
  std::string key;                     // run_key(config)
  nlohmann::json axes;                 // {"algorithm": "sac", "seed": 1, ...}: the cell's axis values
  std::vector<std::string> overrides;  // "dotted.key=<JSON>", applied to the base in order
  nlohmann::json config;               // the run config, validated and resolved by the host's schema
};

// Expands a parsed sweep file; base_dir resolves a relative "base" path. Throws run::ConfigError
// naming the sweep (`origin`) and, for a cell the host's schema refuses, the cell's axis values.
// With `notes`, appends what the user may not expect but is not an error: the base's algorithm or
// generator settings that cells naming another component did not get.
std::vector<Cell> expand(const nlohmann::json& sweep, const std::string& base_dir,
                         const std::string& origin, std::vector<std::string>* notes = nullptr);

// Reads and expands a sweep file.
std::vector<Cell> expand_file(const std::string& path, std::vector<std::string>* notes = nullptr);

// "algorithm=sac task=lift seed=1": a cell for people (progress lines, failure lists).
std::string describe(const Cell& cell);

}  // namespace siglab::sweep
