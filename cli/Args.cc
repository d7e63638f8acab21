#include "cli/Args.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <ostream>

namespace humanav::cli {

namespace {
constexpr std::size_t kUnknown = static_cast<std::size_t>(-1);

bool isOneLetterFlag(std::string_view name) { return name.size() == 2 && name[0] == '-' && name[1] != '-'; }
}  // namespace

ArgParser::ArgParser(std::string command, std::string usage, std::string description)
    : command_(std::move(command)), usage_(std::move(usage)), description_(std::move(description)) {
  flag("--help", "show this help and exit").alias("-h");
}

ArgParser& ArgParser::flag(std::string name, std::string help) {
  specs_.push_back({{std::move(name)}, Kind::Flag, {}, std::move(help), {}, {}});
  return *this;
}

ArgParser& ArgParser::option(std::string name, std::string value_name, std::string help, std::string fallback) {
  specs_.push_back({{std::move(name)}, Kind::Option, std::move(value_name), std::move(help), std::move(fallback), {}});
  return *this;
}

ArgParser& ArgParser::repeated(std::string name, std::string value_name, std::string help) {
  specs_.push_back({{std::move(name)}, Kind::Repeated, std::move(value_name), std::move(help), {}, {}});
  return *this;
}

ArgParser& ArgParser::optionalValue(std::string name, std::string value_name, std::string help) {
  specs_.push_back({{std::move(name)}, Kind::OptionalValue, std::move(value_name), std::move(help), {}, {}});
  return *this;
}

ArgParser& ArgParser::alias(std::string name) {
  specs_.back().names.push_back(std::move(name));
  return *this;
}

ArgParser& ArgParser::choices(std::vector<std::string> allowed) {
  specs_.back().choices = std::move(allowed);
  return *this;
}

ArgParser& ArgParser::positionals(std::string value_name, std::string help, std::size_t min) {
  positionals_allowed_ = true;
  positional_name_ = std::move(value_name);
  positional_help_ = std::move(help);
  positional_min_ = min;
  return *this;
}

std::size_t ArgParser::specIndex(std::string_view name) const {
  for (std::size_t i = 0; i < specs_.size(); ++i)
    for (const auto& n : specs_[i].names)
      if (n == name) return i;
  return kUnknown;
}

const ArgParser::Spec* ArgParser::find(std::string_view name, std::size_t* index) const {
  std::size_t i = specIndex(name);
  if (index) *index = i;
  return i == kUnknown ? nullptr : &specs_[i];
}

int ArgParser::usageError(std::ostream& err, std::string_view message) const {
  err << "humanav " << command_ << ": " << message << "\n"
      << "usage: " << usage_ << "\n"
      << "Try 'humanav " << command_ << " --help' for more information.\n";
  return 2;
}

ArgStatus ArgParser::parse(const std::vector<std::string>& args, std::ostream& err) {
  given_.clear();
  positional_.clear();
  bool flags_ended = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (flags_ended || arg == "-" || arg.empty() || arg[0] != '-') {
      if (!positionals_allowed_) {
        usageError(err, "unexpected argument '" + arg + "'");
        return ArgStatus::UsageError;
      }
      positional_.push_back(arg);
      continue;
    }
    if (arg == "--") {
      flags_ended = true;
      continue;
    }
    // Split "--name=value"; for one-letter options also accept "-nVALUE".
    std::string name = arg;
    std::optional<std::string> attached;
    if (auto eq = arg.find('='); eq != std::string::npos) {
      name = arg.substr(0, eq);
      attached = arg.substr(eq + 1);
    }
    std::size_t index = kUnknown;
    const Spec* spec = find(name, &index);
    if (!spec && !attached && arg.size() > 2 && arg[1] != '-') {
      const Spec* short_spec = find(arg.substr(0, 2), &index);
      if (short_spec && isOneLetterFlag(arg.substr(0, 2)) && short_spec->kind != Kind::Flag) {
        spec = short_spec;
        name = arg.substr(0, 2);
        attached = arg.substr(2);
      }
    }
    if (!spec) {
      usageError(err, "unknown flag '" + name + "'");
      return ArgStatus::UsageError;
    }
    std::string value;
    switch (spec->kind) {
      case Kind::Flag:
        if (attached) {
          usageError(err, "flag '" + name + "' takes no value");
          return ArgStatus::UsageError;
        }
        break;
      case Kind::OptionalValue:
        value = attached.value_or("");
        if (attached && value.empty()) {
          usageError(err, "flag '" + name + "=' needs a " + spec->value_name);
          return ArgStatus::UsageError;
        }
        break;
      case Kind::Option:
      case Kind::Repeated:
        if (attached) {
          value = *attached;
        } else if (i + 1 < args.size()) {
          value = args[++i];
        } else {
          usageError(err, "flag '" + name + "' needs a value (" + spec->value_name + ")");
          return ArgStatus::UsageError;
        }
        if (!spec->choices.empty() &&
            std::find(spec->choices.begin(), spec->choices.end(), value) == spec->choices.end()) {
          std::string allowed;
          for (const auto& c : spec->choices) allowed += (allowed.empty() ? "" : ", ") + c;
          std::string message = "invalid value '";
          message.append(value)
              .append("' for '")
              .append(name)
              .append("' (expected one of: ")
              .append(allowed)
              .append(")");
          usageError(err, message);
          return ArgStatus::UsageError;
        }
        // A flag with one value given twice would silently keep one of them (`--instruction 'turn
        // left' --instruction 'turn right'`): refused, as a repeated input is refused elsewhere.
        if (spec->kind == Kind::Option &&
            std::any_of(given_.begin(), given_.end(), [&](const Occurrence& o) { return o.spec == index; })) {
          usageError(err, "flag '" + name + "' is given twice; it takes one " + spec->value_name + " (give it once)");
          return ArgStatus::UsageError;
        }
        break;
    }
    given_.push_back({index, std::move(value)});
  }
  if (has("--help")) return ArgStatus::Help;
  if (positional_.size() < positional_min_) {
    usageError(err, "missing " + positional_name_ + " argument");
    return ArgStatus::UsageError;
  }
  return ArgStatus::Ok;
}

