// adem bench: run time against error (docs/benchmarks.md). For a reference scene, a matrix of engine settings
// (bench/matrices.hpp) is run over many seeds, `jobs` runs side by side (each in its own thread, timed by that
// thread's CPU clock; seed by seed, every setting of a seed before the next), and compared with a converged full
// reference (sleeping and analytic flight off, a smaller time-step fraction) with the statistics of
// bench/statistics.hpp. Writes bench.json and bench.md per matrix (and the combined front for `both`/`all`).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "dem/io/provenance.hpp"

namespace adem::bench {

struct Options {
  bool quick = false;
  int seeds = -1;  // -1 = the matrix's default
  int jobs = 2;    // runs side by side (threads)
  std::string matrix = "settings";  // settings, rebound, dense, both or all
  std::vector<std::string> sets;    // overrides of the bench scene ("key=value")
  std::vector<std::string> rows;    // the matrix's rows to run (by name; empty = all), the reference always
  std::string out;                  // output directory
};

// Where the text goes: a progress line per run (from the worker threads, serialised) and each table when its
// matrix is done (the Markdown of bench.md and the line naming the files).
struct Report {
  std::function<void(const std::string&)> progress = [](const std::string&) {};
  std::function<void(const std::string&)> table = [](const std::string&) {};
};

// Checks the options (InputError naming the option) and every setting's scene (a Deposition is built for each)
// before any run or output, then runs the matrices into o.out.
void run(const Options& o, const io::Provenance& made_by, const Report& report);

}  // namespace adem::bench
