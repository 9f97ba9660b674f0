// Files for tests: a scratch folder that goes with its contents, and a
// file's whole content as a string.
#ifndef AIDRL_TESTS_SUPPORT_FILES_HPP
#define AIDRL_TESTS_SUPPORT_FILES_HPP

#include <string>

namespace aidrl_test {

/** A fresh folder $TMPDIR/aidrl-<tag>-XXXXXX (TMPDIR unset: /tmp), removed
 *  with everything in it, subfolders too, when the object goes. */
class TempDir {
 public:
  /** Creates the folder; throws std::runtime_error if it cannot. */
  explicit TempDir(const std::string &tag = "test");
  ~TempDir();
  TempDir(const TempDir &) = delete;
  TempDir &operator=(const TempDir &) = delete;
  /** The folder's path. */
  const std::string &path() const { return path_; }
  /** path()/name. */
  std::string file(const std::string &name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

/** The whole content of a file ("" if it cannot be read). */
std::string read_text(const std::string &path);

}  // namespace aidrl_test

#endif  // AIDRL_TESTS_SUPPORT_FILES_HPP
