/**
 * @file mlp_description.hpp
 * The glue between the nn library's MLP and the SDK's PolicyDescription
 * (describe_policy(), plugin.h ABI 1.2): an nn::Mlp keeps each layer's W
 * column-major (out x in) and b in a flat parameter array, with its hidden
 * activation on every layer but the linear last one. Header-only, so
 * learner_state itself needs no nn: only a learner that includes this
 * header (and links aidrl::nn already) does.
 */
#ifndef AIDRL_LEARNER_STATE_MLP_DESCRIPTION_HPP
#define AIDRL_LEARNER_STATE_MLP_DESCRIPTION_HPP

#include <aidrl/plugin.h>

#include <aidrl/sdk/policy_description.hpp>
#include <cstddef>
#include <cstdint>

#include "nn/activation.hpp"
#include "nn/mlp.hpp"

namespace aidrl::learner_state {

/** plugin.h's AIDRL_ACTIVATION_* code of an nn hidden activation. */
inline int32_t activation_code(nn::Activation act) noexcept {
  return act == nn::Activation::kTanh ? AIDRL_ACTIVATION_TANH : AIDRL_ACTIVATION_RELU;
}

/** Replaces description's layers with those of mlp over params: the hidden
 *  layers with mlp's activation, then the output layer with
 *  output_activation (the learner's own squashing, or
 *  AIDRL_ACTIVATION_IDENTITY). head_rows > 0 keeps only the output layer's
 *  first head_rows outputs (a mean head stacked over a log-std head). */
template <class S>
void describe_mlp(sdk::PolicyDescription &description, const nn::Mlp<S> &mlp, const S *params,
                  int32_t output_activation, nn::Index head_rows = 0) {
  description.clear();
  const auto &layers = mlp.layers();
  for (std::size_t l = 0; l < layers.size(); ++l) {
    const nn::DenseLayout &layer = layers[l];
    const bool last = l + 1 == layers.size();
    const nn::Index rows = last && head_rows > 0 ? head_rows : layer.out;
    description.add_layer(static_cast<uint32_t>(layer.in), static_cast<uint32_t>(rows),
                          params + layer.w_offset, static_cast<std::size_t>(layer.out),
                          params + layer.b_offset,
                          last ? output_activation : activation_code(mlp.spec().activation));
  }
}

}  // namespace aidrl::learner_state

#endif  // AIDRL_LEARNER_STATE_MLP_DESCRIPTION_HPP
