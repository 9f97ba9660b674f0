/* The contract reaching into the host: not allowed. */
#include <aidrl/core/session.hpp>
