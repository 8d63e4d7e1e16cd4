#include "cli/flags.h"

#include <charconv>
#include <cmath>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace richmap::cli {

void Flags::String(const std::string& name, std::string fallback, std::string help, bool required) {
  order_.push_back(name);
  flags_[name] = {Type::kString, std::move(fallback), std::move(help), required, false, {}};
}
void Flags::Double(const std::string& name, double fallback, std::string help) {
  order_.push_back(name);
  std::ostringstream s;
  s << fallback;
  flags_[name] = {Type::kDouble, s.str(), std::move(help), false, false, {}};
}
void Flags::Int(const std::string& name, long long fallback, std::string help) {
  order_.push_back(name);
  flags_[name] = {Type::kInt, std::to_string(fallback), std::move(help), false, false, {}};
}
void Flags::Bool(const std::string& name, std::string help) {
  order_.push_back(name);
  flags_[name] = {Type::kBool, "false", std::move(help), false, false, {}};
}

void Flags::StringList(const std::string& name, std::string help, bool required) {
  order_.push_back(name);
  flags_[name] = {Type::kStringList, "", std::move(help), required, false, {}};
}

Status Flags::Parse(const std::vector<std::string>& args) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    std::string arg = args[i];
    if (arg == "--help" || arg == "-h") {
      help_requested_ = true;
      return Status::Ok();
    }
    if (arg.rfind("--", 0) != 0) return Status::Error(command_ + ": unexpected argument '" + arg + "'");
    std::string name = arg.substr(2), value;
    bool has_value = false;
    if (auto eq = name.find('='); eq != std::string::npos) {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
      has_value = true;
    }
    auto it = flags_.find(name);
    if (it == flags_.end()) return Status::Error(command_ + ": unknown flag '--" + name + "' (see --help)");
    Flag& flag = it->second;
    if (flag.type == Type::kBool) {
      if (has_value && value != "true" && value != "false") {
        return Status::Error(command_ + ": --" + name + " takes no value (or =true/=false)");
      }
      flag.value = has_value ? value : "true";
      flag.given = true;
      continue;
    }
    if (!has_value) {
      if (i + 1 >= args.size()) return Status::Error(command_ + ": --" + name + " needs a value");
      value = args[++i];
    }
    if (flag.type == Type::kDouble) {
      double v = 0;
      auto r = std::from_chars(value.data(), value.data() + value.size(), v);
      if (r.ec != std::errc() || r.ptr != value.data() + value.size() || !std::isfinite(v)) {
        return Status::Error(command_ + ": --" + name + " expects a number, got '" + value + "'");
      }
    } else if (flag.type == Type::kInt) {
      long long v = 0;
      auto r = std::from_chars(value.data(), value.data() + value.size(), v);
      if (r.ec != std::errc() || r.ptr != value.data() + value.size()) {
        return Status::Error(command_ + ": --" + name + " expects an integer, got '" + value + "'");
      }
    }
    if (flag.type == Type::kStringList) flag.values.push_back(value);
    flag.value = value;
    flag.given = true;
  }
  for (const auto& name : order_) {
    const Flag& f = flags_.at(name);
    if (f.required && !f.given) return Status::Error(command_ + ": --" + name + " is required (see --help)");
  }
  return Status::Ok();
}

std::optional<int> Flags::ParseForCommand(const std::vector<std::string>& args) {
  if (Status s = Parse(args); !s.ok()) {
    std::cerr << s.message() << "\n";
    return 2;
  }
  if (help_requested_) {
    std::cout << Usage();
    return 0;
  }
  return std::nullopt;
}

std::string Flags::Usage() const {
  std::ostringstream s;
  s << "usage: richmap " << command_ << " [flags]\n\n" << summary_ << "\n\nflags:\n";
  for (const auto& name : order_) {
    const Flag& f = flags_.at(name);
    std::string left = "  --" + name;
    if (f.type == Type::kString) left += " TEXT";
    if (f.type == Type::kStringList) left += " TEXT...";
    if (f.type == Type::kDouble) left += " NUMBER";
    if (f.type == Type::kInt) left += " N";
    s << left << std::string(left.size() < 28 ? 28 - left.size() : 1, ' ') << f.help;
    if (f.required) {
      s << " (required)";
    } else if (f.type != Type::kBool && !f.value.empty()) {
      s << " (default: " << f.value << ")";
    }
    s << "\n";
  }
  s << "  --help                    show this text\n";
  return s.str();
}

const Flags::Flag& Flags::Find(const std::string& name) const {
  auto it = flags_.find(name);
  if (it == flags_.end()) throw std::logic_error("flag not declared: " + name);
  return it->second;
}

std::string Flags::GetString(const std::string& name) const { return Find(name).value; }
double Flags::GetDouble(const std::string& name) const { return std::stod(Find(name).value); }
long long Flags::GetInt(const std::string& name) const { return std::stoll(Find(name).value); }
bool Flags::GetBool(const std::string& name) const { return Find(name).value == "true"; }
std::vector<std::string> Flags::GetStrings(const std::string& name) const { return Find(name).values; }
bool Flags::WasGiven(const std::string& name) const { return Find(name).given; }

}  // namespace richmap::cli
