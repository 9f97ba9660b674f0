/**
 * @file plugin_support.hpp
 * Compatibility umbrella for plugins written before the SDK was split into
 * <aidrl/sdk/...>: includes the whole SDK and names its namespace
 * aidrl::plugin as well. New code includes <aidrl/sdk/sdk.hpp> (or the one
 * header it needs) and uses aidrl::sdk.
 */
#ifndef AIDRL_PLUGIN_SUPPORT_HPP
#define AIDRL_PLUGIN_SUPPORT_HPP

#include <aidrl/sdk/sdk.hpp>

namespace aidrl {
/** The SDK's former name. */
namespace plugin = ::aidrl::sdk;
}  // namespace aidrl

#endif  // AIDRL_PLUGIN_SUPPORT_HPP
