/**
 * @file struct_size.hpp
 * Reading and filling structs the host owns. The host fills aidrl_host,
 * aidrl_learner_config, aidrl_tuning_plant and aidrl_learner_stats with the
 * struct_size it was compiled with, which may be older (smaller) or newer
 * (larger) than this plugin's sizeof. These helpers apply plugin.h's rules
 * so a plugin built against a later minor still runs in a 1.0 host.
 */
#ifndef AIDRL_SDK_STRUCT_SIZE_HPP
#define AIDRL_SDK_STRUCT_SIZE_HPP

#include <aidrl/plugin.h>
#include <aidrl/sdk/error.hpp>

#include <cstddef>
#include <cstdint>
#include <string>

namespace aidrl::sdk {

/** Throws AIDRL_E_INVALID_ARG unless struct_size covers every member of ABI
 *  1.0 (size_v1_0, an AIDRL_<STRUCT>_SIZE_V1_0 constant). Compare with the
 *  1.0 size, never with sizeof: a larger sizeof (a later minor) would
 *  refuse every older host. where names the struct in the message, e.g.
 *  "aidrl_learner_config". */
inline void require_v1_0_size(const char *where, uint32_t struct_size, std::size_t size_v1_0) {
  if (struct_size < size_v1_0)
    throw Error(AIDRL_E_INVALID_ARG, std::string(where) + " has struct_size " + std::to_string(struct_size) +
                                         ", below the " + std::to_string(size_v1_0) +
                                         " bytes of ABI 1.0 (a host sets it to its own sizeof)");
}

/** True when the struct s (not NULL), of the struct_size its writer
 *  declared, holds member (a pointer to member of the same struct): the C++
 *  spelling of AIDRL_STRUCT_HAS(). Only the member's address is formed,
 *  nothing is read. */
template <class Struct, class Member>
bool has_member(const Struct *s, Member Struct::*member) noexcept {
  const auto *base = reinterpret_cast<const unsigned char *>(s);
  const auto *at = reinterpret_cast<const unsigned char *>(&(s->*member));
  return static_cast<std::size_t>(at - base) + sizeof(Member) <= s->struct_size;
}

/** The value of member in s if its writer's struct_size covers it, else
 *  absent (the default a member added after 1.0 documents). */
template <class Struct, class Member>
Member member_or(const Struct *s, Member Struct::*member, Member absent) noexcept {
  return has_member(s, member) ? s->*member : absent;
}

/** Fills the host's aidrl_learner_stats (may be NULL): count, names and
 *  values, each only if the host's struct_size covers it. struct_size is the
 *  host's and is never written. */
inline void fill_learner_stats(aidrl_learner_stats *stats, uint32_t count, const char *const *names,
                               const double *values) noexcept {
  if (stats == nullptr) return;
  if (has_member(stats, &aidrl_learner_stats::count)) stats->count = count;
  if (has_member(stats, &aidrl_learner_stats::names)) stats->names = names;
  if (has_member(stats, &aidrl_learner_stats::values)) stats->values = values;
}

}  // namespace aidrl::sdk

#endif  // AIDRL_SDK_STRUCT_SIZE_HPP
