// The MEX gateway's argument checks, as Octave users meet them: every wrong
// argument (class, complex, sparse, shape, value, count) is refused with an
// aidrl: identifier and a message that names the function, the argument,
// what it must be and what was given, before the library sees it; nothing
// defaults a file name (Octave's `path` is a function). Each case runs one
// octave-cli on the built aidrl_mex.mex and the .m wrappers.
#include "support.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#ifdef AIDRL_TEST_OCTAVE

using Catch::Matchers::Contains;

namespace {

namespace fs = std::filesystem;

struct OctaveError {
  std::string identifier;  ///< err.identifier, or "none" when the call did not fail
  std::string message;     ///< err.message
  std::string output;      ///< everything Octave printed (stdout and stderr)
};

// Octave single-quoted string literal (no path of the tests holds a quote).
std::string literal(const std::string &text) { return "'" + text + "'"; }

// Runs `call` in Octave on a session of examples/<manifest> (handle h) in a
// fresh folder, then `after` (which may print "key = value" lines).
OctaveError octave_error(const std::string &call, const std::string &after = "",
                         const std::string &manifest = "residual_ppo.toml") {
  capi_test::TempDir tmp;
  const std::string script = tmp.file("mex_case.m");
  {
    std::ofstream out(script);
    out << "addpath(" << literal(AIDRL_TEST_MEX_DIR) << ");\n"
        << "addpath(" << literal(capi_test::source_dir() + "/examples/matlab") << ");\n"
        << "h = aidrl_open(" << literal(capi_test::example(manifest)) << ");\n"
        << "x = [1; 2]; y = 2; r = 3;\n"
        << "try\n  " << call << "\n  printf('identifier = none\\n');\n"
        << "catch err\n"
        << "  printf('identifier = %s\\n<<<%s>>>\\n', err.identifier, err.message);\n"
        << "end\n"
        << after << "\n"
        << "printf('files = %d\\n', numel(dir(" << literal(tmp.path()) << ")) - 2);\n"
        << "aidrl_close(h);\n";
  }
  const capi_test::RunResult r =
      capi_test::run("cd " + capi_test::quote(tmp.path()) + " && " + capi_test::quote(AIDRL_TEST_OCTAVE) +
                     " -qfWH " + capi_test::quote(script) + " 2>&1");
  INFO(call << "\n" << r.out);
  REQUIRE(r.exit_code == 0);
  OctaveError e;
  e.output = r.out;
  const std::size_t id_at = r.out.find("identifier = ");
  REQUIRE(id_at != std::string::npos);
  e.identifier = r.out.substr(id_at + 13, r.out.find('\n', id_at) - id_at - 13);
  const std::size_t open = r.out.find("<<<"), close = r.out.find(">>>");
  if (open != std::string::npos && close != std::string::npos)
    e.message = r.out.substr(open + 3, close - open - 3);
  // Only the script itself is in the folder: nothing was saved anywhere by default.
  CHECK(capi_test::key_values(r.out).at("files") == 1);
  return e;
}

double value_after(const OctaveError &e, const std::string &key) {
  const auto kv = capi_test::key_values(e.output);
  INFO(e.output);
  REQUIRE(kv.count(key) == 1);
  return kv.at(key);
}

const std::string kCountRange = "must be a whole number from 0 to 2^53 (a real numeric scalar); got ";
const std::string kPathMust =
    "path (the checkpoint file) must be a non-empty character vector of at most 4095 characters; got ";
const std::string kHandleMust = "h must be the uint64 scalar handle aidrl_open returned; got ";

}  // namespace

TEST_CASE("MEX: aidrl_save without a file name is an argument-count error, not Octave's path",
          "[capi][octave][mex]") {
  const OctaveError e = octave_error("aidrl_save(h);");
  CHECK(e.identifier == "aidrl:argumentCount");
  CHECK_THAT(e.message, Contains("aidrl_save: expected 2 arguments, got 1; usage: aidrl_save(h, path)"));
  CHECK_THAT(e.output, !Contains("search path"));
}

TEST_CASE("MEX: aidrl_load without a file name is an argument-count error, not Octave's path",
          "[capi][octave][mex]") {
  const OctaveError e = octave_error("aidrl_load(h);");
  CHECK(e.identifier == "aidrl:argumentCount");
  CHECK_THAT(e.message, Contains("aidrl_load: expected 2 arguments, got 1; usage: aidrl_load(h, path)"));
  CHECK_THAT(e.output, !Contains("search path"));
}

