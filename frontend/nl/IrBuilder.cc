#include "frontend/nl/IrBuilder.h"

#include <fmt/format.h>

#include "frontend/nl/Lexer.h"
#include "frontend/nl/Lexicon.h"
#include "ir/Sort.h"

namespace humanav::frontend {

namespace instruction {

std::string actionWords(const ir::ManeuverStep& step) {
  switch (step.action) {
    case ir::Action::Left: return "turn left";
    case ir::Action::Right: return "turn right";
    case ir::Action::Straight: return "go straight";
    case ir::Action::UTurn: return "make a U-turn";
    case ir::Action::Exit: return "take the " + ordinalWord(step.exit.value_or(0)) + " exit";
    case ir::Action::Any: return "go any way";
  }
  return "go any way";
}

namespace {

bool isIdentifier(const std::string& text) {
  if (text.empty() || text.size() > 64 || !(text[0] >= 'a' && text[0] <= 'z')) return false;
  for (char c : text)
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')) return false;
  return true;
}

}  // namespace

void Builder::refuse(SourceRange range, const std::string& reason) {
  failed_ = true;
  diagnostics_.report(DiagId::InstructionRefused, range, "refused: " + reason);
}

std::string Builder::describeLast() const {
  if (steps_.empty()) return "";
  return "'" + words_.back() + "'";
}

bool Builder::checkJunction(int n, SourceRange range) {
  if (n <= 0) {
    refuse(range, "there is no zeroth junction: junctions are counted from 1, the next one ahead");
    return false;
  }
  if (n > limits_.max_junctions) {
    // Numbers of a million and more were capped by the lexer: never echo the cap as if written.
    std::string which =
        n >= kNumberCap ? std::string("a junction a million or more ahead") : fmt::format("junction {}", n);
    failed_ = true;
    diagnostics_
        .report(DiagId::InstructionRefused, range,
                fmt::format("refused: {} is too far ahead: instructions reach at most {} junctions", which,
                            limits_.max_junctions))
        .note("the verifier checks routes of up to 64 junctions; give a longer route as several instructions");
    return false;
  }
  return true;
}

static bool isTurn(ir::Action action) { return action != ir::Action::Straight && action != ir::Action::Any; }

void Builder::sight(const std::string& landmark, bool between, SourceRange range) {
  ir::Sighting sighting;
  sighting.landmark = landmark;
  sighting.after_step = steps_.size();
  sighting.between = between;
  sighting.range = range;
  sightings_.push_back(sighting);
}

bool Builder::approach(const Anchor& anchor) {
  if (failed_) return false;
  if (stopped_) {
    refuse(anchor.range, "nothing can follow 'stop': the car has stopped");
    return false;
  }
  if (pending_) {
    refuse(SourceRange::join(pending_->range, anchor.range),
           "the car is sent to two places before its next maneuver; name one of them");
    return false;
  }
  pending_ = anchor;
  pending_->relation = Anchor::At;
  return true;
}

bool Builder::stopHere(SourceRange range, const std::string& landmark) {
  if (failed_) return false;
  if (stopped_) return true;  // "stop. You have arrived."
  stopped_ = true;
  stop_.said = true;
  stop_.landmark = landmark;
  stop_.range = range;
  if (pending_) {  // "go to the corner and stop": the car reaches it and stops there
    Anchor at = *pending_;
    pending_.reset();
    Phrase p;
    p.matched = true;
    p.stop = true;
    p.range = p.clause_range = range;
    stopped_ = false;
    bool ok = add(p, {at});
    stopped_ = true;
    return ok;
  }
  return true;
}

void Builder::pushFeature(ir::Feature feature, int n, ir::Action action, SourceRange range) {
  ir::ManeuverStep step;
  step.action = action;
  step.anchor = ir::AnchorKind::Feature;
  step.anchor_step = n;
  step.feature = feature;
  step.range = range;
  steps_.push_back(step);
  words_.push_back(action == ir::Action::Straight ? "go straight" : actionWords(step));
  relative_ = true;
  // After a turn the count starts again on the new road, unless the turn was at a counted feature of
  // an enumeration ("left at the first light and right at the second light").
  if (isTurn(action) && !enumerating_) origin_step_ = static_cast<int>(steps_.size());
}

bool Builder::placeFeature(const Target& target, const ir::ManeuverStep& step, SourceRange where) {
  std::string noun = featureWords(target.feature);
  int n = 1;
  int from = -1;
  enumerating_ = false;
  switch (target.kind) {
    case Target::Next: break;
    case Target::Relative: n = target.n; break;
    case Target::Nth:
    case Target::FirstCount:
      // "the second light": counted from the car, or from the last turn (the car's road).
      if (target.n <= 0) {
        refuse(where, "there is no zeroth " + noun + ": they are counted from 1");
        return false;
      }
      n = target.n;
      from = origin_step_;
      enumerating_ = true;
      break;
    case Target::Count:
      if (step.action != ir::Action::Straight) {
        refuse(where, "a maneuver happens at one junction, not at several; say 'at the third " + noun + "'");
        return false;
      }
      if (target.n <= 0) {
        refuse(where, "passing zero " + noun + "s says nothing; leave it out or name the junction");
        return false;
      }
      if (target.n > limits_.max_junctions) {
        refuse(where, fmt::format("{} {}s are too many: instructions reach at most {} junctions", target.n, noun,
                                  limits_.max_junctions));
        return false;
      }
      for (int i = 0; i < target.n; ++i) pushFeature(target.feature, 1, ir::Action::Straight, where);
      return true;
    case Target::Same:
    case Target::Landmark: refuse(where, "this anchor cannot be counted as a " + noun); return false;
  }
  if (n > limits_.max_junctions) {
    refuse(where, fmt::format("the {} {} is too far ahead: instructions reach at most {} junctions", ordinalWord(n),
                              noun, limits_.max_junctions));
    return false;
  }
  bool enumerating = enumerating_;
  pushFeature(target.feature, n, step.action, step.range);
  enumerating_ = enumerating;
  steps_.back().counted_from = from;
  steps_.back().exit = step.exit;
  if (step.action == ir::Action::Exit) steps_.back().junction = ir::JunctionKind::Roundabout;
  if (step.junction != ir::JunctionKind::Unknown) steps_.back().junction = step.junction;
  return true;
}

bool Builder::passFeature(const Target& target, SourceRange range) {
  ir::ManeuverStep step;
  step.action = ir::Action::Straight;
  step.range = range;
  if (target.kind == Target::FirstCount) {
    Target nth = target;
    nth.kind = Target::Nth;
    return placeFeature(nth, step, range);
  }
  return placeFeature(target, step, range);
}

void Builder::pushStraight(SourceRange range) {
  ir::ManeuverStep step;
  step.action = ir::Action::Straight;
  step.anchor = ir::AnchorKind::Next;
  step.range = range;
  steps_.push_back(step);
  words_.emplace_back("go straight");
  ++cur_;
}

bool Builder::passTo(int junction, SourceRange range) {
  if (relative_ && !landmark_mode_) {
    refuse(range,
           "after a counted traffic light or T-junction the junctions are not counted from the car; say 'the "
           "next junction' or 'two junctions'");
    return false;
  }
  if (landmark_mode_) {
    refuse(range, "after the " + landmark_ +
                      " the junctions are not counted from the car; say 'the next junction' or 'two junctions'");
    return false;
  }
  if (junction < cur_) {
    refuse(range, fmt::format("junction {} is already behind the car: the previous maneuver ({}) is at junction {}",
                              junction, describeLast(), cur_));
    return false;
  }
  while (cur_ < junction) pushStraight(range);
  return true;
}

Target Builder::counted(const Target& said, bool* shifted) const {
  Target target = said;
  if (shifted) *shifted = false;
  bool ordinal = target.kind == Target::Nth || target.kind == Target::FirstCount;
  if (target.feature != ir::Feature::None || (!ordinal && target.kind != Target::Count)) return target;
  // "The second roundabout" is the second junction that is a roundabout, not junction 2 ("the first
  // roundabout" stays the next junction, a roundabout: the paper's reading of "at the next roundabout").
  if (target.junction == ir::JunctionKind::Roundabout && (target.n >= 2 || target.kind == Target::Count)) {
    target.feature = ir::Feature::Roundabout;
    target.junction = ir::JunctionKind::Unknown;
    return target;
  }
  // After a turn the count starts again on the new road ("turn left, then right at the second
  // junction"), unless the turn was itself counted from the car ("left at the first junction, then
  // right at the third junction").
  if (ordinal && turn_junction_ > 0 && !turn_by_ordinal_ && !landmark_mode_ && !relative_) {
    target.n += turn_junction_;
    if (shifted) *shifted = true;
  } else if (target.kind == Target::Nth && (landmark_mode_ || relative_) && !steps_.empty() &&
             isTurn(steps_.back().action)) {
    // After a landmark or a counted feature the junctions have no number from the car: count from
    // the turn just made.
    target.kind = Target::Relative;
    if (shifted) *shifted = true;
  }
  return target;
}

bool Builder::pass(const Target& said, SourceRange range, bool require_kind) {
  Target target = counted(said);
  if (target.feature != ir::Feature::None) return passFeature(target, range);
  switch (target.kind) {
    case Target::Relative:  // n = 0: "after it", counted from the previous step
      if (target.n > 0 && !relative_ && !checkJunction(cur_ + target.n, range)) return false;
      for (int i = 0; i < target.n; ++i) pushStraight(range);
      return true;
    case Target::Next:
      pushStraight(range);
      if (require_kind) steps_.back().junction = target.junction;
      return true;
    case Target::Count:
      if (target.n <= 0) {
        refuse(range, "passing zero junctions says nothing; leave it out or name the junction");
        return false;
      }
      if (!checkJunction(cur_ + target.n, range)) return false;
      for (int i = 0; i < target.n; ++i) {
        pushStraight(range);
        if (require_kind) steps_.back().junction = target.junction;
      }
      return true;
    case Target::Nth:
    case Target::FirstCount:
      if (!checkJunction(target.n, range)) return false;
      return passTo(target.n, range);
    case Target::Same:
      refuse(range, "'after the same junction' names no junction; say 'at the next junction'");
      return false;
    case Target::Landmark: {
      // Several landmarks are read; each is placed by the scenario (the lowering says what it needs).
      if (!isIdentifier(target.landmark) ||
          !ir::sortAdmits(ir::Sort::Landmark, ir::Term::constant(Symbol::intern(target.landmark)))) {
        refuse(target.range, "'" + target.landmark + "' cannot name a landmark");
        return false;
      }
      if (landmark_mode_ && target.landmark == landmark_ && cur_ == 0) {
        refuse(range, "the car is already at the " + landmark_ + "; say what it does there");
        return false;
      }
      ir::ManeuverStep step;
      step.action = ir::Action::Straight;
      step.anchor = ir::AnchorKind::Landmark;
      step.landmark = target.landmark;
      step.range = range;
      steps_.push_back(step);
      words_.emplace_back("go straight");
      landmark_mode_ = true;
      landmark_ = target.landmark;
      cur_ = 0;
      return true;
    }
  }
  return false;
}

bool Builder::place(const Target& said, ir::ManeuverStep step, SourceRange anchor_range, bool explicit_anchor) {
  bool shifted = false;
  Target target = counted(said, &shifted);
  SourceRange where = explicit_anchor ? anchor_range : step.range;
  if (target.feature != ir::Feature::None) {
    if (step.action == ir::Action::UTurn || step.action == ir::Action::Exit) {
      if (target.feature == ir::Feature::TJunction || target.feature == ir::Feature::TrafficLight) {
        refuse(SourceRange::join(step.range, anchor_range),
               "a U-turn or a numbered exit needs a roundabout, not a " + featureWords(target.feature));
        return false;
      }
    }
    return placeFeature(target, step, where);
  }
  bool turn = isTurn(step.action);
  // The kind of junction the maneuver needs.
  if (target.junction != ir::JunctionKind::Unknown) {
    if (step.action == ir::Action::Exit && target.junction == ir::JunctionKind::Intersection) {
      refuse(SourceRange::join(step.range, anchor_range),
             "an intersection has no numbered exits; only roundabouts do (say 'at the roundabout')");
      return false;
    }
    if (step.action == ir::Action::UTurn && target.junction == ir::JunctionKind::Intersection) {
      refuse(SourceRange::join(step.range, anchor_range),
             "the knowledge base allows U-turns only at roundabouts, never at an intersection");
      return false;
    }
    step.junction = target.junction;
  }
  if (step.action == ir::Action::Exit) step.junction = ir::JunctionKind::Roundabout;
  if (step.action == ir::Action::UTurn) step.junction = ir::JunctionKind::Unknown;  // implied by the handbook
  std::string words = actionWords(step);
  switch (target.kind) {
    case Target::Relative:
      if (target.n <= 0) {
        refuse(where, "there is no zeroth junction: junctions are counted from 1, the next one ahead");
        return false;
      }
      if (!relative_ && !checkJunction(cur_ + target.n, where)) return false;
      for (int i = 1; i < target.n; ++i) pushStraight(anchor_range);
      break;
    case Target::Next:
      if (!relative_ && !checkJunction(cur_ + 1, where)) return false;
      step.anchor = explicit_anchor && !landmark_mode_ && steps_.empty() ? ir::AnchorKind::AtStep : step.anchor;
      break;
    case Target::Nth:
      if (!checkJunction(target.n, where)) return false;
      if (landmark_mode_ || relative_) {
        refuse(where, "after the " + (landmark_mode_ ? landmark_ : std::string("counted junction")) +
                          " the junctions are not counted from the car; say 'at the next junction'");
        return false;
      }
      if (target.n == cur_) {
        refuse(where, fmt::format("two maneuvers at junction {}: {} and '{}'; the car does one maneuver at a junction",
                                  target.n, describeLast(), words));
        return false;
      }
      if (target.n < cur_) {
        refuse(where, fmt::format("junction {} is already behind the car: the previous maneuver ({}) is at junction "
                                  "{}; say 'at the next junction' to count from there",
                                  target.n, describeLast(), cur_));
        return false;
      }
      while (cur_ < target.n - 1) pushStraight(anchor_range);
      step.anchor = ir::AnchorKind::AtStep;
      step.anchor_step = target.n;
      break;
    case Target::Same:
      if (steps_.empty()) {
        refuse(where, "'the same junction' names no junction: no maneuver comes before it");
        return false;
      }
      refuse(SourceRange::join(step.range, anchor_range),
             fmt::format("two maneuvers at the same junction: {} and '{}'; the car does one maneuver at a junction",
                         describeLast(), words));
      return false;
    case Target::Count:
    case Target::FirstCount:
      refuse(where,
             "a maneuver happens at one junction, not at several; say 'after the first two junctions' or "
             "'at the third junction'");
      return false;
    case Target::Landmark:
      if (landmark_mode_) {
        if (target.landmark == landmark_ && cur_ == 0) {
          refuse(where, fmt::format("two maneuvers at the {}: {} and '{}'; the car does one maneuver at a junction",
                                    landmark_, describeLast(), words));
          return false;
        }
      }
      if (!isIdentifier(target.landmark) ||
          !ir::sortAdmits(ir::Sort::Landmark, ir::Term::constant(Symbol::intern(target.landmark)))) {
        refuse(target.range, "'" + target.landmark + "' cannot name a landmark");
        return false;
      }
      step.anchor = ir::AnchorKind::Landmark;
      step.landmark = target.landmark;
      steps_.push_back(step);
      words_.push_back(words);
      landmark_mode_ = true;
      landmark_ = target.landmark;
      cur_ = 0;
      return true;
  }
  steps_.push_back(step);
  words_.push_back(words);
  ++cur_;
  if (turn) {
    origin_step_ = static_cast<int>(steps_.size());
    enumerating_ = false;
    turn_junction_ = cur_;
    // Counted from the car: an ordinal ("at the first junction"), or a list of junctions one after
    // another ("right at the corner, left at the next corner": the third corner is junction 3).
    turn_by_ordinal_ = (target.kind == Target::Nth && !shifted) ||
                       (explicit_anchor && target.kind == Target::Next && explicit_chain_ > 0);
  }
  explicit_chain_ = explicit_anchor && (target.kind == Target::Next || (target.kind == Target::Nth && !shifted))
                        ? explicit_chain_ + 1
                        : 0;
  return true;
}

bool Builder::add(const Phrase& p, const std::vector<Anchor>& anchors) {
  if (failed_) return false;
  if (stopped_) {
    refuse(p.clause_range, "nothing can follow 'stop': the car has stopped");
    return false;
  }
  if (p.action == ir::Action::Exit) {
    int exit = p.exit.value_or(0);
    if (exit == 0) {
      refuse(p.exit_range, "there is no zeroth exit: roundabout exits are counted from 1");
      return false;
    }
    if (exit > 4) {
      refuse(p.exit_range, fmt::format("the roundabouts of the knowledge base have four exits; there is no exit {}",
                                       exit >= kNumberCap ? std::string("a million or more") : std::to_string(exit)));
      return false;
    }
  }
  std::vector<Anchor> all = anchors;
  if (pending_) {  // "head to the corner and make a right": the maneuver is where the car was sent
    bool named = std::any_of(all.begin(), all.end(), [](const Anchor& a) { return a.relation == Anchor::At; });
    if (named && !p.stop) {
      refuse(SourceRange::join(pending_->range, p.clause_range),
             "the maneuver is placed twice: where the car was sent and where this clause says; name one of them");
      return false;
    }
    if (!named) all.insert(all.begin(), *pending_);
    pending_.reset();
  }
  return addPlaced(p, all);
}

bool Builder::addPlaced(const Phrase& p, const std::vector<Anchor>& anchors) {
  const Anchor* at = nullptr;
  for (const Anchor& a : anchors) {
    if (a.relation == Anchor::After) {
      if (!pass(a.target, a.range, a.at_each)) return false;
    } else if (at) {
      refuse(SourceRange::join(at->range, a.range), "one maneuver is placed at two junctions; name one of them");
      return false;
    } else {
      at = &a;
    }
  }
  if (p.skip) {
    if (at) {
      if (!pass(at->target, at->range)) return false;
    } else if (anchors.empty()) {
      pass(Target{}, p.range);  // "skip": the next junction
    }
    return !failed_;
  }
  if (p.counted > 0) {  // "take the second left"
    if (at) {
      refuse(SourceRange::join(p.counted_range, at->range), "the junction is named twice; say one of them");
      return false;
    }
    if (!checkJunction(cur_ + p.counted, p.counted_range)) return false;
    for (int i = 1; i < p.counted; ++i) pushStraight(p.counted_range);
  }
  ir::ManeuverStep step;
  step.action = p.action;
  step.exit = p.exit;
  step.range = p.clause_range;
  if (!anchors.empty() && anchors.back().relation == Anchor::After && !at) {
    step.anchor = ir::AnchorKind::After;
    if (!landmark_mode_) step.anchor_step = cur_;
  }
  if (p.blocks > 0) {  // "go two blocks": one junction passed, the next maneuver at the second
    if (at) {
      refuse(SourceRange::join(p.range, at->range), "the blocks and the junction are both named; say one of them");
      return false;
    }
    for (int i = 1; i < p.blocks; ++i) pushStraight(p.range);
    if (!relative_ && !checkJunction(cur_ + 1, p.range)) return false;
    Anchor next;
    next.range = p.range;
    pending_ = next;
    return true;
  }
  if (p.stop) {
    stopped_ = true;
    stop_.said = true;
    stop_.range = p.clause_range;
    stop_.landmark = p.stop_landmark;
    if (!at) return true;
    // "stop in front of the pharmacy", after a maneuver: the destination, not a junction.
    if (at->target.kind == Target::Landmark && !steps_.empty()) {
      stop_.landmark = at->target.landmark;
      return true;
    }
    // "stop at the next roundabout": the car reaches it (of that kind, at that landmark), does nothing there.
    step.action = ir::Action::Any;
    if (at->target.feature != ir::Feature::None) return placeFeature(at->target, step, at->range);
    if (at->target.kind == Target::Relative) {  // "stop at the second junction after that"
      for (int i = 1; i < at->target.n; ++i) pushStraight(at->range);
      return true;
    }
    if (at->target.kind == Target::Landmark || at->target.junction != ir::JunctionKind::Unknown)
      return place(at->target, step, at->range, true);
    if (at->target.kind == Target::Nth) {
      Target target = counted(at->target);
      if (target.feature != ir::Feature::None) return placeFeature(target, step, at->range);
      if (!checkJunction(target.n, at->range)) return false;
      return passTo(target.n - 1, at->range);
    }
    return true;
  }
  if (p.count_range.valid() && p.count <= 0) {
    refuse(p.count_range, "going straight for zero junctions says nothing; leave it out or name the junction");
    return false;
  }
  if (p.count > 0) {
    if (p.action != ir::Action::Straight) {
      refuse(SourceRange::join(p.range, p.count_range),
             "'for N junctions' goes with going straight; a turn happens at one junction");
      return false;
    }
    if (at) {
      refuse(SourceRange::join(at->range, p.count_range), "the junctions are named twice; say one of them");
      return false;
    }
    if (!checkJunction(cur_ + p.count, p.count_range)) return false;
    for (int i = 0; i < p.count; ++i) pushStraight(p.clause_range);
    return true;
  }
  bool placed = at ? place(at->target, step, at->range, true) : place(Target{}, step, p.range, false);
  for (int i = 1; placed && i < p.repeat; ++i) {  // "turn left twice"
    Target again;
    again.feature = at ? at->target.feature : ir::Feature::None;
    placed = place(again, step, p.range, false);
  }
  return placed;
}

std::optional<ir::ManeuverSequence> Builder::finish(SourceRange whole) {
  if (failed_) return std::nullopt;
  if (pending_) {
    refuse(pending_->range,
           "the instruction says where to go but not what to do there; add the maneuver ('and "
           "turn left') or 'and stop'");
    return std::nullopt;
  }
  if (steps_.empty()) {
    refuse(whole, "the instruction asks for no maneuver at any junction: there is nothing to plan");
    return std::nullopt;
  }
  ir::ManeuverSequence sequence;
  sequence.steps = std::move(steps_);
  sequence.sightings = std::move(sightings_);
  sequence.stop = stop_;
  sequence.range = whole;
  return sequence;
}

}  // namespace instruction

}  // namespace humanav::frontend
