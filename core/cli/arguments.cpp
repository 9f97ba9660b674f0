#include "arguments.hpp"

#include <aidrl/core/params.hpp>
#include <aidrl/core/quote.hpp>
#include <aidrl/core/trainer.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <vector>

namespace fs = std::filesystem;

namespace aidrl::cli {

namespace {

// ------------------------------------------------------------ numbers

// Whether text is [+-]digits, with its sign and magnitude; false also when
// the magnitude does not fit in 64 bits (*overflow set).
bool parse_whole(const std::string &text, bool *negative, unsigned long long *magnitude, bool *overflow) {
  std::size_t i = 0;
  *negative = false;
  *overflow = false;
  *magnitude = 0;
  if (!text.empty() && (text[0] == '-' || text[0] == '+')) {
    *negative = text[0] == '-';
    i = 1;
  }
  if (i == text.size() || text.find_first_not_of("0123456789", i) != std::string::npos) return false;
  for (; i < text.size(); ++i) {
    const unsigned digit = static_cast<unsigned>(text[i] - '0');
    if (*magnitude > (ULLONG_MAX - digit) / 10) {
      *overflow = true;
      return false;
    }
    *magnitude = *magnitude * 10 + digit;
  }
  return true;
}

bool in_range(bool negative, unsigned long long magnitude, long long min, unsigned long long max) {
  if (negative && magnitude != 0) {
    if (min >= 0) return false;
    // -min without overflow for LLONG_MIN: -(min + 1) + 1.
    return magnitude <= static_cast<unsigned long long>(-(min + 1)) + 1;
  }
  return magnitude <= max && (min <= 0 || magnitude >= static_cast<unsigned long long>(min));
}

std::string whole_number_problem(const std::string &text, long long min, unsigned long long max) {
  bool negative = false, overflow = false;
  unsigned long long magnitude = 0;
  const bool whole = parse_whole(text, &negative, &magnitude, &overflow);
  if (whole && in_range(negative, magnitude, min, max)) return {};
  std::string expected = "a whole number >= " + std::to_string(min);
  if ((whole && !negative && magnitude > max) || (overflow && text[0] != '-'))
    expected += " (at most " + std::to_string(max) + ")";
  return "expected " + expected + ", got " + (whole || overflow ? text : quoted(text));
}

// ------------------------------------------------------------ files

// "; did you mean 'dir/x.toml'?" for the closest name in the folder of a missing file.
std::string similar_name_hint(const std::string &path) {
  const fs::path p(path);
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  std::vector<std::string> names;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end && names.size() < 10000; it.increment(ec))
    names.push_back(it->path().filename().string());
  const std::string best = closest_match(p.filename().string(), names);
  if (best.empty()) return {};
  return "; did you mean " + quoted((p.has_parent_path() ? dir / best : fs::path(best)).string()) + "?";
}

bool is_file(const fs::path &p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

// What to name instead of a folder: a run folder's checkpoint or manifest,
// or the folder's only .toml file.
std::string directory_hint(const std::string &dir, const std::string &what) {
  if (what == "checkpoint") {
    std::string file = (fs::path(dir) / "final.ckpt").string();
    if (!is_file(file)) file = find_latest_checkpoint(dir);
    if (!file.empty()) return "; did you mean " + quoted(file) + "?";
    return "; name a .ckpt file (a run folder holds final.ckpt and checkpoints/latest.ckpt)";
  }
  if (what == "manifest" && is_file(fs::path(dir) / "manifest.toml"))
    return "; did you mean " + quoted((fs::path(dir) / "manifest.toml").string()) + "?";
  std::vector<std::string> tomls;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end && tomls.size() < 2; it.increment(ec))
    if (it->path().extension() == ".toml" && is_file(it->path())) tomls.push_back(it->path().string());
  return tomls.size() == 1 ? "; did you mean " + quoted(tomls[0]) + "?" : "";
}

// ------------------------------------------------------------ parse errors

std::vector<std::string> command_names(const CLI::App &app) {
  std::vector<std::string> names;
  for (const CLI::App *sub : app.get_subcommands([](const CLI::App *) { return true; }))
    names.push_back(sub->get_name());
  return names;
}

std::string joined(const std::vector<std::string> &words) {
  std::string out;
  for (const std::string &w : words) out += (out.empty() ? "" : ", ") + w;
  return out;
}

// The long and short spellings of every option of cmd ("--steps", "-v").
std::vector<std::string> option_names(const CLI::App &cmd) {
  std::vector<std::string> names;
  for (const CLI::Option *o : cmd.get_options()) {
    for (const std::string &l : o->get_lnames()) names.push_back("--" + l);
    for (const std::string &s : o->get_snames()) names.push_back("-" + s);
  }
  return names;
}

// The other commands that have this option ("train, experiment").
std::string commands_with(const CLI::App &app, const CLI::App &except, const std::string &option) {
  std::vector<std::string> with;
  for (const CLI::App *sub : app.get_subcommands([](const CLI::App *) { return true; })) {
    if (sub == &except) continue;
    const std::vector<std::string> names = option_names(*sub);
    if (std::find(names.begin(), names.end(), option) != names.end()) with.push_back(sub->get_name());
  }
  return joined(with);
}

// One word of the command line that no option or positional of cmd took.
std::string extra_problem(const CLI::App &app, const CLI::App &cmd, const std::string &word) {
  const std::string command = "'aidrl " + cmd.get_name() + "'";
  if (word.size() < 2 || word[0] != '-') return "unexpected argument " + quoted(word) + " for " + command;
  const std::string option = word.substr(0, word.find('='));
  std::string msg = "unknown option " + quoted(option) + " for " + command;
  const std::string hint = closest_match(option, option_names(cmd));
  // Only a hint that keeps part of the name: "-x" is not a misspelt "-h".
  auto bare = [](const std::string &name) {
    const std::size_t at = name.find_first_not_of('-');
    return at == std::string::npos ? std::string() : name.substr(at);
  };
  if (!hint.empty() && edit_distance(bare(option), bare(hint)) < bare(option).size())
    msg += "; did you mean '" + hint + "'?";
  const std::string elsewhere = commands_with(app, cmd, option);
  if (!elsewhere.empty()) msg += " (" + option + " is an option of: " + elsewhere + ")";
  return msg;
}

// "aidrl train [OPTIONS] manifest".
std::string usage(const CLI::App &cmd) {
  std::string text = "aidrl " + cmd.get_name() + " [OPTIONS]";
  for (const CLI::Option *o : cmd.get_options())
    if (o->get_positional()) text += " " + o->get_name() + (o->get_items_expected_max() > 1 ? "..." : "");
  return text;
}

// No command was recognised: the first word that is not an option is the
// misspelt command, or there is none.
std::string command_problem(const CLI::App &app, int argc, char **argv) {
  const std::vector<std::string> commands = command_names(app);
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (!word.empty() && word[0] == '-') continue;
    const std::string hint = closest_match(word, commands);
    return "unknown command " + quoted(word) + (hint.empty() ? "" : "; did you mean '" + hint + "'?") +
           "\nCommands: " + joined(commands);
  }
  if (argc > 1)
    return "unknown option " + quoted(std::string(argv[1])) + "; give a command first: " + joined(commands);
  return "a command is required: " + joined(commands);
}

}  // namespace

