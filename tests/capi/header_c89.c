/* aidrl.h compiles as C89 (-std=c89 -pedantic -Werror): MATLAB's
 * loadlibrary parser and old C compilers see nothing newer. Running it
 * checks the constants C code sees. */
#include <aidrl/aidrl.h>

#include <stdio.h>

/* A negative array size is C89's static assertion. */
typedef char status_is_32_bits[(sizeof(AIDRL_E_INVALID_HANDLE) == 4) ? 1 : -1];
typedef char host_codes_apart[(AIDRL_DONE >= 100 && AIDRL_E_INVALID_HANDLE <= -100) ? 1 : -1];

int main(void) {
  /* Declarations only: taking addresses proves the prototypes are usable. */
  int32_t (*train)(uint64_t, uint64_t, uint64_t *) = aidrl_train;
  int32_t (*step)(uint64_t, const double *, uint32_t, const double *, uint32_t, const double *, uint32_t,
                  double *, uint32_t) = aidrl_control_step;
  if (train == 0 || step == 0) return 1;
  if (AIDRL_OK != 0 || AIDRL_INCOMPLETE != 1 || AIDRL_E_INVALID_ARG != -2 || AIDRL_E_FATAL != -11) return 1;
  printf("aidrl.h as C89: C API %d.%d\n", AIDRL_C_API_MAJOR, AIDRL_C_API_MINOR);
  return 0;
}
