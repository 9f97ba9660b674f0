/**
 * @file sdk.hpp
 * The aidrl C++17 plugin SDK, header-only, over the C ABI of plugin.h.
 * Nothing here crosses the boundary: it exists so that every C++ plugin
 * maps errors, declares its schema, reads its parameters, formats numbers,
 * draws random numbers and fills its function table the same way.
 *
 *   error.hpp          Error, guarded(), the argument checks
 *   struct_size.hpp    reading host structs of any minor
 *   params.hpp         Params: the resolved parameter values
 *   param_info.hpp     real_param() ... schema_of(): the static schema
 *   format.hpp         format_number(): the one formatter for error text
 *   plant_info.hpp     PlantInfoStore: a plant's aidrl_plant_info
 *   seeded_random.hpp  SeededRandom: the one seeded generator
 *   plugin_table.hpp   plant_api<>(), prior_api<>(), learner_api<>(),
 *                      make_descriptor(), AIDRL_SDK_ENTRY()
 *   law_description.hpp     LawDescription: the arrays of describe_law()
 *   policy_description.hpp  PolicyDescription: the layers of describe_policy()
 */
#ifndef AIDRL_SDK_SDK_HPP
#define AIDRL_SDK_SDK_HPP

#include <aidrl/plugin.h>
#include <aidrl/sdk/error.hpp>
#include <aidrl/sdk/format.hpp>
#include <aidrl/sdk/law_description.hpp>
#include <aidrl/sdk/param_info.hpp>
#include <aidrl/sdk/params.hpp>
#include <aidrl/sdk/plant_info.hpp>
#include <aidrl/sdk/plugin_table.hpp>
#include <aidrl/sdk/policy_description.hpp>
#include <aidrl/sdk/seeded_random.hpp>
#include <aidrl/sdk/struct_size.hpp>
#include <aidrl/sdk/value_checks.hpp>

#endif  // AIDRL_SDK_SDK_HPP
