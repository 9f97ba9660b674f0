// `aidrl report`: merges run folders into one report (being written).
#include "cli.hpp"

namespace aidrl::cli {

void add_report_command(CLI::App &) {}

}  // namespace aidrl::cli
