#include "cli/SolveOutput.h"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <ostream>

namespace humanav::cli {

namespace {

std::string joinCosts(const std::vector<std::int64_t>& costs) {
  std::string text;
  for (std::int64_t c : costs) text += (text.empty() ? "" : " ") + std::to_string(c);
  return text;
}

bool consequences(solver::Reasoning r) { return r == solver::Reasoning::Brave || r == solver::Reasoning::Cautious; }

std::string versionLine() { return "humanav version " HUMANAV_VERSION " (clingo version 5.4.1)"; }

}  // namespace

// Whether the optimum is known: the search space was exhausted, or (optN, as with -n 1) a model was
// reported whose optimality clasp proved. clingo --opt-mode=optN 1 says OPTIMUM FOUND then, too.
bool optimumProven(const SolveReport& report) {
  const solver::SolveResult& result = report.result;
  if (!report.optimising || consequences(report.reasoning) || result.status != solver::SolveStatus::Satisfiable)
    return false;
  if (result.exhausted) return true;
  return report.reasoning == solver::Reasoning::Optimal && !result.models.empty() && result.models.front().optimal &&
         !result.models.front().costs.empty();
}

std::string resultName(const SolveReport& report) {
  switch (report.result.status) {
    case solver::SolveStatus::Satisfiable: return optimumProven(report) ? "OPTIMUM FOUND" : "SATISFIABLE";
    case solver::SolveStatus::Unsatisfiable: return "UNSATISFIABLE";
    case solver::SolveStatus::Unknown:
    case solver::SolveStatus::Error: return "UNKNOWN";
  }
  return "UNKNOWN";
}

void writeClingoText(const SolveReport& report, std::ostream& out) {
  const solver::SolveResult& result = report.result;
  out << versionLine() << "\n";
  for (const auto& input : report.inputs) out << "Reading from " << input << "\n";
  out << "Solving...\n";
  std::size_t number = 0;
  for (const solver::Model& model : result.models) {
    out << "Answer: " << ++number << "\n";
    for (std::size_t i = 0; i < model.atoms.size(); ++i) out << (i ? " " : "") << model.atoms[i];
    out << "\n";
    if (report.optimising && !model.costs.empty()) out << "Optimization: " << joinCosts(model.costs) << "\n";
  }
  out << resultName(report) << "\n\n";
  if (result.interrupted) out << "INTERRUPTED  : 1\n";  // as clingo prints it after SIGINT/SIGTERM
  std::string more = result.exhausted ? "" : "+";
  out << "Models       : " << result.model_count << more << "\n";
  if (report.reasoning == solver::Reasoning::Brave) out << "  Brave      : yes\n";
  if (report.reasoning == solver::Reasoning::Cautious) out << "  Cautious   : yes\n";
  if (consequences(report.reasoning) && !result.models.empty())
    out << "Consequences : " << result.models.back().atoms.size() << "\n";
  if (report.optimising && !consequences(report.reasoning)) {
    bool proven = optimumProven(report);
    out << "  Optimum    : " << (proven ? "yes" : "unknown") << "\n";
    if (result.optimum) out << "Optimization : " << joinCosts(*result.optimum) << "\n";
  }
  out << "Calls        : 1\n";
  out << fmt::format("Time         : {:.3f}s\n", result.seconds);
}

void writeClingoJson(const SolveReport& report, std::ostream& out) {
  using Json = nlohmann::ordered_json;
  const solver::SolveResult& result = report.result;
  Json doc;
  doc["Solver"] = versionLine();
  doc["Input"] = report.inputs;
  Json call = Json::object();
  if (!result.models.empty()) {
    Json witnesses = Json::array();
    for (const solver::Model& model : result.models) {
      Json witness;
      witness["Value"] = model.atoms;
      if (report.optimising && !model.costs.empty()) witness["Costs"] = model.costs;
      witnesses.push_back(std::move(witness));
    }
    call["Witnesses"] = std::move(witnesses);
  }
  doc["Call"] = Json::array({call});
  doc["Result"] = resultName(report);
  if (result.interrupted) doc["INTERRUPTED"] = 1;
  Json models;
  models["Number"] = result.model_count;
  models["More"] = result.exhausted ? "no" : "yes";
  if (report.reasoning == solver::Reasoning::Brave) models["Brave"] = "yes";
  if (report.reasoning == solver::Reasoning::Cautious) models["Cautious"] = "yes";
  if (report.optimising && !consequences(report.reasoning)) {
    bool proven = optimumProven(report);
    models["Optimum"] = proven ? "yes" : "unknown";
    if (proven) models["Optimal"] = result.models.size();
    if (result.optimum) models["Costs"] = *result.optimum;
  }
  doc["Models"] = std::move(models);
  doc["Calls"] = 1;
  doc["Time"] = {{"Total", std::round(result.seconds * 1000) / 1000}};  // milliseconds, as clingo shows
  out << doc.dump(2) << "\n";
}

}  // namespace humanav::cli
