/**
 * @file plant_info.hpp
 * A plant's aidrl_plant_info together with the arrays it points to, so a
 * plant sets numbers and calls link() once instead of wiring every pointer.
 */
#ifndef AIDRL_SDK_PLANT_INFO_HPP
#define AIDRL_SDK_PLANT_INFO_HPP

#include <aidrl/plugin.h>

#include <cstddef>
#include <cstdint>

namespace aidrl::sdk {

/** Names and units of a plant's states, outputs and inputs, as static
 *  arrays (string literals), for PlantInfoStore::link(). */
template <std::size_t NX, std::size_t NY, std::size_t NU>
struct PlantNames {
  const char *const (&state_names)[NX];   ///< e.g. {"x1", "x2"}
  const char *const (&state_units)[NX];   ///< e.g. {"cm", "cm"}
  const char *const (&output_names)[NY];  ///< e.g. {"x2"}
  const char *const (&output_units)[NY];  ///< e.g. {"cm"}
  const char *const (&input_names)[NU];   ///< e.g. {"u"}
  const char *const (&input_units)[NU];   ///< e.g. {"V"}
};

/** The aidrl_plant_info of a plant with NX states, NY outputs and NU inputs
 *  together with the arrays it points to. Lives inside the plant instance
 *  (it is not copyable: the info points into it). */
template <std::size_t NX, std::size_t NY, std::size_t NU>
struct PlantInfoStore {
  double input_min[NU]{};   ///< lower input bounds
  double input_max[NU]{};   ///< upper input bounds
  double input_safe[NU]{};  ///< the safe input
  double state_min[NX]{};   ///< nominal state range, low
  double state_max[NX]{};   ///< nominal state range, high
  double output_min[NY]{};  ///< nominal output range, low
  double output_max[NY]{};  ///< nominal output range, high
  aidrl_plant_info info{};  ///< what the plugin's info() returns

  PlantInfoStore() = default;
  PlantInfoStore(const PlantInfoStore &) = delete;
  PlantInfoStore &operator=(const PlantInfoStore &) = delete;

  /** Fills info: sizes, flags (AIDRL_PLANT_FLAG_*), sample time, and
   *  pointers to the arrays above and to names (static storage). */
  void link(uint32_t flags, double sample_time_s, const PlantNames<NX, NY, NU> &names) {
    info.struct_size = sizeof(aidrl_plant_info);
    info.flags = flags;
    info.n_state = static_cast<uint32_t>(NX);
    info.n_output = static_cast<uint32_t>(NY);
    info.n_input = static_cast<uint32_t>(NU);
    info.sample_time_s = sample_time_s;
    info.input_min = input_min;
    info.input_max = input_max;
    info.input_safe = input_safe;
    info.state_min = state_min;
    info.state_max = state_max;
    info.output_min = output_min;
    info.output_max = output_max;
    info.state_names = names.state_names;
    info.state_units = names.state_units;
    info.output_names = names.output_names;
    info.output_units = names.output_units;
    info.input_names = names.input_names;
    info.input_units = names.input_units;
  }
};

}  // namespace aidrl::sdk

#endif  // AIDRL_SDK_PLANT_INFO_HPP
