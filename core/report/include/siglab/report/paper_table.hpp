// A published table to compare against (--paper FILE): for each of its algorithm rows, the
// paper's kappa without and with the generator and its delta, per task. The SIG paper's table 2 is
// experiments/paper/table2.paper.json; the format is documented in docs/report.md.
#pragma once

#include <nlohmann/json.hpp>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace siglab::report {

struct PaperRow {
  std::string label;      // the paper's name for it ("SM")
  std::string algorithm;  // the plugin name it is matched on ("sac")
  int mcac = 0;           // and the MCAC option (1 on, 0 off)
  // Per task; a task the row has no readable number for is absent, delta nullopt = the paper's N/A.
  std::map<std::string, double> kappa0, kappa1;
  std::map<std::string, std::optional<double>> delta;
  std::map<std::string, std::string> notes;  // per task, e.g. how an illegible number was read
};

struct PaperTable {
  std::string source;  // where the numbers come from
  std::vector<PaperRow> rows;
  // The row for this algorithm and MCAC option (-1, not in the config, matches 0); nullptr if none.
  const PaperRow* find(const std::string& algorithm, int mcac) const;
};

// Reads and checks the file's JSON; errors name `file` and the key (std::runtime_error).
PaperTable parse_paper_table(const nlohmann::json& j, const std::string& file);

}  // namespace siglab::report
