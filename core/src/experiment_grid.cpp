#include "experiment_grid.hpp"

#include <filesystem>

namespace fs = std::filesystem;

namespace aidrl {

std::string folder_safe(const std::string &text) {
  std::string out;
  for (char c : text) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
                    c == '_' || c == '.' || c == '=' || c == '+';
    out += ok ? c : '_';
  }
  return out.empty() ? "_" : out;
}

namespace {

std::string short_key(const std::string &dotted) {
  const auto dot = dotted.rfind('.');
  return dot == std::string::npos ? dotted : dotted.substr(dot + 1);
}

// The method at one point of the grid: index[a] is the value of axis a.
ExperimentMethod grid_point(const detail::MethodTemplate &t, const std::vector<std::size_t> &index) {
  ExperimentMethod em;
  em.manifest = t.manifest;
  em.overrides = t.fixed;
  em.id = t.name;
  em.label = t.name;
  std::string suffix;
  for (std::size_t a = 0; a < t.axes.size(); ++a) {
    const detail::GridAxis &axis = t.axes[a];
    const detail::GridValue &v = axis.values[index[a]];
    em.overrides.emplace_back(axis.key, v.toml);
    em.id += "__" + short_key(axis.key) + "=" + v.plain;
    suffix += (suffix.empty() ? "" : ", ") + short_key(axis.key) + "=" + v.plain;
  }
  if (!suffix.empty()) em.label += " (" + suffix + ")";
  em.id = folder_safe(em.id);
  return em;
}

// Moves index to the next grid point, as an odometer whose first axis turns
// fastest; false when it wrapped around (every point visited).
bool next_grid_point(const std::vector<detail::GridAxis> &axes, std::vector<std::size_t> &index) {
  for (std::size_t a = 0; a < axes.size(); ++a) {
    if (++index[a] < axes[a].values.size()) return true;
    index[a] = 0;
  }
  return false;
}

}  // namespace

namespace detail {

std::vector<ExperimentMethod> expand_grid(const MethodTemplate &method) {
  std::vector<ExperimentMethod> methods;
  std::vector<std::size_t> index(method.axes.size(), 0);
  do {
    methods.push_back(grid_point(method, index));
  } while (next_grid_point(method.axes, index));
  return methods;
}

}  // namespace detail

std::vector<ExperimentUnit> experiment_units(const ExperimentSpec &spec, const std::string &out_dir,
                                             unsigned shard_index, unsigned shard_count) {
  std::vector<ExperimentUnit> all;
  for (const ExperimentMethod &m : spec.methods)
    for (uint64_t seed : spec.seeds)
      all.push_back({&m, seed, (fs::path(out_dir) / m.id / ("seed_" + std::to_string(seed))).string()});
  if (shard_count <= 1) return all;
  std::vector<ExperimentUnit> mine;
  for (std::size_t k = 0; k < all.size(); ++k)
    if (k % shard_count == shard_index) mine.push_back(all[k]);
  return mine;
}

}  // namespace aidrl
