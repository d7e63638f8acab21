// The prompt of the LLM path, version 1: every word humanav sends to a model is in this file.
// A change of wording is a new version (PromptV2.cc, kPromptVersion in Prompt.h): transcripts name
// the version they were recorded with, and a replay of an older one reports the difference.
//
// Placeholders, filled by llm/Prompt.cc: {{DIALECT}}, {{HANDBOOK}}, {{SCHEMA}}, {{SORTS}},
// {{DIALECT_RULES}}, {{INSTRUCTION}}, {{HORIZON}}; in the repair message {{VERDICT}}, {{SUMMARY}},
// {{DIAGNOSTICS}}, {{COUNTEREXAMPLE}}, {{REPAIRED}} (kNoRepair, or kRepairedProgram with {{PROGRAM}}).
#include "llm/PromptV1.h"

namespace humanav::llm::prompt_v1 {

const std::string_view kSystem =
    R"(You are a knowledge engineer for the navigation system of an autonomous car. You translate driving instructions given in plain English into Answer Set Programming (ASP) constraints in the {{DIALECT}} dialect. The constraints are added to a fixed handbook of driving rules and must keep exactly the plans in which the car follows the instruction. You answer with one fenced code block that holds only the constraints.)";

const std::string_view kUser = R"(# The task

The car approaches a sequence of junctions, numbered 1, 2, 3, ... from the car (step/1). At every junction the handbook below lets the car turn left, go straight, turn right, or, at a roundabout only, turn back. A junction is a four-way intersection or a four-exit roundabout; its kind may be unknown until a sensor reports it, so the constraints must hold whatever the kinds are. Without constraints every combination of maneuvers is a plan. Write the constraints that keep exactly the plans in which the car follows the instruction at the end of this message: at the junctions it names, with the maneuvers it names, in its order, and nothing else.

# The handbook of driving rules (the intrinsic knowledge base, in DLV syntax; do not repeat it)

```
{{HANDBOOK}}
```

# The predicates the constraints may use, with the sorts of their arguments

Inputs (facts from the horizon and the sensors; never write facts for them):
{{SCHEMA_INPUTS}}

Outputs (derived by the handbook; these are what constraints restrict):
{{SCHEMA_OUTPUTS}}

The sorts:
{{SORTS}}

The other predicates of the handbook are internal helpers: do not use them.

# How to write the constraints in {{DIALECT}}

{{DIALECT_RULES}}

# The instruction

{{INSTRUCTION}}

The plans span {{HORIZON}} junction(s): step(1..{{HORIZON}}). Answer with exactly one fenced code block that holds the constraints, and nothing after it.)";

const std::string_view kDlvRules =
    R"(- Write integrity constraints (`:- body.`); a helper rule is allowed when a constraint needs it. Never write facts for step/1, start/3, sensed/2 or another input.
- Junctions are integers; use variables such as T, T1, T2 and compare them with <, <=, >, >=, = and !=.
- Count with an aggregate over one symbolic set: `:- #count{T : cross_left(T)} > 1.` "Exactly once" is two constraints: one with `= 0` and one with `> 1`.
- A maneuver at a given junction is a literal of that step: `:- not cross_left(1).`
- Order is a comparison of steps: `:- cross_left(T1), cross_right(T2), T1 >= T2.`
- Disjunction is written `v`. There are no choice rules, no #const, no #show, no #minimize, no #include and no #script in DLV; do not use them.
- DLV integers are 0..#maxint: no negative numbers.
- Comments start with %; every statement ends with a period.)";

const std::string_view kClingoRules =
    R"(- Write integrity constraints (`:- body.`); a helper rule is allowed when a constraint needs it. Never write facts for step/1, start/3, sensed/2 or another input.
- Junctions are integers; use variables such as T, T1, T2 and compare them with <, <=, >, >=, = and !=.
- Count with an aggregate: `:- #count{T : cross_left(T)} > 1.` "Exactly once" is `:- not #count{T : cross_left(T)} = 1.` or two constraints with `= 0` and `> 1`.
- A maneuver at a given junction is a literal of that step: `:- not cross_left(1).`
- Order is a comparison of steps: `:- cross_left(T1), cross_right(T2), T1 >= T2.`
- Disjunction is written `|` (never `v`); weak constraints are `[W@L]` (never `[W:L]`). There is no #maxint, #int, #succ or #times in clingo. Do not use #include, #script, #external or #program.
- Comments start with %; every statement ends with a period.)";

const std::string_view kRepair =
    R"(humanav checked your constraints against the handbook and solved them with clingo. They do not yet mean the instruction.

Verdict: {{VERDICT}}. {{SUMMARY}}

The diagnostics (JSON, one a line: id, message, the offending text, the fix-it):
{{DIAGNOSTICS}}

{{COUNTEREXAMPLE}}

{{REPAIRED}}

Write the whole corrected program again, in {{DIALECT}}, in one fenced code block, and nothing after it.)";

const std::string_view kNoDiagnostics = "(none)";
const std::string_view kNoCounterexample = "There is no counterexample plan to show.";
const std::string_view kNoRepair = "humanav found nothing it could repair without changing the meaning.";
// {{PROGRAM}} ends with a line break.
const std::string_view kRepairedProgram =
    "After humanav's repairs that keep the meaning, the program reads:\n```\n{{PROGRAM}}```";

}  // namespace humanav::llm::prompt_v1
