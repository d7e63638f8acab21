#include "planner/PlanPicture.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "ir/Split.h"
#include "planner/HtmlReport.h"
#include "planner/Svg.h"

namespace humanav::planner {

namespace {

constexpr double kSpacing = 150;     // between junction centres
constexpr double kFirstCentre = 95;  // of junction 1, from the panel's left edge
constexpr double kPanelHeight = 214;
constexpr double kCentreY = 110;  // of the road, from the panel's top edge
constexpr double kArm = 42;       // half the length of a crossing road
constexpr double kRing = 20;      // roundabout radius
constexpr double kLegendHeight = 70;
constexpr std::size_t kLandmarksShown = 3;
constexpr std::size_t kLabelChars = 22;

std::string n(double value) { return svgNumber(value); }

// The first `limit` characters (code points) of `text`, with an ellipsis when cut.
std::string shortened(const std::string& text, std::size_t limit) {
  std::size_t chars = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if ((static_cast<unsigned char>(text[i]) & 0xC0) == 0x80) continue;
    if (chars++ == limit) return text.substr(0, i) + "\xE2\x80\xA6";
  }
  return text;
}

// A unit vector on screen for a direction relative to the car, which enters heading right.
struct Vec {
  double x, y;
};
Vec directionVector(std::string_view direction) {
  if (direction == "left") return {0, -1};
  if (direction == "right") return {0, 1};
  if (direction == "back") return {-1, 0};
  return {1, 0};  // straight
}

// Which direction exit N of a roundabout leads (kb/handbook.dl, exit_direction/3).
std::string_view exitDirection(Traffic traffic, int exit) {
  static constexpr std::array<std::string_view, 4> kRightHand = {"right", "straight", "left", "back"};
  static constexpr std::array<std::string_view, 4> kLeftHand = {"left", "straight", "right", "back"};
  if (exit < 1 || exit > 4) return "straight";
  return (traffic == Traffic::Left ? kLeftHand : kRightHand)[static_cast<std::size_t>(exit - 1)];
}

std::optional<int> exitOfDirection(Traffic traffic, std::string_view direction) {
  for (int exit = 1; exit <= 4; ++exit)
    if (exitDirection(traffic, exit) == direction) return exit;
  return std::nullopt;
}

std::string_view maneuverDirection(const PlanStep& step) {
  if (!step.maneuver) return "";
  switch (*step.maneuver) {
    case ir::Action::Left: return "left";
    case ir::Action::Right: return "right";
    case ir::Action::UTurn: return "back";
    default: return "straight";
  }
}

std::string stepLabel(const PlanStep& step, const std::string& no_maneuver) {
  std::string label = step.maneuver ? maneuverWord(step) : no_maneuver;
  if (step.exit) label += " (exit " + std::to_string(*step.exit) + ")";
  if (step.detour) label += ", detour";
  return label;
}

std::string_view signWord(std::string_view kind) {
  if (kind == "blocked") return "blocked";
  if (kind == "no_turn") return "no turn";
  if (kind == "one_way_against") return "one way against";
  return "exit closed";
}

class PanelDrawer {
 public:
  PanelDrawer(SvgWriter& svg, const PictureOptions& options, std::string arrow)
      : svg_(svg), options_(options), arrow_(std::move(arrow)) {}

