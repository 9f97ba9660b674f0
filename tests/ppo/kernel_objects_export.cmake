# The instruction-set kernel objects define exactly one external function
# each, their table (avx2_table(), avx512_table()): any other code with
# external linkage (an Eigen or standard-library inline function, a
# template instance) could be merged by the linker with the baseline copy
# of the same name, and an AVX-512 copy chosen for every caller would crash
# CPUs without AVX-512.
#   cmake -DNM=<nm> "-DOBJECTS=a.o;b.o" -P kernel_objects_export.cmake
foreach(object IN LISTS OBJECTS)
  execute_process(COMMAND "${NM}" -C --defined-only --extern-only "${object}"
                  OUTPUT_VARIABLE out RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${NM} failed on ${object}")
  endif()
  # Code only (T, W): clang's UBSan adds weak typeinfo data (V), no code.
  string(REGEX MATCHALL "[^\n]* [TW] [^\n]*" lines "${out}")
  list(LENGTH lines n)
  get_filename_component(name "${object}" NAME)
  string(REGEX REPLACE "^gemm_([a-z0-9]+)\\.cpp\\.o$" "\\1" isa "${name}")
  if(NOT n EQUAL 1 OR NOT out MATCHES " T aidrl::nn::kernels::${isa}_table\\(\\)")
    message(FATAL_ERROR "${name} must define only aidrl::nn::kernels::${isa}_table() with external linkage; it defines:\n${out}"
                        "Keep its helpers in an unnamed namespace and include no header with inline code (see kernel_table.hpp).")
  endif()
  message(STATUS "${name}: only ${isa}_table() is external")
endforeach()
