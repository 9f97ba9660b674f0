/* aidrl.h and aidrl_callbacks.h together as C99 (-pedantic -Werror), and
 * with plugin.h in the same unit: the repeated status codes are identical
 * definitions, so a file may include both headers. */
#include <aidrl/aidrl.h>
#include <aidrl/aidrl.h> /* the include guard holds */
#include <aidrl/aidrl_callbacks.h>
#include <aidrl/plugin.h>

#include <stdio.h>

static void progress(void *user, uint64_t steps, uint64_t total, int32_t has_eval, double r, double e) {
  (void)user, (void)steps, (void)total, (void)has_eval, (void)r, (void)e;
}

int main(void) {
  aidrl_progress_fn fn = progress;
  int32_t (*set)(uint64_t, aidrl_progress_fn, void *) = aidrl_set_progress_callback;
  if (fn == NULL || set == NULL) return 1;
  printf("aidrl.h + aidrl_callbacks.h + plugin.h as C99\n");
  return 0;
}
