// A shared library reaching into the host: not allowed.
#include "model.hpp"
#include <aidrl/core/params.hpp>
