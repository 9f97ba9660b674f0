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
#include <string>

namespace aidrl::sdk {

/** Names and units of a plant's states, outputs and inputs, for
 *  PlantInfoStore::link(). Any array of strings will do, static or a
 *  temporary braced list: link() copies the text. */
template <std::size_t NX, std::size_t NY, std::size_t NU>
struct PlantNames {
  const char *const (&state_names)[NX];   ///< e.g. {"x1", "x2"}
  const char *const (&state_units)[NX];   ///< e.g. {"cm", "cm"}
  const char *const (&output_names)[NY];  ///< e.g. {"x2"}
  const char *const (&output_units)[NY];  ///< e.g. {"cm"}
  const char *const (&input_names)[NU];   ///< e.g. {"u"}
  const char *const (&input_units)[NU];   ///< e.g. {"V"}
};

/** N strings and the C array of pointers into them that the ABI reads. */
template <std::size_t N>
struct OwnedTexts {
  std::string text[N];       ///< the copies
  const char *pointer[N]{};  ///< text[i].c_str()

  /** Copies each of from (NULL becomes "") and points at the copies. */
  void assign(const char *const (&from)[N]) {
    for (std::size_t i = 0; i < N; ++i) {
      text[i] = from[i] != nullptr ? from[i] : "";
      pointer[i] = text[i].c_str();
    }
  }
};

/** The aidrl_plant_info of a plant with NX states, NY outputs and NU inputs
 *  together with the arrays it points to. Lives inside the plant instance
 *  (it is not copyable: the info points into it). */
template <std::size_t NX, std::size_t NY, std::size_t NU>
struct PlantInfoStore {
  double input_min[NU]{};    ///< lower input bounds
  double input_max[NU]{};    ///< upper input bounds
  double input_safe[NU]{};   ///< the safe input
  double state_min[NX]{};    ///< nominal state range, low
  double state_max[NX]{};    ///< nominal state range, high
  double output_min[NY]{};   ///< nominal output range, low
  double output_max[NY]{};   ///< nominal output range, high
  double state_start[NX]{};  ///< nominal start state, once set_state_start() declares it
  aidrl_plant_info info{};   ///< what the plugin's info() returns

  PlantInfoStore() = default;
  PlantInfoStore(const PlantInfoStore &) = delete;
  PlantInfoStore &operator=(const PlantInfoStore &) = delete;

  /** Fills info: sizes, flags (AIDRL_PLANT_FLAG_*), sample time, pointers
   *  to the arrays above and to copies of the names and units. The start
   *  state stays undeclared (NULL: the host starts from the middle of the
   *  nominal state range) until set_state_start(). */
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
    copy_names(names);
    info.state_start = nullptr;
  }

  /** Declares the nominal start state (NX values), e.g. empty tanks or the
   *  ambient temperature, which a host starts tracking runs from. */
  void set_state_start(const double (&x)[NX]) {
    for (std::size_t i = 0; i < NX; ++i) state_start[i] = x[i];
    info.state_start = state_start;
  }

 private:
  void copy_names(const PlantNames<NX, NY, NU> &names) {
    state_names_.assign(names.state_names);
    state_units_.assign(names.state_units);
    output_names_.assign(names.output_names);
    output_units_.assign(names.output_units);
    input_names_.assign(names.input_names);
    input_units_.assign(names.input_units);
    info.state_names = state_names_.pointer;
    info.state_units = state_units_.pointer;
    info.output_names = output_names_.pointer;
    info.output_units = output_units_.pointer;
    info.input_names = input_names_.pointer;
    info.input_units = input_units_.pointer;
  }

  OwnedTexts<NX> state_names_, state_units_;
  OwnedTexts<NY> output_names_, output_units_;
  OwnedTexts<NU> input_names_, input_units_;
};

}  // namespace aidrl::sdk

#endif  // AIDRL_SDK_PLANT_INFO_HPP