TEST_CASE("MEX: a checkpoint path that is not a non-empty character vector is refused",
          "[capi][octave][mex]") {
  SECTION("a number") {
    const OctaveError e = octave_error("aidrl_save(h, 5);");
    CHECK(e.identifier == "aidrl:badArgument");
    CHECK_THAT(e.message, Contains("aidrl_save: " + kPathMust + "a 1x1 double"));
  }
  SECTION("an empty text") {
    const OctaveError e = octave_error("aidrl_load(h, '');");
    CHECK(e.identifier == "aidrl:badArgument");
    CHECK_THAT(e.message, Contains("aidrl_load: " + kPathMust + "an empty 0x0 char"));
  }
  SECTION("an empty row of text") {
    CHECK_THAT(octave_error("aidrl_save(h, char(zeros(1, 0)));").message,
               Contains("aidrl_save: " + kPathMust + "an empty 1x0 char"));
  }
  SECTION("a path longer than the gateway's buffer") {
    const OctaveError e = octave_error("aidrl_save(h, repmat('a', 1, 5000));");
    CHECK(e.identifier == "aidrl:badArgument");
    CHECK_THAT(e.message, Contains("aidrl_save: " + kPathMust + "a 1x5000 char"));
  }
  SECTION("a character matrix") {
    const OctaveError e = octave_error("aidrl_save(h, ['ab'; 'cd']);");
    CHECK(e.identifier == "aidrl:badArgument");
    CHECK_THAT(e.message, Contains("aidrl_save: " + kPathMust + "a 2x2 char"));
  }
}

TEST_CASE("MEX: loading a checkpoint from a folder or a missing file says which", "[capi][octave][mex]") {
  SECTION("a folder") {
    const OctaveError e =
        octave_error("aidrl_load(h, " + literal(capi_test::source_dir() + "/examples") + ");");
    CHECK(e.identifier == "aidrl:load");
    CHECK_THAT(e.message, Contains("cannot read '" + capi_test::source_dir() + "/examples': is a directory"));
    CHECK_THAT(e.message, !Contains("magic"));
  }
  SECTION("a missing file") {
    const OctaveError e = octave_error("aidrl_load(h, 'absent.ckpt');");
    CHECK(e.identifier == "aidrl:load");
    CHECK_THAT(e.message, Contains("cannot read 'absent.ckpt': no such file"));
  }
}

TEST_CASE("MEX: aidrl_train(h, 'abc') is refused and trains nothing", "[capi][octave][mex]") {
  const OctaveError e =
      octave_error("aidrl_train(h, 'abc');", "p = aidrl_mex('progress', h); steps = p.steps");
  CHECK(e.identifier == "aidrl:badArgument");
  CHECK_THAT(e.message, Contains("aidrl_train: max_steps " + kCountRange + "a 1x3 char"));
  CHECK(value_after(e, "steps") == 0);  // 'abc' used to train 97 steps
}

TEST_CASE("MEX: aidrl_train(h, []) is refused with an aidrl: identifier", "[capi][octave][mex]") {
  const OctaveError e = octave_error("aidrl_train(h, []);");
  CHECK(e.identifier == "aidrl:badArgument");
  CHECK_THAT(e.message, Contains("aidrl_train: max_steps " + kCountRange + "an empty 0x0 double"));
}

TEST_CASE("MEX: max_steps that is not a whole number >= 0 is refused with the value", "[capi][octave][mex]") {
  SECTION("negative") {
    const OctaveError e = octave_error("aidrl_train(h, -5);");
    CHECK(e.identifier == "aidrl:badArgument");
    CHECK_THAT(e.message, Contains("aidrl_train: max_steps " + kCountRange + "-5"));
  }
  SECTION("fractional") {
    CHECK_THAT(octave_error("aidrl_train(h, 1.5);").message, Contains(kCountRange + "1.5"));
  }
  SECTION("not a number") {
    CHECK_THAT(octave_error("aidrl_train(h, NaN);").message, Contains(kCountRange + "NaN"));
  }
  SECTION("a logical") {
    CHECK_THAT(octave_error("aidrl_train(h, true);").message, Contains(kCountRange + "a 1x1 logical"));
  }
  SECTION("complex") {
    CHECK_THAT(octave_error("aidrl_train(h, 5 + 2i);").message,
               Contains(kCountRange + "a 1x1 complex double"));
  }
  SECTION("an integer class is accepted") {
    // One update of the manifest's 1000 samples.
    const OctaveError e = octave_error("p = aidrl_train(h, int32(1000));", "steps = p.steps");
    CHECK(e.identifier == "none");
    CHECK(value_after(e, "steps") == 1000);
  }
}

