#include "instances.hpp"

#include <aidrl/core/errors.hpp>
#include <aidrl/sdk/plant_info.hpp>

namespace aidrl::check {

namespace {

/// The plant info a prior is created for: two states, one output, one
/// input, a simulator, sample time 1 s (priors are checked without a plant).
struct ReferencePlant {
  static constexpr const char *kStateNames[2] = {"x1", "x2"}, *kStateUnits[2] = {"m", "m"};
  static constexpr const char *kOutputNames[1] = {"y1"}, *kOutputUnits[1] = {"m"};
  static constexpr const char *kInputNames[1] = {"u1"}, *kInputUnits[1] = {"A"};
  sdk::PlantInfoStore<2, 1, 1> store;

  ReferencePlant() {
    store.input_max[0] = 12.0;
    store.state_max[0] = store.state_max[1] = 30.0;
    store.output_max[0] = 30.0;
    store.link(AIDRL_PLANT_FLAG_SIMULATOR, 1.0,
               {kStateNames, kStateUnits, kOutputNames, kOutputUnits, kInputNames, kInputUnits});
  }
};

template <class Instance>
Instance created(Instance instance) {
  if (!instance.ok())
    fail("create failed with " + std::string(status_name(instance.status())) + ": " + instance.error());
  return instance;
}

}  // namespace

const aidrl_plant_info &reference_plant_info() {
  static const ReferencePlant plant;
  return plant.store.info;
}

aidrl_learner_config reference_learner_config(uint64_t seed) {
  aidrl_learner_config c{};
  c.struct_size = sizeof c;
  c.n_obs = 3;
  c.n_action = 1;
  c.residual = 1;
  c.seed = seed;
  c.steps_per_update = 64;
  return c;
}

PlantInstance make_plant(PluginHost &host, Probe &probe) {
  probe.phase("create");
  return created(host.create_plant());
}

PriorInstance make_prior(PluginHost &host, Probe &probe) {
  probe.phase("create");
  return created(host.create_prior(reference_plant_info()));
}

LearnerInstance make_learner(PluginHost &host, Probe &probe, uint64_t seed) {
  probe.phase("create");
  return created(host.create_learner(reference_learner_config(seed)));
}

// ---------------------------------------------------------------- plants

CheckedPlant::CheckedPlant(PluginHost &host, Probe &probe)
    : probe_(probe), instance_(make_plant(host, probe)) {
  probe_.phase("info");
  info_ = instance_.api().info(instance_.get());
  if (info_ == nullptr) fail("info() returned NULL (see the plant_info row)");
  const bool arrays = info_->input_min && info_->input_max && info_->input_safe && info_->state_min &&
                      info_->state_max && info_->output_min && info_->output_max;
  if (info_->struct_size < AIDRL_PLANT_INFO_SIZE_V1_0 || !arrays || info_->n_state == 0 ||
      info_->n_output == 0 || info_->n_input == 0)
    fail("info() is not usable (see the plant_info row)");
  x.assign(info_->n_state, 0.0);
  y.assign(info_->n_output, 0.0);
  u_applied.assign(info_->n_input, 0.0);
}

std::vector<double> CheckedPlant::nominal_start() const {
  std::vector<double> x0(info_->n_state);
  for (uint32_t i = 0; i < info_->n_state; ++i) x0[i] = 0.5 * (info_->state_min[i] + info_->state_max[i]);
  return x0;
}

aidrl_status CheckedPlant::reset(uint64_t seed, const double *x0) {
  probe_.phase("reset");
  return api().reset(get(), seed, x0, x0 != nullptr ? info_->n_state : 0, x.data(), y.data());
}

aidrl_status CheckedPlant::step(const std::vector<double> &u) {
  probe_.phase("step");
  return api().step(get(), u.data(), static_cast<uint32_t>(u.size()), x.data(), y.data(), u_applied.data());
}

void CheckedPlant::must_reset(uint64_t seed, const double *x0) {
  expect_ok(x0 != nullptr ? "reset from a given state" : "reset without a state", reset(seed, x0), *this);
}

void CheckedPlant::must_step(const std::vector<double> &u) { expect_ok("step", step(u), *this); }

void CheckedPlant::destroy() {
  probe_.phase("destroy");
  instance_.destroy();
}

// ---------------------------------------------------------------- learners

CheckedLearner::CheckedLearner(PluginHost &host, Probe &probe, uint64_t seed)
    : probe_(probe), instance_(make_learner(host, probe, seed)) {}

std::vector<double> CheckedLearner::act(const std::vector<double> &obs, bool explore) {
  probe_.phase("act");
  std::vector<double> action(reference_learner_config(0).n_action, 0.0);
  expect_ok(explore ? "act (exploring)" : "act (mean action)",
            api().act(get(), obs.data(), static_cast<uint32_t>(obs.size()), explore ? 1 : 0, action.data(),
                      static_cast<uint32_t>(action.size())),
            *this);
  return action;
}

void CheckedLearner::observe(double reward, const std::vector<double> &next_obs) {
  probe_.phase("observe");
  expect_ok("observe",
            api().observe(get(), reward, next_obs.data(), static_cast<uint32_t>(next_obs.size()), 0, 0),
            *this);
}

std::vector<double> CheckedLearner::update(std::vector<std::string> *names) {
  probe_.phase("update");
  aidrl_learner_stats stats{};
  stats.struct_size = sizeof stats;
  expect_ok("update", api().update(get(), &stats), *this);
  if (stats.count > 0 && (stats.names == nullptr || stats.values == nullptr))
    fail("update reported " + std::to_string(stats.count) + " statistics but NULL names or values");
  if (names != nullptr) names->clear();
  for (uint32_t i = 0; i < stats.count && names != nullptr; ++i)
    names->push_back(stats.names[i] != nullptr ? stats.names[i] : "");
  return std::vector<double>(stats.values, stats.values + stats.count);
}

std::vector<unsigned char> CheckedLearner::save() {
  probe_.phase("state_size");
  uint64_t size = 0;
  expect_ok("state_size", api().state_size(get(), &size), *this);
  if (size == 0 || size > (uint64_t{1} << 32)) fail("state_size reported " + std::to_string(size) + " bytes");
  std::vector<unsigned char> blob(size);
  uint64_t written = 0;
  probe_.phase("save_state");
  expect_ok("save_state", api().save_state(get(), blob.data(), size, &written), *this);
  if (written == 0 || written > size)
    fail("save_state wrote " + std::to_string(written) +
         " bytes into a buffer of state_size() = " + std::to_string(size));
  blob.resize(written);
  return blob;
}

aidrl_status CheckedLearner::load(const std::vector<unsigned char> &blob, std::size_t len) {
  probe_.phase("load_state");
  return api().load_state(get(), blob.data(), len);
}

// ---------------------------------------------------------------- draws

Draws::Draws(uint64_t seed) : random_(seed) {}

double Draws::uniform(double lo, double hi) { return random_.uniform(lo, hi); }

std::vector<double> Draws::uniform(const double *lo, const double *hi, uint32_t n) {
  std::vector<double> v(n);
  for (uint32_t i = 0; i < n; ++i) v[i] = uniform(lo[i], hi[i]);
  return v;
}

std::vector<double> Draws::uniform(uint32_t n, double lo, double hi) {
  std::vector<double> v(n);
  for (uint32_t i = 0; i < n; ++i) v[i] = uniform(lo, hi);
  return v;
}

}  // namespace aidrl::check
