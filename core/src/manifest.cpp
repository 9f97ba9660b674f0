#include <aidrl/core/errors.hpp>
#include <aidrl/core/io.hpp>
#include <aidrl/core/manifest.hpp>
#include <aidrl/core/quote.hpp>

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace fs = std::filesystem;

namespace aidrl {

const std::vector<std::string> &manifest_sections() {
  static const std::vector<std::string> names = {
      "plant",  "prior",  "learner",  "task",   "training", "evaluation",
      "safety", "tuning", "tracking", "plugins"};  // [plugins] path: read by plugin_library.cpp
  return names;
}

Manifest::Manifest() : root_(std::make_unique<toml::table>()), shadowed_(std::make_unique<toml::table>()) {}
Manifest::Manifest(Manifest &&) noexcept = default;
Manifest &Manifest::operator=(Manifest &&) noexcept = default;
Manifest::Manifest(const Manifest &other)
    : path_(other.path_),
      base_dir_(other.base_dir_),
      root_(std::make_unique<toml::table>(*other.root_)),
      shadowed_(std::make_unique<toml::table>(*other.shadowed_)) {}
Manifest::~Manifest() = default;

static std::string where(const std::string &path, const toml::node &node) {
  const auto line = node.source().begin.line;
  const auto &origin = node.source().path;
  const std::string file = printable(path, kQuotePathMaxBytes);
  if (line == 0 || (origin && *origin == "command line")) return file + " (command-line override)";
  return file + ":" + std::to_string(line);
}

// "file:line:column" of the byte at offset in text.
static std::string where_in_text(const std::string &path, const std::string &text, std::size_t offset) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return printable(path, kQuotePathMaxBytes) + ":" + std::to_string(line) + ":" + std::to_string(column);
}

Manifest Manifest::parse(const std::string &text, const std::string &display_path,
                         const std::string &base_dir) {
  Manifest m;
  m.path_ = display_path;
  m.base_dir_ = base_dir;
  // TOML forbids NUL anywhere; said plainly here, as a wrong file (a binary,
  // a checkpoint) given as the manifest is the usual cause.
  const std::size_t nul = text.find('\0');
  if (nul != std::string::npos)
    throw ManifestError(where_in_text(display_path, text, nul) +
                        ": NUL byte: a manifest is TOML text, and this file holds binary data");
  try {
    *m.root_ = toml::parse(text, display_path);
  } catch (const toml::parse_error &e) {
    const auto &src = e.source();
    throw ManifestError(printable(display_path, kQuotePathMaxBytes) + ":" + std::to_string(src.begin.line) +
                        ":" + std::to_string(src.begin.column) +
                        ": TOML syntax error: " + printable(e.description(), 4 * kQuoteMaxBytes));
  }
  for (auto &&[key, node] : *m.root_) {
    const std::string name(key.str());
    const auto &known = manifest_sections();
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      std::string hint = closest_match(name, known);
      throw ManifestError(
          where(display_path, node) + ": unknown section [" + printable(name) + "]" +
          (hint.empty() ? "" : "; did you mean [" + hint + "]?") +
          " Known sections: plant, prior, learner, task, training, evaluation, safety, tuning, plugins.");
    }
    if (!node.is_table())
      throw ManifestError(where(display_path, node) + ": " + quoted(name) + " must be a table ([" +
                          printable(name) + "]), not a value");
  }
  return m;
}

Manifest Manifest::load(const std::string &path) {
  const FileContents file = read_regular_file(path, kMaxTextFileBytes);
  if (!file.ok)
    throw IoError("cannot read manifest " + quoted(path, kQuotePathMaxBytes) + ": " + file.problem);
  std::string dir = fs::absolute(fs::path(path)).parent_path().string();
  return parse(file.data, path, dir);
}

// A section may be a dotted path to a subtable ("prior.tuning_plant").
static const toml::table *section_table(const toml::table &root, const std::string &section) {
  return root.at_path(section).as_table();
}

bool Manifest::has_section(const std::string &name) const { return section_table(*root_, name) != nullptr; }

std::string Manifest::plugin_of(const std::string &section) const {
  const toml::table *t = section_table(*root_, section);
  if (t == nullptr)
    throw ManifestError(printable(path_, kQuotePathMaxBytes) + ": missing section [" + section +
                        "] (it must name a plugin)");
  const toml::node *p = t->get("plugin");
  if (p == nullptr)
    throw ManifestError(
        where(path_, *t) + ": section [" + section +
        "] has no 'plugin' key; add e.g. plugin = \"name\" (run 'aidrl plugins' to list them)");
  if (!p->is_string())
    throw ManifestError(where(path_, *p) + ": [" + section +
                        "] plugin must be a string, e.g. plugin = \"name\"");
  return p->as_string()->get();
}

