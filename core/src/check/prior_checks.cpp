// The rows of a prior, created for the reference plant (instances.hpp):
// compute with valid and invalid arguments, determinism and finite inputs.
#include "instances.hpp"
#include "kind_checks.hpp"

#include <cmath>

namespace aidrl::check {

namespace {

// One compute's arguments, drawn inside the reference plant's ranges.
struct ComputeArgs {
  std::vector<double> x, y, r, u;
  ComputeArgs(Draws &draws, const aidrl_plant_info &info)
      : x(draws.uniform(info.state_min, info.state_max, info.n_state)),
        y(draws.uniform(info.output_min, info.output_max, info.n_output)),
        r(draws.uniform(info.output_min, info.output_max, info.n_output)),
        u(info.n_input, 0.0) {}
};

aidrl_status compute(const PriorInstance &p, Probe &probe, ComputeArgs &a) {
  probe.phase("compute");
  return p.api().compute(p.get(), a.x.data(), static_cast<uint32_t>(a.x.size()), a.y.data(),
                         static_cast<uint32_t>(a.y.size()), a.r.data(), static_cast<uint32_t>(a.r.size()),
                         a.u.data(), static_cast<uint32_t>(a.u.size()));
}

void must_reset(const PriorInstance &p, Probe &probe, const std::string &when) {
  probe.phase("reset");
  expect_ok("reset" + when, p.api().reset(p.get()), p);
}

// Each of x, y, r and u as NULL and one longer than it should be.
void compute_arguments(const PriorInstance &p, Probe &probe, ComputeArgs a) {
  const std::string names[4] = {"x", "y", "r", "u"};
  std::vector<double> *vectors[4] = {&a.x, &a.y, &a.r, &a.u};
  for (int k = 0; k < 4; ++k) {
    std::vector<double> kept = *vectors[k];
    vectors[k]->push_back(0.0);
    expect_status("compute with " + names[k] + " of length n + 1", compute(p, probe, a), AIDRL_E_INVALID_ARG,
                  p);
    *vectors[k] = kept;
    double *data[4] = {a.x.data(), a.y.data(), a.r.data(), a.u.data()};
    data[k] = nullptr;
    probe.phase("compute");
    const aidrl_status s = p.api().compute(
        p.get(), data[0], static_cast<uint32_t>(a.x.size()), data[1], static_cast<uint32_t>(a.y.size()),
        data[2], static_cast<uint32_t>(a.r.size()), data[3], static_cast<uint32_t>(a.u.size()));
    expect_status("compute with " + names[k] + " = NULL", s, AIDRL_E_INVALID_ARG, p);
  }
  expect_ok("compute", compute(p, probe, a), p);
}

void optional_arguments(const PriorInstance &p, Probe &probe) {
  if (p.api().get_param != nullptr) {
    probe.phase("get_param");
    double value = 0.0;
    expect_status("get_param with name = NULL", p.api().get_param(p.get(), nullptr, &value),
                  AIDRL_E_INVALID_ARG, p);
    expect_error("get_param of an unknown name", p.api().get_param(p.get(), "no_such_parameter", &value), p);
  }
  if (p.api().tune != nullptr) {
    probe.phase("tune");
    expect_status("tune with plant = NULL", p.api().tune(p.get(), nullptr), AIDRL_E_INVALID_ARG, p);
  }
}

}  // namespace

std::string prior_create(const Subject &subject, Probe &probe) {
  auto host = open_host(subject, probe);
  PriorInstance prior = make_prior(*host, probe);
  probe.phase("last_error");
  if (prior.api().last_error(prior.get()) == nullptr) fail("last_error() returned NULL; return \"\" instead");
  probe.phase("destroy");
  prior.destroy();
  probe.phase("destroy(NULL)");
  prior.api().destroy(nullptr);
  return "created for the reference plant (2 states, 1 output, 1 input) with the schema's defaults, "
         "destroyed; "
         "destroy(NULL) is a no-op";
}

std::string prior_invalid_arguments(const Subject &subject, Probe &probe) {
  auto host = open_host(subject, probe);
  PriorInstance prior = make_prior(*host, probe);
  must_reset(prior, probe, "");
  Draws draws(subject.seed);
  compute_arguments(prior, probe, ComputeArgs(draws, reference_plant_info()));
  optional_arguments(prior, probe);
  return "NULL pointers and wrong lengths refused with AIDRL_E_INVALID_ARG and a message";
}

std::string prior_call_order(const Subject &subject, Probe &probe) {
  auto host = open_host(subject, probe);
  PriorInstance prior = make_prior(*host, probe);
  Draws draws(subject.seed);
  ComputeArgs args(draws, reference_plant_info());
  expect_ok("compute before the first reset (allowed: [after create])", compute(prior, probe, args), prior);
  must_reset(prior, probe, "");
  must_reset(prior, probe, " a second time");
  expect_ok("compute after reset", compute(prior, probe, args), prior);
  return "compute before and after reset, reset twice";
}

namespace {

// The inputs of 3 episodes of 40 computes on drawn arguments.
std::vector<double> prior_run(const PriorInstance &p, Probe &probe, uint64_t seed) {
  Draws draws(seed);
  std::vector<double> out;
  for (int episode = 0; episode < 3; ++episode) {
    must_reset(p, probe, "");
    for (int k = 0; k < 40; ++k) {
      ComputeArgs a(draws, reference_plant_info());
      expect_ok("compute", compute(p, probe, a), p);
      out.insert(out.end(), a.u.begin(), a.u.end());
    }
  }
  return out;
}

}  // namespace

std::string prior_determinism(const Subject &subject, Probe &probe) {
  auto host = open_host(subject, probe);
  PriorInstance first = make_prior(*host, probe);
  const std::vector<double> a = prior_run(first, probe, subject.seed);
  const std::vector<double> again = prior_run(first, probe, subject.seed);
  PriorInstance second = make_prior(*host, probe);
  const std::vector<double> b = prior_run(second, probe, subject.seed);
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] != again[i] || a[i] != b[i])
      fail("compute " + std::to_string(i + 1) + " gave u = " + number(a[i]) + ", then " + number(again[i]) +
           " after reset, and " + number(b[i]) +
           " in a second instance; the same inputs after reset must give the same output");
  }
  return "the same arguments after reset give the same inputs, in one instance and in another";
}

std::string prior_finite(const Subject &subject, Probe &probe) {
  auto host = open_host(subject, probe);
  PriorInstance prior = make_prior(*host, probe);
  const std::vector<double> u = prior_run(prior, probe, subject.seed);
  for (std::size_t i = 0; i < u.size(); ++i)
    if (!std::isfinite(u[i])) fail("compute " + std::to_string(i + 1) + " gave u = " + number(u[i]));
  return std::to_string(u.size()) +
         " computes for states, outputs and set points inside their ranges: every "
         "input finite";
}

}  // namespace aidrl::check
