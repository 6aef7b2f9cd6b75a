#pragma once
// The whole analysis of one packing, and its presentations: JSON (machines), a text table (people), CSV tables
// (plots). `adem analyze` is a thin layer over these.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "analysis/ensemble.hpp"
#include "analysis/forces.hpp"
#include "analysis/packing.hpp"
#include "analysis/profile.hpp"
#include "analysis/structure.hpp"

namespace adem::analysis {

struct AnalysisOptions {
  double slab_lo = default_slab_lo;  // fractions of h, shared by φ, Z and g(r)
  double slab_hi = default_slab_hi;
  double contact_tolerance = default_contact_tolerance;
  double rdf_bin_width_d = 0.0;  // 0 = paper's choice
  double rdf_r_max_d = 0.0;      // 0 = min(5, L/2d)
  ForceOptions forces;
  ProfileOptions profile;        // φ(z), Z(z), the surface map and the bulk plateau
  Reading reading = Reading::top;  // the reading of `volume_fraction` and `coordination_number` (the ensemble's)
};

struct PackingAnalysis {
  std::string label;   // the file, for the reports
  std::string format;  // reader used
  std::size_t particles = 0;
  double box_x = 0.0, box_y = 0.0;
  bool periodic_x = true, periodic_y = true;
  double diameter = 0.0;  // mean particle diameter d [m]
  double height = 0.0;  // h_top
  Slab slab;            // the top reading's slab: P(Z), the network and g(r) are measured in it
  Reading reading = Reading::top;
  double volume_fraction = 0.0;      // φ of the chosen reading
  double coordination_number = 0.0;  // Z of the chosen reading (= coordination.mean for top)
  CoordinationResult coordination;
  ProfileAnalysis profile;
  Rdf rdf;
  double rdf_peak_r = 0.0, rdf_peak_g = 0.0;  // highest g for 0.5 d ≤ r ≤ 1.5 d (the contact shell)
  ForceAnalysis forces;
  std::optional<double> adhesion_parameter;
  double seconds = 0.0;  // wall time of analyze()
};

// Validates the options (InputError) and runs every analysis; the packing is assumed validated (readers do it).
// A chosen reading the packing cannot give (equivalent or bulk without a bulk plateau) is an InputError
// ("phi_reading") with the reason.
PackingAnalysis analyze(const Packing& p, const AnalysisOptions& o = {});

nlohmann::json to_json(const PackingAnalysis& a);
nlohmann::json to_json(const PhiFit& f);
nlohmann::json to_json(const ZFit& f);
nlohmann::json to_json(const GammaFit& f);

// The text table printed by `adem analyze`; readings_table is its part on the readings and the profile.
std::string summary_table(const PackingAnalysis& a);
std::string readings_table(const ProfileAnalysis& p);
std::string ensemble_table(const std::vector<EnsembleRun>& runs, const PhiFit& phi, const ZFit& z);

// φ and Z by the figures' reading (figure_reading) of a run's summary.json or a sweep's merged row; a record of a run
// older than the readings, or whose packing is too thin for the reading (null), has the top reading only
// ("volume_fraction", "coordination_number"), which is returned then. NaN when the record has neither.
double figure_volume_fraction(const nlohmann::json& record);
double figure_coordination(const nlohmann::json& record);

// The readings and the profile summary of analysis.json ("readings", "profile"; docs/analysis.md).
nlohmann::json readings_json(const ProfileAnalysis& p);
nlohmann::json profile_json(const ProfileAnalysis& p);

// CSV tables: P(Z) (geometric and force-bearing, with the normal fit), g(r), the profiles φ(z), Z(z), force
// histograms, ensemble runs.
std::string pz_csv(const PackingAnalysis& a);
std::string profile_csv(const PackingAnalysis& a);
std::string rdf_csv(const PackingAnalysis& a);
std::string histogram_csv(const Histogram& h);
std::string ensemble_csv(const std::vector<EnsembleRun>& runs);

}  // namespace adem::analysis
