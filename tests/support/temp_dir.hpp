#pragma once
// A fresh directory under /tmp for one test, removed with everything in it
// when the TempDir goes out of scope.
#include <string>

namespace stegnav::test {

class TempDir {
 public:
  // Creates /tmp/<prefix>-XXXXXX; throws stegnav::Error when it cannot.
  explicit TempDir(const std::string& prefix = "stegnav-test");
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  // The directory itself, without a trailing '/'.
  const std::string& root() const { return root_; }
  // root() + "/" + name (nothing is created).
  std::string path(const std::string& name) const;

 private:
  std::string root_;
};

}  // namespace stegnav::test
