// How the report slices runs: by task (env) and algorithm group (experiment x algorithm x
// generator x switch mode x AVM), the rows and lines of every table and figure.
#pragma once

#include <siglab/report/data.hpp>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace siglab::report {

using RunsByGroup = std::map<GroupKey, std::vector<const RunRecord*>>;

std::vector<std::string> envs(const ReportData& d);  // sorted, unique
// The runs of one env (all envs when env is empty), by group; finished_only as the views count.
RunsByGroup runs_by_group(const ReportData& d, const std::string& env, bool finished_only);
// The label of a group in this report (the experiment name only when there are several).
std::string label(const ReportData& d, const GroupKey& g);
// The last evaluation round's success rate (success) or mean return of a run; nullopt when it has
// no round or the value is not finite.
std::optional<double> final_eval(const ReportData& d, const RunRecord& r, bool success);
// Mean timestep of the first switch over the runs that switched; nullopt when none did.
std::optional<double> mean_switch_timestep(const std::vector<const RunRecord*>& runs);
// A number from the generator's config (generator.config.<key>), from the first run that has it.
std::optional<double> generator_option(const std::vector<const RunRecord*>& runs, const std::string& key);

}  // namespace siglab::report
