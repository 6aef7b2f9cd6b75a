#pragma once
// What made an output file: the adem version and the git revision of its build.
#include <string>

namespace adem::io {

struct Provenance {
  std::string version;
  std::string git_revision;
};

}  // namespace adem::io
