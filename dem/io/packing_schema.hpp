#pragma once
// The layout of packing.h5 (docs/formats.md), in one place for the writer (dem/scene/packing_file.cpp), the
// reader (analysis/readers.cpp) and the tests.
namespace adem::io::packing_schema {

inline constexpr const char* format_name = "adem-packing-1";  // the root attribute `format`

// Datasets: particles (N rows), contacts (M rows; pairs j = -1 for the floor).
inline constexpr const char* position = "/particles/position";                  // N×3 [m]
inline constexpr const char* velocity = "/particles/velocity";                  // N×3 [m/s]
inline constexpr const char* angular_velocity = "/particles/angular_velocity";  // N×3 [rad/s]
inline constexpr const char* radius = "/particles/radius";                      // N [m]
inline constexpr const char* pairs = "/contacts/pairs";                         // M×2 (i, j)
inline constexpr const char* normal_force = "/contacts/normal_force";           // M [N], positive = repulsive
inline constexpr const char* elastic_normal_force = "/contacts/elastic_normal_force";  // M [N]
inline constexpr const char* tangential_force = "/contacts/tangential_force";   // M×3 [N], on i
inline constexpr const char* overlap = "/contacts/overlap";                     // M [m]
inline constexpr const char* contact_radius = "/contacts/contact_radius";       // M [m]
inline constexpr const char* normal = "/contacts/normal";                       // M×3, unit, from i to j

// Attributes of the root group "/".
namespace attr {
inline constexpr const char* format = "format";
inline constexpr const char* version = "version";
inline constexpr const char* git_revision = "git_revision";
inline constexpr const char* seed = "seed";
inline constexpr const char* box_length_x = "box_length_x";  // [m]
inline constexpr const char* box_length_y = "box_length_y";  // [m]
inline constexpr const char* periodic_x = "periodic_x";      // 0 | 1
inline constexpr const char* periodic_y = "periodic_y";      // 0 | 1
inline constexpr const char* floor = "floor";                // "z=0"
inline constexpr const char* model = "model";                // contact.model
inline constexpr const char* config = "config";              // the resolved scene as JSON
inline constexpr const char* normal_force_sign = "normal_force_sign";  // "positive = repulsive"
inline constexpr const char* converged = "converged";        // 0 | 1
inline constexpr const char* time = "time";                  // simulated time [s]
}  // namespace attr

}  // namespace adem::io::packing_schema
