// libFuzzer target: any bytes as a scenario, read as JSON lines and as ASP facts. Nothing may
// crash, hang or trip a sanitizer, and every fact the reader accepts must be one well-formed
// ground atom of a knowledge-base input (no injected statement can ride along).
#include <cstddef>
#include <cstdint>
#include <string>

#include "FactCheck.h"
#include "kb/Scenario.h"
#include "kb/Schema.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  for (auto format : {humanav::kb::ScenarioFormat::JsonLines, humanav::kb::ScenarioFormat::Asp}) {
    humanav::SourceManager sources;
    humanav::DiagnosticEngine diagnostics(sources);
    humanav::FileId file = sources.addBuffer("fuzz.jsonl", text, humanav::Origin::Scenario);
    humanav::kb::ScenarioOptions options;
    options.format = format;
    options.horizon = 4;
    humanav::kb::Scenario scenario = humanav::kb::loadScenario(file, sources, diagnostics, options);
    for (const auto& fact : scenario.facts) {
      std::string atom = fact.text();
      humanav::fuzz::require(humanav::fuzz::isGroundAtom(atom));
      const auto& a = fact.atom();
      const auto* signature = humanav::kb::Schema::builtin().lookup(a.predicate.str(), a.arity());
      humanav::fuzz::require(signature && signature->role == humanav::ir::PredicateRole::Input);
    }
    diagnostics.finish();
  }
  return 0;
}
