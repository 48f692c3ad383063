// The report of a run: report.md and report.html link only to files that exist, hold the scores
// they are given first, then the timeline, the fault schedule, the diagnoses, the renders and the
// plots, then each diagnosis episode folded with its rules and facts, then the provenance; a
// listed file that is missing is refused by name and no report is left; text is escaped for
// each format.
#include "renders/run_report.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "base/error.h"
#include "renders/run_frames.h"
#include "renders/run_plots.h"
#include "renders/run_timeline.h"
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
  ReportDiagnosis back_to_normal = obstacle_diagnosis();
  back_to_normal.time_s = 4.0;
  back_to_normal.fault_class = "Normal";
  in.diagnoses = {obstacle_diagnosis(), back_to_normal};
  const auto strip =
      write_run_timeline(dir,
                         {{"two_tier",
                           {{0.1, "Normal"}, {3.0, "AbNormalUnseenObstacle"}, {4.0, "Normal"}},
                           {{3.0, "change_plan"}}}},
                         dir + "/plots");
  in.timeline = relative(dir, strip.at(0));
  in.timeline_svg = relative(dir, strip.at(1));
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
  // Six frames (onset, first diagnosis, end; top and chase), the timeline's and the trajectory
  // plot's PNG and SVG: the run recorded no other plot's topics.
  EXPECT_EQ(md_links.size(), 10u);
  EXPECT_EQ(html_links.size(), 10u);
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
  // The episode folded, its diagnosis with the rules and then the facts they matched.
  EXPECT_NE(md.find("<details><summary>two_tier: AbNormalUnseenObstacle from 3.00 s to 4.00 s"
                    "</summary>\n\n"
                    "- at 3.00 s: component chassis, action change_plan; rules: envelope_symptom, "
                    "tree_rule_12\n"
                    "- fact: has_feature_drive_current(tick@3.0s, 9.5)\n"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("## Scores against the ground truth\n\n| diagnoser | result | latency (s) |"),
            std::string::npos);
  const std::string html = read(dir + "/report.html");
  EXPECT_NE(html.find("<li>fact: value &lt; 1 &amp; value &gt; 0</li>"), std::string::npos);
  EXPECT_NE(html.find("<td>two_tier</td><td>detected</td><td>1.00</td>"), std::string::npos);
}

// What a reader wants first comes first; the long explanations last but for the provenance.
TEST(RunReport, PutsTheScoresFirstAndTheExplanationsLast) {
  const std::string dir = hand_made_run();
  write_run_report(dir, rendered(dir));
  for (const std::string& md : {read(dir + "/report.md"), read(dir + "/report.html")}) {
    const bool html = md.rfind("<!DOCTYPE", 0) == 0;
    std::size_t at = 0;
    for (const char* heading : {"Scores against the ground truth", "Timeline", "Fault schedule",
                                "Diagnoses", "Renders", "Plots", "Why each diagnosis was made"}) {
      const std::size_t found =
          md.find(html ? "<h2>" + std::string(heading) + "</h2>" : "## " + std::string(heading));
      ASSERT_NE(found, std::string::npos) << heading;
      EXPECT_GT(found, at) << heading << " is out of order";
      at = found;
    }
  }
  const std::string html = read(dir + "/report.html");
  EXPECT_NE(html.find("<details><summary>two_tier: AbNormalUnseenObstacle from 3.00 s to 4.00 s"
                      "</summary>\n<ul>\n<li>at 3.00 s"),
            std::string::npos)
      << html;
}

// Changes of component or action within one class are one episode; a return to the class after
// another is a new one; an episode still open at the end says so.
TEST(RunReport, FoldsTheExplanationsPerEpisode) {
  const std::string dir = hand_made_run();
  RunReportInputs in;
  ReportDiagnosis d = obstacle_diagnosis();
  const auto at = [&d](double t, const std::string& cls, const std::string& component) {
    d.time_s = t;
    d.fault_class = cls;
    d.component = component;
    return d;
  };
  in.diagnoses = {at(1.0, "AbNormalFlatyre", "front_right_wheel"),
                  at(1.5, "AbNormalFlatyre", "front_right_tyre"), at(2.0, "Normal", ""),
                  at(2.5, "AbNormalFlatyre", "front_right_tyre")};
  d.diagnoser = "ml_only";
  in.diagnoses.push_back(at(5.0, "AbNormalUnseenObstacle", "chassis"));
  write_run_report(dir, in);
  const std::string md = read(dir + "/report.md");
  EXPECT_NE(md.find("<summary>two_tier: AbNormalFlatyre from 1.00 s to 2.00 s, 2 diagnoses"
                    "</summary>"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("<summary>two_tier: AbNormalFlatyre from 2.50 s to the end (6.00 s)"
                    "</summary>"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("<summary>ml_only: AbNormalUnseenObstacle from 5.00 s to the end (6.00 s)"
                    "</summary>"),
            std::string::npos)
      << md;
  EXPECT_EQ(md.find(": Normal from"), std::string::npos) << "Normal is no episode to explain";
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

TEST(ReportDocument, FoldsDetailsInBothFormats) {
  ReportDocument doc("t");
  doc.details("a <b>", {"one & two"});
  EXPECT_NE(doc.markdown().find("<details><summary>a &lt;b&gt;</summary>\n\n- one & two\n\n"
                                "</details>\n"),
            std::string::npos)
      << doc.markdown();
  EXPECT_NE(doc.html().find("<details><summary>a &lt;b&gt;</summary>\n<ul>\n<li>one &amp; "
                            "two</li>\n</ul>\n</details>"),
            std::string::npos)
      << doc.html();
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
