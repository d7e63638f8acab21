#include "cli/TranslateLlm.h"

#ifdef HUMANAV_HAVE_PLANNER
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <ostream>

#include "cli/InstructionInput.h"
#include "cli/OutputFile.h"
#include "cli/Session.h"
#include "cli/Supervisor.h"
#include "frontend/nl/Instruction.h"
#include "ir/ProgramText.h"
#include "ir/Split.h"
#include "llm/Ask.h"
#include "llm/ChatClient.h"
#include "llm/Prompt.h"
#include "llm/RepairLoop.h"
#include "llm/Transcript.h"
#include "planner/Plan.h"

namespace humanav::cli {
namespace {

using Json = nlohmann::ordered_json;

const char* const kLlmOnlyFlags[] = {"--model",
                                     "--rounds",
                                     "--transcript",
                                     "--expect",
                                     "--connect-timeout",
                                     "--request-timeout",
                                     "--llm-allow-plaintext-key"};

std::optional<double> positiveSeconds(const std::string& text) {
  char* end = nullptr;
  double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !(value > 0) || value > 86400) return std::nullopt;
  return value;
}

// The instruction as the model should read it: a file's lines without its '%' comments.
std::string instructionText(std::string_view text) {
  std::string out;
  for (std::string_view line : ir::split(text, '\n')) {
    std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string_view::npos || line[first] == '%') continue;
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t')) line.remove_suffix(1);
    out += (out.empty() ? "" : "\n") + std::string(line.substr(first));
  }
  return out;
}

}  // namespace

Json stepsToJson(const ir::ManeuverSequence& sequence) {
  Json steps = Json::array();
  for (std::size_t i = 0; i < sequence.steps.size(); ++i) {
    const ir::ManeuverStep& step = sequence.steps[i];
    Json j;
    auto junction = frontend::stepJunction(sequence, i);
    j["step"] = junction ? Json(*junction) : Json(nullptr);
    j["maneuver"] = std::string(ir::actionName(step.action));
    if (step.action == ir::Action::Exit && step.exit) j["exit"] = *step.exit;
    if (step.junction != ir::JunctionKind::Unknown) j["junction"] = std::string(ir::junctionKindName(step.junction));
    if (!step.landmark.empty()) j["landmark"] = step.landmark;
    steps.push_back(std::move(j));
  }
  return steps;
}

Json translateResult(const std::string& instruction, const ir::ManeuverSequence& sequence, Dialect target,
                     Json constraints, const std::string& source, Json verdict) {
  Json j;
  j["instruction"] = instruction;
  j["maneuvers"] = ir::formatManeuverSequence(sequence);
  j["steps"] = stepsToJson(sequence);
  j["dialect"] = llm::targetName(target);
  j["constraints"] = std::move(constraints);
  j["source"] = source;
  j["verdict"] = std::move(verdict);
  return j;
}

int writeTranslateOutput(const ArgParser& args, CommandContext& context, const std::string& out) {
  if (!args.has("-o")) {
    context.out << out;
    return kExitOk;
  }
  // As every command's -o: all of the new text or the old file, never half of either.
  if (auto failed = writeFileAtomically(args.value("-o"), out)) {
    context.err << "humanav translate: " << *failed << "\n";
    return kExitUsage;
  }
  return kExitOk;
}

void addLlmFlags(ArgParser& args) {
  args.option("--llm", "URL", "ask the model at this OpenAI-compatible base URL (https://.../v1) instead");
  args.option("--model", "NAME", "the model to ask (with --llm or --replay)");
  addLlmClientFlags(args, "write every request and reply to FILE (JSON lines; never the key)",
                    "answer the requests from a transcript instead of the network");
  args.option("--expect", "STEPS", "the intended maneuvers (default: the built-in compiler's reading)");
}

void addLlmClientFlags(ArgParser& args, const std::string& transcript_help, const std::string& replay_help) {
  args.option("--rounds", "N", "rounds of the repair loop, 1 to 20", "3");
  args.option("--transcript", "FILE", transcript_help);
  args.option("--replay", "FILE", replay_help);
  args.option("--connect-timeout", "SECONDS", "wait this long for a connection to the model's server", "10");
  args.option("--request-timeout", "SECONDS", "wait this long for one reply (including its download)", "120");
  args.flag("--llm-allow-plaintext-key",
            "send the API key over plain http:// to a host that is not loopback (anyone on the network can read it)");
}

