// siglab sweep expand --estimate: each cell's estimated CPU time from the cost table
// (core/sweep/include/siglab/sweep/cost_estimate.hpp), with the facts the estimate needs taken from the cell's
// plugins themselves (their resolved configs, the algorithm's batch and window, the task's
// horizon), so a config default changed in a plugin changes the estimate too.
#pragma once

#include <siglab/plugin/registry.hpp>
#include <siglab/sweep/cost_estimate.hpp>
#include <siglab/sweep/sweep_file.hpp>

#include <nlohmann/json.hpp>

#include <ostream>
#include <vector>

namespace siglab::cli {

// The cell's work: instantiates its plugins (as a run would) to read what they declare.
sweep::CellWork cell_work(const nlohmann::json& cell_config, const plugin::Registry& registry);

// One line per cell and the total; returns the total CPU seconds.
double print_estimate(const std::vector<sweep::Cell>& cells, const plugin::Registry& registry,
                      const nlohmann::json& costs, std::ostream& out);

}  // namespace siglab::cli
