// A plugin using a sibling plugin's header and the C API: not allowed.
#include <aidrl/plugin.h>
#include <aidrl/aidrl.h>
#include "model.hpp"
#include "second_helper.hpp"
