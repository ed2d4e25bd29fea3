// The study's report (issue 15), written from the trial results in a study folder, so a merged
// set of shards gives the report an unsharded run writes:
//   DIR/report.json   format "gengrasp-study-report", version 1:
//     "conditions": ["A1(5)", ..., "A4+AT"]   a variant on a training regime
//     "testsets": {NAME: {
//        "cases": [{"name", "object", "thick"}],
//        "table7": [{"condition", "regime", "variant", "trials", "lift", "robust", "lift_rate",
//                    "robust_rate", "lift_ci": [lo, hi], "robust_ci": [lo, hi]}]   (Wilson 95%)
//        "mcnemar": [{"a", "b", "cases", "both", "only_a", "only_b", "neither", "p"}]  lift,
//                    two-tailed exact, every pair of conditions on the cases both ran (Table 8)
//        "h2": [{"regime", "cases", "A1", "A2", "only_a", "only_b", "p"}]   thick cases only
//        "failures": {"by_class": {COND: {CLASS: n}}, "list": [{"condition", "case", "class",
//                     "picture"}]},
//        "by_demonstration": {COND: {DEMO: {"rank1": n, "lifted": k}}},
//        "outcomes": {COND: {CASE: "robust" | "lifted" | "failed"}}}}
//     "training": [{"condition", "demonstrations", "grasp_views", "contact_models_nonempty",
//                   "contact_models_kept", "prototypes"}]   (Fig. 14; AT: median over cases)
//     "timing": {COND: {"train_s", "query_densities_s", "generation_optimisation_s",
//                       "trial_s": medians}, "trials_s": total}   (Table 9; the one part that
//                                                                  differs between runs)
//   DIR/report.md     the same for people, with the plots
//   DIR/plots/success_TESTSET.png, dominance_TESTSET.png, timing.png
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

namespace gengrasp::app {

// Reads DIR/trials/**/result.json and DIR/models/*.json, writes the report; returns it.
// Throws InputError naming the file for a result that cannot be read.
nlohmann::json write_study_report(const std::string& dir);

// Copies the trials, models, views and autonomous-training demonstrations of shard folders
// into `out` and writes the report there. Throws InputError when two shards hold different
// results for the same trial.
nlohmann::json merge_study(const std::vector<std::string>& shard_dirs, const std::string& out);

// "A4(5)", "A4(10)", "A4+AT".
std::string condition_name(const std::string& variant, const std::string& regime);

}  // namespace gengrasp::app
