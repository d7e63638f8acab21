humanav_library(humanav_ir
  SOURCES Source.cc Symbol.cc Diagnostic.cc Dialect.cc Ir.cc Printer.cc Verifier.cc Sort.cc Maneuver.cc Sarif.cc
  DEPS fmt::fmt nlohmann_json::nlohmann_json)
