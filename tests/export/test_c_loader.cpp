// CompiledController: each way a shared object is refused.
#include "test_c_support.hpp"

#include <aidrl/core/c_export_build.hpp>
#include <aidrl/core/controller_export.hpp>

#include <compiled_controller.hpp>
#include <support/files.hpp>

#include <catch2/catch.hpp>

#include <fstream>

using namespace aidrl;
using namespace c_export_test;
using aidrl::compiled_controller::CompiledController;
using Catch::Matchers::Contains;
namespace ccl = aidrl::compiled_controller;

TEST_CASE("CompiledController refuses a bare name, a missing file, another name and other sizes",
          "[c_export]") {
  aidrl_test::TempDir dir("c-loader");
  ControllerModel m = tank_model();
  m.prior = p_law();
  const std::string so = export_and_build(m, dir.path(), "aidrl_controller");
  CHECK_THROWS_WITH(CompiledController("aidrl_controller.so", "aidrl_controller"),
                    Contains("is not a path: give a path, ./aidrl_controller.so for the current folder"));
  CHECK_THROWS_AS(CompiledController(dir.file("none.so"), "aidrl_controller"), ccl::LoadError);
  CHECK_THROWS_WITH(CompiledController(dir.file("none.so"), "aidrl_controller"),
                    Contains("cannot load the compiled controller") && Contains("none.so"));
  CHECK_THROWS_WITH(CompiledController(so, "pump"),
                    Contains("has no function pump_init: is it the C export named 'pump'?"));
  CHECK_THROWS_AS(CompiledController(so, "aidrl_controller", {4, 2, 2}), ccl::DimensionError);
  CHECK_THROWS_WITH(
      CompiledController(so, "aidrl_controller", {4, 2, 2}),
      Contains("was built for 2 states, 1 output, 1 input, but 4 states, 2 outputs, 2 inputs are expected"));
  CompiledController ok(so, "aidrl_controller", {2, 1, 1});
  const double x[2] = {1, 1}, y[1] = {1}, r[1] = {3};
  double u[1] = {0};
  ok.step(x, y, r, u);
  CHECK(u[0] == 9.0);  // 5 + 2 * (3 - 1)
}

TEST_CASE("CompiledController refuses a library whose state size is not an export's", "[c_export]") {
  aidrl_test::TempDir dir("c-loader-fake");
  std::ofstream(dir.file("fake.c"))
      << "void fake_init(void *s) { (void)s; }\nvoid fake_reset(void *s) { (void)s; }\n"
         "void fake_step(void *s, const float *x, const float *y, const float *r, float *u)\n"
         "{ (void)s; (void)x; (void)y; (void)r; (void)u; }\nunsigned long fake_state_size(void) { return 0; }\n"
         "void fake_dimensions(unsigned *a, unsigned *b, unsigned *c) { *a = *b = *c = 1; }\n"
         "const char *fake_metadata(void) { return 0; }\n";
  const std::string so = build_c_export(dir.path(), "fake", dir.path()).shared_object;
  CHECK_THROWS_WITH(CompiledController(so, "fake"), Contains("fake_state_size() says 0 bytes"));
}
