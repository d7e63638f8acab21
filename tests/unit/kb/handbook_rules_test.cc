// Every rule of kb/handbook.dl with a scenario where it must fire and one where it must not.
// A coverage test fails when a handbook rule has no case here (or a case names no handbook rule).
#include <gtest/gtest.h>

#include <sstream>

#include "KbTestSupport.h"

namespace humanav::kb::test {
namespace {

struct Scene {
  int steps;
  std::string extra;   // DLV facts and constraints added to handbook + horizon
  std::string expect;  // "; "-separated: "all A", "none A", "some A", "count N", "sat", "unsat"
};

struct RuleCase {
  std::string rule;  // the rule exactly as its line in kb/handbook.dl
  Scene fires;
  Scene quiet;
};

// gtest prints a case by its rule instead of its bytes.
void PrintTo(const RuleCase& c, std::ostream* out) { *out << c.rule; }

const std::vector<RuleCase>& ruleCases() {
  static const std::vector<RuleCase> cases = {
      {"traffic_side(left) :- traffic(left).",
       {1, "traffic(left).", "all traffic_side(left)"},
       {1, "", "none traffic_side(left)"}},
      {"traffic_side(right) :- not traffic(left).",
       {1, "", "all traffic_side(right)"},
       {1, "traffic(left).", "none traffic_side(right)"}},
      {"stage(T) :- step(T).", {2, "", "all stage(2)"}, {2, "", "none stage(3)"}},
      {"next_step(T0,T) :- stage(T0), step(T), T = T0 + 1.",
       {2, "", "all next_step(0,1); all next_step(1,2)"},
       {2, "", "none next_step(2,3); none next_step(0,2)"}},
      {"junction(T,K) :- sensed(T,K), step(T).",
       {2, "sensed(2,roundabout).", "all junction(2,roundabout); count 28"},
       {2, "sensed(3,roundabout).", "none junction(3,roundabout)"}},
      {"sensed_kind(T) :- sensed(T,_).",
       {1, "sensed(1,intersection).", "all sensed_kind(1)"},
       {1, "", "none sensed_kind(1)"}},
      {"junction(T,intersection) v junction(T,roundabout) :- step(T), not sensed_kind(T).",
       {1, "", "some junction(1,intersection); some junction(1,roundabout); count 7"},
       {1, "sensed(1,intersection).", "none junction(1,roundabout); count 3"}},
      {":- junction(T,intersection), junction(T,roundabout).",
       {1, "sensed(1,intersection). sensed(1,roundabout).", "unsat"},
       {1, "sensed(1,roundabout).", "sat"}},
      {"junction(T,roundabout) :- closed_exit(T,_), step(T).",
       {1, "closed_exit(1,4).", "all junction(1,roundabout); none junction(1,intersection)"},
       {1, "closed_exit(2,4).", "some junction(1,intersection)"}},
      {"cross_left(T) v cross_straight(T) v cross_right(T) v u_turn(T) :- step(T).",
       {1, "sensed(1,roundabout).",
        "count 4; some cross_left(1); some cross_straight(1); some cross_right(1); some u_turn(1)"},
       {1, "", "none cross_left(2); none cross_straight(2); none cross_right(2); none u_turn(2)"}},
      {"maneuver(T,left) :- cross_left(T).",
       {1, ":- not cross_left(1).", "all maneuver(1,left)"},
       {1, ":- cross_left(1).", "none maneuver(1,left)"}},
      {"maneuver(T,straight) :- cross_straight(T).",
       {1, ":- not cross_straight(1).", "all maneuver(1,straight)"},
       {1, ":- cross_straight(1).", "none maneuver(1,straight)"}},
      {"maneuver(T,right) :- cross_right(T).",
       {1, ":- not cross_right(1).", "all maneuver(1,right)"},
       {1, ":- cross_right(1).", "none maneuver(1,right)"}},
      {"maneuver(T,back) :- u_turn(T).",
       {1, "sensed(1,roundabout). :- not u_turn(1).", "all maneuver(1,back)"},
       {1, "sensed(1,roundabout). :- u_turn(1).", "none maneuver(1,back)"}},
      {":- maneuver(T,D1), maneuver(T,D2), D1 != D2.",
       {1, "cross_left(1). cross_right(1).", "unsat"},
       {1, "cross_left(1).", "sat"}},
      {":- u_turn(T), junction(T,intersection).",
       {1, "sensed(1,intersection). :- not u_turn(1).", "unsat"},
       {1, "sensed(1,roundabout). :- not u_turn(1).", "sat"}},
      {"take_exit(T,N) :- junction(T,roundabout), maneuver(T,D), traffic_side(S), exit_direction(S,N,D).",
       {1, "sensed(1,roundabout). :- not cross_right(1).", "all take_exit(1,1)"},
       {1, "sensed(1,intersection).", "none take_exit(1,1); none take_exit(1,2); none take_exit(1,3)"}},
      {"blocked(T,D) :- closed_exit(T,N), traffic_side(S), exit_direction(S,N,D).",
       {1, "closed_exit(1,1).", "all blocked(1,right); none cross_right(1)"},
       {1, "closed_exit(1,1). traffic(left).", "none blocked(1,right); all blocked(1,left)"}},
      {"detour(T) :- cross_straight(T), blocked(T,straight).",
       {1, "blocked(1,straight). :- not cross_straight(1).", "all detour(1)"},
       {1, ":- not cross_straight(1).", "none detour(1)"}},
      {"side_closed(T,D) :- blocked(T,D).",
       {1, "blocked(1,right).", "all side_closed(1,right)"},
       {1, "blocked(1,right).", "none side_closed(1,left)"}},
      {"side_closed(T,D) :- one_way_against(T,D).",
       {1, "one_way_against(1,left).", "all side_closed(1,left)"},
       {1, "one_way_against(1,left).", "none side_closed(1,right)"}},
      {"side_closed(T,D) :- no_turn(T,D).",
       {1, "no_turn(1,right).", "all side_closed(1,right)"},
       {1, "no_turn(1,right).", "none side_closed(1,left)"}},
      {"detour_side(T,S) :- detour(T), traffic_side(S), not side_closed(T,S).",
       {1, "blocked(1,straight). :- not cross_straight(1).", "all detour_side(1,right)"},
       {1, "blocked(1,straight). no_turn(1,right). :- not cross_straight(1).", "none detour_side(1,right)"}},
      {"detour_side(T,O) :- detour(T), traffic_side(S), side_closed(T,S), opposite(S,O).",
       {1, "blocked(1,straight). one_way_against(1,right). :- not cross_straight(1).",
        "all detour_side(1,left); all enters(1,left)"},
       {1, "blocked(1,straight). :- not cross_straight(1).", "none detour_side(1,left)"}},
      {"detour_turn(T,I,S) :- detour_side(T,S), detour_pattern(I,same).",
       {1, "blocked(1,straight). :- not cross_straight(1).", "all detour_turn(1,1,right); all detour_turn(1,4,right)"},
       {1, ":- not cross_straight(1).", "none detour_turn(1,1,right); none detour_turn(1,4,right)"}},
      {"detour_turn(T,I,O) :- detour_side(T,S), opposite(S,O), detour_pattern(I,other).",
       {1, "blocked(1,straight). :- not cross_straight(1).", "all detour_turn(1,2,left); all detour_turn(1,3,left)"},
       {1, "traffic(left). blocked(1,straight). :- not cross_straight(1).",
        "none detour_turn(1,2,left); all detour_turn(1,2,right); all detour_turn(1,1,left)"}},
      {"enters(T,D) :- maneuver(T,D), not detour(T).",
       {1, ":- not cross_left(1).", "all enters(1,left)"},
       {1, "blocked(1,straight). :- not cross_straight(1).", "none enters(1,straight)"}},
      {"enters(T,D) :- detour_side(T,D).",
       {1, "blocked(1,straight). :- not cross_straight(1).", "all enters(1,right)"},
       {1, ":- not cross_straight(1).", "none enters(1,right)"}},
      {":- enters(T,D), blocked(T,D).",
       {1, "blocked(1,left). :- not cross_left(1).", "unsat"},
       {1, "blocked(1,left). :- not cross_right(1).", "sat"}},
      {":- enters(T,D), one_way_against(T,D).",
       {1, "one_way_against(1,right). :- not cross_right(1).", "unsat"},
       {1, "one_way_against(1,right). :- not cross_left(1).", "sat"}},
      {":- enters(T,D), no_turn(T,D).",
       {1, "sensed(1,roundabout). no_turn(1,back). :- not u_turn(1).", "unsat"},
       {1, "sensed(1,roundabout). no_turn(1,left). :- not u_turn(1).", "sat"}},
      {":- enters(T,straight), feature(T,t_junction).",
       {1, "feature(1,t_junction). :- not cross_straight(1).", "unsat"},
       {1, "feature(1,traffic_light). :- not cross_straight(1).", "sat"}},
      {"coord_succ(X,X1) :- #int(X), X1 = X + 1.",
       {1, "", "all coord_succ(0,1); all coord_succ(5,6)"},
       {1, "", "none coord_succ(1,3); none coord_succ(2,1)"}},
      {"heading(0,H) :- start(_,_,H).",
       {1, "start(3,3,e).", "all heading(0,e)"},
       {1, "start(3,3,e).", "none heading(0,n)"}},
      {"heading(T,H1) :- next_step(T0,T), heading(T0,H), maneuver(T,D), not detour(T), turn(H,D,H1).",
       {1, ":- not cross_left(1).", "all heading(1,w)"},
       {1, "blocked(1,straight). start(3,3,e). :- not cross_straight(1).", "none heading(1,s); none heading(1,n)"}},
      {"heading(T,H) :- next_step(T0,T), heading(T0,H), detour(T).",
       {1, "blocked(1,straight). start(3,3,e). :- not cross_straight(1).", "all heading(1,e)"},
       {1, "start(3,3,e). :- not cross_right(1).", "none heading(1,e); all heading(1,s)"}},
      {"x_after(0,X) :- start(X,_,_).",
       {1, "start(2,5,n).", "all x_after(0,2)"},
       {1, "start(2,5,n).", "none x_after(0,5)"}},
      {"y_after(0,Y) :- start(_,Y,_).",
       {1, "start(2,5,n).", "all y_after(0,5)"},
       {1, "start(2,5,n).", "none y_after(0,2)"}},
      {"arrival_x(T,X1) :- next_step(T0,T), x_after(T0,X), heading(T0,e), coord_succ(X,X1).",
       {1, "start(3,3,e).", "all arrival_x(1,4)"},
       {1, "start(3,3,w).", "none arrival_x(1,4)"}},
      {"arrival_x(T,X0) :- next_step(T0,T), x_after(T0,X), heading(T0,w), coord_succ(X0,X).",
       {1, "start(3,3,w).", "all arrival_x(1,2)"},
       {1, "start(3,3,e).", "none arrival_x(1,2)"}},
      {"arrival_x(T,X) :- next_step(T0,T), x_after(T0,X), heading(T0,H), vertical(H).",
       {1, "start(3,3,s).", "all arrival_x(1,3); all arrival_y(1,2)"},
       {1, "start(3,3,e).", "none arrival_x(1,3)"}},
      {"arrival_y(T,Y1) :- next_step(T0,T), y_after(T0,Y), heading(T0,n), coord_succ(Y,Y1).",
       {1, "start(3,3,n).", "all arrival_y(1,4)"},
       {1, "start(3,3,s).", "none arrival_y(1,4)"}},
      {"arrival_y(T,Y0) :- next_step(T0,T), y_after(T0,Y), heading(T0,s), coord_succ(Y0,Y).",
       {1, "start(3,3,s).", "all arrival_y(1,2)"},
       {1, "start(3,3,n).", "none arrival_y(1,2)"}},
      {"arrival_y(T,Y) :- next_step(T0,T), y_after(T0,Y), heading(T0,H), horizontal(H).",
       {1, "start(3,3,w).", "all arrival_y(1,3); all arrival_x(1,2)"},
       {1, "start(3,3,n).", "none arrival_y(1,3)"}},
      {"rejoin_x(T,X1) :- detour(T), next_step(T0,T), heading(T0,e), arrival_x(T,X), coord_succ(X,X1).",
       {1, "start(3,3,e). blocked(1,straight). :- not cross_straight(1).", "all rejoin_x(1,5); all x_after(1,5)"},
       {1, "start(3,3,e). :- not cross_straight(1).", "none rejoin_x(1,5); all x_after(1,4)"}},
      {"rejoin_x(T,X0) :- detour(T), next_step(T0,T), heading(T0,w), arrival_x(T,X), coord_succ(X0,X).",
       {1, "start(3,3,w). blocked(1,straight). :- not cross_straight(1).", "all rejoin_x(1,1); all x_after(1,1)"},
       {1, "start(3,3,w). :- not cross_straight(1).", "none rejoin_x(1,1)"}},
      {"rejoin_x(T,X) :- detour(T), next_step(T0,T), heading(T0,H), vertical(H), arrival_x(T,X).",
       {1, "start(3,3,n). blocked(1,straight). :- not cross_straight(1).", "all rejoin_x(1,3); all x_after(1,3)"},
       {1, "start(3,3,n). :- not cross_straight(1).", "none rejoin_x(1,3)"}},
      {"rejoin_y(T,Y1) :- detour(T), next_step(T0,T), heading(T0,n), arrival_y(T,Y), coord_succ(Y,Y1).",
       {1, "start(3,3,n). blocked(1,straight). :- not cross_straight(1).", "all rejoin_y(1,5); all y_after(1,5)"},
       {1, "start(3,3,n). :- not cross_straight(1).", "none rejoin_y(1,5); all y_after(1,4)"}},
      {"rejoin_y(T,Y0) :- detour(T), next_step(T0,T), heading(T0,s), arrival_y(T,Y), coord_succ(Y0,Y).",
       {1, "start(3,3,s). blocked(1,straight). :- not cross_straight(1).", "all rejoin_y(1,1); all y_after(1,1)"},
       {1, "start(3,3,s). :- not cross_straight(1).", "none rejoin_y(1,1)"}},
      {"rejoin_y(T,Y) :- detour(T), next_step(T0,T), heading(T0,H), horizontal(H), arrival_y(T,Y).",
       {1, "start(3,3,e). blocked(1,straight). :- not cross_straight(1).", "all rejoin_y(1,3); all y_after(1,3)"},
       {1, "start(3,3,e). :- not cross_straight(1).", "none rejoin_y(1,3)"}},
      {"x_after(T,X) :- arrival_x(T,X), not detour(T).",
       {1, "start(3,3,e). :- not cross_left(1).", "all x_after(1,4)"},
       {1, "start(3,3,e). blocked(1,straight). :- not cross_straight(1).", "none x_after(1,4)"}},
      {"y_after(T,Y) :- arrival_y(T,Y), not detour(T).",
       {1, "start(3,3,n). :- not cross_left(1).", "all y_after(1,4)"},
       {1, "start(3,3,n). blocked(1,straight). :- not cross_straight(1).", "none y_after(1,4)"}},
      {"x_after(T,X) :- rejoin_x(T,X).",
       {1, "start(3,3,w). blocked(1,straight). :- not cross_straight(1).", "all x_after(1,1)"},
       {1, "start(3,3,w). :- not cross_straight(1).", "none x_after(1,1)"}},
      {"y_after(T,Y) :- rejoin_y(T,Y).",
       {1, "start(3,3,s). blocked(1,straight). :- not cross_straight(1).", "all y_after(1,1)"},
       {1, "start(3,3,s). :- not cross_straight(1).", "none y_after(1,1)"}},
      {"landmark_first(T,L) :- landmark(T,L), not after_landmark(T,L).",
       {2, "landmark(1,bus_stop). landmark(2,bus_stop).", "all landmark_first(1,bus_stop)"},
       {2, "landmark(1,bus_stop). landmark(2,bus_stop).", "none landmark_first(2,bus_stop)"}},
      {"landmark_x(L,X) :- landmark_first(T,L), arrival_x(T,X).",
       {1, "landmark(1,gas_station).", "all landmark_x(gas_station,3)"},
       {1, "landmark(2,gas_station).", "none landmark_x(gas_station,3)"}},
      {"landmark_y(L,Y) :- landmark_first(T,L), arrival_y(T,Y).",
       {1, "landmark(1,gas_station).", "all landmark_y(gas_station,4)"},
       {1, "landmark(2,gas_station).", "none landmark_y(gas_station,4)"}},
      {"landmark_at(L,X,Y) :- landmark_x(L,X), landmark_y(L,Y).",
       {1, "landmark(1,gas_station).", "all landmark_at(gas_station,3,4)"},
       {2, "landmark(1,gas_station). landmark(2,gas_station). :- not cross_right(1).",
        "all landmark_at(gas_station,5,6); none landmark_at(gas_station,6,6); none landmark_at(gas_station,5,7)"}},
      {"after_landmark(T,L) :- landmark(T0,L), next_step(T0,T).",
       {3, "landmark(2,bus_stop).", "all after_landmark(3,bus_stop)"},
       {3, "landmark(3,bus_stop).", "none after_landmark(3,bus_stop); none after_landmark(4,bus_stop)"}},
      {"after_landmark(T,L) :- after_landmark(T0,L), next_step(T0,T).",
       {3, "landmark(1,bus_stop).", "all after_landmark(3,bus_stop)"},
       {3, "landmark(2,bus_stop).", "none after_landmark(2,bus_stop); none after_landmark(1,bus_stop)"}},
      {"before_landmark(T0,L) :- landmark(T,L), next_step(T0,T), step(T0).",
       {3, "landmark(3,bus_stop).", "all before_landmark(2,bus_stop)"},
       {3, "landmark(1,bus_stop).", "none before_landmark(0,bus_stop); none before_landmark(1,bus_stop)"}},
      {"before_landmark(T0,L) :- before_landmark(T,L), next_step(T0,T), step(T0).",
       {3, "landmark(3,bus_stop).", "all before_landmark(1,bus_stop)"},
       {3, "landmark(2,bus_stop).", "none before_landmark(2,bus_stop); none before_landmark(0,bus_stop)"}},
  };
  return cases;
}

std::string trim(const std::string& text) {
  std::size_t a = text.find_first_not_of(" \t\r");
  std::size_t b = text.find_last_not_of(" \t\r");
  return a == std::string::npos ? std::string() : text.substr(a, b - a + 1);
}

// Checks a solution against an expectation list; returns the failures, empty when all hold.
std::vector<std::string> check(const Solution& solution, const std::string& expect) {
  std::vector<std::string> failures;
  if (!solution.error.empty()) return {"clingo failed: " + solution.error};
  std::stringstream parts(expect);
  std::string part;
  while (std::getline(parts, part, ';')) {
    part = trim(part);
    if (part.empty()) continue;
    std::string verb = part.substr(0, part.find(' '));
    std::string arg = part.size() > verb.size() ? trim(part.substr(verb.size())) : "";
    if (verb == "sat" || verb == "unsat") {
      if (solution.satisfiable != (verb == "sat")) failures.push_back("expected " + verb);
      continue;
    }
    if (!solution.satisfiable) {
      failures.push_back("expected answer sets for '" + part + "', got none");
      continue;
    }
    if (verb == "count") {
      if (solution.answer_sets.size() != std::stoul(arg))
        failures.push_back("expected " + arg + " answer sets, got " + std::to_string(solution.answer_sets.size()));
      continue;
    }
    std::size_t with = 0;
    for (const AnswerSet& answer : solution.answer_sets) with += answer.count(arg);
    if (verb == "all" && with != solution.answer_sets.size())
      failures.push_back(arg + " is missing from " + std::to_string(solution.answer_sets.size() - with) +
                         " answer sets");
    else if (verb == "none" && with != 0)
      failures.push_back(arg + " is in " + std::to_string(with) + " answer sets");
    else if (verb == "some" && with == 0)
      failures.push_back(arg + " is in no answer set");
    else if (verb != "all" && verb != "none" && verb != "some")
      failures.push_back("bad expectation '" + part + "'");
  }
  return failures;
}

class HandbookRule : public ::testing::TestWithParam<RuleCase> {};

TEST_P(HandbookRule, FiresWhereItMust) {
  if (!clingoAvailable()) GTEST_SKIP() << kClingo << " is not installed";
  const RuleCase& c = GetParam();
  for (const std::string& failure : check(solveKb(c.fires.steps, c.fires.extra), c.fires.expect))
    ADD_FAILURE() << c.rule << "\n  with: " << c.fires.extra << "\n  " << failure;
}

TEST_P(HandbookRule, StaysQuietWhereItMust) {
  if (!clingoAvailable()) GTEST_SKIP() << kClingo << " is not installed";
  const RuleCase& c = GetParam();
  for (const std::string& failure : check(solveKb(c.quiet.steps, c.quiet.extra), c.quiet.expect))
    ADD_FAILURE() << c.rule << "\n  with: " << c.quiet.extra << "\n  " << failure;
}

std::string caseName(const ::testing::TestParamInfo<RuleCase>& info) { return "rule" + std::to_string(info.index + 1); }

INSTANTIATE_TEST_SUITE_P(Handbook, HandbookRule, ::testing::ValuesIn(ruleCases()), caseName);

// The lines of the handbook that are rules or constraints (not comments, not facts).
std::vector<std::string> handbookRuleLines() {
  std::vector<std::string> rules;
  std::istringstream lines{std::string(handbookText())};
  std::string line;
  while (std::getline(lines, line)) {
    line = trim(line);
    if (line.empty() || line[0] == '%') continue;
    if (line.find(":-") != std::string::npos) rules.push_back(line);
  }
  return rules;
}

TEST(HandbookCoverage, EveryRuleHasCases) {
  std::vector<std::string> rules = handbookRuleLines();
  ASSERT_GT(rules.size(), 30u);
  for (const std::string& rule : rules) {
    std::size_t cases = 0;
    for (const RuleCase& c : ruleCases()) cases += c.rule == rule;
    EXPECT_EQ(cases, 1u) << "handbook rule without exactly one test case: " << rule;
  }
  for (const RuleCase& c : ruleCases())
    EXPECT_NE(std::find(rules.begin(), rules.end(), c.rule), rules.end()) << "no such handbook rule: " << c.rule;
}

TEST(HandbookCoverage, EveryStatementHasAPlainWordsCommentAbove) {
  std::istringstream lines{std::string(handbookText())};
  std::string line, previous;
  int number = 0;
  while (std::getline(lines, line)) {
    ++number;
    std::string trimmed = trim(line);
    if (!trimmed.empty() && trimmed[0] != '%') {
      std::string above = trim(previous);
      EXPECT_TRUE(above.size() > 2 && above[0] == '%' && above.find("----") == std::string::npos)
          << "kb/handbook.dl:" << number << " has no one-line comment above it: " << trimmed;
    }
    previous = line;
  }
}

}  // namespace
}  // namespace humanav::kb::test
