# The heater plant (docs/heater.md): a first-order thermal lag with a
# transport delay kept as states, on the SDK alone.
aidrl_add_plugin(heater SOURCES heater_plugin.cpp)
