#pragma once
// Scene keys read from TOML tables (sweep plans, profiles): each value as the TOML text scene::apply_override takes.
// Internal to adem_workflow (it includes toml++, a private dependency).
#include <set>
#include <string>
#include <toml++/toml.h>
#include <utility>
#include <vector>

namespace adem::workflow {

// The shortest decimal text that reads back to x.
std::string shortest(double x);
// A value as TOML text (1e-06 → "1e-06", 2 → "2", a string → "\"stream\""); InputError at `key` for an array or a
// table, or a string holding '"'.
std::string toml_text(const toml::node& v, const std::string& key);
// Flattens a table into (dotted key, value text), nested tables and quoted dotted keys alike; `where` prefixes the
// error keys, `reserved` top-level names are skipped.
void flatten(const toml::table& t, const std::string& prefix, const std::string& where,
             std::vector<std::pair<std::string, std::string>>& out, const std::set<std::string>& reserved);
// Parses a TOML file; a syntax error is an InputError at `key` with file:line:column.
toml::table parse_toml_file(const std::string& key, const std::string& file);

}  // namespace adem::workflow
