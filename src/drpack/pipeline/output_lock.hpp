#pragma once
// The output folder's lock for the life of a run.
#include <string>

namespace drpack {

// Holds an exclusive lock on an output folder for the life of a run, so that two runs into one
// folder do not both do (and overwrite) the same work. Throws InputError("-o") when it is held.
class OutputLock {
 public:
  explicit OutputLock(const std::string& dir);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace drpack
