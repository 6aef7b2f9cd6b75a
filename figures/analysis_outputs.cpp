#include "figures/analysis_outputs.hpp"

#include "dem/io/atomic_file.hpp"
#include "figures/packing_plots.hpp"

namespace adem::figures {

namespace fs = std::filesystem;
namespace an = adem::analysis;

nlohmann::json write_study(const an::Study& s, const fs::path& dir, bool plots) {
  using nlohmann::json;
  json root;
  root["format"] = "adem-analysis-1";
  root["packings"] = json::array();
  for (const auto& sp : s.packings) {
    const fs::path pdir = sp.dir_name.empty() ? dir : dir / sp.dir_name;
    const an::PackingAnalysis& a = sp.analysis;
    json files = json::array();
    for (const auto& [name, text] : an::packing_tables(a)) {
      io::write_text_atomically(pdir / name, text);
      files.push_back(name);
    }
    if (plots) {
      for (const auto& png : packing_plots(a, pdir)) files.push_back(png);
      if (profile_plot(a, pdir)) files.push_back("profile.png");
    }
    json j = an::to_json(a);
    j["output_directory"] = pdir.string();
    j["outputs"] = files;
    root["packings"].push_back(j);
  }
  root["ensemble"] = an::ensemble_json(s);
  if (s.ensemble) {
    io::write_text_atomically(dir / "ensemble.csv", an::ensemble_csv(s.runs));
    json files = {"ensemble.csv"};
    if (plots)
      for (const auto& png : ensemble_plots(s.phi_fit, s.z_fit, s.ensemble_options, dir)) files.push_back(png);
    root["ensemble"]["outputs"] = files;
  }
  io::write_text_atomically(dir / "analysis.json", root.dump(2) + "\n");
  return root;
}

}  // namespace adem::figures
