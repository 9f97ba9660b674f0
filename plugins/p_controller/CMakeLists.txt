# The P prior of docs/canonical-task.md: u_k = kp_k*(r_j - y_j) + u0_k, one loop per input.
aidrl_add_plugin(p_controller SOURCES p_controller_plugin.cpp LINK aidrl::prior_loops)
