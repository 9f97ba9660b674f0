// Checks every plugin descriptor must pass, whatever its kind: ABI version,
// struct sizes and a complete, self-consistent parameter schema.
#ifndef AIDRL_TESTS_DESCRIPTOR_CHECKS_HPP
#define AIDRL_TESTS_DESCRIPTOR_CHECKS_HPP

#include <aidrl/plugin.h>

#include <catch2/catch.hpp>

#include <cstring>
#include <set>
#include <string>

namespace aidrl_test {

/** True if s is a manifest key: lower case letters, digits and '_'. */
inline bool is_manifest_key(const char *s) {
  if (s == nullptr || *s == '\0') return false;
  for (; *s != '\0'; ++s)
    if (!((*s >= 'a' && *s <= 'z') || (*s >= '0' && *s <= '9') || *s == '_')) return false;
  return true;
}

/** The descriptor's header fields and every schema entry. */
inline void check_descriptor(const aidrl_plugin_descriptor *d, int32_t kind, const char *name) {
  REQUIRE(d != nullptr);
  CHECK(d->struct_size == sizeof(aidrl_plugin_descriptor));
  CHECK(d->abi_major == 1);
  CHECK(d->abi_minor == AIDRL_ABI_MINOR);
  CHECK(d->kind == kind);
  CHECK(std::string(d->name) == name);
  REQUIRE(d->version != nullptr);
  CHECK(std::strlen(d->version) >= 5);  // MAJOR.MINOR.PATCH
  REQUIRE(d->description != nullptr);
  CHECK(std::strlen(d->description) > 10);
  REQUIRE(d->api != nullptr);
  REQUIRE((d->n_params == 0 || d->params != nullptr));

  std::set<std::string> names;
  for (uint32_t i = 0; i < d->n_params; ++i) {
    const aidrl_param_info *p = d->params[i];
    REQUIRE(p != nullptr);
    INFO("parameter " << (p->name != nullptr ? p->name : "(null)"));
    CHECK(p->struct_size == sizeof(aidrl_param_info));
    CHECK(is_manifest_key(p->name));
    CHECK(names.insert(p->name).second);
    CHECK((p->type >= AIDRL_PARAM_REAL && p->type <= AIDRL_PARAM_INT_LIST));
    REQUIRE(p->unit != nullptr);  // "" is allowed for a number without unit
    REQUIRE(p->doc != nullptr);
    CHECK(std::strlen(p->doc) > 10);
    CHECK(p->min_value <= p->default_value);
    CHECK(p->default_value <= p->max_value);
    if (p->type == AIDRL_PARAM_REAL || p->type == AIDRL_PARAM_INT || p->type == AIDRL_PARAM_BOOL)
      CHECK(p->default_text == nullptr);
    if (p->type == AIDRL_PARAM_BOOL) {
      CHECK(p->min_value == 0.0);
      CHECK(p->max_value == 1.0);
    }
  }
}

/** The schema entry called name, or NULL. */
inline const aidrl_param_info *find_param(const aidrl_plugin_descriptor &d, const char *name) {
  for (uint32_t i = 0; i < d.n_params; ++i)
    if (std::strcmp(d.params[i]->name, name) == 0) return d.params[i];
  return nullptr;
}

}  // namespace aidrl_test

#endif  // AIDRL_TESTS_DESCRIPTOR_CHECKS_HPP
