/**
 * @file policy_description.hpp
 * The storage behind a learner's describe_policy() (plugin.h, ABI 1.2): the
 * row-major double weights and biases of each dense layer, their
 * aidrl_dense_layer structs and the pointer array the aidrl_policy_network
 * points to. The ABI lends the host these arrays until the next call on the
 * instance, so the learner keeps one PolicyDescription as a member and
 * refills it on every describe_policy().
 *
 * Networks usually keep W column-major in float (the nn library's layout);
 * add_layer() converts from any such layout, so the SDK needs no network
 * library:
 *
 *     description_.clear();
 *     description_.add_layer(n_in, n_hidden, w1, n_hidden, b1, AIDRL_ACTIVATION_TANH);
 *     description_.add_layer(n_hidden, n_action, w2, n_action, b2, AIDRL_ACTIVATION_IDENTITY);
 *     description_.fill(policy, AIDRL_PRECISION_FLOAT32);
 */
#ifndef AIDRL_SDK_POLICY_DESCRIPTION_HPP
#define AIDRL_SDK_POLICY_DESCRIPTION_HPP

#include <aidrl/plugin.h>

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace aidrl::sdk {

/** The layers of one policy description and the structs that point at them. */
class PolicyDescription {
 public:
  /** Forgets every layer; pointers handed out before become invalid. */
  void clear() {
    layers_.clear();
    structs_.clear();
    pointers_.clear();
  }

  /** Appends the layer out = activation(W in + b), W of n_out x n_in read
   *  column-major with column stride ld (W(o, i) = w[o + i*ld], ld >= n_out)
   *  and b of n_out values. An ld above n_out takes the first n_out rows of
   *  a taller matrix (a mean head stacked over a log-std head). Every value
   *  converts exactly: float and double both fit a double. */
  template <class Real>
  void add_layer(uint32_t n_in, uint32_t n_out, const Real *w, std::size_t ld, const Real *b,
                 int32_t activation) {
    Layer layer{n_in, n_out, activation, std::vector<double>(std::size_t(n_in) * n_out), {}};
    for (uint32_t o = 0; o < n_out; ++o)
      for (uint32_t i = 0; i < n_in; ++i)
        layer.weights[std::size_t(o) * n_in + i] = static_cast<double>(w[o + std::size_t(i) * ld]);
    layer.bias.assign(b, b + n_out);
    layers_.push_back(std::move(layer));
  }

  /** Number of layers added since the last clear(). */
  std::size_t size() const noexcept { return layers_.size(); }

  /** Points policy (a struct of this plugin's sizeof, as the table wrapper
   *  of plugin_table.hpp hands it) at the layers: n_layers, layers,
   *  precision (AIDRL_PRECISION_*) and reserved0. The structs and pointers
   *  stay valid until the next clear(), add_layer() or fill(). */
  void fill(aidrl_policy_network &policy, int32_t precision) {
    structs_.clear();
    pointers_.clear();
    structs_.reserve(layers_.size());  // no reallocation below: pointers_ keeps addresses
    for (const Layer &l : layers_) {
      aidrl_dense_layer s{};
      s.struct_size = sizeof s;
      s.n_in = l.n_in;
      s.n_out = l.n_out;
      s.activation = l.activation;
      s.weights = l.weights.data();
      s.bias = l.bias.data();
      structs_.push_back(s);
      pointers_.push_back(&structs_.back());
    }
    policy.n_layers = static_cast<uint32_t>(layers_.size());
    policy.layers = pointers_.data();
    policy.precision = precision;
    policy.reserved0 = 0;
  }

 private:
  /** One layer's shape and values (weights row-major, n_out x n_in). */
  struct Layer {
    uint32_t n_in, n_out;
    int32_t activation;
    std::vector<double> weights, bias;
  };

  std::vector<Layer> layers_;
  std::vector<aidrl_dense_layer> structs_;
  std::vector<const aidrl_dense_layer *> pointers_;
};

}  // namespace aidrl::sdk

#endif  // AIDRL_SDK_POLICY_DESCRIPTION_HPP
