// Builds the core's own section schemas with the same aidrl_param_info the
// plugins use, so [task], [training] and [evaluation] are validated and
// documented by the same code as plugin sections.
#pragma once

#include <aidrl/core/params.hpp>

#include <cmath>
#include <deque>
#include <string>

namespace aidrl::detail {

class SchemaBuilder {
 public:
  explicit SchemaBuilder(std::string owner) { schema_.owner = std::move(owner); }

  SchemaBuilder &real(const char *name, double def, double lo, double hi, const char *unit, const char *doc,
                      uint32_t flags = 0) {
    return add(AIDRL_PARAM_REAL, name, def, nullptr, lo, hi, unit, doc, nullptr, flags);
  }
  SchemaBuilder &integer(const char *name, double def, double lo, double hi, const char *unit,
                         const char *doc, uint32_t flags = 0) {
    return add(AIDRL_PARAM_INT, name, def, nullptr, lo, hi, unit, doc, nullptr, flags);
  }
  SchemaBuilder &boolean(const char *name, bool def, const char *doc) {
    return add(AIDRL_PARAM_BOOL, name, def ? 1.0 : 0.0, nullptr, 0, 1, "", doc, nullptr, 0);
  }
  // A list of reals; the manifest also takes one number for it (a list of one).
  SchemaBuilder &real_list(const char *name, const char *def_text, double lo, double hi, const char *unit,
                           const char *doc, uint32_t flags = 0) {
    return add(AIDRL_PARAM_REAL_LIST, name, 0.0, def_text, lo, hi, unit, doc, nullptr, flags);
  }
  SchemaBuilder &text(const char *name, const char *def, const char *choices, const char *doc) {
    return add(AIDRL_PARAM_STRING, name, 0.0, def, -HUGE_VAL, HUGE_VAL, "", doc, choices, 0);
  }
  Schema build() { return schema_; }

 private:
  SchemaBuilder &add(int32_t type, const char *name, double def, const char *def_text, double lo, double hi,
                     const char *unit, const char *doc, const char *choices, uint32_t flags) {
    aidrl_param_info &p = storage().emplace_back();
    p.struct_size = sizeof(aidrl_param_info);
    p.type = type;
    p.name = name;
    p.default_value = def;
    p.default_text = def_text;
    p.min_value = lo;
    p.max_value = hi;
    p.unit = unit;
    p.doc = doc;
    p.choices = choices;
    p.flags = flags;
    schema_.params.push_back(&p);
    return *this;
  }
  // Entries live for the whole process (schemas are built once, as statics).
  static std::deque<aidrl_param_info> &storage() {
    static std::deque<aidrl_param_info> s;
    return s;
  }
  Schema schema_;
};

}  // namespace aidrl::detail
