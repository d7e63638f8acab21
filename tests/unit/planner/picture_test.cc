// Plans drawn as SVG (planner/PlanPicture.h) and the HTML report (planner/HtmlReport.h): structure,
// escaping of user text (landmark names), and the JSON round trip the report relies on.
#include <gtest/gtest.h>

#include <regex>

#include "planner/HtmlReport.h"
#include "planner/PlanPicture.h"
#include "planner/Svg.h"

namespace humanav::planner {
namespace {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

PlanStep step(int number, ir::JunctionKind kind, ir::Action action, std::optional<int> exit = std::nullopt) {
  PlanStep s;
  s.step = number;
  s.junction = kind;
  s.maneuver = action;
  s.exit = exit;
  return s;
}

TEST(Svg, EscapesEveryText) {
  EXPECT_EQ(xmlEscape("a<b>&\"c'"), "a&lt;b&gt;&amp;&quot;c&#39;");
  EXPECT_EQ(xmlEscape("]]>"), "]]&gt;");
  EXPECT_EQ(xmlEscape(std::string("x\x01y")), "x\\x01y");
  EXPECT_EQ(xmlEscape("\xff"), "\\xff");
  EXPECT_EQ(xmlEscape("a\xE2\x80\xAE"
                      "b"),
            "a\\xe2\\x80\\xaeb");                           // right-to-left override
  EXPECT_EQ(xmlEscape("\xEF\xBF\xBF"), "\\xef\\xbf\\xbf");  // U+FFFF: no XML character
  EXPECT_EQ(xmlEscape("caf\xC3\xA9"), "caf\xC3\xA9");       // ordinary UTF-8 stays
}

TEST(Svg, NumbersHaveNoExponentNorTrailingZeros) {
  EXPECT_EQ(svgNumber(12), "12");
  EXPECT_EQ(svgNumber(1.5), "1.5");
  EXPECT_EQ(svgNumber(-0.001), "0");
  EXPECT_EQ(svgNumber(std::nan("")), "0");
}

TEST(PlanPicture, OneGlyphPerJunctionAndOneArrowPerManeuver) {
  Plan plan;
  plan.steps = {step(1, ir::JunctionKind::Intersection, ir::Action::Left),
                step(2, ir::JunctionKind::Roundabout, ir::Action::Straight, 2),
                step(3, ir::JunctionKind::Roundabout, ir::Action::Right, 1)};
  Plan other = plan;
  other.steps[0].junction = ir::JunctionKind::Roundabout;
  other.steps[0].exit = 3;
  std::string svg = plansToSvg(std::vector<Plan>{plan, other}, {});
  EXPECT_EQ(svg.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\"", 0), 0u);
  EXPECT_EQ(count(svg, "class=\"plan\""), 2u);
  EXPECT_EQ(count(svg, "class=\"junction intersection\""), 1u);
  EXPECT_EQ(count(svg, "class=\"junction roundabout\""), 5u);
  EXPECT_EQ(count(svg, "class=\"exit-number\""), 20u);  // four per roundabout
  EXPECT_EQ(count(svg, "class=\"car-path\""), 6u);
  EXPECT_EQ(count(svg, "Plan 2  (differs at junction 1)"), 1u);
  EXPECT_EQ(count(svg, ">left (exit 3)</text>"), 1u);
  EXPECT_EQ(count(svg, "<svg"), 1u);
  EXPECT_EQ(count(svg, "</svg>"), 1u);
}

TEST(PlanPicture, RoundaboutExitsFollowTheTrafficSide) {
  Plan plan;
  plan.steps = {step(1, ir::JunctionKind::Roundabout, ir::Action::Left, 3)};
  PictureOptions right, left;
  left.traffic = Traffic::Left;
  std::string a = plansToSvg(std::vector<Plan>{plan}, right), b = plansToSvg(std::vector<Plan>{plan}, left);
  EXPECT_NE(a.find("counterclockwise (right-hand traffic)"), std::string::npos);
  EXPECT_NE(b.find("clockwise (left-hand traffic)"), std::string::npos);
  // Right-hand traffic: three quarter arcs counterclockwise (sweep 0); left-hand: the other way.
  EXPECT_EQ(count(a, " 0 0,0 "), 3u);
  plan.steps[0].exit = 1;
  std::string c = plansToSvg(std::vector<Plan>{plan}, left);
  EXPECT_EQ(count(c, " 0 0,1 "), 1u);
}

TEST(PlanPicture, HostileLandmarkNamesAreText) {
  Plan plan;
  PlanStep s = step(1, ir::JunctionKind::Intersection, ir::Action::Right);
  s.landmarks = {"\"Joe's <Bar> & Grill\" ]]> <script>alert(1)</script>", std::string("bell\x07"), "a", "b", "c"};
  plan.steps = {s};
  PictureOptions options;
  options.title = "<title>&";
  options.signs = {{1, "no_turn", "left"}, {1, "blocked", "straight\"><x"}};
  std::string svg = plansToSvg(std::vector<Plan>{plan}, options);
  EXPECT_EQ(svg.find("<script"), std::string::npos);
  EXPECT_EQ(svg.find("<Bar>"), std::string::npos);
  EXPECT_EQ(svg.find("]]>"), std::string::npos);
  EXPECT_EQ(svg.find('\x07'), std::string::npos);
  EXPECT_NE(svg.find("&lt;title&gt;&amp;"), std::string::npos);
  EXPECT_NE(svg.find("+2 more"), std::string::npos);  // five landmarks, three shown
  EXPECT_EQ(count(svg, "class=\"landmark\""), 3u);
  EXPECT_EQ(count(svg, "class=\"sign no_turn\""), 1u);
}

TEST(PlanPicture, DetourIsDrawnAroundItsBlock) {
  Plan plan;
  PlanStep s = step(1, ir::JunctionKind::Intersection, ir::Action::Straight);
  s.detour = true;
  plan.steps = {s, step(2, ir::JunctionKind::Intersection, ir::Action::Left)};
  plan.detour = true;
  std::string svg = plansToSvg(std::vector<Plan>{plan}, {});
  EXPECT_EQ(count(svg, "class=\"detour\""), 1u);
  EXPECT_EQ(count(svg, "class=\"block\""), 1u);
  EXPECT_EQ(count(svg, "class=\"car-path detour-path\""), 1u);
  EXPECT_EQ(count(svg, "stroke-dasharray=\"7,4\""), 2u);  // the path and its legend entry
  EXPECT_EQ(count(svg, "class=\"sign blocked\""), 1u);    // straight ahead is blocked
}

TEST(PlanPicture, NoPlanIsSaidSo) {
  std::string svg = plansToSvg(std::vector<Plan>{}, {});
  EXPECT_NE(svg.find(">no plan</text>"), std::string::npos);
}

TEST(PlanPicture, SignsComeFromTheScenarioFacts) {
  std::vector<SensorFact> facts = {{"no_turn(2,left)", {}},
                                   {"sensed(1,roundabout)", {}},
                                   {"closed_exit(3,1)", {}},
                                   {"no_turn(2,left)", {}},
                                   {"blocked(1,straight)", {}}};
  auto signs = roadSigns(facts);
  ASSERT_EQ(signs.size(), 3u);
  EXPECT_EQ(signs[0], (RoadSign{2, "no_turn", "left"}));
  EXPECT_EQ(signs[1], (RoadSign{3, "closed_exit", "1"}));
}

TEST(HtmlReport, PlansRoundTripThroughJson) {
  Plan plan;
  PlanStep s = step(1, ir::JunctionKind::Roundabout, ir::Action::UTurn, 4);
  s.landmarks = {"bus_stop"};
  s.detour = true;
  plan.steps = {s, step(2, ir::JunctionKind::Intersection, ir::Action::Left)};
  auto back = planFromJson(planToJson(plan));
  ASSERT_TRUE(back);
  EXPECT_EQ(*back, plan);
  EXPECT_FALSE(planFromJson(nlohmann::ordered_json::parse(R"({"steps": [{"junction": "x"}]})")));
  EXPECT_FALSE(planFromJson(nlohmann::ordered_json("steps")));
}

TEST(HtmlReport, IntendedPlanTakesTheJunctionsOfTheCounterexample) {
  Plan like;
  like.steps = {step(1, ir::JunctionKind::Roundabout, ir::Action::Right, 1),
                step(2, ir::JunctionKind::Intersection, ir::Action::Left)};
  auto expected = ir::parseManeuverList("left,right", nullptr);
  ASSERT_TRUE(expected);
  Plan intended = intendedPlanLike(like, *expected, Traffic::Right);
  ASSERT_EQ(intended.steps.size(), 2u);
  EXPECT_EQ(intended.steps[0].maneuver, ir::Action::Left);
  EXPECT_EQ(intended.steps[0].exit, 3);
  EXPECT_EQ(intended.steps[1].maneuver, ir::Action::Right);
  EXPECT_FALSE(intended.steps[1].exit);
}

TEST(HtmlReport, EscapesEveryFieldAndRendersUnknownOnes) {
  ReportInput input;
  input.title = "humanav <gate>";
  input.stages = nlohmann::ordered_json::parse(R"([
    {"name": "parse", "passed": true, "summary": "1 statement <b>"},
    {"name": "meaning", "passed": false, "summary": "not <i>",
     "detail": [{"scenario": "s&1", "verdict": "wrong", "counterexample": {"steps": [{"step": 1, "junction": "intersection", "maneuver": "right"}]},
                 "missing": {"steps": [{"step": 1, "junction": "intersection", "maneuver": "left"}]},
                 "scope": {"horizon": 1, "a new field": "<new & unknown>"}}]}])");
  input.diagnostics = nlohmann::ordered_json::parse(
      R"([{"id": "missing-period", "severity": "error", "file": "r<1>.md", "line": 2, "column": 3, "message": "expected '.' <here>", "notes": [{"message": "n&"}], "fixits": [{"replacement": "<."}]}])");
  input.source_line = [](const std::string&, int line) -> std::optional<std::string> {
    return line == 2 ? std::optional<std::string>("p(X) :- q(\"</pre><script>\")") : std::nullopt;
  };
  input.expected = ir::parseManeuverList("left", nullptr);
  std::string html = reportToHtml(input);
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("1 statement <b>"), std::string::npos);
  EXPECT_NE(html.find("1 statement &lt;b&gt;"), std::string::npos);
  EXPECT_EQ(html.find("<new"), std::string::npos);
  EXPECT_NE(html.find("&lt;new &amp; unknown&gt;"), std::string::npos);  // a field the renderer does not know
  EXPECT_NE(html.find("Scope of the proof"), std::string::npos);
  EXPECT_NE(html.find("r&lt;1&gt;.md:2:3"), std::string::npos);
  EXPECT_EQ(count(html, "class=\"plan\""), 3u);  // intended, counterexample, missing
  EXPECT_EQ(count(html, "<svg"), 1u);
  EXPECT_EQ(html.find("http-equiv=\"refresh\""), std::string::npos);
  // Nothing is fetched: no src= and no stylesheet link at all.
  EXPECT_EQ(html.find(" src="), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
}

}  // namespace
}  // namespace humanav::planner
