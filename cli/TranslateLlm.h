// `humanav translate TEXT --llm URL --model NAME`: the LLM path of translate (llm/RepairLoop.h).
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>

#include "cli/Args.h"
#include "cli/Command.h"
#include "ir/Dialect.h"
#include "ir/Maneuver.h"

namespace humanav::cli {

// Declares --llm, --model, --rounds, --transcript, --replay, --expect, --connect-timeout and
// --request-timeout on translate's parser.
void addLlmFlags(ArgParser& args);
// Declares the client's flags that translate and eval share: --rounds, --transcript, --replay,
// --connect-timeout, --request-timeout and --llm-allow-plaintext-key.
void addLlmClientFlags(ArgParser& args, const std::string& transcript_help, const std::string& replay_help);
struct LlmClientFlags {
  int rounds = 3;
  double connect_timeout_seconds = 10;
  double request_timeout_seconds = 120;
  bool allow_plaintext_key = false;  // --llm-allow-plaintext-key
};
// Reads them back; nullopt after a usage error on `err` (a bad number, --transcript equal to
// --replay or a directory).
std::optional<LlmClientFlags> readLlmClientFlags(const ArgParser& args, std::ostream& err);
// The usage error for a key that llm::apiKeyFromEnvironment refuses.
std::string apiKeyRefused();
// Why the key in the environment must not go to --llm URL (http:// to a host that is not loopback,
// without --llm-allow-plaintext-key), or "" when it may (or there is no key, or --replay sends none).
std::string plaintextKeyRefusal(const ArgParser& args);

// True when the LLM path was asked for (--llm or --replay).
bool wantsLlm(const ArgParser& args);
// A usage error for an LLM flag given without --llm/--replay, or "" when there is none.
std::string llmFlagsMisused(const ArgParser& args);

// Runs the LLM path once the flags are parsed (after startSupervisedWork).
int runTranslateLlm(const ArgParser& args, CommandContext& context);

// The "steps" array of translate's JSON result.
nlohmann::ordered_json stepsToJson(const ir::ManeuverSequence& sequence);

// The fields every translate result starts with, built-in or LLM, in this order: "instruction",
// "maneuvers" (`sequence` in --expect notation), "steps", "dialect", "constraints", "source",
// "verdict".
nlohmann::ordered_json translateResult(const std::string& instruction, const ir::ManeuverSequence& sequence,
                                       Dialect target, nlohmann::ordered_json constraints, const std::string& source,
                                       nlohmann::ordered_json verdict);

// Writes translate's output to -o OUT, or to standard output: kExitOk, or kExitUsage after saying
// that OUT cannot be written.
int writeTranslateOutput(const ArgParser& args, CommandContext& context, const std::string& out);

}  // namespace humanav::cli