bool ArgParser::has(std::string_view name) const { return count(name) > 0; }

std::size_t ArgParser::count(std::string_view name) const {
  std::size_t index = specIndex(name);
  return static_cast<std::size_t>(
      std::count_if(given_.begin(), given_.end(), [&](const Occurrence& o) { return o.spec == index; }));
}

std::string ArgParser::value(std::string_view name) const {
  std::size_t index = specIndex(name);
  std::optional<std::string> last;
  for (const auto& occurrence : given_)
    if (occurrence.spec == index) last = occurrence.value;
  if (last) return *last;
  return index == kUnknown ? std::string() : specs_[index].fallback;
}

std::vector<std::string> ArgParser::values(std::string_view name) const {
  std::size_t index = specIndex(name);
  std::vector<std::string> result;
  for (const auto& o : given_)
    if (o.spec == index) result.push_back(o.value);
  return result;
}

void ArgParser::printHelp(std::ostream& out) const {
  out << "usage: " << usage_ << "\n\n" << description_ << "\n";
  if (positionals_allowed_) out << "\n  " << positional_name_ << "...  " << positional_help_ << "\n";
  out << "\noptions:\n";
  for (const auto& spec : specs_) {
    std::string left;
    for (const auto& n : spec.names) left += (left.empty() ? "" : ", ") + n;
    if (spec.kind == Kind::Option || spec.kind == Kind::Repeated) left += " " + spec.value_name;
    if (spec.kind == Kind::OptionalValue) left += "[=" + spec.value_name + "]";
    std::string help = spec.help;
    if (!spec.choices.empty()) {
      std::string allowed;
      for (const auto& c : spec.choices) allowed += (allowed.empty() ? "" : "|") + c;
      help += " (" + allowed + ")";
    }
    if (!spec.fallback.empty()) help += " [default: " + spec.fallback + "]";
    if (spec.kind == Kind::Repeated || spec.kind == Kind::OptionalValue) help += " (repeatable)";
    out << "  " << left;
    if (left.size() < 26)
      out << std::string(26 - left.size(), ' ');
    else
      out << "\n" << std::string(28, ' ');
    out << help << "\n";
  }
}

int ArgParser::exitCode(ArgStatus status, std::ostream& out) const {
  if (status == ArgStatus::Help) {
    printHelp(out);
    return 0;
  }
  return status == ArgStatus::Ok ? 0 : 2;
}

std::optional<std::uint64_t> parseCount(std::string_view text) {
  std::uint64_t result = 0;
  auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), result);
  if (text.empty() || error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return result;
}

std::optional<double> parseSeconds(std::string_view text) {
  double result = 0;
  auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), result);
  if (text.empty() || error != std::errc() || end != text.data() + text.size() || !std::isfinite(result) || result < 0)
    return std::nullopt;
  return result;
}

}  // namespace humanav::cli
