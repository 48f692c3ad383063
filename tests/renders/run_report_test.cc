// The report of a run: report.md and report.html link only to files that exist, hold the fault
// schedule, the renders, the plots, each diagnosis with its rules and facts and the scores they
// are given; a listed file that is missing is refused by name and no report is left; text is
// escaped for each format.
#include "renders/run_report.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "base/error.h"
#include "renders/run_frames.h"
#include "renders/run_plots.h"
#include "tests/renders/hand_made_run.h"
#include "tests/renders/report_links.h"

namespace faultbench::renders {
namespace {

namespace fs = std::filesystem;
using test_runs::hand_made_run;

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string relative(const std::string& dir, const std::string& path) {
  return fs::relative(path, dir).string();
}

ReportDiagnosis obstacle_diagnosis() {
  ReportDiagnosis d;
  d.time_s = 3.0;
  d.diagnoser = "two_tier";
  d.fault_class = "AbNormalUnseenObstacle";
  d.component = "chassis";
  d.action = "change_plan";
  d.confidence = 0.97;
  d.cause_chain = {"unseen_obstacle", "chassis_Blocked"};
  d.rules = {"envelope_symptom", "tree_rule_12"};
  d.facts = {"has_feature_drive_current(tick@3.0s, 9.5)", "value < 1 & value > 0"};
  return d;
}

// A run with its frames and plots written as `faultbench run` writes them.
RunReportInputs rendered(const std::string& dir) {
  RunReportInputs in;
  in.moments = write_run_frames(dir, dir + "/frames");
  for (RenderedMoment& m : in.moments) {
    for (std::string& f : m.files) f = relative(dir, f);
  }
  for (const std::string& f : write_run_plots(dir, dir + "/plots")) {
    in.plots.push_back(relative(dir, f));
  }
  in.diagnoses = {obstacle_diagnosis()};
  in.tables = {{"Scores against the ground truth",
                {{"diagnoser", "result", "latency (s)"}, {{"two_tier", "detected", "1.00"}}}}};
  return in;
}

TEST(RunReport, LinksOnlyToFilesThatExist) {
  const std::string dir = hand_made_run();
  const auto files = write_run_report(dir, rendered(dir));
  ASSERT_EQ(files.size(), 2u);
  const std::string md = read(dir + "/report.md"), html = read(dir + "/report.html");
  const auto md_links = links_in(md, "](", ')');
  auto html_links = links_in(html, "src=\"", '"');
  for (const std::string& l : links_in(html, "href=\"", '"')) html_links.push_back(l);
  // Six frames (onset, first diagnosis, end; top and chase), the trajectory plot's PNG and SVG:
  // the run recorded no other plot's topics.
  EXPECT_EQ(md_links.size(), 8u);
  EXPECT_EQ(html_links.size(), 8u);
  for (const auto& links : {md_links, html_links}) {
    for (const std::string& l : links) EXPECT_TRUE(fs::exists(fs::path(dir) / l)) << l;
  }
  EXPECT_NE(md.find("[![trajectory: ground truth against amcl_pose"), std::string::npos) << md;
  EXPECT_NE(md.find("(plots/trajectory.svg)"), std::string::npos) << "the PNG links to its SVG";
}

TEST(RunReport, HoldsTheScheduleTheDiagnosesWithTheirReasonsAndTheScores) {
  const std::string dir = hand_made_run();
  write_run_report(dir, rendered(dir));
  const std::string md = read(dir + "/report.md");
  EXPECT_EQ(md.rfind("# Run report: made_up (seed 1)\n", 0), 0u);
  EXPECT_NE(md.find("| unseen_obstacle | AbNormalUnseenObstacle | 1.000 | 2.000 | - |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("![onset of unseen_obstacle at 2.00 s, from above](frames/onset_top.png)"),
            std::string::npos);
  EXPECT_NE(md.find("| 3.00 | two_tier | AbNormalUnseenObstacle | chassis | change_plan | 0.970 | "
                    "unseen_obstacle -> chassis_Blocked |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("## Why two_tier said AbNormalUnseenObstacle at 3.00 s\n\n"
                    "- rules: envelope_symptom, tree_rule_12\n"
                    "- fact: has_feature_drive_current(tick@3.0s, 9.5)\n"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("## Scores against the ground truth\n\n| diagnoser | result | latency (s) |"),
            std::string::npos);
  const std::string html = read(dir + "/report.html");
  EXPECT_NE(html.find("<li>fact: value &lt; 1 &amp; value &gt; 0</li>"), std::string::npos);
  EXPECT_NE(html.find("<td>two_tier</td><td>detected</td><td>1.00</td>"), std::string::npos);
}

TEST(RunReport, AListedFileThatIsMissingIsRefusedAndNoReportIsLeft) {
  const std::string dir = hand_made_run();
  RunReportInputs in;
  in.plots = {"plots/wheels.png"};  // never drawn
  try {
    write_run_report(dir, in);
    FAIL() << "no error";
  } catch (const base::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("links to plots/wheels.png, which does not exist"),
              std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(fs::path(dir) / "report.md"));
  EXPECT_FALSE(fs::exists(fs::path(dir) / "report.html"));
}

TEST(ReportDocument, EscapesTableCellsForMarkdownAndTextForHtml) {
  ReportDocument doc("a <title>");
  doc.table({{"a|b", "c"}, {{"x\ny", ""}}});
  EXPECT_NE(doc.markdown().find("| a\\|b | c |\n|---|---|\n| x y |   |\n"), std::string::npos)
      << doc.markdown();
  EXPECT_NE(doc.html().find("<title>a &lt;title&gt;</title>"), std::string::npos);
}

}  // namespace
}  // namespace faultbench::renders
