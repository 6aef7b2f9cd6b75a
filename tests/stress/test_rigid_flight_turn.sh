#!/usr/bin/env bash
# A rigid flight turning onto a flight beside it (regression). At Ad = 0.004 (r_p = 1 um, U0 = 10 m/s,
# w = 1 mJ/m^2, N = 1000) impacts knock dimers off the packing; one flew as a rigid body next to a single flight
# whose centre was already within reach of the dimer's bounding sphere but moving away from it. The
# flight-against-flight check took separating centres as safe, the dimer turned about its centre of mass onto the
# single flight, and both landed overlapping: "numerical failure: overlap 0.519 r_p between particles 675 and 767
# at t = 257.644 s ... not in contact before this step", 2 minutes of CPU after the checkpoint in data/ (released
# 827 of 1000). Since a rigid flight within reach of another flight ends at once (Deposition::reach_of_flights),
# the run passes that moment; it is taken to t = 257.6437 s with --until (the whole run needs another ~20 min).
# The checkpoint belongs to data/rigid-turn-ad0.004.toml (written by `adem deposit --dry-run` with the keys
# above); a change of the scene keys or of the checkpoint format makes --resume refuse it, and then the state
# before the failure must be found again (it was the checkpoint of 2026-12-18 16:36 of that run).
# The scene runs the closed-form a(δ) (run.jkr_solver = "closed"), the arithmetic of the engine that wrote the
# checkpoint: with the Newton a(δ) of 2026-12-18 the path after the resume differs in the last bits, and an
# engine without the fix no longer fails there (checked); with "closed" it fails as before (checked).
# Usage: test_rigid_flight_turn.sh path/to/adem path/to/data
exec "$(dirname "$0")/resume_regression.sh" "$1" "$2" rigid-turn-ad0.004 257.6437
