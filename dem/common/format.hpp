#pragma once
// printf into a std::string, for the text reports the libraries return to the commands that print them; the
// command-line option of a key.
#include <cstdarg>
#include <cstdio>
#include <string>

namespace adem::common {

[[gnu::format(printf, 1, 2)]] inline std::string printf_string(const char* fmt, ...) {
  va_list args;
  va_start(args, fmt);
  va_list again;
  va_copy(again, args);
  const int n = std::vsnprintf(nullptr, 0, fmt, args);
  va_end(args);
  std::string s(n > 0 ? static_cast<std::size_t>(n) : 0u, '\0');
  if (n > 0) std::vsnprintf(s.data(), s.size() + 1, fmt, again);
  va_end(again);
  return s;
}

// "material.youngs_modulus" -> "--youngs-modulus"; "particle.radius_2" -> "--radius-2" (the two-body commands'
// options are the material's keys).
inline std::string option_name(const std::string& key) {
  const auto dot = key.rfind('.');
  std::string name = dot == std::string::npos ? key : key.substr(dot + 1);
  for (char& c : name)
    if (c == '_') c = '-';
  return "--" + name;
}

}  // namespace adem::common
