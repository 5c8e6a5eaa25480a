#include <gtest/gtest.h>

#include <string>

#include "tsd/core/error.hpp"
#include "tsd/viewer/page.hpp"
#include "tsd/viewer/trial_pick.hpp"

using namespace tsd;
using namespace tsd::viewer;

namespace {

Track track(std::size_t index, int steps) {
  Track t;
  t.index = index;
  t.success = true;
  t.ending = Ending::kSuccess;
  t.steps = steps;
  t.subgoals = {{5, 5}};
  for (int i = 0; i <= steps; ++i) {
    t.step.push_back(i);
    t.pallet.push_back({{0.01 * i, 1.0}, 0.0});
    t.robot.push_back({{0.01 * i - 0.8, 1.0}, 0.0});
    t.leg.push_back(0);
  }
  return t;
}

Scene scene() {
  Scene s;
  s.kind = Scene::Kind::kTransport;
  s.title = "a <title> & more";
  s.command = "tsdtransport '</script><script>alert(1)</script>'";
  s.map = {geometry::PolygonData{{{0, 0}, {10, 0}, {10, 10}, {0, 10}}, {}}};
  s.start = {1, 1};
  s.subgoals = {{5, 5}};
  s.tracks = {track(0, 20), track(3, 10)};
  return s;
}

}  // namespace

TEST(ViewerPage, ParsesTrialPicks) {
  EXPECT_EQ(parse_trial_pick("auto").mode, TrialPick::Mode::kAuto);
  EXPECT_EQ(parse_trial_pick("all").mode, TrialPick::Mode::kAll);
  const TrialPick p = parse_trial_pick("137,5,0,5");
  EXPECT_EQ(p.mode, TrialPick::Mode::kList);
  EXPECT_EQ(p.list, (std::vector<std::size_t>{0, 5, 137}));
  for (const char* bad : {"", "1,,2", "-1", "3x", "1,2,", "x", "99999999999999999999999"}) {
    EXPECT_THROW(parse_trial_pick(bad), Error) << bad;
  }
  std::string many;
  for (int i = 0; i <= static_cast<int>(kMaxPageTracks); ++i) many += std::to_string(i) + ",";
  many.pop_back();
  EXPECT_THROW(parse_trial_pick(many), Error);
}

TEST(ViewerPage, ListedTrialsMustBeRun) {
  const TrialPick p = parse_trial_pick("1,6");
  EXPECT_NO_THROW(check_listed(p, 7));
  EXPECT_THROW(check_listed(p, 6), Error);
  EXPECT_NO_THROW(check_listed(p, 7, 1, 5));  // 1 and 6 are shard 1 of 5
  EXPECT_THROW(check_listed(p, 7, 0, 5), Error);
}

TEST(ViewerPage, AutoPicksThreeSuccessesAndEveryFailureOrRecovery) {
  std::vector<Outcome> o;
  for (std::size_t i = 0; i < 10; ++i) o.push_back({9 - i, true, 0});  // out of order
  o[0].success = false;                                                // trial 9
  o[5].recoveries = 2;  // trial 4, a success with recoveries
  EXPECT_EQ(pick_trials(parse_trial_pick("auto"), o), (std::vector<std::size_t>{0, 1, 2, 4, 9}));
  EXPECT_EQ(pick_trials(parse_trial_pick("all"), o).size(), 10u);
  EXPECT_EQ(pick_trials(parse_trial_pick("9,3"), o), (std::vector<std::size_t>{3, 9}));
  EXPECT_THROW(pick_trials(parse_trial_pick("10"), o), Error);
  std::vector<Outcome> failures;
  for (std::size_t i = 0; i < 100; ++i) failures.push_back({i, false, 0});
  EXPECT_EQ(pick_trials(parse_trial_pick("auto"), failures).size(), kMaxPageTracks);
}

TEST(ViewerPage, DecimationKeepsTheLastPose) {
  EXPECT_EQ(decimation(0), 1);
  EXPECT_EQ(decimation(kMaxPagePoses), 1);
  EXPECT_EQ(decimation(kMaxPagePoses + 1), 2);
  const Track t = decimated(track(0, 10), 4);
  EXPECT_EQ(t.step, (std::vector<int>{0, 4, 8, 10}));
  EXPECT_EQ(t.pallet.size(), 4u);
  EXPECT_DOUBLE_EQ(t.pallet.back().p.x, 0.1);
  EXPECT_EQ(decimated(track(0, 10), 1).step.size(), 11u);
}

TEST(ViewerPage, PageIsSelfContainedEscapedAndDeterministic) {
  const std::string page = page_html(scene());
  EXPECT_EQ(page, page_html(scene()));
  EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u);
  // The command's "</script>" cannot end the data: '<' is written \u003c inside it.
  const std::size_t data = page.find("id=\"tsd-data\">");
  ASSERT_NE(data, std::string::npos);
  const std::size_t end = page.find("</script>", data);
  EXPECT_NE(page.substr(data, end - data).find("\\u003c/script>\\u003cscript>alert(1)"),
            std::string::npos);
  EXPECT_NE(page.find("<title>a &lt;title&gt; &amp; more</title>"), std::string::npos);
  for (const char* placeholder : {"@TITLE@", "@STYLE@", "@LEGEND@", "@DATA@", "@SCRIPT@"}) {
    EXPECT_EQ(page.find(placeholder), std::string::npos) << placeholder;
  }
  EXPECT_EQ(page.find(" src="), std::string::npos);
  EXPECT_EQ(page.find(" href="), std::string::npos);
  EXPECT_NE(page.find("poses every 1 control step (0.2 s)"), std::string::npos);
}

TEST(ViewerPage, RefusesTracksOfUnequalLengths) {
  Scene s = scene();
  s.tracks[1].leg.pop_back();
  EXPECT_THROW(page_html(s), Error);
}
