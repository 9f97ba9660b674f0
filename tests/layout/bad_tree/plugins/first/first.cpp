// A plugin using a sibling plugin's header and the C API: not allowed.
#include "model.hpp"
#include "second_helper.hpp"
#include <aidrl/aidrl.h>
#include <aidrl/plugin.h>
