# The double-tank plant (docs/canonical-task.md): the ABI glue over the
# shared model library.
aidrl_add_plugin(double_tank SOURCES double_tank_plugin.cpp LINK aidrl::double_tank_model)
