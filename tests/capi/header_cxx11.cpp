// aidrl.h from C++11 (-pedantic -Werror): the guarded extern "C" gives C
// linkage, and the codes are usable in constant expressions.
#include <aidrl/aidrl.h>
#include <aidrl/aidrl_callbacks.h>

#include <cstdio>
#include <type_traits>

static_assert(std::is_same<decltype(aidrl_train(0, 0, nullptr)), int32_t>::value, "status is int32_t");
static_assert(AIDRL_E_INVALID_HANDLE < 0 && AIDRL_DONE > 0, "errors negative, information positive");

extern "C" typedef int32_t close_fn(uint64_t);
static close_fn *const c_linkage = aidrl_close;

int main() {
  // Closing handle 0 is a no-op that succeeds.
  const int32_t st = c_linkage(0);
  std::printf("aidrl.h as C++11: aidrl_close(0) -> %s\n", aidrl_status_text(st));
  return st == AIDRL_OK ? 0 : 1;
}
