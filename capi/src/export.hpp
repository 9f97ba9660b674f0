// Included first by every file of libaidrl: defines the export attribute
// that aidrl.h leaves empty for its users, so that MATLAB's header parser
// never meets a compiler attribute while the library still exports exactly
// the aidrl_* functions (everything else is hidden).
#pragma once

#define AIDRL_API __attribute__((visibility("default")))

#include <aidrl/aidrl.h>
