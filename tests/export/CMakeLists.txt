# Tests of `aidrl export`: the controller model and its reference runner
# (controller_model.cmake), the command end to end (export_cli.cmake), and
# each format's writer (c_export.cmake,
# matlab_export.cmake, onnx_export.cmake). Registered as "export/...".
foreach(part IN ITEMS controller_model export_cli c_export matlab_export onnx_export)
  include("${CMAKE_CURRENT_SOURCE_DIR}/${part}.cmake" OPTIONAL)
endforeach()
