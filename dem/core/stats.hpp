#pragma once
// What a run did and what it skipped (summary.json's "work" section, docs/deposition.md). Kept in checkpoints as
// raw bytes: the layout is part of the checkpoint format (dem/io/checkpoint.hpp).
#include <cstdint>

namespace adem::core {

struct RunStats {
  std::int64_t steps = 0;                      // time steps taken
  std::int64_t particle_steps = 0;             // particle integrations (active particles × steps)
  double flight_steps_skipped = 0;             // steps a full run would have spent on analytic flights
  double sleeping_steps_skipped = 0;           // sleeping particles × steps (not integrated)
  std::int64_t contact_evaluations = 0;        // pair and floor contact-law evaluations
  std::int64_t pair_checks = 0;                // neighbour-list entries visited
  double sleeping_contacts_skipped = 0;        // contacts between two sleepers × steps (not evaluated)
  std::int64_t list_builds = 0;
  std::int64_t wake_ups = 0;
  std::int64_t sleeps = 0;
  std::int64_t rigid_flights = 0;              // bound clusters that flew as rigid bodies
  std::int64_t time_jumps = 0;                 // steps skipped because nothing was active
  double time_jumped = 0.0;                    // [s]
};

}  // namespace adem::core
