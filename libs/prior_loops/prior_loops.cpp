/**
 * @file prior_loops.cpp
 * The loop layout of prior_loops.hpp.
 */
#include "prior_loops.hpp"

#include <aidrl/sdk/error.hpp>
#include <aidrl/sdk/format.hpp>

#include <algorithm>
#include <cstddef>
#include <string>

namespace aidrl::prior_loops {
namespace {

using aidrl::sdk::Error;
using aidrl::sdk::format_number;

[[noreturn]] void reject(const std::string &message) { throw Error(AIDRL_E_INVALID_ARG, message); }

std::string list_text(const std::vector<double> &values) {
  std::string text = "[";
  for (std::size_t i = 0; i < values.size(); ++i) text += (i == 0 ? "" : ", ") + format_number(values[i]);
  return text + "]";
}

/** "0 to 1": the valid indices of n things (n >= 1). */
std::string index_range(uint32_t n) { return "0 to " + std::to_string(n - 1); }

/** The output index of pairing[k], checked against n_output. The host has
 *  checked that every entry is a non-negative integer. */
uint32_t output_index(const std::vector<double> &entries, std::size_t k, uint32_t n_output) {
  const double j = entries[k];
  if (!(j >= 0.0 && j < static_cast<double>(n_output)))
    reject("pairing[" + std::to_string(k) + "] = " + format_number(j) +
           " is not an output index: the plant has n_output = " + std::to_string(n_output) + " (indices " +
           index_range(n_output) + ")");
  return static_cast<uint32_t>(j);
}

/** Throws unless every output drives exactly one input. With as many
 *  entries as outputs, an output used twice leaves another unused. */
void require_permutation(const std::vector<double> &entries, const std::vector<uint32_t> &outputs) {
  std::vector<int> uses(outputs.size(), 0);
  for (const uint32_t j : outputs) ++uses[j];
  const auto twice = std::find_if(uses.begin(), uses.end(), [](int n) { return n > 1; });
  if (twice == uses.end()) return;
  const auto unused = std::find(uses.begin(), uses.end(), 0);
  reject("pairing = " + list_text(entries) + " drives " + std::to_string(*twice) + " inputs from output " +
         std::to_string(twice - uses.begin()) + " and none from output " +
         std::to_string(unused - uses.begin()) +
         ": each output must drive exactly one input (a permutation of " +
         index_range(static_cast<uint32_t>(uses.size())) + ")");
}

}  // namespace

std::vector<double> per_loop(const char *name, const std::vector<double> &values, uint32_t n_input) {
  if (values.size() == 1) return std::vector<double>(n_input, values[0]);
  if (values.size() == n_input) return values;
  const std::string fix = ": give one value per loop (input), or a single value for all loops";
  if (values.empty()) reject(std::string(name) + " is empty" + fix);
  reject(std::string(name) + " has " + std::to_string(values.size()) +
         " values, but the plant has n_input = " + std::to_string(n_input) + fix);
}

std::vector<double> read_per_loop(const aidrl::sdk::Params &params, const char *name, uint32_t n_input) {
  return per_loop(name, params.list(name), n_input);
}

std::vector<uint32_t> pairing(const std::vector<double> &entries, uint32_t n_input, uint32_t n_output) {
  std::vector<uint32_t> outputs(n_input);
  if (entries.empty()) {
    for (uint32_t k = 0; k < n_input; ++k) outputs[k] = k;
    return outputs;
  }
  if (entries.size() != n_input)
    reject("pairing has " + std::to_string(entries.size()) + " entries, but the plant has n_input = " +
           std::to_string(n_input) + ": give one output index per input, or [] for output k driving input k");
  for (std::size_t k = 0; k < entries.size(); ++k) outputs[k] = output_index(entries, k, n_output);
  require_permutation(entries, outputs);
  return outputs;
}

std::vector<uint32_t> read_pairing(const aidrl::sdk::Params &params, uint32_t n_input, uint32_t n_output) {
  return pairing(params.list("pairing"), n_input, n_output);
}

std::optional<LoopName> parse_loop_name(const char *name) {
  const std::string text(name);
  const std::size_t open = text.find('[');
  if (open == std::string::npos) return LoopName{text, 0};
  if (open == 0 || text.size() < open + 3 || text.back() != ']') return std::nullopt;
  const std::string digits = text.substr(open + 1, text.size() - open - 2);
  if (digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
  return LoopName{text.substr(0, open), static_cast<uint32_t>(std::stoul(digits))};
}

double loop_value(const LoopName &loop_name, const std::vector<double> &values) {
  if (loop_name.loop < values.size()) return values[loop_name.loop];
  const std::string &p = loop_name.parameter;
  reject("no loop " + std::to_string(loop_name.loop) + " in '" + p + "[" + std::to_string(loop_name.loop) +
         "]': the prior has " + std::to_string(values.size()) + " loops (" + p + "[0] to " + p + "[" +
         std::to_string(values.size() - 1) + "])");
}

}  // namespace aidrl::prior_loops
