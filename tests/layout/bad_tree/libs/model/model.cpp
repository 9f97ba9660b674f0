// A shared library reaching into the host: not allowed.
#include <aidrl/core/params.hpp>
#include "model.hpp"
