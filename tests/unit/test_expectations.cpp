// A scenario's expect: conditions: their syntax, the catalogue of figures check holds them to, and their verdicts
// on a metrics.json.

#include <gtest/gtest.h>

#include <fstream>

#include "gazelab/scenario/expectations.hpp"
#include "gazelab/scenario/head_file.hpp"
#include "gazelab/scenario/scenario.hpp"
#include "test_support.hpp"

namespace gazelab {
namespace {

using Op = Expectation::Op;

TEST(Expectation, ReadsEveryForm) {
  const auto ge = parse_expectation("tracking.precision_5px >= 0.95");
  EXPECT_EQ(ge.figure, "tracking.precision_5px");
  EXPECT_EQ(ge.op, Op::ge);
  EXPECT_DOUBLE_EQ(ge.low, 0.95);
  const auto lt = parse_expectation("step_response.visual_error_px.settling_time < 1.5");
  EXPECT_EQ(lt.op, Op::lt);
  EXPECT_DOUBLE_EQ(lt.high, 1.5);
  const auto between = parse_expectation("oscillation.gain between 0.9 and 1.1");
  EXPECT_EQ(between.op, Op::between);
  EXPECT_DOUBLE_EQ(between.low, 0.9);
  EXPECT_DOUBLE_EQ(between.high, 1.1);
  const auto chained = parse_expectation("-10 <= oscillation.phase_deg <= 10");
  EXPECT_EQ(chained.figure, "oscillation.phase_deg");
  EXPECT_EQ(chained.op, Op::between);
  EXPECT_DOUBLE_EQ(chained.low, -10.0);
  const auto flag = parse_expectation("stability.converging == true");
  ASSERT_TRUE(flag.flag.has_value());
  EXPECT_TRUE(*flag.flag);
  EXPECT_EQ(between.bound(), "between 0.9 and 1.1");
  EXPECT_EQ(ge.bound(), ">= 0.95");
}

TEST(Expectation, RefusesWhatIsNoCondition) {
  for (const char* bad : {"tracking.mean", "tracking.mean >= ", "tracking.mean => 1", "tracking.mean >= abc",
                          "tracking.mean >= nan", "gain between 2 and 1", "1 >= 2", "a between 1 or 2"})
    EXPECT_THROW(parse_expectation(bad), std::invalid_argument) << bad;
}

TEST(FigureCatalogue, ExpandsCamerasOfTheHead) {
  const auto& c = FigureCatalogue::shipped();
  const HeadSpec ptz = load_head("ptz_stereo");
  const HeadSpec uc9 = load_head("uc9");
  EXPECT_TRUE(c.provides("nose.right.within_4px", ptz));
  EXPECT_TRUE(c.provides("tracking_3d.left_in_view", ptz));
  EXPECT_TRUE(c.provides("step_response.neck_deviation_deg.overshoot_pct", uc9));
  EXPECT_TRUE(c.provides("saccades.count", uc9));
  // Twins: a camera the head lacks, a misspelt figure, a section without its figure.
  EXPECT_FALSE(c.provides("nose.centre.within_4px", ptz));
  EXPECT_FALSE(c.provides("tracking.precision_5pix", uc9));
  EXPECT_FALSE(c.provides("tracking", uc9));
  EXPECT_NE(c.near("tracking.meen", uc9).find("tracking.mean"), std::string::npos);
}

TEST(Evaluate, JudgesNumbersFlagsNullsAndAbsentFigures) {
  const auto dir = test::scratch_dir("expect");
  const auto file = dir / "metrics.json";
  std::ofstream(file) << R"({"tracking": {"precision_5px": 0.96, "mean": null},
                            "oscillation": {"gain": 1.2}, "stability": {"converging": false},
                            "saccades": [{"start": 1}, {"start": 2}]})";
  const std::vector<Expectation> e{parse_expectation("tracking.precision_5px >= 0.95"),
                                   parse_expectation("tracking.precision_5px > 0.97"),
                                   parse_expectation("oscillation.gain between 0.9 and 1.1"),
                                   parse_expectation("tracking.mean <= 2"),
                                   parse_expectation("stability.converging == false"),
                                   parse_expectation("stability.converging == true"),
                                   parse_expectation("saccades.count == 2"),
                                   parse_expectation("vor.gain >= 0.5")};
  const auto v = evaluate(e, file);
  ASSERT_EQ(v.size(), e.size());
  EXPECT_TRUE(v[0].pass);
  EXPECT_FALSE(v[1].pass);
  EXPECT_FALSE(v[2].pass);
  EXPECT_EQ(v[2].value, "1.2");
  EXPECT_FALSE(v[3].pass);  // no value is no pass
  EXPECT_EQ(v[3].value, "null");
  EXPECT_TRUE(v[4].pass);
  EXPECT_FALSE(v[5].pass);
  EXPECT_TRUE(v[6].pass);
  EXPECT_FALSE(v[7].pass);  // a figure the run did not produce
  EXPECT_EQ(v[7].value, "missing");
  std::filesystem::remove_all(dir);
}

TEST(ScenarioExpect, CheckRefusesAFigureNoMetricProvides) {
  const auto dir = test::scratch_dir("expect-check");
  const auto write = [&](const std::string& name, const std::string& expect) {
    std::ofstream(dir / name) << "head: uc9\nduration: 1\nrig: " << (data_dir() / "rigs/sim.yaml").string()
                              << "\nexpect:\n"
                              << expect;
    return (dir / name).string();
  };
  const auto good = test::run_gazelab("check " + write("good.yaml", "  - tracking.precision_5px >= 0.9\n"));
  EXPECT_EQ(good.exit_code, 0) << good.output;
  const auto path = write("bad.yaml", "  - tracking.precision_5px >= 0.9\n  - tracking.precission >= 0.9\n");
  const auto bad = test::run_gazelab("check " + path);
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find(path + ":6: expect[1]: no metric provides 'tracking.precission'"), std::string::npos)
      << bad.output;
  const auto syntax = test::run_gazelab("check " + write("syntax.yaml", "  - that: tracking.mean => 2\n"));
  EXPECT_EQ(syntax.exit_code, 2) << syntax.output;
  EXPECT_NE(syntax.output.find(":5: expect[0]: unknown comparison '=>'"), std::string::npos) << syntax.output;
  std::filesystem::remove_all(dir);
}

TEST(ScenarioExpect, RunFolderScenarioKeepsItsExpectations) {
  const auto dir = test::scratch_dir("expect-yaml");
  std::ofstream(dir / "s.yaml") << "head: uc9\nduration: 1\nexpect:\n  - tracking.mean <= 2\n"
                                   "  - {that: oscillation.gain between 0.9 and 1.1, why: human pursuit}\n";
  const Scenario s = load_scenario(dir / "s.yaml");
  std::ofstream(dir / "again.yaml") << to_yaml(s);
  const Scenario again = load_scenario(dir / "again.yaml");
  ASSERT_EQ(again.expect.size(), 2u);
  EXPECT_EQ(again.expect[0].text, "tracking.mean <= 2");
  EXPECT_EQ(again.expect[1].why, "human pursuit");
  EXPECT_EQ(again.expect[1].op, Op::between);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gazelab
