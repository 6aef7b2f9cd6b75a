#pragma once
// Error types shared by all modules.
//
// InputError: bad user input (a parameter out of range, an unknown key, an unreadable file). It names the
//   offending key in the configuration's dotted form ("material.youngs_modulus"); front ends translate the key
//   to their own spelling (the CLI prints "--youngs-modulus") and print one line.
// NumericalError: a run that blew up (NaN, runaway energy, excessive overlap); the message is a diagnostic.
// IncompleteRun: a run that stopped at its time limit before it was done (a deposition not at rest at
//   run.max_time); its outputs are written and say so (converged: false). The CLI exits with its own code.
#include <stdexcept>
#include <string>

namespace adem {

class InputError : public std::runtime_error {
 public:
  InputError(std::string key, const std::string& message)
      : std::runtime_error(key.empty() ? message : key + ": " + message), key_(std::move(key)), detail_(message) {}
  const std::string& key() const noexcept { return key_; }
  const std::string& detail() const noexcept { return detail_; }

 private:
  std::string key_;
  std::string detail_;
};

class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class IncompleteRun : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The exit codes of the command line (docs/formats.md): 0 done, 1 other error, 2 bad input, 3 numerical failure,
// 4 incomplete (not at rest at run.max_time; the files are written, marked converged: false).
inline constexpr int exit_incomplete = 4;

}  // namespace adem
