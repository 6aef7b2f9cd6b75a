#include "cli_common.hpp"

#include <filesystem>
#include <iostream>

#include "dem/common/format.hpp"
#include "dem/io/atomic_file.hpp"

namespace adem::cli {

void add_pair_options(CLI::App& cmd, PairOptions& o) {
  auto& s = o.setup;
  auto& m = s.material;
  cmd.add_option("--model", o.model, "Normal contact model: jkr or hertz")->capture_default_str();
  cmd.add_option("--radius", s.sphere_i.radius, "Particle radius r_p [m]")->capture_default_str();
  cmd.add_option("--radius-2", s.sphere_j.radius, "Radius of the second sphere [m] (default: --radius)");
  cmd.add_option("--density", s.sphere_i.density, "Particle density [kg/m^3]")->capture_default_str();
  cmd.add_option("--density-2", s.sphere_j.density, "Density of the second sphere [kg/m^3] (default: --density)");
  cmd.add_flag("--plane", s.plane, "Sphere against the plane z = 0 (same material) instead of two spheres");
  for (const contact::MaterialField& f : contact::material_fields)  // the material's one list (material.hpp)
    cmd.add_option(common::option_name(f.name), m.*f.member, f.help)->capture_default_str();
  cmd.add_option("--time-step-fraction", s.time_step_fraction, "dt = fraction * shortest contact period")
      ->capture_default_str();
  s.sphere_j.radius = 0.0;   // 0 = same as sphere i
  s.sphere_j.density = 0.0;
}

twobody::PairSetup resolve(const PairOptions& o) {
  twobody::PairSetup s = o.setup;
  s.model = contact::parse_normal_model("model", o.model);
  if (s.sphere_j.radius == 0.0) s.sphere_j.radius = s.sphere_i.radius;
  if (s.sphere_j.density == 0.0) s.sphere_j.density = s.sphere_i.density;
  twobody::validate(s);
  return s;
}

std::string default_plans_dir() {
  namespace fs = std::filesystem;
  const fs::path source = fs::path(ADEM_SOURCE_DIR) / "validation" / "plans";
  if (fs::is_directory(source)) return source.string();
  std::error_code ec;
  const fs::path installed = fs::read_symlink("/proc/self/exe", ec).parent_path().parent_path() / "share" / "adem" / "plans";
  return !ec && fs::is_directory(installed) ? installed.string() : source.string();
}

void emit_json(const nlohmann::json& j, const std::string& path, bool to_stdout) {
  if (!path.empty()) io::write_text_atomically(path, j.dump(2) + "\n");
  if (to_stdout) std::cout << j.dump(2) << "\n";
}

}  // namespace adem::cli