TEST_CASE("MEX: aidrl_step with a sparse state is refused, the full one is used", "[capi][octave][mex]") {
  // The P prior alone: u = u0 + kp (r - y) = 5 + 2 (3 - 2) = 7 V.
  const OctaveError e =
      octave_error("u = aidrl_step(h, sparse(x), y, r);", "u = aidrl_step(h, x, y, r)", "p_prior.toml");
  CHECK(e.identifier == "aidrl:badArgument");
  CHECK_THAT(e.message, Contains("aidrl_step: x (the state) must be a real full double vector of 2 elements; "
                                 "got a 2x1 sparse double"));
  CHECK(value_after(e, "u") == 7.0);
}

TEST_CASE("MEX: aidrl_step with complex input is refused", "[capi][octave][mex]") {
  const OctaveError e = octave_error("u = aidrl_step(h, x, y, r + 1i);");
  CHECK(e.identifier == "aidrl:badArgument");
  CHECK_THAT(e.message, Contains("aidrl_step: r (the set point) must be a real full double vector of 1 "
                                 "element; got a 1x1 complex double"));
}

TEST_CASE("MEX: aidrl_step with the wrong size, shape or class is refused", "[capi][octave][mex]") {
  const std::string must = "aidrl_step: x (the state) must be a real full double vector of 2 elements; got ";
  SECTION("three states") {
    const OctaveError e = octave_error("u = aidrl_step(h, [1; 2; 3], y, r);");
    CHECK(e.identifier == "aidrl:badArgument");
    CHECK_THAT(e.message, Contains(must + "a 3x1 double"));
  }
  SECTION("two elements that are not a vector") {
    CHECK_THAT(octave_error("u = aidrl_step(h, zeros(1, 1, 2), y, r);").message,
               Contains(must + "a 1x1x2 double"));
  }
  SECTION("single precision") {
    CHECK_THAT(octave_error("u = aidrl_step(h, single(x), y, r);").message, Contains(must + "a 2x1 single"));
  }
  SECTION("a row vector is accepted") {
    const OctaveError e = octave_error("u = aidrl_step(h, [1 2], y, r);", "u", "p_prior.toml");
    CHECK(e.identifier == "none");
    CHECK(value_after(e, "u") == 7.0);
  }
  SECTION("text as the output") {
    CHECK_THAT(octave_error("u = aidrl_step(h, x, 'a', r);").message,
               Contains("y (the output) must be a real full double vector of 1 element; got a 1x1 char"));
  }
}

TEST_CASE("MEX: a non-finite value reaches the library and is refused there as aidrl:step",
          "[capi][octave][mex]") {
  const OctaveError e = octave_error("u = aidrl_step(h, [1; NaN], y, r);");
  CHECK(e.identifier == "aidrl:step");
  CHECK_THAT(e.message, Contains("x[1] is not finite"));
}

TEST_CASE("MEX: aidrl_step with too few arguments is an argument-count error", "[capi][octave][mex]") {
  const OctaveError e = octave_error("u = aidrl_step(h, x, y);");
  CHECK(e.identifier == "aidrl:argumentCount");
  CHECK_THAT(e.message,
             Contains("aidrl_step: expected 4 arguments, got 3; usage: u = aidrl_step(h, x, y, r)"));
}

TEST_CASE("MEX: aidrl_step with too many arguments is an argument-count error", "[capi][octave][mex]") {
  const OctaveError e = octave_error("u = aidrl_step(h, x, y, r, 4);");
  CHECK(e.identifier == "aidrl:argumentCount");
  CHECK_THAT(e.message, Contains("aidrl_step: expected 4 arguments, got 5"));
}

