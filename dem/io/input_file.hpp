#pragma once
// An input file named on the command line or in a plan: it must exist and be a file. A folder given where a file
// is expected (`adem analyze case-a` for case-a/packing.h5) is said so, naming the files a run folder holds.
#include <filesystem>
#include <string>

#include "dem/common/error.hpp"

namespace adem::io {

// InputError(key, ...) unless `path` is an existing file other than a folder; `what` names the file's role
// ("the scene file", "the packing").
inline void require_file(const std::string& key, const std::filesystem::path& path, const std::string& what) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    std::string hint;
    for (const char* f : {"packing.h5", "case.toml", "summary.json"})
      if (fs::exists(path / f, ec)) hint += std::string(hint.empty() ? " (it holds " : ", ") + f;
    throw InputError(key, path.string() + " is a folder, not " + what + (hint.empty() ? "" : hint + ")"));
  }
  if (!fs::exists(path, ec)) throw InputError(key, "cannot read " + what + " " + path.string() + " (no such file)");
}

}  // namespace adem::io
