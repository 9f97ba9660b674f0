/**
 * @file plugin_table.hpp
 * The function-table boilerplate of a plugin, in the manner of CLAP's
 * helpers: a plugin writes one C++ class, and plant_api<>(), prior_api<>()
 * or learner_api<>() make the aidrl_*_api table around it. The SDK owns the
 * opaque instance (the class's object and the text of the last failed
 * call) and supplies create, destroy and last_error. Every function of the
 * table
 *  - maps exceptions to a status and last_error text (see guarded()),
 *  - refuses a NULL pointer or a wrong length with AIDRL_E_INVALID_ARG
 *    ("u is NULL", "x0: length 3, expected 2") before the class is called,
 *    checked against the instance's sizes (the plant's info, the prior's
 *    plant info, the learner's n_obs()/n_action()),
 *  - enforces the state tags of plugin.h: a plant's step before its first
 *    successful reset, and a learner's observe without an open transition
 *    (an exploring act since the last observe, update or load_state),
 *    return AIDRL_E_BAD_STATE.
 * So a class checks only what the values mean, never the arguments' shape.
 *
 * What the classes provide; a member marked optional is detected, and the
 * table entry is NULL when the class lacks it:
 *
 *     Plant(const aidrl_host *host);               // throws Error on bad parameters
 *       const aidrl_plant_info &info() const;
 *       void reset(uint64_t seed, const double *x0, double *x, double *y);   // x0: NULL or n_state
 *       void step(const double *u, double *x, double *y, double *u_applied);
 *       optional: void safe_stop();  void set_param(const char *name, double value);
 *     Prior(const aidrl_host *host, const aidrl_plant_info &plant);
 *       void reset();  void compute(const double *x, const double *y, const double *r, double *u);
 *       optional: void tune(const aidrl_tuning_plant &plant);  double get_param(const char *name);
 *                 void describe_law(aidrl_prior_law &law);     // ABI 1.2, see below
 *     Learner(const aidrl_host *host, const aidrl_learner_config &config);
 *       uint32_t n_obs() const;  uint32_t n_action() const;
 *       void act(const double *obs, bool explore, double *action);
 *       void observe(double reward, const double *next_obs, bool terminated, bool truncated);
 *       void update(aidrl_learner_stats *stats);   // stats may be NULL
 *       uint64_t state_size();
 *       uint64_t save_state(void *buf, uint64_t cap);   // returns the bytes written
 *       void load_state(const void *buf, uint64_t len);  // buf NULL only when len is 0
 *       optional: void describe_policy(aidrl_policy_network &policy);   // ABI 1.2, see below
 *
 * describe_law and describe_policy fill a zeroed struct of the plugin's own
 * sizeof (struct_size set; law_description.hpp and policy_description.hpp
 * keep the arrays alive); the wrapper first refuses a NULL struct or a host
 * struct_size below the ABI 1.2 size, and after a successful call copies
 * exactly the members the host's struct_size covers, never struct_size. A
 * call that throws leaves the host's struct untouched.
 *
 * and the plugin's whole export:
 *
 *     constexpr aidrl_plant_api kApi = aidrl::sdk::plant_api<Tank>();
 *     constexpr aidrl_plugin_descriptor kDescriptor = aidrl::sdk::make_descriptor(
 *         AIDRL_KIND_PLANT, "tank", "1.0.0", "One tank with a pump", kSchema, &kApi);
 *     AIDRL_SDK_ENTRY(kDescriptor)
 */
#ifndef AIDRL_SDK_PLUGIN_TABLE_HPP
#define AIDRL_SDK_PLUGIN_TABLE_HPP

#include <aidrl/plugin.h>
#include <aidrl/sdk/error.hpp>
#include <aidrl/sdk/struct_size.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <type_traits>
#include <utility>

