#include "static_checks.hpp"

#include "elf_symbols.hpp"

#include <aidrl/core/errors.hpp>
#include <aidrl/core/plugin_library.hpp>

#include <dlfcn.h>

#include <cmath>
#include <cstring>
#include <set>
#include <sstream>

namespace aidrl::check {

const aidrl_plugin_descriptor *raw_descriptor(const std::string &path, Probe &probe) {
  probe.phase("loading the plugin");
  dlerror();
  void *handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char *why = dlerror();
    fail(std::string("dlopen refuses the file: ") + (why ? why : "unknown reason"));
  }
  void *symbol = dlsym(handle, AIDRL_PLUGIN_ENTRY_SYMBOL);
  if (symbol == nullptr) fail("no " AIDRL_PLUGIN_ENTRY_SYMBOL " symbol");
  aidrl_plugin_entry_fn entry = nullptr;
  std::memcpy(&entry, &symbol, sizeof entry);  // POSIX: a dlsym'd object converts to a function
  probe.phase(AIDRL_PLUGIN_ENTRY_SYMBOL);
  const aidrl_plugin_descriptor *d = entry(AIDRL_ABI_MINOR);
  if (d == nullptr) fail(AIDRL_PLUGIN_ENTRY_SYMBOL "(" + std::to_string(AIDRL_ABI_MINOR) + ") returned NULL");
  if (d->struct_size < AIDRL_PLUGIN_DESCRIPTOR_SIZE_V1_0)
    fail("descriptor struct_size " + std::to_string(d->struct_size) + " is smaller than ABI 1.0's " +
         std::to_string(AIDRL_PLUGIN_DESCRIPTOR_SIZE_V1_0) + ": set it to sizeof(aidrl_plugin_descriptor)");
  return d;
}

namespace {

bool is_version_text(const char *text) {
  if (text == nullptr) return false;
  int parts = 0;
  for (const char *c = text;; ++c) {
    if (!(*c >= '0' && *c <= '9')) return false;
    while (*c >= '0' && *c <= '9') ++c;
    ++parts;
    if (*c == '\0') return parts == 3;
    if (*c != '.') return false;
  }
}

std::string joined(const std::vector<std::string> &problems) {
  std::string out;
  for (const std::string &p : problems) out += (out.empty() ? "" : "; ") + p;
  return out;
}

void check_identity(const aidrl_plugin_descriptor &d, std::vector<std::string> &problems) {
  if (d.abi_major != AIDRL_ABI_MAJOR)
    problems.push_back("abi_major is " + std::to_string(d.abi_major) + ", expected " +
                       std::to_string(AIDRL_ABI_MAJOR) + " (AIDRL_ABI_MAJOR)");
  if (d.kind != AIDRL_KIND_PLANT && d.kind != AIDRL_KIND_PRIOR && d.kind != AIDRL_KIND_LEARNER)
    problems.push_back("kind " + std::to_string(d.kind) + " is none of AIDRL_KIND_PLANT, _PRIOR, _LEARNER");
  if (!is_snake_case(d.name))
    problems.push_back("name " + std::string(d.name ? "'" + std::string(d.name) + "'" : "NULL") +
                       " is not snake case (lower case letters, digits, single '_')");
  if (!is_version_text(d.version))
    problems.push_back("version " + std::string(d.version ? "'" + std::string(d.version) + "'" : "NULL") +
                       " is not MAJOR.MINOR.PATCH");
  if (d.description == nullptr || *d.description == '\0')
    problems.push_back("description is empty: one line saying what the plugin is");
  if (d.n_params > 0 && d.params == nullptr) problems.push_back("n_params > 0 but params is NULL");
}

// The smallest table size of ABI 1.0 and whether every mandatory function is set.
void check_table(const aidrl_plugin_descriptor &d, std::vector<std::string> &problems) {
  if (d.api == nullptr) {
    problems.push_back("api is NULL: point it at the kind's function table");
    return;
  }
  const uint32_t size = *static_cast<const uint32_t *>(d.api);
  bool complete = true;
  std::size_t need = 0;
  if (d.kind == AIDRL_KIND_PLANT) {
    need = AIDRL_PLANT_API_SIZE_V1_0;
    auto *a = static_cast<const aidrl_plant_api *>(d.api);
    complete = size < need || (a->create && a->destroy && a->last_error && a->info && a->reset && a->step);
  } else if (d.kind == AIDRL_KIND_PRIOR) {
    need = AIDRL_PRIOR_API_SIZE_V1_0;
    auto *a = static_cast<const aidrl_prior_api *>(d.api);
    complete = size < need || (a->create && a->destroy && a->last_error && a->reset && a->compute);
  } else if (d.kind == AIDRL_KIND_LEARNER) {
    need = AIDRL_LEARNER_API_SIZE_V1_0;
    auto *a = static_cast<const aidrl_learner_api *>(d.api);
    complete = size < need || (a->create && a->destroy && a->last_error && a->act && a->observe &&
                               a->update && a->state_size && a->save_state && a->load_state);
  }
  if (size < need)
    problems.push_back(std::string("the ") + kind_name(d.kind) + " table's struct_size " +
                       std::to_string(size) + " is smaller than ABI 1.0's " + std::to_string(need) +
                       ": set it to sizeof(aidrl_" + kind_name(d.kind) + "_api)");
  if (!complete) problems.push_back("a mandatory function of the table is NULL");
}

}  // namespace

Row check_exports(const std::string &path) {
  const std::vector<std::string> names = exported_symbols(path);
  std::vector<std::string> extra;
  for (const std::string &n : names)
    if (n != AIDRL_PLUGIN_ENTRY_SYMBOL) extra.push_back(n);
  if (extra.empty()) return {"exports", Result::pass, "only " AIDRL_PLUGIN_ENTRY_SYMBOL " is exported"};
  std::string list;
  for (std::size_t i = 0; i < extra.size() && i < 10; ++i) list += (i ? ", " : "") + extra[i];
  if (extra.size() > 10) list += " and " + std::to_string(extra.size() - 10) + " more";
  const std::string fix =
      std::string("build with aidrl_add_plugin() (hidden visibility and a version script ") +
      "exporting only " + AIDRL_PLUGIN_ENTRY_SYMBOL + ")";
  return {"exports", Result::fail,
          "also exports " + std::to_string(extra.size()) + " other symbol(s): " + list + "; " + fix};
}

Row check_descriptor(const Subject &subject, Probe &probe) {
  const aidrl_plugin_descriptor &d = *raw_descriptor(subject.path, probe);
  probe.note("name", d.name ? d.name : "");
  probe.note("kind", kind_name(d.kind));
  probe.note("version", d.version ? d.version : "");
  std::vector<std::string> problems;
  check_identity(d, problems);
  check_table(d, problems);
  if (!problems.empty()) return {"descriptor", Result::fail, joined(problems)};
  return {"descriptor", Result::pass,
          std::string(kind_name(d.kind)) + " '" + d.name + "' " + d.version + ", ABI " +
              std::to_string(d.abi_major) + "." + std::to_string(d.abi_minor) + ", descriptor " +
              std::to_string(d.struct_size) + " bytes, table " +
              std::to_string(*static_cast<const uint32_t *>(d.api)) + " bytes"};
}

}  // namespace aidrl::check
