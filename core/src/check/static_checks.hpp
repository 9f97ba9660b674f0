// The checks that read the plugin's static data only: its exported symbols
// (from the file, nothing loaded), its descriptor and its parameter schema
// (from the entry's return value, before the host's own validation, so that
// each problem is named by its row even where the host would refuse the
// plugin as a whole).
#pragma once

#include "check_support.hpp"

namespace aidrl::check {

/// The descriptor the plugin's entry returns, loaded with dlopen but not
/// validated by the host; throws Finding when it cannot be read at all (no
/// entry, NULL, a struct_size below ABI 1.0's). The library stays loaded:
/// the child process that runs the check ends soon after.
const aidrl_plugin_descriptor *raw_descriptor(const std::string &path, Probe &probe);

/// exports: the file's dynamic symbol table holds aidrl_plugin_entry_v1 and
/// nothing else. Runs in the checker's own process: no plugin code runs.
Row check_exports(const std::string &path);
/// descriptor: struct sizes, ABI version, kind, name, version, description,
/// the function table's size and mandatory functions. Notes name, kind and
/// version through the probe.
Row check_descriptor(const Subject &subject, Probe &probe);
/// schema: every parameter's struct size, name, type, range, default,
/// choices, unit, doc, flags and reserved member.
Row check_schema(const Subject &subject, Probe &probe);

}  // namespace aidrl::check