namespace aidrl::sdk {

/** @cond */
namespace detail {

// ---- detection of the optional members

template <class T, class = void>
struct has_safe_stop : std::false_type {};
template <class T>
struct has_safe_stop<T, std::void_t<decltype(std::declval<T &>().safe_stop())>> : std::true_type {};

template <class T>
using set_param_call = decltype(std::declval<T &>().set_param(std::declval<const char *>(), 0.0));
template <class T, class = void>
struct has_set_param : std::false_type {};
template <class T>
struct has_set_param<T, std::void_t<set_param_call<T>>> : std::true_type {};

template <class T>
using tune_call = decltype(std::declval<T &>().tune(std::declval<const aidrl_tuning_plant &>()));
template <class T, class = void>
struct has_tune : std::false_type {};
template <class T>
struct has_tune<T, std::void_t<tune_call<T>>> : std::true_type {};

template <class T>
using get_param_call =
    decltype(static_cast<double>(std::declval<T &>().get_param(std::declval<const char *>())));
template <class T, class = void>
struct has_get_param : std::false_type {};
template <class T>
struct has_get_param<T, std::void_t<get_param_call<T>>> : std::true_type {};

template <class T>
using describe_law_call = decltype(std::declval<T &>().describe_law(std::declval<aidrl_prior_law &>()));
template <class T, class = void>
struct has_describe_law : std::false_type {};
template <class T>
struct has_describe_law<T, std::void_t<describe_law_call<T>>> : std::true_type {};

template <class T>
using describe_policy_call =
    decltype(std::declval<T &>().describe_policy(std::declval<aidrl_policy_network &>()));
template <class T, class = void>
struct has_describe_policy : std::false_type {};
template <class T>
struct has_describe_policy<T, std::void_t<describe_policy_call<T>>> : std::true_type {};

// ---- the host-owned description structs of ABI 1.2

/** Throws AIDRL_E_INVALID_ARG unless the host's struct_size covers every
 *  member of the struct in ABI 1.2 (size_v1_2, an AIDRL_<STRUCT>_SIZE_V1_2
 *  constant): an older host cannot ask for a description at all. */
inline void require_v1_2_size(const char *where, uint32_t struct_size, std::size_t size_v1_2) {
  if (struct_size < size_v1_2)
    throw Error(AIDRL_E_INVALID_ARG, std::string(where) + " has struct_size " + std::to_string(struct_size) +
                                         ", below the " + std::to_string(size_v1_2) +
                                         " bytes of ABI 1.2 (a host sets it to its own sizeof)");
}

/** Copies each of members from from into to where to's struct_size covers
 *  it, member by member, so that a host struct of any size gets what it has
 *  room for and nothing past it. */
template <class Struct, class... Members>
void copy_covered(Struct &to, const Struct &from, Members Struct::*...members) noexcept {
  ((has_member(&to, members) ? void(to.*members = from.*members) : void()), ...);
}

/** Every member of aidrl_prior_law but struct_size, from own into host. */
inline void copy_law(aidrl_prior_law &host, const aidrl_prior_law &own) noexcept {
  using L = aidrl_prior_law;
  copy_covered(host, own, &L::form, &L::n_loops, &L::anti_windup, &L::pairing, &L::kp, &L::ki, &L::u0,
               &L::u_min, &L::u_max, &L::start_input, &L::tracking_gain, &L::sample_time_s, &L::clamp,
               &L::reserved0);
}

/** Every member of aidrl_policy_network but struct_size, from own into host. */
inline void copy_policy(aidrl_policy_network &host, const aidrl_policy_network &own) noexcept {
  using P = aidrl_policy_network;
  copy_covered(host, own, &P::n_layers, &P::layers, &P::precision, &P::reserved0);
}

/** What last_error() returns for a NULL instance (a host bug). */
constexpr const char *kNullInstance = "the instance is NULL";

/** The host services every create() receives: present and ABI 1.0 sized. */
inline void check_host(const aidrl_host *host) {
  check_not_null("host", host);
  require_v1_0_size("aidrl_host", host->struct_size, AIDRL_HOST_SIZE_V1_0);
}

/** The SDK's instance behind the opaque pointer of the ABI. The ABI's
 *  struct (aidrl_plant, ...) is never defined: the host only holds the
 *  pointer, which round-trips through it unchanged. */
template <class Instance, class Opaque>
Instance *instance_of(Opaque *opaque) noexcept {
  return reinterpret_cast<Instance *>(opaque);
}

/** Runs body(instance) under guarded(); AIDRL_OK when it returns.
 *  A NULL instance has nowhere to keep a message: AIDRL_E_INVALID_ARG. */
template <class Instance, class Opaque, class Body>
aidrl_status run_on(Opaque *opaque, Body &&body) noexcept {
  if (opaque == nullptr) return AIDRL_E_INVALID_ARG;
  Instance &instance = *instance_of<Instance>(opaque);
  return guarded(instance.last_error, [&] {
    body(instance);
    return aidrl_status{AIDRL_OK};
  });
}

/** last_error() of any kind. */
template <class Instance, class Opaque>
const char *last_error_of(Opaque *opaque) noexcept {
  return opaque == nullptr ? kNullInstance : instance_of<Instance>(opaque)->last_error.c_str();
}

// ---- plants

template <class Plant>
struct PlantTable {
  static_assert(std::is_same_v<decltype(std::declval<const Plant &>().info()), const aidrl_plant_info &>,
                "Plant::info() const must return const aidrl_plant_info &");