namespace {

struct Converter {
  const std::string &path;
  const std::string &section;
  const Schema &schema;
  /// Appended to every message (says when a value was overridden).
  std::string note = {};

  [[noreturn]] void fail(const toml::node &node, const std::string &key, const std::string &what) const {
    throw ManifestError(where(path, node) + ": [" + section + "] " + printable(key) + ": " + what + note);
  }

  double number(const toml::node &node, const std::string &key, const aidrl_param_info &p,
                bool integral) const {
    double v = 0.0;
    if (node.is_integer()) {
      v = static_cast<double>(node.as_integer()->get());
    } else if (node.is_floating_point()) {
      if (integral)
        fail(node, key,
             std::string("wrong type: expected an integer, got a real (") +
                 display_number(node.as_floating_point()->get(), false) + ")");
      v = node.as_floating_point()->get();
    } else {
      fail(node, key,
           std::string("wrong type: expected ") + (integral ? "an integer" : "a number") + ", got " +
               type_of(node));
    }
    if (std::isnan(v)) fail(node, key, "value is NaN; give a finite number");
    if (v < p.min_value || v > p.max_value) {
      std::ostringstream msg;
      // A list's element is printed as the number it is, not as a list.
      const int32_t type = p.type == AIDRL_PARAM_INT_LIST    ? AIDRL_PARAM_INT
                           : p.type == AIDRL_PARAM_REAL_LIST ? AIDRL_PARAM_REAL
                                                             : p.type;
      msg << "value " << display_number(v, type == AIDRL_PARAM_INT) << " is out of range [" << p.min_value
          << ", " << p.max_value << "]" << (p.unit && *p.unit ? std::string(" ") + p.unit : "");
      fail(node, key, msg.str());
    }
    return v;
  }

  static std::string type_of(const toml::node &node) {
    switch (node.type()) {
      case toml::node_type::string: return "a string";
      case toml::node_type::integer: return "an integer";
      case toml::node_type::floating_point: return "a real";
      case toml::node_type::boolean: return "a boolean";
      case toml::node_type::array: return "a list";
      case toml::node_type::table: return "a table";
      default: return "a date or time";
    }
  }

  ParamValue convert(const toml::node &node, const std::string &key, const aidrl_param_info &p) const {
    ParamValue v;
    v.type = p.type;
    v.line = static_cast<int>(node.source().begin.line);
    switch (p.type) {
      case AIDRL_PARAM_REAL: v.number = number(node, key, p, false); break;
      case AIDRL_PARAM_INT: v.number = number(node, key, p, true); break;
      case AIDRL_PARAM_BOOL:
        if (!node.is_boolean()) fail(node, key, "wrong type: expected true or false, got " + type_of(node));
        v.number = node.as_boolean()->get() ? 1.0 : 0.0;
        break;
      case AIDRL_PARAM_STRING: {
        if (!node.is_string()) fail(node, key, "wrong type: expected a string, got " + type_of(node));
        v.text = node.as_string()->get();
        if (p.choices != nullptr) {
          std::vector<std::string> options;
          std::istringstream in(p.choices);
          for (std::string o; std::getline(in, o, '|');) options.push_back(o);
          if (std::find(options.begin(), options.end(), v.text) == options.end()) {
            std::string hint = closest_match(v.text, options);
            fail(node, key,
                 quoted(v.text) + " is not one of " + p.choices +
                     (hint.empty() ? "" : "; did you mean '" + hint + "'?"));
          }
        }
        break;
      }
      case AIDRL_PARAM_REAL_LIST:
      case AIDRL_PARAM_INT_LIST: {
        const bool integral = p.type == AIDRL_PARAM_INT_LIST;
        // A bare number is a list of one: the plugin broadcasts it (e.g. one
        // gain for every loop), so `kp = 2` keeps meaning what it always did.
        if (node.is_number()) {
          v.list.push_back(number(node, key, p, integral));
          break;
        }
        const toml::array *arr = node.as_array();
        if (arr == nullptr)
          fail(node, key, "wrong type: expected a number or a list, e.g. [1, 2], got " + type_of(node));
        for (const toml::node &item : *arr) v.list.push_back(number(item, key, p, integral));
        break;
      }
      default: fail(node, key, "schema has an unknown type");
    }
    return v;
  }
};

}  // namespace

