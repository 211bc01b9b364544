// The manifest: one JSON object per line, one line per cell, the unit of work every launcher
// (local workers, a Slurm array, GNU parallel) hands to `siglab run --manifest M --index I`.
// Line I is cell I: {"index", "key", "axes", "overrides", "config"}.
#pragma once

#include <siglab/sweep/sweep_file.hpp>

#include <string>
#include <vector>

namespace siglab::sweep {

std::string manifest_line(const Cell& cell);  // without the newline
// Writes every line to path (through a temporary file and a rename, so a reader never sees half).
void write_manifest(const std::string& path, const std::vector<Cell>& cells);
// Every cell; ConfigError("PATH:LINE: ...") for a malformed line.
std::vector<Cell> read_manifest(const std::string& path);
// Cell `index`, checked: its key must be the key of its config (an edited line is refused, since
// its results would never be found under the old key).
Cell read_manifest_cell(const std::string& path, size_t index);

}  // namespace siglab::sweep
