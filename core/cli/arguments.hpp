// The command line's own checks and messages: numbers and input files
// checked as CLI11 reads them (its stock validators print a range of 300
// digits for a negative --steps and say "File does not exist" without the
// file's kind), and every parse error reported as aidrl reports errors,
// with the closest command or option when a word is misspelt.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace aidrl::cli {

/// A whole number >= min and <= max, as typed ("-5", "abc" and "1e3" are
/// refused: "expected a whole number >= 0, got -5"). desc is shown in --help
/// after the type ("NONNEGATIVE", "POSITIVE").
CLI::Validator whole_number(long long min, unsigned long long max, const std::string &desc);
/// A finite number > 0 ("expected a finite number > 0, got -1").
CLI::Validator positive_number();

/// Why path cannot be read as the input file `what` ("manifest",
/// "checkpoint", "experiment"), or "" when it is a readable file or a
/// special file the reader itself refuses (a FIFO is never opened here):
/// "cannot read 'x': no such file; did you mean 'y'?", "... is a directory,
/// not a checkpoint file; did you mean 'runs/a/final.ckpt'?", "...
/// permission denied".
std::string input_file_problem(const std::string &path, const std::string &what);
/// input_file_problem() as a CLI11 validator (shown as FILE in --help).
CLI::Validator input_file(const std::string &what);
/// An existing folder (the folders `aidrl report` reads).
CLI::Validator input_folder();

/// Prints a failed parse on stderr as "aidrl CMD: error: ...", with the
/// closest command or option for an unknown word and where the usage is,
/// and returns 2 (the command line is wrong); --help and --version are
/// printed as CLI11 prints them and return 0.
int report_parse_error(const CLI::App &app, const CLI::ParseError &e, int argc, char **argv);

}  // namespace aidrl::cli