  void draw(const PlanPanel& panel, const PlanPanel* first, double left, double top, double width) {
    svg_.open("g", {{"class", "plan"}, {"transform", "translate(" + n(left) + "," + n(top) + ")"}});
    svg_.leaf("rect", {{"class", "panel"},
                       {"x", "0"},
                       {"y", "0"},
                       {"width", n(width)},
                       {"height", n(kPanelHeight)},
                       {"fill", "#ffffff"},
                       {"stroke", "#9e9e9e"}});
    std::vector<int> differs;
    if (first && first != &panel && options_.show_differences)
      for (std::size_t i = 0; i < panel.plan.steps.size(); ++i)
        if (i >= first->plan.steps.size() || !(panel.plan.steps[i] == first->plan.steps[i]))
          differs.push_back(panel.plan.steps[i].step);
    std::string caption = panel.caption;
    if (!differs.empty()) {
      caption += differs.size() == 1 ? "  (differs at junction " : "  (differs at junctions ";
      for (std::size_t i = 0; i < differs.size(); ++i) caption += (i ? ", " : "") + std::to_string(differs[i]);
      caption += ")";
    }
    svg_.text(caption, {{"class", "caption"}, {"x", "10"}, {"y", "18"}, {"font-weight", "bold"}});
    if (panel.plan.steps.empty()) {
      svg_.text("no junction", {{"class", "label"}, {"x", "10"}, {"y", n(kCentreY)}});
      svg_.close();
      return;
    }
    double last = kFirstCentre + kSpacing * static_cast<double>(panel.plan.steps.size() - 1);
    svg_.leaf("line", {{"class", "road"},
                       {"x1", "10"},
                       {"y1", n(kCentreY)},
                       {"x2", n(last + kSpacing - 20)},
                       {"y2", n(kCentreY)},
                       {"stroke", "#d6d6d6"},
                       {"stroke-width", "16"}});
    for (std::size_t i = 0; i < panel.plan.steps.size(); ++i) {
      const PlanStep& step = panel.plan.steps[i];
      bool changed = std::find(differs.begin(), differs.end(), step.step) != differs.end();
      drawStep(step, kFirstCentre + kSpacing * static_cast<double>(i), changed);
    }
    svg_.close();
  }

 private:
  void drawStep(const PlanStep& step, double cx, bool changed) {
    const double cy = kCentreY;
    const bool roundabout = step.junction == ir::JunctionKind::Roundabout;
    svg_.open("g", {{"class", std::string("junction ") + std::string(ir::junctionKindName(step.junction))},
                    {"data-step", std::to_string(step.step)}});
    svg_.leaf("line", {{"x1", n(cx)},
                       {"y1", n(cy - kArm)},
                       {"x2", n(cx)},
                       {"y2", n(cy + kArm)},
                       {"stroke", "#d6d6d6"},
                       {"stroke-width", "16"}});
    if (roundabout) {
      svg_.leaf("circle", {{"cx", n(cx)},
                           {"cy", n(cy)},
                           {"r", n(kRing)},
                           {"fill", "none"},
                           {"stroke", "#d6d6d6"},
                           {"stroke-width", "14"}});
      svg_.leaf("circle", {{"cx", n(cx)}, {"cy", n(cy)}, {"r", "11"}, {"fill", "#f4f4f4"}, {"stroke", "#757575"}});
      for (int exit = 1; exit <= 4; ++exit) {
        Vec d = directionVector(exitDirection(options_.traffic, exit));
        // Beside the arm, on the side the car drives on.
        Vec side = {-d.y, d.x};
        if (options_.traffic == Traffic::Left) side = {d.y, -d.x};
        double x = cx + d.x * 34 + side.x * 16, y = cy + d.y * 34 + side.y * 16;
        svg_.open("g", {{"class", "exit-number"}});
        svg_.leaf("circle", {{"cx", n(x)}, {"cy", n(y)}, {"r", "7"}, {"fill", "#ffffff"}, {"stroke", "#424242"}});
        svg_.text(std::to_string(exit), {{"x", n(x)}, {"y", n(y + 4)}, {"text-anchor", "middle"}, {"font-size", "10"}});
        svg_.close();
      }
    } else {
      // Stop lines: an intersection is a crossing, not a ring.
      svg_.leaf("rect", {{"x", n(cx - 8)},
                         {"y", n(cy - 8)},
                         {"width", "16"},
                         {"height", "16"},
                         {"fill", "none"},
                         {"stroke", "#9e9e9e"},
                         {"stroke-dasharray", "2,2"}});
    }
    svg_.close();
    drawLandmarks(step, cx, cy);
    drawSigns(step, cx, cy);
    drawPath(step, cx, cy, roundabout);
    std::string kind(ir::junctionKindName(step.junction));
    svg_.text(std::to_string(step.step) + " " + kind,
              {{"class", "label junction-label"}, {"x", n(cx)}, {"y", n(cy + 76)}, {"text-anchor", "middle"}});
    svg_.text(stepLabel(step, options_.no_maneuver), {{"class", "label maneuver-label"},
                                                      {"x", n(cx)},
                                                      {"y", n(cy + 91)},
                                                      {"text-anchor", "middle"},
                                                      {"font-weight", changed ? "bold" : "normal"}});
  }