TEST_CASE("MEX: asking for more outputs than a command returns is refused", "[capi][octave][mex]") {
  SECTION("two from aidrl_step") {
    const OctaveError e = octave_error("[u, v] = aidrl_step(h, x, y, r);");
    CHECK(e.identifier == "aidrl:outputCount");
    CHECK_THAT(e.message, Contains("aidrl_step: returns one value, but 2 outputs were asked for"));
  }
  SECTION("one from aidrl_reset") {
    const OctaveError e = octave_error("v = aidrl_reset(h);");
    CHECK(e.identifier == "aidrl:outputCount");
    CHECK_THAT(e.message, Contains("aidrl_reset: returns nothing, but 1 output was asked for"));
  }
}

TEST_CASE("MEX: a handle that is not a whole uint64 or double scalar is refused, nothing is closed",
          "[capi][octave][mex]") {
  SECTION("1.5 (it used to close handle 1)") {
    const OctaveError e = octave_error("aidrl_close(1.5);", "s = aidrl_mex('sizes', h); n_state = s.n_state");
    CHECK(e.identifier == "aidrl:badArgument");
    CHECK_THAT(e.message, Contains("aidrl_close: " + kHandleMust + "1.5"));
    CHECK(value_after(e, "n_state") == 2);
  }
  SECTION("text") {
    CHECK_THAT(octave_error("aidrl_reset('h');").message,
               Contains("aidrl_reset: " + kHandleMust + "a 1x1 char"));
  }
  SECTION("another integer class") {
    CHECK_THAT(octave_error("aidrl_evaluate(int32(h));").message,
               Contains("aidrl_evaluate: " + kHandleMust + "a 1x1 int32"));
  }
  SECTION("a vector") {
    CHECK_THAT(octave_error("aidrl_signals([h h]);").message,
               Contains("aidrl_signals: " + kHandleMust + "a 1x2 uint64"));
  }
}

TEST_CASE("MEX: aidrl_open checks its count and its texts", "[capi][octave][mex]") {
  SECTION("no argument") {
    const OctaveError e = octave_error("g = aidrl_open();");
    CHECK(e.identifier == "aidrl:argumentCount");
    CHECK_THAT(e.message,
               Contains("aidrl_open: expected 1 or 2 arguments, got 0; usage: h = aidrl_open(path) "
                        "or h = aidrl_open(text, base_dir)"));
  }
  SECTION("a number as the path") {
    const OctaveError e = octave_error("g = aidrl_open(5);");
    CHECK(e.identifier == "aidrl:badArgument");
    CHECK_THAT(e.message,
               Contains("aidrl_open: path (the manifest file) must be a non-empty character vector "
                        "of at most 4095 characters; got a 1x1 double"));
  }
  SECTION("a number as the base folder") {
    CHECK_THAT(octave_error("g = aidrl_open('[plant]', 5);").message,
               Contains("aidrl_open: base_dir (the folder relative paths start from) must be a non-empty "
                        "character vector of at most 4095 characters; got a 1x1 double"));
  }
  SECTION("a cell as the manifest text") {
    CHECK_THAT(
        octave_error("g = aidrl_open({'[plant]'}, '.');").message,
        Contains("aidrl_open: text (the manifest) must be a non-empty character vector; got a 1x1 cell"));
  }
}

TEST_CASE("MEX: an unknown command suggests the closest one", "[capi][octave][mex]") {
  const OctaveError e = octave_error("aidrl_mex('evalute', h);");
  CHECK(e.identifier == "aidrl:unknownCommand");
  CHECK_THAT(e.message,
             Contains("aidrl_mex: unknown command 'evalute'; did you mean 'evaluate'? (commands: open, "));
}

TEST_CASE("MEX: a command that is not text, or none at all, is refused", "[capi][octave][mex]") {
  SECTION("a number") {
    const OctaveError e = octave_error("aidrl_mex(3);");
    CHECK(e.identifier == "aidrl:badArgument");
    CHECK_THAT(e.message,
               Contains("aidrl_mex: the command must be a non-empty character vector of at most 31 "
                        "characters; got a 1x1 double"));
  }
  SECTION("nothing") {
    const OctaveError e = octave_error("aidrl_mex();");
    CHECK(e.identifier == "aidrl:argumentCount");
    CHECK_THAT(e.message, Contains("aidrl_mex: expected a command as the first argument, got no arguments"));
  }
}

#endif  // AIDRL_TEST_OCTAVE
