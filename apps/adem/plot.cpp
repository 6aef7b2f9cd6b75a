#include "plot.hpp"

#include <cstdlib>

#include "dem/io/atomic_file.hpp"

namespace adem::cli {

namespace {

bool run(const std::filesystem::path& png, const std::string& script, bool in_folder) {
  std::filesystem::path gp = png;
  gp.replace_extension(".gp");
  io::write_text_atomically(gp, script);
  if (!gnuplot_available()) return false;
  const std::filesystem::path tmp = std::filesystem::absolute(io::temporary_for(png));
  // The script writes to the temporary name given on the command line; renamed into place on success.
  const std::string folder = in_folder ? "cd '" + std::filesystem::absolute(gp).parent_path().string() + "' && " : "";
  const std::string script_path = in_folder ? gp.filename().string() : gp.string();
  const std::string cmd =
      folder + "gnuplot -e \"outfile='" + tmp.string() + "'\" '" + script_path + "' >/dev/null 2>&1";
  if (std::system(cmd.c_str()) != 0 || !std::filesystem::exists(tmp)) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    return false;
  }
  io::commit_temporary(tmp, png);
  return true;
}

}  // namespace

bool gnuplot_available() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

bool run_gnuplot(const std::filesystem::path& png, const std::string& script) { return run(png, script, false); }

bool run_gnuplot_in_folder(const std::filesystem::path& png, const std::string& script) {
  return run(png, script, true);
}

}  // namespace adem::cli
