// The core using the C API built on top of it: not allowed.
#include <aidrl/aidrl_callbacks.h>
