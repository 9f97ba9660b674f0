/**
 * @file exported_c_plugin.cpp
 * A prior whose law is a compiled C export of aidrl (docs/deploying.md):
 * compute(x, y, r, u) is the export's <name>_step and reset its
 * <name>_reset. It closes the loop around exactly the code a PLC or MCU
 * runs, so that `aidrl evaluate` scores the deployed controller itself.
 *
 * A host of ABI 1.2 resolves a relative `library` against the manifest's
 * folder (AIDRL_PARAM_FLAG_PATH); an older host passes the text as written,
 * and the plugin then resolves it against the current folder. The export
 * must have been built for the plant's sizes and sample time.
 */
#include <aidrl/sdk/sdk.hpp>

#include <compiled_controller.hpp>

#include <unistd.h>

#include <cmath>
#include <memory>
#include <string>

using aidrl::sdk::Error;
using aidrl::sdk::format_number;
using aidrl::sdk::text_param;

namespace cc = aidrl::compiled_controller;

namespace {

constexpr aidrl_param_info kParams[] = {
    text_param(
        "library", "",
        "Path of the compiled C export, a shared object built from aidrl export --format c with "
        "cc -shared -fPIC -O2 -o controller.so aidrl_controller.c -lm. A relative path is relative to the manifest's "
        "folder (a host before plugin ABI 1.2: the current folder).",
        nullptr, AIDRL_PARAM_FLAG_PATH),
    text_param("name", "aidrl_controller",
               "The export name given to aidrl export (--name): the prefix of the export's functions."),
};
constexpr auto kSchema = aidrl::sdk::schema_of(kParams);

std::string absolute(const std::string &path) {
  if (!path.empty() && path[0] == '/') return path;
  char buf[4096];
  if (getcwd(buf, sizeof buf) == nullptr)
    throw Error(AIDRL_E_IO,
                "cannot resolve the relative library path '" + path + "': the current folder is unknown");
  return std::string(buf) + "/" + path;
}

std::unique_ptr<cc::CompiledController> load(const std::string &path, const std::string &name) {
  try {
    return std::make_unique<cc::CompiledController>(path, name);
  } catch (const cc::LoadError &e) {
    throw Error(AIDRL_E_INVALID_ARG, std::string("parameter 'library': ") + e.what());
  }
}

/** One loaded export, checked against the plant. */
class ExportedC {
 public:
  ExportedC(const aidrl_host *host, const aidrl_plant_info &plant) {
    const aidrl::sdk::Params params(host);
    const std::string library = params.text("library");
    if (library.empty())
      throw Error(
          AIDRL_E_INVALID_ARG,
          "parameter 'library' is empty: give the path of the compiled C export (aidrl export --format c, "
          "then cc -shared -fPIC -O2 -o controller.so aidrl_controller.c -lm)");
    controller_ = load(absolute(library), params.text("name"));
    check_plant(plant);
  }

  void reset() { controller_->reset(); }

  void compute(const double *x, const double *y, const double *r, double *u) {
    const cc::Dimensions &d = controller_->dimensions();
    for (unsigned i = 0; i < d.n_state; ++i)
      if (!std::isfinite(x[i]))
        throw Error(AIDRL_E_INVALID_ARG,
                    "x[" + std::to_string(i) + "] = " + format_number(x[i]) + " must be finite");
    for (unsigned j = 0; j < d.n_output; ++j)
      if (!std::isfinite(y[j]) || !std::isfinite(r[j]))
        throw Error(AIDRL_E_INVALID_ARG, "channel " + std::to_string(j) + ": y = " + format_number(y[j]) +
                                             ", r = " + format_number(r[j]) + " must be finite");
    controller_->step(x, y, r, u);
  }

 private:
  void check_plant(const aidrl_plant_info &plant) const {
    const cc::Dimensions want{plant.n_state, plant.n_output, plant.n_input};
    if (!(controller_->dimensions() == want))
      throw Error(AIDRL_E_INVALID_ARG,
                  "the export '" + controller_->path() + "' was built for " +
                      cc::describe(controller_->dimensions()) + ", the plant has " + cc::describe(want) +
                      ": export the controller of this plant's manifest and compile it again");
    const double ts = controller_->sample_time_s();
    if (!(std::fabs(ts - plant.sample_time_s) <= 1e-9 * std::fabs(plant.sample_time_s)))
      throw Error(AIDRL_E_INVALID_ARG,
                  "the export '" + controller_->path() + "' was built for a sample time of " +
                      format_number(ts) + " s, the plant samples every " +
                      format_number(plant.sample_time_s) + " s: its integrators would run at the wrong rate");
  }

  std::unique_ptr<cc::CompiledController> controller_;
};

constexpr aidrl_prior_api kApi = aidrl::sdk::prior_api<ExportedC>();

constexpr aidrl_plugin_descriptor kDescriptor = aidrl::sdk::make_descriptor(
    AIDRL_KIND_PRIOR, "exported_c", "0.1.0",
    "A compiled C export of aidrl (aidrl export --format c) as the prior: the deployed controller in the loop",
    kSchema, &kApi);

}  // namespace

AIDRL_SDK_ENTRY(kDescriptor)