  // Above the junction: a house over the crossing road, the names stacked above it.
  void drawLandmarks(const PlanStep& step, double cx, double cy) {
    if (step.landmarks.empty()) return;
    double y = cy - kArm - 10;
    svg_.leaf("path", {{"class", "landmark-glyph"},
                       {"d", "M" + n(cx - 5) + "," + n(y) + " h10 v-7 l-5,-5 l-5,5 z"},
                       {"fill", "#fff3c4"},
                       {"stroke", "#5d4037"}});
    for (std::size_t k = 0; k < step.landmarks.size() && k <= kLandmarksShown; ++k) {
      double ty = y - 16 - 11 * static_cast<double>(k);
      if (k == kLandmarksShown) {
        svg_.text("+" + std::to_string(step.landmarks.size() - kLandmarksShown) + " more",
                  {{"class", "label"}, {"x", n(cx)}, {"y", n(ty)}, {"font-size", "10"}, {"text-anchor", "middle"}});
        break;
      }
      svg_.open("g", {{"class", "landmark"}});
      svg_.element("title", step.landmarks[k], {});  // the whole name, for a name cut short
      svg_.text(
          shortened(step.landmarks[k], kLabelChars),
          {{"class", "landmark-name"}, {"x", n(cx)}, {"y", n(ty)}, {"font-size", "10"}, {"text-anchor", "middle"}});
      svg_.close();
    }
  }

  void drawSigns(const PlanStep& step, double cx, double cy) {
    bool straight_marked = false;
    for (const RoadSign& sign : options_.signs) {
      if (sign.step != step.step) continue;
      std::string direction = sign.where;
      std::string word(signWord(sign.kind));
      if (sign.kind == "closed_exit") {
        int exit = std::atoi(sign.where.c_str());
        direction = std::string(exitDirection(options_.traffic, exit));
        word = "exit " + sign.where + " closed";
      }
      if (direction == "straight") straight_marked = true;
      drawSign(sign.kind, word, directionVector(direction), cx, cy);
    }
    if (step.detour && !straight_marked) drawSign("blocked", "blocked", directionVector("straight"), cx, cy);
  }

  void drawSign(const std::string& kind, const std::string& word, Vec d, double cx, double cy) {
    double x = cx + d.x * 30, y = cy + d.y * 30;
    svg_.open("g", {{"class", "sign " + kind}});
    if (kind == "no_turn") {
      svg_.leaf(
          "circle",
          {{"cx", n(x)}, {"cy", n(y)}, {"r", "7"}, {"fill", "#ffffff"}, {"stroke", "#b71c1c"}, {"stroke-width", "2"}});
      svg_.leaf("line", {{"x1", n(x - 5)},
                         {"y1", n(y + 5)},
                         {"x2", n(x + 5)},
                         {"y2", n(y - 5)},
                         {"stroke", "#b71c1c"},
                         {"stroke-width", "2"}});
    } else if (kind == "one_way_against") {
      svg_.leaf("rect", {{"x", n(x - 8)},
                         {"y", n(y - 5)},
                         {"width", "16"},
                         {"height", "10"},
                         {"fill", "#ffffff"},
                         {"stroke", "#0d47a1"}});
      // The arrow points back at the junction: traffic comes towards it.
      svg_.leaf("line", {{"x1", n(x + d.x * 5 - d.y * 0)},
                         {"y1", n(y + d.y * 4)},
                         {"x2", n(x - d.x * 5)},
                         {"y2", n(y - d.y * 4)},
                         {"stroke", "#0d47a1"},
                         {"marker-end", "url(#" + arrow_ + ")"}});
    } else {
      // blocked, closed_exit: a barrier cross.
      svg_.leaf("path", {{"d", "M" + n(x - 6) + "," + n(y - 6) + " L" + n(x + 6) + "," + n(y + 6) + " M" + n(x + 6) +
                                   "," + n(y - 6) + " L" + n(x - 6) + "," + n(y + 6)},
                         {"stroke", "#b71c1c"},
                         {"stroke-width", "3"}});
    }
    // On the side of the arm away from the roundabout's exit number.
    Vec away = options_.traffic == Traffic::Left ? Vec{-d.y, d.x} : Vec{d.y, -d.x};
    double tx = x + away.x * 10, ty = y + away.y * 10 + (away.y > 0 ? 8 : away.y < 0 ? 0 : 4);
    std::string anchor = away.x < 0 ? "end" : away.x > 0 ? "start" : "middle";
    svg_.text(word, {{"class", "sign-label"}, {"x", n(tx)}, {"y", n(ty)}, {"font-size", "9"}, {"text-anchor", anchor}});
    svg_.close();
  }

