// The checks that drive instances, one function per row and kind. Each
// returns the detail of a PASS, throws Finding for a FAIL and NotApplicable
// for a SKIP; each runs in a child process of its own (see isolation.hpp).
#pragma once

#include "check_support.hpp"

#include <string>

namespace aidrl::check {

/// A check of one kind: the PASS detail, or a Finding / NotApplicable.
using KindCheck = std::string (*)(const Subject &subject, Probe &probe);

// create: the host loads the plugin and creates an instance with the
// defaults (and --set); destroy works, destroy(NULL) is a no-op.
std::string plant_create(const Subject &subject, Probe &probe);
std::string prior_create(const Subject &subject, Probe &probe);
std::string learner_create(const Subject &subject, Probe &probe);

// Plants (plant_checks.cpp).
std::string plant_info(const Subject &subject, Probe &probe);
std::string plant_invalid_arguments(const Subject &subject, Probe &probe);
std::string plant_call_order(const Subject &subject, Probe &probe);
std::string plant_determinism(const Subject &subject, Probe &probe);
std::string plant_nominal_start(const Subject &subject, Probe &probe);
std::string plant_step_budget(const Subject &subject, Probe &probe);
std::string plant_bounds(const Subject &subject, Probe &probe);

// Priors (prior_checks.cpp).
std::string prior_invalid_arguments(const Subject &subject, Probe &probe);
std::string prior_call_order(const Subject &subject, Probe &probe);
std::string prior_determinism(const Subject &subject, Probe &probe);
std::string prior_finite(const Subject &subject, Probe &probe);

// Learners (learner_checks.cpp, learner_state_checks.cpp).
std::string learner_invalid_arguments(const Subject &subject, Probe &probe);
std::string learner_call_order(const Subject &subject, Probe &probe);
std::string learner_determinism(const Subject &subject, Probe &probe);
std::string learner_state_round_trip(const Subject &subject, Probe &probe);
std::string learner_truncated_state(const Subject &subject, Probe &probe);
std::string learner_finite(const Subject &subject, Probe &probe);

}  // namespace aidrl::check
