# The PI prior with anti-windup; tune() searches its gains with NLopt.
#
# Debian ships two CMake configs both called "NLopt": .../cmake/nlopt (the C
# library, target NLopt::nlopt) and .../cmake/nlopt_cxx (NLopt::nlopt_cxx,
# which also has the C++ algorithms and comes with nlopt.hpp). Only one can
# be found per configure, so ask for the C++ one by path and say clearly
# what went wrong if an earlier find_package picked the other.
if(NOT TARGET NLopt::nlopt_cxx)
  find_package(NLopt 2.7 REQUIRED CONFIG
               PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt_cxx
                     /usr/lib/x86_64-linux-gnu/cmake/nlopt_cxx
               NO_DEFAULT_PATH)
endif()
if(NOT TARGET NLopt::nlopt_cxx)
  message(FATAL_ERROR "pi_controller needs the target NLopt::nlopt_cxx (Debian: libnlopt-cxx-dev), "
                      "but NLopt was found at ${NLopt_DIR}. Configure with "
                      "-DNLopt_DIR=/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt_cxx")
endif()

aidrl_add_plugin(pi_controller
  SOURCES pi_controller_plugin.cpp pi_law.cpp config.cpp schema.cpp nlopt_algorithms.cpp
          closed_loop_cost.cpp tuner.cpp
  LINK NLopt::nlopt_cxx aidrl::prior_loops)