  void drawPath(const PlanStep& step, double cx, double cy, bool roundabout) {
    std::string_view direction = maneuverDirection(step);
    std::string d = "M" + n(cx - kSpacing / 2 + 4) + "," + n(cy);
    bool arrow = true;
    if (direction.empty()) {
      d += " L" + n(cx) + "," + n(cy);
      arrow = false;
    } else if (step.detour) {
      // Around the block: out of the junction to the side, along the block, back onto the road.
      d += " L" + n(cx) + "," + n(cy) + " L" + n(cx) + "," + n(cy + 54) + " L" + n(cx + 112) + "," + n(cy + 54) + " L" +
           n(cx + 112) + "," + n(cy) + " L" + n(cx + 128) + "," + n(cy);
      svg_.open("g", {{"class", "detour"}});
      svg_.leaf("rect", {{"class", "block"},
                         {"x", n(cx + 14)},
                         {"y", n(cy + 14)},
                         {"width", "84"},
                         {"height", "30"},
                         {"fill", "#eeeeee"},
                         {"stroke", "#757575"}});
      svg_.text("block", {{"x", n(cx + 56)}, {"y", n(cy + 33)}, {"text-anchor", "middle"}, {"font-size", "10"}});
      svg_.close();
    } else if (roundabout) {
      std::optional<int> exit = step.exit ? step.exit : exitOfDirection(options_.traffic, direction);
      int quarters = std::clamp(exit.value_or(2), 1, 4);
      // Counterclockwise on the page with right-hand traffic, clockwise with left-hand.
      bool clockwise = options_.traffic == Traffic::Left;
      const std::array<Vec, 4> ring = clockwise ? std::array<Vec, 4>{Vec{0, -1}, Vec{1, 0}, Vec{0, 1}, Vec{-1, 0}}
                                                : std::array<Vec, 4>{Vec{0, 1}, Vec{1, 0}, Vec{0, -1}, Vec{-1, 0}};
      d += " L" + n(cx - kRing) + "," + n(cy);
      for (int q = 0; q < quarters; ++q) {
        Vec p = ring[static_cast<std::size_t>(q)];
        d += " A" + n(kRing) + "," + n(kRing) + " 0 0," + (clockwise ? "1 " : "0 ") + n(cx + p.x * kRing) + "," +
             n(cy + p.y * kRing);
      }
      Vec out = directionVector(exitDirection(options_.traffic, quarters));
      Vec side = out.x < 0 ? Vec{0, clockwise ? -7.0 : 7.0} : Vec{0, 0};  // back out beside the way in
      d += " L" + n(cx + out.x * (kArm + 6) + side.x) + "," + n(cy + out.y * (kArm + 6) + side.y);
    } else if (direction == "back") {
      d += " L" + n(cx) + "," + n(cy - 5) + " L" + n(cx + 6) + "," + n(cy) + " L" + n(cx) + "," + n(cy + 5) + " L" +
           n(cx - kArm) + "," + n(cy + 5);
    } else {
      Vec out = directionVector(direction);
      double length = direction == "straight" ? kSpacing / 2 - 8 : kArm + 6;
      d += " L" + n(cx) + "," + n(cy) + " L" + n(cx + out.x * length) + "," + n(cy + out.y * length);
    }
    if (arrow)
      svg_.leaf("path", {{"class", step.detour ? "car-path detour-path" : "car-path"},
                         {"d", d},
                         {"fill", "none"},
                         {"stroke", "#1a237e"},
                         {"stroke-width", "3"},
                         {"stroke-dasharray", step.detour ? "7,4" : "none"},
                         {"marker-end", "url(#" + arrow_ + ")"}});
    else
      svg_.leaf("path",
                {{"class", "car-path"}, {"d", d}, {"fill", "none"}, {"stroke", "#1a237e"}, {"stroke-width", "3"}});
  }

