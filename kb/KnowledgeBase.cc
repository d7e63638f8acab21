#include "kb/KnowledgeBase.h"

#include "frontend/Parser.h"
#include "ir/InputFile.h"

namespace humanav::kb {
namespace {

std::optional<ir::Program> parseDlv(FileId file, SourceManager& sources, DiagnosticEngine& diagnostics,
                                    Dialect dialect) {
  frontend::ParseOptions options;
  options.dialect = dialect;
  frontend::ParseSummary summary;
  ir::Program program = frontend::parseProgram(file, sources, diagnostics, options, &summary);
  if (!summary.ok) return std::nullopt;
  return program;
}

}  // namespace

std::optional<FileId> addHandbookBuffer(SourceManager& sources, DiagnosticEngine& diagnostics,
                                        const std::string& kb_file) {
  if (kb_file.empty())
    return sources.addBuffer(std::string(kHandbookName), std::string(handbookText()), Origin::KnowledgeBase);
  ReadResult read = readInputFile(kb_file, "the knowledge base");
  if (!read.ok()) {
    diagnostics.report(read.status == ReadStatus::TooLarge ? DiagId::LimitExceeded : DiagId::IoError, {}, read.message);
    return std::nullopt;
  }
  return sources.addBuffer(kb_file, std::move(read.text), Origin::KnowledgeBase);
}

std::optional<ir::Program> loadHandbook(SourceManager& sources, DiagnosticEngine& diagnostics,
                                        const std::string& kb_file, Dialect dialect) {
  std::optional<FileId> file = addHandbookBuffer(sources, diagnostics, kb_file);
  if (!file) return std::nullopt;
  return parseDlv(*file, sources, diagnostics, dialect);
}

std::optional<ir::Program> loadHandbookBuffer(FileId file, SourceManager& sources, DiagnosticEngine& diagnostics,
                                              Dialect dialect) {
  return parseDlv(file, sources, diagnostics, dialect);
}

std::optional<ir::Program> horizonFacts(int steps, SourceManager& sources, DiagnosticEngine& diagnostics,
                                        bool with_start) {
  FileId file = sources.addBuffer("<horizon>", horizonFactsText(steps, with_start), Origin::Synthesised);
  return parseDlv(file, sources, diagnostics, Dialect::Dlv);
}

std::optional<ir::Program> trafficFacts(TrafficSide side, SourceManager& sources, DiagnosticEngine& diagnostics) {
  if (side == TrafficSide::Right) return ir::Program{};  // the handbook's default needs no fact
  FileId file = sources.addBuffer("<traffic>", trafficFactsText(side), Origin::Synthesised);
  return parseDlv(file, sources, diagnostics, Dialect::Dlv);
}

void appendProgram(ir::Program& into, ir::Program from) {
  into.features.merge(from.features);
  for (ir::Statement& statement : from.statements) into.statements.push_back(std::move(statement));
}

}  // namespace humanav::kb