  /** The instance: the plant, its last error, its sizes and whether an
   *  episode has started. */
  struct Instance {
    explicit Instance(const aidrl_host *host)
        : plant(host),
          n_state(plant.info().n_state),
          n_output(plant.info().n_output),
          n_input(plant.info().n_input) {}
    Plant plant;
    std::string last_error;
    uint32_t n_state, n_output, n_input;
    bool started = false;  ///< a reset has succeeded: step is allowed
  };

  template <class Body>
  static aidrl_status run(aidrl_plant *p, Body &&body) noexcept {
    return run_on<Instance>(p, body);
  }

  static aidrl_status create(const aidrl_host *host, aidrl_plant **out, char *err,
                             uint32_t err_cap) noexcept {
    return guarded_create(out, err, err_cap, [&] {
      check_host(host);
      return reinterpret_cast<aidrl_plant *>(new Instance(host));
    });
  }
  static void destroy(aidrl_plant *p) noexcept { delete instance_of<Instance>(p); }
  static const char *last_error(aidrl_plant *p) noexcept { return last_error_of<Instance>(p); }
  static const aidrl_plant_info *info(aidrl_plant *p) noexcept {
    if (p == nullptr) return nullptr;
    Instance &i = *instance_of<Instance>(p);
    try {
      return &i.plant.info();
    } catch (...) {  // an info() that throws breaks its contract: no info
      return nullptr;
    }
  }
  static aidrl_status reset(aidrl_plant *p, uint64_t seed, const double *x0, uint32_t nx, double *x,
                            double *y) noexcept {
    return run(p, [&](Instance &i) {
      if (x0 != nullptr) check_length("x0", nx, i.n_state);
      check_output("x", x, i.n_state);
      check_output("y", y, i.n_output);
      i.plant.reset(seed, x0, x, y);
      i.started = true;
    });
  }
  static aidrl_status step(aidrl_plant *p, const double *u, uint32_t nu, double *x, double *y,
                           double *u_applied) noexcept {
    return run(p, [&](Instance &i) {
      if (!i.started)
        throw Error(AIDRL_E_BAD_STATE, "step before the first reset: start an episode with reset first");
      check_array("u", u, nu, i.n_input);
      check_output("x", x, i.n_state);
      check_output("y", y, i.n_output);
      check_output("u_applied", u_applied, i.n_input);
      i.plant.step(u, x, y, u_applied);
    });
  }
  static aidrl_status safe_stop(aidrl_plant *p) noexcept {
    return run(p, [](Instance &i) { i.plant.safe_stop(); });
  }
  static aidrl_status set_param(aidrl_plant *p, const char *name, double value) noexcept {
    return run(p, [&](Instance &i) {
      check_not_null("name", name);
      i.plant.set_param(name, value);
    });
  }
};

// ---- priors

template <class Prior>
struct PriorTable {
  /** The instance: the prior, its last error and the plant's sizes. */
  struct Instance {
    Instance(const aidrl_host *host, const aidrl_plant_info &plant)
        : prior(host, plant), n_state(plant.n_state), n_output(plant.n_output), n_input(plant.n_input) {}
    Prior prior;
    std::string last_error;
    uint32_t n_state, n_output, n_input;
  };