  SvgWriter& svg_;
  const PictureOptions& options_;
  std::string arrow_;
};

void drawLegend(SvgWriter& svg, const PictureOptions& options, const std::string& arrow) {
  svg.open("g", {{"class", "legend"}, {"font-size", "11"}});
  svg.text(options.title, {{"x", "10"}, {"y", "18"}, {"font-size", "14"}, {"font-weight", "bold"}});
  double y = 40;
  svg.leaf("path", {{"d", "M10," + n(y) + " h36"},
                    {"stroke", "#1a237e"},
                    {"stroke-width", "3"},
                    {"marker-end", "url(#" + arrow + ")"}});
  svg.text("the car's path", {{"x", "54"}, {"y", n(y + 4)}});
  svg.leaf("path", {{"d", "M140," + n(y) + " h36"},
                    {"stroke", "#1a237e"},
                    {"stroke-width", "3"},
                    {"stroke-dasharray", "7,4"},
                    {"marker-end", "url(#" + arrow + ")"}});
  svg.text("detour", {{"x", "184"}, {"y", n(y + 4)}});
  svg.leaf("path",
           {{"d", "M240," + n(y - 6) + " l12,12 m0,-12 l-12,12"}, {"stroke", "#b71c1c"}, {"stroke-width", "3"}});
  svg.text("blocked", {{"x", "258"}, {"y", n(y + 4)}});
  svg.leaf(
      "circle",
      {{"cx", "322"}, {"cy", n(y)}, {"r", "7"}, {"fill", "#ffffff"}, {"stroke", "#b71c1c"}, {"stroke-width", "2"}});
  svg.text("no turn", {{"x", "334"}, {"y", n(y + 4)}});
  svg.text(std::string("roundabout exits numbered ") +
               (options.traffic == Traffic::Left ? "clockwise (left-hand traffic)"
                                                 : "counterclockwise (right-hand traffic)") +
               "; the car enters each junction from the left",
           {{"x", "10"}, {"y", n(y + 22)}});
  svg.close();
}

}  // namespace

std::vector<RoadSign> roadSigns(const std::vector<SensorFact>& facts) {
  std::vector<RoadSign> signs;
  for (const SensorFact& fact : facts) {
    std::string_view text = fact.atom;
    while (!text.empty() && (text.back() == '.' || text.back() == ' ')) text.remove_suffix(1);
    auto atom = splitAtom(text);
    if (!atom || atom->args.size() != 2) continue;
    if (atom->predicate != "blocked" && atom->predicate != "no_turn" && atom->predicate != "one_way_against" &&
        atom->predicate != "closed_exit")
      continue;
    RoadSign sign;
    sign.step = std::atoi(atom->args[0].c_str());
    sign.kind = atom->predicate;
    sign.where = atom->args[1];
    if (std::find(signs.begin(), signs.end(), sign) == signs.end()) signs.push_back(std::move(sign));
  }
  return signs;
}

