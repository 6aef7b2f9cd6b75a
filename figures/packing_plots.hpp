#pragma once
// The plots of adem analyze (docs/analysis.md, "Outputs"): per packing P(Z) with its normal fit, g(r) with the
// distances the paper discusses, the unsigned force densities with their tail fits, the signed normal force and the
// φ(z), Z(z) profiles with every slab reading; over an ensemble φ(Ad) and Z(Ad) with our fits and the paper's
// (analysis/paper.hpp). Each is a gnuplot script beside its PNG, naming its CSV relative to its own folder, so
// `gnuplot NAME.gp` there makes the PNG again. Without gnuplot nothing is drawn (the CSVs stay).
#include <filesystem>
#include <string>
#include <vector>

#include "analysis/ensemble.hpp"
#include "analysis/report.hpp"

namespace adem::figures {

// pz.png, gr.png and, with forces, pf.png and pf_signed.png into dir (which holds the packing's CSVs); returns the
// names made.
std::vector<std::string> packing_plots(const analysis::PackingAnalysis& a, const std::filesystem::path& dir);
// profile.png from dir/profile.csv; false when it was not made.
bool profile_plot(const analysis::PackingAnalysis& a, const std::filesystem::path& dir);
// ensemble_phi.png and ensemble_z.png from dir/ensemble.csv; returns the names made.
std::vector<std::string> ensemble_plots(const analysis::PhiFit& phi, const analysis::ZFit& z,
                                        const analysis::EnsembleOptions& eo, const std::filesystem::path& dir);

}  // namespace adem::figures
