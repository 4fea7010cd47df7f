// What the optimiser layer searches: candidate interventions (kinds and where they may go) and
// the settings of the search. Plain value types, filled by the io layer.
#pragma once

#include "tremor/interventions/intervention.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace tremor {

/// A candidate device: one kind, the places it may go, and its variables' bounds. A placement
/// puts it at one of `places`; muscle_gain candidates may take up to `max_places` muscles at once.
struct Candidate {
  std::string name;                      ///< "orthosis", "utensil", "toxin", ...
  InterventionKind kind = InterventionKind::joint_impedance;
  std::vector<std::string> places;       ///< DOF names, muscle names, or {"hand"}
  std::vector<DesignVariable> variables; ///< bounds (value = start)
  double radius_of_gyration_m = 0.0;     ///< point_mass, attached_mass, rotational tuned_absorber
  std::optional<Eigen::Matrix3d> inertia_per_kg_m2;  ///< attached_mass: instead of the radius
  /// Devices (attached_mass, tuned_absorber, viscoelastic_link): one site per place, in the order
  /// of `places`, which hold their labels (DeviceSite::label()).
  std::vector<DeviceSite> sites;
  int max_places = 1;                    ///< at most this many places at once (toxin in up to m muscles)
};

struct OptimiserSpec {
  std::string library = "nlopt";        ///< "nlopt" or "ipopt"
  std::string algorithm = "LD_SLSQP";   ///< NLopt algorithm name (ignored for ipopt)
  std::string local_algorithm = "LD_SLSQP";  ///< for NLopt's MLSL / AUGLAG wrappers
  double relative_tolerance = 1e-8;     ///< on the objective
  double constraint_tolerance = 1e-9;   ///< set from the problem's ConstraintSpec::tolerance by the search
  int max_evaluations = 2000;
  /// Seeds NLopt's random number generator before each run, so the stochastic algorithms
  /// (GN_CRS2_LM, GN_ISRES, ...) give the same answer every time and on every thread.
  std::uint64_t seed = 1;
  bool verbose = false;                 ///< show the library's own output (Ipopt banner and log)
};

struct SearchSpec {
  std::vector<Candidate> candidates;
  int max_devices = 1;                  ///< devices combined in one placement
  OptimiserSpec optimiser;
  int multistart = 1;                   ///< starts per placement (the first from the lower bounds)
  std::uint64_t seed = 1;
  int threads = 2;                      ///< placements evaluated concurrently
};

}  // namespace tremor