// The schema entry of section.key; an unknown key is a ManifestError with
// the closest known one.
static const aidrl_param_info &schema_entry(const Schema &schema, const std::string &location,
                                            const std::string &section, const std::string &key,
                                            const std::string &note) {
  const aidrl_param_info *p = schema.find(key);
  if (p != nullptr) return *p;
  std::vector<std::string> names;
  for (const aidrl_param_info *q : schema.params) names.push_back(q->name);
  std::string hint = closest_match(key, names);
  std::string known;
  for (const std::string &n : names) known += (known.empty() ? "" : ", ") + n;
  throw ManifestError(location + ": [" + section + "] unknown key " + quoted(key) + " for " + schema.owner +
                      (hint.empty() ? "" : "; did you mean '" + hint + "'?") +
                      (known.empty() ? " (it takes no parameters)" : " Known keys: " + known + ".") + note);
}

ParamSet Manifest::resolve(const std::string &section, const Schema &schema,
                           const std::vector<std::string> &reserved) const {
  ParamSet set = ParamSet::defaults(schema);
  const toml::table *t = section_table(*root_, section);
  if (t == nullptr) return set;
  auto is_reserved = [&](const std::string &key) {
    return std::find(reserved.begin(), reserved.end(), key) != reserved.end();
  };
  // The file's own values that an override replaced are checked first, just
  // as strictly: `--steps 10` must not make total_steps = "abc" valid.
  if (const toml::table *replaced = section_table(*shadowed_, section)) {
    Converter conv{path_, section, schema,
                   " (an override such as --steps or --set replaces this value, but the manifest's own value "
                   "must be valid too)"};
    for (auto &&[k, node] : *replaced) {
      const std::string key(k.str());
      if (is_reserved(key)) continue;
      conv.convert(node, key, schema_entry(schema, where(path_, node), section, key, conv.note));
    }
  }
  Converter conv{path_, section, schema};
  for (auto &&[k, node] : *t) {
    const std::string key(k.str());
    if (is_reserved(key)) continue;
    set.set(key, conv.convert(node, key, schema_entry(schema, where(path_, node), section, key, conv.note)));
  }
  return set;
}

void Manifest::set_override(const std::string &section, const std::string &key,
                            const std::string &value_text) {
  toml::table parsed;
  try {
    parsed = toml::parse(std::string_view("v = " + value_text), std::string_view("command line"));
  } catch (const toml::parse_error &e) {
    throw ManifestError(
        "override " + printable(section + "." + key) + " = " + printable(value_text) +
        ": not a TOML value (strings need quotes): " + printable(e.description(), 4 * kQuoteMaxBytes));
  }
  const auto &known = manifest_sections();
  if (std::find(known.begin(), known.end(), section) == known.end())
    throw ManifestError("override " + printable(section + "." + key) + ": unknown section [" +
                        printable(section) + "]");
  toml::table *t = (*root_)[section].as_table();
  if (t == nullptr) {
    root_->insert_or_assign(section, toml::table{});
    t = (*root_)[section].as_table();
  }
  // Keep the file's value aside, moved so that it keeps its line: resolve()
  // still validates it. A value an earlier override set has no line and is
  // simply replaced.
  toml::node *from_file = t->get(key);
  if (from_file != nullptr && from_file->source().begin.line != 0) {
    toml::table *kept = (*shadowed_)[section].as_table();
    if (kept == nullptr) {
      shadowed_->insert_or_assign(section, toml::table{});
      kept = (*shadowed_)[section].as_table();
    }
    from_file->visit([&](auto &&n) { kept->insert_or_assign(key, std::move(n)); });
  }
  // Copy the node: it then carries no source line, and messages say "command line".
  toml::node *v = parsed.get("v");
  v->visit([&](auto &&n) { t->insert_or_assign(key, n); });
}

std::vector<ManifestRange> Manifest::ranges(const std::string &section, const std::string &key) const {
  std::vector<ManifestRange> out;
  const toml::table *t = section_table(*root_, section);
  if (t == nullptr || !t->contains(key)) return out;
  const toml::node &node = *t->get(key);
  const toml::table *sub = node.as_table();
  if (sub == nullptr)
    throw ManifestError(where(path_, node) + ": [" + section + "] " + key +
                        " must be a table of ranges, e.g. " + key + " = { c1 = [0.0015, 0.0024] }");
  for (auto &&[k, v] : *sub) {
    const std::string name(k.str());
    const toml::array *arr = v.as_array();
    const toml::node &entry = v;  // C++17 lambdas cannot capture a structured binding (clang rejects it)
    auto bad = [&](const std::string &why) {
      throw ManifestError(where(path_, entry) + ": [" + section + "] " + key + "." + printable(name) + ": " +
                          why + "; give [low, high], e.g. " + printable(name) + " = [0.0015, 0.0024]");
    };
    if (arr == nullptr || arr->size() != 2) bad("expected a list of two numbers");
    double lim[2];
    for (std::size_t i = 0; i < 2; ++i) {
      const toml::node &e = *arr->get(i);
      if (e.is_integer())
        lim[i] = static_cast<double>(e.as_integer()->get());
      else if (e.is_floating_point())
        lim[i] = e.as_floating_point()->get();
      else
        bad("expected numbers");
      if (!std::isfinite(lim[i])) bad("the limits must be finite");
    }
    if (lim[0] > lim[1]) bad("low must not exceed high");
    out.push_back({name, lim[0], lim[1], static_cast<int>(v.source().begin.line)});
  }
  return out;
}

