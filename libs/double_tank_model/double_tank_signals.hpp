/**
 * @file double_tank_signals.hpp
 * Names and units of the double tank's signals, one set for every part
 * that presents the process through the ABI (the simulator plugin and the
 * serial rig driver), so a manifest, a CSV log or a plot reads the same
 * columns whichever of them ran:
 *
 *   states   x1, x2  cm   upper and lower tank level
 *   output   x2      cm   the lower tank level (what is controlled)
 *   input    u       V    pump voltage
 */
#ifndef AIDRL_DOUBLE_TANK_SIGNALS_HPP
#define AIDRL_DOUBLE_TANK_SIGNALS_HPP

#include <aidrl/sdk/plant_info.hpp>

#include <cstddef>

namespace aidrl::double_tank {

/** Number of states (x1, x2), outputs (x2) and inputs (u). */
constexpr std::size_t kStateCount = 2, kOutputCount = 1, kInputCount = 1;

inline constexpr const char *kStateNames[kStateCount] = {"x1", "x2"};
inline constexpr const char *kStateUnits[kStateCount] = {"cm", "cm"};
inline constexpr const char *kOutputNames[kOutputCount] = {"x2"};
inline constexpr const char *kOutputUnits[kOutputCount] = {"cm"};
inline constexpr const char *kInputNames[kInputCount] = {"u"};
inline constexpr const char *kInputUnits[kInputCount] = {"V"};

/** All of them, for PlantInfoStore::link(). */
inline constexpr sdk::PlantNames<kStateCount, kOutputCount, kInputCount> kSignalNames{
    kStateNames, kStateUnits, kOutputNames, kOutputUnits, kInputNames, kInputUnits};

/** The PlantInfoStore of a double-tank plant. */
using DoubleTankInfo = sdk::PlantInfoStore<kStateCount, kOutputCount, kInputCount>;

}  // namespace aidrl::double_tank

#endif  // AIDRL_DOUBLE_TANK_SIGNALS_HPP
