#include <aidrl/core/metrics.hpp>