std::optional<LlmClientFlags> readLlmClientFlags(const ArgParser& args, std::ostream& err) {
  LlmClientFlags flags;
  {
    const std::string text = args.value("--rounds");
    char* end = nullptr;
    long value = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || end != text.c_str() + text.size() || value < 1 || value > llm::kMaxRounds) {
      args.usageError(err, "--rounds needs a number from 1 to 20, got '" + text + "'");
      return std::nullopt;
    }
    flags.rounds = static_cast<int>(value);
  }
  auto connect_timeout = positiveSeconds(args.value("--connect-timeout"));
  auto request_timeout = positiveSeconds(args.value("--request-timeout"));
  for (const auto& [flag, seconds] :
       {std::pair{"--connect-timeout", &connect_timeout}, std::pair{"--request-timeout", &request_timeout}}) {
    if (seconds->has_value()) continue;
    args.usageError(
        err, std::string(flag) + " needs seconds above 0 and at most 86400 (a day), got '" + args.value(flag) + "'");
    return std::nullopt;
  }
  flags.connect_timeout_seconds = *connect_timeout;
  flags.request_timeout_seconds = *request_timeout;
  flags.allow_plaintext_key = args.has("--llm-allow-plaintext-key");
  std::error_code ec;
  if (args.has("--transcript") && args.has("--replay") &&
      std::filesystem::weakly_canonical(args.value("--transcript"), ec) ==
          std::filesystem::weakly_canonical(args.value("--replay"), ec)) {
    args.usageError(err, "--transcript and --replay name the same file (it would be overwritten)");
    return std::nullopt;
  }
  if (args.has("--transcript") && std::filesystem::is_directory(args.value("--transcript"), ec)) {
    args.usageError(err, "--transcript '" + args.value("--transcript") + "' is a directory");
    return std::nullopt;
  }
  return flags;
}

std::string apiKeyRefused() {
  return std::string(llm::kApiKeyVariable) +
         " holds a space or a control character (a line break?); the key is not sent and not shown";
}

std::string plaintextKeyRefusal(const ArgParser& args) {
  if (!args.has("--llm") || args.has("--replay") || args.has("--llm-allow-plaintext-key")) return "";
  auto key = llm::apiKeyFromEnvironment();
  if (!key || key->empty()) return "";  // no key to leak (a refused key is reported on its own)
  return llm::plaintextKeyProblem(args.value("--llm"));
}

bool wantsLlm(const ArgParser& args) { return args.has("--llm") || args.has("--replay"); }

std::string llmFlagsMisused(const ArgParser& args) {
  if (wantsLlm(args)) return "";
  for (const char* flag : kLlmOnlyFlags)
    if (args.has(flag)) return std::string(flag) + " needs --llm URL (or --replay FILE)";
  return "";
}

