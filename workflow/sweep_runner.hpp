#pragma once
// Runs sweep cases as `adem deposit` processes (adem sweep, adem figure): the launcher's rank, the parallel
// process pool, the per-case report and the merged table on the terminal.
#include <filesystem>
#include <string>
#include <vector>

#include "workflow/costs.hpp"
#include "workflow/sweep.hpp"

namespace adem::workflow {

struct Rank {
  int rank = 0, size = 1;
};

// The launcher's rank and size: OpenMPI (OMPI_COMM_WORLD_RANK/SIZE) or PMI (PMI_RANK/PMI_SIZE) environment
// variables, which mpirun sets for every process it starts; {0, 1} otherwise.
Rank launcher_rank();

struct CaseRun {
  int finished_before = 0;   // skipped: their summary.json existed
  int ran = 0;
  std::vector<int> failed;       // indices: no result (an error, a numerical failure)
  std::vector<int> not_at_rest;  // indices: a result, but not at rest at run.max_time (adem deposit's exit code 4)
};

// Runs the given cases (those not finished yet) in `jobs` processes at once, printing one line per case with
// `prefix`. A failed case is reported (the last line of its log) and the others go on. A case that stopped at its
// time limit before it came to rest has a result marked converged: false; it is listed in not_at_rest, whether it
// ran now or before.
// With `costs`, the announcement is followed by the estimate of the cases to run (workflow/costs.hpp) when it
// exceeds a minute or some case has no recorded cost.
CaseRun run_cases(const SweepPlan& plan, const std::vector<const SweepCase*>& cases,
                  const std::filesystem::path& out, int jobs, const std::string& prefix, bool announce = true,
                  const CostRecord* costs = nullptr);

// The merged rows as a fixed-width table on stdout.
void print_table(const SweepPlan& plan, const std::filesystem::path& out);

}  // namespace adem::workflow
