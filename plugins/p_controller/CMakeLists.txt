# The P prior of docs/canonical-task.md: u = kp*(r - y) + u0 per channel.
aidrl_add_plugin(p_controller SOURCES p_controller_plugin.cpp)
