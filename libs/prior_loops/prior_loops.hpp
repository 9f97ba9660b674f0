/**
 * @file prior_loops.hpp
 * The loops of a decentralised prior: loop k computes input k from the error
 * of one output, e = r[pairing[k]] - y[pairing[k]], with its own gains.
 *
 * - A per-loop parameter is a list with one value per input; a single value
 *   (`kp = 2` in a manifest is a list of one) is used by every loop.
 * - `pairing[k]` is the output whose error drives input k; every output
 *   drives exactly one input (a permutation); empty means the identity.
 * - get_param names loop k's value of a per-loop parameter "kp[k]"; a bare
 *   "kp" is loop 0 (what a single-loop caller has always read).
 *
 * The functions throw aidrl::sdk::Error (AIDRL_E_INVALID_ARG) with a message
 * that names the parameter and says how to fix it.
 */
#ifndef AIDRL_PRIOR_LOOPS_HPP
#define AIDRL_PRIOR_LOOPS_HPP

#include <aidrl/sdk/params.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace aidrl::prior_loops {

/** values as one value per loop: n_input copies of a single value, or the
 *  values themselves when there are n_input of them. Throws when there are
 *  none or another number of them. */
std::vector<double> per_loop(const char *name, const std::vector<double> &values, uint32_t n_input);

/** The list parameter name read through params, as per_loop() lays it out. */
std::vector<double> read_per_loop(const aidrl::sdk::Params &params, const char *name, uint32_t n_input);

/** The pairing as output indices, one per input: the identity for an empty
 *  list. Throws unless there are n_input entries that are a permutation of
 *  0 .. n_output - 1 (the caller has checked n_output == n_input). */
std::vector<uint32_t> pairing(const std::vector<double> &entries, uint32_t n_input, uint32_t n_output);

/** The INT_LIST parameter "pairing" read through params, checked. */
std::vector<uint32_t> read_pairing(const aidrl::sdk::Params &params, uint32_t n_input, uint32_t n_output);

/** A get_param name split into the parameter and the loop. */
struct LoopName {
  /** The parameter ("kp" of "kp[1]"). */
  std::string parameter;
  /** The loop (1 of "kp[1]"; 0 for a bare "kp"). */
  uint32_t loop = 0;
};

/** name as "parameter" or "parameter[k]" (k decimal digits); std::nullopt
 *  for any other form ("kp[", "kp[-1]", "kp[1]x"). */
std::optional<LoopName> parse_loop_name(const char *name);

/** The value of loop_name.loop in values (one per loop); throws, naming the
 *  loops there are, when the loop does not exist. */
double loop_value(const LoopName &loop_name, const std::vector<double> &values);

}  // namespace aidrl::prior_loops

#endif  // AIDRL_PRIOR_LOOPS_HPP
