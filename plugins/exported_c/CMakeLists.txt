# A prior that runs a compiled C export of aidrl (aidrl export --format c,
# built with cc -shared): the deployed controller back in the loop.
aidrl_add_plugin(exported_c SOURCES exported_c_plugin.cpp LINK aidrl::compiled_controller INSTALL)
