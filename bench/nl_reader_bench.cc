// Google Benchmark for the instruction reader alone (frontend/nl/; no process start, no solver):
// the time per instruction over the directions corpus (tests/data/directions.tsv, 282 directions as
// people give them) and over the phrasing table (tests/data/instructions.tsv, 149 phrasings that the
// compiler before the reader also read), each instruction read once per iteration.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "frontend/nl/Instruction.h"

namespace {

std::vector<std::string> firstColumn(const char* name) {
  std::ifstream in(std::filesystem::path(HUMANAV_SOURCE_DIR) / "tests" / "data" / name);
  std::vector<std::string> out;
  std::string line;
  while (std::getline(in, line))
    if (!line.empty() && line[0] != '#') out.push_back(line.substr(0, line.find('\t')));
  return out;
}

void readAll(benchmark::State& state, const std::vector<std::string>& texts) {
  std::size_t read = 0;
  for (auto _ : state) {
    for (const std::string& text : texts) {
      humanav::SourceManager sources;
      humanav::DiagnosticEngine diagnostics(sources);
      humanav::FileId file = sources.addBuffer("<instruction>", text);
      humanav::frontend::ReadingReport report;
      auto sequence = humanav::frontend::readInstruction(file, sources, diagnostics, report);
      read += sequence.has_value();
      benchmark::DoNotOptimize(sequence);
    }
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * texts.size()));
  state.counters["read"] = static_cast<double>(read) / static_cast<double>(state.iterations());
}

void BM_ReadDirectionsCorpus(benchmark::State& state) {
  static const auto texts = firstColumn("directions.tsv");
  readAll(state, texts);
}
BENCHMARK(BM_ReadDirectionsCorpus)->Unit(benchmark::kMicrosecond);

void BM_ReadPhrasingTable(benchmark::State& state) {
  static const auto texts = firstColumn("instructions.tsv");
  readAll(state, texts);
}
BENCHMARK(BM_ReadPhrasingTable)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
