// The bench's matrices: a scene, its converged full reference and the rows of engine settings run against it
// (adem bench, bench/matrix_run.cpp; docs/benchmarks.md). Three scenes: the sticking one (`settings`, every impact sticks
// at first contact), the rebounding one (`rebound`), the dense one (`dense`, captured particles roll into place) and
// the random-close corner (`corner`, Ad = 0.04 in stream release).
#pragma once

#include <string>
#include <vector>

namespace adem::bench {

// The scene key of the reduced-stiffness rule (E/k with the compensating rescaling); rows only if it exists.
inline const std::string stiffness_key = "run.stiffness_reduction";
bool has_stiffness_key();

// One row of the matrix: scene-key overrides applied on top of the bench scene.
struct Setting {
  std::string name;
  std::string what;
  std::vector<std::string> sets;
  bool is_default = false;
};

struct Matrix {
  std::vector<std::string> scene;      // overrides that define the bench scene
  std::vector<std::string> reference;  // overrides of the converged full reference
  std::vector<Setting> settings;
  int seeds = 3;
  bool case_a = true;  // also run the paper's case a once (skip factor at N = 1000)
  // The reading of the slab whose φ the errors are taken in (docs/analysis.md, "The four readings"): the one the
  // figures use in the scene's regime — `top` where impacts stick (Ad ≥ 0.3), `surface` in the stream-release corner.
  std::string phi_reading = "top";
};

// A key's value as text, with every digit (the overrides are applied as "key=value").
std::string num(double v);

// The matrices by name; quick = a tiny scene with 2 seeds and a few rows (the CLI tests).
Matrix settings_matrix(bool quick);
Matrix rebound_matrix(bool quick);
Matrix dense_matrix(bool quick);
Matrix corner_matrix(bool quick);

}  // namespace adem::bench