int runTranslateLlm(const ArgParser& args, CommandContext& context) {
  if (!args.has("--model")) return args.usageError(context.err, "--llm needs --model NAME (the model to ask)");
  // What the LLM path does not do is refused rather than ignored.
  if (args.has("--traffic") && args.value("--traffic") != "right")
    return args.usageError(context.err,
                           "--traffic left is not supported with --llm (the replies are verified for "
                           "right-hand traffic only)");
  if (args.has("--allow-scripts") || args.has("--include-path"))
    return args.usageError(context.err,
                           "--allow-scripts and --include-path are refused with --llm: a model's reply "
                           "is untrusted, its #script and #include are never run or read");
  if (args.values("--scenario").size() > 1)
    return args.usageError(context.err, "--llm takes one --scenario FILE (the facts the verification assumes)");
  if (args.has("--from"))
    return args.usageError(context.err,
                           "--from does not apply to --llm: the dialect of a reply is inferred, and "
                           "--to says which one is asked for");
  auto client_flags = readLlmClientFlags(args, context.err);
  if (!client_flags) return kExitUsage;
  const int rounds = client_flags->rounds;

  auto input = readInputFlags(args, context.err);
  if (!input) return kExitUsage;
  Session session(context, *input);
  auto fail = [&](int code) {
    session.finish();
    return code;
  };

  if (args.has("--llm"))
    if (std::string why = llm::checkBaseUrl(args.value("--llm")); !why.empty()) {
      session.diagnostics()
          .report(DiagId::LlmBadUrl, {},
                  "--llm '" + ir::programtext::displayValue(llm::redactUrl(args.value("--llm"))) +
                      "' is not usable: " + why)
          .note("give the API's base URL, e.g. https://api.openai.com/v1 or http://127.0.0.1:11434/v1 (Ollama)");
      return fail(kExitUsage);
    }
  if (std::string why = plaintextKeyRefusal(args); !why.empty()) {
    llm::reportPlaintextKey(session.diagnostics(), args.value("--llm"), why);
    return fail(kExitUsage);
  }

  // The instruction, and the sequence the model's constraints must mean.
  const bool from_file = args.has("--file");
  const std::string given = from_file ? args.value("--file") : args.positional().front();
  std::optional<FileId> instruction_file;
  if (from_file || given == "-")
    instruction_file = session.read(given);
  else
    instruction_file = session.sources().addBuffer("<instruction>", given);
  if (!instruction_file) return fail(kExitUsage);
  std::string instruction = instructionText(session.sources().text(*instruction_file));
  if (instruction.empty()) {
    session.diagnostics().report(DiagId::InstructionSyntax, {*instruction_file, 0, 0}, "the instruction is empty");
    return fail(kExitErrors);
  }
  std::optional<ir::ManeuverSequence> expected;
  std::string error;
  if (args.has("--expect")) {
    expected = ir::parseManeuverList(args.value("--expect"), &error);
    if (!expected) {
      session.finish();
      return args.usageError(context.err, "--expect: " + error);
    }
  } else {
    auto compiled = frontend::compileInstruction(*instruction_file, session.sources(), session.diagnostics());
    if (!compiled) {
      session.diagnostics()
          .report(DiagId::InstructionSyntax, {*instruction_file, 0, 0},
                  "the built-in compiler cannot read the instruction, so the model's constraints cannot be verified")
          .note("give the intended maneuvers with --expect STEPS (e.g. --expect left,straight,right)");
      return fail(kExitErrors);
    }
    expected = placeInstruction(*compiled, args.values("--scenario"), &error);
    if (!expected) {
      session.finish();
      return args.usageError(context.err, "the instruction: " + error);
    }
  }
  const Dialect target = args.value("--to") == "clingo" ? Dialect::Clingo : Dialect::Dlv;
  const std::string expected_text = ir::formatManeuverSequence(*expected);

  // The scenario facts the verification assumes (landmarks), as one text for the assessment.
  std::string scenario;
  for (const auto& path : args.values("--scenario")) {
    auto file = session.read(path, Origin::Scenario);
    if (!file) return fail(kExitUsage);
    scenario += std::string(session.sources().text(*file)) + "\n";
  }

  // Where the replies come from: the network, or a transcript.
  llm::CurlTransport network;
  std::optional<llm::ReplayTransport> replay;
  if (args.has("--replay")) {
    auto file = session.read(args.value("--replay"));
    if (!file) return fail(kExitUsage);
    replay = llm::ReplayTransport::load(*file, session.sources(), session.diagnostics());
    if (!replay) return fail(kExitErrors);
  }
  // A replay sends no key; the environment's is still redacted from what a recorded body echoes.
  std::optional<std::string> key =
      replay ? std::optional<std::string>(llm::apiKeyFromEnvironment().value_or("")) : llm::apiKeyFromEnvironment();
  if (!key) {
    session.finish();
    return args.usageError(context.err, apiKeyRefused());
  }
  llm::AskSettings settings;
  if (args.has("--llm")) settings.base_url = args.value("--llm");
  settings.model = args.value("--model");
  settings.connect_timeout_seconds = client_flags->connect_timeout_seconds;
  settings.request_timeout_seconds = client_flags->request_timeout_seconds;
  settings.allow_plaintext_key = client_flags->allow_plaintext_key;
  llm::ClientOptions client_options =
      llm::askClientOptions(settings, std::move(*key), replay ? &replay->session() : nullptr);
  llm::Question question;
  question.instruction = instruction;
  question.expected = *expected;
  question.target = target;
  question.rounds = rounds;
  question.scenario = scenario;

  std::ofstream transcript_file;
  std::optional<llm::TranscriptWriter> transcript;
  if (args.has("--transcript")) {
    transcript_file.open(args.value("--transcript"), std::ios::binary | std::ios::trunc);
    if (!transcript_file) {
      session.diagnostics().report(DiagId::IoError, {},
                                   "cannot write the transcript '" + args.value("--transcript") + "'");
      return fail(kExitUsage);
    }
    transcript.emplace(transcript_file,
                       client_options.api_key.empty() ? client_options.redact_key : client_options.api_key);
  }
  llm::ChatClient client(client_options, replay ? static_cast<llm::Transport&>(*replay) : network,
                         transcript ? &*transcript : nullptr);
  const std::string shown_url = llm::redactUrl(client_options.base_url);
  if (transcript) transcript->session(llm::sessionFields(HUMANAV_VERSION, client_options, question));

  llm::LoopOptions loop = llm::questionLoopOptions(question);
  loop.before_request = [](int) { reportIdle(); };
  loop.after_reply = [](int round) {
    restartTimeLimit("checking and verifying the reply of round " + std::to_string(round));
  };
  // Each reply is checked in a process of its own: a reply that crashes libclingo, grounds without
  // end or needs more memory than --memory-limit costs its round (not-verified), not the run.
  loop.assess_round = [&](const std::string& reply, int round, const llm::AssessOptions& assess) {
    const std::string during = "checking and verifying the reply of round " + std::to_string(round);
    ContainedResult contained = runContained(
        [&] {
          return llm::roundOutcomeToJson(llm::assessRound(reply, round, *expected, assess))
              .dump(-1, ' ', false, Json::error_handler_t::replace);
        },
        during);
    if (contained.value) {
      if (auto outcome = llm::roundOutcomeFromJson(Json::parse(*contained.value, nullptr, false))) return *outcome;
      contained.failure = {ContainedFailure::Kind::Failed, during + " gave no readable result"};
    }
    const ContainedFailure& failure = contained.failure;
    const DiagId id = failure.kind == ContainedFailure::Kind::TimedOut      ? DiagId::SolverTimeout
                      : failure.kind == ContainedFailure::Kind::OutOfMemory ? DiagId::LimitExceeded
                                                                            : DiagId::SolverCrashed;
    Diagnostic& d = session.diagnostics().report(
        id, {}, failure.message + "; round " + std::to_string(round) + " is not-verified and the model is told");
    d.severity = Severity::Warning;
    if (failure.kind == ContainedFailure::Kind::Crashed)
      d.note("this is a bug in libclingo 5.4.1 that humanav contains; --transcript FILE keeps the reply");
    else if (failure.kind == ContainedFailure::Kind::TimedOut)
      d.note("raise it with --time-limit SECONDS (it covers the checking of each round), or 0 for none");
    else if (failure.kind == ContainedFailure::Kind::OutOfMemory)
      d.note("raise it with --memory-limit MiB, or 0 for none");
    return llm::unassessedRound(failure.message, target);
  };
  llm::LoopResult result =
      llm::runRepairLoop(client, llm::questionMessages(question), *expected, loop, session.diagnostics());

  Json j = translateResult(instruction, *expected, target, result.correct ? Json(result.constraints) : Json(nullptr),
                           "llm", result.verdict);
  j["expected_from"] = args.has("--expect") ? "expect" : "instruction";
  j["model"] = client_options.model;
  j["url"] = args.has("--llm") ? Json(shown_url) : Json(nullptr);
  j["prompt"] = std::string(llm::kPromptVersion);
  j["replayed"] = replay.has_value();
  j["succeeded_round"] = result.correct ? Json(result.succeeded_round) : Json(nullptr);
  j["reason"] = result.reason.empty() ? Json(nullptr) : Json(result.reason);
  j["rounds"] = llm::roundsToJson(result);
  if (transcript) {
    Json summary;
    for (const char* key : {"verdict", "succeeded_round", "reason", "constraints"}) summary[key] = j[key];
    transcript->result(summary);
  }
  OutputSection output;
  session.finish();

  std::string out;
  if (args.value("--format") == "json") {
    out = planner::dumpJson(j) + "\n";
  } else {
    out = "% humanav translate (llm: " + ir::programtext::displayValue(client_options.model) + ", prompt " +
          std::string(llm::kPromptVersion) + (replay ? ", replayed" : "") + "): " + expected_text + "\n";
    for (const auto& round : result.rounds) out += "% " + llm::roundToText(round) + "\n";
    if (result.correct) {
      out += "% verified: correct (round " + std::to_string(result.succeeded_round) + ")\n" + result.constraints;
      if (!out.empty() && out.back() != '\n') out += '\n';
    } else {
      out += "% not correct: " + (result.reason.empty() ? result.verdict : result.reason) + "\n";
    }
  }
  if (int written = writeTranslateOutput(args, context, out); written != kExitOk) return written;
  if (transcript_file.is_open() && !transcript_file) {
    context.err << "humanav translate: the transcript '" << args.value("--transcript") << "' could not be written\n";
    return kExitUsage;
  }
  return result.correct ? kExitOk : kExitErrors;
}

}  // namespace humanav::cli
#endif  // HUMANAV_HAVE_PLANNER
