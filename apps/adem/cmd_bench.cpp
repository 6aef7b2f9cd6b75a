// adem bench: run time against error, a matrix of engine settings against a converged full reference
// (bench/matrix_run.hpp; docs/benchmarks.md).
#include <cstdio>
#include <iostream>
#include <memory>

#include "adem_version.hpp"
#include "bench/matrix_run.hpp"
#include "commands.hpp"

namespace adem::cli {

namespace {

struct BenchCommand {
  bench::Options options;
  bool quiet = false;
};

void register_bench(CLI::App& app) {
  auto o = std::make_shared<BenchCommand>();
  CLI::App* c =
      app.add_subcommand("bench", "Run time against error: a matrix of engine settings vs a full reference");
  c->add_flag("--quick", o->options.quick, "A tiny scene, 2 seeds, 7 settings (about a minute)");
  c->add_option("--seeds", o->options.seeds, "Seeds 1..N per setting (default 64, rebound 512; quick 2)");
  c->add_option("--jobs", o->options.jobs, "Runs side by side, one thread each (default 2)");
  c->add_option("--matrix", o->options.matrix,
                "Matrix: settings (sticking scene, every skip), rebound (rebounding scene), dense (Ad = 4.8, "
                "captured particles rolling into place), corner (Ad = 0.04 in stream release), both (settings and rebound, and one front over the "
                "settings they share) or all (the three and one front); the scaling study is bench/scaling.sh");
  c->add_option("--set", o->options.sets, "Override a key of the bench scene: --set deposition.count=60 (repeatable)");
  c->add_option("--rows", o->options.rows, "Only these rows of the matrix (names as in bench.md, comma-separated)")
      ->delimiter(',');
  c->add_option("--out", o->options.out, "Output directory: bench.json, bench.md, reference/ (cached reference runs)");
  c->add_flag("--quiet", o->quiet, "No per-run progress lines on stderr");
  c->callback([o] {
    bench::Report report;
    if (!o->quiet) report.progress = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };
    report.table = [](const std::string& text) { std::cout << text << std::flush; };
    bench::run(o->options, {ADEM_VERSION, ADEM_GIT_REVISION}, report);
  });
}

const Registration registration(70, "bench", register_bench);

}  // namespace

}  // namespace adem::cli
