#include "workflow/toml_keys.hpp"

#include <charconv>
#include <sstream>

#include "dem/common/error.hpp"
#include "dem/io/input_file.hpp"

namespace adem::workflow {

std::string shortest(double x) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, res.ptr);
}

std::string toml_text(const toml::node& v, const std::string& key) {
  if (const auto* i = v.as_integer()) return std::to_string(i->get());
  if (const auto* d = v.as_floating_point()) {
    std::string s = shortest(d->get());
    if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
    return s;
  }
  if (const auto* b = v.as_boolean()) return b->get() ? "true" : "false";
  if (const auto* s = v.as_string()) {
    if (s->get().find('"') != std::string::npos) throw InputError(key, "a string value may not contain '\"'");
    return '"' + s->get() + '"';
  }
  throw InputError(key, "must be a number, a boolean or a string");
}

void flatten(const toml::table& t, const std::string& prefix, const std::string& where,
             std::vector<std::pair<std::string, std::string>>& out, const std::set<std::string>& reserved) {
  for (const auto& [name, node] : t) {
    const std::string key = prefix.empty() ? std::string(name.str()) : prefix + "." + std::string(name.str());
    if (prefix.empty() && reserved.count(key)) continue;
    if (const auto* sub = node.as_table()) {
      flatten(*sub, key, where, out, reserved);
      continue;
    }
    out.emplace_back(key, toml_text(node, where + "." + key));
  }
}

toml::table parse_toml_file(const std::string& key, const std::string& file) {
  try {
    return toml::parse_file(file);
  } catch (const toml::parse_error& e) {
    std::ostringstream msg;
    msg << file << ":" << e.source().begin.line << ":" << e.source().begin.column << ": " << e.description();
    throw InputError(key, msg.str());
  }
}

}  // namespace adem::workflow
