humanav_library(humanav_ir
  SOURCES Source.cc Symbol.cc Diagnostic.cc Dialect.cc Ir.cc Printer.cc Verifier.cc Sort.cc Maneuver.cc ProgramText.cc InputFile.cc Sarif.cc Unpool.cc JsonDepth.cc Split.cc
  DEPS fmt::fmt nlohmann_json::nlohmann_json absl::flat_hash_set absl::hash absl::strings absl::span)
