/**
 * @file param_info.hpp
 * Constructors of a plugin's static parameter schema. Each fills every
 * member of an aidrl_param_info (struct_size, type, default, bounds, unit,
 * doc, choices, flags), so a schema is a list of one call per parameter:
 *
 *     constexpr aidrl_param_info kParams[] = {
 *         real_param("gain", 2.0, 0.0, kUnbounded, "V/cm", "Proportional gain."),
 *         int_param("substeps", 10, 1, 1e6, "", "RK4 substeps per sample."),
 *         text_param("method", "rk4", "Integrator.", "rk4|euler"),
 *     };
 *     constexpr auto kSchema = schema_of(kParams);   // the descriptor's pointers
 *
 * The argument order is always name, default, [min, max, unit], doc,
 * [choices], [flags].
 */
#ifndef AIDRL_SDK_PARAM_INFO_HPP
#define AIDRL_SDK_PARAM_INFO_HPP

#include <aidrl/plugin.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>

namespace aidrl::sdk {

/** The bound that is none: -kUnbounded as min, kUnbounded as max (HUGE_VAL). */
constexpr double kUnbounded = std::numeric_limits<double>::infinity();

/** @cond */
namespace detail {
constexpr aidrl_param_info param(int32_t type, const char *name, double def, const char *def_text, double min,
                                 double max, const char *unit, const char *doc, const char *choices,
                                 uint32_t flags) {
  return {sizeof(aidrl_param_info), type, name, def, def_text, min, max, unit, doc, choices, flags, 0};
}
}  // namespace detail
/** @endcond */

/** A REAL parameter in [min, max] (unit "" if none). */
constexpr aidrl_param_info real_param(const char *name, double def, double min, double max, const char *unit,
                                      const char *doc, uint32_t flags = 0) {
  return detail::param(AIDRL_PARAM_REAL, name, def, nullptr, min, max, unit, doc, nullptr, flags);
}

/** An INT parameter in [min, max] (bounds and default are integral doubles). */
constexpr aidrl_param_info int_param(const char *name, double def, double min, double max, const char *unit,
                                     const char *doc, uint32_t flags = 0) {
  return detail::param(AIDRL_PARAM_INT, name, def, nullptr, min, max, unit, doc, nullptr, flags);
}

/** A BOOL parameter (bounds [0, 1], no unit). */
constexpr aidrl_param_info bool_param(const char *name, bool def, const char *doc) {
  return detail::param(AIDRL_PARAM_BOOL, name, def ? 1.0 : 0.0, nullptr, 0.0, 1.0, "", doc, nullptr, 0);
}

/** A STRING parameter; with choices ("rk4|euler") one of those values. It
 *  has no bounds (stored as [-kUnbounded, kUnbounded]) and no unit. */
constexpr aidrl_param_info text_param(const char *name, const char *def, const char *doc,
                                      const char *choices = nullptr, uint32_t flags = 0) {
  return detail::param(AIDRL_PARAM_STRING, name, 0.0, def, -kUnbounded, kUnbounded, "", doc, choices, flags);
}

/** A REAL_LIST parameter; def_text is the default as manifest text
 *  ("0.5,1,2"), every element in [min, max]. */
constexpr aidrl_param_info real_list_param(const char *name, const char *def_text, double min, double max,
                                           const char *unit, const char *doc, uint32_t flags = 0) {
  return detail::param(AIDRL_PARAM_REAL_LIST, name, 0.0, def_text, min, max, unit, doc, nullptr, flags);
}

/** An INT_LIST parameter; def_text is the default as manifest text
 *  ("64,64"), every element an integer in [min, max]. */
constexpr aidrl_param_info int_list_param(const char *name, const char *def_text, double min, double max,
                                          const char *unit, const char *doc, uint32_t flags = 0) {
  return detail::param(AIDRL_PARAM_INT_LIST, name, 0.0, def_text, min, max, unit, doc, nullptr, flags);
}

/** The descriptor's array of pointers to each entry of params (a static
 *  array), in order: make_descriptor() takes it. */
template <std::size_t N>
constexpr std::array<const aidrl_param_info *, N> schema_of(const aidrl_param_info (&params)[N]) {
  std::array<const aidrl_param_info *, N> pointers{};
  for (std::size_t i = 0; i < N; ++i) pointers[i] = &params[i];
  return pointers;
}

}  // namespace aidrl::sdk

#endif  // AIDRL_SDK_PARAM_INFO_HPP