  template <class Body>
  static aidrl_status run(aidrl_prior *p, Body &&body) noexcept {
    return run_on<Instance>(p, body);
  }

  static aidrl_status create(const aidrl_host *host, const aidrl_plant_info *plant, aidrl_prior **out,
                             char *err, uint32_t err_cap) noexcept {
    return guarded_create(out, err, err_cap, [&] {
      check_host(host);
      check_not_null("plant info", plant);
      require_v1_0_size("aidrl_plant_info", plant->struct_size, AIDRL_PLANT_INFO_SIZE_V1_0);
      return reinterpret_cast<aidrl_prior *>(new Instance(host, *plant));
    });
  }
  static void destroy(aidrl_prior *p) noexcept { delete instance_of<Instance>(p); }
  static const char *last_error(aidrl_prior *p) noexcept { return last_error_of<Instance>(p); }
  static aidrl_status reset(aidrl_prior *p) noexcept {
    return run(p, [](Instance &i) { i.prior.reset(); });
  }
  static aidrl_status compute(aidrl_prior *p, const double *x, uint32_t nx, const double *y, uint32_t ny,
                              const double *r, uint32_t nr, double *u, uint32_t nu) noexcept {
    return run(p, [&](Instance &i) {
      check_array("x", x, nx, i.n_state);
      check_array("y", y, ny, i.n_output);
      check_array("r", r, nr, i.n_output);
      check_array("u", u, nu, i.n_input);
      i.prior.compute(x, y, r, u);
    });
  }
  static aidrl_status tune(aidrl_prior *p, const aidrl_tuning_plant *plant) noexcept {
    return run(p, [&](Instance &i) {
      check_not_null("tuning plant", plant);
      require_v1_0_size("aidrl_tuning_plant", plant->struct_size, AIDRL_TUNING_PLANT_SIZE_V1_0);
      i.prior.tune(*plant);
    });
  }
  static aidrl_status get_param(aidrl_prior *p, const char *name, double *value) noexcept {
    return run(p, [&](Instance &i) {
      check_not_null("name", name);
      check_not_null("value", value);
      *value = i.prior.get_param(name);
    });
  }
  static aidrl_status describe_law(aidrl_prior *p, aidrl_prior_law *law) noexcept {
    return run(p, [&](Instance &i) {
      check_not_null("law", law);
      require_v1_2_size("aidrl_prior_law", law->struct_size, AIDRL_PRIOR_LAW_SIZE_V1_2);
      aidrl_prior_law own{};
      own.struct_size = sizeof own;
      i.prior.describe_law(own);
      copy_law(*law, own);
    });
  }
};

// ---- learners

template <class Learner>
struct LearnerTable {
  /** The instance: the learner, its last error, its sizes and whether a
   *  transition is open (begun by an exploring act, not yet observed). */
  struct Instance {
    Instance(const aidrl_host *host, const aidrl_learner_config &config)
        : learner(host, config), n_obs(learner.n_obs()), n_action(learner.n_action()) {}
    Learner learner;
    std::string last_error;
    uint32_t n_obs, n_action;
    bool transition_open = false;
  };

