#include <aidrl/core/report.hpp>
