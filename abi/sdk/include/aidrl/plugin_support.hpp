/**
 * @file plugin_support.hpp
 * @brief Compatibility umbrella: the whole C++ plugin SDK, also under its
 * former namespace name aidrl::plugin.
 *
 * Plugins written before the SDK was split into `<aidrl/sdk/...>` include
 * this one header and name the SDK `aidrl::plugin`. It includes
 * `<aidrl/sdk/sdk.hpp>`, and through it `<aidrl/plugin.h>` and every SDK
 * header:
 *
 * - `aidrl/sdk/error.hpp`: `Error`, `guarded()`, the argument checks;
 * - `aidrl/sdk/struct_size.hpp`: `require_v1_0_size()`, `has_member()`,
 *   `member_or()`, `fill_learner_stats()` (host structs of any minor);
 * - `aidrl/sdk/params.hpp`: `Params`, the resolved parameter values;
 * - `aidrl/sdk/param_info.hpp`: `real_param()` ... `schema_of()`, the
 *   static schema;
 * - `aidrl/sdk/format.hpp`: `format_number()` for error text;
 * - `aidrl/sdk/plant_info.hpp`: `PlantInfoStore`, a plant's
 *   `aidrl_plant_info`;
 * - `aidrl/sdk/seeded_random.hpp`: `SeededRandom`, the seeded generator;
 * - `aidrl/sdk/value_checks.hpp`: checks of model parameter values that
 *   the schema cannot express;
 * - `aidrl/sdk/plugin_table.hpp`: `plant_api<>()`, `prior_api<>()`,
 *   `learner_api<>()`, `make_descriptor()`, `AIDRL_SDK_ENTRY()`.
 *
 * The alias adds no names and changes no behaviour: `aidrl::plugin::Params`
 * is `aidrl::sdk::Params`, so old and new spellings mix in one plugin. It
 * stays for source compatibility only; new code includes
 * `<aidrl/sdk/sdk.hpp>` (or the one header it needs) and writes
 * `aidrl::sdk`:
 *
 *     #include <aidrl/plugin_support.hpp>   // before
 *     using namespace aidrl::plugin;
 *
 *     #include <aidrl/sdk/sdk.hpp>          // now
 *     using namespace aidrl::sdk;
 *
 * Like the rest of the SDK it is header-only and needs nothing but the
 * headers installed (CMake: link `aidrl::sdk`).
 */
#ifndef AIDRL_PLUGIN_SUPPORT_HPP
#define AIDRL_PLUGIN_SUPPORT_HPP

#include <aidrl/sdk/sdk.hpp>

namespace aidrl {
/**
 * @brief The SDK's former name: the namespace alias `aidrl::plugin` =
 * `aidrl::sdk`, for plugins written against plugin_support.hpp.
 */
namespace plugin = ::aidrl::sdk;
}  // namespace aidrl

#endif  // AIDRL_PLUGIN_SUPPORT_HPP