  template <class Body>
  static aidrl_status run(aidrl_learner *l, Body &&body) noexcept {
    return run_on<Instance>(l, body);
  }

  static aidrl_status create(const aidrl_host *host, const aidrl_learner_config *config, aidrl_learner **out,
                             char *err, uint32_t err_cap) noexcept {
    return guarded_create(out, err, err_cap, [&] {
      check_host(host);
      check_not_null("config", config);
      require_v1_0_size("aidrl_learner_config", config->struct_size, AIDRL_LEARNER_CONFIG_SIZE_V1_0);
      return reinterpret_cast<aidrl_learner *>(new Instance(host, *config));
    });
  }
  static void destroy(aidrl_learner *l) noexcept { delete instance_of<Instance>(l); }
  static const char *last_error(aidrl_learner *l) noexcept { return last_error_of<Instance>(l); }
  static aidrl_status act(aidrl_learner *l, const double *obs, uint32_t no, int32_t explore, double *action,
                          uint32_t na) noexcept {
    return run(l, [&](Instance &i) {
      check_array("obs", obs, no, i.n_obs);
      check_array("action", action, na, i.n_action);
      i.learner.act(obs, explore != 0, action);
      if (explore != 0) i.transition_open = true;
    });
  }
  static aidrl_status observe(aidrl_learner *l, double reward, const double *next_obs, uint32_t no,
                              int32_t terminated, int32_t truncated) noexcept {
    return run(l, [&](Instance &i) {
      if (!i.transition_open)
        throw Error(AIDRL_E_BAD_STATE,
                    "observe without an open transition: call act with explore = 1 before each observe");
      check_array("next_obs", next_obs, no, i.n_obs);
      i.learner.observe(reward, next_obs, terminated != 0, truncated != 0);
      i.transition_open = false;
    });
  }
  static aidrl_status update(aidrl_learner *l, aidrl_learner_stats *stats) noexcept {
    return run(l, [&](Instance &i) {
      i.learner.update(stats);
      i.transition_open = false;  // update drops a transition left open
    });
  }
  static aidrl_status state_size(aidrl_learner *l, uint64_t *bytes) noexcept {
    return run(l, [&](Instance &i) {
      check_not_null("bytes", bytes);
      *bytes = i.learner.state_size();
    });
  }
  static aidrl_status save_state(aidrl_learner *l, void *buf, uint64_t cap, uint64_t *written) noexcept {
    return run(l, [&](Instance &i) {
      check_output("buf", buf, cap != 0 ? 1u : 0u);  // NULL only with nothing to write into
      check_not_null("written", written);
      *written = 0;
      const uint64_t n = i.learner.save_state(buf, cap);
      if (n > cap)
        throw Error(AIDRL_E_INTERNAL, "save_state reported " + std::to_string(n) +
                                          " bytes written into a buffer of " + std::to_string(cap) +
                                          " (a bug in the learner)");
      *written = n;
    });
  }
  static aidrl_status load_state(aidrl_learner *l, const void *buf, uint64_t len) noexcept {
    return run(l, [&](Instance &i) {
      check_output("buf", buf, len != 0 ? 1u : 0u);  // an empty blob may be NULL
      i.learner.load_state(buf, len);
      i.transition_open = false;  // a loaded state starts between transitions, as the host does
    });
  }
  static aidrl_status describe_policy(aidrl_learner *l, aidrl_policy_network *policy) noexcept {
    return run(l, [&](Instance &i) {
      check_not_null("policy", policy);
      require_v1_2_size("aidrl_policy_network", policy->struct_size, AIDRL_POLICY_NETWORK_SIZE_V1_2);
      aidrl_policy_network own{};
      own.struct_size = sizeof own;
      i.learner.describe_policy(own);
      copy_policy(*policy, own);
    });
  }
};

}  // namespace detail
/** @endcond */

/** The aidrl_plant_api of class Plant (see the file comment); safe_stop and
 *  set_param are NULL unless Plant has them. */
template <class Plant>
constexpr aidrl_plant_api plant_api() {
  using T = detail::PlantTable<Plant>;
  aidrl_plant_api api{};
  api.struct_size = sizeof(aidrl_plant_api);
  api.create = &T::create;
  api.destroy = &T::destroy;
  api.last_error = &T::last_error;
  api.info = &T::info;
  api.reset = &T::reset;
  api.step = &T::step;
  if constexpr (detail::has_safe_stop<Plant>::value) api.safe_stop = &T::safe_stop;
  if constexpr (detail::has_set_param<Plant>::value) api.set_param = &T::set_param;
  return api;
}

/** The aidrl_prior_api of class Prior; tune, get_param and describe_law
 *  are NULL unless Prior has them. */
template <class Prior>
constexpr aidrl_prior_api prior_api() {
  using T = detail::PriorTable<Prior>;
  aidrl_prior_api api{};
  api.struct_size = sizeof(aidrl_prior_api);
  api.create = &T::create;
  api.destroy = &T::destroy;
  api.last_error = &T::last_error;
  api.reset = &T::reset;
  api.compute = &T::compute;
  if constexpr (detail::has_tune<Prior>::value) api.tune = &T::tune;
  if constexpr (detail::has_get_param<Prior>::value) api.get_param = &T::get_param;
  if constexpr (detail::has_describe_law<Prior>::value) api.describe_law = &T::describe_law;
  return api;
}

/** The aidrl_learner_api of class Learner (every member is required but
 *  describe_policy, which is NULL unless Learner has it). */
template <class Learner>
constexpr aidrl_learner_api learner_api() {
  using T = detail::LearnerTable<Learner>;
  aidrl_learner_api api{};
  api.struct_size = sizeof(aidrl_learner_api);
  api.create = &T::create;
  api.destroy = &T::destroy;
  api.last_error = &T::last_error;
  api.act = &T::act;
  api.observe = &T::observe;
  api.update = &T::update;
  api.state_size = &T::state_size;
  api.save_state = &T::save_state;
  api.load_state = &T::load_state;
  if constexpr (detail::has_describe_policy<Learner>::value) api.describe_policy = &T::describe_policy;
  return api;
}

/** The descriptor of a plugin of kind (AIDRL_KIND_*) with the given schema
 *  (from schema_of()) and function table api (from plant_api() etc.), both
 *  static. */
template <std::size_t N>
constexpr aidrl_plugin_descriptor make_descriptor(int32_t kind, const char *name, const char *version,
                                                  const char *description,
                                                  const std::array<const aidrl_param_info *, N> &schema,
                                                  const void *api) {
  return {sizeof(aidrl_plugin_descriptor),
          AIDRL_ABI_MAJOR,
          AIDRL_ABI_MINOR,
          kind,
          name,
          version,
          description,
          static_cast<uint32_t>(N),
          N == 0 ? nullptr : schema.data(),
          api};
}

/** The descriptor of a plugin without parameters. */
constexpr aidrl_plugin_descriptor make_descriptor(int32_t kind, const char *name, const char *version,
                                                  const char *description, const void *api) {
  return make_descriptor(kind, name, version, description, std::array<const aidrl_param_info *, 0>{}, api);
}

}  // namespace aidrl::sdk

/** Defines the plugin's one exported symbol, aidrl_plugin_entry_v1(),
 *  returning &descriptor (a static aidrl_plugin_descriptor). Use once, at
 *  namespace scope. */
#define AIDRL_SDK_ENTRY(descriptor)                                                          \
  extern "C" const aidrl_plugin_descriptor *aidrl_plugin_entry_v1(uint32_t host_abi_minor) { \
    (void)host_abi_minor; /* ABI 1.0 has nothing to leave out for an older host */           \
    return &(descriptor);                                                                    \
  }

#endif  // AIDRL_SDK_PLUGIN_TABLE_HPP