std::vector<std::string> Manifest::keys(const std::string &section) const {
  std::vector<std::string> out;
  if (const toml::table *t = section_table(*root_, section))
    for (auto &&[k, node] : *t) out.emplace_back(k.str());
  return out;
}

std::vector<std::string> Manifest::strings(const std::string &section, const std::string &key) const {
  std::vector<std::string> out;
  const toml::table *t = section_table(*root_, section);
  const toml::node *node = t ? t->get(key) : nullptr;
  if (node == nullptr) return out;
  const toml::array *arr = node->as_array();
  if (arr == nullptr)
    throw ManifestError(where(path_, *node) + ": [" + section + "] " + key +
                        " must be a list of strings, e.g. " + key + " = [\"plugins\"]");
  for (const toml::node &item : *arr) {
    if (!item.is_string())
      throw ManifestError(where(path_, item) + ": [" + section + "] " + key +
                          ": every entry must be a string");
    out.push_back(item.as_string()->get());
  }
  return out;
}

// ---- number_rows: numbers in rows ([tracking] setpoints: one row per output)

static double number_in_row(const std::string &path, const std::string &section, const std::string &key,
                            const toml::node &item) {
  if (item.is_integer()) return static_cast<double>(item.as_integer()->get());
  if (item.is_floating_point()) return item.as_floating_point()->get();
  throw ManifestError(where(path, item) + ": [" + section + "] " + key + ": expected a number, got " +
                      Converter::type_of(item) + "; give a list of numbers, or one list per output");
}

static ManifestRow row_of(const std::string &path, const std::string &section, const std::string &key,
                          const toml::array &arr) {
  ManifestRow row;
  row.line = static_cast<int>(arr.source().begin.line);
  for (const toml::node &item : arr) row.values.push_back(number_in_row(path, section, key, item));
  return row;
}

std::vector<ManifestRow> Manifest::number_rows(const std::string &section, const std::string &key) const {
  const toml::table *t = section_table(*root_, section);
  const toml::node *node = t ? t->get(key) : nullptr;
  if (node == nullptr) return {};
  const int line = static_cast<int>(node->source().begin.line);
  if (node->is_number()) return {ManifestRow{{number_in_row(path_, section, key, *node)}, line}};
  const toml::array *arr = node->as_array();
  if (arr == nullptr) number_in_row(path_, section, key, *node);  // throws: not a number or a list
  if (arr->empty() || !arr->front().is_array()) return {row_of(path_, section, key, *arr)};
  std::vector<ManifestRow> rows;
  for (const toml::node &item : *arr) {
    if (!item.is_array())
      throw ManifestError(where(path_, item) + ": [" + section + "] " + key +
                          ": a list of lists must hold only lists, got " + Converter::type_of(item));
    rows.push_back(row_of(path_, section, key, *item.as_array()));
  }
  return rows;
}

std::string Manifest::location(const std::string &section, const std::string &key) const {
  const toml::table *t = section_table(*root_, section);
  const toml::node *n = t ? t->get(key) : nullptr;
  return n ? where(path_, *n) : path_;
}

std::string Manifest::resolve_path(const std::string &relative) const {
  fs::path p(relative);
  if (p.is_absolute()) return p.string();
  return (fs::path(base_dir_) / p).lexically_normal().string();
}

std::string format_resolved_manifest(const std::vector<ResolvedSection> &sections,
                                     const std::string &header) {
  std::ostringstream out;
  std::istringstream h(header);
  for (std::string line; std::getline(h, line);) out << "# " << line << "\n";
  for (const ResolvedSection &s : sections) {
    out << "\n[" << s.name << "]\n";
    if (!s.plugin.empty()) out << "plugin = \"" << s.plugin << "\"\n";
    for (const auto &[name, value] : s.values.values()) {
      out << name << " = " << format_value(value);
      const aidrl_param_info *p = s.schema ? s.schema->find(name) : nullptr;
      if (p && p->unit && *p->unit) out << "  # " << p->unit;
      out << "\n";
    }
    out << s.extra;
  }
  return out.str();
}

}  // namespace aidrl
