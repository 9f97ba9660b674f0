# Links a sibling plugin: not allowed.
aidrl_add_plugin(first SOURCES first.cpp LINK aidrl_second_core)
