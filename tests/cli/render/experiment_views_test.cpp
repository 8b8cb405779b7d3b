#include "cli/render/experiment_views.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "cli/render/thesis_chapter5.hpp"

namespace hamr::cli::render {
namespace {

using nlohmann::json;

json lma_arm(const std::string& name, json layers) {
  return {{"name", name},
          {"games", 30},
          {"left", {{"name", "HAMR"}, {"architecture", "hamr"}}},
          {"right",
           {{"name", "LMA"}, {"architecture", "lma"}, {"options", {{"comm_layers", layers}}}}}};
}

// A report of two arms as GET /experiments/{id}/report gives it
// (docs/statistics.md's JSON), the first reproducing Table 5.2's "All
// Layers", the second its "Cont & Seq" (layers in another order).
json two_arm_report() {
  json experiment = {{"id", 3}, {"name", "thesis-ch5"}, {"status", "finished"}, {"studied", "HAMR"}};
  experiment["plan"]["arms"] = {lma_arm("lma-all", {"deliberator", "controller", "sequencer"}),
                                lma_arm("lma-cont+seq", {"sequencer", "controller"})};
  experiment["progress"] = {{"games", 60}, {"pending", 0}, {"running", 0},
                            {"finished", 60}, {"failed", 0},  {"stopped", 0}};
  json first = {{"arm", 0},     {"name", "lma-all"},        {"label", "lma-all"},
                {"n", 30},      {"mean", 8.3},              {"sd", 2.44},
                {"se", 0.4455}, {"ci95", {7.39, 9.21}},     {"bootstrap", {7.43, 9.13}},
                {"errors", json::object()}};
  first["chi2"] = {{"statistic", 0.82}, {"reject", false}};
  first["shapiro_wilk"] = {{"w", 0.981}, {"p", 0.85}};
  json second = {{"arm", 1},       {"name", "lma-cont+seq"}, {"n", 30},
                 {"mean", 11.2},   {"sd", nullptr},          {"se", nullptr},
                 {"ci95", nullptr}, {"bootstrap", nullptr}};
  second["chi2"] = {{"statistic", nullptr}, {"reject", nullptr}};
  second["shapiro_wilk"] = {{"w", nullptr}, {"p", nullptr}};
  json comparison = {{"first", "lma-all"}, {"second", "lma-cont+seq"}, {"cohens_d", 1.37}};
  comparison["z"] = {{"z", 6.52}, {"significant", true}};
  comparison["welch"] = {{"t", 5.31}, {"df", 52.3}, {"p", 2.2e-6}, {"p_holm", 0.0123}};
  comparison["mann_whitney"] = {{"u", 747}, {"p", 1.0e-5}, {"p_holm", 1.0e-5}};
  return {{"experiment", experiment},
          {"statistic", "goal_diff"},
          {"arms", json::array({first, second})},
          {"comparisons", json::array({comparison})}};
}

TEST(ThesisChapter5, ArmsMatchTable52ByTheLmaLayersThatTalkInAnyOrder) {
  const auto all = thesis_arm_for(lma_arm("x", {"sequencer", "deliberator", "controller"}), "HAMR");
  ASSERT_TRUE(all.has_value());
  EXPECT_EQ(all->label, "All Layers");
  EXPECT_DOUBLE_EQ(all->mean, 8.3);
  EXPECT_DOUBLE_EQ(all->sd, 2.94);
  const auto controller = thesis_arm_for(lma_arm("x", {"controller"}), "HAMR");
  ASSERT_TRUE(controller.has_value());
  EXPECT_DOUBLE_EQ(controller->mean, 3.37);
  EXPECT_DOUBLE_EQ(controller->sd, 1.35);
  // The studied team on the right, against the reactive base team (5.2.3).
  const json reactive = {{"left", {{"name", "Reactive"}, {"architecture", "reactive"}}},
                         {"right", {{"name", "HAMR"}, {"architecture", "hamr"}}}};
  ASSERT_TRUE(thesis_arm_for(reactive, "HAMR").has_value());
  EXPECT_DOUBLE_EQ(thesis_arm_for(reactive, "HAMR")->mean, 0.10);
}

TEST(ThesisChapter5, OtherArmsHaveNoThesisRow) {
  // LMA without an explicit layer set, HAMR vs HAMR, LMA studied.
  json no_layers = lma_arm("x", {"controller"});
  no_layers["right"].erase("options");
  EXPECT_FALSE(thesis_arm_for(no_layers, "HAMR").has_value());
  const json aa = {{"left", {{"name", "HAMR"}, {"architecture", "hamr"}}},
                   {"right", {{"name", "HAMR-B"}, {"architecture", "hamr"}}}};
  EXPECT_FALSE(thesis_arm_for(aa, "HAMR").has_value());
  EXPECT_FALSE(thesis_arm_for(lma_arm("x", {"controller"}), "LMA").has_value());
  // Not the thesis' game: 3 robots a side.
  json small = lma_arm("x", {"controller"});
  small["left"]["players"] = 3;
  small["right"]["players"] = 3;
  EXPECT_FALSE(thesis_arm_for(small, "HAMR").has_value());
  json full = lma_arm("x", {"controller"});
  full["left"]["players"] = 11;
  EXPECT_TRUE(thesis_arm_for(full, "HAMR").has_value());
  EXPECT_EQ(thesis_arms().size(), 8U);
  // Not the thesis' game either: the robustness plan's arms, HAMR against
  // the reactive team with a task injected and robots killed (k = 0 too).
  json robustness = {{"left", {{"name", "Studied"}, {"architecture", "hamr"}}},
                     {"right", {{"name", "Reactive"}, {"architecture", "reactive"}}}};
  ASSERT_TRUE(thesis_arm_for(robustness, "Studied").has_value());
  robustness["faults"] = {{"task", {{"cycle", 900}, {"kind", "mark"}, {"params", {{"unum", 9}}}}},
                          {"kill", {{"cycle", 1000}, {"count", 0}}}};
  EXPECT_FALSE(thesis_arm_for(robustness, "Studied").has_value());
  robustness["faults"] = {{"kill", {{"cycle", 1000}, {"count", 2}}}};
  EXPECT_FALSE(thesis_arm_for(robustness, "Studied").has_value());
  json with_lma_faults = lma_arm("x", {"controller"});
  with_lma_faults["faults"] = {{"kill", {{"cycle", 10}, {"count", 1}}}};
  EXPECT_FALSE(thesis_arm_for(with_lma_faults, "HAMR").has_value());
}

TEST(ThesisChapter5, Table56HasEveryPairInOrder) {
  EXPECT_DOUBLE_EQ(*thesis_z("All Layers", "Cont & Seq"), 5.22);
  EXPECT_DOUBLE_EQ(*thesis_z("Cont & Del", "Seq & Del"), 44.55);
  EXPECT_FALSE(thesis_z("Cont & Seq", "All Layers").has_value());
}

TEST(ExperimentViews, ReportTableShowsOursBesideTheThesis) {
  const std::string text = experiment_report(two_arm_report());
  EXPECT_NE(text.find("experiment 3 thesis-ch5 finished (60 of 60 games done, 0 running, 0 "
                      "pending): goal differential of HAMR"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("ARM            N   MEAN    SD     SE  95% T CI      BOOTSTRAP      CHI2  "
                      "NORMAL"),
            std::string::npos)
      << text;
  // Ours (8.30, 2.44) beside Table 5.2's All Layers (8.30, 2.94, chi2 2.61).
  EXPECT_NE(text.find("lma-all       30   8.30  2.44  0.446  [7.39, 9.21]  [7.43, 9.13]  0.820  yes  "
                      "   0.85  All Layers    8.30  2.94    2.61"),
            std::string::npos)
      << text;
  // Undefined statistics print as "-".
  EXPECT_NE(text.find("lma-cont+seq  30  11.20     -      -  -             -                 -  "
                      "-          -  Cont & Seq   11.10  1.97   1.373"),
            std::string::npos)
      << text;
  // The comparison with Table 5.6's z beside ours; small p-values bounded.
  EXPECT_NE(text.find("lma-all  lma-cont+seq  6.52  yes  5.22     5.31  <0.0001  0.0123  747.0  <0.0001  "
                      "<0.0001     1.37"), std::string::npos) << text;
  EXPECT_NE(text.find("T.: the thesis' Table 5.2"), std::string::npos) << text;
}

// The words of the line of `text` that starts with `prefix`; empty when none.
std::vector<std::string> words_of_line(const std::string& text, const std::string& prefix) {
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind(prefix, 0) == 0) {
      std::istringstream words(line);
      std::vector<std::string> out;
      for (std::string word; words >> word;) {
        out.push_back(word);
      }
      return out;
    }
  }
  return {};
}

// A robustness report: its `by_kills` per architecture and k, messages too.
TEST(ExperimentViews, ReportTableShowsTheRobustnessPerK) {
  json report = two_arm_report();
  EXPECT_EQ(experiment_report(report).find("ARCH"), std::string::npos);
  report["by_kills"] = json::array(
      {{{"architecture", "hamr"}, {"k", 2}, {"arms", {"hamr-k2", "hamr-k2b"}}, {"n", 30},
        {"mean_goal_diff", 5.733}, {"task_completion", 1.0}, {"median_reaward_cycles", 134.0},
        {"kills_not_reawarded", 0},
        {"studied_messages_per_game", {{"sent", 25433.2}, {"heard", 40000.0}, {"blocked", 18849.0}}}},
       {{"architecture", "lma"}, {"k", 0}, {"arms", {"lma-k0"}}, {"n", 0},
        {"mean_goal_diff", nullptr}, {"task_completion", nullptr},
        {"median_reaward_cycles", nullptr}, {"kills_not_reawarded", 0},
        {"studied_messages_per_game", nullptr}}});
  const std::string text = experiment_report(report);
  EXPECT_EQ(words_of_line(text, "ARCH"),
            (std::vector<std::string>{"ARCH", "K", "ARMS", "N", "MEAN", "TASKS", "DONE",
                                      "RE-AWARD", "NOT", "RE-AWARDED", "SENT", "HEARD",
                                      "BLOCKED"}))
      << text;
  EXPECT_EQ(words_of_line(text, "hamr "),
            (std::vector<std::string>{"hamr", "2", "hamr-k2,hamr-k2b", "30", "5.73", "1.00",
                                      "134.0", "0", "25433", "40000", "18849"}))
      << text;
  EXPECT_EQ(words_of_line(text, "lma "),
            (std::vector<std::string>{"lma", "0", "lma-k0", "0", "-", "-", "-", "0", "-", "-",
                                      "-"}))
      << text;
  EXPECT_NE(text.find("K: robots of the studied team killed"), std::string::npos) << text;
  // The comparisons still follow.
  EXPECT_NE(text.find("FIRST"), std::string::npos) << text;
}

// Without ties Holm adjusts Mann-Whitney's exact p: the table shows that p
// beside it, not the normal approximation.
TEST(ExperimentViews, ReportTableShowsTheMannWhitneyPHolmAdjusted) {
  json report = two_arm_report();
  report["comparisons"][0]["mann_whitney"] = {
      {"u", 3}, {"p", 0.0358}, {"p_exact", 0.0303}, {"ties", false}, {"p_holm", 0.0303}};
  const std::string text = experiment_report(report);
  EXPECT_NE(text.find("0.0303  0.0303"), std::string::npos) << text;
  EXPECT_EQ(text.find("0.0358"), std::string::npos) << text;
}

TEST(ExperimentViews, ReportWithoutThesisArmsSaysSoAndHasNoComparisons) {
  json aa = two_arm_report();
  aa["experiment"]["plan"]["arms"] = {
      {{"name", "hamr-vs-hamr"},
       {"left", {{"name", "HAMR"}, {"architecture", "hamr"}}},
       {"right", {{"name", "HAMR-B"}, {"architecture", "hamr"}}}}};
  aa["arms"] = {aa["arms"][0]};
  aa["arms"][0]["name"] = "hamr-vs-hamr";
  aa["comparisons"] = json::array();
  const std::string text = experiment_report(aa);
  EXPECT_NE(text.find("no arm reproduces a configuration"), std::string::npos) << text;
  EXPECT_EQ(text.find("FIRST"), std::string::npos) << text;
}

TEST(ExperimentViews, ProgressLineHasBarCountsAndEta) {
  const json progress = {{"games", 30}, {"pending", 24}, {"running", 2},
                         {"finished", 3}, {"failed", 1},  {"stopped", 0}};
  EXPECT_EQ(progress_line(progress, 192, 10),
            "[#.........] 3 of 30 games done, 2 running, 24 pending, 1 failed, ETA 3m 12s");
  EXPECT_EQ(progress_line(progress, std::nullopt, 10).substr(0, 12), "[#.........]");
  EXPECT_NE(progress_line(progress, std::nullopt, 10).find("ETA -"), std::string::npos);
  const json done = {{"games", 4}, {"finished", 4}};
  EXPECT_EQ(progress_line(done, 0, 4), "[####] 4 of 4 games done, 0 running, 0 pending, ETA 0s");
}

TEST(ExperimentViews, ImportSaysWhatEachBundleBrought) {
  const json result = {
      {"created", true},
      {"bundles",
       {{{"path", "/data/shard-0"}, {"shard", 0}, {"of", 2}, {"games", 3}, {"imported", 3},
         {"already", 0}, {"unplayed", 0}},
        {{"path", "/data/shard-1"}, {"shard", 1}, {"of", 2}, {"games", 3}, {"imported", 1},
         {"already", 1}, {"unplayed", 1}}}},
      {"experiment",
       {{"id", 5}, {"name", "small"}, {"status", "stopped"},
        {"progress", {{"games", 6}, {"pending", 1}, {"finished", 5}}}}}};
  EXPECT_EQ(experiment_imported(result),
            "shard 0 of 2: 3 games imported, 0 already there, 0 not played (/data/shard-0)\n"
            "shard 1 of 2: 1 games imported, 1 already there, 1 not played (/data/shard-1)\n"
            "experiment 5 small stopped (new): 5 of 6 games done, 0 running, 1 pending\n");
}

TEST(ExperimentViews, PlansShowEachPlansArmsAndGames) {
  const json plans = {
      {"plans",
       {{{"name", "aa"},
         {"studied", "HAMR"},
         {"arms", {{{"name", "hamr-vs-hamr"}, {"games", 30}}}}},
        {{"name", "thesis-ch5"},
         {"studied", "HAMR"},
         {"arms", {{{"name", "lma-all"}, {"games", 30}}, {{"name", "reactive"}, {"games", 20}}}}}}}};
  const std::string rows = experiment_plans(plans);
  EXPECT_NE(rows.find("NAME        STUDIED  ARMS  GAMES  ARM NAMES"), std::string::npos) << rows;
  EXPECT_NE(rows.find("aa          HAMR        1     30  hamr-vs-hamr"), std::string::npos) << rows;
  EXPECT_NE(rows.find("thesis-ch5  HAMR        2     50  lma-all, reactive"), std::string::npos)
      << rows;
  EXPECT_EQ(experiment_plans({{"plans", json::array()}}), "no plans\n");
}

TEST(ExperimentViews, ListCreatedStoppingAndDetails) {
  json experiment = two_arm_report()["experiment"];
  experiment["seed"] = 7;
  experiment["parallel"] = 2;
  experiment["status"] = "running";
  experiment["progress"] = {{"games", 60}, {"pending", 56}, {"running", 2}, {"finished", 2}};
  EXPECT_EQ(experiment_created(experiment),
            "experiment 3 thesis-ch5 running: 60 games in 2 arms, 2 at a time, seed 7\n");
  experiment["warnings"] = {"the plan writes about 6.7 TB (…) where /data is, which has 9.0 GB free"};
  EXPECT_EQ(experiment_created(experiment),
            "experiment 3 thesis-ch5 running: 60 games in 2 arms, 2 at a time, seed 7\n"
            "warning: the plan writes about 6.7 TB (…) where /data is, which has 9.0 GB free\n");
  experiment.erase("warnings");
  experiment["status"] = "stopped";
  EXPECT_EQ(experiment_stopping(experiment),
            "experiment 3: stopped (2 of 60 games done, 2 running, 56 pending)\n");
  experiment["created_at"] = "2026-12-15T02:00:00Z";
  const json list = {{"items", {experiment}}, {"total", 1}, {"limit", 100}, {"offset", 0}};
  const std::string rows = experiment_list(list);
  EXPECT_NE(rows.find("ID  NAME        STATUS   DONE  RUNNING  STUDIED  CREATED"),
            std::string::npos)
      << rows;
  EXPECT_NE(rows.find(" 3  thesis-ch5  stopped  2/60        2  HAMR     2026-12-15 02:00:00 UTC"),
            std::string::npos)
      << rows;
  EXPECT_EQ(experiment_list({{"items", json::array()}, {"total", 0}}), "no experiments\n");

  experiment["games"] = {{{"arm", 0}, {"arm_name", "lma-all"}, {"game", 0}, {"seed", 1234},
                          {"studied_side", "left"}, {"state", "finished"}, {"match", 12},
                          {"studied_score", 2}, {"opponent_score", 1}, {"goal_diff", 1},
                          {"cycles", 6000}},
                         {{"arm", 0}, {"arm_name", "lma-all"}, {"game", 1}, {"seed", 99},
                          {"studied_side", "right"}, {"state", "pending"}, {"match", nullptr},
                          {"studied_score", nullptr}, {"goal_diff", nullptr}}};
  const std::string details = experiment_details(experiment);
  EXPECT_NE(details.find("arms        lma-all (30 games), lma-cont+seq (30 games)"),
            std::string::npos)
      << details;
  EXPECT_NE(details.find("lma-all     0  1234  left   finished     12  2:1       1    6000"),
            std::string::npos)
      << details;
  EXPECT_NE(details.find("lma-all     1    99  right  pending       -  -         -       -"),
            std::string::npos)
      << details;
}

}  // namespace
}  // namespace hamr::cli::render
