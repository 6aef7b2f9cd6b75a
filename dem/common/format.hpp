#pragma once
// printf into a std::string, for the text reports the libraries return to the commands that print them.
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

}  // namespace adem::common
