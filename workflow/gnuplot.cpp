#include "workflow/gnuplot.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "dem/io/atomic_file.hpp"

namespace adem::workflow {

bool gnuplot_available() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

bool run_gnuplot(const std::filesystem::path& png, const std::string& script,
                 const std::map<std::string, std::filesystem::path>& outputs) {
  namespace fs = std::filesystem;
  fs::path gp = png;
  gp.replace_extension(".gp");
  // Standalone defaults: a re-run with plain `gnuplot NAME.gp` in the folder writes the figures under their names.
  std::string head = "if (!exists(\"outfile\")) outfile = '" + png.filename().string() + "'\n";
  for (const auto& [var, file] : outputs)
    head += "if (!exists(\"" + var + "\")) " + var + " = '" + file.filename().string() + "'\n";
  io::write_text_atomically(gp, head + script);
  if (!gnuplot_available()) return false;
  // This run writes every output to a temporary name (given on the command line), renamed into place on success.
  std::map<fs::path, fs::path> temporaries = {{png, fs::absolute(io::temporary_for(png))}};
  std::string vars = "outfile='" + temporaries[png].string() + "'";
  for (const auto& [var, file] : outputs) {
    temporaries[file] = fs::absolute(io::temporary_for(file));
    vars += "; " + var + "='" + temporaries[file].string() + "'";
  }
  const std::string cmd = "cd '" + fs::absolute(gp).parent_path().string() + "' && gnuplot -e \"" + vars + "\" '" +
                          gp.filename().string() + "' >/dev/null 2>&1";
  const bool ok = std::system(cmd.c_str()) == 0 && fs::exists(temporaries[png]);
  for (const auto& [file, tmp] : temporaries) {
    std::error_code ec;
    if (ok && fs::exists(tmp))
      io::commit_temporary(tmp, file);
    else
      fs::remove(tmp, ec);
  }
  return ok;
}

std::string gnuplot_fit_density(const analysis::GammaFit& g, double hi_open) {
  std::ostringstream e;
  e.precision(10);
  e << "(x >= " << g.lo << " && x <= " << (std::isfinite(g.hi) ? g.hi : hi_open) << " ? " << g.fraction << " * exp(("
    << g.theta << ") * log(x) - (" << g.rate << ") * x - (" << g.log_norm << ")) : NaN)";
  return e.str();
}

}  // namespace adem::workflow