CLI::Validator whole_number(long long min, unsigned long long max, const std::string &desc) {
  return CLI::Validator([min, max](std::string &text) { return whole_number_problem(text, min, max); }, desc);
}

CLI::Validator positive_number() {
  return CLI::Validator(
      [](std::string &text) -> std::string {
        char *end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (!text.empty() && end != nullptr && *end == '\0' && std::isfinite(v) && v > 0) return {};
        const bool number = !text.empty() && end != nullptr && *end == '\0';
        return "expected a finite number > 0, got " + (number ? text : quoted(text));
      },
      "POSITIVE");
}

std::string input_file_problem(const std::string &path, const std::string &what) {
  if (path.empty()) return "the path is empty; name the " + what + " file";
  const std::string cannot = "cannot read " + quoted(path, kQuotePathMaxBytes) + ": ";
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    const int error = errno;
    if (error == ENOENT) return cannot + "no such file" + similar_name_hint(path);
    if (error == ENOTDIR) return cannot + "a part of the path before the file name is not a directory";
    if (error == EACCES) return cannot + "permission denied (a directory on the way cannot be searched)";
    return cannot + std::strerror(error);
  }
  if (S_ISDIR(st.st_mode)) {
    const char *article = std::strchr("aeiou", what[0]) != nullptr ? "an " : "a ";
    return cannot + "is a directory, not " + article + what + " file" + directory_hint(path, what);
  }
  if (S_ISREG(st.st_mode) && ::access(path.c_str(), R_OK) != 0)
    return cannot + "permission denied (the file is not readable by this user)";
  return {};  // a FIFO or a device: the reader refuses it in its own words, without opening it
}

CLI::Validator input_file(const std::string &what) {
  return CLI::Validator([what](std::string &path) { return input_file_problem(path, what); }, "FILE");
}

CLI::Validator input_folder() {
  return CLI::Validator(
      [](std::string &path) -> std::string {
        std::error_code ec;
        const fs::file_status st = fs::status(path, ec);
        if (fs::is_directory(st)) return {};
        const std::string cannot = "cannot read " + quoted(path, kQuotePathMaxBytes) + ": ";
        if (!fs::exists(st)) return cannot + "no such directory" + similar_name_hint(path);
        return cannot + "is a file, not a directory; name the folders that hold the run folders";
      },
      "DIR");
}

int report_parse_error(const CLI::App &app, const CLI::ParseError &e, int argc, char **argv) {
  if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
  const std::vector<CLI::App *> parsed = app.get_subcommands();
  if (parsed.empty()) {
    std::fprintf(stderr, "aidrl: error: %s\nRun 'aidrl --help' for what each command does.\n",
                 command_problem(app, argc, argv).c_str());
    return 2;
  }
  const CLI::App &cmd = *parsed.front();
  // Unknown words first: a misspelt option often causes the other errors.
  const std::vector<std::string> extras = app.remaining(true);
  std::string msg = extras.empty() ? std::string(e.what()) : extra_problem(app, cmd, extras.front());
  if (extras.empty() && dynamic_cast<const CLI::RequiredError *>(&e) != nullptr)
    msg += "; usage: " + usage(cmd);
  std::fprintf(stderr, "aidrl %s: error: %s\nRun 'aidrl %s --help' for its arguments and options.\n",
               cmd.get_name().c_str(), msg.c_str(), cmd.get_name().c_str());
  return 2;
}

}  // namespace aidrl::cli
