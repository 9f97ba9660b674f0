// plugin.h also compiles as pedantic C++11 (a plugin or host need not use
// C++17), and the frozen v1 layout holds there too, checked with
// static_assert so that an accidental reorder fails the build.
#include <aidrl/plugin.h>

#include "abi_layout_expected.h"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <type_traits>

#if defined(__x86_64__)
#define CHECK_SIZE(type, bytes) static_assert(sizeof(type) == (bytes), "ABI v1: sizeof(" #type ") changed");
#define CHECK_OFFSET(type, member, bytes) \
  static_assert(offsetof(type, member) == (bytes), "ABI v1: offset of " #type "::" #member " changed");
#define CHECK_LAST(type, member)                                                      \
  static_assert(sizeof(type) == offsetof(type, member) + sizeof(((type *)0)->member), \
                "ABI v1: " #type " has tail padding after " #member);
AIDRL_V1_LAYOUT
#undef CHECK_SIZE
#undef CHECK_OFFSET
#undef CHECK_LAST
#endif

// Plain C structs: the C++ side may copy them with memcpy and declare them constexpr.
static_assert(std::is_standard_layout<aidrl_plugin_descriptor>::value, "descriptor is not standard layout");
static_assert(std::is_trivial<aidrl_param_info>::value, "param info is not trivial");
static_assert(std::is_trivial<aidrl_plant_info>::value, "plant info is not trivial");
static_assert(std::is_same<aidrl_status, std::int32_t>::value, "aidrl_status is not int32_t");

int main() {
  constexpr aidrl_param_info p = {
      sizeof(aidrl_param_info), AIDRL_PARAM_INT, "n", 3.0, nullptr, 1.0, 9.0, "", "A count.", nullptr, 0u, 0};
  static_assert(p.type == AIDRL_PARAM_INT, "constexpr schema entries work in C++11");
  aidrl_plugin_entry_fn fn = nullptr;
  (void)fn;
  std::printf("plugin.h compiles as C++11 and its v1 layout is as frozen\n");
  return 0;
}
