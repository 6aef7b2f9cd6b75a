#pragma once
// The two-particle equilibrium diagram of adem equilibrium diagram (docs/equilibrium.md): the equilibrium lines
// θ_max(F_ext) of every radius on a log force axis, the sliding lines (one per group of coinciding radii), the
// rolling lines (k_r ξ_crit, or the paper's rear-force view in the schematic), the Hertz lines, the equilibrium
// region of the largest radius shaded; drawn from equilibrium_lines.csv (equilibrium::write_lines_csv).
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "dem/contact/material.hpp"
#include "equilibrium/diagram.hpp"

namespace adem::figures {

// dir/stem.png and (the same script's second output, `svgfile`) dir/stem.svg, both written atomically, and the
// script dir/stem.gp, which names the CSV beside it (`gnuplot stem.gp` in dir makes both again). schematic: the
// paper's front/rear-force view of the rolling limit. False when gnuplot is missing or failed (the script stays).
// The rolling-yield reading of a material, in gnuplot's enhanced text: "θ_{crit} = 0.01 (ξ_{crit} = θ_{crit} R)", or
// "ξ_{crit} = 50 nm, one length for every size" when material.critical_rolling_length is set (docs/reproduction.md,
// "Readings of the rolling yield"; only the fixed length draws the paper's Fig. 10 per-size rolling lines).
std::string rolling_yield_label(const contact::Material& m);

// The diagram's files in dir: equilibrium_lines.csv, equilibrium_forces.csv, equilibrium.h5 (with the given
// provenance attributes) and the two figures (the DEM's limits; the paper's front/rear-force view), titled with
// the partner, ω, μ_f, the rolling-yield reading, E, ν and the lever. False when a figure could not be drawn.
bool write_equilibrium_diagram(const std::filesystem::path& dir, const equilibrium::Diagram& d,
                               const equilibrium::DiagramOptions& o,
                               const std::vector<std::pair<std::string, std::string>>& attributes);

bool equilibrium_figure(const std::filesystem::path& dir, const std::string& stem, const equilibrium::Diagram& d,
                        const std::filesystem::path& csv, bool schematic, const std::string& title);

}  // namespace adem::figures