std::string plansToSvg(const std::vector<PlanPanel>& panels, const PictureOptions& options) {
  std::size_t junctions = 1;
  for (const auto& panel : panels) junctions = std::max(junctions, panel.plan.steps.size());
  const double panel_width = kFirstCentre + kSpacing * static_cast<double>(junctions);
  std::size_t columns = options.max_columns > 0
                            ? static_cast<std::size_t>(options.max_columns)
                            : static_cast<std::size_t>(std::max(1.0, std::floor(1130 / panel_width)));
  columns = std::clamp<std::size_t>(columns, 1, std::max<std::size_t>(1, panels.size()));
  const std::size_t rows = panels.empty() ? 1 : (panels.size() + columns - 1) / columns;
  const double width = std::max(860.0, 10 + static_cast<double>(columns) * (panel_width + 10));
  const double height = kLegendHeight + static_cast<double>(rows) * (kPanelHeight + 10) + 10;
  SvgWriter svg(width, height, options.title, options.xml_declaration);
  // One id per drawing, so that several drawings can stand in one HTML page.
  const std::string arrow = options.id + "-arrow";
  svg.open("defs");
  svg.open("marker", {{"id", arrow},
                      {"viewBox", "0 0 10 10"},
                      {"refX", "8"},
                      {"refY", "5"},
                      {"markerWidth", "5"},
                      {"markerHeight", "5"},
                      {"orient", "auto"}});
  svg.leaf("path", {{"class", "arrowhead"}, {"d", "M0,0 L10,5 L0,10 z"}, {"fill", "#1a237e"}});
  svg.close();
  svg.close();
  svg.open("g", {{"font-family", "sans-serif"}, {"font-size", "12"}, {"fill", "#000000"}});
  drawLegend(svg, options, arrow);
  if (panels.empty()) svg.text("no plan", {{"class", "label"}, {"x", "10"}, {"y", n(kLegendHeight + 20)}});
  PanelDrawer drawer(svg, options, arrow);
  for (std::size_t i = 0; i < panels.size(); ++i) {
    double left = 10 + static_cast<double>(i % columns) * (panel_width + 10);
    const std::size_t row = i / columns;  // a whole number of rows
    double top = kLegendHeight + static_cast<double>(row) * (kPanelHeight + 10);
    drawer.draw(panels[i], &panels.front(), left, top, panel_width);
  }
  return svg.finish();
}

std::string plansToSvg(const std::vector<Plan>& plans, const PictureOptions& options) {
  std::vector<PlanPanel> panels;
  panels.reserve(plans.size());
  for (std::size_t i = 0; i < plans.size(); ++i) panels.push_back({"Plan " + std::to_string(i + 1), plans[i]});
  return plansToSvg(panels, options);
}

std::string readingsToSvg(const DescribeResult& result, int horizon, const PictureOptions& options) {
  std::vector<PlanPanel> panels;
  for (std::size_t i = 0; i < result.alternatives.size(); ++i) {
    const Reading& reading = result.alternatives[i];
    Plan like;
    std::vector<std::string_view> kinds;
    if (!reading.junctions.empty()) kinds = ir::splitSkipEmpty(reading.junctions.front(), ',');
    for (int step = 1; step <= horizon; ++step) {
      PlanStep s;
      s.step = step;
      if (static_cast<std::size_t>(step) <= kinds.size())
        s.junction =
            ir::parseJunctionKind(kinds[static_cast<std::size_t>(step - 1)]).value_or(ir::JunctionKind::Unknown);
      like.steps.push_back(std::move(s));
    }
    std::string caption = "reading " + std::to_string(i + 1) + ": " + ir::formatManeuverSequence(reading.maneuvers) +
                          " (" + std::to_string(reading.plans) + " plan" + (reading.plans == 1 ? "" : "s");
    if (reading.junctions.size() > 1) caption += "; kinds 1 of " + std::to_string(reading.junctions.size());
    caption += ")";
    panels.push_back({caption, intendedPlanLike(like, reading.maneuvers, options.traffic)});
  }
  PictureOptions drawing = options;
  drawing.no_maneuver = "any maneuver";
  drawing.show_differences = false;  // the captions name each reading's maneuvers
  if (drawing.title.empty() || drawing.title == PictureOptions{}.title)
    drawing.title = "humanav describe: " + result.reading;
  return plansToSvg(panels, drawing);
}

}  // namespace humanav::planner
