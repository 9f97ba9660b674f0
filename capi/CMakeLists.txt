# capi/: the host C API (aidrl.h) and its library libaidrl, a layer over
# the core for C, MATLAB and other hosts. Plugins never see these headers:
# they are on no plugin's include path.
add_subdirectory(src)
install(DIRECTORY include/aidrl DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
